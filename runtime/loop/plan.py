"""The first stage of a controlled run: its arguments validated into a `RunPlan` (`plan_run`).

The plan holds everything the compiled loop takes (minimal start state, law parameters and
internal-force schedule, task data, contact pairs, metric windows) and the result's metadata;
`coopdyn.loop.execute` runs it and `coopdyn.loop.record` turns what the loop wrote into a result.
"""
from __future__ import annotations

import inspect
import math
import numbers
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.checks import floats as _floats, num as _num, unknown as _unknown
from ..core.errors import StateError
from . import environment, tasks
from .environment import wall_enabled, wall_params
from .law import load_law

CONTROLLERS = ("mic", "aoc", "oic")
GAIN_NAMES = ("m_des", "Kp", "Kd", "rho", "Kp_null", "Kd_null")
DEFAULT_GAINS = {"m_des": 10.0, "Kp": 3000.0, "Kd": 600.0}  # the paper's MIC gains
# Null-space posture impedance of redundant arms (N m/rad, N m s/rad); posture = the run's initial joints
DEFAULT_NULL_GAINS = {"Kp_null": 50.0, "Kd_null": 20.0}
INTERNAL_NAMES = ("mode", "Kt", "Kti", "t_des", "t_des_after", "t_switch", "t_ramp")
PATH_NAMES = ("kind", "L", "A", "t0", "T", "start", "times", "poses", "velocity", "file")  # coopdyn.tasks


def _table(v, where, default):
    if v is None:
        return dict(default)
    if not isinstance(v, dict):
        raise StateError(f"{where}: expected a table (dict) of settings, got {v!r}")
    return dict(v)


def law_inputs(system, law, gains: dict, internal: dict, params: dict | None = None):
    """(lp, sched, measure, values) of a run: the law's parameter vector (law.params order), the
    desired internal-force schedule (manifest schedule_names: t_switch, t_ramp, t_des_a..., t_des_b...),
    whether the grasp forces are measured, and the parameters by name.

    gains (m_des, Kp, Kd, rho, Kp_null, Kd_null) and internal.Kt/Kti are the built-in laws'
    parameters (a user's law takes those it declares); params: any of the law's parameters by name.
    """
    _unknown(gains, GAIN_NAMES, "gains")
    _unknown(internal, INTERNAL_NAMES, "internal")
    nl = len(system.links) + sum(a.grasp.kind == "weld" for a in system.spec.arms)
    vals = {}
    if "rho" in gains:
        vals["rho"] = _num(gains, "rho", "gains", positive=True)
    for k, kw in (("m_des", {"positive": True}), ("Kd", {"nonneg": True}), ("Kp", {"nonneg": True})):
        if k in gains:
            vals[k] = _num(gains, k, "gains", **kw)
    redundant = any(a.n_links > (3 if a.grasp.kind == "weld" else 2) for a in system.spec.arms)
    for k in DEFAULT_NULL_GAINS:
        if k in gains:
            if law.builtin and not redundant:
                raise StateError(f"gains: {[x for x in DEFAULT_NULL_GAINS if x in gains]} are null-space gains of "
                                 f"redundant arms; '{system.name}' has none")
            vals[k] = _num(gains, k, "gains", nonneg=True)
    mode = internal.get("mode", "open")
    if mode not in ("open", "closed"):
        raise StateError(f"internal.mode: expected 'open' or 'closed', got {mode!r}")
    kt = _num(internal, "Kt", "internal", 0.0, nonneg=True)
    kti = _num(internal, "Kti", "internal", 0.0, nonneg=True)
    if law.builtin:
        if mode == "open" and (kt or kti):
            raise StateError("internal: Kt/Kti are gains of the closed loop; set internal.mode = 'closed' or drop them")
        if mode == "closed" and not (kt or kti):
            raise StateError("internal.mode = 'closed' needs Kt > 0 or Kti > 0")
    for k, v in (("Kt", kt), ("Kti", kti)):  # the internal-force loop's gains, where the law has them
        if k in law.params and (law.builtin or k in internal):
            vals[k] = v
    unused = [k for k in ("Kt", "Kti") if k in internal and k not in law.params and internal[k]]
    if unused:  # e.g. inherited from a bundled scenario: say it, do not refuse the run
        warnings.warn(f"internal: {unused} (internal.mode = {mode!r}) are gains of the built-in laws' internal-force "
                      f"loop; law '{law.name}' does not declare them and does not use them", UserWarning, stacklevel=5)
    if not law.builtin:  # gains of the built-ins (e.g. inherited from a bundled scenario) it does not declare
        bad = [k for k in vals if k not in law.params]
        if bad:
            warnings.warn(f"gains: {bad} are not parameters of law '{law.name}' and are not used (its parameters: "
                          f"{', '.join(law.params) or 'none'}; give them as params={{...}})", UserWarning, stacklevel=5)
            vals = {k: v for k, v in vals.items() if k in law.params}
    if law.builtin:
        loop = [k for k in ("Kt", "Kti") if k in (params or {})]
        if loop:  # the loop's gains decide whether grasp forces are measured: one place for them
            raise StateError(f"params: {loop} of the built-in law '{law.name}' are the internal-force loop's gains; "
                             f"give them as internal={{'mode': 'closed', 'Kt': ..., 'Kti': ...}}")
    vals.update(dict(params or {}))  # the law's own table wins over gains/internal
    lp = law.param_vector(vals)
    t_a = _floats(internal.get("t_des", np.zeros(nl)), "internal.t_des")
    t_b = _floats(internal.get("t_des_after", t_a), "internal.t_des_after")
    for name, t in (("t_des", t_a), ("t_des_after", t_b)):
        if t.size != nl or not np.all(np.isfinite(t)):
            raise StateError(f"internal.{name}: expected {nl} finite internal forces (one tension [N] per virtual "
                             f"link, then one moment [N m] per weld), got {t}")
    t_sw = _num(internal, "t_switch", "internal", 1e30)
    t_ramp = _num(internal, "t_ramp", "internal", 0.0, nonneg=True)
    sched = np.concatenate([[t_sw, t_ramp], t_a, t_b])
    measure = int(mode == "closed") if law.builtin else int(law.uses_f_meas)
    return lp, sched, measure, dict(zip(law.params, lp.tolist()))


