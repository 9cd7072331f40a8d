"""The layers of runtime/ and derive/ (docs/architecture.md): no import circles, every import goes
down a layer or stays inside one, and the 0.2.0 module names still import as the same modules.

The import graph is read from the source (every import statement, those inside functions too),
so an upward import made lazily to dodge a circle is caught as well.
"""
from __future__ import annotations

import ast
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = {"coopdyn": ROOT / "runtime", "coopdyn_derive": ROOT / "derive"}
# Layers, bottom first: a module may import its own layer and those below it, never one above.
RUNTIME_LAYERS = ("core", "model", "loop", "study", "report")
DERIVE_LAYERS = ("codegen", "planar", "laws", "studies", "emit")
FAMILIES = ("planar", "spatial")
# Packages of data beside the layers (law files, example laws, generated kernels, bundled files).
DATA_PACKAGES = ("laws", "example_laws", "generated", "systems", "scenarios", "sweeps", "tunes")  # the model families: derive/<family>/ and coopdyn/model/<family>/, side by side
# What the generator may use of the runtime: the model layer's spec and stamp, the error types,
# the signal names and the law-source hash (data), never a run, a study or a report.
DERIVE_MAY_IMPORT = ("coopdyn.core", "coopdyn.model", "coopdyn.loop.signals", "coopdyn.loop.law_sources",
                     "coopdyn._version")


def _modules():
    """{dotted module name: (file, is_package)} of both packages."""
    out = {}
    for pkg, root in PACKAGES.items():
        for f in sorted(root.rglob("*.py")):
            parts = list(f.relative_to(root).with_suffix("").parts)
            is_pkg = parts[-1] == "__init__"
            if is_pkg:
                parts = parts[:-1]
            out[".".join([pkg] + parts)] = (f, is_pkg)
    return out


def import_graph() -> dict[str, set[str]]:
    """Module -> the modules of coopdyn and coopdyn_derive its import statements load.

    ``from a.b import c`` loads a.b (and a.b.c if that is a module); importing a submodule
    also runs its packages' ``__init__``, except the two top-level packages (the facade that
    imports everything, and whose own imports are checked apart)."""
    from coopdyn import _legacy
    mods = _modules()
    graph = {m: set() for m in mods}

    def add(src, target):
        parts = target.split(".")
        if parts[0] == "coopdyn" and len(parts) > 1 and parts[1] in _legacy.MOVED:  # an old name: its module
            parts = _legacy.MOVED[parts[1]].split(".") + parts[2:]
        elif parts[0] == "coopdyn" and len(parts) > 1 and parts[1] in _legacy.SPLIT:
            for home in _legacy.SPLIT[parts[1]]:
                add(src, home)
            return
        if len(parts) == 1:  # the facade itself (`import coopdyn`, `from coopdyn import x`)
            graph[src].add(parts[0])
            return
        for i in range(2, len(parts) + 1):  # the packages on the way (not the top level), then the module
            name = ".".join(parts[:i])
            if name in mods and name != src:
                graph[src].add(name)

    for m, (f, is_pkg) in mods.items():
        base = m.split(".") if is_pkg else m.split(".")[:-1]
        for node in ast.walk(ast.parse(f.read_text(), str(f))):
            if isinstance(node, ast.Import):
                for a in node.names:
                    if a.name.split(".")[0] in PACKAGES:
                        add(m, a.name)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    target = ".".join(base[:len(base) - node.level + 1] + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                if target.split(".")[0] not in PACKAGES:
                    continue
                names = [a.name for a in node.names]
                subs = [f"{target}.{n}" for n in names if f"{target}.{n}" in mods
                        or (target == "coopdyn" and (n in _legacy.MOVED or n in DATA_PACKAGES))]
                if target not in PACKAGES or len(subs) < len(names):  # `from coopdyn import load_system`: the facade
                    add(m, target)
                for sub in subs:
                    add(m, sub)
    return graph


def _cycles(graph):
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10000))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_layer_imports_the_facade():
    """A layered module imports the module it needs, never `coopdyn` or `coopdyn_derive` itself
    (the facade imports every layer: through it, any module would import every other)."""
    bad = sorted(f"{src} imports {t}" for src, ts in import_graph().items() for t in ts
                 if t in PACKAGES and layer(src) is not None)
    assert not bad, "\n".join(bad)


