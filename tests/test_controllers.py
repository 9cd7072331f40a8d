"""The generated controllers: against the independent NumPy prototype (tests/reference_controllers.py),
and the closed loops they make, run in compiled code (coopdyn.control.run)."""
import numpy as np
import pytest

import coopdyn
import reference_controllers as rc
from support import random_state, ref_params
from coopdyn.control import law_inputs, path_params, run

PATH = dict(L=0.3, A=0.15, t0=1.0, T=20.0)


@pytest.mark.parametrize("law", ["mic", "aoc", "oic"])
@pytest.mark.parametrize("mode", ["RRR", "RFF"])
def test_generated_law_equals_numpy_prototype(three_arm, law, mode):
    rng = np.random.default_rng(sum(map(ord, law + mode)))
    s = three_arm.with_params({"gravity_y": -2.0})  # exercise the gravity terms too
    P = ref_params(s)
    ks = s.kernels(mode)
    q0, _ = s.initial_state()
    for internal in ({"mode": "open", "t_des": [3.0, -2.0, 1.0]},
                     {"mode": "closed", "Kt": 0.5, "Kti": 2.0, "t_des": [3.0, -2.0, 1.0]}):
        lw = coopdyn.load_law(law, s)
        lp, sched, measure, _ = law_inputs(s, lw, {"m_des": 10.0, "Kp": 3000.0, "Kd": 600.0}, internal)
        pp = path_params(s, q0, PATH)
        for _ in range(3):
            q, qd = random_state(s, mode, rng)
            t = rng.uniform(0, 22)
            F_c, f_meas, t_int = rng.normal(0, 20, 3), rng.normal(0, 10, 6), rng.normal(0, 1, 3)
            if not measure:
                f_meas = np.zeros(6)  # what the loop hands a law that does not measure
            des = tuple(ks["path"]([t], pp))
            tau, t_next, ee_des, t_des, sig, task_des = lw.kernel([t], [1e-3], q, qd, F_c, f_meas, [measure], t_int,
                                                                  s.params, lp, np.concatenate(des), sched, q0[:s.nj])
            gains = rc.make_gains(10.0, 600.0, 3000.0, P=P)
            tuning = None
            if internal["mode"] == "closed":  # both add this sample's e*Tc to the integral, then use it
                tuning = rc.ForceTuning("PI", K_P=0.5, K_I=2.0)
                tuning.integral = t_int.copy()
            ref_tau = rc.LAWS[law](P, q, qd, F_c, des, gains, internal["t_des"], f_meas=f_meas.reshape(3, 2),
                                   tuning=tuning, dt=1e-3, w_known=np.zeros(3))
            assert np.abs(tau - ref_tau).max() < 1e-9 * max(1.0, np.abs(ref_tau).max()), (law, mode)
            # the integral of the tension error advances by e * Tc while measuring; the measured
            # tensions are a signal (NaN with the open loop)
            G, _, Eb, _ = s.grasp_map(q[-1])
            assert np.allclose(t_des, internal["t_des"]) and np.allclose(ee_des, rc_grasp_points(s, des[0]))
            assert np.array_equal(task_des, np.concatenate(des))  # the built-ins publish no targets of their own
            if measure:
                assert np.allclose(t_next, t_int + (t_des - Eb @ f_meas) * 1e-3, atol=1e-12)
                assert np.allclose(sig, Eb @ f_meas, atol=1e-12)
            else:
                assert np.array_equal(t_next, t_int) and np.isnan(sig).all()


def rc_grasp_points(s, pose):
    """The grasp points (n, 2) of the object at `pose`, from the system's parameters."""
    P = s.param_dict()
    c, si = np.cos(pose[2]), np.sin(pose[2])
    return np.concatenate([[pose[0] + c * P[f"arm{i + 1}.grasp_x"] - si * P[f"arm{i + 1}.grasp_y"],
                            pose[1] + si * P[f"arm{i + 1}.grasp_x"] + c * P[f"arm{i + 1}.grasp_y"]]
                           for i in range(s.n_arms)])


