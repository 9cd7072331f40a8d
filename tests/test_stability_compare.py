"""The linearised stability map against the simulated one (coopdyn.compare_stability):
on small grids of the gain study (flexible grasps, the 40 s contact task), a cell at the paper's
gains is stable both ways and its linearisation is that of coopdyn.linearize; cells whose
equilibrium the map calls unstable do not settle, and those it calls stable do; the simulated
final state is a fixed point of the map; equal Kp shares one equilibrium; a slowly growing mode
the 40 s run cannot see grows at the predicted rate when the run is held longer; the map with the
loop's anti-windup is the compiled loop in a saturating run."""
import numpy as np
import pytest

import coopdyn
from coopdyn import linear as LZ
from coopdyn import stability_compare as SC
from coopdyn.control import execute, plan_run

pytest.importorskip("casadi")  # the one-period map is generated on first use

KP = np.geomspace(30.0, 3000.0, 8)  # the gain-study grid (runtime/sweeps/gain_study_*.toml)
KD = np.geomspace(6.0, 600.0, 8)


@pytest.fixture(scope="module")
def system():
    return coopdyn.load_system("three_arm")


@pytest.fixture(scope="module")
def aoc(system):
    """AOC on flexible grasps, m_des = 10: Kp 805 and 1554 x Kd 6 and 600. At Kd = 6 the runs
    oscillate (not settled), at Kd = 600 they settle."""
    return SC.compare_stability("aoc", "flexible", grid={"Kp": KP[5:7], "Kd": KD[[0, 7]], "m_des": [10.0]},
                                system=system)


def test_paper_gains_are_stable_both_ways_and_linearised_as_linearize_does(system):
    """MIC, Kp = 3000, Kd = 600, m_des = 10: settled and stable; the spectral radius is that of
    coopdyn.linearize at the same held pose; the object rests in the wall, the wall's force
    K times the penetration being the run's steady contact force."""
    df = SC.compare_stability("mic", "flexible", grid={"Kp": [3000.0], "Kd": [600.0], "m_des": [10.0]}, system=system)
    r = df.iloc[0]
    assert r["sim_class"] == "settled" and r["lin_class"] == "stable" and r["agree"]
    assert 0.99 < r["rho"] < 1.0 and r["start"] == "own" and not r["saturated"]
    lin = coopdyn.linearize(df.attrs["scenario"], at=df.attrs["held_pose"], params={"Kp": 3000.0, "Kd": 600.0},
                            overrides=df.attrs["overrides"], system=system)
    assert r["rho"] == pytest.approx(lin.spectral_radius, abs=1e-9)
    eq = np.asarray(df.attrs["equilibria"][0])
    assert np.abs(eq - lin.x_star).max() < 1e-6
    b = coopdyn.rollout(df.attrs["scenario"], params={"Kp": 3000.0, "Kd": 600.0, "m_des": 10.0}, system=system)
    assert df.attrs["wall_stiffness"] * r["penetration"] == pytest.approx(b.metrics["contact_force_steady"][0], rel=1e-3)
    assert 0 < r["penetration"] < df.attrs["commanded_depth"]


def test_unstable_equilibria_do_not_settle_and_stable_ones_do(aoc):
    df = aoc.set_index(["Kp", "Kd"])
    for kp in KP[5:7]:
        low, high = df.loc[(kp, KD[0])], df.loc[(kp, KD[7])]
        assert low["sim_class"] == "not settled" and low["lin_class"] == "unstable"
        assert high["sim_class"] == "settled" and high["lin_class"] == "stable"
        # the unstable mode grows by far more than e over the 6 s the run holds the end pose
        assert low["rho"] > 1.0 and low["time_constant"] < 1.0
    assert aoc["agree"].all() and aoc.attrs["hold_window"] == pytest.approx(6.0)


def test_the_simulated_final_state_is_a_fixed_point(aoc):
    """Where the run settled (slowest mode decaying within a second), its final state with the
    tension integral solved from the map is a fixed point to 1e-9, Newton's method moves it by
    less than a micrometre, and the spectral radius there is the equilibrium's."""
    s = aoc[aoc["sim_class"] == "settled"]
    assert len(s) == 2 and (s["time_constant"] < 1.0).all()
    assert (s["residual_sim"] < 1e-9).all() and (s["moved"] < 1e-6).all() and (s["residual"] < 1e-9).all()
    assert np.allclose(s["rho"], s["rho_sim"], rtol=0, atol=1e-9)
    assert (s["start"] == "own").all()


