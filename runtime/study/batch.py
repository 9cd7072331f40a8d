"""Batch rollouts: many closed-loop runs of one scenario, each member with its own run-time
parameters and initial state, in compiled code.

    batch = coopdyn.rollout("mic_flexible_contact", params={"Kp": [30.0, 300.0, 3000.0]})
    batch.metrics            # pandas DataFrame: one row per member, its parameters and metrics
    batch.signals            # with record="full" or an int k: one RunResult per member
    batch.signal("pose")     # the same stacked batch first: (N, T, 3), NaN after a member stopped

Engines: "simd" (default) steps CD_LANES members at once in SIMD lanes (structure-of-arrays
kernels printed by derive/codegen/simd.py; 8 lanes with AVX-512, else 4) and spreads lane blocks over
threads; "scalar" runs each member with the single-run loop on a thread pool. Both give every
member exactly the single run's numbers (bit for bit).

Parameter names: the law's parameters (a law file's PARAMS; the built-in laws' gains m_des, Kp, Kd,
rho, Kp_null, Kd_null and internal-force gains Kt, Kti), the desired internal forces t_des1.. (per
virtual link, then per weld), the obstacle's stiffness and damping (wall_K, wall_D), and any plant
parameter by its System name (m_obj, I_obj, arm1.k, arm2.d, ...). Values are scalars or 1-D
arrays; arrays of one length N make N members, scalars and length-1 arrays broadcast.
"""
from __future__ import annotations

import contextlib
import contextvars
import ctypes
import os
import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ..loop.control import run
from ..loop.execute import execute
from ..loop.plan import plan_run, record_rows
from ..loop.record import finish, metrics_of
from ..loop.result import RUN_FINALS
from ..core.errors import CoopdynError, InertParameterWarning, StateError
from ..loop.law import load_law
from ..loop.metrics import metric_names
from ..loop.scenario import scenario_args

GAIN_PARAMS = ("m_des", "Kp", "Kd", "rho", "Kp_null", "Kd_null")
INTERNAL_PARAMS = ("Kt", "Kti")
WALL_PARAMS = {"wall_K": "stiffness", "wall_D": "damping"}
ENGINES = ("simd", "scalar")
MAX_RECORD_BYTES = 4 << 30
# Parameters of an arm's flexible grasp: its spring and damper, a weld's rotational ones too.
GRASP_SPRING_PARAMS = {"k": "grasp stiffness", "d": "grasp damping", "k_rot": "rotational grasp stiffness",
                       "d_rot": "rotational grasp damping"}
_INERT_WARNED = contextvars.ContextVar("inert_warned", default=None)  # see inert_warning_once
_dp = ctypes.POINTER(ctypes.c_double)
_lp = ctypes.POINTER(ctypes.c_longlong)


@dataclass
class Batch:
    """Result of `rollout`.

    Attributes
    ----------
    metrics : pandas.DataFrame
        One row per member: its parameters, the metrics of
        :func:`coopdyn.metrics.metric_names`, ``stopped_at`` [s] (NaN unless the run failed),
        ``success`` and ``message``.
    signals : list of RunResult or None
        One per member when samples were recorded (None for a member refused before running);
        None with ``record="metrics"``.
    params : dict
        The members' parameters as given.
    """
    metrics: object
    signals: list | None
    params: dict

    def __len__(self):
        return len(self.metrics)

    def signal(self, name: str) -> np.ndarray:
        """One recorded signal of every member, batch first: (N, T, ...) where a single run's is
        (T, ...), T the longest record. Samples after a member stopped, and every sample of a member
        refused before running, are NaN. Needs record="full" or an int k."""
        if self.signals is None:
            raise StateError("batch.signal: nothing was recorded; roll out with record='full' or an integer k")
        ran = [r for r in self.signals if r is not None]
        if not ran:
            raise StateError("batch.signal: every member was refused before running")
        from ..loop.result import ALIASES
        name = ALIASES.get(name, name)
        if name not in ran[0].signals:
            raise StateError(f"batch.signal: no signal '{name}'; signals: {', '.join(ran[0].signals)}")
        shape = np.asarray(ran[0].signals[name]).shape
        if name in RUN_FINALS:  # per run, not per sample: (N, ...)
            t, out = None, np.full((len(self.signals),) + shape, np.nan)
        else:
            t = max(len(r) for r in ran)
            out = np.full((len(self.signals), t) + shape[1:], np.nan)
        for i, r in enumerate(self.signals):
            if r is not None:
                v = np.asarray(r.signals[name], dtype=float)
                if t is None:
                    out[i] = v
                else:
                    out[i, :len(v)] = v
        return out


