"""Physics of the compiled simulation: energy conservation, power balance, constraint residual,
flexible -> rigid convergence, failure handling, slow path = fast path, result files."""
import numpy as np
import pytest

import coopdyn
import reference_model as ref
from support import ref_params


def _moving_start(system, twist=(0.05, -0.04, 0.3)):
    q0, _ = system.initial_state()
    return system.consistent_state(q0[-3:], twist)


@pytest.mark.parametrize("mode", ["RRR", "RFR", "FFF"])
def test_energy_conserved_without_torques_or_damping(three_arm, mode):
    s = three_arm.with_params({f"arm{i}.d": 0.0 for i in (1, 2, 3)})
    q, qd = _moving_start(s, (0.004, -0.003, 0.03))  # free drift: slow enough to stay clear of singularities
    if "F" in mode:
        qd[:6] += 0.05  # and the flexible arms swing relative to their grasp points
        qd = np.where(np.repeat(np.array(list(mode)) == "F", 2).tolist() + [False] * 3, qd, _moving_start(
            s, (0.004, -0.003, 0.03))[1])
    r = coopdyn.simulate(s, 10.0, 1e-3, grasps=mode, initial=(q, qd), kp=0.0, kd=0.0)
    assert r.success and len(r) == 10001
    assert np.abs(r.tau).max() == 0.0
    E0 = r.energy[0]
    assert E0 > 1e-4  # a real motion, not a trivial rest state
    assert np.abs(r.energy - E0).max() / E0 < 1e-6
    assert np.ptp(r.q[:, -1]) > 0.1  # the object actually rotated
    assert np.ptp(r.q[:, :6], axis=0).min() > 1e-3  # and every joint moved


@pytest.mark.parametrize("mode", ["R", "F", "RF"])
def test_power_of_torques_equals_rate_of_energy(any_system, mode):
    system = any_system
    """With the PD torques and grasp dampers active, E(t) - E(0) = integral of the power."""
    n = system.n_arms
    mode = (mode * n)[:n] if len(mode) == 1 else ("R" + "F" * (n - 1))
    q, qd = _moving_start(system)
    dt = 1e-3
    r = coopdyn.simulate(system, 3.0, dt, grasps=mode, initial=(q, qd), kp=300.0, kd=30.0,
                         tau_bias=np.linspace(-10, 10, 2 * n))
    # torques are held over each step: the power at the end of step k uses tau_k, not tau_k+1
    jq = r.qd[:, :2 * n]
    p_end = r.power[1:] - np.sum(r.tau[1:] * jq[1:], axis=1) + np.sum(r.tau[:-1] * jq[1:], axis=1)
    work = np.concatenate([[0.0], np.cumsum(0.5 * dt * (r.power[:-1] + p_end))])
    dE = r.energy - r.energy[0]
    scale = np.abs(dE).max()
    assert scale > 0.02
    # the trapezoid rule's own error is O(dt^2) per unit time; the pointwise check below is the tight one
    assert np.abs(dE - work).max() < 1e-3 * scale
    # pointwise: dE/dt by central differences of the smooth energy between held torques is not
    # available at jumps, so compare the rate inside one step with the kernel's power directly
    y = system.to_minimal(r.q[100], r.qd[100], mode)
    ks = system.kernels(mode)
    tau = r.tau[100]
    h = 1e-6
    yp = ks["step"](y, tau, np.zeros(3), system.params, [h])[0]
    ym = ks["step"](y, tau, np.zeros(3), system.params, [-h])[0]
    qref = r.q[100, :2 * n]
    Ep = ks["outputs"](yp, qref, tau, np.zeros(3), system.params)[6][0]
    Em = ks["outputs"](ym, qref, tau, np.zeros(3), system.params)[6][0]
    assert abs((Ep - Em) / (2 * h) - r.power[100]) < 1e-6 * max(1.0, abs(r.power[100]))


