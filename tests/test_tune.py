"""coopdyn.tune's plumbing on analytic stand-ins for coopdyn.sensitivity (no simulation needed):
convergence to known minima within the bounds, the log transform's gradient, memoisation, the
constraints of each method, failed runs, starts, the history and its CSV, tune files and the CLI."""
from __future__ import annotations

import importlib
import importlib.util
import tomllib
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import pytest

import coopdyn
from coopdyn.cli import main
from coopdyn.errors import CoopdynError, SimulationError, SpecError, StateError

tm = importlib.import_module("coopdyn.tune")  # the module (coopdyn.tune is the function)

SCENARIO = "mic_flexible"
DEFAULTS = {"Kp": 3000.0, "Kd": 600.0, "m_des": 10.0, "arm1.k": 120.0}   # the scenario's values
BOUNDS = {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0), "m_des": (10.0, 100.0)}
TARGET = {"Kp": 300.0, "Kd": 60.0, "m_des": 20.0}


@dataclass
class Sens:  # the fields of coopdyn.sensitivity's Sensitivity that tune reads
    value: float
    gradient: np.ndarray
    names: list
    values: np.ndarray
    terms: dict
    term_gradients: dict
    success: bool = True
    message: str = "completed"
    metrics: dict = field(default_factory=dict)
    result: object = None
    n_simulations: int = 1


def quadratic(names, target=TARGET):
    """q = 1 + sum (log theta - log target)^2: minimum 1 at the target; dq/dtheta."""
    lt = np.log([target[k] for k in names])

    def f(th):
        z = np.log(th) - lt
        return 1.0 + float(z @ z), 2.0 * z / th
    return f


class FakeSensitivity:
    """An analytic objective with the contract of coopdyn.sensitivity. terms: pose_err_sq = f(theta),
    torque_peak = sum(theta) / 10, the other integral terms 0. fail(theta, call) -> True: that call
    reports a failed run; raise_on: calls (1-based) that raise SimulationError."""

    def __init__(self, f=None, defaults=DEFAULTS, fail=None, raise_on=()):
        self.f, self.defaults, self.fail, self.raise_on = f, dict(defaults), fail, set(raise_on)
        self.calls, self.kwargs = 0, []

    def __call__(self, scenario, params, objective, *, values=None, window=None, system=None, overrides=None):
        self.calls += 1
        self.kwargs.append(dict(scenario=scenario, params=list(params), objective=dict(objective), values=values,
                                window=window, system=system, overrides=overrides))
        if self.calls in self.raise_on:
            raise SimulationError("stopped at 1.5 s: the state diverged")
        v = dict(self.defaults)
        v.update(values or {})
        th = np.array([v[k] for k in params], dtype=float)
        q, dq = (self.f or quadratic(params))(th)
        w = objective.get("pose_err_sq", 0.0)
        terms = {k: 0.0 for k in tm.CONSTRAINT_TERMS}
        grads = {k: np.zeros(len(params)) for k in tm.CONSTRAINT_TERMS}
        terms.update(pose_err_sq=q, torque_peak=float(th.sum() / 10.0))
        grads.update(pose_err_sq=dq, torque_peak=np.full(len(params), 0.1))
        s = Sens(value=w * q, gradient=w * dq, names=list(params), values=th, terms=terms, term_gradients=grads)
        if self.fail is not None and self.fail(th, self.calls):
            s.success, s.message, s.value = False, "stopped at 2.0 s: the state diverged", float("nan")
            s.gradient = np.full(len(params), np.nan)
        return s


@pytest.fixture
def fake(monkeypatch):
    """fake(**kw): install a FakeSensitivity as tune's coopdyn.sensitivity and return it."""
    def install(**kw):
        s = FakeSensitivity(**kw)
        monkeypatch.setattr(tm, "_sensitivity", lambda: s)
        monkeypatch.setattr(tm, "_sensitivity_batch", lambda: FakeBatch(s))
        return s
    return install


