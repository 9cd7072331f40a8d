"""Scenario files: one experiment (system, grasps, controller, gains, internal forces, path,
obstacle, timing) in TOML. A scenario may name a `base` scenario and override some of its tables.

    result = coopdyn.run_scenario("mic_flexible_contact")     # bundled name, or a path
    result = coopdyn.run_scenario("mic_flexible_contact", gains={"Kp": 30.0})   # overrides
"""
from __future__ import annotations

import copy
import tomllib
from importlib import resources
from pathlib import Path

from .control import run
from .environment import WALL_NAMES
from .plan import CONTROLLERS, GAIN_NAMES, INTERNAL_NAMES, PATH_NAMES
from ..core.errors import CoopdynError, SpecError, StateError
from ..model.system import load_system, resolve_system_file

TOP = ("name", "description", "base", "system", "grasps", "controller", "duration", "dt", "control_dt",
       "record_every", "gains", "internal", "params", "path", "obstacle", "obstacles", "contact_points", "notes")
TABLES = {"gains": GAIN_NAMES, "internal": INTERNAL_NAMES, "path": PATH_NAMES, "obstacle": WALL_NAMES + ("enabled",)}


def bundled_scenarios() -> dict[str, Path]:
    d = resources.files("coopdyn") / "scenarios"
    return {Path(str(p)).stem: Path(str(p)) for p in d.iterdir() if str(p).endswith(".toml")}


def _resolve_quiet(name_or_path):
    try:
        return _resolve(name_or_path)
    except SpecError:
        return None


def _resolve(name_or_path) -> Path:
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise SpecError(p, [f"scenario file not found (looked for {p})"], "scenario file")
        return p
    b = bundled_scenarios()
    if str(name_or_path) in b:
        return b[str(name_or_path)]
    raise SpecError(name_or_path, [f"no such scenario file or bundled scenario (bundled: {', '.join(sorted(b))})"],
                    "scenario name")