def test_constraint_residual_over_40_s(three_arm):
    """Rigid grasps hold over a 40 s run, judged by the independent model's constraint functions
    on the recorded coordinates (position and velocity), not by the kernel's own residual."""
    q, qd = _moving_start(three_arm)
    r = coopdyn.simulate(three_arm, 40.0, 1e-3, initial=(q, qd), kp=50.0, kd=5.0, record_every=10)
    assert r.success and len(r) == 4001
    P = ref_params(three_arm)
    pos = np.abs(ref.gap(P, r.q)).max()
    vel = max(np.abs(ref.gap_jacobian(P, qq) @ vv).max() for qq, vv in zip(r.q[::40], r.qd[::40]))
    assert pos < 1e-9 and vel < 1e-9
    assert r.constraint_residual.max() < 1e-9
    assert np.abs(r.qd[:, -3:]).max() > 0.01  # it moved
    assert np.ptp(r.q[:, :6], axis=0).max() > 0.02  # and the arms turned through real angles (> 1 deg)


def test_flexible_solution_approaches_rigid_as_stiffness_grows(three_arm):
    q, qd = _moving_start(three_arm)
    rigid = coopdyn.simulate(three_arm, 1.0, 1e-4, grasps="RRR", initial=(q, qd), kp=200.0, kd=20.0)
    errs = []
    for k in (1e3, 1e4, 1e5):
        s = three_arm.with_params({f"arm{i}.{p}": v for i in (1, 2, 3)
                                   for p, v in (("k", k), ("d", 2 * np.sqrt(k)))})
        flex = coopdyn.simulate(s, 1.0, 1e-4, grasps="FFF", initial=(q, qd), kp=200.0, kd=20.0)
        errs.append(np.abs(flex.q[:, -3:] - rigid.q[:, -3:]).max())
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.1 * errs[0]


def test_second_system_passes_the_same_checks(two_arm):
    s = two_arm.with_params({"arm1.d": 0.0, "arm2.d": 0.0})
    q0, _ = s.initial_state()
    q, qd = s.consistent_state(q0[-3:], (0.05, 0.02, 0.2))
    for mode in ("RR", "RF", "FF"):
        r = coopdyn.simulate(s, 5.0, 1e-3, grasps=mode, initial=(q, qd), kp=0.0, kd=0.0)
        assert r.success
        assert np.abs(r.energy - r.energy[0]).max() / r.energy[0] < 1e-6
        if "R" in mode:
            assert r.constraint_residual.max() < 1e-9
        assert r.internal.shape == (len(r), 1)


def test_python_callback_equals_compiled_loop(three_arm):
    q, qd = _moving_start(three_arm)
    kp, kd = 300.0, 30.0
    qh = q[:6].copy()
    lim = three_arm.torque_limits

    def pd(t, qq, qqd):
        e = np.remainder(qh - qq[:6] + np.pi, 2 * np.pi) - np.pi
        return np.clip(kp * e - kd * qqd[:6], -lim, lim)

    a = coopdyn.simulate(three_arm, 0.5, 1e-3, grasps="RFR", initial=(q, qd), kp=kp, kd=kd)
    b = coopdyn.simulate(three_arm, 0.5, 1e-3, grasps="RFR", initial=(q, qd), torques=pd)
    assert len(a) == len(b)
    assert np.abs(a.q - b.q).max() < 1e-12
    assert np.abs(a.f_grasp - b.f_grasp).max() < 1e-9


def test_joint_pd_holds_a_disturbed_system(three_arm):
    """A constant wrench on the object: the PD settles to a static equilibrium where the grasp
    forces balance the wrench (G f + w = 0)."""
    r = coopdyn.simulate(three_arm, 5.0, 1e-3, wrench=(10.0, -5.0, 1.0), kp=400.0, kd=60.0)
    assert np.abs(r.qd[-1]).max() < 1e-4
    G = three_arm.grasp_map(r.q[-1, -1])[0]
    assert np.allclose(G @ r.f_grasp[-1].ravel() + [10.0, -5.0, 1.0], 0, atol=1e-3)


