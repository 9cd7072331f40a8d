"""Closed-loop runs: a controller (MIC, AOC or OIC) drives the plant along the planned S path,
optionally into a penalty wall, entirely in compiled code (`<system>_<mode>_<law>_run`).

Laws, gains and the choices the paper leaves open: docs/controllers.md.
"""
from __future__ import annotations

import ctypes
import inspect
import json
import math
import numbers
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.checks import floats as _floats, num as _num, unknown as _unknown
from ..core.errors import SimulationError, StateError
from . import environment, signals, tasks
from .environment import WALL_NAMES, wall_enabled, wall_params  # noqa: F401  (coopdyn.control keeps the names)
from .law import load_law
from ..model.loops import Loop
from .metrics import stability
from .result import ALIASES, save_arrays, signals_dataframe
from ..model.loops import STATUS

CONTROLLERS = ("mic", "aoc", "oic")
GAIN_NAMES = ("m_des", "Kp", "Kd", "rho", "Kp_null", "Kd_null")
DEFAULT_GAINS = {"m_des": 10.0, "Kp": 3000.0, "Kd": 600.0}  # the paper's MIC gains
# Null-space posture impedance of redundant arms (N m/rad, N m s/rad); posture = the run's initial joints
DEFAULT_NULL_GAINS = {"Kp_null": 50.0, "Kd_null": 20.0}
INTERNAL_NAMES = ("mode", "Kt", "Kti", "t_des", "t_des_after", "t_switch", "t_ramp")
PATH_NAMES = ("kind", "L", "A", "t0", "T", "start", "times", "poses", "velocity", "file")  # coopdyn.tasks
_dp = ctypes.POINTER(ctypes.c_double)
_lp = ctypes.POINTER(ctypes.c_longlong)


@dataclass
class RunResult:
    """Signals of a controlled run (`coopdyn.run`, `coopdyn.run_scenario`) and its metadata.

    Every signal is an attribute (``result.pose``) and an entry of ``result.signals``, time first;
    names, shapes and units are in :data:`RUN_SIGNALS`. The names are those of
    `SimulationResult` where both have the quantity: ``f_grasp`` (alias ``grasp_forces``) and
    ``internal`` (alias ``internal_forces``).

    Attributes
    ----------
    signals : dict of str to ndarray
        ``t`` (T,) [s], ``pose`` (T, 3), ``f_grasp`` (T, n, 2) [N], ``internal`` (T, ni) [N, N m]
        (2n-3 tensions, then one moment per weld), ...
        (:data:`RUN_SIGNALS`), plus the per-run ``saturation_time`` (n_joints,) [s] and ``y_final``.
    success : bool
        False when the run stopped early; `message` says when and why.
    attrs : dict
        Scenario, controller, gains, parameters, kernel stamp.
    metrics : dict
        Metrics accumulated in the compiled loop (:func:`coopdyn.metrics.metric_names`).
    """
    signals: dict
    success: bool = True
    message: str = "completed"
    attrs: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)  # accumulated in the compiled loop (coopdyn.metrics)

    def __getattr__(self, name):
        sig = self.__dict__.get("signals", {})
        if name in sig:
            return sig[name]
        if name in ALIASES and ALIASES[name] in sig:
            return sig[ALIASES[name]]
        raise AttributeError(f"RunResult has no signal '{name}'; signals: {', '.join(sig)}")

    def __len__(self):
        return len(self.signals["t"])

    def signal(self, name: str) -> np.ndarray:
        """One recorded signal by name (a name of RUN_SIGNALS, or an alias such as grasp_forces)."""
        key = ALIASES.get(name, name)
        if key not in self.signals:
            raise StateError(f"RunResult.signal: no signal '{name}'; signals: {', '.join(self.signals)} "
                             f"(aliases: {', '.join(ALIASES)})")
        return self.signals[key]

    def to_dataframe(self):
        """The recorded signals as a pandas DataFrame: index ``t`` [s], one column per component.

        Returns
        -------
        pandas.DataFrame
            Columns such as ``pose.x``, ``f_grasp[arm2].y``, ``internal[1-2]``, ``tau[theta_11]``,
            ``penetration`` (units as in :data:`RUN_SIGNALS`); with ``[[obstacles]]`` one set per
            (wall, point) pair, named by both: ``f_contact[wall2,p3].x``, ``contact_point[wall2,p3].y``,
            ``penetration[wall2,p3]`` (the pairs of ``attrs["contact_pairs"]``). Per-run values
            (``saturation_time``, ``y_final``) are not columns: they stay in ``signals``.

        Examples
        --------
        >>> import coopdyn
        >>> r = coopdyn.run_scenario("mic_flexible_contact", duration=0.02)
        >>> df = r.to_dataframe()
        >>> df.index.name, df["f_grasp[arm2].y"].shape
        ('t', (21,))
        """
        n = self.signals["f_grasp"].shape[1] if "f_grasp" in self.signals else None
        coords = self.attrs.get("coordinate_names", ())
        sig = {k: v for k, v in self.signals.items() if k not in RUN_FINALS}
        return signals_dataframe(sig, coords, self.attrs.get("links", ()), n, self.attrs.get("welds"),
                                 self.attrs.get("contact_pairs"))

    def save(self, path) -> Path:
        """Write .npz (default) or .mat with the signals' names; returns the path."""
        d = dict(self.signals)
        d.update(success=np.asarray(self.success), message=np.asarray(self.message),
                 attrs_json=np.asarray(json.dumps(self.attrs, sort_keys=True, default=_json)))
        return save_arrays(path, d)

    @classmethod
    def load(cls, path) -> "RunResult":
        path = Path(path)
        if path.suffix == ".mat":
            from scipy.io import loadmat
            raw = {k: v for k, v in loadmat(path).items() if not k.startswith("__")}
            meta = {k: np.asarray(raw.pop(k)).reshape(-1)[0] for k in ("success", "message", "attrs_json")}
            attrs = json.loads(str(meta["attrs_json"]))
            shapes = attrs.get("signal_shapes", {})
            sig = {k: np.asarray(v).reshape([-1] + shapes.get(k, [])) if k in shapes else v for k, v in raw.items()}
            for k in RUN_FINALS:  # per-run vectors: MATLAB stores them as 1 x n
                if k in sig:
                    sig[k] = np.asarray(sig[k]).reshape(-1)
            return cls(sig, bool(meta["success"]), str(meta["message"]), attrs)
        with np.load(path) as z:
            sig = {k: z[k] for k in z.files if k not in ("success", "message", "attrs_json")}
            return cls(sig, bool(z["success"]), str(z["message"]), json.loads(str(z["attrs_json"])))


