"""The SIMD batch engine: its math helpers against libm, lanes against the scalar code bit for bit,
and whole batches against single runs (every law, rigid and flexible grasps, contact, saturation,
members that fail mid-run, spare lanes, per-member initial states)."""
import ctypes
import subprocess
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn import build
from coopdyn.control import run
from coopdyn.scenario import scenario_args

ROOT = Path(__file__).resolve().parent.parent
HEADER = ROOT / "derive" / "codegen" / "templates" / "cd_math.h"

SCALAR_C = """
#include "{h}"
void scal(const double* x, const double* y, double* out, long n) {{
  for (long i = 0; i < n; ++i) {{
    out[4 * i] = cd_sin(x[i]); out[4 * i + 1] = cd_cos(x[i]);
    out[4 * i + 2] = cd_fmax(x[i], y[i]); out[4 * i + 3] = cd_fmin(x[i], y[i]);
  }}
}}
"""
VECTOR_C = """
#define CD_VECTOR
#include "{h}"
int lanes(void) {{ return CD_LANES; }}
void vect(const double* x, const double* y, double* out, long n) {{
  for (long i = 0; i + CD_LANES <= n; i += CD_LANES) {{
    cdv a, b, r[4];
    memcpy(&a, x + i, sizeof a); memcpy(&b, y + i, sizeof b);
    r[0] = cd_vsin(a); r[1] = cd_vcos(a); r[2] = cd_vfmax(a, b); r[3] = cd_vfmin(a, b);
    for (int l = 0; l < CD_LANES; ++l) for (int j = 0; j < 4; ++j) out[4 * (i + l) + j] = r[j][l];
  }}
}}
"""


def _lib(tmp_path, name, code, flags):
    src = tmp_path / f"{name}.c"
    src.write_text(code.format(h=HEADER))
    so = tmp_path / f"{name}.so"
    subprocess.run([build._compiler(), *flags, "-shared", "-o", str(so), str(src), "-lm"], check=True)
    return ctypes.CDLL(str(so))


def test_math_helpers_are_accurate_and_lanes_equal_scalar_bit_for_bit(tmp_path):
    """cd_sin/cd_cos within 2 ulp of libm (NaN, inf, signed zeros, huge arguments included); the
    lane versions, compiled with the host's vector instructions, equal the scalar ones compiled
    with the plain flags, bit for bit; fmax/fmin follow C99 (NaN loses)."""
    scal = _lib(tmp_path, "scal", SCALAR_C, build.CFLAGS)
    vect = _lib(tmp_path, "vect", VECTOR_C, build.SIMD_FLAGS)
    rng = np.random.default_rng(7)
    special = [0.0, -0.0, np.pi, -np.pi, np.pi / 2, 2 * np.pi, np.pi / 4, 3 * np.pi / 4, 1e5, -1e5, 1.00001e5,
               1e300, np.inf, -np.inf, np.nan, 5e-324, -5e-324, 1e-9, 7.450580596923828125e-9, 710.0]
    x = np.concatenate([rng.uniform(-8, 8, 400_000), rng.uniform(-1e5, 1e5, 100_000),
                        np.exp(rng.uniform(-700, 14, 100_000)) * rng.choice([-1, 1], 100_000), special * 8])
    n = len(x) - len(x) % 8
    x = np.ascontiguousarray(x[:n])
    y = rng.permutation(x)
    # fmax/fmin: ties, signed zeros, NaN on either side and infinities, in every lane position
    pairs = [(0.0, -0.0), (-0.0, 0.0), (1.0, 1.0), (np.nan, 1.0), (1.0, np.nan), (np.nan, np.nan),
             (-np.inf, np.inf), (np.inf, -np.inf), (-0.0, -0.0), (2.0, 3.0)]
    for j, (a, b) in enumerate(pairs * 8):
        x[j], y[j] = a, b
    y = np.ascontiguousarray(y)
    out_s, out_v = np.zeros((n, 4)), np.zeros((n, 4))
    P = lambda a: a.ctypes.data_as(ctypes.c_void_p)  # noqa: E731
    scal.scal(P(x), P(y), P(out_s), ctypes.c_long(n))
    vect.vect(P(x), P(y), P(out_v), ctypes.c_long(n))
    assert vect.lanes() in (4, 8)
    assert np.array_equal(out_s.view(np.int64), out_v.view(np.int64))
    with np.errstate(invalid="ignore"):
        refs = (np.sin(x), np.cos(x))
    for got, ref in zip((out_s[:, 0], out_s[:, 1]), refs):
        fin = np.isfinite(ref)
        assert np.array_equal(np.isnan(got), np.isnan(ref))
        ulp = np.abs(got[fin] - ref[fin]) / np.spacing(np.abs(ref[fin]))
        assert ulp.max() <= 2.0
        zero = ref == 0
        assert np.array_equal(np.signbit(got[zero]), np.signbit(ref[zero]))
    both = ~np.isnan(x) & ~np.isnan(y)
    assert np.array_equal(out_s[both, 2], np.maximum(x, y)[both])
    assert np.array_equal(out_s[both, 3], np.minimum(x, y)[both])
    assert np.array_equal(out_s[:, 2], np.fmax(x, y), equal_nan=True)
    assert np.array_equal(out_s[:, 3], np.fmin(x, y), equal_nan=True)