@pytest.mark.parametrize("law", ["mic", "aoc", "oic"])
def test_pose_error_decays_like_the_designated_impedance(three_arm, law):
    """Rigid plant, no contact, no saturation: an initial pose error (the object displaced from a
    desired pose at rest) follows m_des e'' + Kd e' + Kp e = 0 (decay and overshoot)."""
    m, kd, kp = 10.0, 60.0, 300.0
    q0, _ = three_arm.initial_state()
    start = q0[-3:] + np.array([0.02, -0.015, 0.04])
    q, qd = three_arm.consistent_state(start, (0, 0, 0))
    r = run(three_arm, law, duration=2.0, initial=(q, qd), gains={"m_des": m, "Kd": kd, "Kp": kp},
            path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()})
    e = r.pose_des - r.pose
    e0 = e[0]
    ana = np.stack([rc.impedance_response(r.t, m, kd, kp, e0[j]) for j in range(3)], axis=1)
    dev = np.abs(e - ana).max(axis=0) / np.abs(e0)
    assert np.all(dev < 0.01), dev                       # within 1 % of the initial error (ZOH delay)
    over = (-e[:, 0] / e0[0]).max()                      # the error crosses zero and overshoots
    zeta = kd / (2 * np.sqrt(kp * m))
    assert over == pytest.approx(np.exp(-np.pi * zeta / np.sqrt(1 - zeta ** 2)), abs=0.005)
    assert np.abs(r.tau).max() < 100.0 and not r.saturated.any()


def test_closed_loop_tension_reaches_set_point_on_flexible_plant(three_arm):
    t_des = [4.0, 3.0, 5.0]
    common = dict(duration=3.0, grasps="FFF", gains={"m_des": 10.0, "Kd": 60.0, "Kp": 300.0},
                  path={"L": 0.0, "A": 0.0})
    op = run(three_arm, "mic", internal={"mode": "open", "t_des": t_des}, **common)
    cl = run(three_arm, "mic", internal={"mode": "closed", "Kt": 10.0, "Kti": 100.0, "t_des": t_des}, **common)
    err_open = np.abs(op.internal[-1] - t_des).max()
    err_closed = np.abs(cl.internal[-1] - t_des).max()
    assert err_open > 1.0          # the grasps' compliance eats most of an open-loop set point
    assert err_closed < 0.05 * err_open and err_closed < 0.05


def test_saturation_is_applied_and_recorded(three_arm):
    q0, _ = three_arm.initial_state()
    r = run(three_arm, "mic", duration=1.0, gains={"m_des": 10.0, "Kp": 3000.0, "Kd": 600.0},
            path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()},
            initial=three_arm.consistent_state(q0[-3:] + [0.1, 0.0, 0.1]))
    lim = three_arm.torque_limits
    assert np.all(np.abs(r.tau) <= lim + 1e-12)
    assert r.saturated.any() and np.abs(r.tau_cmd).max() > lim.max()
    assert np.array_equal(r.saturated.astype(bool), np.abs(r.tau_cmd) > lim)
    assert max(r.attrs["saturation_time"]) > 0