def _members(params: dict, n_initial: int) -> tuple[int, dict]:
    arrays = {}
    for k, v in params.items():
        a = np.asarray(v, dtype=float).reshape(-1)
        if a.size == 0 or not np.all(np.isfinite(a)):
            raise StateError(f"params['{k}']: expected finite numbers, got {v!r}")
        arrays[k] = a
    sizes = {a.size for a in arrays.values()} - {1}
    if n_initial > 1:
        sizes.add(n_initial)
    if len(sizes) > 1:
        raise StateError(f"params: arrays of different lengths {sorted(sizes)} cannot broadcast "
                         f"({', '.join(f'{k}: {a.size}' for k, a in arrays.items())}"
                         f"{f', initial: {n_initial}' if n_initial > 1 else ''})")
    n = sizes.pop() if sizes else 1
    return n, {k: np.broadcast_to(a, (n,)) for k, a in arrays.items()}


def _initial(initial, nq):
    """initial = (q0, qd0): each (nq,) or (N, nq). Returns (q0 (N, nq), qd0 (N, nq)) or None."""
    if initial is None:
        return None
    try:
        q0, qd0 = initial
        q0 = np.atleast_2d(np.asarray(q0, dtype=float))
        qd0 = np.atleast_2d(np.asarray(qd0, dtype=float))
    except (TypeError, ValueError):
        raise StateError(f"initial: expected (q0, qd0), each of shape ({nq},) or (N, {nq}), got {initial!r}") from None
    if q0.ndim != 2 or qd0.ndim != 2 or q0.shape[1] != nq or qd0.shape[1] != nq:
        raise StateError(f"initial: expected (q0, qd0), each of shape ({nq},) or (N, {nq}); "
                         f"got {q0.shape} and {qd0.shape}")
    if q0.shape[0] != qd0.shape[0] and 1 not in (q0.shape[0], qd0.shape[0]):
        raise StateError(f"initial: q0 has {q0.shape[0]} members and qd0 {qd0.shape[0]}: they cannot broadcast")
    m = max(q0.shape[0], qd0.shape[0])
    return np.broadcast_to(q0, (m, nq)), np.broadcast_to(qd0, (m, nq))


