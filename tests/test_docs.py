"""Documentation that cannot rot: the docstring examples of the main entry points run, their
Parameters sections match their signatures, the Sphinx site builds with warnings as errors and
executes every notebook of examples/, and nothing points outside the repository."""
import doctest
import importlib
import inspect
import os
import subprocess
import sys
from pathlib import Path

import pytest

import coopdyn

ROOT = Path(__file__).resolve().parent.parent
ENTRY_POINTS = {  # the main entry points: each documents every parameter and has an example that runs
    "load_system": "coopdyn.model.system", "simulate": "coopdyn.loop.simulate", "run": "coopdyn.loop.control",
    "run_scenario": "coopdyn.loop.scenario", "rollout": "coopdyn.study.batch", "run_sweep": "coopdyn.study.sweep",
    "sensitivity": "coopdyn.study.sensitivity", "tune": "coopdyn.study.tune",
}
DOCTEST_MODULES = sorted(set(ENTRY_POINTS.values()) | {"coopdyn.loop.result", "coopdyn.loop.metrics",
                                                       "coopdyn.model.planar.system"})


@pytest.mark.parametrize("module", DOCTEST_MODULES)
def test_docstring_examples_run(module, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever an example writes stays here
    mod = sys.modules[module] if module in sys.modules else importlib.import_module(module)
    tests = [t for t in doctest.DocTestFinder().find(mod, module) if t.examples]
    assert tests, f"{module} has no docstring examples"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for t in tests:
        runner.run(t)
    res = runner.summarize(verbose=False)
    assert res.failed == 0 and res.attempted > 0


@pytest.mark.parametrize("name", sorted(ENTRY_POINTS))
def test_entry_points_document_every_parameter_and_have_examples(name):
    numpydoc = pytest.importorskip("numpydoc.docscrape")
    fn = getattr(sys.modules[ENTRY_POINTS[name]], name)
    doc = numpydoc.FunctionDoc(fn)
    documented = [n.strip() for p in doc["Parameters"] for n in p.name.split(",")]
    documented = [n.lstrip("*") for n in documented]
    params = [p for p in inspect.signature(fn).parameters if not p.startswith("_")]
    assert sorted(documented) == sorted(params), f"{name}: documented {documented}, signature {params}"
    assert doc["Returns"], f"{name}: no Returns section"
    assert any(">>>" in line for line in doc["Examples"]), f"{name}: no example"


@pytest.mark.slow
def test_docs_build_with_warnings_as_errors_and_notebooks_execute(tmp_path):
    out = tmp_path / "html"
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}  # the notebooks' inline backend
    r = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-E", "-b", "html",
                        str(ROOT / "docs"), str(out), "-d", str(tmp_path / "doctrees")],
                       capture_output=True, text=True, cwd=ROOT, env=env)
    errors = [ln for ln in r.stderr.splitlines() if "IPKernelApp" not in ln]
    assert r.returncode == 0, "\n".join(errors[-60:])
    for page in ("index", "guide", "api", "errata", "reproduction", "performance", "batch", "model", "controllers"):
        assert (out / f"{page}.html").is_file(), page
    notebooks = sorted(p.stem for p in (ROOT / "examples").glob("*.py"))
    assert len(notebooks) >= 3
    for nb in notebooks:
        html = (out / "examples" / f"{nb}.html").read_text()
        assert "<img" in html, f"{nb}: no figure rendered"  # executed, outputs kept
    api = (out / "api.html").read_text()
    for name in ENTRY_POINTS:
        assert f'id="coopdyn.{name}"' in api or f'id="coopdyn.sweep.{name}"' in api, name


def _tracked_text_files():
    files = subprocess.run(["git", "ls-files"], capture_output=True, text=True, cwd=ROOT).stdout.split()
    for f in files:
        p = ROOT / f
        if p.suffix in (".gif", ".png", ".parquet", ".npz") or not p.is_file():
            continue
        try:
            yield f, p.read_text()
        except UnicodeDecodeError:
            continue


NOT_YET: set = set()


def test_nothing_points_outside_the_repository():
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    bad_strings = ("/" + "work/", "../" + "shared", "shared/" + "paper", "NOTES" + ".md")
    found = [(f, s) for f, text in _tracked_text_files() if f not in NOT_YET
             for s in bad_strings if s in text]
    assert not found, f"references outside the repository (use docs/errata.md): {found}"


def test_no_work_item_numbers_a_user_cannot_look_up():
    """Code, docs and tests say what they mean (the feature, the doc page), not which work item
    brought it: history belongs in git and CHANGELOG.md."""
    import re
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    pattern = re.compile(r"\b(issue|work item|ticket)s?\s*#?\d+", re.IGNORECASE)
    found = [(f, m.group(0)) for f, text in _tracked_text_files() if not f.startswith("generated/")
             for m in pattern.finditer(text)]
    assert not found, f"work-item numbers in the tree: {found}"


def test_the_readme_example_runs_and_prints_what_it_says(tmp_path):
    text = (ROOT / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    assert len(code.strip().splitlines()) <= 12
    env = {k: v for k, v in os.environ.items()}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    first = code.split("print(", 1)[1].split("# ", 1)[1].splitlines()[0].strip()  # the comment after print(...)
    assert r.stdout.splitlines()[0] == first
    assert (tmp_path / "forces.png").stat().st_size > 10000


def test_signals_page_is_generated_from_the_declaration():
    """docs/signals.md is what `python -m coopdyn.signals docs/signals.md` writes from the one
    declaration of signals and metrics (coopdyn.signals): regenerate it when that changes."""
    from coopdyn import signals
    page = Path(__file__).resolve().parent.parent / "docs" / "signals.md"
    assert page.read_text() == signals.markdown(), "docs/signals.md is stale: run python -m coopdyn.signals docs/signals.md"
    # the declaration is what the manifests and results use
    import coopdyn
    s = coopdyn.load_system()
    assert [nm for nm, _ in s.manifest["record_layout"]] == [sig.name for sig in signals.RECORD]
    assert s.manifest["metric_names"][:len(signals.METRICS)] == [m.name for m in signals.METRICS]
    assert set(coopdyn.RUN_SIGNALS) >= {sig.name for sig in signals.RECORD}
