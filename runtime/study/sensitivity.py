"""Exact gradients of closed-loop costs by forward sensitivity propagation through the compiled
loop (docs/sensitivity.md).

    s = coopdyn.sensitivity("mic_flexible", params=["Kp", "Kd", "m_des", "arm1.k"],
                            objective={"pose_err_sq": 1.0, "torque_sq": 1e-6})
    s.value, s.gradient, s.terms["pose_err_sq"], s.term_gradients["torque_peak"]

The scalar compiled loop runs as in `coopdyn.run` and, beside it, the tangent kernels of
derive/studies/sensitivity.py (the law, the saturation, the zero-order hold, the law's states, the wall
and every RK4 step, differentiated by CasADi and printed as C: the nominal values once, in scalar
code, the directions over SIMD lanes, 1, 4 or 8 of them by the number of parameters) carry
S = dx/dtheta along the run and sum the integral costs' derivatives. The loop takes each next
state from the step's tangent kernel, which computes it with cstep's operations. No finite
differences, no Python per step; the trajectory is the plain run's bit for bit.

Generating the tangent kernels needs ``pip install coopdyn[derive]`` (once per system, grasp
mode, law and contact pairs; cached by content hash like a user's law).
"""
from __future__ import annotations

import ctypes
import hashlib
import json
import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..model import build
from .batch import WALL_PARAMS, inert_warning_once, member_args, parameter_names
from ..loop.execute import execute
from ..loop.plan import plan_run
from ..core.errors import CoopdynError, KernelError, StateError
from ..loop.law import load_law
from ..loop.scenario import scenario_args

COST_TERMS = ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "contact_force_sq")
GRADIENT_TERMS = COST_TERMS + ("torque_peak",)
# The wall parameter each of rollout's names varies, by its index in a contact pair's row
# (coopdyn.environment.PAIR_PARAMS) and in the legacy wall's (manifest wall_param_names).
_WALL_INDEX = {"wall_K": "K", "wall_D": "D"}


@dataclass
class Sensitivity:
    """An objective of one closed-loop run and its gradient.

    Attributes
    ----------
    value : float
        The objective: sum of weight * term over `objective` (units of the terms times weights).
    gradient : ndarray, (p,)
        d value / d params, in `names` order (per unit of each parameter).
    names : list of str
        The parameters differentiated.
    values : ndarray, (p,)
        Their values in this run (SI units).
    terms : dict of str to float
        Every integral cost over the window (pose_err_sq [m^2 s], ee_err_sq [m^2 s],
        internal_err_sq [N^2 s], torque_sq [N^2 m^2 s], contact_force_sq [N^2 s]) and
        torque_peak [N m] (over the whole run).
    term_gradients : dict of str to ndarray (p,)
        The gradient of each of `terms`; torque_peak's is the derivative of the applied torque at
        the first sample where the peak occurs (a subgradient of the maximum).
    metrics : dict
        The run's metrics, as `coopdyn.run(...).metrics` (the whole run; no window).
    result : RunResult or None
        The run's signals when ``store=True``.
    success : bool
        The run completed. If not, the terms and gradients cover the samples before it stopped.
    message : str
    n_simulations : int
        Closed-loop runs this took (1).
    seconds : float
        Wall time of the run with sensitivities [s].
    attrs : dict
        ``objective``, ``window``, ``samples`` and ``steps`` (control samples and RK4 steps taken),
        ``law``, ``mode``, ``lanes`` (directions per SIMD block of the tangent kernels) and
        ``kinds`` (the parameter kinds, among plant, law and wall, the kernels were generated for).
    """
    value: float
    gradient: np.ndarray
    names: list
    values: np.ndarray
    terms: dict
    term_gradients: dict
    metrics: dict
    result: object = None
    success: bool = True
    message: str = "completed"
    n_simulations: int = 1
    seconds: float = 0.0
    attrs: dict = field(default_factory=dict)


class _Ctx(ctypes.Structure):
    """derive/studies/sensitivity.py's cd_sens_ctx."""
    _fields_ = [("nb", ctypes.c_longlong), ("S", ctypes.c_void_p), ("seed", ctypes.c_void_p),
                ("drho2", ctypes.c_void_p), ("dq0", ctypes.c_void_p), ("rho2", ctypes.c_double), ("w0", ctypes.c_double),
                ("w1", ctypes.c_double), ("t_end", ctypes.c_double), ("wq", ctypes.c_double),
                ("J", ctypes.c_void_p), ("dJ", ctypes.c_void_p), ("tpk", ctypes.c_void_p),
                ("dtpk", ctypes.c_void_p), ("n_samples", ctypes.c_longlong), ("n_steps", ctypes.c_longlong)]