def rollout(scenario, *, params: dict | None = None, initial=None, record="metrics", threads: int | None = None,
            system=None, overrides: dict | None = None, engine: str = "simd") -> Batch:
    """Run `scenario` once per member of `params`: many closed loops in compiled code.

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario ``.toml`` (as for `run_scenario`).
    params : dict, optional
        ``{name: scalar or (N,) array}``: gains (``m_des``, ``Kp``, ``Kd``, ``rho``), tension
        gains and set points (``Kt``, ``Kti``, ``t_des1``, ...), wall stiffness and damping
        (``wall_K``, ``wall_D``) and plant parameters by name (``m_obj``, ``arm1.k``, ...).
        Arrays of one length N make N members; scalars and length-1 arrays broadcast.
    initial : (ndarray, ndarray), optional
        ``(q0, qd0)``, each (nq,) or (N, nq) full coordinates, made consistent per member;
        default the scenario's start.
    record : {"metrics", "full"} or int
        ``"metrics"``: no samples kept (memory per member does not grow with the duration);
        ``"full"``: every step; an int k: every k-th step. The metrics are accumulated at every
        control period whatever is recorded.
    threads : int, optional
        Worker threads (default: the CPU count).
    system : System, optional
        A loaded system to reuse (its parameters are the members' defaults).
    overrides : dict, optional
        Scenario fields fixed for every member (as `run_scenario`'s keywords, e.g.
        ``{"controller": "aoc"}``); a member's own parameters win inside the tables.
    engine : {"simd", "scalar"}
        ``"simd"`` steps 8 (AVX-512) or 4 members at once in SIMD lanes; ``"scalar"`` runs one
        single-run loop per member. Both give every member its single run's numbers bit for bit.

    Returns
    -------
    Batch
        ``metrics``: a DataFrame of N rows (parameters, metrics, ``stable``, ``stopped_at`` [s],
        ``success``, ``message``); ``signals``: N RunResults (time first) when samples are
        recorded; ``signal(name)``: one signal stacked batch first, (N, T, ...).

    Raises
    ------
    StateError
        An argument or parameter name is invalid (the message names it). A member that is
        refused, diverges or hits a singularity does not raise: it is marked failed with its
        reason and time, and the others go on.

    Examples
    --------
    >>> import coopdyn
    >>> b = coopdyn.rollout("mic_flexible_contact", params={"Kp": [300.0, 3000.0]},
    ...                     overrides={"duration": 0.5}, record=100)
    >>> len(b), list(b.metrics["Kp"]), bool(b.metrics["success"].all())
    (2, [300.0, 3000.0], True)
    >>> b.signal("pose").shape
    (2, 6, 3)
    """
    if record == "metrics":
        every, keep = None, False
    elif record == "full":
        every, keep = 1, True
    elif isinstance(record, int) and not isinstance(record, bool) and record >= 1:
        every, keep = record, True
    else:
        raise StateError(f"record: expected 'metrics', 'full' or an integer >= 1, got {record!r}")
    threads = threads or os.cpu_count() or 1
    if not (isinstance(threads, int) and threads >= 1):
        raise StateError(f"threads: expected an integer >= 1, got {threads!r}")
    if engine not in ENGINES:
        raise StateError(f"engine: expected one of {', '.join(ENGINES)}, got {engine!r}")
    system, kw = scenario_args(scenario, system=system, record_every=every, **dict(overrides or {}))
    nq = system.nq
    ini = _initial(initial, nq)
    n, cols = _members(dict(params or {}), 0 if ini is None else ini[0].shape[0])
    law = load_law(kw["controller"], system)
    kw["controller"] = law
    names = parameter_names(system, law, kw, list(cols))
    plans, rows = [None] * n, [None] * n
    systems, cache = {}, {}
    for i in range(n):
        plant, mkw = member_args(system, law, kw, {k: float(cols[k][i]) for k in cols}, names)
        try:
            key = tuple(sorted(plant.items()))
            if key not in systems:
                systems[key] = system.with_params(plant) if plant else system
            plans[i] = plan_run(systems[key], initial=None if ini is None else (ini[0][i % len(ini[0])],
                                                                                 ini[1][i % len(ini[1])]),
                                _cache=cache, **mkw)
        except CoopdynError as e:
            rows[i] = {"success": False, "message": str(e)}

    todo = [i for i in range(n) if plans[i] is not None]
    columns = metric_names(system.n_arms)
    if keep and todo:
        need = sum(record_rows(plans[i]) * (sum(sz for _, sz in plans[i].law.record_layout(system)) + 1)
                   for i in todo) * 8
        if need > MAX_RECORD_BYTES:
            raise StateError(f"record: keeping every {plans[todo[0]].record_every}-th step of {len(todo)} members "
                             f"needs {need / 2**30:.1f} GiB (limit coopdyn.batch.MAX_RECORD_BYTES = "
                             f"{MAX_RECORD_BYTES / 2**30:.0f} GiB); record every k-th step with a larger k, "
                             f"or record='metrics'")
    results = [None] * n
    if engine == "scalar":
        with ThreadPoolExecutor(max_workers=threads) as ex:
            for i, r in zip(todo, ex.map(lambda i: execute(plans[i], store=keep, raise_on_failure=False), todo)):
                results[i], rows[i] = r, _row(r)
    else:
        groups = {}
        for i in todo:
            p = plans[i]
            groups.setdefault((p.mode, id(p.law), p.pp.size, p.dt, p.n_steps, p.n_sub, p.record_every, p.sing_tol),
                              []).append(i)
        for members in groups.values():
            _run_group([plans[i] for i in members], members, keep, threads, rows, results)
    rows = [{**{k: row.get(k, float("nan")) for k in columns}, "stopped_at": row.get("stopped_at", float("nan")),
             "success": row["success"], "message": row["message"]}
            for row in rows]

    import pandas as pd
    table = pd.DataFrame([{**{k: float(cols[k][i]) for k in cols}, **rows[i]} for i in range(n)])
    return Batch(metrics=table, signals=results if keep else None,
                 params={k: np.asarray(v).tolist() for k, v in cols.items()})