def test_equal_kp_shares_one_equilibrium(aoc):
    """At rest the damping does not act: cells of equal Kp have the same fixed point, to 1e-7 of
    its largest entry (the oscillating runs take it from their settled neighbour), in the wall
    (penetration > 0)."""
    eq = np.asarray(aoc.attrs["equilibria"])
    for kp in KP[5:7]:
        rows = np.flatnonzero(np.isclose(aoc["Kp"], kp))
        assert np.abs(eq[rows[0]] - eq[rows[1]]).max() < 1e-7 * np.abs(eq[rows[0]]).max()
        assert set(aoc.loc[rows, "start"]) == {"own", "same Kp"}
    assert (aoc["penetration"] > 0).all()
    # the wall is stiffer than the grasp springs: more Kp, deeper
    assert aoc.loc[aoc["Kp"] == KP[6], "penetration"].iloc[0] > aoc.loc[aoc["Kp"] == KP[5], "penetration"].iloc[0]


def test_a_slow_unstable_mode_grows_at_the_predicted_rate_when_held_longer(system):
    """AOC, Kp = 216, Kd = 6: the 40 s run settles but the map says unstable with an e-folding
    time of about 13 s, which the 6 s hold cannot show ("slow"). Held 60 s longer the run no longer
    settles, and the distance from the equilibrium grows with that time constant (10 %)."""
    df = SC.compare_stability("aoc", "flexible", grid={"Kp": [KP[3]], "Kd": [KD[0]], "m_des": [10.0]}, system=system)
    r = df.iloc[0]
    assert r["sim_class"] == "settled" and r["lin_class"] == "unstable" and not r["agree"]
    assert 6.0 / np.log(SC.SLOW_FACTOR) < r["time_constant"] < 60.0
    assert SC.reasons(df).iloc[0] == "slow"
    rc = SC.recheck(df, extra=60.0, system=system)
    c = rc.iloc[0]
    assert c["sim_class_long"] == "not settled" and c["d2"] > 10 * c["d1"]
    assert c["measured_time_constant"] == pytest.approx(r["time_constant"], rel=0.1)


def test_the_map_with_the_loops_anti_windup_is_the_compiled_loop_while_saturating(system):
    """A high gain saturates the joints from the start (closed tension loop, flexible grasps): 100
    periods of the map holding the tension integral while a torque is at its limit (anti_windup = 1,
    as coopdyn.linearize uses it) land on the compiled loop's final state; advancing it (0) does not."""
    pose = system.initial_state()[0][-3:]
    s, kw, _ = LZ._held("mic_flexible", pose, system, {"obstacle": {"enabled": False}}, 0.1)
    ini = system.consistent_state(pose + np.array([0.02, 0.0, 0.0]))
    plan = plan_run(s, initial=ini, params={"Kp": 3e4, "Kd": 600.0}, **{k: v for k, v in kw.items() if k != "params"})
    r = execute(plan, metrics=False)
    assert r.saturated.any(axis=1).all() and plan.measure == 1
    period, a = LZ._Period(plan.system, plan), LZ._inputs(plan)
    y = r.signals["y_final"]
    err = {}
    for hold in (True, False):
        ah = dict(a, anti_windup=float(hold))
        x = np.r_[plan.y0, np.zeros(period.nx + period.nj)]
        for _ in range(plan.n_steps):
            x, _ = period(x, **ah)
        err[hold] = np.abs(x[:y.size] - y).max()
        if hold:  # the torques the loop commands at its last sample
            assert np.abs(period(x, **ah)[0][-period.nj:] - r.tau[-1]).max() < 1e-9
    assert err[True] < 1e-10 and err[False] > 1e-3


def test_comparison_figure_and_refusals(aoc, tmp_path):
    SC.comparison_figure({"AOC": aoc}, path=tmp_path / "cmp.png")
    assert (tmp_path / "cmp.png").stat().st_size > 10_000
    with pytest.raises(coopdyn.StateError, match="law must be one of mic, aoc, oic"):
        SC.compare_stability("pd")
    with pytest.raises(coopdyn.StateError, match=r"no members at m_des = \[42.0\]"):
        SC.compare_stability("mic", m_des=(42.0,))
    assert coopdyn.compare_stability is SC.compare_stability