def _json(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


# name: "(T, ...) unit: description" of every per-sample signal (declared in coopdyn.signals)
RUN_SIGNALS = signals.run_signal_docs()
# Per run, not per sample (no time axis): also in RunResult.signals.
RUN_FINALS = dict(signals.FINALS)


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
    data = tasks.plan_path(path, np.asarray(q0, dtype=float)[-3:])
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
        pp = tasks.plan_path(_table(path, "path", {}), q0[-3:], base_dir=base_dir)
        check_path(system, mode, pp, duration, q0)
        y0 = np.ascontiguousarray(system.to_minimal(q0, qd0, mode))
        qref = np.ascontiguousarray(q0[:system.nj])
        if key is not None:
            _cache[key] = (y0, qref, pp, q0)
    w = _floats(wrench, "wrench")
    if w.size != 3:
        raise StateError(f"wrench: expected (fx, fy, mz), got {wrench!r}")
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


def run(system, controller="mic", *, duration: float = 40.0, dt: float = 1e-3, control_dt: float | None = None,
        grasps=None, gains: dict | None = None, internal: dict | None = None, params: dict | None = None,
        path: dict | None = None, obstacle: dict | None = None, obstacles: list | None = None,
        contact_points=None, initial=None, wrench=(0.0, 0.0, 0.0), record_every: int | None = None,
        sing_tol: float = 1e-3, raise_on_failure: bool = True, attrs: dict | None = None,
        store: bool = True, metrics: bool = True, source=None) -> RunResult:
    """Run one closed loop (controller, saturation, contact, plant) in compiled code.

    Parameters
    ----------
    system : System
        A loaded system (`load_system`); its parameters are used.
    controller : str, path or Law
        A built-in law, ``"mic"``, ``"aoc"`` or ``"oic"`` (Multiple Impedance, Augmented Object or
        Object Impedance Control), a law file (``"my_law.py"``, docs/laws.md) or a `Law`
        from `coopdyn.load_law`.
    duration, dt : float
        Simulated time and RK4 step [s]; duration must be a whole number of steps.
    control_dt : float, optional
        Controller period [s], a whole multiple of dt (zero-order hold); default dt.
    grasps : str or sequence of str, optional
        ``"rigid"``/``"flexible"`` per arm, or a string such as ``"FFF"``; default the file's.
    gains : dict, optional
        ``m_des`` [kg], ``Kp`` [N/m], ``Kd`` [N s/m] (translational; keys not given keep the paper's
        10, 3000, 600) and ``rho`` [m] (rotational gains are these times rho^2; default the
        object's radius of gyration).
    internal : dict, optional
        ``mode`` ``"open"`` (Eq. 27) or ``"closed"`` with ``Kt`` (P) and ``Kti`` (I) on the tension
        error; ``t_des`` (ni,) [N, N m], optionally ``t_des_after`` from ``t_switch`` [s] (over
        ``t_ramp`` [s]): the desired internal forces, which every law sees as ``c.t_des``.
    params : dict, optional
        The law's parameters by name (its file's ``PARAMS``; defaults for those not given). The
        built-in laws take their gains here too (``{"Kp": 100.0}``).
    path : dict, optional
        ``L``, ``A`` [m], ``t0``, ``T`` [s] of the S path from the initial pose (``L = A = 0``
        holds the pose).
    obstacle : dict, optional
        ``normal``, ``point`` [m], ``contact_point`` (object frame) [m], ``stiffness`` [N/m],
        ``damping`` [N s/m], ``enabled``; None or ``enabled=False``: no wall. The single legacy
        wall (no friction): the bundled kernels.
    obstacles : list of dict, optional
        Any number of walls (docs/contacts.md): ``normal``, ``point`` [m], ``stiffness`` [N/m],
        ``damping`` [N s/m], optional Coulomb friction ``mu`` and its regularisation ``v_eps``
        [m/s] (default: the smallest that the step `dt` resolves without chatter for the force the
        arms can press with, `coopdyn.environment.run_v_eps`), ``enabled``, and (without
        `contact_points`) each wall's own ``contact_point(s)``.
        Every (wall, contact point) pair is a penalty contact; ``f_contact`` (T, pairs, 2),
        ``contact_point`` (T, pairs, 2) and ``penetration`` (T, pairs) record each, the law sees
        their resultant wrench as ``c.F_c``. Needs kernels for that many pairs: generated on first
        use (``pip install coopdyn[derive]``).
    contact_points : list of (float, float), optional
        Object points [m] (object frame) that touch every wall, e.g. the corners of its outline.
    initial : (ndarray, ndarray), optional
        ``(q, qd)``, each (nq,) = (n_joints + 3,), consistent with the rigid grasps; default the file's start.
    wrench : (float, float, float)
        Constant external wrench (fx [N], fy [N], mz [N m]) on the object, world frame.
    record_every : int, optional
        Keep every k-th step (default: every control period) and the last.
    sing_tol : float
        Stop when the absolute sine of a rigid arm's recovered elbow (``sin theta_i2`` for 2-link arms) falls below it.
    raise_on_failure : bool
        Raise `SimulationError` when the run stops early (default); False returns the partial
        result with ``success=False``.
    attrs : dict, optional
        Extra entries for ``result.attrs``.
    store : bool
        False keeps no samples at all: the result has only `metrics`, and memory does not grow
        with the duration.
    metrics : bool
        Accumulate the metrics (:func:`coopdyn.metrics.metric_names`) in the compiled loop at
        every control period, whatever is recorded; False skips them (faster when recording
        sparsely).
    source : str or path, optional
        The scenario file the arguments come from (`run_scenario` gives it): an invalid argument
        is then refused naming the file too.

    Returns
    -------
    RunResult
        Signals time first (:data:`RUN_SIGNALS`), e.g. ``pose`` (T, 3), ``f_grasp`` (T, n, 2) [N],
        ``internal`` (T, ni) [N, N m]; ``metrics``; ``attrs``.

    Raises
    ------
    StateError
        An argument is invalid (the message names it), e.g. an unstable tension-loop gain with
        rigid grasps.
    SimulationError
        The run diverged or hit a singularity; ``.result`` holds the partial result.

    See Also
    --------
    run_scenario : the same from a scenario file.

    Examples
    --------
    >>> import coopdyn
    >>> system = coopdyn.load_system()
    >>> r = coopdyn.run(system, "mic", duration=0.1, path={"L": 0.0, "A": 0.0}, obstacle={"enabled": False})
    >>> r.success, r.pose.shape, r.f_grasp.shape
    (True, (101, 3), (101, 3, 2))
    """
    plan = plan_run(system, controller, duration=duration, dt=dt, control_dt=control_dt, grasps=grasps,
                    gains=gains, internal=internal, params=params, path=path, obstacle=obstacle, obstacles=obstacles,
                    contact_points=contact_points, initial=initial, wrench=wrench,
                    record_every=record_every, sing_tol=sing_tol, attrs=attrs, source=source)
    return execute(plan, store=store, raise_on_failure=raise_on_failure, metrics=metrics)


def execute(plan: RunPlan, *, store: bool = True, raise_on_failure: bool = True, metrics: bool = True,
            sens=None) -> RunResult:
    """Run a RunPlan with the scalar compiled loop (metrics=False: no metrics, see run; sens: the
    forward sensitivities' cd_sens_t structure of coopdyn.sensitivity, or None)."""
    system, law = plan.system, plan.law
    nrec_row = sum(sz for _, sz in law.record_layout(system))
    n_rec = record_rows(plan) if store else 1
    rec = np.zeros((n_rec, nrec_row))
    rec_t = np.zeros(n_rec)
    sat_time = np.zeros(system.nj)
    y_final = np.zeros_like(plan.y0)
    info = np.zeros(4, dtype=np.int64)
    metrics_out = np.full(len(system.manifest["metric_names"]), np.nan)
    f = run_loop(system, plan.mode)
    f({"law.nlp": len(law.params), "rows": n_rec, "nrec": nrec_row, "ntask": plan.pp.size},
      law=law.c_law(), y0=plan.y0, qref0=plan.qref, p=system.params, lp=plan.lp, sched=plan.sched, task_data=plan.pp,
      wp=plan.wp, w_ext=plan.w, tau_max=system.torque_limits, dt=plan.dt, n_steps=plan.n_steps, n_sub=plan.n_sub,
      every=plan.record_every, sing_tol=plan.sing_tol, measure_forces=plan.measure,
      rec_t=rec_t, rec=rec if store else None, sat_time=sat_time, y_final=y_final, info=info, mpar=plan.mpar,
      metrics=metrics_out if metrics else None, sens=sens)
    return finish(plan, rec_t if store else None, rec if store else None, info, sat_time,
                  metrics_out if metrics else None, y_final, raise_on_failure=raise_on_failure)


def run_loop(system, mode: str) -> Loop:
    """The bound scalar control loop of a mode (`coopdyn.loops.Loop`), cached on the system."""
    loops = system._shared.setdefault("run_loops", {})
    if mode not in loops:
        loops[mode] = Loop(system.kernels(mode)["_lib"], system.manifest["modes"][mode]["run"])
    return loops[mode]


def metrics_of(system, metrics, success: bool) -> dict:
    """{name: value} of the compiled loop's metric vector (manifest metric_names) plus `stable`."""
    out = dict(zip(system.manifest["metric_names"], np.asarray(metrics, dtype=float).tolist()))
    out["stable"] = stability(out, success)
    return out


def finish(plan: RunPlan, rec_t, rec, info, sat_time, metrics, y_final, *,
           raise_on_failure: bool = True) -> RunResult:
    """The RunResult of a finished compiled run: rec_t (R,) and rec (R, NREC) as the loop wrote
    them (None when nothing was stored; the signals are views into them, so give each run its
    own), info (4,), sat_time (n_joints,), metrics (NMET,) or None, y_final (2 nz,)."""
    system, n = plan.system, plan.system.n_arms
    layout = plan.law.record_layout(system)
    r, status, arm, k = (int(v) for v in info)
    if rec is None:
        r, rec, rec_t = 0, np.zeros((0, sum(sz for _, sz in layout))), np.zeros(0)
    sig = {"t": rec_t[:r]}
    off = 0
    welds = system.nw != 2 * n
    shapes = {"ee_pos": (n, 2), "ee_pos_des": (n, 2), "f_grasp": (n, 2)}
    if system.n_pairs is not None:  # contact pairs: one force, point and depth per pair
        c = system.n_pairs
        shapes.update({"f_contact": (c, 2), "contact_point": (c, 2), "penetration": (c,)})
    for nm, sz in layout:
        block = rec[:r, off:off + sz]  # views: no second copy of the record
        off += sz
        if nm == "f_grasp" and welds:  # stacked wrenches: 2 per point grasp, 3 per weld
            sig["grasp_wrenches"] = system.wrench_rows(block)
            sig[nm] = sig["grasp_wrenches"][:, :, :2]
            continue
        sig[nm] = block.reshape((r,) + shapes[nm]) if nm in shapes else (block[:, 0] if sz == 1 else block)
    sig["pose"] = sig["q"][:, -3:]
    sat_time = np.array(sat_time, dtype=float)
    res = RunResult(sig, attrs={**plan.attrs, "saturation_time": sat_time.tolist(),
                                "signal_shapes": {nm: list(v.shape[1:]) for nm, v in sig.items()}})
    res.signals["saturation_time"] = sat_time
    res.signals["y_final"] = np.array(y_final, dtype=float)
    if metrics is not None:
        res.metrics.update(metrics_of(system, metrics, status == 0))
    if status:
        where = f" (arm {arm + 1})" if arm >= 0 else ""
        if arm >= 0 and status in (2, 3):
            dep = ", ".join(system.coordinate_names[system.joint_offsets[arm] + j]
                            for j in system.spec.arms[arm].dependent_joints)
            where = f" (arm {arm + 1}, recovered joints {dep})"
        res.success = False
        res.message = (f"stopped at t = {k * plan.dt:.6g} s (step {k}){where}: {STATUS[status]}; {r} samples kept")
        res.attrs["stopped_at"] = k * plan.dt
        if raise_on_failure:
            raise SimulationError(res.message, res)
    return res