class FakeBatch:
    """coopdyn.sensitivity_batch's contract over a FakeSensitivity: one member after the other, a
    raised SimulationError a failed member (the batch reports failures, it does not raise)."""

    def __init__(self, sens):
        self.sens = sens

    def __call__(self, scenario, params, objective, *, members=(), window=None, system=None, overrides=None,
                 threads=None):
        out = []
        for m in members:
            try:
                out.append(self.sens(scenario, params, objective, values=m, window=window, system=system,
                                     overrides=overrides))
            except SimulationError as e:
                out.append(Sens(float("nan"), np.full(len(params), np.nan), list(params), None, {}, {},
                                success=False, message=str(e)))
        return out


def _tune(**kw):
    args = dict(params=BOUNDS, objective={"pose_err_sq": 1.0})
    args.update(kw)
    return coopdyn.tune(SCENARIO, **args)


@pytest.mark.parametrize("method", tm.METHODS)
def test_converges_to_the_known_minimum_within_the_bounds(fake, method):
    fake()
    r = _tune(method=method)
    assert r.best == pytest.approx(TARGET, rel=1e-3)
    assert r.objective == pytest.approx(1.0, abs=1e-6)
    assert r.start == {k: DEFAULTS[k] for k in BOUNDS}
    assert r.start_objective == pytest.approx(quadratic(list(BOUNDS))(np.array([3000.0, 600.0, 10.0]))[0])
    assert r.success and r.method == method and r.seconds > 0
    # a minimum outside the box: the best lies on the bound, every run within the bounds
    fake(f=quadratic(list(BOUNDS), {"Kp": 10.0, "Kd": 60.0, "m_des": 20.0}))
    r = _tune(method=method)
    assert r.best["Kp"] == pytest.approx(30.0, rel=1e-6 if method != "trust-constr" else 1e-3)  # interior point
    assert r.best["Kd"] == pytest.approx(60.0, rel=1e-3)
    h = r.history[r.history["iteration"] >= 0]
    for k, (lo, hi) in BOUNDS.items():
        assert h[k].between(lo * (1 - 1e-12), hi * (1 + 1e-12)).all(), k


