"""The example law examples/laws/hybrid_force.py (docs/laws.md): a hybrid position/force law on
the paper's rigid contact task. It regulates the wall's contact force to F_des in steady state
while the object tracks the path along the wall's tangent and in rotation; its integral removes
the steady force error an unknown push leaves with the proportional gain alone, by the amount
the derivation predicts; it publishes its own pose target, so the recorded pose error measures
the tangential tracking, not its intended offset from the path along the normal; batch members
equal single runs bit for bit; the sweep over its gains shows the sampled loop's stability bound."""
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn import tasks
from coopdyn.control import plan_run, run
from coopdyn.scenario import scenario_args

pytest.importorskip("casadi")  # generating a user's law needs the generator

LAWS = Path(__file__).resolve().parent.parent / "examples" / "laws"
SCENARIO = LAWS / "hybrid_wall.toml"
LAW = LAWS / "hybrid_force.py"
F_DES, K_WALL, D_WALL = 50.0, 1.0e5, 5.0e3   # N; the scenario's wall (mic_rigid_contact's obstacle)
STEADY = 38.0                                # s: the last 2 s (path ends at 34 s, contact near 28 s)
TOL_F = 0.05                                 # N: steady contact force within this of F_des
TOL_TANGENT = 1e-4                           # m: tangential (y) tracking error, whole run
TOL_PHI = 0.01                               # deg: orientation tracking error, whole run


@pytest.fixture(scope="module")
def result():
    return coopdyn.run_scenario(SCENARIO)


@pytest.fixture(scope="module")
def path(result, three_arm):
    """The scenario's S path (desired object pose, (T, 3)) at the recorded times, evaluated in Python."""
    system, kw = scenario_args(SCENARIO, system=three_arm)
    return tasks.evaluate(plan_run(system, **kw).pp, result.t)[0]


def test_the_example_law_declares_what_the_docs_say(three_arm):
    law = coopdyn.load_law(LAW, three_arm)
    assert law.params == ("m_des", "Kp", "Kd", "F_des", "Kf", "Kfi", "Dn", "t_force", "nx", "ny",
                          "Kp_null", "Kd_null")
    assert law.defaults["F_des"] == F_DES and (law.defaults["nx"], law.defaults["ny"]) == (-1.0, 0.0)
    assert law.states == [("f_int", 1, True), ("engaged", 1, False)]
    assert [s[0] for s in law.signals] == ["f_normal", "f_error", "force_mode", "f_integral"]
    assert not law.uses_f_meas  # no grasp-force measurement: the loop does not measure


def test_the_contact_force_is_regulated_to_f_des_while_the_tangent_tracks(result, path):
    r = result
    assert r.success and r.attrs["controller"] == "hybrid_force"
    p = r.attrs["law_params"]
    assert p["F_des"] == F_DES and p["t_force"] == 22.0
    t, fn = r.t, r.f_normal
    ss = t >= STEADY
    # the recorded normal force is the wall's force along its normal (-x): the law measured it right
    assert np.allclose(fn, -r.f_contact[:, 0], atol=1e-9) and np.all(r.f_contact[:, 1] == 0)
    # steady state: the force is F_des, the wall pressed in by F_des / K (the object rests on it)
    assert np.abs(fn[ss] - F_DES).max() < TOL_F
    assert np.abs(r.penetration[ss] - F_DES / K_WALL).max() < 1e-3 * F_DES / K_WALL
    # the normal axis stopped following the path (it ends 8.4 cm behind the wall)...
    assert 0.08 < path[-1, 0] - r.pose[-1, 0] < 0.09
    # ...while the tangent and the rotation track it (position control)
    assert np.abs(path[:, 1] - r.pose[:, 1]).max() < TOL_TANGENT
    assert np.degrees(np.abs(path[:, 2] - r.pose[:, 2]).max()) < TOL_PHI
    assert r.metrics["saturation_time_max"] == 0.0


def test_the_law_publishes_its_target_so_the_pose_error_measures_the_tangent_not_the_offset(result, path):
    """Its published target is the path until force control engages, then the path along the
    tangent and in rotation with the object's own position along the normal: the recorded
    pose_des leaves the path by the intended normal offset, and the compiled pos_err/ee_err
    metrics measure the tangential tracking error instead of that 8.4 cm."""
    r = result
    eng = r.force_mode > 0
    assert eng.any() and not eng.all()
    assert np.abs(r.pose_des[~eng] - path[~eng]).max() < 1e-12                 # before: the path
    assert np.abs(r.pose_des[eng, 0] - r.pose[eng, 0]).max() < 1e-15           # then: x is the object's
    assert np.abs(r.pose_des[eng, 1:] - path[eng, 1:]).max() < 1e-12           # y and phi the path's
    assert 0.08 < path[-1, 0] - r.pose_des[-1, 0] < 0.09                       # the intended offset
    tangent = np.abs(path[:, 1] - r.pose[:, 1]).max()
    assert np.linalg.norm(path[:, :2] - r.pose[:, :2], axis=1).max() > 0.08     # the error to the path
    assert r.metrics["pos_err_max"] == pytest.approx(tangent, rel=1e-6) and tangent < TOL_TANGENT
    assert r.metrics["ee_err_max"] < 10 * TOL_TANGENT
    # the desired velocity along the normal is the object's own: no steady velocity error
    assert r.metrics["vel_err_steady_max"] < 1e-9


