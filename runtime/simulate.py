"""Fixed-step RK4 simulation of a cooperative system.

The fast path runs the whole time loop in compiled code (the generated `<system>_<mode>_simulate`),
with torques from a joint PD law that holds a configuration (the initial one by default):
    tau = tau_bias + kp (q_hold - q) - kd qd, clipped to the torque limits, held over each step.
The slow path calls a Python function `torques(t, q, qd) -> tau` every step.
"""
from __future__ import annotations

import ctypes
import math
import numbers

import numpy as np

from .errors import SimulationError, StateError
from .result import SimulationResult
from .spec import SINGULAR_SIN

DEFAULT_KP = 400.0   # N m / rad
DEFAULT_KD = 40.0    # N m s / rad
_dp = ctypes.POINTER(ctypes.c_double)
STATUS = {1: "the state became NaN or Inf (the integration diverged)",
          2: "a rigid arm reached its elbow singularity (|sin theta_i2| below sing_tol, or the step "
             "diverged with the arm nearly stretched or folded)",
          3: "a rigid grasp point left the reach of its arm"}


def _arr(x, n, name):
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.size == 1:
        a = np.full(n, float(a[0]))
    if a.size != n:
        raise StateError(f"argument '{name}': expected a scalar or {n} values, got shape {np.shape(x)}")
    return np.ascontiguousarray(a)


