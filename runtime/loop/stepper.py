"""`Stepper`: a cooperative system held in compiled buffers and advanced one control period per
call, for one member or a batch (Python in the loop at C speed; docs/stepper.md).

    sim = coopdyn.Stepper(system, dt=1e-3, substeps=1, n=256)
    sim.step(tau)                # tau (NT,) or (n, NT) N m, held over substeps RK4 steps of dt
    sim.q, sim.qd, sim.t         # views of the state buffers: (n, nq), (n, nq), (n,)
    sim.observe(["ee_pos", "f_grasp"])   # {name: (n, ...) view}, filled at the current state
    sim.status                   # per member: "running" or why it stopped (it is then frozen)
    coopdyn.Stepper(system, obstacles=walls, contact_points=points)   # walls as coopdyn.run takes them

Every member does exactly what the compiled loop of `coopdyn.simulate` does per time step (same
kernels in the same order, -ffp-contract=off, coopdyn's own sin/cos), so with the same held
torques its trajectory equals that loop's bit for bit, and a batch member equals a single
stepper bit for bit (the SIMD lanes are the scalar kernels printed over lanes). With walls and
contact points it runs the kernels of the contact pairs that `coopdyn.run` runs, so replaying a
controlled run's applied torques reproduces its states and contact forces bit for bit.
"""
from __future__ import annotations

import ctypes
import numbers
import warnings

import numpy as np

from . import environment
from ..core.errors import KernelError, StateError
from ..model.loops import SINGULAR_SIN, STATUS as SIM_STATUS

_c = ctypes
_LL, _D, _VP = _c.c_longlong, _c.c_double, _c.c_void_p
ENGINES = ("auto", "scalar", "simd")
STATUS = {**SIM_STATUS, 5: "a commanded torque was NaN or Inf"}  # the compiled loops' wording


class _NotGiven:
    """Default of Stepper's `obstacle`: only when it is not given does a list of legacy tables in
    `obstacles` keep its old per-member reading (`_legacy_per_member`)."""

    def __repr__(self):
        return "<not given>"


_UNSET = _NotGiven()
# Fields of <pre>_stepper_t (derive/codegen/templates/stepper.h), in order.
_ARRAYS = ("t", "y", "qref", "q", "qd", "s2", "tau_in", "tau", "tau_max", "w_ext", "p", "wp")
_INTS = ("status", "bad", "k")
V_EPS_COL = environment.PAIR_PARAMS.index("v_eps")  # of each pair's N_PAIR wall values


class _Ctx(_c.Structure):
    _fields_ = ([("n_mem", _LL), ("n_sub", _LL), ("clip", _LL), ("dt", _D), ("sing_tol", _D)]
                + [(nm, _VP) for nm in _ARRAYS + _INTS])


def _addr(a: np.ndarray) -> int:
    return a.__array_interface__["data"][0]