def test_singularity_stops_with_time_arm_and_partial_result(three_arm, tmp_path):
    """A constant pull on the free-floating chain stretches arm 3 out straight within a second."""
    with pytest.raises(coopdyn.SimulationError) as ei:
        coopdyn.simulate(three_arm, 20.0, 1e-3, kp=0.0, kd=0.0, wrench=(-30.0, -30.0, 0.0))
    res = ei.value.result
    msg = str(ei.value)
    assert "(arm 3, recovered joints theta_31, theta_32)" in msg and "t = 0.5" in msg and "singularity" in msg
    assert not res.success and 0 < len(res) < 20001
    assert res.attrs["stopped_at"] == pytest.approx(res.t[-1] + 1e-3, abs=1.1e-3)
    # the kept samples are valid up to the stop
    assert np.all(np.isfinite(res.q)) and res.constraint_residual.max() < 1e-9
    path = res.save(tmp_path / "partial.npz")
    back = coopdyn.SimulationResult.load(path)
    assert not back.success and back.message == res.message and len(back) == len(res)
    r2 = coopdyn.simulate(three_arm, 20.0, 1e-3, kp=0.0, kd=0.0, wrench=(-30.0, -30.0, 0.0),
                          raise_on_failure=False)
    assert not r2.success and len(r2) == len(res)


@pytest.mark.parametrize("suffix", [".npz", ".mat"])
def test_result_round_trip(three_arm, tmp_path, suffix):
    r = coopdyn.simulate(three_arm, 0.2, 1e-3, grasps="RFR", wrench=(1.0, 0.0, 0.0))
    p = r.save(tmp_path / f"run{suffix}")
    b = coopdyn.SimulationResult.load(p)
    for name in coopdyn.SIGNALS:
        assert np.array_equal(getattr(b, name), getattr(r, name)), name
    assert b.attrs["inputs_hash"] == three_arm.inputs_hash
    assert b.attrs["params"]["arm1.l1"] == 1.0 and b.attrs["grasps"] == "RFR"


def test_bad_simulation_arguments(three_arm):
    with pytest.raises(coopdyn.StateError, match="'duration'"):
        coopdyn.simulate(three_arm, -1.0)
    with pytest.raises(coopdyn.StateError, match="'dt'"):
        coopdyn.simulate(three_arm, 1.0, 0.0)
    with pytest.raises(coopdyn.StateError, match="'kp'"):
        coopdyn.simulate(three_arm, 1.0, kp=[1.0, 2.0])
    q, qd = three_arm.initial_state()
    with pytest.raises(coopdyn.StateError, match="rigid grasp constraints"):
        coopdyn.simulate(three_arm, 1.0, initial=(q + 0.01, qd))


def test_recorded_angles_keep_the_files_range_and_stay_continuous(three_arm):
    """Arm 3's shoulder starts at 254.8 deg, outside atan2's (-180, 180]: the recovered angle must
    stay near it (not jump to -105.2 deg) and move continuously."""
    q, qd = _moving_start(three_arm)
    r = coopdyn.simulate(three_arm, 2.0, 1e-3, initial=(q, qd), kp=0.0, kd=0.0)
    assert r.q[0, 4] == pytest.approx(np.radians(254.8), abs=0.01)
    assert np.abs(np.diff(r.q[:, :6], axis=0)).max() < 0.01


def test_joint_pd_torques_are_clipped_at_the_limits(three_arm):
    r = coopdyn.simulate(three_arm, 0.5, 1e-3, kp=5e4, kd=0.0, wrench=(30.0, 0.0, 0.0),
                         q_hold=three_arm.initial_state()[0][:6] + 0.05)
    lim = three_arm.torque_limits
    assert np.abs(r.tau).max() == pytest.approx(lim.max())  # the command exceeded it
    assert np.all(np.abs(r.tau) <= lim + 1e-12)