class _Hooks(ctypes.Structure):
    """templates/run_common.c's cd_sens_t."""
    _fields_ = [("ctx", ctypes.c_void_p), ("sample", ctypes.c_void_p), ("step", ctypes.c_void_p)]


# Lanes of the single-run tangent kernels (directions per block), by the number of directions:
# the smallest that holds them all, else blocks of the largest. (16 lanes measured slower than two
# blocks of 8 on AVX2: the vectors no longer fit the registers.)
LANES = (1, 4, 8)
# Bumped when the generated tangent C changes shape, so no cache folder of another layout is used.
_FORMAT = 4


def lanes_for(nd: int) -> int:
    """The lanes of the tangent kernels for nd directions (LANES)."""
    return next((n for n in LANES if n >= nd), LANES[-1])


class _Tangents:
    """The generated tangent kernels of (system, grasp mode, law, contact pairs, parameter kinds),
    compiled per lane count on first use."""

    def __init__(self, system, plan, kinds):
        law = plan.law
        key = hashlib.sha256(json.dumps({"sys": system.inputs_hash, "law": law.entry["source_hash"],
                                         "mode": plan.mode, "pairs": system.n_pairs, "kinds": list(kinds),
                                         "format": _FORMAT}).encode()).hexdigest()[:16]
        tag = "".join(k[0] for k in kinds)
        self.folder = build.cache_dir() / "sensitivity" / f"{system.name}_{plan.mode}_{law.name}_{tag}_{key}"
        if not (self.folder / "sens.json").is_file():
            _generate(system, plan, kinds, self.folder)
        self.meta = json.loads((self.folder / "sens.json").read_text())
        self.libs = {}

    def single(self, lanes: int):
        """(library, sample, step) of single runs with `lanes` directions per block."""
        if lanes not in self.libs:
            # -Wno-psabi: GCC notes that 8-lane vectors on AVX2 pass differently (inline helpers only)
            lib = build.load_library(self.folder / "sens.c", build.SIMD_FLAGS + (f"-DCD_LANES={lanes}", "-Wno-psabi"))
            if lib.cd_sens_lanes() != lanes:
                raise KernelError(f"sensitivity: {self.folder / 'sens.c'} compiled with {lanes} lanes reports "
                                  f"{lib.cd_sens_lanes()}")
            self.libs[lanes] = (lib, ctypes.cast(lib.cd_sens_sample, ctypes.c_void_p).value,
                                ctypes.cast(lib.cd_sens_step, ctypes.c_void_p).value)
        return self.libs[lanes]

    def start(self, q, p, lanes: int) -> np.ndarray:
        """d phi / d p (nw, np) of the grasp constraints at full coordinates q (derive/studies/sensitivity.py
        start_function), from the library of `lanes` lanes."""
        out = np.zeros((self.meta["nw"], self.meta["np"]))
        q, p = np.ascontiguousarray(q, dtype=float), np.ascontiguousarray(p, dtype=float)
        self.single(lanes)[0].cd_sens_start(ctypes.c_void_p(q.ctypes.data), ctypes.c_void_p(p.ctypes.data),
                                            ctypes.c_void_p(out.ctypes.data))
        return out

    def members(self, nd: int):
        """(library, sample, step) of batches: members in the batch loop's lanes, nd directions each."""
        key = ("members", nd)
        if key not in self.libs:
            lib = build.load_library(self.folder / "sens_members.c", build.SIMD_FLAGS + (f"-DCD_ND={nd}", "-Wno-psabi"))
            self.libs[key] = (lib, ctypes.cast(lib.cd_sens_v_sample, ctypes.c_void_p).value,
                              ctypes.cast(lib.cd_sens_v_step, ctypes.c_void_p).value)
        return self.libs[key]