class Stepper:
    """`n` members of one system, advanced by `step(tau)` one control period at a time.

    Parameters
    ----------
    system : coopdyn.System
        The plant (its parameters are every member's start values; see `set_params`).
    grasps : str or sequence, optional
        Grasp mode ('rigid'/'flexible' per arm or a string like "RFR"); default the system file's.
    dt : float
        RK4 step, s. One `step` call covers ``substeps * dt`` seconds.
    substeps : int
        RK4 steps per `step` call, the torques held over all of them (zero-order hold).
    n : int
        Number of members (batch size). n > 1 runs on the SIMD lanes by default.
    initial : (q0, qd0), optional
        Full coordinates, each (nq,) or (n, nq) [rad, m; rad/s, m/s], consistent with the rigid
        grasps (to 1e-6); default ``system.initial_state()``.
    obstacles : list of dict, optional
        The walls of a scenario's ``[[obstacles]]`` tables, met by every member, exactly as
        `coopdyn.run` takes them (normal, point [m], stiffness [N/m], damping [N s/m], optional
        Coulomb friction mu and its regularisation v_eps [m/s], enabled, and without
        `contact_points` each wall's own contact_point(s); docs/contacts.md). Every
        (wall, contact point) pair is a penalty contact, its force inside every RK4 stage; the
        stepper then runs on the system's kernels for that many pairs (``System.with_contacts``,
        generated on first use). A single dict is the legacy ``[obstacle]`` table, as `obstacle`.
        None: no wall. Before ``[[obstacles]]`` a list of `n` legacy tables here meant one wall
        per member: given so (n > 1, only legacy keys, neither `obstacle` nor `contact_points`
        given) it still does, with a FutureWarning; spell it ``obstacle=[...]``.
    obstacle : dict or sequence of dicts, optional
        The legacy ``[obstacle]`` table (normal, point, contact_point, stiffness, damping,
        enabled: one frictionless wall on the system's own kernels), one for all members or a
        sequence of `n`, one per member (None or a disabled table: no wall for that member).
        Refused together with `obstacles` or `contact_points` when enabled, as in `coopdyn.run`.
    contact_points : sequence of (float, float), optional
        The object's points [m] (object frame) that meet every wall of `obstacles`, as in
        `coopdyn.run`.
    wrench : array_like, shape (3,) or (n, 3)
        Constant external wrench (fx, fy, mz) on the object [N, N m]; also `sim.wrench`.
    sing_tol : float
        A member stops when the absolute sine of a rigid arm's recovered elbow (``sin theta_i2`` for a 2-link arm) falls below it.
    clip_torques : bool
        Clip torques to the system's limits (default) before they are applied.
    engine : {"auto", "scalar", "simd"}
        "scalar" steps members one by one, "simd" CD_LANES at a time; "auto": scalar for n = 1.

    Attributes
    ----------
    q, qd : ndarray, shape (n, nq)
        Views of the current full coordinates and velocities (read them, do not write them).
    t : ndarray, shape (n,)
        Time of each member, s (a frozen member's stops).
    tau : ndarray, shape (n, NT)
        Torques applied in the last step (after clipping), N m.
    action : ndarray, shape (n, NT)
        The command buffer: ``step()`` without an argument applies what is in it.
    wrench : ndarray, shape (n, 3)
        External wrench per member (writable), N, N m.
    status : list of str
        Per member "running", or the message of why it stopped (it is then frozen).
    failed : ndarray of bool, shape (n,)
    contact_pairs : list of str or None
        Labels of the (wall, contact point) pairs, ``"wall<i>/point<j>"``
        (``coopdyn.environment.pair_names``), in the order of the pair axis of ``f_contact``,
        ``contact_point`` and ``penetration``; None on the legacy single-wall kernels (as
        ``RunResult.attrs["contact_pairs"]``).

    Raises
    ------
    coopdyn.StateError
        An invalid argument; a wall's message names its field and index as `coopdyn.run`'s
        does (``obstacles[1].normal: ...``).
    coopdyn.KernelError
        The kernels have no stepper, or the kernels for the contact pairs cannot be generated.
    """

    def __init__(self, system, grasps=None, dt: float = 1e-3, substeps: int = 1, n: int = 1, initial=None,
                 obstacles=None, *, obstacle=_UNSET, contact_points=None, wrench=(0.0, 0.0, 0.0),
                 sing_tol: float = SINGULAR_SIN, clip_torques: bool = True, engine: str = "auto"):
        if hasattr(system, "require_control"):
            system.require_control("coopdyn.Stepper")
        if not (isinstance(n, numbers.Integral) and not isinstance(n, bool) and n >= 1):
            raise StateError(f"argument 'n': expected an integer >= 1 (members), got {n!r}")
        if not (isinstance(substeps, numbers.Integral) and not isinstance(substeps, bool) and substeps >= 1):
            raise StateError(f"argument 'substeps': expected an integer >= 1, got {substeps!r}")
        if not (isinstance(dt, numbers.Real) and np.isfinite(dt) and dt > 0):
            raise StateError(f"argument 'dt': expected a positive number of seconds, got {dt!r}")
        if not (isinstance(sing_tol, numbers.Real) and 0 <= sing_tol < 1):
            raise StateError(f"argument 'sing_tol': expected a number in [0, 1), got {sing_tol!r}")
        if engine not in ENGINES:
            raise StateError(f"argument 'engine': expected one of {', '.join(ENGINES)}, got {engine!r}")
        system, walls, self.contact_pairs, self._replan = _contacts(system, int(n), obstacles, obstacle,
                                                                     contact_points)
        self.system = system
        self.mode = mode = system.mode(grasps)
        self.n, self.dt, self.substeps = int(n), float(dt), int(substeps)
        self.engine = ("scalar" if n == 1 else "simd") if engine == "auto" else engine
        entry = system.manifest["modes"][mode].get("stepper")
        if entry is None:
            raise KernelError(f"the kernels of system '{system.name}' have no stepper (generated by an older "
                              f"coopdyn). Regenerate them: `make generate` in a checkout, else "
                              f"`coopdyn generate {system.spec.source}`.")
        sz = entry["sizes"]
        self._sz = sz
        if self.engine == "scalar":
            lib = system.kernels(mode)["_lib"]
            names = entry["init"], entry["step"], entry["observe"]
        else:
            lib = system.batch_library(mode)
            names = entry["init_v"], entry["step_v"], entry["observe_v"]
        try:
            f_init, f_step, f_obs = (getattr(lib, nm) for nm in names)
            f_sizes = getattr(lib, f"{system._kname}_{mode}_stepper_sizes")
        except AttributeError:
            raise KernelError(f"stepper functions {names} are missing from the library of mode {mode}: the "
                              f"generated C does not match its manifest. Run `make generate`.") from None
        got = (_LL * 10)()
        f_sizes.argtypes, f_sizes.restype = [_VP], _LL
        f_sizes(_c.addressof(got))
        want = [_c.sizeof(_Ctx)] + [sz[k] for k in ("NY", "NR", "NQ", "NS", "NT", "NP", "NWP", "NOUT", "NROW")]
        if list(got) != want:
            raise KernelError(f"the stepper of {system._kname}_{mode} reports sizes {list(got)}, the manifest and "
                              f"coopdyn.stepper expect {want}. Run `make generate`.")
        f_init.argtypes, f_init.restype = [_VP], _LL
        f_step.argtypes, f_step.restype = [_VP, _VP, _LL], _LL
        f_obs.argtypes, f_obs.restype = [_VP, _VP], None
        self._f_init, self._f_step, self._f_obs = f_init, f_step, f_obs
        self.nq, self.nt = sz["NQ"], sz["NT"]
        N = self.n
        self._buf = {
            "t": np.zeros(N), "y": np.zeros((N, sz["NY"])), "qref": np.zeros((N, sz["NR"])),
            "q": np.zeros((N, sz["NQ"])), "qd": np.zeros((N, sz["NQ"])), "s2": np.zeros((N, sz["NS"])),
            "tau_in": np.zeros((N, sz["NT"])), "tau": np.zeros((N, sz["NT"])),
            "tau_max": np.broadcast_to(system.torque_limits, (N, sz["NT"])).copy(),
            "w_ext": np.zeros((N, system.layout.wrench_size)), "p": np.broadcast_to(system.params, (N, sz["NP"])).copy(),
            "wp": np.zeros((N, sz["NWP"])),
            "status": np.zeros(N, dtype=np.int64), "bad": np.full(N, -1, dtype=np.int64),
            "k": np.zeros(N, dtype=np.int64)}
        self.wrench = self._buf["w_ext"]
        self.wrench[...] = _rows(wrench, N, 3, "wrench")
        self._buf["wp"][...] = walls
        self._ctx = _Ctx(n_mem=N, n_sub=self.substeps, clip=1 if clip_torques else 0, dt=self.dt,
                         sing_tol=float(sing_tol), **{k: _addr(self._buf[k]) for k in _ARRAYS + _INTS})
        self._ctx_p = _c.addressof(self._ctx)
        b = self._buf
        self.q, self.qd, self.t, self.tau, self.action = b["q"], b["qd"], b["t"], b["tau"], b["tau_in"]
        self._status, self._k = b["status"], b["k"]
        # observations: the plant part of the controlled runs' record row
        self._row = np.zeros((N, sz["NROW"]))
        self._views, off = {}, 0
        pair_shape = {} if system.n_pairs is None else {  # one force, point and depth per pair, as run's
            "f_contact": (system.n_pairs, 2), "contact_point": (system.n_pairs, 2), "penetration": (system.n_pairs,)}
        for name, size in system.manifest["record_layout"]:
            if off >= sz["NROW"]:
                break
            view = self._row[:, off] if size == 1 else self._row[:, off:off + size]
            self._views[name] = view.reshape((N,) + pair_shape[name]) if name in pair_shape else view
            off += size
        self._views["tau"] = self.tau
        self._initial = self._check_initial(initial)
        self.reset()

    # -- set-up -------------------------------------------------------------------------------
    def _check_initial(self, initial):
        N, nq = self.n, self.nq
        if initial is None:
            q0, qd0 = self.system.initial_state()
        else:
            try:
                q0, qd0 = initial
            except (TypeError, ValueError):
                raise StateError(f"argument 'initial': expected (q0, qd0), each of shape ({nq},) or ({N}, {nq}), "
                                 f"got {type(initial).__name__}") from None
        q0, qd0 = _rows(q0, N, nq, "initial[0] (q0)"), _rows(qd0, N, nq, "initial[1] (qd0)")
        return q0, qd0

    def _member_system(self, m):
        from ..model.system import System
        s = self.system
        if np.array_equal(self._buf["p"][m], s.params):
            return s
        return System(s.spec, params=self._buf["p"][m], _shared=s._shared)

    def reset(self, initial=None, members=None):
        """Put members back to a start state, running, at t = 0.

        Parameters
        ----------
        initial : (q0, qd0), optional
            Each (nq,) or (n, nq) (rows for all n members, of which those in `members` are used);
            default: the constructor's `initial`.
        members : array_like of int, optional
            Which members (default all).

        Returns
        -------
        int
            Number of members that are frozen after the reset (a start state at a singularity).
        """
        q0, qd0 = self._initial if initial is None else self._check_initial(initial)
        idx = np.arange(self.n) if members is None else np.unique(np.asarray(members, dtype=np.int64).reshape(-1))
        if idx.size and (idx.min() < 0 or idx.max() >= self.n):
            raise StateError(f"argument 'members': indices 0..{self.n - 1}, got {members!r}")
        nr = self._sz["NR"]
        b = self._buf
        for m in idx:
            sysm = self._member_system(m)
            try:
                q, qd = sysm.check_state(q0[m], qd0[m], self.mode, 1e-6)
            except StateError as e:
                raise StateError(f"argument 'initial' (member {m}): {e}") from None
            b["y"][m] = sysm.to_minimal(q, qd, self.mode)
            b["qref"][m] = q[:nr]
            if self._replan is not None:  # walls with friction and no v_eps: a run's default, from this start
                v = self._replan(environment.run_v_eps(sysm, self.mode, q, self.dt, b["w_ext"][m]))
                b["wp"][m, V_EPS_COL::environment.N_PAIR] = v[:, V_EPS_COL]
        # the C init works on a contiguous run of members: one call per run
        runs = np.split(idx, np.flatnonzero(np.diff(idx) != 1) + 1) if idx.size else []
        for run in runs:
            self._call_on(int(run[0]), int(run[-1]) + 1, self._f_init)
        b["tau"][idx] = 0.0
        return int(np.count_nonzero(self._status))

    def _call_on(self, m0, m1, f):
        if m0 == 0 and m1 == self.n:
            return f(self._ctx_p)
        c = _Ctx(n_mem=m1 - m0, n_sub=self._ctx.n_sub, clip=self._ctx.clip, dt=self._ctx.dt,
                 sing_tol=self._ctx.sing_tol)
        for k in _ARRAYS + _INTS:
            a = self._buf[k]
            setattr(c, k, _addr(a) + m0 * a.strides[0])
        return f(_c.addressof(c))

    def set_params(self, values: dict):
        """Change plant parameters per member (takes effect at the next step; the state is kept).

        Parameters
        ----------
        values : dict
            {name: scalar or (n,) array}: any of ``system.param_names`` (checked as by
            ``System.with_params``), ``tau_max`` ((NT,) or (n, NT) torque limits, N m) or
            ``wall_K`` / ``wall_D`` (stiffness N/m, damping N s/m of every wall, as in
            `coopdyn.rollout`).
        """
        p = self._buf["p"]
        plant = {}
        for k, v in dict(values).items():
            if k == "tau_max":
                a = _rows(v, self.n, self.nt, "tau_max")
                if np.any(a < 0):
                    raise StateError(f"set_params: 'tau_max' must be >= 0, got {v!r}")
                self._buf["tau_max"][...] = a
            elif k in ("wall_K", "wall_D"):
                a = _rows(v, self.n, 1, k)[:, 0]
                if np.any(a < 0):
                    raise StateError(f"set_params: '{k}' must be >= 0, got {v!r}")
                # K and D are columns 6 and 7 of the legacy wall's 8 values and of every pair's 10
                col = environment.PAIR_PARAMS.index("K" if k == "wall_K" else "D")
                self._buf["wp"][:, col::environment.N_PAIR] = a[:, None]
            elif k in self.system.param_names:
                plant[k] = _rows(v, self.n, 1, k)[:, 0]
            else:
                raise StateError(f"set_params: unknown parameter '{k}'; known: tau_max, wall_K, wall_D, "
                                 + ", ".join(self.system.param_names))
        if plant:
            members = [self._member_system(m).with_params({k: a[m] for k, a in plant.items()})
                       for m in range(self.n)]
            for member in members:  # all checked before any is changed
                member.mode(self.mode)  # e.g. a flexible grasp needs k > 0 (and a flexible weld k_rot > 0)
            for m, member in enumerate(members):
                p[m] = member.params

    # -- stepping -------------------------------------------------------------------------------
    def step(self, tau=None) -> int:
        """Advance every running member by `substeps` RK4 steps of `dt` with `tau` held.

        Parameters
        ----------
        tau : array_like, shape (NT,) or (n, NT), optional
            Joint torques, N m (NT = ``sim.nt``), clipped to the limits unless clip_torques=False.
            Copied into ``sim.action``; None applies what ``sim.action`` holds (fastest).

        Returns
        -------
        int
            Number of frozen (failed) members; their reasons are in ``sim.status``.

        Notes
        -----
        Costs one ctypes call plus, with `tau`, one numpy copy: for one three_arm member (RRR,
        substeps=1) about 1.9 us with `tau`, 1.6 us without; for 256 members on the SIMD lanes
        about 0.4 us per member-step plus under 1 us per call (medians of one `make bench`
        run on the 2-core reference machine). The state is written in place, nothing is
        returned or copied.
        """
        if tau is not None:
            try:
                self.action[...] = tau
            except (ValueError, TypeError):
                raise StateError(f"argument 'tau': expected numbers of shape ({self.nt},) or ({self.n}, "
                                 f"{self.nt}), got {_shape(tau)}") from None
        return self._f_step(self._ctx_p, None, 1)

    def observe(self, names=None) -> dict:
        """Signals of every member at its current state under its last applied torques.

        Parameters
        ----------
        names : sequence of str, optional
            Any of the plant signals of a controlled run (``q``, ``qd``, ``f_grasp`` (n, nw): the
            stacked grasp wrench, 2 components (N) per point grasp and 3 (N, N, N m) per weld,
            ``internal`` (n, ni) N (tensions, then weld moments in N m), ``energy`` J,
            ``constraint_residual`` m, ``ee_pos`` m, ``f_contact`` N, ``contact_point`` m,
            ``penetration`` m) or ``tau``; default all. With contact pairs (`obstacles`)
            ``f_contact`` and ``contact_point`` are (n, pairs, 2) and ``penetration`` (n, pairs),
            in the order of ``contact_pairs``; on the legacy wall (n, 2), (n, 2) and (n,).

        Returns
        -------
        dict
            {name: ndarray, batch first}: views of preallocated buffers, overwritten by the next
            call (copy what you keep).
        """
        self._f_obs(self._ctx_p, _addr(self._row))
        if names is None:
            return dict(self._views)
        try:
            return {nm: self._views[nm] for nm in names}
        except KeyError as e:
            raise StateError(f"observe: unknown signal {e.args[0]!r}; known: {', '.join(self._views)}") from None

    # -- status -----------------------------------------------------------------------------------
    @property
    def failed(self) -> np.ndarray:
        return self._status != 0

    @property
    def status(self) -> list[str]:
        out = []
        b = self._buf
        for m in range(self.n):
            st = int(b["status"][m])
            if not st:
                out.append("running")
                continue
            arm = int(b["bad"][m])
            where = f" (arm {arm + 1})" if arm >= 0 else ""
            if arm >= 0 and st in (2, 3):
                dep = ", ".join(self.system.coordinate_names[self.system.joint_offsets[arm] + j]
                                for j in self.system.spec.arms[arm].dependent_joints)
                where = f" (arm {arm + 1}, recovered joints {dep})"
            k = int(b["k"][m])
            out.append(f"stopped at t = {k * self.dt:.6g} s (step {k}){where}: {STATUS.get(st, f'status {st}')}")
        return out

    def __repr__(self):
        return (f"<coopdyn.Stepper '{self.system.name}' {self.mode}: {self.n} member(s), dt {self.dt:g} s x "
                f"{self.substeps}, engine {self.engine}, {int(np.count_nonzero(self._status))} failed>")