def path_params(system, q0, path: dict) -> np.ndarray:
    """(x0, y0, phi0, L, A, t0, T): the S path's parameters (the path kernel's input) from the
    object's initial pose; other kinds of task: coopdyn.tasks.plan_path."""
    data = tasks.plan_path(path, np.asarray(q0, dtype=float)[-3:])  # the planar S path: (x, y, phi) last
    if data[0] != 0.0:
        raise StateError(f"path.kind: path_params gives the S path's parameters; kind {path.get('kind')!r} has "
                         f"knots (coopdyn.tasks.plan_path)")
    return data[1:]


def check_path(system, mode, task, duration, q0, margin=0.02):
    """Refuse a desired path whose grasp points leave an arm's reach or come within `margin` of the
    singularity of its recovered joints (absolute sine of the elbow < margin; redundant arms with their
    independent joints at the posture q0 (n_joints,), the run's initial joints): names the time and
    the arm. Every arm is checked: a flexible arm's end-effector is commanded to its grasp point too.
    task: the task data vector (coopdyn.tasks.plan_path); a knotted task is also checked at its
    knots and at 16 points of every segment, besides the evenly spaced samples."""
    n = system.n_arms
    reach = system.kernels(mode)["reach"]  # every end-effector is commanded to its grasp point, flexible or not
    n_t = reach.inputs[0][1] // 3
    ts = np.linspace(0.0, duration, n_t)
    task = np.asarray(task, dtype=float)
    if task[0] != 0.0:  # and every segment between knots at 16 points of its own (a short excursion,
        # or a through-velocity overshoot, may fall between the evenly spaced samples)
        knots = task[2::tasks.KNOT_WIDTH][:int(task[1])]
        seg = np.concatenate([np.linspace(a, b, 17) for a, b in zip(knots[:-1], knots[1:])])
        ts = np.unique(np.concatenate([ts, seg[(seg >= 0) & (seg <= duration)]]))
    poses = tasks.evaluate(task, ts)[0]
    q0 = np.asarray(q0, dtype=float)[:system.nj]
    s2 = np.empty((ts.size, n))
    for a in range(0, ts.size, n_t):  # the kernel takes n_t poses: the last chunk is padded
        chunk = poses[a:a + n_t]
        full = np.vstack([chunk, np.repeat(chunk[-1:], n_t - len(chunk), axis=0)])
        s2[a:a + n_t] = reach(full, system.params, q0)[0].reshape(n_t, n)[:len(chunk)]
    bad = ~np.isfinite(s2) | (np.abs(s2) < margin)
    if bad.any():
        k, i = np.argwhere(bad)[0]
        t, pose = ts[k], poses[k]
        dep = [system.coordinate_names[system.joint_offsets[i] + j] for j in system.spec.arms[i].dependent_joints]
        what = ("out of reach" if not np.isfinite(s2[k, i])
                else f"within |sine| = {abs(s2[k, i]):.3f} of the singularity of its recovered joints "
                     f"{dep[0]}, {dep[1]}")
        raise StateError(f"path: at t = {t:.2f} s the desired pose ({pose[0]:.3f}, {pose[1]:.3f}, "
                         f"{math.degrees(pose[2]):.1f} deg) puts arm {i + 1}'s grasp point {what}; "
                         f"shorten path.L / path.A or move the start")
    return True


