"""Gymnasium environments on the stepper (optional extra: ``pip install coopdyn[gym]``).

    env = coopdyn.envs.CooperativeCarry("mic_flexible_contact")             # action = joint torques
    env = coopdyn.envs.CooperativeCarry("mic_flexible_contact", residual=True)   # law torques + action
    venv = coopdyn.envs.CooperativeCarryVector(64, "mic_flexible_contact")   # 64 members, SIMD stepper
    env = gymnasium.make("coopdyn/CooperativeCarry-v0", scenario="mic_flexible_contact")   # registered
    venv = gymnasium.make_vec("coopdyn/CooperativeCarry-v0", num_envs=64)   # -> CooperativeCarryVector

One environment step is one control period of the scenario (``control_dt``, ``substeps`` RK4
steps of ``dt``), the torques held over it. At every step the scenario's built-in law (its
controller, gains, internal-force loop, path and wall) is sampled exactly as the compiled
controlled run samples it; with ``residual=True`` the action is added to the law's torques, so a
zero action reproduces ``coopdyn.run_scenario`` bit for bit.

Observation (float64, shape (6 + 2 n_arms + n_internal + 2,)), all "desired minus actual":
    pose error (x, y, phi) [m, m, rad], twist error (vx, vy, omega) [m/s, rad/s], end-effector
    position errors (2 per arm) [m], measured internal forces (n_internal = 2n-3 virtual-link
    tensions, tension > 0 [N], then one moment per weld grasp [N m]), wall force on the object
    (fx, fy) [N] (with [[obstacles]]: the resultant of every (wall, contact point) pair).
Reward per step, minus a weighted sum of the run metrics' integrands times the control period:
    r = -control_dt * (w_pos |e_xy|^2 + w_phi e_phi^2 + w_ee mean_i |e_ee,i|^2
                       + w_int mean_j (t_j - t_des,j)^2 + w_tau mean_k (tau_k / tau_max,k)^2)
    (the integrands of pos_err_rms, phi_err_rms, ee_err_rms, internal_err_rms and of a torque
    effort term); defaults REWARD_WEIGHTS. A failure (singularity, NaN, grasp out of reach) ends
    the episode (terminated) with reward -fail_penalty; the scenario's duration truncates it.
"""
from __future__ import annotations

import functools

import numpy as np

try:
    import gymnasium as gym
    from gymnasium import spaces
    from gymnasium.vector import AutoresetMode, VectorEnv
    from gymnasium.vector.utils import batch_space
except ImportError as e:  # pragma: no cover - exercised only without the extra
    raise ImportError("coopdyn.envs needs Gymnasium: pip install 'coopdyn[gym]'") from e

from .plan import plan_run
from ..core.errors import StateError
from .scenario import scenario_args
from .stepper import Stepper

REWARD_WEIGHTS = {"pos": 100.0, "phi": 10.0, "ee": 10.0, "internal": 1e-4, "torque": 1e-2}
FAIL_PENALTY = 10.0