def test_old_names_and_the_facade_are_followed(tmp_path, monkeypatch):
    """An import through a 0.2.0 name counts as one of the module it names now, and one of the
    facade is seen (a check on the checker, on a small tree of its own)."""
    root = tmp_path / "runtime"
    for f in ("__init__.py", "model/__init__.py", "model/naming.py", "loop/__init__.py", "loop/control.py",
              "report/__init__.py", "report/plots.py", "model/planar/__init__.py", "model/planar/spec.py",
              "model/spec.py", "model/fields.py", "model/system.py", "model/planar/system.py"):
        (root / f).parent.mkdir(parents=True, exist_ok=True)
        (root / f).write_text("")
    (root / "model/naming.py").write_text("from coopdyn.control import run\nfrom coopdyn import plots\n"
                                          "import coopdyn.spec\n\ndef f():\n    from coopdyn import load_system\n")
    monkeypatch.setitem(PACKAGES, "coopdyn", root)
    monkeypatch.setitem(PACKAGES, "coopdyn_derive", tmp_path / "none")
    g = import_graph()["coopdyn.model.naming"]
    assert {"coopdyn.loop.control", "coopdyn.report.plots", "coopdyn.model.planar.spec", "coopdyn"} <= g
    assert not any(t.split(".")[1:2] in (["control"], ["plots"], ["spec"]) for t in g)


def layer(module: str):
    """(package, rank) of a module: its layer's place from the bottom; None for a module outside
    the layers (the facade ``__init__``, ``_version``, ``_legacy``, the built-in laws)."""
    parts = module.split(".")
    if parts[0] == "coopdyn":
        return ("coopdyn", RUNTIME_LAYERS.index(parts[1])) if len(parts) > 1 and parts[1] in RUNTIME_LAYERS else None
    if len(parts) > 1 and parts[1] in FAMILIES:
        return "coopdyn_derive", DERIVE_LAYERS.index("planar")
    if len(parts) > 1 and parts[1] in DERIVE_LAYERS:
        return "coopdyn_derive", DERIVE_LAYERS.index(parts[1])
    if len(parts) > 1 and parts[1] == "__main__":
        return "coopdyn_derive", len(DERIVE_LAYERS)
    return None


def test_the_graph_is_read():
    """The scan sees the imports it must see (a check on the checker)."""
    g = import_graph()
    assert "coopdyn.model.system" in g["coopdyn.model.planar.system"]
    assert "coopdyn.loop.control" in g["coopdyn.study.batch"]
    assert "coopdyn_derive.planar.model" in g["coopdyn_derive.laws.law"]
    assert "coopdyn_derive.emit" in g["coopdyn.model.system"]  # a lazy import inside a method


def test_no_import_circles():
    cycles = _cycles(import_graph())
    assert not cycles, "import circles (each a set of modules that import each other): " + "; ".join(
        " <-> ".join(c) for c in cycles)


def test_cycle_finder_finds_a_circle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_imports_go_down_or_stay():
    bad = []
    for src, targets in import_graph().items():
        ls = layer(src)
        for t in targets:
            lt = layer(t)
            if ls and lt and ls[0] == lt[0] and lt[1] > ls[1]:
                bad.append(f"{src} imports {t} (a layer above)")
            if src.startswith("coopdyn_derive") and t.startswith("coopdyn.") and not t.startswith(DERIVE_MAY_IMPORT) \
                    and t != "coopdyn.loop":  # the package, whose __init__ imports nothing
                bad.append(f"{src} imports {t} (the generator may use only {', '.join(DERIVE_MAY_IMPORT)})")
    assert not bad, "\n".join(sorted(bad))


def test_no_generic_module_knows_a_family():
    """Nothing generic in coopdyn (the model layer's shared modules, the loop, study and report
    layers) imports a family's module, except where a system file's family is chosen
    (`coopdyn.model.spec`); the families register themselves from the facade. Nor does one
    family import another."""
    def family(m):
        parts = m.split(".")
        return parts[2] if m.startswith("coopdyn.model.") and len(parts) > 2 and parts[2] in FAMILIES else None
    bad = sorted(f"{src} imports {t}" for src, ts in import_graph().items() for t in ts
                 if src.startswith("coopdyn.") and family(t) and family(src) != family(t)
                 and src != "coopdyn.model.spec")
    assert not bad, "\n".join(bad)


LEGACY = ("errors", "checks", "spec", "stamp", "build", "kernels", "system", "geometry", "signals", "result",
          "environment", "tasks", "law", "loops", "simulate", "control", "metrics", "stepper", "scenario", "batch",
          "sweep", "sensitivity", "tune", "linear", "stability_compare", "plots", "reproduce", "cli")