def _merge(base: dict, over: dict) -> dict:
    """base with over's fields; tables are merged key by key, except a [path] of another kind
    (its fields are another kind's), which replaces the base's."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        if (k == "path" and isinstance(v, dict) and isinstance(out.get(k), dict)
                and v.get("kind", out[k].get("kind", "s_curve")) != out[k].get("kind", "s_curve")):
            out[k] = copy.deepcopy(v)
        elif isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def load_scenario(name_or_path, _seen=()) -> dict:
    """The scenario as a validated dict (base scenarios merged in). Raises SpecError listing problems."""
    path = _resolve(name_or_path)
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SpecError(path, [f"not valid TOML: {e}"], "scenario file") from None
    problems = [f"field '{k}': unknown field (known: {', '.join(TOP)})" for k in data if k not in TOP]
    for t, known in TABLES.items():
        if t in data:
            if not isinstance(data[t], dict):
                problems.append(f"field '{t}': expected a table, found {data[t]!r}")
                continue
            problems += [f"field '{t}.{k}': unknown field (known: {', '.join(known)})" for k in data[t] if k not in known]
    if "base" in data:
        if str(path) in _seen:
            raise SpecError(path, [f"field 'base': circular base scenarios ({' -> '.join(_seen)})"], "scenario file")
        ref = str(data["base"])
        if ref.endswith(".toml") and not Path(ref).is_absolute():
            ref = str(path.parent / ref)
        try:
            base = load_scenario(ref, _seen + (str(path),))
        except SpecError as e:
            if e.source != str(_resolve_quiet(ref)):  # the base itself names nothing: say who referred to it
                raise SpecError(path, [f"field 'base': {data['base']!r}: {p}" for p in e.problems], "scenario file") from None
            raise
        base.pop("_source", None)
        merged = _merge(base, {k: v for k, v in data.items() if k != "base"})
    else:
        merged = dict(data)
    if problems:
        raise SpecError(path, problems, "scenario file")
    merged["_source"] = str(path)
    if "system" in data and str(data["system"]).endswith(".toml") and not Path(data["system"]).is_absolute():
        merged["system"] = str(path.parent / data["system"])
    pf = data.get("path", {}).get("file") if isinstance(data.get("path"), dict) else None
    if isinstance(pf, str) and not Path(pf).is_absolute():
        merged["path"]["file"] = str(path.parent / pf)  # a trajectory table, relative to this scenario
    if "controller" in data and str(data["controller"]).endswith(".py") and not Path(data["controller"]).is_absolute():
        merged["controller"] = str(path.parent / data["controller"])  # a law file, relative to this scenario
    _validate(merged, path)
    return merged


_TYPES = {"name": str, "description": str, "notes": str, "system": str, "grasps": str, "controller": str,
          "duration": float, "dt": float, "control_dt": float, "record_every": int,
          "gains": dict, "internal": dict, "params": dict, "path": dict, "obstacle": dict, "obstacles": list,
          "contact_points": list}


def _validate(sc: dict, path):
    problems = []
    for k, typ in _TYPES.items():
        if k not in sc:
            continue
        v = sc[k]
        if typ is float:
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0
            want = "a positive number"
        elif typ is int:
            ok = isinstance(v, int) and not isinstance(v, bool) and v >= 1
            want = "an integer >= 1"
        else:
            ok = isinstance(v, typ)
            want = {str: "a string", dict: "a table", list: "a list"}[typ]
        if not ok:
            problems.append(f"field '{k}': expected {want}, found {v!r}")
    if isinstance(sc.get("obstacle"), dict) and not isinstance(sc["obstacle"].get("enabled", True), bool):
        problems.append(f"field 'obstacle.enabled': expected true or false, found {sc['obstacle']['enabled']!r}")
    if problems:
        raise SpecError(path, problems, "scenario")
    for k in ("name", "system", "controller", "duration"):
        if k not in sc:
            problems.append(f"field '{k}': missing (required)")
    ctrl = sc.get("controller")
    if "controller" in sc and ctrl not in CONTROLLERS:
        if not (isinstance(ctrl, str) and ctrl.endswith(".py")):
            problems.append(f"field 'controller': expected one of {', '.join(CONTROLLERS)} or a law file "
                            f"(my_law.py, relative to the scenario), found {ctrl!r}")
        elif not Path(ctrl).is_file():
            problems.append(f"field 'controller': the law file {ctrl} does not exist")
    for k, v in (sc.get("params") or {}).items():
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            problems.append(f"field 'params.{k}': expected a number, found {v!r}")
    for k, v in sc.get("gains", {}).items():
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            problems.append(f"field 'gains.{k}': expected a number, found {v!r}")
        elif v < 0 or (k in ("m_des", "rho") and v == 0):
            problems.append(f"field 'gains.{k}': expected a number {'> 0' if k in ('m_des', 'rho') else '>= 0'}, found {v!r}")
    if "system" in sc:
        try:
            f = resolve_system_file(sc["system"])
            if not Path(f).is_file():
                problems.append(f"field 'system': the system file {f} does not exist")
        except SpecError as e:
            problems += [f"field 'system': {sc['system']!r}: {p}" for p in e.problems]
        except CoopdynError as e:
            problems.append(f"field 'system': {sc['system']!r}: {e}")
    if problems:
        raise SpecError(path, problems, "scenario file")


def scenario_args(name_or_path, *, system=None, record_every=None, **overrides):
    """(system, keyword arguments of coopdyn.run) for a scenario with overrides, as run_scenario
    uses them; coopdyn.rollout plans its members from these. ``source`` is the scenario file, so
    that an error in planning the run names it."""
    sc = load_scenario(name_or_path)
    for k in overrides:
        if k not in TOP:
            raise StateError(f"run_scenario: unknown override '{k}' (known: {', '.join(t for t in TOP if t != 'base')})")
    if isinstance(system, (str, Path)):  # a system file or name: an override of the scenario's field
        overrides["system"], system = str(system), None
    sc = _merge(sc, overrides)
    try:
        _validate(sc, sc["_source"])
    except SpecError as e:
        raise StateError(str(e)) from None
    system = system or load_system(sc["system"])
    obstacle = dict(sc.get("obstacle", {}))
    if obstacle and not obstacle.pop("enabled", True):
        obstacle = None
    return system, dict(
        controller=sc["controller"], duration=float(sc["duration"]), dt=float(sc.get("dt", 1e-3)),
        control_dt=sc.get("control_dt"), grasps=sc.get("grasps"), gains=sc.get("gains"),
        internal=sc.get("internal"), params=sc.get("params"), path=sc.get("path"), obstacle=obstacle or None,
        obstacles=sc.get("obstacles"), contact_points=sc.get("contact_points"),
        record_every=record_every or sc.get("record_every"), source=sc["_source"],
        attrs={"scenario": sc["name"], "scenario_file": Path(sc["_source"]).name,
               "description": sc.get("description", ""), "notes": sc.get("notes", "")})


def run_scenario(name_or_path, *, system=None, record_every=None, raise_on_failure=True, store=True, metrics=True,
                 **overrides):
    """Run a scenario file: one experiment (system, grasps, controller, gains, path, obstacle).

    Parameters
    ----------
    name_or_path : str or path
        A bundled scenario name (`bundled_scenarios`, e.g. ``"mic_flexible_contact"``) or a
        scenario ``.toml`` file.
    system : System or str or path, optional
        A loaded System to reuse (its parameters are used), or a system file or name overriding
        the scenario's ``system`` field.
    record_every : int, optional
        Keep every k-th step (default: the scenario's, else every control period).
    raise_on_failure, store, metrics : bool
        As for `run`.
    **overrides
        Scenario fields: top-level ones (``duration``, ``dt``, ``control_dt``, ``grasps``,
        ``controller``: a built-in law or a law file) replace the file's; tables (``gains``,
        ``internal``, ``params`` (the law's parameters), ``path``, ``obstacle``) are merged key by key.

    Returns
    -------
    RunResult
        Signals time first (``t`` (T,) [s], ``pose`` (T, 3), ``f_grasp`` (T, n, 2) [N], ...),
        metrics and attrs (the scenario's name, file, description).

    Raises
    ------
    SpecError
        The scenario file is invalid; every problem is listed with its field.
    StateError
        An override is unknown or invalid, or the run the file (with the overrides) describes
        cannot be planned; the message names the scenario file, then the field
        (``.../my.toml: obstacles[0]: no contact point; ...``).
    SimulationError
        The run stopped early (with ``raise_on_failure``).

    Examples
    --------
    >>> import coopdyn
    >>> r = coopdyn.run_scenario("mic_flexible_contact", duration=0.5, gains={"Kp": 300.0})
    >>> r.attrs["scenario"], r.attrs["gains"]["Kp"], len(r)
    ('mic_flexible_contact', 300.0, 501)
    """
    system, kw = scenario_args(name_or_path, system=system, record_every=record_every, **overrides)
    return run(system, raise_on_failure=raise_on_failure, store=store, metrics=metrics, **kw)