class _Plant:
    """The stepper of a scenario plus its built-in law, sampled per member as the compiled loop
    samples it (wall wrench and, with the tension loop closed, the grasp-force measurement under
    the torques still applied; conditional integration of the tension error)."""

    def __init__(self, scenario, n, residual, reward_weights, fail_penalty, start_noise, system, overrides):
        system, kw = scenario_args(scenario, system=system, **dict(overrides or {}))
        self.plan = plan = plan_run(system, **kw)
        system = plan.system  # with [[obstacles]] / contact_points: the kernels for its contact pairs
        self.system, self.n, self.residual = system, n, bool(residual)
        self.weights = dict(REWARD_WEIGHTS)
        unknown = set(reward_weights or {}) - set(REWARD_WEIGHTS)
        if unknown:
            raise StateError(f"argument 'reward_weights': unknown terms {sorted(unknown)}; known: "
                             f"{', '.join(REWARD_WEIGHTS)}")
        self.weights.update({k: float(v) for k, v in dict(reward_weights or {}).items()})
        self.fail_penalty = float(fail_penalty)
        self.start_noise = float(start_noise)
        self.q0, self.qd0 = system.initial_state()
        self.sim = Stepper(system, grasps=plan.mode, dt=plan.dt, substeps=plan.n_sub, n=n,
                           initial=(self.q0, self.qd0), obstacles=kw["obstacles"], obstacle=kw["obstacle"],
                           contact_points=kw["contact_points"], wrench=plan.w)
        self.t_ctrl = plan.dt * plan.n_sub
        self.n_ctrl = plan.n_steps // plan.n_sub
        ks = system.kernels(plan.mode)
        self.law = plan.law
        self._kernels = plan.law.kernel, ks["wall"], _TaskKernel(system, plan.mode), ks["fmeas"]
        law_out = dict(plan.law.kernel.outputs)
        self.nl = law_out["t_des"]
        self.nx = max(plan.law.nx, 1)
        self._aw = np.array([aw for _, sz, aw in plan.law.states for _ in range(sz)] or [False], dtype=bool)
        self.nt = self.sim.nt
        self.tau_max = system.torque_limits
        views = self.sim.observe()
        self.n_ee = views["ee_pos"].shape[1]
        self.obs_dim = 6 + self.n_ee + self.nl + 2
        N = n
        self.xs = np.zeros((N, self.nx))        # the law's states
        self.xs_next = np.zeros((N, self.nx))
        self.law_tau = np.zeros((N, self.nt))
        self.t_des = np.zeros((N, max(self.nl, 1)))
        self.task = np.zeros((N, 9))            # the path's pose, velocity, acceleration (the law's input)
        self.target = np.zeros((N, 9))          # the law's: its published targets, else the path's
        self.pose_des, self.vel_des = self.target[:, 0:3], self.target[:, 3:6]
        self.ee_des = np.zeros((N, self.n_ee))
        self._t_ctrl = np.array([self.t_ctrl])
        self._measuring = np.array([float(plan.measure)])
        self.cmd = np.zeros((N, self.nt))
        self._bind_law()
        self._sample_v = None
        if self.sim.engine == "simd":  # one call samples the law of every member over SIMD lanes
            import ctypes
            name = system.manifest["modes"][plan.mode]["stepper"]["law_sample_v"]
            f = getattr(system.batch_library(plan.mode), name)
            f.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p,
                          ctypes.c_longlong] + [ctypes.c_void_p] * 8
            f.restype = None
            addr = lambda a: a.__array_interface__["data"][0]  # noqa: E731
            _, lanes = system.batch_loop(plan.mode)
            self._claw = plan.law.c_law(batch=True, lanes=lanes)
            self._sample_v = functools.partial(
                f, self.sim._ctx_p, ctypes.addressof(self._claw), int(plan.measure), addr(plan.lp), addr(plan.sched),
                int(plan.pp.size), addr(plan.pp), addr(plan.qref), addr(self.xs), addr(self.law_tau), addr(self.xs_next),
                addr(self.t_des), addr(self.ee_des), addr(self.target))

    def _bind_law(self):
        """Per member, the four kernel calls of a control sample bound to fixed addresses: the
        inputs point into the stepper's buffers (q, qd, t, y, tau, parameters) and the outputs into
        this object's arrays, so a sample is four ctypes calls and nothing else."""
        sim, plan, N = self.sim, self.plan, self.n
        law, wall, path, fmeas = self._kernels
        b = sim._buf
        nq = sim.nq
        self._wall_w = np.zeros((N, 3))
        self._f_meas = np.zeros((N, dict(fmeas.outputs)["f"]))
        self._scratch = np.zeros(256 + sum(sz for _, sz in law.outputs + wall.outputs + path.outputs))
        self._keep = [plan.lp, plan.sched, plan.pp, plan.qref]

        def row(a, m, off=0):
            return a.__array_interface__["data"][0] + m * a.strides[0] + 8 * off

        scratch = [row(self._scratch, 0)]

        def spare(size):
            addr = scratch[0]
            scratch[0] += 8 * size
            return addr

        calls = []
        for m in range(N):
            scratch[0] = row(self._scratch, 0)
            src = {"t": row(b["t"], m), "q": row(b["q"], m), "qd": row(b["qd"], m), "F_c": row(self._wall_w, m),
                   "f_meas": row(self._f_meas, m), "states": row(self.xs, m), "p": row(b["p"], m),
                   "dt": row(self._t_ctrl, 0), "measuring": row(self._measuring, 0), "params": row(plan.lp, 0),
                   "task": row(self.task, m), "sched": row(plan.sched, 0), "q0": row(plan.qref, 0),
                   "task_data": row(plan.pp, 0), "pose": row(b["q"], m, nq - 3),
                   "twist": row(b["qd"], m, nq - 3), "wall": row(b["wp"], m), "y": row(b["y"], m),
                   "tau": row(b["tau"], m), "w": row(b["w_ext"], m)}
            dst = {"tau": row(self.law_tau, m), "t_des": row(self.t_des, m), "states_next": row(self.xs_next, m),
                   "ee_des": row(self.ee_des, m), "wrench": row(self._wall_w, m), "f": row(self._f_meas, m),
                   "task_des": row(self.target, m)}
            path_dst = {"pose": row(self.task, m), "vel": row(self.task, m, 3), "acc": row(self.task, m, 6)}
            one = [_bound(wall, [src[nm] for nm, _ in wall.inputs],
                          [dst.get(nm) or spare(sz) for nm, sz in wall.outputs])]
            if plan.measure:
                one.append(_bound(fmeas, [src[nm] for nm, _ in fmeas.inputs], [dst["f"]]))
            one.append(_bound(path, [src[nm] for nm, _ in path.inputs],
                              [path_dst.get(nm) or spare(sz) for nm, sz in path.outputs]))
            one.append(_bound(law, [src[nm] for nm, _ in law.inputs],
                              [dst.get(nm) or spare(sz) for nm, sz in law.outputs]))
            calls.append(tuple(one))
        self._calls = calls

    def sample_law(self, m):
        """The law at member m's current state (the control sample of the coming period)."""
        for call in self._calls[m]:
            call()

    def sample_all(self):
        """The law of every running member (one lane call with the SIMD engine; the lane kernels
        equal the scalar ones bit for bit)."""
        if self._sample_v is not None:
            self._sample_v()
        else:
            for m in np.flatnonzero(self.sim._status == 0):
                self.sample_law(m)

    def command(self, action):
        """Torques to apply (law + action, or the action), and the law's states' step (anti-windup
        states held while a joint saturates, as in the compiled loop)."""
        cmd = self.cmd
        try:
            if self.residual:
                np.add(self.law_tau, action, out=cmd)
            else:
                cmd[...] = action
        except (ValueError, TypeError):
            raise StateError(f"argument 'action': expected joint torques of shape {cmd.shape[1:]} per member "
                             f"(N m), got {np.shape(action)}") from None
        if self.law.nx:
            sat = np.any(np.abs(cmd) > self.tau_max, axis=1)
            upd = (self.sim._status == 0)[:, None] & ~(sat[:, None] & self._aw[None, :])
            np.copyto(self.xs, self.xs_next, where=upd)
        return cmd

    def observation(self, out):
        v = self.sim.observe(("q", "qd", "ee_pos", "internal", "f_contact"))
        q, qd = v["q"], v["qd"]
        np.subtract(self.pose_des, q[:, -3:], out=out[:, 0:3])
        np.subtract(self.vel_des, qd[:, -3:], out=out[:, 3:6])
        e = 6 + self.n_ee
        np.subtract(self.ee_des, v["ee_pos"], out=out[:, 6:e])
        out[:, e:e + self.nl] = v["internal"].reshape(self.n, -1)
        f, fc = v["f_contact"], out[:, e + self.nl:]
        if f.ndim == 2:  # the legacy wall
            fc[...] = f
        else:  # the pairs' resultant, summed in pair order as the law's F_c and the run's metrics sum it
            fc[...] = f[:, 0]
            for j in range(1, f.shape[1]):
                fc += f[:, j]
        if self.sim._status.any():
            np.nan_to_num(out, copy=False, nan=0.0, posinf=0.0, neginf=0.0)
        return v

    def _reward_vectors(self):
        w, n_arms = self.weights, self.n_ee // 2
        wo = np.zeros(self.obs_dim)
        wo[0:2], wo[2] = w["pos"], w["phi"]
        wo[6:6 + self.n_ee] = w["ee"] / max(n_arms, 1)
        self._w_obs = wo
        self._w_int = w["internal"] / max(self.nl, 1)
        self._w_tau = w["torque"] / self.nt / self.tau_max ** 2

    def reward(self, obs, v):
        """Reward of every member (module doc): one weighted sum of squares per term group."""
        if not hasattr(self, "_w_obs"):
            self._reward_vectors()
        dt_int = v["internal"].reshape(self.n, -1) - self.t_des
        # row sums (not matrix products, whose BLAS summation order depends on the batch size):
        # a member's reward is the same number in a batch and alone
        tau = self.sim.tau
        r = np.sum(obs * obs * self._w_obs, axis=1) + np.sum(tau * tau * self._w_tau, axis=1)
        if self.nl:
            r += self._w_int * np.sum(dt_int * dt_int, axis=1)
        r *= -self.t_ctrl
        if self.sim._status.any():
            r[self.sim._status != 0] = -self.fail_penalty
            np.nan_to_num(r, copy=False, nan=-self.fail_penalty)
        return r

    def start(self, members, rng, options):
        ini = (options or {}).get("initial")
        if ini is not None:
            self.sim.reset(initial=ini, members=members)
        elif self.start_noise > 0:
            q = np.tile(self.q0, (self.n, 1))
            qd = np.tile(self.qd0, (self.n, 1))
            for m in members:
                pose = self.q0[-3:] + rng.normal(0.0, self.start_noise, 3) * np.array([1.0, 1.0, 1.0])
                q[m], qd[m] = self.system.consistent_state(pose)
            self.sim.reset(initial=(q, qd), members=members)
        else:
            self.sim.reset(members=members)
        self.xs[members] = 0.0
        if self._sample_v is not None:
            self._sample_v()
        else:
            for m in members:
                self.sample_law(m)


