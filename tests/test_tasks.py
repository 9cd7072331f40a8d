"""Desired object trajectories (coopdyn.tasks, derive/codegen/templates/task_eval.c): the waypoint and
table kinds are C2 through every knot and pass through their samples, the table spline reproduces
what it should, rates and accelerations are the time derivatives of the pose for every kind, the
s_curve equals the CasADi path kernel, the C evaluator equals NumPy, and bad input is refused
with errors naming the field, file, row and column."""
from __future__ import annotations

import ctypes
import math
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import coopdyn_derive
from coopdyn import StateError, build, tasks
from coopdyn.control import path_params
from coopdyn_derive.planar.task import PATH_PARAMS, path_expressions

TEMPLATE = Path(coopdyn_derive.__file__).resolve().parent / "codegen" / "templates" / "task_eval.c"
WAYPOINTS = {"kind": "waypoints", "times": [0.5, 1.5, 2.0, 4.0, 4.5],
             "poses": [[0.0, 0.0, 0.0], [0.3, 0.1, 0.4], [0.35, 0.3, 0.2], [0.1, 0.2, -0.3], [0.0, 0.05, 0.0]]}
S_CURVE = {"L": 0.4, "A": 0.2, "t0": 1.0, "T": 6.0}


def _write_csv(path: Path, header, rows):
    lines = [",".join(header)] + [",".join(repr(float(v)) for v in r) for r in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def _smooth(t):
    """Pose, rate, acceleration of a smooth motion on [0, 2 pi] at rest (v = a = 0) at both ends."""
    c, s = np.cos(t), np.sin(t)
    p = np.column_stack([t - s, 0.2 * (1 - c) ** 2, 0.1 * (t - s)])
    v = np.column_stack([1 - c, 0.4 * (1 - c) * s, 0.1 * (1 - c)])
    a = np.column_stack([s, 0.4 * (s * s + (1 - c) * c), 0.1 * s])
    return p, v, a


@pytest.fixture
def plans(tmp_path):
    """Every knot plan: waypoints rest and through, tables without and with rates."""
    t = np.sort(np.r_[0.0, 2 * np.pi, np.random.default_rng(1).uniform(0.2, 2 * np.pi - 0.2, 23)])
    p, v, _ = _smooth(t)
    _write_csv(tmp_path / "pos.csv", ["t", "x", "y", "phi"], np.column_stack([t, p]))
    _write_csv(tmp_path / "rates.csv", ["t", "x", "y", "phi", "vx", "vy", "omega"], np.column_stack([t, p, v]))
    return {
        "rest": tasks.plan_path(WAYPOINTS, None),
        "through": tasks.plan_path({**WAYPOINTS, "velocity": "through"}, None),
        "table": tasks.plan_path({"kind": "table", "file": "pos.csv"}, None, base_dir=tmp_path),
        "table_rates": tasks.plan_path({"kind": "table", "file": "rates.csv"}, None, base_dir=tmp_path),
    }


def _knots(data):
    assert data[0] == 1.0 and data.size == 2 + tasks.KNOT_WIDTH * int(data[1])
    return data[2:].reshape(-1, tasks.KNOT_WIDTH)


# ----------------------------------------------------------------------------- continuity, knots
@pytest.mark.parametrize("name", ["rest", "through", "table", "table_rates"])
def test_c2_at_every_knot(plans, name):
    """Left limit (the time one ulp before the knot, i.e. the end of the previous segment or the
    hold) and right value agree in pose, rate and acceleration at every knot, end knots included."""
    data = plans[name]
    kn = _knots(data)
    tk = kn[:, 0]
    left = tasks.evaluate(data, np.nextafter(tk, -np.inf))
    right = tasks.evaluate(data, tk)
    for L, R in zip(left, right):
        np.testing.assert_allclose(L, R, rtol=0, atol=1e-9)
    # the knots' own values come out at the knot times
    for R, j in zip(right, (1, 4, 7)):
        np.testing.assert_array_equal(R, kn[:, j:j + 3])
    # ends at rest: the hold joins without a jump
    for j in (4, 7):
        assert np.all(kn[[0, -1], j:j + 3] == 0.0)
    # and the plan does move and accelerate between the knots (the checks above are not about a constant)
    _, v, a = tasks.evaluate(data, 0.75 * tk[:-1] + 0.25 * tk[1:])
    assert np.abs(v).max() > 1e-2 and np.abs(a).max() > 1e-2


def test_segment_end_values_match_the_next_knot(plans):
    """The segment polynomial evaluated at its far end (tau = h) reproduces the next knot's
    pose, rate and acceleration: the coefficient formulas are right, not just continuous."""
    for data in plans.values():
        kn = _knots(data)
        h = kn[1:, 0] - kn[:-1, 0]
        p, v, a = tasks._segment_eval(kn[:-1], kn[1:], h)
        np.testing.assert_allclose(p, kn[1:, 1:4], rtol=0, atol=1e-12)
        np.testing.assert_allclose(v, kn[1:, 4:7], rtol=0, atol=1e-9)
        np.testing.assert_allclose(a, kn[1:, 7:10], rtol=0, atol=1e-7 * max(1.0, np.abs(kn[:, 7:10]).max()))


def test_rest_to_rest_waypoints(plans):
    data = plans["rest"]
    t = np.array(WAYPOINTS["times"])
    pose, vel, acc = tasks.evaluate(data, t)
    np.testing.assert_array_equal(pose, np.array(WAYPOINTS["poses"]))
    assert np.all(vel == 0.0) and np.all(acc == 0.0)
    # between waypoints it moves, and a rest segment never overshoots its two waypoints (monotone
    # quintic smoothstep per coordinate)
    ts = np.linspace(t[0], t[-1], 2001)
    p, v, _ = tasks.evaluate(data, ts)
    assert np.abs(v).max() > 0.1
    k = np.clip(np.searchsorted(t, ts, side="right") - 1, 0, len(t) - 2)
    P = np.array(WAYPOINTS["poses"])
    lo, hi = np.minimum(P[k], P[k + 1]), np.maximum(P[k], P[k + 1])
    assert np.all(p >= lo - 1e-12) and np.all(p <= hi + 1e-12)


def test_through_waypoints_rule(plans):
    """Interior rates and accelerations are those of the parabola through the waypoint and its
    two neighbours; ends at rest; the poses pass exactly through the waypoints."""
    data = plans["through"]
    kn = _knots(data)
    t, P = np.array(WAYPOINTS["times"]), np.array(WAYPOINTS["poses"])
    np.testing.assert_array_equal(kn[:, 0], t)
    np.testing.assert_array_equal(tasks.evaluate(data, t)[0], P)
    for k in range(1, len(t) - 1):
        c = np.polyfit(t[k - 1:k + 2], P[k - 1:k + 2], 2)  # (3, 3): one parabola per coordinate
        np.testing.assert_allclose(kn[k, 4:7], 2 * c[0] * t[k] + c[1], atol=1e-9)
        np.testing.assert_allclose(kn[k, 7:10], 2 * c[0], atol=1e-9)
    assert np.abs(kn[1:-1, 4:7]).max() > 0.1 and np.abs(kn[1:-1, 7:10]).max() > 0.1  # genuinely moving
    # equal spacing: the Catmull-Rom slope
    eq = tasks.plan_path({"kind": "waypoints", "times": [0, 1, 2], "poses": [[0, 0, 0], [1, 3, 0], [4, 1, 1]],
                          "velocity": "through"}, None)
    np.testing.assert_allclose(_knots(eq)[1, 4:7], [2.0, 0.5, 0.5], atol=1e-15)
    # two waypoints: nothing interior, the same as rest
    two = {"kind": "waypoints", "times": [0, 1], "poses": [[0, 0, 0], [1, 1, 1]]}
    np.testing.assert_array_equal(tasks.plan_path({**two, "velocity": "through"}, None), tasks.plan_path(two, None))


def test_hold_before_and_after(plans):
    for data in plans.values():
        kn = _knots(data)
        ts = np.array([kn[0, 0] - 10.0, kn[0, 0] - 1e-3, kn[-1, 0], kn[-1, 0] + 1e-3, kn[-1, 0] + 100.0])
        p, v, a = tasks.evaluate(data, ts)
        np.testing.assert_array_equal(p[:2], np.tile(kn[0, 1:4], (2, 1)))
        np.testing.assert_array_equal(p[2:], np.tile(kn[-1, 1:4], (3, 1)))
        assert np.all(v == 0.0) and np.all(a == 0.0)
        assert tasks.duration_hint(data) == kn[-1, 0]


# ----------------------------------------------------------------------------- table splines
def test_table_passes_through_samples_and_reproduces_a_cubic(tmp_path):
    """Positions: exactly the samples. A cubic at rest at both ends (zero slopes) is reproduced to
    1e-12 on every segment but the first and last (whose end accelerations are set to 0 so the
    hold joins with continuous acceleration); there the samples still match exactly."""
    rng = np.random.default_rng(7)
    t = np.sort(np.r_[0.0, 2.0, rng.uniform(0.1, 1.9, 12)])
    u = t / 2.0
    cubic = lambda s: np.column_stack([0.3 * (3 * s**2 - 2 * s**3) + 0.1, -0.2 * (3 * s**2 - 2 * s**3),  # noqa: E731
                                       0.5 * (3 * s**2 - 2 * s**3) - 0.25])
    dcubic = lambda s: np.column_stack([0.3, -0.2, 0.5]) * (6 * s - 6 * s**2)[:, None] / 2.0  # noqa: E731
    ddcubic = lambda s: np.column_stack([0.3, -0.2, 0.5]) * (6 - 12 * s)[:, None] / 4.0  # noqa: E731
    _write_csv(tmp_path / "c.csv", ["t", "x", "y", "phi"], np.column_stack([t, cubic(u)]))
    data = tasks.plan_path({"kind": "table", "file": "c.csv"}, None, base_dir=tmp_path)
    np.testing.assert_array_equal(tasks.evaluate(data, t)[0], cubic(u))
    ts = np.linspace(t[1], t[-2], 3001)
    p, v, a = tasks.evaluate(data, ts)
    np.testing.assert_allclose(p, cubic(ts / 2), rtol=0, atol=1e-12)
    np.testing.assert_allclose(v, dcubic(ts / 2), rtol=0, atol=1e-12)
    np.testing.assert_allclose(a, ddcubic(ts / 2), rtol=0, atol=1e-11)
    # the end segments differ from the cubic only by the acceleration set to zero at the ends
    kn = _knots(data)
    assert np.all(kn[[0, -1], 7:10] == 0) and np.abs(ddcubic(u[[0, -1]])).min() > 0.1


def test_table_of_a_smooth_motion_has_close_rates(tmp_path):
    t = np.linspace(0.0, 2 * np.pi, 41)
    P, _, _ = _smooth(t)
    _write_csv(tmp_path / "s.csv", ["t", "x", "y", "phi"], np.column_stack([t, P]))
    data = tasks.plan_path({"kind": "table", "file": "s.csv"}, None, base_dir=tmp_path)
    ts = np.linspace(0.0, 2 * np.pi, 2001)
    p, v, a = tasks.evaluate(data, ts)
    pa, va, aa = _smooth(ts)
    assert np.abs(p - pa).max() < 1e-5
    assert np.abs(v - va).max() < 2e-4
    assert np.abs(a - aa).max() < 1e-2
    # and the header order does not matter
    _write_csv(tmp_path / "r.csv", ["phi", "t", "y", "x"], np.column_stack([P[:, 2], t, P[:, 1], P[:, 0]]))
    np.testing.assert_array_equal(tasks.plan_path({"kind": "table", "file": str(tmp_path / "r.csv")}, None), data)


def test_table_with_rates_uses_them(tmp_path):
    """Given rates are the knot rates; accelerations are the derivative of a clamped cubic spline
    of the rates (zero at the ends), close to the analytic ones for a smooth motion."""
    t = np.linspace(0.0, 2 * np.pi, 41)
    P, V, _ = _smooth(t)
    V[[0, -1]] = 0.0
    _write_csv(tmp_path / "v.csv", ["t", "x", "y", "phi", "vx", "vy", "omega"], np.column_stack([t, P, V]))
    data = tasks.plan_path({"kind": "table", "file": "v.csv"}, None, base_dir=tmp_path)
    kn = _knots(data)
    np.testing.assert_array_equal(kn[:, 4:7], V)
    np.testing.assert_array_equal(kn[:, 1:4], P)
    from scipy.interpolate import CubicSpline
    np.testing.assert_allclose(kn[:, 7:10], CubicSpline(t, V, bc_type="clamped")(t, 1), rtol=0, atol=1e-12)
    ts = np.linspace(0.0, 2 * np.pi, 2001)
    p, v, a = tasks.evaluate(data, ts)
    pa, va, aa = _smooth(ts)
    assert np.abs(p - pa).max() < 1e-5 and np.abs(v - va).max() < 2e-4 and np.abs(a - aa).max() < 1e-2


# ----------------------------------------------------------------------------- derivatives
def _fd_check(data, ts, step=1e-6):
    """Central differences with step `step` [s]: vel = d pose/dt, acc = d vel/dt."""
    p, v, a = tasks.evaluate(data, ts)
    pp, vp, _ = tasks.evaluate(data, ts + step)
    pm, vm, _ = tasks.evaluate(data, ts - step)
    vs, as_ = np.abs(v).max(), np.abs(a).max()
    assert vs > 1e-2 and as_ > 1e-2  # a moving plan
    np.testing.assert_allclose((pp - pm) / (2 * step), v, rtol=0, atol=1e-6 * max(1.0, vs))
    np.testing.assert_allclose((vp - vm) / (2 * step), a, rtol=0, atol=1e-5 * max(1.0, as_))


@pytest.mark.parametrize("name", ["rest", "through", "table", "table_rates"])
def test_rates_are_time_derivatives_knots(plans, name):
    data = plans[name]
    end = tasks.duration_hint(data)
    ts = np.random.default_rng(2).uniform(-0.5, end + 0.5, 3000)
    _fd_check(data, ts)


def test_s_curve_equals_the_casadi_kernel_and_its_derivatives():
    t, pp = ca.SX.sym("t"), ca.SX.sym("pp", len(PATH_PARAMS))
    f = ca.Function("path", [t, pp], list(path_expressions(t, pp)))
    q0 = np.array([0.1, -0.2, 0.3])
    for table in (S_CURVE, {"L": 0.65, "A": -0.3, "t0": 0.0, "T": 20.0, "start": [1.0, 2.0, -0.5]},
                  {"L": 0.0, "A": 0.0}):
        data = tasks.plan_path(table, q0)
        assert data[0] == 0.0 and data.size == 8
        ts = np.r_[np.linspace(-1.0, tasks.duration_hint(data) + 1.0, 997), data[6], data[6] + data[7]]
        p, v, a = tasks.evaluate(data, ts)
        for k, tk in enumerate(ts):
            P, V, A = (np.asarray(x).reshape(-1) for x in f(tk, data[1:]))
            np.testing.assert_allclose(p[k], P, rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(v[k], V, rtol=1e-10, atol=1e-12)
            np.testing.assert_allclose(a[k], A, rtol=1e-10, atol=1e-12)
        if table["L"]:
            _fd_check(data, np.random.default_rng(3).uniform(-0.5, tasks.duration_hint(data) + 0.5, 2000))
        else:
            assert np.all(p == np.r_[q0]) and np.all(v == 0) and np.all(a == 0)


def test_s_curve_is_path_params():
    q0 = np.array([0.1, -0.2, 0.3])
    for table in (S_CURVE, {"start": [1.0, 2.0, 3.0], "L": 0.1}, {}):
        np.testing.assert_array_equal(tasks.plan_path(table, q0)[1:], path_params(None, q0, table))
    np.testing.assert_array_equal(tasks.plan_path(None, q0)[1:], path_params(None, q0, {}))
    np.testing.assert_array_equal(tasks.plan_path({"kind": "s_curve", **S_CURVE}, q0),
                                  tasks.plan_path(S_CURVE, q0))
    assert tasks.duration_hint(tasks.plan_path(S_CURVE, q0)) == 7.0


# ----------------------------------------------------------------------------- the C evaluator
@pytest.fixture(scope="module")
def c_eval(tmp_path_factory):
    d = tmp_path_factory.mktemp("task_eval")
    src = d / "task_eval_test.c"
    # the template's text itself, not an #include: the compile cache is keyed by this file's content
    src.write_text(TEMPLATE.read_text() + "\n"
                   "void eval_many(long long n, const double* ts, const double* data, double* out)\n"
                   "{\n    long long i;\n"
                   "    for (i = 0; i < n; ++i)\n"
                   "        cd_knots_eval(ts[i], data, out + 9 * i, out + 9 * i + 3, out + 9 * i + 6);\n}\n")
    lib = build.load_library(src)
    dp = ctypes.POINTER(ctypes.c_double)
    lib.eval_many.argtypes = [ctypes.c_longlong, dp, dp, dp]
    lib.eval_many.restype = None

    def run(data, ts):
        ts = np.ascontiguousarray(ts, dtype=float)
        data = np.ascontiguousarray(data, dtype=float)
        out = np.full((ts.size, 9), -1.0)
        lib.eval_many(ts.size, ts.ctypes.data_as(dp), data.ctypes.data_as(dp), out.ctypes.data_as(dp))
        return out[:, 0:3], out[:, 3:6], out[:, 6:9]
    return run


def test_c_evaluator_equals_numpy(plans, c_eval):
    two = tasks.plan_path({"kind": "waypoints", "times": [1.0, 2.5], "poses": [[0, 0, 0], [0.2, -0.1, 1.0]]}, None)
    for data in [*plans.values(), two]:
        kn = _knots(data)
        tk = kn[:, 0]
        ts = np.r_[np.random.default_rng(4).uniform(tk[0] - 1.0, tk[-1] + 1.0, 5000), tk,
                   np.nextafter(tk, -np.inf), np.nextafter(tk, np.inf), tk[0] - 1e3, tk[-1] + 1e3]
        # data followed by NaNs: reading past the K knots would show in the outputs
        buf = np.r_[data, np.full(50, np.nan)]
        got = c_eval(buf, ts)
        want = tasks.evaluate(data, ts)
        for g, w in zip(got, want):
            assert np.isfinite(g).all()
            np.testing.assert_allclose(g, w, rtol=1e-12, atol=1e-12)


def test_c_evaluator_refuses_a_bad_count(c_eval):
    for K in (0.0, 1.0, -3.0, np.nan):
        p, v, a = c_eval(np.array([1.0, K]), np.array([0.0, 1.0]))
        assert np.isnan(p).all() and np.isnan(v).all() and np.isnan(a).all()


# ----------------------------------------------------------------------------- validation
WP = {"kind": "waypoints", "times": [0.0, 1.0, 2.0], "poses": [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}


@pytest.mark.parametrize("table, match", [
    ({"kind": "spline"}, r"path\.kind: expected one of 's_curve', 'waypoints', 'table', got 'spline'"),
    ({"kind": 3}, r"path\.kind"),
    ({"L": 0.2, "times": [0, 1]}, r"path: unknown key \['times'\]"),
    ({"L": -0.1}, r"path\.L"),
    ({"T": 0.0}, r"path\.T: expected a number > 0"),
    ({"start": [1.0, 2.0]}, r"path\.start"),
    ({**WP, "L": 0.1}, r"path: unknown key \['L'\]"),
    ({"kind": "waypoints", "poses": WP["poses"]}, r"path\.times: missing"),
    ({"kind": "waypoints", "times": WP["times"]}, r"path\.poses: missing"),
    ({**WP, "times": [0.0, 1.0, 1.0]}, r"path\.times\[2\]: expected times strictly increasing, got 1\.0 after 1\.0"),
    ({**WP, "times": [0.0, 2.0, 1.0]}, r"path\.times\[2\]: expected times strictly increasing"),
    ({**WP, "times": [-1.0, 1.0, 2.0]}, r"path\.times\[0\]: expected a time >= 0"),
    ({**WP, "times": [0.0, math.nan, 2.0]}, r"path\.times\[1\]: expected a finite number"),
    ({**WP, "times": [0.0, "1", 2.0]}, r"path\.times\[1\]: expected a finite number"),
    ({**WP, "times": 1.0}, r"path\.times: expected a list"),
    ({**WP, "times": [0.0], "poses": [[0, 0, 0]]}, r"path\.times: expected at least 2 times, got 1"),
    ({**WP, "poses": WP["poses"][:2]}, r"path\.poses: expected one pose per time \(3\), got 2"),
    ({**WP, "poses": [[0, 0, 0], [1, 0], [1, 1, 0]]}, r"path\.poses\[1\]: expected a pose \[x, y, phi\] of 3 finite"),
    ({**WP, "poses": [[0, 0, 0], [1, 0, 0], [1, math.inf, 0]]}, r"path\.poses\[2\]: .*got \[1, inf, 0\]"),
    ({**WP, "poses": [[0, 0, 0], [1, 0, 0], "abc"]}, r"path\.poses\[2\]"),
    ({**WP, "velocity": "fast"}, r"path\.velocity: expected one of 'rest', 'through', got 'fast'"),
    ({"kind": "table"}, r"path\.file: missing"),
    ({"kind": "table", "file": 3}, r"path\.file: expected a file name"),
    ({"kind": "table", "file": "x.csv", "times": []}, r"path: unknown key \['times'\]"),
])
def test_bad_path_tables_are_refused(table, match):
    with pytest.raises(StateError, match=match):
        tasks.plan_path(table, [0.0, 0.0, 0.0])


def test_not_a_table():
    with pytest.raises(StateError, match=r"path: expected a table"):
        tasks.plan_path([1, 2], [0.0, 0.0, 0.0])


GOOD = ["t,x,y,phi", "0,0,0,0", "1,0.1,0.2,0.3", "2,0.2,0.1,0.0"]


@pytest.mark.parametrize("lines, match", [
    (["x,y,phi", "0,0,0", "1,1,1"], r"traj\.csv row 1: expected a column 't' in the header"),
    (["t,x,y,theta", "0,0,0,0", "1,1,1,1"], r"traj\.csv row 1 column 4: unknown column name 'theta'"),
    (["0,0,0,0", "1,1,1,1", "2,2,2,2"], r"traj\.csv row 1 column 1: unknown column name '0'"),
    (["t,x,y,phi,x", "0,0,0,0,0"], r"traj\.csv row 1: column 'x' appears twice"),
    (["t,x,y,phi,vx", "0,0,0,0,0", "1,1,1,1,0"], r"traj\.csv row 1: expected all of the rate columns"),
    ([GOOD[0], GOOD[1], "1,0.1,abc,0.3", GOOD[3]], r"traj\.csv row 3 column y: expected a number, got 'abc'"),
    ([GOOD[0], GOOD[1], "", "1,0.1,0.2,nan", GOOD[3]], r"traj\.csv row 4 column phi: expected a finite number"),
    ([GOOD[0], GOOD[1], "1,0.1,0.2", GOOD[3]], r"traj\.csv row 3: expected 4 cells \(t, x, y, phi\), got 3"),
    ([GOOD[0], GOOD[1], "0,0.1,0.2,0.3", GOOD[3]], r"traj\.csv row 3 column t: expected times strictly increasing"),
    (["t,x,y,phi", "-1,0,0,0", "1,1,1,1"], r"traj\.csv row 2 column t: expected a time >= 0"),
    (GOOD[:2], r"traj\.csv: expected at least 2 data rows below the header, got 1"),
    ([], r"traj\.csv: empty file"),
    (["t,x,y,phi,vx,vy,omega", "0,0,0,0,0,0,0", "1,1,1,1,0,0.5,0"],
     r"traj\.csv row 3 column vy: expected 0 at the first and last row"),
])
def test_bad_csv_tables_are_refused(tmp_path, lines, match):
    (tmp_path / "traj.csv").write_text("\n".join(lines) + "\n")
    with pytest.raises(StateError, match=r"path\.file: " + match):
        tasks.plan_path({"kind": "table", "file": "traj.csv"}, None, base_dir=tmp_path)


def test_csv_good_and_missing(tmp_path):
    (tmp_path / "traj.csv").write_text("\n".join(GOOD) + "\n")
    data = tasks.plan_path({"kind": "table", "file": "traj.csv"}, None, base_dir=tmp_path)
    assert data[1] == 3 and tasks.duration_hint(data) == 2.0
    with pytest.raises(StateError, match=r"path\.file: no such file 'traj\.csv'"):
        tasks.plan_path({"kind": "table", "file": "traj.csv"}, None, base_dir=tmp_path / "elsewhere")


def test_bad_data_vectors_are_refused():
    for bad in ([2.0, 1.0], [0.0, 1.0, 2.0], [1.0, 1.0] + [0.0] * 10, [1.0, 2.0] + [0.0] * 19, []):
        with pytest.raises(StateError, match="task data"):
            tasks.evaluate(np.array(bad), [0.0])
