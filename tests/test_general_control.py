"""MIC, AOC and OIC on general arms: redundant arms in the dynamically consistent task
space with a null-space posture impedance, three-dimensional end-effector impedance on welds.
Checked by closed-loop physics: the designated object impedance, no null-space motion when the
posture is held, gravity carried, tracking and constraint residual on the bundled scenarios."""
import numpy as np
import pytest

import coopdyn
import reference_controllers as rc
from coopdyn.control import run


CASES = [("three_arm_3r", "RRR"), ("two_arm_weld", "RR"), ("four_arm", "RRRR")]


@pytest.mark.parametrize("name,mode", CASES)
@pytest.mark.parametrize("law", ["mic", "aoc", "oic"])
def test_pose_error_decays_like_the_designated_impedance(bundled, name, mode, law):
    """No contact, no saturation: an initial pose error (object displaced from a desired pose at
    rest) follows m_des e'' + Kd e' + Kp e = 0, redundant arms and welds included, with gravity,
    joint damping and rotor inertia in the plant (and in the laws' model)."""
    base = bundled(name)
    extra = {"gravity_y": -9.81}
    for i, a in enumerate(base.spec.arms):
        extra |= {f"arm{i + 1}.b{j + 1}": 0.2 for j in range(a.n_links)}
        extra |= {f"arm{i + 1}.Ir{j + 1}": 0.02 for j in range(a.n_links)}
    system = base.with_params(extra)
    m, kd, kp = 10.0, 60.0, 300.0
    q0, _ = system.initial_state()
    e_init = np.array([0.01, -0.008, 0.02])
    q, qd = system.consistent_state(q0[-3:] + e_init, (0, 0, 0))
    r = run(system, law, duration=2.0, grasps=mode, initial=(q, qd), gains={"m_des": m, "Kd": kd, "Kp": kp},
            internal={"t_des": np.zeros(system.nw - 3)}, path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()})
    e = r.pose_des - r.pose
    e0 = e[0]
    ana = np.stack([rc.impedance_response(r.t, m, kd, kp, e0[j]) for j in range(3)], axis=1)
    dev = np.abs(e - ana).max(axis=0) / np.abs(e0)
    assert np.all(dev < 0.01), dev                  # within 1 % of the initial error (ZOH delay)
    assert not r.saturated.any()
    assert r.metrics["constraint_residual_max"] < 1e-9


@pytest.mark.parametrize("law", ["mic", "aoc", "oic"])
def test_redundant_arms_do_not_move_when_pose_and_posture_are_held(bundled, law):
    """Object at its desired pose, posture = the current joints, gravity on: the laws cancel
    gravity and bias exactly and the null-space impedance has nothing to do, so nothing moves."""
    system = bundled("three_arm_3r").with_params({"gravity_y": -9.81})
    q0, qd0 = system.initial_state()
    r = run(system, law, duration=3.0, grasps="RRR", path={"L": 0.0, "A": 0.0},
            internal={"t_des": [0.0, 0.0, 0.0]})
    assert np.abs(r.q - q0).max() < 1e-9
    assert np.abs(r.qd).max() < 1e-9
    assert np.abs(r.tau).max() > 10.0     # the arms really carry their own weight


def test_another_redundant_configuration_is_held_as_the_posture(bundled):
    """The posture is the run's initial joints: started in another redundant configuration of the
    same object pose (joint 1 of arm 1 turned by 0.05 rad), the arms hold it and the object stays
    put; null-space gains on a system without redundant arms are refused."""
    system = bundled("three_arm_3r")
    q0, _ = system.initial_state()
    q, qd = system.consistent_state(q0[-3:], joints=[[q0[0] + 0.05], None, None])
    assert q[0] - q0[0] == pytest.approx(0.05) and np.abs(q[1:3] - q0[1:3]).max() > 1e-3
    r = run(system, "mic", duration=3.0, grasps="RRR", initial=(q, qd), path={"L": 0.0, "A": 0.0},
            internal={"t_des": [0.0, 0.0, 0.0]}, gains={"Kp_null": 40.0, "Kd_null": 15.0})
    assert r.attrs["law_params"]["Kp_null"] == 40.0
    assert np.abs(r.q - q).max() < 1e-9
    with pytest.raises(coopdyn.StateError, match="null-space gains of redundant arms"):
        run(bundled("three_arm"), "mic", duration=1.0, gains={"Kp_null": 1.0})