def _same(a, b):
    """Equal bit for bit (NaN payloads and signed zeros included)."""
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    if a.dtype == float and b.dtype == float:
        return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))
    return a.shape == b.shape and np.array_equal(a, b)


def _check_members(batch, singles):
    for i, one in enumerate(singles):
        mine = batch.signals[i]
        assert mine.success == one.success and mine.message == one.message, i
        assert set(mine.signals) == set(one.signals)
        for name, v in one.signals.items():
            assert _same(mine.signals[name], v), (i, name)
        row = batch.metrics.iloc[i]
        for k, v in one.metrics.items():
            assert _same(row[k], v), (i, k, row[k], v)


@pytest.mark.parametrize("scenario, params", [
    # flexible grasps, wall contact; member 2 diverges mid-run (absurd grasp stiffness)
    ("mic_flexible_contact", {"Kp": [30.0, 3000.0, 300.0, 1000.0, 100.0], "arm1.k": [200.0, 200.0, 1e9, 150.0, 200.0]}),
    # rigid grasps, contact and torque saturation
    ("mic_rigid_contact", {"Kd": [60.0, 600.0, 300.0], "m_obj": [1.0, 1.2, 0.8]}),
    # rigid grasps dragged into arm 3's elbow singularity by absurd gravity at different steps
    ("mic_rigid_contact", {"gravity_y": [0.0, -100.0, -400.0, -2000.0, -9.81]}),
    # closed internal-force loop (grasp forces measured), per-member gains of that loop
    ("mic_internal_closed", {"Kt": [0.5, 2.0, 4.0], "Kti": [20.0, 5.0, 0.0]}),
    ("aoc_flexible_contact", {"Kp": [300.0, 3000.0], "wall_K": [2e4, 1e5]}),
    ("oic_flexible_contact", {"Kp": [300.0, 3000.0], "wall_D": [10.0, 500.0]}),
])
def test_batch_members_equal_single_runs_bit_for_bit(three_arm, scenario, params):
    """MuJoCo-rollout style: every signal, metric and message of every member of a SIMD batch is
    the single run's, bit for bit (including members that fail and the spare lanes of the last
    block, which must not leak into real members)."""
    b = coopdyn.rollout(scenario, system=three_arm, params=params, record=7, threads=2)
    n = len(b)
    system, kw = scenario_args(scenario, system=three_arm, record_every=7)
    singles = []
    for i in range(n):
        over = {k: v[i] for k, v in params.items()}
        plant = {k: v for k, v in over.items() if k in three_arm.param_names}
        gains = {k: v for k, v in over.items() if k in ("Kp", "Kd", "m_des")}
        internal = {k: v for k, v in over.items() if k in ("Kt", "Kti")}
        wall = {{"wall_K": "stiffness", "wall_D": "damping"}[k]: v for k, v in over.items() if k.startswith("wall")}
        mkw = dict(kw)
        mkw["gains"] = {**(kw["gains"] or {}), **gains}
        if internal:
            mkw["internal"] = {**kw["internal"], **internal}
        if wall:
            mkw["obstacle"] = {**kw["obstacle"], **wall}
        singles.append(run(three_arm.with_params(plant) if plant else three_arm, raise_on_failure=False, **mkw))
    if scenario == "mic_flexible_contact":
        assert [r.success for r in singles] == [True, True, False, True, True]
    if "gravity_y" in params:
        assert [r.success for r in singles] == [True, False, False, False, True]
        assert all("(arm 3, recovered joints theta_31, theta_32)" in r.message for r in singles[1:4])
    _check_members(b, singles)
    lean = coopdyn.rollout(scenario, system=three_arm, params=params, record="metrics", threads=1)
    scalar = coopdyn.rollout(scenario, system=three_arm, params=params, record="metrics", engine="scalar")
    assert lean.metrics.equals(scalar.metrics)