class _TaskKernel:
    """The mode library's task evaluator (<sys>_<mode>_task_eval: t, task data -> pose, vel, acc)
    in the shape `_bound` binds, like a generated kernel."""

    def __init__(self, system, mode):
        import ctypes
        lib = system.kernels(mode)["_lib"]
        self._f = ctypes.cast(getattr(lib, system.manifest["modes"][mode]["task_eval"]), ctypes.c_void_p)
        self._sz = (2, 3, 1, 1)
        self.inputs = [("t", 1), ("task_data", 0)]
        self.outputs = [("pose", 3), ("vel", 3), ("acc", 3)]


def _bound(kernel, ins, outs):
    """A call of a generated kernel with its argument and result pointers fixed (addresses)."""
    import ctypes
    import functools
    vp = ctypes.c_void_p
    arg = (vp * max(kernel._sz[0], len(ins), 1))(*ins)
    res = (vp * max(kernel._sz[1], len(outs), 1))(*outs)
    iw = np.zeros(max(kernel._sz[2], 1), dtype=np.int64)
    w = np.zeros(max(kernel._sz[3], 1))
    f = ctypes.cast(kernel._f, ctypes.CFUNCTYPE(ctypes.c_int, vp, vp, vp, vp, ctypes.c_int))
    call = functools.partial(f, ctypes.addressof(arg), ctypes.addressof(res), iw.ctypes.data, w.ctypes.data, 0)
    call.keep = (arg, res, iw, w, f)  # the buffers live as long as the call
    return call