@pytest.mark.slow
@pytest.mark.parametrize("name", ["mic_3r_contact", "mic_weld_carry", "mic_four_arm_contact"])
def test_bundled_general_scenarios_track_and_hold_their_grasps(name):
    r = coopdyn.run_scenario(name)
    m = r.metrics
    assert r.success and m["stable"] == 1.0
    assert m["constraint_residual_max"] < 1e-9
    if name == "mic_weld_carry":
        assert m["pos_err_max"] < 1e-3 and m["internal_err_max"] < 0.1
        assert "grasp_wrenches" in r.signals and r.signals["grasp_wrenches"].shape[1:] == (2, 3)
        # the tray's weight (2 kg) is carried: the vertical grasp forces sum to m_o g at rest
        assert r.f_grasp[0, :, 1].sum() == pytest.approx(2.0 * 9.81, rel=1e-6)
    else:
        assert m["contact_force_peak"] > 50.0 and 24.5 < m["contact_start"] < 25.5


@pytest.mark.slow
@pytest.mark.parametrize("name,params", [
    ("mic_3r_contact", {"Kp": [300.0, 3000.0, 1000.0], "Kd_null": [5.0, 20.0, 40.0]}),
    ("mic_weld_carry", {"Kp": [300.0, 3000.0], "arm1.b2": [0.1, 1.0], "arm2.k_rot": [100.0, 300.0]})])
def test_simd_batch_members_equal_single_runs_on_general_arms(name, params):
    b = coopdyn.rollout(name, params=params, record=10, overrides={"duration": 6.0})
    for i in range(len(next(iter(params.values())))):
        kw = {k: v[i] for k, v in params.items()}
        system = coopdyn.load_system(coopdyn.load_scenario(name)["system"])
        plant = {k: v for k, v in kw.items() if "." in k}
        r = coopdyn.run_scenario(name, system=system.with_params(plant) if plant else system,
                                 gains={k: v for k, v in kw.items() if "." not in k}, duration=6.0, record_every=10)
        for k, v in r.signals.items():
            assert np.array_equal(b.signals[i].signals[k], v, equal_nan=True), (i, k)
        for k, v in r.metrics.items():
            assert np.array_equal(b.metrics.iloc[i][k], v, equal_nan=True), (i, k)


def test_general_systems_through_batch_sweep_stepper_and_dataframe(tmp_path, bundled):
    """Review findings on the seams of general arms with the other layers, each checked."""
    from coopdyn.sweep import load_sweep, run_sweep
    # weld moment set points by name in a batch (3 internal forces: 1 tension, 2 weld moments)
    b = coopdyn.rollout("mic_weld_carry", params={"t_des2": [0.0, 1.0]}, overrides={"duration": 0.2})
    assert b.metrics["success"].all() and list(b.metrics["t_des2"]) == [0.0, 1.0]
    # a sweep with [series] and the default signals on a system without welds
    f = tmp_path / "s.toml"
    f.write_text('name = "s"\nscenario = "mic_flexible_contact"\nset = {duration = 0.1}\n'
                 '[list]\nKp = [300.0, 3000.0]\n[series]\nevery = 50\n')
    assert "grasp_wrenches" not in load_sweep(f)["series"]["signals"]
    run_sweep(f, tmp_path / "out", confirm=True, progress=False, threads=1)
    f.write_text(f.read_text().replace("every = 50", 'every = 50\nsignals = ["grasp_wrenches"]'))
    with pytest.raises(coopdyn.SpecError, match="grasp_wrenches' is recorded only for systems with weld"):
        load_sweep(f)
    # a stepper cannot be given a flexible weld without rotational stiffness, and names recovered joints
    sim = coopdyn.Stepper(bundled("two_arm_weld"), grasps="FF")
    with pytest.raises(coopdyn.StateError, match="rotational stiffness"):
        sim.set_params({"arm1.k_rot": 0.0})
    sim = coopdyn.Stepper(bundled("three_arm_3r"), grasps="RRR", wrench=(3000.0, 0.0, 0.0))
    for _ in range(2000):
        if sim.step(np.zeros(9)):
            break
    assert "(arm 2, recovered joints theta_22, theta_23)" in sim.status[0]
    # data frames name the weld moments after the tensions
    df = coopdyn.run_scenario("mic_weld_carry", duration=0.05).to_dataframe()
    assert {"internal[1-2]", "internal[m1]", "internal[m2]", "grasp_wrenches[arm2].m"} <= set(df.columns)
