"""The module names of coopdyn 0.2.0's flat layout, kept importable.

Until 0.2.0 every runtime module sat directly below ``coopdyn`` (``coopdyn.plots``,
``coopdyn.control``, ...); now they live in layer folders (docs/architecture.md). Each old name
is an alias of the module that holds it now, the same module object, so ``import coopdyn.plots``,
``from coopdyn.sweep import run_sweep``, ``python -m coopdyn.reproduce`` and attributes set on
``coopdyn.tasks`` all behave as before. The two modules that were split between the generic
model and the planar family (``coopdyn.spec``, ``coopdyn.system``) are views of their
parts (`SPLIT`): every name is the same object as in its new home, and setting one sets it there. The finder is lazy: an alias imports its module (and
what that module needs, such as matplotlib or Gymnasium) only when it is imported itself.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import types

# old name below coopdyn -> the module that holds it now
MOVED = {
    "errors": "coopdyn.core.errors", "checks": "coopdyn.core.checks",
    "stamp": "coopdyn.model.stamp", "build": "coopdyn.model.build",
    "kernels": "coopdyn.model.kernels",
    "geometry": "coopdyn.model.planar.geometry",
    "signals": "coopdyn.loop.signals", "result": "coopdyn.loop.result",
    "environment": "coopdyn.loop.environment", "tasks": "coopdyn.loop.tasks", "law": "coopdyn.loop.law",
    "loops": "coopdyn.model.loops", "simulate": "coopdyn.loop.simulate", "control": "coopdyn.loop.control",
    "metrics": "coopdyn.loop.metrics", "stepper": "coopdyn.loop.stepper", "envs": "coopdyn.loop.envs",
    "scenario": "coopdyn.loop.scenario",
    "batch": "coopdyn.study.batch", "sweep": "coopdyn.study.sweep", "sensitivity": "coopdyn.study.sensitivity",
    "tune": "coopdyn.study.tune", "linear": "coopdyn.study.linear",
    "stability_compare": "coopdyn.study.stability_compare",
    "plots": "coopdyn.report.plots", "reproduce": "coopdyn.report.reproduce", "cli": "coopdyn.report.cli",
}

# old name -> the modules its names are in now, looked up in this order
SPLIT = {
    "spec": ("coopdyn.model.spec", "coopdyn.model.planar.spec", "coopdyn.model.naming", "coopdyn.model.fields"),
    "system": ("coopdyn.model.system", "coopdyn.model.planar.system"),
}


_MISSING = object()


class _View(types.ModuleType):
    """A split module's old name: its attributes are looked up in its new homes, in order, and set
    there (so patching ``coopdyn.spec.X`` patches the module that uses X); deleting a name set
    through the view puts the home's value back."""

    def __init__(self, name: str, homes: tuple):
        super().__init__(name, f"coopdyn 0.2.0's {name}: now {', '.join(homes)} (docs/architecture.md).")
        object.__setattr__(self, "_homes", tuple(importlib.import_module(h) for h in homes))
        object.__setattr__(self, "__all__", sorted({n for m in self._homes for n, v in vars(m).items()
                                                    if not n.startswith("_") and not isinstance(v, types.ModuleType)
                                                    and getattr(v, "__module__", m.__name__) in homes}))

    def __getattr__(self, attr):
        for m in object.__getattribute__(self, "_homes"):
            if hasattr(m, attr):
                return getattr(m, attr)
        raise AttributeError(f"module {self.__name__!r} has no attribute {attr!r} (its names are now in "
                             f"{', '.join(m.__name__ for m in self._homes)})")

    def __setattr__(self, attr, value):
        if attr.startswith("__"):
            return object.__setattr__(self, attr, value)
        home = next((m for m in self._homes if hasattr(m, attr)), self._homes[0])
        saved = self.__dict__.setdefault("_saved", {})
        if attr not in saved:  # what a later delete restores (pytest's monkeypatch undoes by deleting)
            saved[attr] = (home, getattr(home, attr, _MISSING))
        setattr(home, attr, value)

    def __delattr__(self, attr):
        saved = self.__dict__.get("_saved", {})
        if attr not in saved:
            raise AttributeError(f"{self.__name__}.{attr}: only a name set through this view can be deleted")
        home, old = saved.pop(attr)
        if old is _MISSING:
            delattr(home, attr)
        else:
            setattr(home, attr, old)

    def __dir__(self):
        return sorted({a for m in self._homes for a in dir(m)})


class _SplitLoader(importlib.abc.Loader):
    def __init__(self, homes: tuple):
        self.homes = homes

    def create_module(self, spec):
        return _View(spec.name, self.homes)

    def exec_module(self, module):
        pass


class _AliasLoader(importlib.abc.Loader):
    def __init__(self, target: str):
        self.target = target

    def create_module(self, spec):
        return types.ModuleType(spec.name)  # a placeholder: exec_module puts the real module in its place

    def exec_module(self, module):
        # importlib takes whatever sys.modules holds under the name after exec_module, so the
        # alias and the new name are one module object
        sys.modules[module.__name__] = importlib.import_module(self.target)

    def get_code(self, fullname):
        # `python -m coopdyn.<old>`: run the module under its new name as __main__
        return compile(f"import runpy\nrunpy.run_module({self.target!r}, run_name='__main__', alter_sys=True)\n",
                       f"<coopdyn alias {fullname} -> {self.target}>", "exec")

    def is_package(self, fullname):
        return False


class _AliasFinder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path=None, target=None):
        pkg, _, leaf = fullname.partition(".")
        if pkg != "coopdyn":
            return None
        if leaf in MOVED:
            return importlib.machinery.ModuleSpec(fullname, _AliasLoader(MOVED[leaf]))
        if leaf in SPLIT:
            return importlib.machinery.ModuleSpec(fullname, _SplitLoader(SPLIT[leaf]))
        return None


def install() -> None:
    """Put the alias finder on ``sys.meta_path`` (once), and give ``coopdyn`` the old names of the
    modules it has imported, as 0.2.0's ``import coopdyn`` did (``coopdyn.sweep.run_sweep``).

    Where ``coopdyn`` has a function of an old module's name (``coopdyn.simulate``,
    ``coopdyn.sensitivity``, ``coopdyn.tune``), the old name goes into ``sys.modules`` instead:
    importing it through the finder would set the module as that attribute, over the function,
    and one found in ``sys.modules`` is not set (in 0.2.0 the package had imported them all).
    """
    pkg = sys.modules["coopdyn"]
    for old, homes in SPLIT.items():  # their parts are imported by now: the views, as 0.2.0's modules were
        if f"coopdyn.{old}" not in sys.modules and all(h in sys.modules for h in homes):
            sys.modules[f"coopdyn.{old}"] = view = _View(f"coopdyn.{old}", homes)
            if getattr(pkg, old, None) is None:
                setattr(pkg, old, view)
    for old, new in MOVED.items():
        mod = sys.modules.get(new)
        if mod is None:
            continue
        have = getattr(pkg, old, None)
        if have is None:
            setattr(pkg, old, mod)
        elif have is not mod:
            sys.modules.setdefault(f"coopdyn.{old}", mod)
    if not any(isinstance(f, _AliasFinder) for f in sys.meta_path):
        sys.meta_path.append(_AliasFinder())