def _shape(x):
    try:
        return np.shape(x)
    except Exception:  # noqa: BLE001 - only for the message
        return type(x).__name__


def _rows(x, n, k, name):
    """x as a float (n, k) array: x (k,) broadcast to every member, or (n, k); scalars for k = 1."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise StateError(f"argument '{name}': expected numbers of shape ({k},) or ({n}, {k}), "
                         f"got {type(x).__name__}") from None
    if k == 1 and a.ndim <= 1 and a.size in (1, n):
        a = a.reshape(-1, 1)
    if a.ndim == 1 and a.size == k:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != k or a.shape[0] not in (1, n):
        raise StateError(f"argument '{name}': expected shape ({k},) or ({n}, {k}), got {np.shape(x)}")
    if not np.all(np.isfinite(a)):
        raise StateError(f"argument '{name}': contains NaN or Inf")
    return np.broadcast_to(a, (n, k)).copy()


def _contacts(system, n, obstacles, obstacle, contact_points):
    """(system, walls, pair labels, replan): the system whose kernels the stepper runs (the one for
    the contact pairs when there are walls of `obstacles` or `contact_points`, chosen as
    coopdyn.run chooses it), every member's wall parameters (n, NWP), the pairs' labels and
    ``replan(default_v_eps)``, the pairs planned again with a run's friction default (both None
    on the legacy single-wall kernels)."""
    from .environment import wall_params
    given = obstacle is not _UNSET
    obstacle = obstacle if given else None
    if isinstance(obstacles, dict):  # what this argument took before [[obstacles]]: the legacy table
        if obstacle is not None:
            raise StateError("argument 'obstacles': a single table is the legacy [obstacle] wall, and obstacle= is "
                             "given too; give one of them")
        obstacles, obstacle = None, obstacles
    elif not given and contact_points is None and _legacy_per_member(obstacles, n):
        warnings.warn(f"argument 'obstacles': a list of {n} [obstacle] tables is read as before, one wall per "
                      f"member; that reading will go. Pass it as obstacle=[...]; for {n} walls that every member "
                      f"meets (coopdyn.run's [[obstacles]]) give obstacle=None or contact_points too",
                      FutureWarning, stacklevel=3)
        obstacles, obstacle = None, obstacles
    if not (obstacle is None or isinstance(obstacle, (dict, list, tuple))):
        raise StateError(f"argument 'obstacle': expected None, a table (dict) or a list of {n} tables (one per "
                         f"member), got {obstacle!r}")
    per_member = isinstance(obstacle, (list, tuple))
    if obstacles or contact_points is not None:  # coopdyn.control.plan_run's rule
        if per_member:
            raise StateError("argument 'obstacle': one legacy wall per member cannot be combined with obstacles or "
                             "contact_points; put every wall in obstacles=[...]")
        pairs = environment.plan_contacts(obstacles, obstacle, contact_points)
        names = environment.pair_names(obstacles, obstacle, contact_points)
        replan = lambda v_eps: environment.plan_contacts(obstacles, obstacle, contact_points,  # noqa: E731
                                                          default_v_eps=v_eps)
        return system.with_contacts(len(pairs)), np.broadcast_to(pairs.reshape(-1), (n, pairs.size)), names, replan
    if system.n_pairs is not None:
        raise StateError(f"argument 'obstacles': system '{system.name}' has kernels for {system.n_pairs} contact "
                         f"pairs (System.with_contacts); give obstacles=[...] (and contact_points), or step the base "
                         f"system")
    if not per_member:
        row = wall_params(obstacle)
        return system, np.broadcast_to(row, (n, row.size)), None, None
    walls = list(obstacle)
    if len(walls) != n:
        raise StateError(f"argument 'obstacle': expected None, one table or {n} (one per member), got {len(walls)}")
    rows = []
    for m, wall in enumerate(walls):
        if not (wall is None or isinstance(wall, dict)):
            raise StateError(f"argument 'obstacle' (member {m}): expected a table (dict) or None, got {wall!r}")
        try:
            rows.append(wall_params(wall))
        except StateError as e:
            raise StateError(f"argument 'obstacle' (member {m}): {e}") from None
    return system, np.array(rows), None, None


def _legacy_per_member(obstacles, n) -> bool:
    """Whether `obstacles` has the form it took before [[obstacles]]: n legacy [obstacle]
    tables (or None), one per member. (A list of n walls with their own contact points, no
    friction keys, has that form too: the caller then gives obstacle= or contact_points.)"""
    from .environment import WALL_NAMES
    legacy = set(WALL_NAMES) | {"enabled"}
    return (isinstance(obstacles, (list, tuple)) and len(obstacles) == n
            and all(o is None or (isinstance(o, dict) and set(o) <= legacy) for o in obstacles))