def parameter_names(system, law, kw: dict, given) -> dict:
    """The names a member may set (rollout's params, sensitivity's values and params), checked.

    Parameters
    ----------
    system : System
    law : Law
        The scenario's law.
    kw : dict
        The scenario's run arguments (scenario_args).
    given : list of str
        The names to check.

    Returns
    -------
    dict
        ``law``, ``tdes``, ``wall``, ``plant``: the sets (tuple for tdes) of names of each kind.

    Raises
    ------
    StateError
        A name is unknown (the known ones are listed), a law parameter shares its name with a
        plant, wall or internal-force parameter, or a wall parameter is given for a scenario
        without an obstacle.
    """
    plant_names = set(system.param_names)
    nl = system.layout.n_internal  # internal forces: virtual-link tensions, then one moment per weld
    tdes_names = tuple(f"t_des{j + 1}" for j in range(nl))
    law_names = set(GAIN_PARAMS + INTERNAL_PARAMS) if law.builtin else set(law.params)
    shared = sorted(law_names & (set(tdes_names) | set(WALL_PARAMS) | plant_names))
    if shared:  # one name, two meanings: refuse rather than set both
        raise StateError(f"params: law '{law.name}' declares {shared}, which are also plant, wall or internal-force "
                         f"parameter names; rename them in the law's PARAMS to vary them in a rollout")
    known = law_names | set(tdes_names) | set(WALL_PARAMS) | plant_names
    unknown = [k for k in given if k not in known]
    if unknown:
        raise StateError(f"params: unknown parameter(s) {unknown}; known: law '{law.name}' "
                         f"{', '.join(sorted(law_names, key=lambda k: (k not in law.params, k)))}, "
                         f"internal {', '.join(tdes_names)}, obstacle {', '.join(WALL_PARAMS)}, "
                         f"or a plant parameter ({', '.join(system.param_names[:4])}, ...)")
    if any(k in given for k in WALL_PARAMS) and not (kw["obstacle"] or kw.get("obstacles")):
        raise StateError(f"params: {[k for k in WALL_PARAMS if k in given]} vary the obstacle, but scenario "
                         f"'{kw['attrs']['scenario']}' has none")
    warn_inert(system, law, kw, given)
    return {"law": law_names, "tdes": tdes_names, "wall": set(WALL_PARAMS), "plant": plant_names}


def inert_parameters(system, mode: str, names) -> list[str]:
    """The plant parameters among `names` that cannot act in grasp mode `mode`: the grasp spring
    and damper (``arm<i>.k``, ``arm<i>.d``, a weld's ``k_rot`` and ``d_rot``) of every arm whose
    grasp is rigid there (``mode[i - 1] == "R"``), which the model of that mode does not contain.

    Parameters
    ----------
    system : System
    mode : str
        Grasp mode, one letter per arm (``"R"`` rigid, ``"F"`` flexible).
    names : iterable of str
        Parameter names (rollout's, sensitivity's, tune's).

    Returns
    -------
    list of str
        Those names, each once, in the order given.
    """
    rigid = {f"arm{i + 1}.{p}" for i, m in enumerate(mode) if m == "R" for p in GRASP_SPRING_PARAMS}
    return [k for k in dict.fromkeys(names) if k in rigid and k in system.param_names]