def simulate(system, duration: float = 10.0, dt: float = 1e-3, *, torques=None, grasps=None,
             initial=None, wrench=(0.0, 0.0, 0.0), kp=DEFAULT_KP, kd=DEFAULT_KD, tau_bias=0.0,
             q_hold=None, record_every: int = 1, sing_tol: float = SINGULAR_SIN, clip_torques: bool = True,
             raise_on_failure: bool = True) -> SimulationResult:
    """Simulate a system for `duration` s with RK4 steps of `dt` s (no task controller).

    Parameters
    ----------
    system : System
        A loaded system (`load_system`).
    duration, dt : float
        Simulated time and step [s].
    torques : callable, optional
        None for the built-in joint PD (compiled loop), or ``torques(t, q, qd) -> tau`` with
        ``tau`` (2n,) [N m] (slow path: Python runs every step).
    grasps : str or sequence of str, optional
        ``"rigid"``/``"flexible"`` per arm or a string like ``"RFR"``; default the file's.
    initial : (ndarray, ndarray), optional
        ``(q, qd)``, each (2n+3,), consistent with the rigid grasps; default
        ``system.initial_state()``.
    wrench : (float, float, float)
        Constant external wrench (fx [N], fy [N], mz [N m]) on the object, world frame.
    kp, kd : float or ndarray of shape (2n,)
        Joint PD stiffness [N m/rad] and damping [N m s/rad].
    tau_bias : float or ndarray of shape (2n,)
        Constant torque added to the PD's [N m].
    q_hold : ndarray of shape (2n,), optional
        Joint angles the PD holds [rad]; default the initial ones.
    record_every : int
        Keep every k-th sample (and the last).
    sing_tol : float
        Stop when ``|sin theta_i2|`` of a rigid arm falls below it.
    clip_torques : bool
        Clip the callback's torques to the system's limits (the PD's always are).
    raise_on_failure : bool
        Raise `SimulationError` when the run stops early (default), else return the partial
        result with ``success=False``.

    Returns
    -------
    SimulationResult
        Signals time first: ``t`` (T,) [s], ``q`` (T, 2n+3), ``f_grasp`` (T, n, 2) [N],
        ``internal`` (T, 2n-3) [N], ``energy`` (T,) [J], ...

    Raises
    ------
    StateError
        An argument is invalid (the message names it).
    SimulationError
        The run diverged or hit a singularity; ``.result`` holds the partial result.

    Examples
    --------
    >>> import coopdyn
    >>> system = coopdyn.load_system()
    >>> q0, _ = system.initial_state()
    >>> start = system.consistent_state(q0[-3:], (0.05, 0.0, 0.1))   # the object moving
    >>> r = coopdyn.simulate(system, duration=0.5, dt=1e-3, initial=start)
    >>> r.q.shape, r.f_grasp.shape, bool(r.constraint_residual.max() < 1e-9)
    ((501, 9), (501, 3, 2), True)
    """
    n = system.n_arms
    mode = system.mode(grasps)
    if not (isinstance(duration, numbers.Real) and duration > 0 and math.isfinite(duration)):
        raise StateError(f"argument 'duration': expected a positive number of seconds, got {duration!r}")
    if not (isinstance(dt, numbers.Real) and 0 < dt <= duration):
        raise StateError(f"argument 'dt': expected 0 < dt <= duration, got {dt!r}")
    if not (isinstance(record_every, numbers.Integral) and record_every >= 1):
        raise StateError(f"argument 'record_every': expected an integer >= 1, got {record_every!r}")
    duration, dt, record_every = float(duration), float(dt), int(record_every)
    n_steps = int(round(duration / dt))
    if abs(n_steps * dt - duration) > 1e-9 * max(1.0, duration):
        raise StateError(f"argument 'duration': {duration} s is not a whole number of steps of dt = {dt} s")
    q0, qd0 = system.initial_state() if initial is None else initial
    q0, qd0 = system.check_state(q0, qd0, mode, 1e-6)
    y0 = np.ascontiguousarray(system.to_minimal(q0, qd0, mode))
    w = _arr(wrench, 3, "wrench")
    attrs = {
        "system": system.name, "grasps": mode, "dt": dt, "duration": duration,
        "record_every": record_every, "integrator": "RK4, torques held over each step",
        "params": system.param_dict(), "inputs_hash": system.inputs_hash,
        "spec_hash": system.spec.content_hash(),
        "coordinate_names": list(system.coordinate_names),
        "links": [[i + 1, j + 1] for i, j in system.links], "wrench": w.tolist(),
        "torque_limits": system.torque_limits.tolist(), "spec": system.spec.to_dict(),
        "q0": q0.tolist(), "qd0": qd0.tolist(),
    }
    if torques is None:
        kp_, kd_ = _arr(kp, 2 * n, "kp"), _arr(kd, 2 * n, "kd")
        tb = _arr(tau_bias, 2 * n, "tau_bias")
        qh = _arr(q0[:2 * n] if q_hold is None else q_hold, 2 * n, "q_hold")
        attrs["controller"] = {"type": "joint PD", "kp": kp_.tolist(), "kd": kd_.tolist(),
                               "tau_bias": tb.tolist(), "q_hold": qh.tolist()}
        sig, info, y_last = _run_compiled(system, mode, y0, q0, w, tb, kp_, kd_, qh, dt, n_steps,
                                          record_every, sing_tol)
    else:
        attrs["controller"] = {"type": "python callback", "name": getattr(torques, "__name__", "torques"),
                               "clipped": bool(clip_torques)}
        sig, info, y_last = _run_python(system, mode, y0, q0, w, torques, dt, n_steps, record_every, sing_tol,
                                        clip_torques)
    nrec, status, arm, k = info[:4]
    cause = info[4] if len(info) > 4 else None
    res = SimulationResult(**sig, attrs=attrs)
    if status:
        t_stop = k * dt
        where = f" (arm {arm + 1})" if arm >= 0 else ""
        res.success = False
        why = STATUS[status] if status != 4 else f"the torques callback raised {cause!r}"
        res.message = (f"stopped at t = {t_stop:.6g} s (step {k}){where}: {why}; "
                       f"{nrec} samples up to t = {res.t[-1] if nrec else 0:.6g} s kept")
        attrs["stopped_at"] = t_stop
        attrs["failed_arm"] = arm + 1 if arm >= 0 else None
        attrs["y_last"] = y_last.tolist()
        if raise_on_failure:
            raise SimulationError(res.message, res) from cause
    return res