def test_force_control_engages_at_t_force_and_the_approach_is_bounded(result):
    r = result
    t, mode = r.t, r.force_mode
    p = r.attrs["law_params"]
    assert np.array_equal(mode, (t >= p["t_force"]).astype(float))  # latched from t_force on
    t_c = r.metrics["contact_start"]
    assert p["t_force"] + 1.0 < t_c < STEADY - 5.0
    # between engagement and contact: m_des s'' = Kf F_des - Dn s', so the speed towards the wall
    # tends to Kf F_des / Dn and stays below it once the path's faster approach has been braked
    v_lim = p["Kf"] * F_DES / p["Dn"]
    free = (t > p["t_force"] + 0.1) & (t < t_c)
    v_in = r.qd[free, -3]  # the wall is at +x (normal -x): speed towards it is +vx
    assert v_in.max() < 1.01 * v_lim and v_in[-1] > 0.99 * v_lim
    # the impact is set by the wall's damping at that speed: about D v, far below the path's 129 N
    assert r.metrics["contact_force_peak"] < 1.5 * D_WALL * v_lim
    # the integral only advances in contact
    assert np.all(r.f_integral[t < t_c] == 0.0)


def test_the_integral_removes_the_steady_error_of_an_unknown_push(three_arm):
    """A constant 20 N push into the wall the law does not know about: with Kfi = 0 the steady
    force is off by e_P; with the integral it is F_des and Kfi z = Kf e_P (docs/laws.md)."""
    system, kw = scenario_args(SCENARIO, system=three_arm, record_every=10)
    out = {}
    for kfi in (0.0, 20.0):
        args = dict(kw, params={**kw["params"], "Kfi": kfi})
        out[kfi] = run(system, wrench=(20.0, 0.0, 0.0), **args)
    p_only, pi = out[0.0], out[20.0]
    ss = p_only.t >= STEADY
    e_p = F_DES - p_only.f_normal[ss].mean()
    assert e_p < -5.0  # pushed into the wall: too much force, by m_des [M_aug^-1 w]_n / Kf
    assert np.abs(p_only.f_normal[ss] - p_only.f_normal[ss].mean()).max() < 1e-6  # it is steady
    assert np.abs(pi.f_normal[ss] - F_DES).max() < 1e-6
    kf, kfi = pi.attrs["law_params"]["Kf"], pi.attrs["law_params"]["Kfi"]
    assert kfi * pi.f_integral[-1] == pytest.approx(kf * e_p, rel=1e-3)


def test_batch_members_equal_single_runs_bit_for_bit(result):
    b = coopdyn.rollout(SCENARIO, params={"Kf": [0.5, 1.0], "F_des": [50.0, 30.0]}, record=1)
    assert b.metrics["success"].all() and list(b.metrics["F_des"]) == [50.0, 30.0]
    other = coopdyn.run_scenario(SCENARIO, params={"Kf": 1.0, "F_des": 30.0})
    for single, member in ((result, b.signals[0]), (other, b.signals[1])):
        assert set(single.signals) == set(member.signals)
        for k, v in single.signals.items():
            assert np.array_equal(v, member.signals[k], equal_nan=True), k
    assert np.abs(other.f_normal[other.t >= STEADY] - 30.0).max() < TOL_F
    s = coopdyn.rollout(SCENARIO, params={"Kf": [0.5, 1.0], "F_des": [50.0, 30.0]}, record=1, engine="scalar")
    for x, y in zip(b.signals, s.signals):
        for k, v in x.signals.items():
            assert np.array_equal(v, y.signals[k], equal_nan=True), k


def test_the_sweep_runs_and_shows_the_sampled_stability_bound(tmp_path):
    from coopdyn.sweep import load_sweep, read_series, read_sweep, run_sweep
    sw = LAWS / "hybrid_sweep.toml"
    assert load_sweep(sw)["n_members"] == 9
    out = run_sweep(sw, tmp_path / "out", progress=False)
    df = read_sweep(out).sort_values(["Kf", "Dn"]).reset_index(drop=True)
    assert len(df) == 9 and df["success"].all()
    bound = (df["Kf"] * D_WALL + df["Dn"]) * 1e-3 / 10.0  # (Kf D + Dn) T / m_des
    err = (df["contact_force_steady"] - F_DES).abs()
    inside = bound < 2.0
    assert inside.sum() == 6
    assert (err[inside] < TOL_F).all()
    assert (err[bound > 2.15] > 5.0).all() and (bound > 2.15).sum() == 2  # beyond it: chattering
    assert (df.loc[bound > 2.15, "saturation_time_max"] > 1.0).all()
    # the impact falls with the approach speed Kf F_des / Dn (inside the bound)
    for kf, g in df[inside].groupby("Kf"):
        assert np.all(np.diff(g.sort_values("Dn")["contact_force_peak"].values) < 0), kf
    s = read_series(out, 0)
    assert s["f_contact"].shape[1] == 2 and len(s["t"]) == 4001


def test_the_minimal_law_of_the_docs_runs_and_regulates_the_pose(three_arm):
    """examples/laws/object_pd.py (docs/laws.md, "A minimal law"): from a 1-2 cm / 0.02 rad offset
    the PD pulls the object back to its fixed desired pose."""
    q0, _ = three_arm.initial_state()
    ini = three_arm.consistent_state(q0[-3:] + np.array([0.01, -0.02, 0.02]))
    r = run(three_arm, str(LAWS / "object_pd.py"), duration=5.0, grasps="RRR", initial=ini,
            params={"Kp": 300.0}, path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()}, obstacle=None)
    assert r.success and r.attrs["law_params"] == {"Kp": 300.0, "Kd": 80.0}
    e = np.abs(r.pose_des - r.pose)
    assert np.all(e[-1] < 0.1 * e[0])