def _generate(system, plan, kinds, folder: Path):
    try:
        from coopdyn_derive.laws import law as L
        from coopdyn_derive.studies import sensitivity as D
    except ImportError as e:
        raise KernelError(f"sensitivity: generating the tangent kernels needs the generator: pip install "
                          f"'coopdyn[derive]' ({e})") from None
    law = plan.law
    lf = L.load_law_file(law.path if law.path else L.builtin_path(law.name))
    sample, step, meta = D.tangent_functions(system.name, lf, system.spec.structure()["arms"], system.spec.links,
                                             plan.mode, system.n_pairs, kinds)

    def write(tmp):
        (tmp / "sens.c").write_text(D.driver_c(sample, step, meta, D.start_function(
            system.name, system.spec.structure()["arms"], system.spec.links)))
        (tmp / "sens_members.c").write_text(D.driver_members_c(sample, step, meta))
        info = dict(meta, n_instructions={"sample": int(sample.n_instructions()), "step": int(step.n_instructions())},
                    ops=D.operation_counts(sample, step))
        (tmp / "sens.json").write_text(json.dumps(info, indent=1, sort_keys=True))
    build.write_folder(folder, "sens.json", write)


def _tangents(plan, kinds) -> _Tangents:
    cache = plan.system._shared.setdefault("sensitivity", {})
    k = (plan.mode, plan.law.name, plan.law.entry["source_hash"], kinds)
    if k not in cache:
        cache[k] = _Tangents(plan.system, plan, kinds)
    return cache[k]


def _kinds(plan, seed) -> tuple:
    """The parameter kinds (derive/studies/sensitivity.py KINDS: plant, law, wall) the seeds move; the law's
    alone when none does (no directions), so such runs share the gains' kernels."""
    np_, nlp = plan.system.params.size, plan.lp.size
    moved = np.any(seed != 0.0, axis=0)
    kinds = tuple(k for k, part in (("plant", moved[:np_]), ("law", moved[np_:np_ + nlp]),
                                    ("wall", moved[np_ + nlp:])) if part.any())
    return kinds or ("law",)


def _lanes_array(shape, lanes) -> np.ndarray:
    """Zeros of shape + (lanes,), 64-byte aligned (the kernels load them as SIMD vectors)."""
    n = int(np.prod(shape)) * lanes
    raw = np.zeros(n + 8)
    off = (-raw.ctypes.data % 64) // 8
    return raw[off:off + n].reshape(tuple(shape) + (lanes,))


def _check_objective(objective) -> dict:
    if not isinstance(objective, dict) or not objective:
        raise StateError(f"objective: expected {{term: weight}} with terms among {', '.join(COST_TERMS)}, "
                         f"got {objective!r}")
    bad = [k for k in objective if k not in COST_TERMS]
    if bad:
        raise StateError(f"objective: {bad} are not integral cost terms (known: {', '.join(COST_TERMS)}; "
                         f"torque_peak and the other metrics are not smooth: use them as tune's constraints)")
    out = {}
    for k, v in objective.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
            raise StateError(f"objective.{k}: expected a finite weight, got {v!r}")
        out[k] = float(v)
    return out


def _check_window(window, duration):
    if window is None:
        return 0.0, np.inf
    try:
        w0, w1 = (float(v) for v in window)
    except (TypeError, ValueError):
        raise StateError(f"window: expected (t0, t1) in s, got {window!r}") from None
    if not (0.0 <= w0 < w1):
        raise StateError(f"window: expected 0 <= t0 < t1, got ({w0}, {w1})")
    if w0 >= duration:
        raise StateError(f"window: starts at {w0} s, after the run's end ({duration} s)")
    return w0, w1