def warn_inert(system, law, kw: dict, names):
    """Warn (`InertParameterWarning`, once per call, or once in `inert_warning_once`) when
    `names` (parameters a rollout, sweep, sensitivity or tuning varies) include some that cannot
    act in the grasp mode of the run arguments `kw` (`inert_parameters`)."""
    try:
        mode = system.mode(kw.get("grasps"))
    except CoopdynError:  # the planning refuses these grasps, naming them
        return
    inert = inert_parameters(system, mode, names)
    seen = _INERT_WARNED.get()
    if not inert or (seen is not None and (tuple(inert), mode) in seen):
        return
    if seen is not None:
        seen.add((tuple(inert), mode))
    what = ", ".join(f"{k} (arm {k.split('.')[0][3:]}'s {GRASP_SPRING_PARAMS[k.split('.')[1]]})" for k in inert)
    user = "" if law.builtin else f"; law '{law.name}' sees them only if it reads them from c.plant"
    warnings.warn(f"params: {what} cannot act in grasp mode {mode}: there the grasp is rigid, the model has no grasp "
                  f"spring or damper, and every value gives the same run{user}", InertParameterWarning, stacklevel=4)


@contextlib.contextmanager
def inert_warning_once(seen: set | None = None):
    """Within, `warn_inert` warns about the same parameters and mode once: for the several
    rollouts of a sweep's chunks, or the simulations of a tuning.

    Parameters
    ----------
    seen : set, optional
        The (parameters, mode) already warned about, kept by the caller across several contexts
        (default: the enclosing context's, else a new set).
    """
    if seen is None:  # nested (a sensitivity batch within a tuning): the outer context's record
        seen = _INERT_WARNED.get()
    token = _INERT_WARNED.set(set() if seen is None else seen)
    try:
        yield
    finally:
        _INERT_WARNED.reset(token)


def member_args(system, law, kw: dict, values: dict, names: dict) -> tuple[dict, dict]:
    """(plant parameters, run arguments) of one member: `values` (name: float, checked by
    parameter_names into `names`) put where `plan_run` takes them: the built-ins' gains and
    tension gains, a user law's params, the wall(s), the desired internal forces t_des<j>, and
    the plant's parameters (returned apart: the member's system is ``system.with_params(plant)``)."""
    plant = {k: v for k, v in values.items() if k in names["plant"]}
    mkw = dict(kw)
    own = () if law.builtin else law.params  # a user's law takes its parameters as params
    for key, vals in (("gains", {k: values[k] for k in GAIN_PARAMS if k in values and law.builtin}),
                      ("internal", {k: values[k] for k in INTERNAL_PARAMS if k in values and law.builtin}),
                      ("params", {k: values[k] for k in own if k in values}),
                      ("obstacle", {WALL_PARAMS[k]: values[k] for k in WALL_PARAMS if k in values})):
        if vals and key == "obstacle" and kw.get("obstacles"):  # every wall of [[obstacles]] alike
            mkw["obstacles"] = [{**w, **vals} for w in kw["obstacles"]]
        elif vals:
            mkw[key] = {**(mkw[key] or {}), **vals}
    tdes_names = names["tdes"]
    if any(k in values for k in tdes_names):
        internal = dict(mkw["internal"] or {})
        t = np.array(internal.get("t_des", np.zeros(len(tdes_names))), dtype=float).reshape(-1).copy()
        for j, k in enumerate(tdes_names):
            if k in values and j < t.size:
                t[j] = values[k]
        internal["t_des"] = t
        mkw["internal"] = internal
    return plant, mkw


