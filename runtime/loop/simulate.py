"""Fixed-step RK4 simulation of a cooperative system.

The fast path runs the whole time loop in compiled code (the generated `<system>_<mode>_simulate`),
with torques from a joint PD law that holds a configuration (the initial one by default):
    tau = tau_bias + kp (q_hold - q) - kd qd, clipped to the torque limits, held over each step.
The callback path calls a Python function `torques(t, q, qd) -> tau` every step and advances a
one-member coopdyn.Stepper (docs/stepper.md): its trajectory equals the compiled loop's bit for bit
when the callback returns the same torques.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

from ..core.errors import SimulationError, StateError
from ..model.loops import SINGULAR_SIN, STATUS
from .result import SimulationResult

DEFAULT_KP = 400.0   # N m / rad
DEFAULT_KD = 40.0    # N m s / rad



def _arr(x, n, name):
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.size == 1:
        a = np.full(n, float(a[0]))
    if a.size != n:
        raise StateError(f"argument '{name}': expected a scalar or {n} values, got shape {np.shape(x)}")
    return np.ascontiguousarray(a)


def simulate(system, duration: float = 10.0, dt: float = 1e-3, *, torques=None, grasps=None,
             initial=None, wrench=None, kp=None, kd=None, tau_bias=None,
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
        ``tau`` (n_joints,) [N m]: Python runs every step on a one-member Stepper, about 3.5 us
        per step plus the callback's own time (one `make bench` run; a numpy joint PD callback
        gives about 5.5 us).
    grasps : str or sequence of str, optional
        ``"rigid"``/``"flexible"`` per arm or a string like ``"RFR"``; default the file's.
    initial : (ndarray, ndarray), optional
        ``(q, qd)``, shapes (nq,) and (nv,) (planar both n_joints + 3; spatial n_joints + 7 and
        n_joints + 6), consistent with the rigid grasps; default ``system.initial_state()``.
    wrench : array_like, shape (wrench_size,), optional
        Constant external wrench on the object at its centre of mass, world frame (default
        zeros): planar (fx [N], fy [N], mz [N m]), spatial (fx, fy, fz [N], mx, my, mz [N m]).
    kp, kd : float or ndarray of shape (n_joints,), optional
        Joint PD stiffness [N m/rad] and damping [N m s/rad]. Default: planar systems 400 and
        40 on every joint; spatial systems each joint's own, scaled by its inertia and by dt
        (`SpatialSystem.default_pd_gains(dt)`).
    tau_bias : float or ndarray of shape (n_joints,), optional
        Constant torque added to the PD's [N m]. Default: planar 0; spatial the holding torques
        at the initial state (`SpatialSystem.holding_torques`: gravity compensation), so the PD
        holds the start instead of sagging under the load.
    q_hold : ndarray of shape (n_joints,), optional
        Joint angles the PD holds [rad]; default the initial ones.
    record_every : int
        Keep every k-th sample (and the last).
    sing_tol : float
        Planar: stop when the absolute sine of a rigid arm's recovered elbow falls below it.
        Spatial: stop when the smallest QR pivot of a rigid arm's dependent Jacobian (an upper
        bound of its smallest singular value) falls below it.
    clip_torques : bool
        Clip the callback's torques to the system's limits (the PD's always are).
    raise_on_failure : bool
        Raise `SimulationError` when the run stops early (default), else return the partial
        result with ``success=False``.

    Returns
    -------
    SimulationResult
        Signals time first: ``t`` (T,) [s], ``q`` (T, nq), ``qd`` and ``qdd`` (T, nv), ``tau``
        (T, n_joints), ``f_grasp`` (T, n, force_size) [N], ``grasp_wrenches`` (T, n, wrench_size)
        [N, N m], ``internal`` (T, n_internal) [N, N m], ``energy`` (T,) [J], ``power`` (T,)
        [W], ``constraint_residual`` (T,) [m or rad: the rigid grasps' largest], ``grasp_gap``
        (T, n) [m] (planar: force 2, wrench 3; spatial: 3 and 6).

    Raises
    ------
    StateError
        An argument is invalid (the message names it).
    SimulationError
        The run diverged or hit a singularity (the message names the time, the arm and its
        recovered joints); ``.result`` holds the partial result.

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
    nj = system.nj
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
    ws = system.layout.wrench_size
    w = _arr(np.zeros(ws) if wrench is None else wrench, ws, "wrench")
    attrs = {
        "system": system.name, "grasps": mode, "dt": dt, "duration": duration,
        "record_every": record_every, "integrator": ("RKMK4 (RK4 with the orientation on SO(3))" if system.layout.family == "spatial" else "RK4")
                      + ", torques held over each step",
        "params": system.param_dict(), "inputs_hash": system.inputs_hash,
        "spec_hash": system.spec.content_hash(),
        "coordinate_names": list(system.coordinate_names),
        "links": [[i + 1, j + 1] for i, j in system.links], "wrench": w.tolist(),
        "welds": [i + 1 for i, a in enumerate(system.spec.arms) if a.grasp.kind == "weld"],
        "torque_limits": system.torque_limits.tolist(), "spec": system.spec.to_dict(),
        "q0": q0.tolist(), "qd0": qd0.tolist(),
    }
    if torques is None:
        if kp is None or kd is None:
            kp0, kd0 = system.default_pd_gains(dt) if hasattr(system, "default_pd_gains") else (DEFAULT_KP, DEFAULT_KD)
            kp, kd = kp0 if kp is None else kp, kd0 if kd is None else kd
        kp_, kd_ = _arr(kp, nj, "kp"), _arr(kd, nj, "kd")
        if tau_bias is None:  # spatial: gravity compensation at the start; planar: none
            tau_bias = system.holding_torques(q0) if hasattr(system, "holding_torques") else 0.0
        tb = _arr(tau_bias, nj, "tau_bias")
        qh = _arr(q0[:nj] if q_hold is None else q_hold, nj, "q_hold")
        attrs["controller"] = {"type": "joint PD", "kp": kp_.tolist(), "kd": kd_.tolist(),
                               "tau_bias": tb.tolist(), "q_hold": qh.tolist()}
        sig, info, y_last = _run_compiled(system, mode, y0, q0, w, tb, kp_, kd_, qh, dt, n_steps,
                                          record_every, sing_tol)
    else:
        attrs["controller"] = {"type": "python callback", "name": getattr(torques, "__name__", "torques"),
                               "clipped": bool(clip_torques)}
        sig, info, y_last = _run_python(system, mode, (q0, qd0), w, torques, dt, n_steps, record_every, sing_tol,
                                        clip_torques)
    nrec, status, arm, k = info[:4]
    cause = info[4] if len(info) > 4 else None
    fail = info[5] if len(info) > 5 else None
    res = SimulationResult(**sig, attrs=attrs)
    if status:
        t_stop = k * dt
        where = ""
        if arm >= 0:
            a = system.spec.arms[arm]
            dep = ", ".join(system.coordinate_names[system.joint_offsets[arm] + j] for j in a.dependent_joints)
            where = f" (arm {arm + 1}, recovered joints {dep})" if status in (2, 3) else f" (arm {arm + 1})"
        res.success = False
        why = getattr(system, "STATUS", STATUS)[status] if status != 4 else f"the torques callback raised {cause!r}"
        if fail is not None and status in (2, 3):
            why += f" ({'pivot' if status == 2 else 'residual'} {fail[0]:.3e})"
        res.message = (f"stopped at t = {t_stop:.6g} s (step {k}){where}: {why}; "
                       f"{nrec} samples up to t = {res.t[-1] if nrec else 0:.6g} s kept")
        attrs["stopped_at"] = t_stop
        attrs["failed_arm"] = arm + 1 if arm >= 0 else None
        attrs["y_last"] = y_last.tolist()
        if raise_on_failure:
            raise SimulationError(res.message, res) from cause
    return res


def _buffers(system, nrec):
    n, nq, nv, ni = system.n_arms, system.nq, system.nv, system.layout.n_internal
    return {"t": np.zeros(nrec), "q": np.zeros((nrec, nq)), "qd": np.zeros((nrec, nv)),
            "qdd": np.zeros((nrec, nv)), "tau": np.zeros((nrec, system.nj)),
            "f_grasp": np.zeros((nrec, system.nw)), "internal": np.zeros((nrec, ni)),
            "constraint_residual": np.zeros(nrec), "energy": np.zeros(nrec), "power": np.zeros(nrec),
            "grasp_gap": np.zeros((nrec, n))}


def _trim(b, r, system):
    out = {k: v[:r].copy() for k, v in b.items()}
    wr = system.wrench_rows(out["f_grasp"])  # the kernels write the stacked wrenches (nw per row)
    out["grasp_wrenches"] = wr
    out["f_grasp"] = wr[:, :, :system.layout.force_size].copy()
    return out


def _run_compiled(system, mode, y0, q0, w, tb, kp, kd, qh, dt, n_steps, every, sing_tol):
    nrec = n_steps // every + 2
    b = _buffers(system, nrec)
    y_final = np.zeros_like(y0)
    info = np.zeros(4, dtype=np.int64)
    loops = system._shared.setdefault("simulate_loops", {})
    if mode not in loops:  # bound once from the manifest's argument description (coopdyn.loops)
        from ..model.loops import Loop
        loops[mode] = Loop(system.kernels(mode)["_lib"], system.manifest["modes"][mode]["simulate_loop"])
    C = lambda a: np.ascontiguousarray(a, dtype=float)  # noqa: E731
    # a spatial loop also reports the pivot or residual that stopped it and when (fail)
    extra = {"fail": np.zeros(2)} if any(x[0] == "fail" for x in system.manifest["modes"][mode]["simulate_loop"]["args"]) else {}
    loops[mode]({"rows": nrec}, y0=C(y0), qref0=C(q0[:system.nj]), p=system.params, w_ext=C(w), tau_bias=C(tb),
                kp=C(kp), kd=C(kd), q_hold=C(qh), tau_max=system.torque_limits, dt=dt, n_steps=n_steps,
                every=every, sing_tol=sing_tol, rec_t=b["t"], rec_q=b["q"], rec_qd=b["qd"], rec_qdd=b["qdd"],
                rec_tau=b["tau"], rec_f=b["f_grasp"], rec_int=b["internal"], rec_res=b["constraint_residual"],
                rec_energy=b["energy"], rec_power=b["power"], rec_gap=b["grasp_gap"], y_final=y_final, info=info,
                **extra)
    return _trim(b, int(info[0]), system), [int(v) for v in info] + [None, extra.get("fail")], y_final


# outputs kernel (<sys>_<mode>_outputs) output name -> SimulationResult signal
_OUTPUT_SIGNAL = {"f": "f_grasp", "t": "internal", "residual": "constraint_residual", "gap": "grasp_gap"}


def _run_python(system, mode, initial, w, torques, dt, n_steps, every, sing_tol, clip):
    """The callback loop on a one-member Stepper: per step one Python call of `torques` and one
    ctypes call that clips, records (outputs kernel, into the buffers' row) and takes the RK4 step."""
    if hasattr(system, "python_loop"):  # a family with its own callback loop (spatial)
        return system.python_loop(mode, initial, w, torques, dt, n_steps, every, sing_tol, clip)
    from .stepper import Stepper
    nrec = n_steps // every + 2
    sim = Stepper(system, grasps=mode, dt=dt, initial=initial, wrench=w,
                  sing_tol=sing_tol, clip_torques=clip, engine="scalar")
    out_entry = next(e for e in system.manifest["kernels"] if e["name"] == f"{system._kname}_{mode}_outputs")
    names = [_OUTPUT_SIGNAL.get(a["name"], a["name"]) for a in out_entry["outputs"]]  # in the kernel's order
    sizes = [a["size"] for a in out_entry["outputs"]]
    nout = sum(sizes)
    rows = np.zeros((nrec, nout + sim.nt + 1))  # the stepper's record row: outputs, tau, t
    base, row_bytes = rows.__array_interface__["data"][0], rows.strides[0]
    f_step, ctx = sim._f_step, sim._ctx_p
    q, qd, action = sim.q[0], sim.qd[0], sim.action[0]
    r = status = 0
    arm = -1
    failure = None
    k = 0
    if sim.failed[0]:
        status, arm = int(sim._status[0]), int(sim._buf["bad"][0])
    else:
        for k in range(n_steps + 1):
            t = k * dt
            try:
                tau = torques(t, q.copy(), qd.copy())
            except Exception as e:  # the user's code: keep what was computed, report where it failed
                status, failure = 4, e
                break
            try:
                action[...] = tau
            except (ValueError, TypeError):
                try:
                    a = np.asarray(tau, dtype=float).reshape(-1)  # e.g. (NT, 1): accepted as before
                except (ValueError, TypeError):
                    a = np.zeros(0)
                if a.size != sim.nt:
                    status, failure = 4, StateError(f"the torques callback returned {tau!r} at t = {t}: "
                                                    f"expected {sim.nt} finite values")
                    break
                action[...] = a
            rec_now = k % every == 0 or k == n_steps
            if f_step(ctx, base + r * row_bytes if rec_now else None, k != n_steps):
                st = int(sim._status[0])
                if st == 5:  # non-finite torques from the callback: refused before recording
                    status, failure = 4, StateError(f"the torques callback returned {tau!r} at t = {t}: "
                                                    f"expected {sim.nt} finite values")
                    break
                r += rec_now
                status, arm, k = st, int(sim._buf["bad"][0]), int(sim._k[0])
                break
            r += rec_now
    b = {"t": rows[:r, -1], "tau": rows[:r, nout:nout + sim.nt]}
    shapes = _buffers(system, 0)
    off = 0
    for name, size in zip(names, sizes):
        if name in shapes:
            b[name] = rows[:r, off:off + size].reshape((r,) + shapes[name].shape[1:])
        off += size
    return _trim(b, r, system), [r, status, arm, k, failure], sim._buf["y"][0].copy()