@dataclass
class RunPlan:
    """Everything one compiled controlled run needs, validated: the inputs of
    `<system>_<mode>_law_run` (and of one member of a batch). Built by plan_run."""
    system: object
    controller: str       # the law's name
    law: object           # coopdyn.law.Law
    mode: str
    dt: float
    control_dt: float
    duration: float
    n_steps: int
    n_sub: int
    record_every: int
    sing_tol: float
    y0: np.ndarray        # (2 nz,) minimal state
    qref: np.ndarray      # (n_joints,) joint angles the rigid arms' recovered angles are kept near
    lp: np.ndarray        # the law's parameters (law.params order)
    sched: np.ndarray     # desired internal-force schedule (manifest schedule_names)
    pp: np.ndarray        # task data (coopdyn.tasks.plan_path: the S path's parameters or knots)
    wp: np.ndarray        # wall parameters
    w: np.ndarray         # (3,) constant external wrench
    mpar: np.ndarray      # (6,) metric windows: settle, tail, end, inflection [s]; rho^2 [m^2], control period [s]
    measure: int          # 1: the tension loop is closed (grasp forces are measured)
    attrs: dict


def controls(system, mode, law, gains, internal, params, obstacle, control_dt):
    """(lp, sched, measure, values, wp) of a run: the law's parameters and schedule, and the wall's
    parameters, validated (values: the law's parameters by name)."""
    lp, sched, measure, values = law_inputs(system, law, _table(gains, "gains", {}), _table(internal, "internal", {}),
                                            _table(params, "params", {}))
    if law.builtin:
        kt, kti = values["Kt"], values["Kti"]
        if "R" in mode and (kt >= 1 or (kti > 0 and not kti * control_dt < 2 * (1 - kt))):
            raise StateError(
                f"internal: Kt = {kt:g}, Kti = {kti:g} make the closed tension loop unstable with rigid grasps "
                f"({mode}): a rigid grasp transmits the commanded tension at once, so the sampled error obeys "
                f"e_k = -Kt e_(k-1) (docs/controllers.md); use Kt < 1 and 0 < Kti*control_dt < 2(1 - Kt)")
    return lp, sched, measure, values, wall_params(_table(obstacle, "obstacle", {}))


def plan_run(system, controller="mic", *, source=None, **kw) -> RunPlan:
    """Validate a run's arguments (`run`'s keywords) into a RunPlan.

    Parameters
    ----------
    system, controller
        As for `run`.
    source : str or path, optional
        The scenario file the arguments come from (`coopdyn.scenario.scenario_args` gives it): an
        invalid one is then refused naming the file, as the file's parsing errors do.
    **kw
        `run`'s keywords, and ``_cache``: a dict shared by the members of a batch, so members with
        the same system, start and path check them once.

    Returns
    -------
    RunPlan

    Raises
    ------
    StateError
        An argument is invalid: the message names it (after the scenario file, with `source`).
    """
    unknown = sorted(set(kw) - _PLAN_KEYWORDS)
    if unknown:
        raise TypeError(f"plan_run() got unexpected keyword arguments {unknown}; it takes "
                        f"{', '.join(sorted(k for k in _PLAN_KEYWORDS | {'source'} if not k.startswith('_')))}")
    try:
        return _plan_run(system, controller, **kw)
    except StateError as e:
        if source is None or str(e).startswith(f"{source}: "):
            raise
        raise StateError(f"{source}: {e}") from None