def _run_group(plans, members, keep, threads, rows, results, sens=None):
    """Members sharing mode, law and timing: one SIMD batch call per chunk of lanes, on threads.
    sens: None, or sens(a, b) -> the batch loop's sensitivity hooks (coopdyn.sensitivity's
    cd_sens_v_t) for the chunk of members a..b, which always starts at a whole lane block."""
    p0 = plans[0]
    system, law = p0.system, p0.law
    f, lanes = system.batch_loop(p0.mode)
    claw = law.c_law(batch=True, lanes=lanes)
    m = len(plans)
    man = system.manifest
    n_met, n_rec_row = len(man["metric_names"]), sum(sz for _, sz in law.record_layout(system))
    rows_per = record_rows(p0) if keep else 1
    stack = lambda get: np.ascontiguousarray(np.stack([np.asarray(get(p), dtype=float) for p in plans]))  # noqa: E731
    y0, qref, lp, sched = stack(lambda p: p.y0), stack(lambda p: p.qref), stack(lambda p: p.lp), stack(lambda p: p.sched)
    pp, wp, w, mpar = stack(lambda p: p.pp), stack(lambda p: p.wp), stack(lambda p: p.w), stack(lambda p: p.mpar)
    par, tau_max = stack(lambda p: p.system.params), stack(lambda p: p.system.torque_limits)
    measure = np.ascontiguousarray([p.measure for p in plans], dtype=np.int64)
    rec_t = np.zeros((m, rows_per)) if keep else None
    rec = np.zeros((m, rows_per, n_rec_row)) if keep else None
    sat_time, y_final = np.zeros((m, tau_max.shape[1])), np.zeros_like(y0)
    info, metrics = np.zeros((m, 4), dtype=np.int64), np.full((m, n_met), np.nan)
    sizes = {"law.nlp": len(law.params), "rows": rows_per, "nrec": n_rec_row, "ntask": pp.shape[1]}

    def part(a, start, stop):
        return None if a is None else a[start:stop]

    def chunk(bounds):
        a, b = bounds
        f(sizes, members=b - a, law=claw, n_mem=b - a, y0=y0[a:b], qref0=qref[a:b], p=par[a:b], lp=lp[a:b],
          sched=sched[a:b], ntask=pp.shape[1], task_data=pp[a:b], wp=wp[a:b], w_ext=w[a:b], tau_max=tau_max[a:b], measure=measure[a:b],
          mpar=mpar[a:b], dt=p0.dt, n_steps=p0.n_steps, n_sub=p0.n_sub, every=p0.record_every,
          sing_tol=p0.sing_tol, rec_rows=rows_per, rec_t=part(rec_t, a, b), rec=part(rec, a, b),
          sat_time=sat_time[a:b], y_final=y_final[a:b], info=info[a:b], metrics=metrics[a:b],
          sens=None if sens is None else sens(a, b))

    blocks = -(-m // lanes)
    per = max(1, -(-blocks // (4 * threads)))  # several chunks per thread: members that fail early even out
    bounds = [(a, min(m, a + per * lanes)) for a in range(0, m, per * lanes)]
    with ThreadPoolExecutor(max_workers=threads) as ex:
        list(ex.map(chunk, bounds))
    for j, (i, p) in enumerate(zip(members, plans)):
        if keep or info[j, 1]:
            r = finish(p, rec_t[j] if keep else None, rec[j] if keep else None, info[j], sat_time[j], metrics[j],
                       y_final[j], raise_on_failure=False)
            results[i] = r if keep else None
            rows[i] = _row(r)
        else:  # a completed metrics-only member: its row without building a RunResult
            rows[i] = {**metrics_of(system, metrics[j], True), "success": True, "message": "completed"}


def _row(r) -> dict:
    """A member's table row from its RunResult (metrics, outcome, when it stopped)."""
    return {**r.metrics, "success": r.success, "message": r.message,
            "stopped_at": r.attrs.get("stopped_at", float("nan"))}


def run_with_values(scenario, values: dict, overrides=None, system=None, **kw):
    """Run a scenario with parameters set by the names `tune` uses.

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario ``.toml``.
    values : dict of str to float
        By the names `coopdyn.rollout` and `coopdyn.sensitivity` take, set the way they set them
        (`coopdyn.batch.member_args`): the built-ins' gains and ``Kt``/``Kti``, a law file's
        parameters, plant parameters (a copy of the system, `System.with_params`), ``wall_K`` and
        ``wall_D`` (every wall alike), so the run is the one the sensitivities were computed on.
    overrides : dict, optional
        Scenario fields as `coopdyn.run_scenario` takes them; tables are merged with the above.
    system : System, optional
        A loaded system to use instead of the scenario's.
    **kw
        More arguments of `coopdyn.run_scenario` (``record_every``, ``raise_on_failure``; default
        False: a failed run is returned with ``success`` False).

    Returns
    -------
    RunResult
    """
    sys_, args = scenario_args(scenario, system=system, record_every=kw.pop("record_every", None),
                               **dict(overrides or {}))
    law = load_law(args["controller"], sys_)
    args["controller"] = law
    vals = {k: float(v) for k, v in values.items()}
    plant, mkw = member_args(sys_, law, args, vals, parameter_names(sys_, law, args, list(vals)))
    kw.setdefault("raise_on_failure", False)
    return run(sys_.with_params(plant) if plant else sys_, **mkw, **kw)