@pytest.mark.parametrize("old", LEGACY)
def test_old_module_names_are_the_new_modules(old):
    from coopdyn import _legacy
    mod = importlib.import_module(f"coopdyn.{old}")
    assert sys.modules[f"coopdyn.{old}"] is mod
    if old in _legacy.SPLIT:  # a view: each name is its new home's object
        homes = [importlib.import_module(h) for h in _legacy.SPLIT[old]]
        names = [n for n in dir(mod) if not n.startswith("__")]
        assert len(names) > 10
        for n in names:
            assert getattr(mod, n) is next(getattr(h, n) for h in homes if hasattr(h, n)), n
        with pytest.raises(AttributeError, match="now in"):
            getattr(mod, "no_such_name")
    else:
        assert mod is importlib.import_module(_legacy.MOVED[old])


def test_old_names_keep_their_contents():
    """The names the docs and notebooks use through the old modules."""
    control, plots, spec, tune = (importlib.import_module(f"coopdyn.{m}") for m in ("control", "plots", "spec", "tune"))
    from coopdyn.law import local_modules, sources_hash  # noqa: F401
    from coopdyn.sweep import load_sweep, read_series, read_sweep, run_sweep  # noqa: F401
    for mod, names in ((control, ("run", "plan_run", "execute", "wall_params", "path_params", "law_inputs",
                                  "check_path", "RUN_SIGNALS", "RunResult", "WALL_NAMES")),
                       (plots, ("stability_class", "stability_maps", "plot_tune", "figure_paths", "animate")),
                       (spec, ("load_spec", "spec_from_dict", "SystemSpec", "param_names", "coordinate_names",
                               "joint_indices", "arm_dyn_names")),
                       (tune, ("tune", "run_with_values", "read_history", "known_params", "load_tune", "tune_file"))):
        missing = [n for n in names if not hasattr(mod, n)]
        assert not missing, f"{mod.__name__}: {missing}"


def test_python_m_old_name_runs_the_module():
    out = subprocess.run([sys.executable, "-m", "coopdyn.signals"], capture_output=True, text=True, cwd=ROOT)
    new = subprocess.run([sys.executable, "-m", "coopdyn.loop.signals"], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout == new.stdout and len(out.stdout) > 100


def test_functions_named_like_old_modules_stay_functions():
    """``import coopdyn.sensitivity`` (the old module) must not put the module over the function
    ``coopdyn.sensitivity``, as it did not in 0.2.0."""
    code = ("import coopdyn, coopdyn.sensitivity, coopdyn.simulate, coopdyn.tune\n"
            "from coopdyn.tune import tune_file\n"
            "assert callable(coopdyn.sensitivity) and callable(coopdyn.simulate) and callable(coopdyn.tune)\n"
            "assert not isinstance(coopdyn.sensitivity, type(coopdyn))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr


def test_every_package_is_packaged():
    """Every folder of Python modules below runtime/ and derive/ is in pyproject.toml's packages
    (a folder left out is missing from the wheel and the sdist)."""
    import tomllib
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join([pkg] + list(d.relative_to(root).parts)) for pkg, root in PACKAGES.items()
             for d in [root, *root.rglob("*")] if d.is_dir() and (d / "__init__.py").is_file()}
    assert found <= listed, f"not in pyproject.toml's packages: {sorted(found - listed)}"


def test_a_view_sets_a_name_in_its_home(monkeypatch):
    """Setting a name on ``coopdyn.spec`` sets it where the code using it reads it, and
    monkeypatch's undo puts the old value back."""
    import coopdyn.model.planar.spec as planar_spec
    view = importlib.import_module("coopdyn.spec")
    old = planar_spec.GLOBAL_PARAMS
    marker = old + ("marker",)
    with monkeypatch.context() as mp:
        mp.setattr(view, "GLOBAL_PARAMS", marker)
        assert planar_spec.GLOBAL_PARAMS is marker and view.GLOBAL_PARAMS is marker
    assert planar_spec.GLOBAL_PARAMS is old and view.GLOBAL_PARAMS is old
    view.GLOBAL_PARAMS = marker  # plain assignment; deleting it puts the home's value back
    assert planar_spec.GLOBAL_PARAMS is marker
    del view.GLOBAL_PARAMS
    assert planar_spec.GLOBAL_PARAMS is old


def test_import_coopdyn_gives_the_old_module_attributes():
    """As in 0.2.0, a bare ``import coopdyn`` reaches ``coopdyn.sweep.run_sweep`` and
    ``coopdyn.system.load_system`` without importing them by name."""
    code = ("import coopdyn\n"
            "assert callable(coopdyn.sweep.run_sweep) and callable(coopdyn.system.load_system)\n"
            "assert coopdyn.spec.load_spec is coopdyn.load_spec and coopdyn.metrics.run_metrics\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
