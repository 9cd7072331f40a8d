"""Gradient-based tuning of a scenario's parameters on the sensitivities (docs/tuning.md).

    res = coopdyn.tune("mic_flexible", params={"Kp": (30, 3000), "Kd": (6, 600), "m_des": (10, 100)},
                       objective={"pose_err_sq": 1.0, "torque_sq": 1e-6}, constraints={"torque_peak": 100.0})
    res.best, res.objective, res.n_simulations
    res.history              # one row per simulation: parameters, objective, gradient norm, terms
    res.to_csv("history.csv"); res.plot("tune.png")

The objective and its gradient come from `coopdyn.sensitivity` (one simulation per point, with its
pathwise derivatives; several starts' points together from `coopdyn.sensitivity_batch`);
scipy.optimize.minimize (L-BFGS-B, SLSQP or trust-constr, with bounds) moves the parameters. Tune files and ``coopdyn tune TUNE.toml``: `load_tune`; the user page is
docs/tuning.md.
"""
from __future__ import annotations

import json
import math
import numbers
import sys
import threading
import time
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .batch import WALL_PARAMS, inert_warning_once, run_with_values  # noqa: F401  (coopdyn.tune.run_with_values)
from ..core.errors import CoopdynError, SimulationError, SpecError, StateError

METHODS = ("L-BFGS-B", "SLSQP", "trust-constr")
# The integral costs (coopdyn.signals' metrics of the same names): objective terms and constraints.
OBJECTIVE_TERMS = ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "contact_force_sq")
# Metrics with a gradient from coopdyn.sensitivity: only these may be constrained.
CONSTRAINT_TERMS = OBJECTIVE_TERMS + ("torque_peak",)
WALL_NAMES = WALL_PARAMS  # rollout's and sensitivity's names of the wall's stiffness and damping
# Fields of a tune file (load_tune).
TOP = ("name", "description", "scenario", "method", "log", "max_iter", "starts", "seed", "tol", "window",
       "penalty", "ctol", "start", "params", "objective", "constraints", "overrides")
AL_ROUNDS = 10  # at most this many L-BFGS-B rounds of the augmented Lagrangian (constraints)
FAIL_STEP = 10.0  # a failed run's stand-in objective: the anchor's + FAIL_STEP * max(1, |anchor's|) (scaled)


def _sensitivity():
    """coopdyn.sensitivity, imported on first use: the one place tune() gets its objective and
    gradient from (tests replace this function)."""
    try:
        from .sensitivity import sensitivity
    except ImportError as e:
        raise CoopdynError(f"coopdyn.tune needs coopdyn.sensitivity (the objective's gradients), which this "
                           f"installation does not have ({e})") from None
    return sensitivity


def _sensitivity_batch():
    """coopdyn.sensitivity_batch, imported on first use: how tune() simulates the points of several
    starts at once (tests replace this function)."""
    try:
        from .sensitivity import sensitivity_batch
    except ImportError as e:
        raise CoopdynError(f"coopdyn.tune needs coopdyn.sensitivity (the objective's gradients), which this "
                           f"installation does not have ({e})") from None
    return sensitivity_batch


# ---------------------------------------------------------------------------------------------
# Checks shared by tune() and load_tune(): each problem is (field, message), the field dotted.

def _is_num(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_)) and math.isfinite(v)


def _problems(params, objective, constraints, method, log, max_iter, starts, seed, tol, window, start, penalty,
              ctol) -> list:
    P = []
    if not isinstance(params, dict) or not params:
        P.append(("params", f"expected a table of name = [low, high], at least one, found {params!r}"))
        params = {}
    bounds = {}
    for k, b in params.items():
        if not isinstance(k, str):
            P.append((f"params.{k!r}", "expected a parameter name (a string)"))
            continue
        try:
            lo, hi = b
        except (TypeError, ValueError):
            P.append((f"params.{k}", f"expected [low, high], found {b!r}"))
            continue
        if not (_is_num(lo) and _is_num(hi)):
            P.append((f"params.{k}", f"expected two finite numbers [low, high], found {b!r}"))
        elif lo >= hi:
            P.append((f"params.{k}", f"low >= high ({lo} >= {hi}): expected low < high"))
        elif log and lo <= 0:
            P.append((f"params.{k}", f"a log parameter needs low > 0, found low = {lo} (or set log = false)"))
        else:
            bounds[k] = (float(lo), float(hi))
    if not isinstance(objective, dict) or not objective:
        P.append(("objective", f"expected a table of term = weight, at least one (terms: "
                               f"{', '.join(OBJECTIVE_TERMS)}), found {objective!r}"))
    else:
        for k, w in objective.items():
            if k not in OBJECTIVE_TERMS:
                P.append((f"objective.{k}", f"unknown term (terms: {', '.join(OBJECTIVE_TERMS)})"))
            elif not _is_num(w) or w < 0:
                P.append((f"objective.{k}", f"expected a weight >= 0, found {w!r}"))
        if all(k in OBJECTIVE_TERMS and _is_num(w) and w >= 0 for k, w in objective.items()) \
                and not any(w > 0 for w in objective.values()):
            P.append(("objective", "every weight is 0: nothing to minimise"))
    if constraints is not None:
        if not isinstance(constraints, dict):
            P.append(("constraints", f"expected a table of metric = upper bound, found {constraints!r}"))
        else:
            for k, ub in constraints.items():
                if k not in CONSTRAINT_TERMS:
                    P.append((f"constraints.{k}", f"cannot be constrained: only metrics with a gradient can be "
                                                  f"({', '.join(CONSTRAINT_TERMS)})"))
                elif not _is_num(ub) or ub <= 0:
                    P.append((f"constraints.{k}", f"expected an upper bound > 0, found {ub!r}"))
    if method not in METHODS:
        P.append(("method", f"expected one of {', '.join(METHODS)}, found {method!r}"))
    if not isinstance(log, (bool, np.bool_)):
        P.append(("log", f"expected true or false, found {log!r}"))
    if isinstance(max_iter, bool) or not isinstance(max_iter, numbers.Integral) or max_iter < 1:
        P.append(("max_iter", f"expected an integer >= 1, found {max_iter!r}"))
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        P.append(("seed", f"expected an integer, found {seed!r}"))
    if tol is not None and (not _is_num(tol) or tol <= 0):
        P.append(("tol", f"expected a number > 0, found {tol!r}"))
    if not _is_num(penalty) or penalty <= 0:
        P.append(("penalty", f"expected a number > 0, found {penalty!r}"))
    if not _is_num(ctol) or ctol < 0:
        P.append(("ctol", f"expected a number >= 0, found {ctol!r}"))
    if window is not None:
        try:
            t0, t1 = window
            ok = _is_num(t0) and _is_num(t1) and 0 <= t0 < t1
        except (TypeError, ValueError):
            ok = False
        if not ok:
            P.append(("window", f"expected [t0, t1] [s] with 0 <= t0 < t1, found {window!r}"))

    def point(d, where):
        if not isinstance(d, dict):
            P.append((where, f"expected a table of name = value, found {d!r}"))
            return
        for k, v in d.items():
            if k not in params:
                P.append((f"{where}.{k}", f"not a tuned parameter (tuned: {', '.join(map(str, params))})"))
            elif not _is_num(v):
                P.append((f"{where}.{k}", f"expected a finite number, found {v!r}"))
            elif k in bounds and not bounds[k][0] <= v <= bounds[k][1]:
                P.append((f"{where}.{k}", f"{v} is outside the bounds [{bounds[k][0]}, {bounds[k][1]}]"))
    if start is not None:
        point(start, "start")
    if isinstance(starts, list):
        for i, d in enumerate(starts):
            point(d, f"starts[{i}]")
    elif isinstance(starts, bool) or not isinstance(starts, numbers.Integral) or starts < 1:
        P.append(("starts", f"expected an integer >= 1 or a list of tables of start values, found {starts!r}"))
    return P


