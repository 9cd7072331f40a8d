"""Closed-loop runs: a controller (MIC, AOC, OIC or a law file) drives the plant along its task,
optionally into walls, entirely in compiled code (`<system>_<mode>_law_run`).

`run` reads like the stages it calls, each in its own module:

1. plan (`coopdyn.loop.plan.plan_run`): the arguments validated into a `RunPlan`;
2. bind (`coopdyn.loop.execute.run_loop`): the compiled loop of the grasp mode, bound once;
3. execute (`coopdyn.loop.execute.execute`): the whole run in one call into C;
4. record (`coopdyn.loop.record.finish`): the loop's buffers as one `RunResult`.

Batches (`coopdyn.rollout`) plan each member the same way and execute them together. Laws, gains
and the choices the paper leaves open: docs/controllers.md.
"""
from __future__ import annotations

from .environment import WALL_NAMES, wall_enabled, wall_params  # noqa: F401  (coopdyn.control's names)
from .execute import execute, run_loop  # noqa: F401
from .plan import (CONTROLLERS, DEFAULT_GAINS, DEFAULT_NULL_GAINS, GAIN_NAMES, INTERNAL_NAMES,  # noqa: F401
                   PATH_NAMES, RunPlan, check_path, controls, law_inputs, path_params, plan_run, record_rows)
from .record import finish, metrics_of  # noqa: F401
from .result import RUN_FINALS, RUN_SIGNALS, RunResult  # noqa: F401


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
