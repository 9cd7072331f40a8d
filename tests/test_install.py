"""The package as a user gets it: the sdist and the wheel that `python -m build` makes from this
tree, each installed into a bare virtual environment (no SymPy, no CasADi, no source tree on the
path, an empty compile cache) and used there: every bundled system loads from the kernels the
package ships, the paper's MIC contact scenario reproduces the regression numbers, a 2-member
rollout runs, and the version is the same everywhere it is written.

Slow (it builds, creates two environments and installs NumPy, SciPy, Matplotlib, pandas and
pyarrow into each; pip's cache makes the second install quick). Needs the package registry.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import coopdyn

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"
SCENARIO = "mic_flexible_contact"

pytestmark = pytest.mark.slow

# Run inside the bare environment; prints one JSON object.
PROBE = textwrap.dedent('''
    import importlib.util, json, sys
    from importlib import metadata, resources
    from pathlib import Path
    import numpy as np
    import coopdyn
    out = {"file": coopdyn.__file__, "version": coopdyn.__version__, "dist_version": metadata.version("coopdyn"),
           "sympy": importlib.util.find_spec("sympy") is not None,
           "casadi": importlib.util.find_spec("casadi") is not None,
           "systems": {}, "generated": {}}
    for name in coopdyn.bundled_systems():
        s = coopdyn.load_system(name)
        q0, qd0 = s.initial_state()
        qdd = s.forward_dynamics(q0, qd0, tau=np.zeros(s.nj))
        out["systems"][name] = {"kernels": str(s._shared["folder"]), "qdd_finite": bool(np.all(np.isfinite(qdd)))}
    gen = Path(str(resources.files("coopdyn.generated")))
    for man in sorted(gen.glob("*/manifest.json")):
        m = json.loads(man.read_text())
        first = [f.read_text().splitlines()[0] for f in sorted(man.parent.glob("*.c"))]
        out["generated"][man.parent.name] = {"version": m.get("coopdyn_version"), "first_lines": first}
    r = coopdyn.run_scenario("%(scenario)s")
    out["run"] = {"success": bool(r.success), "n": int(len(r.signals["q"])), "q_end": r.signals["q"][-1].tolist(),
                  "metrics": {k: (None if v != v else float(v)) for k, v in r.metrics.items()
                              if isinstance(v, (int, float))}}
    b = coopdyn.rollout("%(scenario)s", params={"Kp": [3000.0, 300.0]})
    out["rollout"] = {"success": [bool(v) for v in b.metrics["success"]],
                      "pos_err_max": [float(v) for v in b.metrics["pos_err_max"]]}
    from coopdyn import example_laws
    out["example_laws"] = sorted(p.name for p in example_laws.FOLDER.iterdir() if p.suffix in (".py", ".toml")
                                 and p.name != "__init__.py")
    assert example_laws.path("hybrid_wall.toml").is_file()
    out["bundled"] = {"scenarios": sorted(coopdyn.bundled_scenarios())}
    print(json.dumps(out))
''') % {"scenario": SCENARIO}


def _source_copy(dest: Path) -> Path:
    """The project's files (tracked, plus untracked ones git does not ignore) copied to `dest`,
    so that building leaves nothing in the working tree and builds what would be committed."""
    if (ROOT / ".git").exists() and shutil.which("git"):
        names = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                               check=True, capture_output=True).stdout.decode().split("\0")
    else:
        skip = {".venv", "build", "dist", ".pytest_cache", "__pycache__", "out", ".benchmarks"}
        names = [p.relative_to(ROOT).as_posix() for p in ROOT.rglob("*")
                 if p.is_file() and not skip & set(p.relative_to(ROOT).parts)]
    for n in filter(None, names):
        src = ROOT / n
        if src.is_file():
            (dest / n).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / n)
    return dest


@pytest.fixture(scope="module")
def dists(tmp_path_factory):
    """(sdist, wheel) built by `python -m build` (the wheel from the sdist, as build does)."""
    pytest.importorskip("build")
    tmp = tmp_path_factory.mktemp("dist")
    src = _source_copy(tmp / "src")
    out = tmp / "out"
    proc = subprocess.run([sys.executable, "-m", "build", "--outdir", str(out), str(src)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    sdist, = out.glob("coopdyn-*.tar.gz")
    wheel, = out.glob("coopdyn-*.whl")
    return sdist, wheel


# With the derive extra: what needs the generator works from the installed package too (a user's
# own system file, contact-pair kernels, the tangent kernels of a sensitivity).
DERIVE_PROBE = textwrap.dedent('''
    import json, shutil
    from pathlib import Path
    import coopdyn
    from coopdyn import cli
    own = Path("my_arms.toml")
    own.write_text(coopdyn.bundled_systems()["two_arm_bar"].read_text().replace('name = "two_arm_bar"', 'name = "my_arms"'))
    assert cli.main(["generate", str(own), "--out", "gen"]) == 0
    s = coopdyn.load_system(own, generated="gen")
    r = coopdyn.simulate(s, 0.05)
    pairs = coopdyn.load_system("three_arm").with_contacts(1)
    sens = coopdyn.sensitivity("mic_flexible", params=["Kp"], objective={"pose_err_sq": 1.0},
                               overrides={"duration": 0.2})
    from importlib import resources
    urdf = Path(str(resources.files("coopdyn.systems") / "urdf" / "ur5_robot.urdf"))
    Path("my_ur5s.toml").write_text(SPATIAL_FILE.replace("@URDF@", urdf.as_posix()))
    assert cli.main(["generate", "my_ur5s.toml", "--out", "gen"]) == 0
    sp = coopdyn.load_system("my_ur5s.toml", generated="gen")
    rs = coopdyn.simulate(sp, 0.02)
    print(json.dumps({"own": s.name, "own_kernels": str(Path(s._shared["folder"]).resolve()),
                      "own_ok": bool(r.success), "pairs": pairs.n_pairs, "gradient": [float(g) for g in sens.gradient],
                      "spatial": type(sp).__name__, "spatial_kernels": str(Path(sp._shared["folder"]).resolve()),
                      "spatial_ok": bool(rs.success), "spatial_residual": float(rs.constraint_residual.max())}))
''')
# a spatial system file of one's own around the installed package's UR5 URDF (the probe fills in its path)
SPATIAL_FILE = (ROOT / "tests" / "data" / "spatial" / "two_ur5_bar.toml").read_text().replace(
    "../../../runtime/systems/urdf/ur5_robot.urdf", "@URDF@")
DERIVE_PROBE = DERIVE_PROBE.replace("import coopdyn\n", "import coopdyn\nSPATIAL_FILE = " + repr(SPATIAL_FILE) + "\n", 1)


def _bare_env(tmp: Path, artifact: Path, extra: str = "", probe: str = PROBE) -> tuple[dict, Path]:
    """A new virtual environment with only `artifact` (and its run-time dependencies, and those of
    the optional `extra`) installed; returns the probe's output and the environment's folder."""
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "COOPDYN_GENERATED", "COOPDYN_CACHE_DIR", "VIRTUAL_ENV", "PYTHONHOME")}
    env |= {"COOPDYN_CACHE_DIR": str(tmp / "empty_cache"), "PYTHONNOUSERSITE": "1", "MPLBACKEND": "Agg"}
    proc = subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                           f"{artifact}[{extra}]" if extra else str(artifact)],
                          capture_output=True, text=True, env=env, cwd=tmp)
    assert proc.returncode == 0, f"pip install {artifact.name} failed:\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}"
    run = tmp / "cwd"  # not the source tree: nothing can be imported from it
    run.mkdir()
    proc = subprocess.run([str(py), "-c", probe], capture_output=True, text=True, env=env, cwd=run)
    assert proc.returncode == 0, f"coopdyn from {artifact.name} failed:\n{proc.stderr[-5000:]}"
    ver = subprocess.run([str(venv / "bin" / "coopdyn"), "--version"], capture_output=True, text=True, env=env, cwd=run)
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    out["cli_version"] = ver.stdout.strip()
    return out, venv


@pytest.mark.parametrize("kind", ["wheel", "sdist"])
def test_installed_package_runs_the_paper_in_a_bare_environment(dists, kind, tmp_path):
    sdist, wheel = dists
    out, venv = _bare_env(tmp_path, wheel if kind == "wheel" else sdist)
    assert Path(out["file"]).resolve().is_relative_to(venv.resolve()), out["file"]
    assert not out["sympy"] and not out["casadi"], "the run-time install must not pull in the generator"

    systems = sorted(p.stem for p in (ROOT / "runtime" / "systems").glob("*.toml"))
    assert sorted(out["systems"]) == systems
    for name, s in out["systems"].items():
        assert Path(s["kernels"]).resolve().is_relative_to(venv.resolve()), (name, s["kernels"])  # shipped, not built
        assert s["qdd_finite"], name
    shipped = sorted(p.parent.name for p in (ROOT / "generated").glob("*/manifest.json"))
    assert sorted(out["generated"]) == shipped
    for folder, g in out["generated"].items():
        assert g["version"] == coopdyn.__version__, folder
        assert g["first_lines"] and all(f"coopdyn {coopdyn.__version__} generated file" in ln
                                        for ln in g["first_lines"]), folder

    # The paper's numbers, from the regression data recorded in the checkout.
    want = json.loads((DATA / "regression_scenarios.json").read_text())[SCENARIO]
    assert out["run"]["success"] and out["run"]["n"] == want["n"]
    for k, v in want["metrics"].items():
        got = out["run"]["metrics"][k]
        assert (got is None) if v is None else got == pytest.approx(v, rel=1e-9, abs=1e-12), (k, got, v)
    assert out["run"]["q_end"] == pytest.approx(want["q_end"], rel=1e-9, abs=1e-12)

    assert out["rollout"]["success"] == [True, True]
    assert out["rollout"]["pos_err_max"][0] == pytest.approx(want["metrics"]["pos_err_max"], rel=1e-9)
    assert out["rollout"]["pos_err_max"][1] != out["rollout"]["pos_err_max"][0]

    assert out["version"] == out["dist_version"] == coopdyn.__version__
    assert out["cli_version"] == f"coopdyn {coopdyn.__version__}"
    examples = sorted(p.name for p in (ROOT / "examples" / "laws").iterdir() if p.suffix in (".py", ".toml")
                      and p.name != "__init__.py")
    assert out["example_laws"] == examples
    assert out["bundled"]["scenarios"] == sorted(p.stem for p in (ROOT / "runtime" / "scenarios").glob("*.toml"))


def test_installed_generator_works_outside_the_checkout(dists, tmp_path):
    """The wheel with its derive extra: `coopdyn generate` of the user's own system file, the
    kernels for contact pairs and a sensitivity's tangent kernels are generated from the
    installed package (its built-in laws and templates), not from a checkout."""
    _, wheel = dists
    out, venv = _bare_env(tmp_path, wheel, extra="derive", probe=DERIVE_PROBE)
    assert out["own"] == "my_arms" and out["own_ok"]
    assert Path(out["own_kernels"]).resolve().is_relative_to(tmp_path.resolve())
    assert out["pairs"] == 1
    assert len(out["gradient"]) == 1 and np.isfinite(out["gradient"][0]) and out["gradient"][0] != 0.0
    assert out["spatial"] == "SpatialSystem" and out["spatial_ok"] and out["spatial_residual"] < 1e-12
    assert Path(out["spatial_kernels"]).resolve().is_relative_to(tmp_path.resolve())


def test_sdist_carries_what_a_rebuild_needs(dists):
    """The sdist rebuilds the package: the generator, its templates, every generated folder and
    every bundled file are in it (the wheel test above installs from it)."""
    import tarfile
    sdist, _ = dists
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for rel in ("pyproject.toml", "README.md", "CHANGELOG.md"):
        assert rel in names, rel
    for sub in ("generated", "derive/codegen/templates", "derive/spatial/templates", "runtime/systems", "runtime/scenarios", "runtime/sweeps",
                "runtime/tunes", "runtime/laws", "examples/laws"):
        for p in (ROOT / sub).rglob("*"):
            if p.is_file() and "__pycache__" not in p.parts:
                assert p.relative_to(ROOT).as_posix() in names, p