def _plan_run(system, controller="mic", *, duration: float = 40.0, dt: float = 1e-3,
              control_dt: float | None = None, grasps=None, gains: dict | None = None, internal: dict | None = None,
              params: dict | None = None, path: dict | None = None, obstacle: dict | None = None,
              obstacles: list | None = None, contact_points=None, initial=None,
              wrench=(0.0, 0.0, 0.0), record_every: int | None = None, sing_tol: float = 1e-3,
              attrs: dict | None = None, base_dir=None, _cache: dict | None = None) -> RunPlan:
    if hasattr(system, "require_control"):
        system.require_control("a controlled run (coopdyn.run, rollout, sweeps, sensitivity, tune, linearize)")
    if not isinstance(controller, (str, Path)) and type(controller).__name__ != "Law":
        raise StateError(f"controller: expected a law name ({', '.join(CONTROLLERS)}), a law file or a Law, "
                         f"got {controller!r}")
    pairs = None
    if obstacles or contact_points is not None:  # wall/point pairs with friction (coopdyn.environment)
        pairs = environment.plan_contacts(obstacles, wall_enabled(_table(obstacle, "obstacle", {})), contact_points)
        ekey = ("contacts", len(pairs), id(system._shared))
        if _cache is not None and ekey in _cache:
            variant = _cache[ekey][1]
            system = type(variant)(variant.spec, params=system.params, _shared=variant._shared)
        else:
            variant = system.with_contacts(len(pairs))
            if _cache is not None:
                _cache[ekey] = (system, variant)
            system = variant
    elif system.n_pairs is not None:
        raise StateError(f"obstacles: system '{system.name}' has kernels for {system.n_pairs} contact pairs "
                         f"(System.with_contacts); give obstacles=[...] (and contact_points), or run the base system")
    lkey = ("law", str(controller) if isinstance(controller, (str, Path)) else id(controller), id(system._shared))
    if _cache is not None and lkey in _cache:
        law = _cache[lkey]
    else:
        law = load_law(controller, system)
        if _cache is not None:
            _cache[lkey] = law
    mode = system.mode(grasps)
    n = system.n_arms
    for nm, v in (("duration", duration), ("dt", dt)):
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not (v > 0 and math.isfinite(v)):
            raise StateError(f"{nm}: expected a positive number of seconds, got {v!r}")
    control_dt = dt if control_dt is None else control_dt
    if isinstance(control_dt, bool) or not isinstance(control_dt, numbers.Real) or not control_dt > 0:
        raise StateError(f"control_dt: expected a positive number of seconds, got {control_dt!r}")
    n_sub = int(round(control_dt / dt))
    if n_sub < 1 or abs(n_sub * dt - control_dt) > 1e-9:
        raise StateError(f"control_dt: expected a whole multiple of dt = {dt}, got {control_dt!r}")
    n_steps = int(round(duration / dt))
    if abs(n_steps * dt - duration) > 1e-9 * max(1.0, duration):
        raise StateError(f"duration: {duration} s is not a whole number of steps of dt = {dt} s")
    if record_every is None:
        record_every = n_sub
    if not (isinstance(record_every, numbers.Integral) and record_every >= 1):
        raise StateError(f"record_every: expected an integer >= 1, got {record_every!r}")
    lp, sched, measure, values, wp = controls(system, mode, law, gains, internal, params, obstacle, control_dt)
    key = None
    if _cache is not None:
        ini = None if initial is None else tuple(np.asarray(v, dtype=float).tobytes() for v in initial)
        key = (system.params.tobytes(), mode, ini, repr(sorted(_table(path, "path", {}).items())), duration)
    if key is not None and key in _cache:
        y0, qref, pp, q0 = _cache[key]
    else:
        q0, qd0 = system.initial_state() if initial is None else initial
        q0, qd0 = system.check_state(q0, qd0, mode, 1e-6)
        pp = tasks.plan_path(_table(path, "path", {}), q0[-system.layout.pose_size:], base_dir=base_dir)
        check_path(system, mode, pp, duration, q0)
        y0 = np.ascontiguousarray(system.to_minimal(q0, qd0, mode))
        qref = np.ascontiguousarray(q0[:system.nj])
        if key is not None:
            _cache[key] = (y0, qref, pp, q0)
    w = _floats(wrench, "wrench")
    if w.size != system.layout.wrench_size:
        raise StateError(f"wrench: expected ({', '.join(system.layout.wrench_names)}), got {wrench!r}")
    if pairs is not None:  # again, now that the start is known: walls with friction and no v_eps get a stable one
        pairs = environment.plan_contacts(obstacles, wall_enabled(_table(obstacle, "obstacle", {})), contact_points,
                                          default_v_eps=environment.run_v_eps(system, mode, q0, dt, w))
        wp = np.ascontiguousarray(pairs.reshape(-1))
    # metric windows: settle, tail, end, and the middle of the motion (the S path's inflection)
    # and the integral costs' rho^2 (the law's rho, else the object's radius of gyration) and weight
    rho = values.get("rho", 0.0)
    P = system.param_dict()
    rho2 = rho * rho if rho > 0 else P["I_obj"] / P["m_obj"]
    mpar = np.array([2.0, 2.0, n_steps * dt, tasks.middle_time(pp), rho2, dt * n_sub])
    skey = ("system", id(system))
    if _cache is None or skey not in _cache:
        fixed = {"params": system.param_dict(), "inputs_hash": system.inputs_hash,
                 "spec_hash": system.spec.content_hash(), "torque_limits": system.torque_limits.tolist(),
                 "links": [[i + 1, j + 1] for i, j in system.links],
                 "coordinate_names": list(system.coordinate_names),
                 "welds": [i + 1 for i, a in enumerate(system.spec.arms) if a.grasp.kind == "weld"]}
        if _cache is not None:
            _cache[skey] = (system, fixed)  # the system is kept so its id is not reused
    else:
        fixed = _cache[skey][1]
    attrs = {"system": system.name, "coordinate_names": list(system.coordinate_names),
             "controller": law.name, "law_file": str(law.path) if law.path else None, "grasps": mode, "dt": dt, "control_dt": control_dt,
             "duration": duration, "record_every": record_every,
             "gains": {**DEFAULT_GAINS, **dict(gains or {})} if law.builtin else dict(gains or {}),
             "internal": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in dict(internal or {}).items()},
             "law_params": values,
             "schedule": dict(zip(system.manifest["schedule_names"], sched.tolist())),
             "path_params": (dict(zip(system.manifest["path_param_names"], pp[1:].tolist())) if pp[0] == 0.0
                             else {"kind": "knots", "knots": int(pp[1])}),
             "wall_params": (dict(zip(system.manifest["wall_param_names"], wp.tolist()))
                             if pairs is not None or wall_enabled(_table(obstacle, "obstacle", {})) else None),
             "contact_pairs": (environment.pair_names(obstacles, wall_enabled(_table(obstacle, "obstacle", {})),
                                                      contact_points) if pairs is not None else None),
             **{k: (dict(v) if isinstance(v, dict) else list(v) if isinstance(v, list) else v)
                for k, v in fixed.items()}, **(attrs or {})}
    return RunPlan(system, law.name, law, mode, dt, control_dt, duration, n_steps, n_sub, record_every, sing_tol,
                   y0, qref, lp, sched, pp, wp, w, mpar, measure, attrs)



_PLAN_KEYWORDS = frozenset(inspect.signature(_plan_run).parameters) - {"system", "controller"}

def record_rows(plan: RunPlan) -> int:
    """Record rows a run can write (every record_every steps, the last step, and one spare)."""
    return plan.n_steps // plan.record_every + 2