def _spaces(p):
    obs = spaces.Box(-np.inf, np.inf, (p.obs_dim,), np.float64)
    act = spaces.Box(-p.tau_max.astype(np.float64), p.tau_max.astype(np.float64), dtype=np.float64)
    return obs, act


class CooperativeCarry(gym.Env):
    """One cooperative system carrying its object along a scenario's path (see the module doc).

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario file (its system, grasps, controller, gains, path,
        obstacle or obstacles and contact_points, dt, control_dt and duration are used).
    residual : bool
        False: the action is the joint torques (NT,) [N m]. True: the action is added to the
        built-in law's torques.
    reward_weights : dict, optional
        Overrides of REWARD_WEIGHTS (pos, phi, ee, internal, torque).
    fail_penalty : float
        Reward of the step at which the system fails.
    start_noise : float
        Standard deviation of a random start-pose offset (m, m, rad; seeded by reset), 0: the
        scenario's start.
    system : coopdyn.System, optional
        A loaded system to reuse (its parameters are used).
    render_mode : None
        No rendering.
    **overrides
        Scenario fields, as ``run_scenario``'s keywords (e.g. duration=2.0, controller="aoc",
        or ``obstacle={"enabled": False}, obstacles=[...], contact_points=[...]``).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario="mic_flexible_contact", *, residual: bool = False, reward_weights=None,
                 fail_penalty: float = FAIL_PENALTY, start_noise: float = 0.0, system=None, render_mode=None,
                 **overrides):
        if render_mode is not None:
            raise StateError(f"argument 'render_mode': CooperativeCarry renders nothing, got {render_mode!r}")
        self.render_mode = None
        self._p = _Plant(scenario, 1, residual, reward_weights, fail_penalty, start_noise, system, overrides)
        self.observation_space, self.action_space = _spaces(self._p)
        self.sim = self._p.sim
        self._k = 0

    def _obs(self):
        out = np.empty((1, self._p.obs_dim))
        v = self._p.observation(out)
        return out[0], v, out

    def _info(self):
        return {"t": float(self.sim.t[0]), "status": self.sim.status[0] if self.sim._status[0] else "running"}

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self._p.start([0], self.np_random, options)
        self._k = 0
        obs, _, _ = self._obs()
        return obs, self._info()

    def step(self, action):
        p = self._p
        self.sim.step(p.command(action))
        self._k += 1
        terminated = bool(self.sim._status[0])
        if not terminated:
            p.sample_law(0)
        obs, v, out = self._obs()
        reward = float(p.reward(out, v)[0])
        truncated = not terminated and self._k >= p.n_ctrl
        return obs, reward, terminated, truncated, self._info()


class CooperativeCarryVector(VectorEnv):
    """`num_envs` members of CooperativeCarry on one batch Stepper (SIMD lanes).

    Arguments as CooperativeCarry's, with `num_envs` first. Members that end (terminated or
    truncated) are reset at the next step (``AutoresetMode.NEXT_STEP``: that step ignores their
    action and returns their first observation with reward 0). Member i with the same actions
    equals a CooperativeCarry bit for bit.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, scenario="mic_flexible_contact", *, residual: bool = False,
                 reward_weights=None, fail_penalty: float = FAIL_PENALTY, start_noise: float = 0.0, system=None,
                 **overrides):
        self.num_envs = int(num_envs)
        self._p = _Plant(scenario, self.num_envs, residual, reward_weights, fail_penalty, start_noise, system,
                         overrides)
        self.single_observation_space, self.single_action_space = _spaces(self._p)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.sim = self._p.sim
        self._k = np.zeros(self.num_envs, dtype=np.int64)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self.render_mode = None

    def _infos(self):
        return {"t": self.sim.t.copy(), "failed": self.sim.failed.copy()}

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, self._np_random_seed = gym.utils.seeding.np_random(
                seed if isinstance(seed, int) else int(seed[0]))
        members = list(range(self.num_envs))
        self._p.start(members, self.np_random, options)
        self._k[:] = 0
        self._autoreset[:] = False
        obs = np.empty((self.num_envs, self._p.obs_dim))
        self._p.observation(obs)
        return obs, self._infos()

    def step(self, actions):
        p, sim = self._p, self.sim
        cmd = p.command(actions)
        sim.step(cmd)
        self._k += 1
        ar = np.flatnonzero(self._autoreset)
        if ar.size:
            p.start(ar, self.np_random, None)
            self._k[ar] = 0
        p.sample_all()
        obs = np.empty((self.num_envs, p.obs_dim))
        v = p.observation(obs)
        rewards = p.reward(obs, v)
        terminated = sim.failed.copy()
        truncated = ~terminated & (self._k >= p.n_ctrl)
        rewards[ar] = 0.0
        terminated[ar] = truncated[ar] = False
        self._autoreset = terminated | truncated
        return obs, rewards, terminated, truncated, self._infos()


ENV_ID = "coopdyn/CooperativeCarry-v0"
if ENV_ID not in gym.registry:  # gymnasium.make(ENV_ID, scenario=...) and make_vec(ENV_ID, num_envs=...)
    gym.register(id=ENV_ID, entry_point="coopdyn.loop.envs:CooperativeCarry",
                 vector_entry_point="coopdyn.loop.envs:CooperativeCarryVector")