def _buffers(n, nq, nl, nrec):
    return {"t": np.zeros(nrec), "q": np.zeros((nrec, nq)), "qd": np.zeros((nrec, nq)),
            "qdd": np.zeros((nrec, nq)), "tau": np.zeros((nrec, 2 * n)),
            "f_grasp": np.zeros((nrec, n, 2)), "internal": np.zeros((nrec, nl)),
            "constraint_residual": np.zeros(nrec), "energy": np.zeros(nrec), "power": np.zeros(nrec),
            "grasp_gap": np.zeros((nrec, n))}


def _trim(b, r):
    return {k: v[:r].copy() for k, v in b.items()}


def _run_compiled(system, mode, y0, q0, w, tb, kp, kd, qh, dt, n_steps, every, sing_tol):
    n, nq, nl = system.n_arms, system.nq, len(system.links)
    nrec = n_steps // every + 2
    b = _buffers(n, nq, nl, nrec)
    y_final = np.zeros_like(y0)
    info = np.zeros(4, dtype=np.int64)
    f = system.c_function(mode, "simulate")
    f.restype = ctypes.c_int
    P = lambda a: np.ascontiguousarray(a).ctypes.data_as(_dp)  # noqa: E731
    qref = np.ascontiguousarray(q0[:2 * n])
    f(P(y0), P(qref), P(system.params), P(w), P(tb), P(kp), P(kd), P(qh), P(system.torque_limits),
      ctypes.c_double(dt), ctypes.c_longlong(n_steps), ctypes.c_longlong(every), ctypes.c_double(sing_tol),
      P(b["t"]), P(b["q"]), P(b["qd"]), P(b["qdd"]), P(b["tau"]), P(b["f_grasp"]),
      P(b["internal"]), P(b["constraint_residual"]), P(b["energy"]), P(b["power"]),
      P(b["grasp_gap"]), P(y_final), info.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)))
    return _trim(b, int(info[0])), [int(v) for v in info], y_final


def _run_python(system, mode, y0, q0, w, torques, dt, n_steps, every, sing_tol, clip):
    n, nq, nl = system.n_arms, system.nq, len(system.links)
    ks = system.kernels(mode)
    p = system.params
    lim = system.torque_limits
    b = _buffers(n, nq, nl, n_steps // every + 2)
    y, qref = y0.copy(), q0[:2 * n].copy()
    r = status = 0
    arm = -1
    rigid = [m == "R" for m in mode]
    failure = [None]
    k = 0
    for k in range(n_steps + 1):
        q, qd, s2 = ks["state"](y, qref, p)
        for i in range(n):
            if rigid[i] and (np.isnan(s2[i]) or abs(s2[i]) < sing_tol):
                status, arm = (3 if np.isnan(s2[i]) else 2), i
                break
        if not status and not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            status = 1
        if status:
            break
        qref = q[:2 * n].copy()
        t = k * dt
        try:
            tau = np.asarray(torques(t, q.copy(), qd.copy()), dtype=float).reshape(-1)
            if tau.size != 2 * n or not np.all(np.isfinite(tau)):
                raise StateError(f"the torques callback returned {tau!r} at t = {t}: expected {2 * n} finite values")
        except Exception as e:  # the user's code: keep what was computed, report where it failed
            status, failure[0] = 4, e
            break
        if clip:
            tau = np.clip(tau, -lim, lim)
        if k % every == 0 or k == n_steps:
            o = ks["outputs"](y, qref, tau, w, p)
            for name, val in zip(("q", "qd", "qdd", "f_grasp", "internal", "constraint_residual",
                                  "energy", "power", "grasp_gap"), o):
                b[name][r] = val.reshape(b[name].shape[1:])
            b["t"][r] = t
            b["tau"][r] = tau
            r += 1
        if k == n_steps:
            break
        y_new = ks["step"](y, tau, w, p, [dt])[0]
        if not np.all(np.isfinite(y_new)):
            status = 1
            near = [(abs(s2[i]), i) for i in range(n) if rigid[i] and abs(s2[i]) < 0.05]
            if near:
                status, arm = 2, min(near)[1]
            break
        y = y_new
    return _trim(b, r), [r, status, arm, k, failure[0]], y