def test_rosenbrock_in_log_parameters(fake):
    """The curved valley of Rosenbrock's function of z = log(theta / c): minimum 0 at z = (1, 1)."""
    c = np.array([100.0, 30.0])

    def rosen(th):
        z = np.log(th / c)
        f = (1 - z[0]) ** 2 + 100 * (z[1] - z[0] ** 2) ** 2
        dz = np.array([-2 * (1 - z[0]) - 400 * z[0] * (z[1] - z[0] ** 2), 200 * (z[1] - z[0] ** 2)])
        return f, dz / th
    fake(f=rosen, defaults={"Kp": 60.0, "Kd": 20.0})
    r = _tune(params={"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0)}, max_iter=200)
    assert [r.best["Kp"], r.best["Kd"]] == pytest.approx(list(c * np.e), rel=1e-4)
    assert r.objective < 1e-8


def test_log_transform_gradient_is_the_chain_rule(fake):
    """d/dx with x = log(theta) is theta * d/dtheta: the optimiser's gradient against central
    differences of its objective, and the history's gradient norm against the analytic one."""
    names = list(BOUNDS)
    f = quadratic(names)
    sens = fake()
    for log in (True, False):
        lo = np.array([BOUNDS[k][0] for k in names])
        hi = np.array([BOUNDS[k][1] for k in names])
        ev = tm._Evaluator(sens, None, SCENARIO, names, {"pose_err_sq": 1.0}, {}, None, None, None, log,
                           "L-BFGS-B", 10.0, 1e-3, False, None, None)
        ev.xl, ev.xu = ev.to_x(lo), ev.to_x(hi)
        st = tm._Start(ev, 0)
        th = np.array([200.0, 40.0, 30.0])
        x = ev.to_x(th)
        assert st.begin(x)["ok"]
        g = st.jac(x)
        h = 1e-6 * np.maximum(1.0, np.abs(x))
        fd = [(st.fun(x + h[i] * np.eye(3)[i]) - st.fun(x - h[i] * np.eye(3)[i])) / (2 * h[i]) for i in range(3)]
        assert g == pytest.approx(fd, rel=1e-6)
        _, dq = f(th)
        assert g * st.scale == pytest.approx(dq * th if log else dq, rel=1e-12)
    r = _tune(max_iter=3)
    row = r.history.iloc[0]
    th0 = np.array([row[k] for k in names])
    assert row["grad_norm"] == pytest.approx(np.linalg.norm(f(th0)[1] * th0), rel=1e-12)
    assert _tune(log=False, max_iter=3).history.iloc[0]["grad_norm"] == pytest.approx(np.linalg.norm(f(th0)[1]))


@pytest.mark.parametrize("method", tm.METHODS)
def test_every_point_is_simulated_once(fake, method, monkeypatch):
    asked = {"n": 0}
    for name in ("fun", "jac", "cons"):
        orig = getattr(tm._Start, name)

        def counted(self, x, _orig=orig):
            asked["n"] += 1
            return _orig(self, x)
        monkeypatch.setattr(tm._Start, name, counted)
    sens = fake()
    r = _tune(method=method, constraints={"torque_peak": 30.0})
    assert r.n_simulations == sens.calls == len(r.history)
    assert asked["n"] > 1.5 * sens.calls  # objective, gradient and constraints asked for separately
    keys = [tuple(v.items()) for v in (kw["values"] for kw in sens.kwargs) if v is not None]
    assert len(keys) == len(set(keys)), "a point was simulated twice"
    assert sens.kwargs[0]["values"] is None  # the scenario's own run reads its values: the first start


def _constrained_reference(names, S):
    """min sum (log theta - log target)^2 subject to sum(theta) <= S, solved directly."""
    from scipy.optimize import minimize
    lt = np.log([TARGET[k] for k in names])
    res = minimize(lambda x: float((x - lt) @ (x - lt)), np.log([50.0, 20.0, 15.0]), jac=lambda x: 2 * (x - lt),
                   method="SLSQP", constraints=[{"type": "ineq", "fun": lambda x: S - np.exp(x).sum(),
                                                 "jac": lambda x: -np.exp(x)}], options={"ftol": 1e-14})
    return dict(zip(names, np.exp(res.x))), 1.0 + res.fun


@pytest.mark.parametrize("method", tm.METHODS)
def test_constraints_are_respected(fake, method):
    """torque_peak = sum(theta) / 10 <= 30 cuts the unconstrained minimum (sum 380) off."""
    fake()
    best, fbest = _constrained_reference(list(BOUNDS), 300.0)
    r = _tune(method=method, constraints={"torque_peak": 30.0}, max_iter=100)
    assert r.terms["torque_peak"] <= 30.0 * (1 + 1e-3)  # ctol: best may exceed the bound by 0.1 %
    assert r.objective == pytest.approx(fbest, rel=1e-3)
    assert r.best == pytest.approx(best, rel=2e-2)
    assert r.success and r.history.loc[r.history["evaluation"] == r.history.loc[
        r.history["objective"] == r.objective, "evaluation"].iloc[0], "feasible"].all()
    assert not r.history.iloc[0]["feasible"]  # the start (sum 3610) violates it
    last = r.history[r.history["iterate"]].iloc[-1]  # the optimiser's own last iterate
    assert last["torque_peak"] <= 30.0 * (1 + 1e-3) and last["objective"] == pytest.approx(fbest, rel=1e-3)


def test_constraints_need_a_gradient(fake):
    fake()
    with pytest.raises(StateError, match=r"constraints\.pos_err_max.*cannot be constrained.*torque_peak"):
        _tune(constraints={"pos_err_max": 0.01})
    with pytest.raises(StateError, match=r"constraints\.torque_peak: expected an upper bound > 0"):
        _tune(constraints={"torque_peak": -1.0})


@pytest.mark.parametrize("method", tm.METHODS)
def test_failed_runs_are_recorded_and_backed_off_from(fake, method):
    """The second and third simulations fail (one reports it, one raises): the optimiser backs off
    and still reaches the minimum; both are in the history and counted."""
    sens = fake(fail=lambda th, n: n == 2, raise_on={3})
    r = _tune(method=method, max_iter=100)
    h = r.history
    assert (~h["success"]).sum() == 2 and h.loc[[1, 2], "success"].eq(False).all()
    assert h.loc[[1, 2], "objective"].isna().all() and h.loc[[1, 2], "grad_norm"].isna().all()
    assert "diverged" in h.loc[1, "message"] and "diverged" in h.loc[2, "message"]
    assert r.n_simulations == sens.calls == len(h)
    assert r.best == pytest.approx(TARGET, rel=1e-3)


def test_a_failing_start_is_skipped_and_nothing_crashes(fake):
    fake(fail=lambda th, n: th[0] > 2000)  # the scenario's start fails, the Latin-hypercube ones mostly not
    r = _tune(starts=3, seed=1)
    assert "start 0: the run at the start point failed" in r.message
    assert np.isnan(r.start_objective) and np.isfinite(r.objective)
    fake(fail=lambda th, n: True)  # every run fails
    r = _tune(starts=2)
    assert not r.success and np.isnan(r.objective) and r.best == r.start
    assert "no run succeeded" in r.message and r.n_simulations == 2


def test_starts_scenario_values_clipped_then_latin_hypercube_or_given(fake):
    fake()
    bounds = {"Kp": (30.0, 1000.0), "Kd": (6.0, 600.0), "m_des": (10.0, 100.0)}
    r = _tune(params=bounds, starts=5, seed=3, max_iter=2)
    assert r.start == {"Kp": 1000.0, "Kd": 600.0, "m_des": 10.0}  # the scenario's 3000 clipped
    h = r.history
    assert h.loc[0, "iteration"] == -1 and h.loc[0, "Kp"] == 3000.0  # its own run, read for the values
    assert h.loc[1, "iteration"] == 0 and h.loc[1, "iterate"] and h.loc[1, "Kp"] == 1000.0
    assert r.n_simulations == len(h)
    firsts = np.array([[s["start"][k] for k in bounds] for s in r.starts[1:]])
    u = (np.log(firsts) - np.log([b[0] for b in bounds.values()])) / np.log([b[1] / b[0] for b in bounds.values()])
    assert ((u >= 0) & (u <= 1)).all()
    assert all(sorted(np.floor(u[:, j] * 4).astype(int)) == [0, 1, 2, 3] for j in range(3))  # one per stratum
    again = _tune(params=bounds, starts=5, seed=3, max_iter=2)
    assert [s["start"] for s in again.starts] == [s["start"] for s in r.starts]  # seeded
    g = _tune(params=bounds, starts=[{"Kp": 100.0}, {"Kd": 50.0, "m_des": 50.0}], start={"Kp": 500.0}, max_iter=2)
    assert [s["start"] for s in g.starts] == [{"Kp": 500.0, "Kd": 600.0, "m_des": 10.0},
                                             {"Kp": 100.0, "Kd": 600.0, "m_des": 10.0},
                                             {"Kp": 500.0, "Kd": 50.0, "m_des": 50.0}]
    assert g.history.loc[0, "iteration"] == -1  # the scenario's run (for Kd, m_des) is not the given start
    with pytest.raises(StateError, match=r"starts\[0\]\.Kp: 5000.0 is outside the bounds"):
        _tune(starts=[{"Kp": 5000.0}])
    with pytest.raises(StateError, match=r"start\.Kq: not a tuned parameter"):
        _tune(start={"Kq": 1.0})


def test_arguments_reach_the_sensitivity(fake):
    sens = fake()
    _tune(window=(1.0, 2.0), overrides={"duration": 5.0}, max_iter=2,
          objective={"pose_err_sq": 2.0, "torque_sq": 1e-6})
    kw = sens.kwargs[-1]
    assert kw["scenario"] == SCENARIO and kw["params"] == list(BOUNDS) and kw["window"] == (1.0, 2.0)
    assert kw["overrides"] == {"duration": 5.0} and kw["objective"] == {"pose_err_sq": 2.0, "torque_sq": 1e-6}
    assert set(kw["values"]) == set(BOUNDS)
    # the scenario's system is loaded once and every simulation runs on it
    assert isinstance(kw["system"], coopdyn.System) and all(k["system"] is kw["system"] for k in sens.kwargs)


def _rosenbrock(c=np.array([100.0, 30.0])):
    """Rosenbrock's function of z = log(theta / c): minimum 0 at z = (1, 1), a curved valley."""
    def rosen(th):
        z = np.log(th / c)
        f = (1 - z[0]) ** 2 + 100 * (z[1] - z[0] ** 2) ** 2
        dz = np.array([-2 * (1 - z[0]) - 400 * z[0] * (z[1] - z[0] ** 2), 200 * (z[1] - z[0] ** 2)])
        return f, dz / th
    return rosen


def test_starts_are_simulated_together_each_as_it_would_run_alone(fake, monkeypatch):
    """With several starts, every round of their optimisers' points is one batch (the starts'
    points together, in the order of the starts); each start's optimisation is the one it runs
    alone, point for point; the history's clock runs forward."""
    sizes = []
    orig = FakeBatch.__call__

    def spy(self, *a, **kw):
        sizes.append(len(kw["members"]))
        return orig(self, *a, **kw)
    monkeypatch.setattr(FakeBatch, "__call__", spy)
    fake(f=_rosenbrock(), defaults={"Kp": 60.0, "Kd": 20.0})
    bounds = {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0)}
    r = _tune(params=bounds, starts=[{"Kp": 1000.0}, {"Kd": 300.0}, {"Kp": 40.0, "Kd": 500.0}], max_iter=8)
    assert sizes[0] == 4 and sum(sizes) == r.n_simulations - 1 == len(r.history) - 1  # (1: the scenario's run)
    assert len(sizes) < r.n_simulations / 2  # rounds, not one simulation after the other
    h = r.history
    assert (h["seconds"].diff().dropna() >= 0).all() and 0 <= h["seconds"].iloc[0] <= h["seconds"].iloc[-1] <= r.seconds
    assert set(h["start"]) == {0, 1, 2, 3}
    for s, info in enumerate(r.starts):
        alone = _tune(params=bounds, start=info["start"], max_iter=8).history
        mine = h[(h["start"] == s) & (h["iteration"] >= 0)]
        for k in ("Kp", "Kd", "objective", "iteration", "iterate"):
            assert mine[k].tolist() == alone[k].tolist(), (s, k)


def test_starts_run_one_after_the_other_where_scipy_is_older(fake, monkeypatch):
    """Where several optimisers may not run at once (scipy < 1.16) the starts run in turn, each
    as it would alone, and no batch is asked for."""
    fake(f=_rosenbrock(), defaults={"Kp": 60.0, "Kd": 20.0})
    bounds = {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0)}
    starts = [{"Kp": 1000.0}, {"Kd": 300.0}]
    together = _tune(params=bounds, starts=starts, max_iter=8)
    monkeypatch.setattr(tm, "_reentrant_optimisers", lambda: False)
    monkeypatch.setattr(tm, "_sensitivity_batch", lambda: lambda *a, **kw: pytest.fail("a batch was asked for"))
    alone = _tune(params=bounds, starts=starts, max_iter=8)
    assert alone.history["start"].is_monotonic_increasing
    for s in range(3):
        a, b = (r.history[(r.history["start"] == s) & (r.history["iteration"] >= 0)] for r in (together, alone))
        assert a["objective"].tolist() == b["objective"].tolist(), s