def test_per_member_initial_states_and_many_lanes(three_arm):
    """Members start from their own consistent states (object twist per member); 11 members fill
    one block and part of another; each equals its single run."""
    q, qd = zip(*[three_arm.consistent_state(three_arm.initial_state()[0][-3:], (0.02 * i, -0.01 * i, 0.05 * i))
                  for i in range(11)])
    q, qd = np.array(q), np.array(qd)
    b = coopdyn.rollout("mic_rigid_contact", system=three_arm, initial=(q, qd), params={"Kp": 1000.0},
                        record=50, overrides={"duration": 5.0})
    assert len(b) == 11 and b.metrics["success"].all()
    system, kw = scenario_args("mic_rigid_contact", system=three_arm, record_every=50, duration=5.0)
    kw["gains"] = {**(kw["gains"] or {}), "Kp": 1000.0}
    singles = [run(three_arm, initial=(q[i], qd[i]), **kw) for i in range(11)]
    _check_members(b, singles)
    assert not np.array_equal(b.signals[0].qd[0], b.signals[5].qd[0])
    with pytest.raises(coopdyn.StateError, match="initial"):
        coopdyn.rollout("mic_rigid_contact", system=three_arm, initial=(q[:, :4], qd))
    with pytest.raises(coopdyn.StateError, match="cannot broadcast"):
        coopdyn.rollout("mic_rigid_contact", system=three_arm, initial=(q, qd), params={"Kp": [1.0, 2.0]})
    bad = q[0].copy()
    bad[0] += 0.1  # violates arm 1's rigid grasp: refused for that member only
    r = coopdyn.rollout("mic_rigid_contact", system=three_arm, initial=(np.stack([q[0], bad]), qd[:2]),
                        overrides={"duration": 0.5})
    assert r.metrics["success"].tolist() == [True, False]
    assert "rigid grasp constraints" in r.metrics.loc[1, "message"]


@pytest.mark.parametrize("flags", [("-DCD_LANES=2",), ("-DCD_LANES=4", "-march=native")],
                         ids=["2-lanes-sse2", "4-lanes-native"])
def test_other_lane_widths_give_the_same_members(monkeypatch, flags):
    """The batch file is width-agnostic: built for 2 lanes with the x86-64 baseline (SSE2) or 4
    lanes with the host's instructions, every member still equals its single run bit for bit."""
    monkeypatch.setattr(build, "SIMD_FLAGS", build.CFLAGS + ("-fno-math-errno",) + flags)
    system = coopdyn.load_system("three_arm")
    for key in ("batch", "batch_loops", "laws"):
        system._shared.pop(key, None)
    try:
        _check_widths(system, flags)
    finally:
        for key in ("batch", "batch_loops", "laws"):  # later tests get the default build again
            system._shared.pop(key, None)


def _check_widths(system, flags):
    params = {"Kp": [30.0, 3000.0, 300.0], "arm1.k": [200.0, 1e9, 150.0]}
    b = coopdyn.rollout("mic_flexible_contact", system=system, params=params, record=50,
                        overrides={"duration": 8.0})
    assert system.batch_loop("FFF")[1] == int(flags[0].split("=")[1])
    s = coopdyn.rollout("mic_flexible_contact", system=system, params=params, record=50, engine="scalar",
                        overrides={"duration": 8.0})
    assert b.metrics["success"].tolist() == [True, False, True]
    for mine, one in zip(b.signals, s.signals):
        for name, v in one.signals.items():
            assert _same(mine.signals[name], v), name
    assert b.metrics.equals(s.metrics)


def test_stacked_signals_are_batch_first_and_padded(three_arm):
    b = coopdyn.rollout("mic_flexible_contact", system=three_arm, record=100,
                        params={"arm1.k": [200.0, 1e9, 150.0]}, overrides={"duration": 8.0})
    pose = b.signal("pose")
    assert pose.shape == (3, 81, 3)
    assert np.array_equal(pose[0], b.signals[0].pose) and np.array_equal(pose[2], b.signals[2].pose)
    n1 = len(b.signals[1])
    assert n1 < 81 and np.array_equal(pose[1, :n1], b.signals[1].pose) and np.isnan(pose[1, n1:]).all()
    assert b.signal("f_grasp").shape == (3, 81, 3, 2) and b.signal("saturation_time").shape == (3, 6)
    with pytest.raises(coopdyn.StateError, match="no signal"):
        b.signal("posture")
    with pytest.raises(coopdyn.StateError, match="nothing was recorded"):
        coopdyn.rollout("mic_flexible", system=three_arm, params={"Kp": 1.0}, overrides={"duration": 0.1}).signal("pose")