def _setup(scenario, params, values, system, overrides):
    """(plan, names, seed matrix (nd, nth), drho2 (nd,), parameter values (nd,), the start's
    tangents (dy0 (nd, ny), dq0 (nd, nj)): _start_tangents)."""
    if isinstance(params, str):
        params = [params]
    params = list(params or [])
    if len(set(params)) != len(params):
        raise StateError(f"params: a name is given twice in {params}")
    values = dict(values or {})
    system, kw = scenario_args(scenario, system=system, **dict(overrides or {}))
    law = load_law(kw["controller"], system)
    kw["controller"] = law
    kinds = parameter_names(system, law, kw, list(params) + list(values))
    tdes = [k for k in params if k in kinds["tdes"]]
    if tdes:
        raise StateError(f"params: {tdes} are desired internal forces (the schedule, not a parameter of the law's "
                         f"kernel); coopdyn.sensitivity differentiates gains, plant and wall parameters")
    plant, mkw = member_args(system, law, kw, {k: float(v) for k, v in values.items()}, kinds)
    msys = system.with_params(plant) if plant else system
    plan = plan_run(msys, **mkw)
    P = plan.system.param_dict()
    np_, nlp, nwp = plan.system.params.size, plan.lp.size, plan.wp.size
    nth = np_ + nlp + nwp
    seed = np.zeros((len(params), nth))
    drho2 = np.zeros(len(params))
    own = np.zeros(len(params))
    pnames = list(plan.system.param_names)
    rho = plan.attrs["law_params"].get("rho", 0.0)
    for j, k in enumerate(params):
        if k in kinds["plant"]:
            seed[j, pnames.index(k)] = 1.0
            own[j] = P[k]
        elif k in kinds["wall"]:
            idx = _wall_indices(plan, k)
            seed[j, [np_ + nlp + i for i in idx]] = 1.0
            own[j] = plan.wp[idx[0]]
        else:
            if k not in law.params:
                raise StateError(f"params: '{k}' is not a parameter of law '{law.name}' ({', '.join(law.params)})")
            seed[j, np_ + law.params.index(k)] = 1.0
            own[j] = plan.lp[law.params.index(k)]
        # rho^2 of the pose cost: the law's rho, else the object's radius of gyration (plan_run)
        if k == "rho" and rho > 0:
            drho2[j] = 2.0 * rho
        elif not rho > 0 and k == "I_obj":
            drho2[j] = 1.0 / P["m_obj"]
        elif not rho > 0 and k == "m_obj":
            drho2[j] = -P["I_obj"] / P["m_obj"] ** 2
    return plan, params, seed, drho2, own, _start_tangents(plan, params, seed, kinds["plant"])


def _start_tangents(plan, params, seed, plant_names):
    """(dy0 (nd, ny), dq0 (nd, nj)): how the run's start moves along each direction.

    The start is the system file's object pose with every grasp closed (System.initial_state:
    the dependent joints by inverse kinematics, at rest), so a geometric plant parameter (a link
    length, a base, a grasp point, a weld's angle) moves the joints: the closure phi(q0, p) = 0
    gives A_dep dq0_dep = -(d phi / d p) dp per arm (the joints consistent_state solves for, the
    pose and the independent joints fixed). dy0 is dq0 in the minimal coordinates (the rates stay
    0); dq0 is also the law's posture reference. A parameter that moves the start without entering
    the closure (an elbow's branch) has no derivative: refused."""
    system = plan.system
    nd, np_ = seed.shape[0], system.params.size
    dy0, dq0 = np.zeros((nd, plan.y0.size)), np.zeros((nd, system.nj))
    plant = [j for j, k in enumerate(params) if k in plant_names]
    if not plant:
        return dy0, dq0
    q0 = np.r_[plan.qref, plan.y0[:system.layout.pose_size]]  # the start's joints and the object's pose (z first)
    G = _tangents(plan, _kinds(plan, seed)).start(q0, system.params, lanes_for(nd))
    A = system.constraints(q0)[1]
    discrete = [params[j] for j in plant if not (G @ seed[j, :np_]).any() and _moves_start(system, plan, params[j])]
    if discrete:
        raise StateError(f"params: {discrete} move the run's initial state without a derivative (a choice of "
                         f"elbow branch, +1 or -1): give them as values, not as parameters to differentiate")
    for j in plant:
        rhs = G @ seed[j, :np_]
        if not rhs.any():
            continue
        dq, w = np.zeros(system.nq), 0
        for i, m in enumerate(system.layout.grasp_rows):  # the joints System.consistent_state solves for
            dep, _, rows = system.recovered_joints(i)
            Ai, ri = A[w:w + m][:rows], rhs[w:w + m][:rows]
            w += m
            dq[dep] = -np.linalg.solve(Ai[:, dep], ri)
        dq0[j] = dq[:system.nj]
        dy0[j] = system.to_minimal(dq, np.zeros(system.nq), plan.mode)
    return dy0, dq0