def known_params(scenario, overrides=None, system=None) -> tuple:
    """The names `tune` (and `coopdyn.sensitivity`) accept for a scenario.

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario ``.toml``.
    overrides : dict, optional
        Scenario fields as `coopdyn.run_scenario` takes them (e.g. another ``controller``).
    system : System, optional
        A loaded system to use instead of the scenario's.

    Returns
    -------
    tuple of str
        The law's parameters by bare name (``m_des``, ``Kp``, ``Kd``, ``rho``, ``Kt``, ``Kti``, ... or
        a law file's ``PARAMS``), the plant's (``System.param_names``: ``arm1.k``, ``m_obj``, ...),
        then the wall's ``wall_K`` [N/m] and ``wall_D`` [N s/m].
    """
    from ..loop.law import load_law
    from ..loop.scenario import scenario_args
    sys_, kw = scenario_args(scenario, system=system, **dict(overrides or {}))
    return tuple(load_law(kw["controller"], sys_).params) + tuple(sys_.param_names) + tuple(WALL_NAMES)


# ---------------------------------------------------------------------------------------------
# The result

@dataclass
class TuneResult:
    """Result of `tune`.

    Attributes
    ----------
    best : dict of str to float
        The best parameters found: the successful run of lowest objective among those within the
        bounds that satisfy the constraints (to ``ctol``); if none satisfies them, the least
        violating one (`success` is then False).
    objective : float
        Its objective (the weighted sum of the objective terms; NaN if no run succeeded).
    start : dict of str to float
        The first start: the scenario's values clipped into the bounds (or ``start``).
    start_objective : float
        The objective there (NaN if that run failed).
    history : pandas.DataFrame
        One row per simulation, in order: ``evaluation`` (0, 1, ...), ``start`` (index of the
        start whose optimiser asked for it), ``iteration`` (the optimiser's iteration it belongs to;
        0 the start point, -1 the scenario's own run outside the bounds), ``iterate`` (True for the
        points the optimiser accepted, and each start point), each parameter, ``objective``,
        ``grad_norm`` (the norm of d objective / d x, x the optimisation variables: log(theta) with
        ``log=True``), the terms (every integral cost and ``torque_peak``), ``feasible``,
        ``success``, ``message`` and ``seconds`` (the wall time since the tuning began when the
        simulation ended [s]). A failed run's objective, gradient and terms are NaN.
    n_simulations : int
        Simulations run (each point once: the optimiser's repeated requests are memoised).
    method : str
        The scipy method.
    message : str
        The optimiser's message per start.
    seconds : float
        Wall time [s].
    success : bool
        Some start's optimiser converged and `best` satisfies the constraints.
    terms : dict of str to float
        Every term at `best`.
    bounds : dict of str to (float, float)
        The parameters' bounds.
    log : bool
        Whether the optimisation ran in log(theta).
    scenario : str
        The scenario tuned.
    weights : dict of str to float
        The objective's weights.
    constraints : dict of str to float
        The upper bounds.
    overrides : dict
        The scenario overrides of every run.
    window : (float, float) or None
        The cost window [s].
    starts : list of dict
        Per start: ``start`` (its values), ``best_objective``, ``iterations``, ``converged``,
        ``message``.
    """
    best: dict
    objective: float
    start: dict
    start_objective: float
    history: object
    n_simulations: int
    method: str
    message: str
    seconds: float
    success: bool = False
    terms: dict = field(default_factory=dict)
    bounds: dict = field(default_factory=dict)
    log: bool = True
    scenario: str = ""
    weights: dict = field(default_factory=dict)
    constraints: dict = field(default_factory=dict)
    overrides: dict = field(default_factory=dict)
    window: tuple | None = None
    starts: list = field(default_factory=list)

    def to_csv(self, path) -> Path:
        """Write `history` as CSV (one row per simulation; `read_history` reads it back).

        Parameters
        ----------
        path : path
            The file to write.

        Returns
        -------
        pathlib.Path
            `path`.
        """
        path = Path(path)
        self.history.to_csv(path, index=False)
        return path

    def to_toml(self, path) -> Path:
        """Write the best parameters, the start and the outcome as a TOML record.

        Parameters
        ----------
        path : path
            The file to write (``best.toml`` by ``coopdyn tune``).

        Returns
        -------
        pathlib.Path
            `path`. Tables ``[best]``, ``[start]``, ``[terms]``, ``[bounds]`` (``[low, high]`` each)
            and top-level ``scenario``, ``method``, ``objective``, ``start_objective``,
            ``n_simulations``, ``success``, ``message``.
        """
        def val(v):
            if isinstance(v, (bool, np.bool_)):
                return "true" if v else "false"
            if isinstance(v, numbers.Integral):
                return str(int(v))
            if isinstance(v, numbers.Real):
                return repr(float(v))
            if isinstance(v, (list, tuple)):
                return "[" + ", ".join(val(x) for x in v) + "]"
            return json.dumps(str(v))

        def key(k):
            return k if k.replace("_", "").replace("-", "").isalnum() else json.dumps(k)
        lines = ["# coopdyn tune: the best parameters found (coopdyn.tune)",
                 f"scenario = {val(self.scenario)}", f"method = {val(self.method)}", f"log = {val(self.log)}",
                 f"objective = {val(self.objective)}", f"start_objective = {val(self.start_objective)}",
                 f"n_simulations = {val(self.n_simulations)}", f"seconds = {val(self.seconds)}",
                 f"success = {val(self.success)}", f"message = {val(self.message)}"]
        for title, d in (("best", self.best), ("start", self.start), ("terms", self.terms),
                         ("bounds", self.bounds), ("weights", self.weights), ("constraints", self.constraints)):
            lines += ["", f"[{title}]"] + [f"{key(k)} = {val(v)}" for k, v in d.items()]
        path = Path(path)
        path.write_text("\n".join(lines) + "\n")
        return path

    def plot(self, path=None, rerun=True, system=None):
        """The history and the tuned run against the starting run (`coopdyn.plots.plot_tune`).

        Parameters
        ----------
        path : path, optional
            Write the figure here (PNG, PDF or SVG) and close it.
        rerun : bool
            Run the scenario at `start` and at `best` (two ordinary runs) for the time panels;
            False draws the history only.
        system : System, optional
            The system the tuning ran on, if not the scenario's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from .tune_plot import plot_tune
        return plot_tune(self, path=path, rerun=rerun, system=system)


def read_history(path):
    """A history written by `TuneResult.to_csv` (``history.csv`` of ``coopdyn tune``).

    Parameters
    ----------
    path : path
        The CSV file.

    Returns
    -------
    pandas.DataFrame
        The columns of `TuneResult.history`, with their types.
    """
    import pandas as pd
    df = pd.read_csv(path)
    if "message" in df:
        df["message"] = df["message"].fillna("").astype(str)
    for c in ("iterate", "feasible", "success"):
        if c in df:
            df[c] = df[c].astype(bool)
    return df


# ---------------------------------------------------------------------------------------------
# Running the scenario at given values (the plot's runs; tune itself goes through sensitivity)

# ---------------------------------------------------------------------------------------------
# The optimisation

class _Evaluator:
    """The objective and constraints of the optimisation variables x, shared by every start: each
    point simulated once (memoised), the history. One start runs on the calling thread; several
    run together (`_Batcher`), the points their optimisers ask for simulated in one batch."""

    def __init__(self, sens, sens_batch, scenario, names, weights, constraints, window, system, overrides, log,
                 method, penalty, ctol, progress, callback, threads):
        self.sens, self.sens_batch, self.scenario, self.names = sens, sens_batch, scenario, list(names)
        self.weights, self.constraints = dict(weights), dict(constraints or {})
        self.window, self.system, self.overrides = window, system, dict(overrides or {})
        self.log, self.method = log, method
        self.penalty, self.ctol = penalty, ctol
        self.progress, self.callback, self.threads = progress, callback, threads
        self.memo, self.rows, self.exact = {}, [], {}
        self.inert_warned = set()  # an inert parameter is said once for the tuning, not per simulation
        self.lo = self.hi = self.xl = self.xu = None
        self.n_sim = 0
        self.n_starts = 1
        self.batcher = None
        self.t0 = time.perf_counter()

    # parameters <-> optimisation variables
    def to_x(self, theta):
        theta = np.asarray(theta, dtype=float)
        return np.log(theta) if self.log else theta.copy()

    def to_theta(self, x):
        """theta of x, clipped into the bounds (a bound exactly, where x is at or past it; a start
        point exactly as given)."""
        x = np.asarray(x, dtype=float)
        if x.tobytes() in self.exact:
            return self.exact[x.tobytes()].copy()
        th = np.exp(np.clip(x, self.xl, self.xu)) if self.log else np.clip(x, self.xl, self.xu)
        return np.where(x <= self.xl, self.lo, np.where(x >= self.xu, self.hi, th))

    def dtheta_dx(self, theta):
        return theta if self.log else np.ones_like(theta)

    # simulations
    def _values(self, theta):
        return None if theta is None else dict(zip(self.names, map(float, theta)))

    def simulate(self, theta, who=None):
        """Run coopdyn.sensitivity at theta (None: the scenario's own values) and record it for
        start `who` (None: the scenario's own run)."""
        try:
            with inert_warning_once(self.inert_warned):
                s = self.sens(self.scenario, params=list(self.names), objective=dict(self.weights),
                              values=self._values(theta), window=self.window, system=self.system,
                              overrides=dict(self.overrides) or None)
        except SimulationError as e:  # a diverged run is an outcome, not an error of the tuning
            s = e
        return self.outcome(s, theta, who)

    def simulate_many(self, thetas, whos):
        """coopdyn.sensitivity_batch at several points (one per start in `whos`), recorded in order."""
        with inert_warning_once(self.inert_warned):
            out = self.sens_batch(self.scenario, params=list(self.names), objective=dict(self.weights),
                                  members=[self._values(th) for th in thetas], window=self.window,
                                  system=self.system, overrides=dict(self.overrides) or None, threads=self.threads)
        return [self.outcome(s, th, who) for s, th, who in zip(out, thetas, whos)]

    def outcome(self, s, theta, who):
        """The memo entry of one simulation's Sensitivity (or its SimulationError), recorded."""
        if isinstance(s, SimulationError):
            self.n_sim += 1
            e_ = {"ok": False, "theta": None if theta is None else np.asarray(theta, dtype=float),
                  "message": str(s), "f": np.nan,
                  "g": np.full(len(self.names), np.nan), "terms": {}, "tgrad": {}, "fake": {}}
            self.record(e_, who)
            return e_
        self.n_sim += int(getattr(s, "n_simulations", 1) or 1)
        order = list(getattr(s, "names", None) or self.names)
        idx = [order.index(k) for k in self.names]
        th = np.asarray(s.values, dtype=float)[idx] if getattr(s, "values", None) is not None else theta
        g = np.asarray(s.gradient, dtype=float)[idx]
        terms = {k: float(v) for k, v in dict(s.terms).items()}
        tgrad = {k: np.asarray(v, dtype=float)[idx] for k, v in dict(s.term_gradients).items()}
        ok = bool(s.success) and math.isfinite(float(s.value)) and bool(np.all(np.isfinite(g)))
        msg = str(getattr(s, "message", ""))
        for k in self.constraints:
            if ok and not (math.isfinite(terms.get(k, np.nan)) and np.all(np.isfinite(tgrad.get(k, np.nan)))):
                ok, msg = False, f"{msg}; constraint term {k} or its gradient is not finite"
        if bool(s.success) and not ok and "not finite" not in msg:
            msg = f"{msg}; the objective or its gradient is not finite"
        e_ = {"ok": ok, "theta": np.asarray(th, dtype=float), "message": msg or ("completed" if ok else "failed"),
              "f": float(s.value) if ok else np.nan, "g": g if ok else np.full(len(self.names), np.nan),
              "terms": terms if ok else {}, "tgrad": tgrad, "fake": {}}
        self.record(e_, who)
        return e_

    def violation(self, e):
        """Largest relative constraint violation max(term / bound - 1) (<= 0: satisfied)."""
        if not self.constraints:
            return -np.inf
        return max(e["terms"].get(k, np.inf) / ub - 1.0 for k, ub in self.constraints.items())

    def record(self, e, who=None):
        th = e["theta"] if e["theta"] is not None else np.full(len(self.names), np.nan)
        gx = e["g"] * self.dtheta_dx(th)
        feasible = e["ok"] and self.violation(e) <= self.ctol
        row = {"evaluation": len(self.rows), "start": 0 if who is None else who.start,
               "iteration": 0 if who is None else who.iteration,
               "iterate": False, **dict(zip(self.names, map(float, th))), "objective": e["f"],
               "grad_norm": float(np.linalg.norm(gx)) if e["ok"] else np.nan,
               **{k: e["terms"].get(k, np.nan) if e["ok"] else np.nan for k in CONSTRAINT_TERMS},
               "feasible": bool(feasible), "success": bool(e["ok"]), "message": e["message"],
               "seconds": time.perf_counter() - self.t0}
        e["row"] = len(self.rows)
        self.rows.append(row)
        if self.progress:
            self.print_row(row, who is None)
        if self.callback is not None:
            self.callback(dict(row))

    def print_row(self, row, probe=False):
        ok = [r["objective"] for r in self.rows if r["feasible"]
              and all(lo <= r[k] <= hi for k, lo, hi in zip(self.names, self.lo, self.hi))]
        best = f"  best {min(ok):.4e}" if ok else ""
        vals = " ".join(f"{k}={row[k]:.4g}" for k in self.names)
        cons = "".join(f"  {k} {row[k]:.4g}/{ub:.4g}" for k, ub in self.constraints.items())
        head = (f"tune: sim {row['evaluation']:3d}  " + ("the scenario's own run" if probe else
                f"start {row['start'] + 1}/{self.n_starts}  iter {row['iteration']:2d}"))
        if row["success"]:
            body = f"objective {row['objective']:.4e}  |grad| {row['grad_norm']:.2e}{cons}{best}"
        else:
            body = f"FAILED ({row['message']}){best}"
        print(f"{head}  {body}  {vals}  [{row['seconds']:.1f} s]", file=sys.stderr, flush=True)


class _Start:
    """One start's optimiser: its iterations, the anchor of failed trial points, the objective's
    scale and the augmented Lagrangian's round and multipliers; points through the evaluator."""

    def __init__(self, ev, s):
        self.ev, self.start = ev, s
        self.iteration, self.accepted, self.first = 0, 0, True
        self.scale, self.anchor, self.anchor_row = 1.0, None, None
        self.round, self.lam = 0, np.zeros(len(ev.constraints))

    def entry(self, x):
        ev = self.ev
        key = np.asarray(x, dtype=float).tobytes()
        e = ev.memo.get(key)
        if e is None:
            if ev.batcher is not None:  # with the other starts' points, in one batch
                e = ev.batcher.request(self, key, ev.to_theta(x))
            else:
                e = ev.simulate(ev.to_theta(x), self)
                ev.memo[key] = e
            if self.first:
                ev.rows[e["row"]].update(iterate=True, iteration=0)
        if self.first:
            self.first = False
            self.iteration = 1
        return e

    # the optimiser's functions (scaled objective; failed runs replaced by a stand-in)
    def _fg(self, x, e):
        """(F, dF/dx) of a successful point: objective / scale, and for L-BFGS-B with constraints
        the augmented Lagrangian's terms (c_j = metric_j / bound_j - 1, multipliers lam, weight mu):
        sum_j (max(0, lam_j + mu c_j)**2 - lam_j**2) / (2 mu)."""
        ev = self.ev
        th = e["theta"]
        d = ev.dtheta_dx(th)
        F, G = e["f"] / self.scale, e["g"] * d / self.scale
        if ev.method == "L-BFGS-B" and ev.constraints:
            mu = ev.penalty
            for j, (k, ub) in enumerate(ev.constraints.items()):
                lam = self.lam[j]
                m = max(0.0, lam + mu * (e["terms"][k] / ub - 1.0))
                F += (m * m - lam * lam) / (2.0 * mu)
                G = G + m * e["tgrad"][k] * d / ub
        return F, G

    def fg(self, x):
        x = np.asarray(x, dtype=float)
        e = self.entry(x)
        if e["ok"]:
            return self._fg(x, e)
        key = (self.start, self.round)
        if key not in e["fake"]:  # a failed run: higher than the anchor, downhill back to it
            xa, Fa = self.anchor
            F = Fa + FAIL_STEP * max(1.0, abs(Fa))
            d = x - xa
            dd = float(d @ d)
            e["fake"][key] = (F, (F - Fa) * d / dd if dd > 0 else np.zeros_like(x))
        return e["fake"][key]

    def fun(self, x):
        return float(self.fg(x)[0])

    def jac(self, x):
        return np.array(self.fg(x)[1], dtype=float)

    def cons(self, x):
        """Each constraint's term / bound (<= 1 satisfied) and its Jacobian in x; a failed run
        reports the anchor's."""
        ev = self.ev
        e = self.entry(np.asarray(x, dtype=float))
        if not e["ok"]:
            e = ev.memo[np.asarray(self.anchor[0], dtype=float).tobytes()]
        d = ev.dtheta_dx(e["theta"])
        c = np.array([e["terms"][k] / ub for k, ub in ev.constraints.items()])
        J = np.array([e["tgrad"][k] * d / ub for k, ub in ev.constraints.items()])
        return c, J

    def mark(self, x):
        """The optimiser accepted x: the next iterate (and the anchor of failed trial points). A
        repeated or unknown point (a rejected step, a point it did not ask for) counts nothing."""
        ev = self.ev
        x = np.asarray(x, dtype=float)
        e = ev.memo.get(x.tobytes())
        if e is None or not e["ok"] or ev.rows[e["row"]]["start"] != self.start or e["row"] == self.anchor_row:
            return
        self.accepted += 1
        ev.rows[e["row"]].update(iterate=True, iteration=self.accepted)
        self.anchor, self.anchor_row = (x.copy(), self._fg(x, e)[0]), e["row"]
        self.iteration = self.accepted + 1  # later evaluations search for the next iterate

    def reanchor(self, x):
        """A new round of the augmented Lagrangian from x (an evaluated successful point)."""
        x = np.asarray(x, dtype=float)
        e = self.entry(x)
        if e["ok"]:
            self.anchor = (x.copy(), self._fg(x, e)[0])
        return e

    def begin(self, x0):
        e = self.entry(x0)
        if e["ok"]:
            self.scale = abs(e["f"]) if math.isfinite(e["f"]) and e["f"] != 0 else 1.0
            self.anchor, self.anchor_row = (np.asarray(x0, dtype=float).copy(), self._fg(x0, e)[0]), e["row"]
        return e


class _Batcher:
    """The starts together: each start's optimiser runs on its own thread and waits in `request`
    for its point; once every running start waits, the last one in simulates all their points in
    one coopdyn.sensitivity_batch call (members in SIMD lanes) and wakes them. A round's points
    are recorded in the order of the starts, so the history does not depend on the threads."""

    def __init__(self, ev, n):
        self.ev, self.running = ev, n
        self.cv = threading.Condition()
        self.pending = {}  # start index -> (start, memo key, theta)
        self.error = None

    def request(self, who, key, theta):
        with self.cv:
            self.pending[who.start] = (who, key, theta)
            self._flush_if_ready()
            while key not in self.ev.memo and self.error is None:
                self.cv.wait()
            if self.error is not None:
                raise self.error
            return self.ev.memo[key]

    def done(self):
        """A start's optimiser returned (or failed): the others no longer wait for it."""
        with self.cv:
            self.running -= 1
            self._flush_if_ready()

    def _flush_if_ready(self):
        if not self.pending or len(self.pending) < self.running or self.error is not None:
            return
        todo = [self.pending[s] for s in sorted(self.pending)]
        self.pending = {}
        first = {}  # a point two starts ask for in one round is simulated once
        for who, key, theta in todo:
            first.setdefault(key, (who, theta))
        try:
            entries = self.ev.simulate_many([th for _, th in first.values()], [w for w, _ in first.values()])
        except BaseException as e:  # every waiting start raises it
            self.error = e
        else:
            for key, e in zip(first, entries):
                self.ev.memo[key] = e
        self.cv.notify_all()


def _reentrant_optimisers() -> bool:
    """Whether several scipy optimisers may run at once on threads: scipy 1.16 and later, whose
    L-BFGS-B and SLSQP are C keeping their state per call (the Fortran ones of older releases are
    not known to be re-entrant; trust-constr is Python)."""
    import scipy
    try:
        major, minor = (int(v) for v in scipy.__version__.split(".")[:2])
    except ValueError:
        return False
    return (major, minor) >= (1, 16)


def _lhs(n, xl, xu, rng):
    """n points of a Latin hypercube in the box [xl, xu] (one per stratum of every axis)."""
    u = np.stack([(rng.permutation(n) + rng.uniform(size=n)) / n for _ in range(len(xl))], axis=1)
    return xl + u * (xu - xl)


def _raise(problems, where="tune"):
    if len(problems) == 1:
        raise StateError(f"{where}: {problems[0][0]}: {problems[0][1]}")
    raise StateError(f"{where}: {len(problems)} problems:\n" + "\n".join(f"  - {f}: {m}" for f, m in problems))


def tune(scenario, params: dict, objective: dict, constraints: dict | None = None, *, log: bool = True,
         method: str = "L-BFGS-B", starts=1, seed: int = 0, max_iter: int = 50, tol: float | None = None,
         window=None, overrides: dict | None = None, start: dict | None = None, system=None,
         penalty: float = 10.0, ctol: float = 1e-3, progress=False, callback=None, threads: int | None = None) -> TuneResult:
    """Tune a scenario's parameters by gradient-based optimisation on the sensitivities.

    Each point costs one simulation (`coopdyn.sensitivity`: the objective and its pathwise
    derivatives); scipy.optimize.minimize moves the parameters within their bounds. The
    optimiser asks for the objective and the gradient (and constraints) separately: every point
    is simulated once and memoised. A run that fails (diverges, hits a singularity) does not stop
    the optimiser: it is recorded in the history (``success`` False) and the optimiser is handed a
    stand-in above the last accepted iterate, with a gradient pointing back to it, so that its line
    search or trust region backs off.

    Parameters
    ----------
    scenario : str or path
        A bundled scenario name or a scenario ``.toml`` (as `coopdyn.run_scenario` takes).
    params : dict of str to (float, float)
        The parameters to tune and their bounds ``(low, high)`` in SI units, low < high: the law's
        parameters by bare name (``Kp`` [N/m], ``Kd`` [N s/m], ``m_des`` [kg], ``Kt``, ``Kti``, ...),
        plant parameters by ``System.param_dict()`` name (``arm1.k``, ``m_obj``, ...), the wall's
        ``wall_K`` [N/m] and ``wall_D`` [N s/m] (`known_params`).
    objective : dict of str to float
        ``{term: weight}``, weights >= 0: the objective is sum(weight * term) over terms among
        ``pose_err_sq``, ``ee_err_sq``, ``internal_err_sq``, ``torque_sq``, ``contact_force_sq``
        (the integral costs, metrics of the same names: `coopdyn.metrics.describe`).
    constraints : dict of str to float, optional
        ``{metric: upper bound}``, bounds > 0, for metrics with a gradient: the integral costs above
        and ``torque_peak`` [N m] (whose gradient is a subgradient at its peak sample). SLSQP and
        trust-constr take them as inequality constraints. L-BFGS-B takes none (bounds only): with
        it they are handled by an augmented Lagrangian, a quadratic penalty with multiplier
        estimates: rounds of L-BFGS-B (at most 10, each up to `max_iter` iterations) on
        ``objective / objective_at_start + sum_j (max(0, lam_j + mu c_j)**2 - lam_j**2) / (2 mu)``,
        ``c_j = metric_j / bound_j - 1``, ``mu = penalty``, ``lam_j <- max(0, lam_j + mu c_j)``
        after each round, until every constraint holds within `ctol` and the multipliers of the
        slack ones are 0. Intermediate iterates may exceed a bound; `best` only counts runs within
        ``ctol`` of every bound.
    log : bool
        Optimise in x = log(theta) (default; bounds must then be > 0): gains spanning decades are
        moved by ratios, and the gradient is d/dx = theta * d/dtheta. False: in theta itself.
    method : {"L-BFGS-B", "SLSQP", "trust-constr"}
        The scipy method.
    starts : int or list of dict
        1: one start (the scenario's values clipped into the bounds, or `start`). n > 1: that one
        and n - 1 Latin-hypercube points in the (log) box, drawn with `seed`. A list of dicts:
        that one, then one start per dict (values within the bounds; parameters not given take the
        first start's values). Several starts run together: each round, the point every running
        start's optimiser asks for is simulated in one `coopdyn.sensitivity_batch` call (members
        in SIMD lanes), and each start's optimisation is the one it would run alone. (With scipy
        older than 1.16 they run one after the other.)
    seed : int
        Seed of the Latin hypercube.
    max_iter : int
        Iterations per start (scipy's ``maxiter``).
    tol : float, optional
        scipy's ``tol`` (on the objective scaled to 1 at each start); default the method's own.
    window : (float, float), optional
        ``(t0, t1)`` [s]: the integral costs count only samples with t0 <= t < t1.
    overrides : dict, optional
        Scenario fields for every run, as `coopdyn.run_scenario`'s keywords (e.g.
        ``{"duration": 10.0, "grasps": "FFF"}``).
    start : dict of str to float, optional
        Values of the first start (within the bounds) instead of the scenario's. Without it (or if
        it misses a parameter) the scenario's values are read from its own run, one simulation,
        which is the first start's evaluation when they lie within the bounds.
    system : System, optional
        A loaded system to run instead of the scenario's.
    penalty : float
        The augmented Lagrangian's penalty weight mu (L-BFGS-B with constraints; > 0), on the
        objective scaled to 1 at the start: larger holds the bounds sooner but conditions worse.
    ctol : float
        Relative tolerance of the constraints when choosing `best` (a run with metric <=
        bound * (1 + ctol) satisfies them).
    progress : bool
        Print one line per simulation to stderr (objective, gradient norm, constraints, best so
        far, parameters).
    callback : callable, optional
        Called after every simulation with its history row (a dict).
    threads : int, optional
        Threads of the batched simulations of several starts (default: the CPU count).

    Returns
    -------
    TuneResult
        ``best`` (dict name -> value), ``objective``, ``start``, ``start_objective``, ``history``
        (DataFrame, one row per simulation), ``n_simulations``, ``method``, ``message``,
        ``seconds`` [s]; ``to_csv``, ``to_toml``, ``plot``.

    Raises
    ------
    StateError
        An argument is invalid (the message names it): bounds with low >= high (or <= 0 with
        ``log``), an unknown objective term, a constraint on a metric without a gradient, an
        unknown method or parameter name, start values outside the bounds.
    SpecError
        The scenario file is invalid.
    CoopdynError
        coopdyn.sensitivity is not available.

    Examples
    --------
    >>> import coopdyn
    >>> res = coopdyn.tune("mic_flexible", params={"Kp": (30, 3000), "Kd": (6, 600)},
    ...                    objective={"ee_err_sq": 1.0, "torque_sq": 1e-6}, max_iter=10,
    ...                    overrides={"duration": 2.0, "path": {"L": 0.2, "A": 0.1, "T": 1.5}})
    >>> bool(res.objective < res.start_objective), res.n_simulations > 1, sorted(res.best)
    (True, True, ['Kd', 'Kp'])
    """
    from scipy.optimize import BFGS, Bounds, NonlinearConstraint, minimize
    import pandas as pd

    t_start = time.perf_counter()
    problems = _problems(params, objective, constraints, method, log, max_iter, starts, seed, tol, window, start,
                         penalty, ctol)
    if problems:
        _raise(problems)
    constraints = dict(constraints or {})
    if overrides is not None and not isinstance(overrides, dict):
        raise StateError(f"tune: overrides: expected a dict of scenario fields, found {overrides!r}")
    if system is None or isinstance(system, (str, Path)):  # loaded once: every simulation runs on it
        from ..loop.scenario import scenario_args
        system = scenario_args(scenario, system=system, **dict(overrides or {}))[0]
    known = known_params(scenario, overrides, system)
    bad = [k for k in params if k not in known]
    if bad:
        raise StateError(f"tune: params: unknown {'name' if len(bad) == 1 else 'names'} {bad}: not a parameter of "
                         f"the law, the plant or the wall (law and wall: "
                         f"{', '.join(k for k in known if '.' not in k or k in WALL_NAMES)}; plant: "
                         f"System.param_names, e.g. arm1.k, m_obj)")
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise StateError(f"tune: threads: expected an integer >= 1, found {threads!r}")
    names = list(params)
    lo = np.array([float(params[k][0]) for k in names])
    hi = np.array([float(params[k][1]) for k in names])
    ev = _Evaluator(_sensitivity(), _sensitivity_batch(), scenario, names, objective, constraints, window, system,
                    overrides, bool(log), method, float(penalty), float(ctol), progress, callback, threads)
    ev.lo, ev.hi, ev.xl, ev.xu = lo, hi, ev.to_x(lo), ev.to_x(hi)
    ev.n_starts = len(starts) + 1 if isinstance(starts, list) else int(starts)

    # the first start: given values, else the scenario's (read from its own run) clipped into the bounds
    first = dict(start or {})
    probe = None
    if any(k not in first for k in names):
        probe = ev.simulate(None)
        if probe["theta"] is None or np.shape(probe["theta"]) != (len(names),):
            raise CoopdynError(f"tune: the scenario's own run failed ({probe['message']}) without giving its "
                               f"parameter values; give the first start's values as start={{...}}")
        for k, v in zip(names, probe["theta"]):
            first.setdefault(k, float(np.clip(v, params[k][0], params[k][1])))
    th0 = np.array([first[k] for k in names], dtype=float)
    if probe is not None:
        if np.array_equal(th0, probe["theta"]):  # the scenario's own run is the first start's evaluation
            ev.memo[ev.to_x(th0).tobytes()] = probe
            ev.rows[probe["row"]].update(iterate=True, iteration=0)
        else:  # simulated to read the scenario's values; not a start point
            ev.rows[probe["row"]].update(iteration=-1)
    th0s = [th0]
    if isinstance(starts, list):
        th0s += [np.array([float(d.get(k, first[k])) for k in names]) for d in starts]
    elif starts > 1:
        th0s += [ev.to_theta(x) for x in _lhs(int(starts) - 1, ev.xl, ev.xu, np.random.default_rng(seed))]

    def optimise(st, th):
        """One start's optimisation; returns its per-start record."""
        x0 = np.clip(ev.to_x(th), ev.xl, ev.xu)
        e0 = st.begin(x0)
        info = {"start": dict(zip(names, map(float, ev.to_theta(x0)))), "iterations": 0, "converged": False}
        if not e0["ok"]:
            info["message"] = f"the run at the start point failed ({e0['message']}); start skipped"
            return info
        kw = dict(fun=st.fun, jac=st.jac, method=method, bounds=Bounds(ev.xl, ev.xu), tol=tol,
                  callback=lambda xk, *_: st.mark(xk), options={"maxiter": int(max_iter)})
        if constraints and method == "SLSQP":
            kw["constraints"] = [{"type": "ineq", "fun": lambda x: 1.0 - st.cons(x)[0],
                                  "jac": lambda x: -st.cons(x)[1]}]
        elif constraints and method == "trust-constr":
            kw["constraints"] = [NonlinearConstraint(lambda x: st.cons(x)[0], -np.inf, 1.0,
                                                     jac=lambda x: st.cons(x)[1], hess=BFGS())]
        if method == "trust-constr":
            kw["hess"] = BFGS()
        rounds = AL_ROUNDS if constraints and method == "L-BFGS-B" else 1
        x, nit = x0, 0
        for rnd in range(rounds):
            st.round = rnd
            if rnd and not st.reanchor(x)["ok"]:
                break
            with warnings.catch_warnings():  # trust-constr: "delta_grad == 0.0" on a flat step, harmless
                warnings.filterwarnings("ignore", message="delta_grad == 0.0")
                res = minimize(x0=x, **kw)
            nit += int(getattr(res, "nit", 0) or 0)
            if rounds == 1:
                break
            # the augmented Lagrangian's multiplier update, at the round's best (accepted) point
            x = st.anchor[0]
            e = st.entry(x)
            c = np.array([e["terms"][k] / ub - 1.0 for k, ub in constraints.items()])
            st.lam = np.maximum(0.0, st.lam + ev.penalty * c)
            if np.max(np.abs(np.minimum(-c, st.lam))) <= ctol:  # feasible and complementary
                break
        msg = str(res.message)
        if rounds > 1:
            msg += (f" (augmented Lagrangian: {rnd + 1} round{'s' if rnd else ''}, multipliers "
                    f"{', '.join(f'{k} {v:.3g}' for k, v in zip(constraints, st.lam))})")
        info.update(iterations=nit, converged=bool(res.success), message=msg)
        return info

    for th in th0s:  # each start is simulated at its values exactly
        ev.exact.setdefault(np.clip(ev.to_x(th), ev.xl, ev.xu).tobytes(), np.asarray(th, dtype=float))
    runs = [_Start(ev, s) for s in range(len(th0s))]
    if len(runs) == 1 or not _reentrant_optimisers():
        per_start = [optimise(st, th) for st, th in zip(runs, th0s)]
    else:  # every start on its own thread, their points simulated together (_Batcher)
        ev.batcher = _Batcher(ev, len(runs))
        per_start = [None] * len(runs)
        errors = []

        def work(s):
            try:
                per_start[s] = optimise(runs[s], th0s[s])
            except BaseException as e:  # re-raised below, once every start has stopped
                errors.append(e)
            finally:
                ev.batcher.done()
        workers = [threading.Thread(target=work, args=(s,), name=f"coopdyn-tune-start-{s}") for s in range(len(runs))]
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        ev.batcher = None
        if errors:
            raise errors[0]
    messages = []
    for s, info in enumerate(per_start):
        rows_s = [r for r in ev.rows if r["start"] == s and r["success"] and r["iteration"] >= 0]
        info["best_objective"] = min((r["objective"] for r in rows_s), default=float("nan"))
        messages.append(f"start {s}: {info['message']}")

    hist = pd.DataFrame(ev.rows, columns=["evaluation", "start", "iteration", "iterate", *names, "objective",
                                          "grad_norm", *CONSTRAINT_TERMS, "feasible", "success", "message", "seconds"])
    inside = np.all([(hist[k] >= params[k][0]) & (hist[k] <= params[k][1]) for k in names], axis=0)
    cand = hist[hist["success"] & inside]
    feas = cand[cand["feasible"]]
    start_vals = dict(zip(names, map(float, th0)))
    r0 = hist[(hist["start"] == 0) & (hist["iteration"] == 0)]
    start_obj = float(r0["objective"].iloc[0]) if len(r0) and bool(r0["success"].iloc[0]) else float("nan")
    note = ""
    if len(feas):
        b = feas.loc[feas["objective"].idxmin()]
    elif len(cand):
        viol = np.max(np.stack([cand[k].to_numpy() / ub - 1.0 for k, ub in constraints.items()]), axis=0)
        b = cand.iloc[int(np.argmin(viol))]
        note = "; no run satisfied the constraints: best is the least violating run"
    else:
        b = None
        note = "; no run succeeded: best is the start"
    if b is None:
        best, best_obj, terms = start_vals, float("nan"), {}
    else:
        best = {k: float(b[k]) for k in names}
        best_obj = float(b["objective"])
        terms = {k: float(b[k]) for k in CONSTRAINT_TERMS}
    return TuneResult(
        best=best, objective=best_obj, start=start_vals, start_objective=start_obj, history=hist,
        n_simulations=ev.n_sim, method=method, message="; ".join(messages) + note,
        seconds=time.perf_counter() - t_start,
        success=bool(len(feas)) and any(p["converged"] for p in per_start), terms=terms,
        bounds={k: (float(params[k][0]), float(params[k][1])) for k in names}, log=bool(log),
        scenario=str(scenario), weights={k: float(v) for k, v in objective.items()},
        constraints={k: float(v) for k, v in constraints.items()}, overrides=dict(overrides or {}),
        window=None if window is None else (float(window[0]), float(window[1])), starts=per_start)


# ---------------------------------------------------------------------------------------------
# Tune files

def bundled_tunes() -> dict:
    """The bundled tuning studies: ``{name: path}`` of coopdyn/tunes/*.toml (the paper's gain
    study as an optimisation, per grasp set: tune_rigid, tune_one_flexible, tune_flexible)."""
    d = Path(__file__).resolve().parent.parent / "tunes"
    return {p.stem: p for p in sorted(d.glob("*.toml"))}


def load_tune(path) -> dict:
    """Read and validate a tune file (``coopdyn tune TUNE.toml``).

    The file::

        name = "kp_kd"                 # optional (default the file's stem)
        scenario = "mic_flexible"      # bundled name or a path relative to this file
        method = "L-BFGS-B"            # or "SLSQP", "trust-constr"
        log = true
        max_iter = 30
        starts = 1                     # or n (n - 1 Latin-hypercube points, seed = ...) or [{Kp = 300.0}, ...]
        window = [0.0, 10.0]           # optional: the costs' time window [s]
        [params]                       # name = [low, high]
        Kp = [30, 3000]
        [objective]                    # term = weight
        pose_err_sq = 1.0
        [constraints]                  # metric = upper bound (optional)
        torque_peak = 100.0
        [overrides]                    # scenario fields for every run (optional)
        duration = 10.0
        [start]                        # start values instead of the scenario's (optional)

    Parameters
    ----------
    path : str or path
        The ``.toml`` file, or the name of a bundled study (`bundled_tunes`).

    Returns
    -------
    dict
        ``name``, ``description``, ``_source`` and the keyword arguments of `tune` (``scenario``,
        ``params``, ``objective``, ...) for the fields given.

    Raises
    ------
    SpecError
        The file is invalid: every problem is listed with its field.
    """
    if not str(path).endswith(".toml") and str(path) in bundled_tunes():
        path = bundled_tunes()[str(path)]
    path = Path(path)
    if not path.is_file():
        raise SpecError(path, [f"tune file not found (looked for {path}; bundled studies: "
                               f"{', '.join(sorted(bundled_tunes()))})"], "tune file")
    try:
        d = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SpecError(path, [f"not valid TOML: {e}"], "tune file") from None
    problems = [f"field '{k}': unknown field (known: {', '.join(TOP)})" for k in d if k not in TOP]
    for k in ("scenario", "params", "objective"):
        if k not in d:
            problems.append(f"field '{k}': missing (required)")
    for k in ("name", "description", "scenario"):
        if k in d and not isinstance(d[k], str):
            problems.append(f"field '{k}': expected a string, found {d[k]!r}")
    for k in ("overrides", "start", "constraints"):
        if k in d and not isinstance(d[k], dict):
            problems.append(f"field '{k}': expected a table, found {d[k]!r}")
    args = {"params": d.get("params", {}), "objective": d.get("objective", {}), "constraints": d.get("constraints"),
            "method": d.get("method", "L-BFGS-B"), "log": d.get("log", True), "max_iter": d.get("max_iter", 50),
            "starts": d.get("starts", 1), "seed": d.get("seed", 0), "tol": d.get("tol"), "window": d.get("window"),
            "start": d.get("start"), "penalty": d.get("penalty", 10.0), "ctol": d.get("ctol", 1e-3)}
    if not isinstance(args["constraints"], (dict, type(None))):
        args["constraints"] = None
    if not isinstance(args["start"], (dict, type(None))):
        args["start"] = None
    problems += [f"field '{f}': {m}" for f, m in _problems(**args)
                 if not (f in ("params", "objective") and f not in d)]  # a missing table is said once
    scen = d.get("scenario")
    if isinstance(scen, str) and scen.endswith(".toml") and not Path(scen).is_absolute():
        scen = str(path.parent / scen)
    overrides = d.get("overrides") if isinstance(d.get("overrides"), dict) else None
    if overrides:
        from ..loop.scenario import TOP as SCENARIO_FIELDS
        bad = [k for k in overrides if k not in SCENARIO_FIELDS or k in ("name", "base")]
        if bad:
            problems.append(f"field 'overrides': {bad} are not scenario fields (known: "
                            f"{', '.join(k for k in SCENARIO_FIELDS if k not in ('name', 'base'))})")
        ctrl = overrides.get("controller")
        if isinstance(ctrl, str) and ctrl.endswith(".py") and not Path(ctrl).is_absolute():
            overrides = dict(overrides, controller=str(path.parent / ctrl))  # a law file, relative to this file
        sysf = overrides.get("system")
        if isinstance(sysf, str) and sysf.endswith(".toml") and not Path(sysf).is_absolute():
            overrides = dict(overrides, system=str(path.parent / sysf))
    if isinstance(scen, str) and not any(p.startswith(("field 'scenario'", "field 'overrides'")) for p in problems):
        try:
            known = known_params(scen, overrides)
            bad = [k for k in (d.get("params") or {}) if k not in known] if isinstance(d.get("params"), dict) else []
            problems += [f"field 'params.{k}': unknown parameter: not one of the law's "
                         f"({', '.join(k2 for k2 in known if '.' not in k2)}), the plant's (System.param_names, e.g. "
                         f"arm1.k, m_obj) or the wall's (wall_K, wall_D)" for k in bad]
        except SpecError as e:
            problems += [f"field 'scenario': {scen!r}: {p}" for p in e.problems]
        except CoopdynError as e:
            problems.append(f"field '{'overrides' if overrides else 'scenario'}': {e}")
    if problems:
        raise SpecError(path, problems, "tune file")
    out = {"name": d.get("name", path.stem), "description": d.get("description", ""), "_source": str(path),
           "scenario": scen, "overrides": overrides}
    out.update({k: v for k, v in args.items()})
    out["params"] = {k: (float(lo), float(hi)) for k, (lo, hi) in d["params"].items()}
    if out["window"] is not None:
        out["window"] = (float(out["window"][0]), float(out["window"][1]))
    return out


TUNE_ARGS = ("scenario", "params", "objective", "constraints", "method", "log", "max_iter", "starts", "seed", "tol",
             "window", "start", "penalty", "ctol", "overrides")


def tune_file(path, *, progress=True, **kw) -> TuneResult:
    """`tune` with the arguments of a tune file (`load_tune`).

    Parameters
    ----------
    path : str or path
        The ``.toml`` file.
    progress : bool
        One line per simulation on stderr.
    **kw
        More keyword arguments of `tune` (``system``, ``callback``), or ones replacing the file's.

    Returns
    -------
    TuneResult
    """
    spec = load_tune(path)
    args = {k: spec[k] for k in TUNE_ARGS if k in spec}
    args.update(kw)
    return tune(**args, progress=progress)