def test_heterogeneous_plans_in_one_batch_call(three_arm):
    """Members whose every per-member input differs (external wrench, path timing and so the metric
    windows, open vs closed tension loop, an infinite gain that makes the first command NaN) in one
    C batch call: each equals its single run, so no member reads another's row."""
    from coopdyn.batch import _run_group
    from coopdyn.control import execute, plan_run
    system, kw = scenario_args("mic_flexible_contact", system=three_arm, record_every=20, duration=4.0)
    kw_closed = dict(kw, internal={"mode": "closed", "Kt": 1.0, "Kti": 10.0})
    kw_open = dict(kw, internal={"mode": "open"})
    plans = [plan_run(three_arm, **kw_closed, wrench=(1.0, 0.0, 0.0)),
             plan_run(three_arm, **{**kw_open, "path": {**kw["path"], "T": 3.0}}, wrench=(0.0, -2.0, 0.1)),
             plan_run(three_arm, **{**kw_closed, "path": {**kw["path"], "t0": 1.0}}, wrench=(0.0, 0.0, 0.0)),
             plan_run(three_arm, **kw_open, wrench=(-1.0, 1.0, 0.0))]
    plans[3].lp = plans[3].lp.copy()
    plans[3].lp[plans[3].law.params.index("Kp")] = np.inf
    assert [p.measure for p in plans] == [1, 0, 1, 0] and len({p.mpar[3] for p in plans}) == 3
    singles = [execute(p, raise_on_failure=False) for p in plans]
    assert [r.success for r in singles] == [True, True, True, False] and "NaN" in singles[3].message
    rows, results = [None] * 4, [None] * 4
    _run_group(plans, list(range(4)), True, 2, rows, results)
    for mine, one in zip(results, singles):
        assert mine.message == one.message
        for name, v in one.signals.items():
            assert _same(mine.signals[name], v), name
        for k, v in one.metrics.items():
            assert _same(mine.metrics[k], v), k
    # rigid grasps: a start whose grasp points are out of the arms' reach stops at the first state
    # check (status 3, naming the arm), next to a member that runs
    system, kw = scenario_args("mic_rigid_contact", system=three_arm, record_every=20, duration=1.0)
    plans = [plan_run(three_arm, **kw) for _ in range(3)]
    for p, dx in zip(plans[1:], (3.0, -0.6)):
        p.y0 = p.y0.copy()
        p.y0[0] += dx
    singles = [execute(p, raise_on_failure=False) for p in plans]
    assert singles[0].success and all("left the reach" in r.message and "(arm " in r.message for r in singles[1:]), [r.message for r in singles]
    rows, results = [None] * 3, [None] * 3
    _run_group(plans, [0, 1, 2], True, 1, rows, results)
    for mine, one in zip(results, singles):
        assert mine.message == one.message
        for name, v in one.signals.items():
            assert _same(mine.signals[name], v), name


def test_two_arm_system_batches(two_arm):
    """The other bundled system (two dissimilar arms, one virtual link): batches of every law with
    rigid and flexible grasps equal their single runs."""
    for grasps in ("FF", "RF"):
        for law in ("mic", "aoc", "oic"):
            over = {"controller": law, "grasps": grasps, "duration": 3.0, "path": {"L": 0.0, "A": 0.0},
                    "obstacle": {"enabled": False},
                    "internal": {"mode": "closed", "Kt": 0.5, "Kti": 5.0, "t_des": [-5.0]}}
            params = {"Kp": [300.0, 3000.0, 30.0], "m_obj": [1.0, 2.0, 0.5]}
            b = coopdyn.rollout("mic_flexible", system=two_arm, params=params, record=25, overrides=over)
            s = coopdyn.rollout("mic_flexible", system=two_arm, params=params, record=25, overrides=over,
                                engine="scalar")
            assert b.metrics["success"].all(), b.metrics["message"].tolist()
            assert b.metrics.equals(s.metrics)
            for mine, one in zip(b.signals, s.signals):
                for name, v in one.signals.items():
                    assert _same(mine.signals[name], v), (grasps, law, name)