def test_rigid_contact_force_approaches_kp_times_commanded_penetration(three_arm):
    """Steady contact with a stiff wall: the impedance makes F = Kp (commanded penetration - actual
    penetration); the wall's own compliance takes F / K_wall of it. Lower Kp, lower force."""
    q0, _ = three_arm.initial_state()
    x0, y0, phi0 = q0[-3:]
    c = np.array([0.35, 0.0])  # object-frame contact point, ahead of grasp 2
    cw = x0 + np.cos(phi0) * c[0]
    wall = {"normal": [-1.0, 0.0], "point": [cw + 0.10, 0.0], "contact_point": c.tolist(),
            "stiffness": 1e5, "damping": 5e3}
    forces = {}
    for kp, law in ((3000.0, "oic"), (3000.0, "mic"), (300.0, "mic")):
        r = run(three_arm, law, duration=8.0, gains={"m_des": 10.0, "Kp": kp, "Kd": 2 * np.sqrt(kp * 10.0) * 3},
                path={"L": 0.13, "A": 0.0, "t0": 0.0, "T": 4.0}, obstacle=wall)
        F = -r.f_contact[-1, 0]
        commanded = 0.13 - 0.10                       # desired contact point 3 cm behind the wall
        assert not r.saturated[len(r) // 2:].any()    # (8 cm would saturate the arms at Kp = 3000)
        pen = r.penetration[-1]
        assert F > 0 and pen > 0
        # the object's translational impedance in steady state: Kp (x_des - x) = F, exactly for
        # OIC (exact on the rigid plant); MIC's end-effector impedances disagree with the object's
        # at second order in the orientation error the contact moment causes (a few percent)
        rel = 1e-3 if law == "oic" else 0.05
        assert F == pytest.approx(kp * (r.pose_des[-1, 0] - r.pose[-1, 0]), rel=rel)
        # and, up to the small rotation the contact moment causes, Kp times the commanded depth
        assert F == pytest.approx(kp * (commanded - pen), rel=0.05)
        assert F == pytest.approx(1e5 * pen, rel=0.01)
        forces[kp, law] = F
    assert forces[300.0, "mic"] < forces[3000.0, "mic"] / 5


def test_rigid_closed_tension_loop_converges_inside_its_bound_and_is_refused_outside(three_arm):
    """With rigid grasps the commanded tension is transmitted at once, so the sampled loop is
    e_k = -Kt e_(k-1) - Kti T sum(e): stable inside the bound run() enforces, refused outside it."""
    t_des = [-10.0, 5.0, -3.0]
    common = dict(duration=1.0, grasps="RRR", path={"L": 0.0, "A": 0.0})
    for kt, kti in ((0.5, 20.0), (0.0, 1500.0)):  # the second is close to the bound Kti*T < 2(1 - Kt)
        r = run(three_arm, "mic", internal={"mode": "closed", "Kt": kt, "Kti": kti, "t_des": t_des}, **common)
        err = np.abs(r.internal - r.internal_des)
        assert err[-100:].max() < 1e-3, (kt, kti, err[-100:].max())
        assert np.all(np.isfinite(r.tau))
    for kt, kti in ((1.0, 0.0), (0.5, 1000.0), (0.0, 2100.0)):
        with pytest.raises(coopdyn.StateError, match="unstable with rigid grasps"):
            run(three_arm, "mic", internal={"mode": "closed", "Kt": kt, "Kti": kti, "t_des": t_des}, **common)


def test_wall_pushes_and_never_pulls(three_arm):
    wall = three_arm.kernels("RRR")["wall"]
    wp = np.array([-1.0, 0.0, 1.0, 0.0, 0.35, 0.0, 1e5, 5e3])  # normal -x, wall at x = 1, point (0.35, 0)
    pose = np.array([0.66, 0.0, 0.0])                            # contact point 1 cm behind the wall
    F, wr, pc, depth = wall(pose, np.zeros(3), wp)
    assert depth[0] == pytest.approx(0.01) and F[0] == pytest.approx(-1e3) and F[1] == 0
    assert wr[2] == pytest.approx(0.0, abs=1e-12) and pc[0] == pytest.approx(1.01)
    F, *_ = wall(pose, np.array([-1.0, 0.0, 0.0]), wp)          # leaving fast: damping would pull
    assert np.all(F == 0)
    F, _, _, depth = wall(pose - [0.02, 0, 0], np.array([1.0, 0.0, 0.0]), wp)  # not touching
    assert depth[0] < 0 and np.all(F == 0)


def test_controller_measures_grasp_forces_under_the_applied_torques(three_arm):
    """The closed tension loop's measurement at sample k: the plant's grasp forces at state k
    under the torques applied (saturated) over the previous period, through E_bar."""
    q0, _ = three_arm.initial_state()
    from coopdyn.control import wall_params
    r = run(three_arm, "mic", duration=0.3, grasps="RRR", path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()},
            initial=three_arm.consistent_state(q0[-3:] + [0.1, 0.0, 0.1]),
            internal={"mode": "closed", "Kt": 0.5, "Kti": 20.0, "t_des": [1.0, -1.0, 0.5]})
    assert r.saturated[:50].any()  # the check matters only while the command is clipped
    ks = three_arm.kernels("RRR")
    wp = wall_params(None)
    for k in (1, 5, 20, 100, 250):
        y = three_arm.to_minimal(r.q[k], r.qd[k], "RRR")
        f = ks["fmeas"](y, r.tau[k - 1], np.zeros(3), three_arm.params, wp)[0]
        t = three_arm.grasp_map(r.q[k, -1])[2] @ f
        assert np.allclose(r.internal_meas[k], t, rtol=1e-9, atol=1e-9), k