def _wall_indices(plan, name):
    sub = _WALL_INDEX[name]
    if plan.system.n_pairs is None:
        return [plan.system.manifest["wall_param_names"].index(sub)]
    from ..loop.environment import N_PAIR, PAIR_PARAMS
    return [k * N_PAIR + PAIR_PARAMS.index(sub) for k in range(plan.system.n_pairs)]


def _moves_start(system, plan, name) -> bool:
    """Whether changing plant parameter `name` moves the run's initial minimal state (checked once
    per parameter values and grasp mode: a tuning asks at every point)."""
    cache = system._shared.setdefault("moves_start", {})
    key = (name, system.params.tobytes(), plan.mode)
    if key not in cache:
        v = system.param_dict()[name]
        try:
            other = system.with_params({name: v + 1e-6 * max(abs(v), 1e-3)})
            q0, qd0 = other.check_state(*other.initial_state(), plan.mode, 1e-6)
            moved = not (np.array_equal(other.to_minimal(q0, qd0, plan.mode), plan.y0)
                         and np.array_equal(q0[:other.nj], plan.qref))
        except CoopdynError:  # a start that does not even close is a moved start
            moved = True
        cache[key] = moved
    return cache[key]


def sensitivity(scenario, params=(), objective=None, *, values: dict | None = None, window=None, system=None,
                overrides: dict | None = None, store: bool = False) -> Sensitivity:
    """An objective of a closed-loop run and its exact gradient by forward sensitivities.

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario ``.toml`` (as for `run_scenario`).
    params : sequence of str
        The parameters to differentiate with respect to, by the names `coopdyn.rollout` takes:
        the law's parameters (the built-ins' ``m_des``, ``Kp``, ``Kd``, ``rho``, ``Kt``, ``Kti``;
        a user's law's PARAMS), the wall's ``wall_K``, ``wall_D`` (every wall alike with
        [[obstacles]]), and plant parameters (``m_obj``, ``I_obj``, ``arm1.k``, ``arm2.m1``,
        ...), geometric ones too (``arm1.l1``, ``arm2.base_x``, ``arm3.grasp_y``, a weld's
        ``angle``: the start's joints move with them, as the closed chain closes elsewhere). The
        elbow branches (``arm1.elbow``) and the desired internal forces are refused.
    objective : dict of str to float
        ``{term: weight}`` over COST_TERMS: pose_err_sq, ee_err_sq, internal_err_sq, torque_sq,
        contact_force_sq (integrals over the run, docs/signals.md).
    values : dict of str to float, optional
        Parameter values of this run by the same names (any of them, differentiated or not).
    window : (float, float), optional
        ``(t0, t1)`` [s]: the integral costs are summed over the control samples with
        t0 <= t < t1 only (and before the end). Default: the whole run.
    system : System, optional
        A loaded system to reuse.
    overrides : dict, optional
        Scenario fields (as `run_scenario`'s keywords, e.g. ``{"duration": 5.0}``).
    store : bool
        Keep the run's signals in ``result``.

    Returns
    -------
    Sensitivity
        ``value``, ``gradient`` (p,), every term and its gradient, the run's metrics.

    Raises
    ------
    StateError
        An unknown or refused parameter name, a bad objective or window.
    KernelError
        The tangent kernels are not generated yet and coopdyn_derive is not installed.

    Examples
    --------
    >>> import coopdyn
    >>> s = coopdyn.sensitivity("mic_flexible", ["Kp", "Kd", "arm1.k"], {"pose_err_sq": 1.0, "torque_sq": 1e-6},
    ...                         overrides={"duration": 1.0})
    >>> s.success, s.gradient.shape, s.n_simulations, s.terms["pose_err_sq"] == s.metrics["pose_err_sq"]
    (True, (3,), 1, True)

    Notes
    -----
    The gradient is the derivative of the sampled loop along the run's own switching pattern:
    a torque saturated at a sample does not respond to the parameters there, an anti-windup
    state held at a sample stays held, the contact force is differentiated on the side of its
    kink the run is on. Where a small change of a parameter would change that pattern (a torque
    reaching its limit, contact beginning one sample earlier), the objective has a kink or a
    small jump that the gradient does not see (docs/sensitivity.md).
    """
    objective = _check_objective(objective)
    setup = _setup(scenario, params, values, system, overrides)
    w0, w1 = _check_window(window, setup[0].duration)
    return _run(*setup, objective, w0, w1, store)