def test_an_error_in_a_batch_stops_every_start(fake, monkeypatch):
    """A batch that raises (an invalid member, say) stops the tuning with that error; no start
    is left waiting."""
    fake()
    calls = {"n": 0}
    orig = FakeBatch.__call__

    def failing(self, *a, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            raise StateError("internal: Kt = 1.5 makes the closed tension loop unstable")
        return orig(self, *a, **kw)
    monkeypatch.setattr(FakeBatch, "__call__", failing)
    with pytest.raises(StateError, match="tension loop unstable"):
        _tune(starts=3, max_iter=20)
    assert calls["n"] == 3


HISTORY_COLUMNS = ["evaluation", "start", "iteration", "iterate", "Kp", "Kd", "m_des", "objective", "grad_norm",
                   "pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "contact_force_sq", "torque_peak",
                   "feasible", "success", "message", "seconds"]


def test_history_columns_and_csv_round_trip(fake, tmp_path):
    fake(fail=lambda th, n: n == 2)
    r = _tune(starts=2, constraints={"torque_peak": 30.0}, method="SLSQP")
    assert list(r.history.columns) == HISTORY_COLUMNS
    h = r.history
    assert h["evaluation"].tolist() == list(range(len(h))) and set(h["start"]) == {0, 1}
    assert h.groupby("start")["iteration"].apply(lambda s: s.is_monotonic_increasing).all()
    it = h[h["iterate"]]
    assert it.groupby("start")["iteration"].apply(lambda s: s.tolist() == list(range(len(s)))).all()
    p = r.to_csv(tmp_path / "history.csv")
    pd.testing.assert_frame_equal(tm.read_history(p), h)
    rec = tomllib.loads(r.to_toml(tmp_path / "best.toml").read_text())
    assert rec["best"] == r.best and rec["start"] == r.start and rec["objective"] == r.objective
    assert rec["bounds"]["Kp"] == [30.0, 3000.0] and rec["n_simulations"] == r.n_simulations


@pytest.mark.parametrize("kw, msg", [
    ({"method": "BFGS"}, r"method: expected one of L-BFGS-B, SLSQP, trust-constr"),
    ({"params": {"Kp": (300.0, 30.0)}}, r"params\.Kp: low >= high"),
    ({"params": {"Kp": (0.0, 30.0)}}, r"params\.Kp: a log parameter needs low > 0"),
    ({"params": {"Kq": (1.0, 30.0)}}, r"params: unknown name \['Kq'\]"),
    ({"objective": {"pos_err_max": 1.0}}, r"objective\.pos_err_max: unknown term"),
    ({"objective": {}}, r"objective: expected a table"),
    ({"window": (2.0, 1.0)}, r"window: expected \[t0, t1\]"),
    ({"max_iter": 0}, r"max_iter: expected an integer >= 1"),
])
def test_bad_arguments_are_refused_before_any_run(fake, kw, msg):
    sens = fake()
    with pytest.raises(StateError, match=msg):
        _tune(**kw)
    assert sens.calls == 0


def test_plant_and_wall_names_are_known():
    names = tm.known_params(SCENARIO)
    assert {"Kp", "Kd", "m_des", "Kt", "Kti", "arm1.k", "m_obj", "wall_K", "wall_D"} <= set(names)


def test_sensitivity_is_imported_lazily():
    if importlib.util.find_spec("coopdyn.sensitivity") is None:
        with pytest.raises(CoopdynError, match="needs coopdyn.sensitivity"):
            tm._sensitivity()
    else:
        assert callable(tm._sensitivity())


def test_run_with_values_sets_gains_loop_gains_plant_and_wall(three_arm):
    r = tm.run_with_values("mic_flexible_contact", {"Kp": 100.0, "Kt": 1.5, "arm1.k": 200.0, "wall_K": 5e4},
                           {"duration": 0.1})
    assert r.success and r.attrs["gains"]["Kp"] == 100.0 and r.attrs["law_params"]["Kt"] == 1.5
    assert r.attrs["params"]["arm1.k"] == 200.0 and r.attrs["wall_params"]["K"] == 5e4


# ---------------------------------------------------------------------------------------------
# Tune files and `coopdyn tune`

TUNE = '''scenario = "mic_flexible"        # bundled or relative path
method = "L-BFGS-B"
log = true
max_iter = 30
[params]
Kp = [30, 3000]
Kd = [6, 600]
m_des = [10, 100]
[objective]
pose_err_sq = 1.0
torque_sq = 1e-6
[constraints]
torque_peak = 100.0
[overrides]
duration = 1.0
'''


def _write(tmp_path, text, name="TUNE.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_tune_file_reads_every_field(tmp_path):
    d = tm.load_tune(_write(tmp_path, TUNE + '[start]\nKp = 1000.0\n'))
    assert d["name"] == "TUNE" and d["scenario"] == "mic_flexible" and d["method"] == "L-BFGS-B"
    assert d["params"] == {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0), "m_des": (10.0, 100.0)}
    assert d["objective"] == {"pose_err_sq": 1.0, "torque_sq": 1e-6} and d["constraints"] == {"torque_peak": 100.0}
    assert d["overrides"] == {"duration": 1.0} and d["start"] == {"Kp": 1000.0} and d["max_iter"] == 30
    (tmp_path / "sc").mkdir()
    (tmp_path / "sc" / "mine.toml").write_text('name = "mine"\nbase = "mic_flexible"\nduration = 2.0\n')
    d = tm.load_tune(_write(tmp_path, TUNE.replace('"mic_flexible"', '"sc/mine.toml"'), "rel.toml"))
    assert d["scenario"] == str(tmp_path / "sc" / "mine.toml")


@pytest.mark.parametrize("edit, msg", [
    (lambda t: t.replace('method = "L-BFGS-B"', 'method = "Nelder-Mead"'),
     r"field 'method': expected one of L-BFGS-B, SLSQP, trust-constr, found 'Nelder-Mead'"),
    (lambda t: "colour = 3\n" + t, r"field 'colour': unknown field \(known: name, description, scenario"),
    (lambda t: t.replace("Kp = [30, 3000]", "Kp = [3000, 30]"), r"field 'params.Kp': low >= high \(3000 >= 30\)"),
    (lambda t: t.replace("Kp = [30, 3000]", "Kp = 30"), r"field 'params.Kp': expected \[low, high\]"),
    (lambda t: t.replace("[objective]\npose_err_sq = 1.0\ntorque_sq = 1e-6\n", ""),
     r"field 'objective': missing \(required\)"),
    (lambda t: t.replace("[params]\nKp = [30, 3000]\nKd = [6, 600]\nm_des = [10, 100]\n", ""),
     r"field 'params': missing \(required\)"),
    (lambda t: t.replace("Kd = [6, 600]", "Kq = [6, 600]"), r"field 'params.Kq': unknown parameter"),
    (lambda t: t.replace("torque_peak = 100.0", "pos_err_max = 0.1"),
     r"field 'constraints.pos_err_max': cannot be constrained"),
    (lambda t: t.replace('"mic_flexible"', '"no_such_scenario"'), r"field 'scenario': 'no_such_scenario'"),
    (lambda t: t.replace("duration = 1.0", "durations = 1.0"), r"field 'overrides': \['durations'\]"),
    (lambda t: "window = [3.0, 1.0]\n" + t, r"field 'window': expected \[t0, t1\]"),
    (lambda t: "starts = 0\n" + t, r"field 'starts': expected an integer >= 1"),
    (lambda t: t + "[start]\nKp = 1e5\n", r"field 'start.Kp': 100000.0 is outside the bounds"),
    (lambda t: t.replace("max_iter = 30", "max_iter = 30\nmax_iter = 3"), r"not valid TOML"),
])
def test_bad_tune_files_name_the_file_and_the_field(tmp_path, edit, msg):
    p = _write(tmp_path, edit(TUNE))
    with pytest.raises(SpecError, match=msg) as e:
        tm.load_tune(p)
    assert str(e.value).startswith(str(p))


def test_cli_tune_writes_history_best_and_figure(fake, tmp_path, capsys):
    sens = fake()
    p = _write(tmp_path, TUNE)
    out = tmp_path / "o"
    assert main(["tune", str(p), "--out", str(out)]) == 0
    cap = capsys.readouterr()
    h = tm.read_history(out / "history.csv")
    assert len(h) == sens.calls and list(h.columns) == HISTORY_COLUMNS
    progress = [ln for ln in cap.err.splitlines() if ln.startswith("tune: sim")]
    assert len(progress) == len(h)  # one progress line per simulation
    best = tomllib.loads((out / "best.toml").read_text())
    assert best["best"] == pytest.approx(TARGET, rel=1e-3) and best["scenario"] == "mic_flexible"
    assert (out / "tune.png").stat().st_size > 20000
    assert "objective" in cap.out and str(out / "history.csv") in cap.out
    assert sens.kwargs[0]["overrides"] == {"duration": 1.0}
    # a bad file: a message naming it, exit 2, no traceback
    bad = _write(tmp_path, TUNE.replace('method = "L-BFGS-B"', 'method = "BFGS"'), "bad.toml")
    assert main(["tune", str(bad), "--out", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err
    assert "bad.toml" in err and "field 'method'" in err and "Traceback" not in err


def test_cli_tune_quiet_without_plot(fake, tmp_path, capsys):
    fake()
    assert main(["tune", str(_write(tmp_path, TUNE)), "--out", str(tmp_path / "q"), "--quiet", "--no-plot"]) == 0
    assert "tune: sim" not in capsys.readouterr().err
    assert sorted(p.name for p in (tmp_path / "q").iterdir()) == ["best.toml", "history.csv"]


# ---- with the real sensitivities (coopdyn.sensitivity) ----

FAST = {"duration": 2.0, "path": {"L": 0.2, "A": 0.1, "T": 1.5}}


def test_tuning_on_exact_gradients_beats_a_fine_grid():
    """Kp, Kd of MIC on a fast path: end-effector error against torque. The tuned objective is at
    most 0.5 % above the best of a 14 x 14 log grid over the same bounds (196 runs), and
    the optimum it reports satisfies the bound-constrained first-order conditions."""
    pytest.importorskip("casadi")
    obj = {"ee_err_sq": 1.0, "torque_sq": 2e-6}
    bounds = {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0)}
    res = coopdyn.tune("mic_flexible", params=bounds, objective=obj, overrides=FAST, max_iter=40, tol=1e-10)
    assert res.success and res.objective < res.start_objective
    kp, kd = np.meshgrid(np.geomspace(30, 3000, 14), np.geomspace(6, 600, 14), indexing="ij")
    b = coopdyn.rollout("mic_flexible", params={"Kp": kp.ravel(), "Kd": kd.ravel()}, overrides=FAST)
    grid = (b.metrics["ee_err_sq"] + 2e-6 * b.metrics["torque_sq"]).to_numpy()
    # the objective has a long flat valley (a damping ratio, Kd ~ Kp/10, over a decade of Kp, varying by
    # 0.2 % along it): the optimiser stops in it, within 0.5 % of the grid's best, far below the rest
    assert res.objective <= grid.min() * (1 + 5e-3), (res.objective, grid.min())
    assert res.objective < np.median(grid)
    assert res.n_simulations < len(grid) / 4
    s = coopdyn.sensitivity("mic_flexible", list(bounds), obj, values=res.best, overrides=FAST)
    assert s.value == pytest.approx(res.objective, rel=1e-12)
    for j, k in enumerate(bounds):  # projected gradient ~ 0 in log-parameters (relative to the objective)
        g = s.gradient[j] * s.values[j] / s.value
        lo, hi = bounds[k]
        at_lo, at_hi = s.values[j] <= lo * (1 + 1e-6), s.values[j] >= hi * (1 - 1e-6)
        assert (at_lo and g > 0) or (at_hi and g < 0) or abs(g) < 2e-3, (k, s.values[j], g)


def test_batched_starts_on_exact_gradients_are_the_starts_alone():
    """Three starts on the real sensitivities, their points simulated together in the SIMD batch
    engine: each start's history is the one it has when tuned alone, bit for bit."""
    pytest.importorskip("casadi")
    obj = {"ee_err_sq": 1.0, "torque_sq": 2e-6}
    bounds = {"Kp": (30.0, 3000.0), "Kd": (6.0, 600.0)}
    starts = [{"Kp": 100.0, "Kd": 10.0}, {"Kp": 2000.0, "Kd": 50.0}]
    res = coopdyn.tune("mic_flexible", params=bounds, objective=obj, overrides=FAST, max_iter=6,
                       start={"Kp": 500.0, "Kd": 200.0}, starts=starts)
    h = res.history
    assert set(h["start"]) == {0, 1, 2} and h["success"].all()
    for s, info in enumerate(res.starts):
        alone = coopdyn.tune("mic_flexible", params=bounds, objective=obj, overrides=FAST, max_iter=6,
                             start=info["start"]).history
        mine = h[h["start"] == s]
        for k in ("Kp", "Kd", "objective", "grad_norm", "iterate"):
            assert mine[k].tolist() == alone[k].tolist(), (s, k)