def _run(plan, names, seed, drho2, own, start, objective, w0, w1, store) -> Sensitivity:
    tg = _tangents(plan, _kinds(plan, seed))
    m = tg.meta
    nd = len(names)
    ns = m["ny"] + m["nx"] + m["nj"]
    if seed.shape[1] != m["nth"]:
        raise KernelError(f"sensitivity: the tangent kernels take {m['nth']} parameters, the run has "
                          f"{seed.shape[1]}: delete the cache folder {tg.folder}")
    lanes = lanes_for(nd)
    lib, sample, step = tg.single(lanes)
    nb = max(1, -(-nd // lanes))
    # direction j is lane j % lanes of block j // lanes
    S = _lanes_array((nb, ns), lanes)
    seed_b, drho2_b = _lanes_array((nb, m["nth"]), lanes), _lanes_array((nb,), lanes)
    dq0_b = _lanes_array((nb, m["nj"]), lanes)
    dy0, dq0 = start
    for j in range(nd):
        seed_b[j // lanes, :, j % lanes] = seed[j]
        drho2_b[j // lanes, j % lanes] = drho2[j]
        S[j // lanes, :m["ny"], j % lanes] = dy0[j]  # the start's tangent (geometric parameters)
        dq0_b[j // lanes, :, j % lanes] = dq0[j]
    J, dJ = np.zeros(len(COST_TERMS)), _lanes_array((nb, len(COST_TERMS)), lanes)
    tpk, dtpk = np.zeros(1), _lanes_array((nb,), lanes)
    ctx = _Ctx(nb, S.ctypes.data, seed_b.ctypes.data, drho2_b.ctypes.data, dq0_b.ctypes.data, plan.mpar[4], w0, w1,
               plan.mpar[2], plan.mpar[5], J.ctypes.data, dJ.ctypes.data, tpk.ctypes.data, dtpk.ctypes.data, 0, 0)
    hooks = _Hooks(ctypes.addressof(ctx), sample, step)
    t0 = time.perf_counter()
    r = execute(plan, store=store, raise_on_failure=False, metrics=True, sens=hooks)
    seconds = time.perf_counter() - t0
    dJ = dJ.transpose(0, 2, 1).reshape(nb * lanes, len(COST_TERMS))[:nd]
    terms = dict(zip(COST_TERMS, J.tolist()))
    terms["torque_peak"] = float(tpk[0])
    grads = {k: dJ[:, i].copy() for i, k in enumerate(COST_TERMS)}
    grads["torque_peak"] = dtpk.reshape(-1)[:nd].copy()
    value = float(sum(w * terms[k] for k, w in objective.items()))
    grad = sum((w * grads[k] for k, w in objective.items()), np.zeros(nd))
    return Sensitivity(value, grad, list(names), own.copy(), terms, grads, dict(r.metrics), r if store else None,
                       bool(r.success), r.message, 1, seconds,
                       {"objective": dict(objective), "window": [w0, w1], "samples": int(ctx.n_samples),
                        "steps": int(ctx.n_steps), "law": plan.law.name, "mode": plan.mode,
                        "lanes": lanes, "kinds": list(tg.meta["kinds"])})


LAYOUTS = ("auto", "members", "directions")


class _CtxV(ctypes.Structure):
    """derive/studies/sensitivity.py's cd_sens_v_ctx (a batch call)."""
    _fields_ = [("n_mem", ctypes.c_longlong), ("S", ctypes.c_void_p), ("seed", ctypes.c_void_p),
                ("drho2", ctypes.c_void_p), ("dq0", ctypes.c_void_p), ("rho2", ctypes.c_void_p), ("w0", ctypes.c_double),
                ("w1", ctypes.c_double), ("t_end", ctypes.c_double), ("wq", ctypes.c_double),
                ("J", ctypes.c_void_p), ("dJ", ctypes.c_void_p), ("tpk", ctypes.c_void_p),
                ("dtpk", ctypes.c_void_p), ("n_samples", ctypes.c_longlong), ("n_steps", ctypes.c_longlong)]


def _layout(tg, n_mem, nd, lanes, threads, n_sub) -> str:
    """The faster layout of a batch of n_mem members with nd directions each, by the kernels'
    operation counts (sens.json "ops": nominal and tangent operations of the sample and the step;
    the loops' own work is about the nominal part). A lane block of lanes members is one vector
    operation wide; a single run's block of L directions is ceil(L / lanes) of them."""
    ops = tg.meta["ops"]
    nom = ops["step"][0] + 2 * ops["sample"][0] / n_sub   # the loop's step and law, the sample kernel's nominal
    tan = ops["step"][1] + ops["sample"][1] / n_sub
    L = lanes_for(nd)
    blocks_d = max(1, -(-nd // L))
    per_member = nom + (blocks_d - 1) * (ops["step"][0] + ops["sample"][0] / n_sub) + blocks_d * -(-L // lanes) * tan
    per_block = nom + max(nd, 1) * tan
    blocks = -(-n_mem // lanes)
    directions = -(-n_mem // threads) * per_member  # each thread runs its share, one after the other
    members = -(-blocks // threads) * per_block
    return "members" if members < directions else "directions"


def sensitivity_batch(scenario, params=(), objective=None, *, members=(), window=None, system=None,
                      overrides: dict | None = None, threads: int | None = None, layout: str = "auto") -> list:
    """`sensitivity` for several members (parameter values) of one scenario, in the SIMD batch
    engine.

    Parameters
    ----------
    scenario, params, objective, window, system, overrides :
        As for `sensitivity`.
    members : sequence of dict
        One ``values`` dict per member.
    threads : int, optional
        Worker threads (default: the CPU count).
    layout : {"auto", "members", "directions"}
        ``"members"``: members in the SIMD lanes of the batch loop (`coopdyn.rollout`'s engine),
        every direction of a member beside its nominal values; ``"directions"``: one single run
        per member on the threads, its directions in lanes (as `sensitivity`). ``"auto"`` picks
        the faster for the number of members and directions (from the kernels' operation
        counts): members in lanes once there are enough of them to fill the lanes of every
        thread, unless each has many directions.

    Returns
    -------
    list of Sensitivity
        In the order of `members`; each equals `sensitivity(..., values=member)` bit for bit
        (value, gradient, terms, metrics), in either layout. ``seconds`` is the whole batch's
        wall time, ``attrs["layout"]`` the layout used.

    Raises
    ------
    StateError
        As `sensitivity`, for the first bad member; an unknown layout or thread count.
    """
    if layout not in LAYOUTS:
        raise StateError(f"layout: expected one of {', '.join(LAYOUTS)}, got {layout!r}")
    threads = threads or os.cpu_count() or 1
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise StateError(f"threads: expected an integer >= 1, got {threads!r}")
    objective = _check_objective(objective)
    if system is None or isinstance(system, (str, Path)):  # load the scenario's system once for every member
        system = scenario_args(scenario, system=system, **dict(overrides or {}))[0]
    with inert_warning_once():  # the members share their parameters and mode: one warning
        setups = [_setup(scenario, params, mv, system, overrides) for mv in members]
    if not setups:
        return []
    w0, w1 = _check_window(window, setups[0][0].duration)
    t0 = time.perf_counter()
    nd = len(setups[0][1])
    tg = _tangents(setups[0][0], _kinds(setups[0][0], setups[0][2]))
    lanes = setups[0][0].system.batch_loop(setups[0][0].mode)[1]
    if layout == "auto":
        layout = _layout(tg, len(setups), nd, lanes, threads, setups[0][0].n_sub)
    if layout == "directions":
        for st in setups:  # generate and compile once, before the threads
            _tangents(st[0], _kinds(st[0], st[2])).single(lanes_for(nd))
        with ThreadPoolExecutor(max_workers=threads) as ex:
            out = list(ex.map(lambda s: _run(*s, objective, w0, w1, False), setups))
    else:
        out = _run_members(setups, objective, w0, w1, threads)
    seconds = time.perf_counter() - t0
    for s in out:
        s.seconds = seconds
        s.attrs["layout"] = layout
    return out


def _run_members(setups, objective, w0, w1, threads) -> list:
    """sensitivity_batch with members in lanes: the batch loop of coopdyn.batch, its sensitivity
    hooks set per call (a chunk of whole lane blocks on one thread)."""
    from .batch import _run_group
    plans = [st[0] for st in setups]
    groups = {}
    for i, p in enumerate(plans):  # as rollout groups them, and by the kinds of the kernels
        groups.setdefault((p.mode, id(p.law), p.pp.size, p.dt, p.n_steps, p.n_sub, p.sing_tol,
                           _kinds(p, setups[i][2])), []).append(i)
    out = [None] * len(plans)
    for key, idx in groups.items():
        g = [setups[i] for i in idx]
        p0 = g[0][0]
        tg = _tangents(p0, key[-1])
        m = tg.meta
        nd = len(g[0][1])
        ND = max(nd, 1)
        lib, sample, step = tg.members(ND)
        lanes = p0.system.batch_loop(p0.mode)[1]
        if lib.cd_sens_v_lanes() != lanes:
            raise KernelError(f"sensitivity: the batch loop runs {lanes} lanes, the tangent kernels "
                              f"{lib.cd_sens_v_lanes()}: both must be compiled with the same COOPDYN_SIMD_FLAGS")
        ns, nth, nc = m["ny"] + m["nx"] + m["nj"], m["nth"], len(COST_TERMS)
        n = len(g)
        nb = -(-n // lanes)
        S = _lanes_array((nb, ns, ND), lanes)
        seed_b, drho2_b = _lanes_array((nb, nth, ND), lanes), _lanes_array((nb, ND), lanes)
        dq0_b = _lanes_array((nb, m["nj"], ND), lanes)
        for j, st in enumerate(g):
            dy0, dq0 = st[5]
            for d in range(nd):
                seed_b[j // lanes, :, d, j % lanes] = st[2][d]
                drho2_b[j // lanes, d, j % lanes] = st[3][d]
                S[j // lanes, :m["ny"], d, j % lanes] = dy0[d]
                dq0_b[j // lanes, :, d, j % lanes] = dq0[d]
        rho2 = np.ascontiguousarray([st[0].mpar[4] for st in g])
        J, tpk = np.zeros((n, nc)), np.zeros(n)
        dJ, dtpk = _lanes_array((nb, nc, ND), lanes), _lanes_array((nb, ND), lanes)
        keep = []

        def hooks(a, b):  # the chunk of members a..b (whole blocks): its own view of the arrays
            ba, bb = a // lanes, -(-b // lanes)
            ctx = _CtxV(b - a, S[ba:bb].ctypes.data, seed_b[ba:bb].ctypes.data, drho2_b[ba:bb].ctypes.data,
                        dq0_b[ba:bb].ctypes.data, rho2[a:b].ctypes.data, w0, w1, p0.mpar[2], p0.mpar[5], J[a:b].ctypes.data,
                        dJ[ba:bb].ctypes.data, tpk[a:b].ctypes.data, dtpk[ba:bb].ctypes.data, 0, 0)
            h = _Hooks(ctypes.addressof(ctx), sample, step)
            keep.append((ctx, h))
            return h
        rows, results = [None] * n, [None] * n
        _run_group([st[0] for st in g], list(range(n)), False, threads, rows, results, sens=hooks)
        dJm = dJ.transpose(0, 3, 2, 1).reshape(nb * lanes, ND, nc)[:n]
        dtpm = dtpk.transpose(0, 2, 1).reshape(nb * lanes, ND)[:n]
        for j, (i, st) in enumerate(zip(idx, g)):
            plan, names, _, _, own, _ = st
            row = rows[j]
            terms = dict(zip(COST_TERMS, J[j].tolist()))
            terms["torque_peak"] = float(tpk[j])
            grads = {k: dJm[j, :nd, c].copy() for c, k in enumerate(COST_TERMS)}
            grads["torque_peak"] = dtpm[j, :nd].copy()
            out[i] = Sensitivity(float(sum(w * terms[k] for k, w in objective.items())),
                                 sum((w * grads[k] for k, w in objective.items()), np.zeros(nd)), list(names),
                                 own.copy(), terms, grads,
                                 {k: v for k, v in row.items() if k not in ("success", "message", "stopped_at")},
                                 None, bool(row["success"]), row["message"], 1, 0.0,
                                 {"objective": dict(objective), "window": [w0, w1], "law": plan.law.name,
                                  "mode": plan.mode, "lanes": lanes, "kinds": list(m["kinds"])})
    return out


__all__ = ["Sensitivity", "sensitivity", "sensitivity_batch", "COST_TERMS", "GRADIENT_TERMS", "WALL_PARAMS", "LAYOUTS"]
