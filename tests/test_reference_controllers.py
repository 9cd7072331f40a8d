"""Checks of the NumPy controller prototype (tests/reference_controllers.py) against the
independent plant model (tests/reference_model.py) and against the closed-form predictions of
docs/controllers.md.  Total runtime ~40 s (the closed-loop simulations are marked slow)."""
import numpy as np
import pytest

import reference_controllers as rc
import reference_model as rm

LAWS = ("mic", "aoc", "oic")
FLEX = ("flexible",) * 3


@pytest.fixture(scope="module")
def P():
    return rm.three_arm_params()


@pytest.fixture(scope="module")
def pose0(P):
    return rm.paper_initial_configuration(P)[6:]


@pytest.fixture(scope="module", params=["paper", "gravity"])
def Pg(request):
    """The paper system, and a variant with in-plane gravity and off-axis centres of mass so that
    b_o and the gravity part of C_i are exercised."""
    P = rm.three_arm_params()
    if request.param == "paper":
        return P
    return rm.make_params(bases=P['bases'], l=P['l'], m=P['m'], I=P['I'],
                          com=[[(0.5, 0.06), (0.45, -0.04)]] * 3, m_obj=3.0, I_obj=0.5,
                          grasp_points=P['grasp_points'], k=120.0, d=50.0, gravity=(1.3, -9.81))


def state(P, pose, twist=(0.0, 0.0, 0.0)):
    return rm.consistent_state(P, pose, twist, rm.PAPER_ELBOW_SIGNS)


def random_consistent(P, pose0, rng):
    pose = pose0 + rng.normal(0, [0.02, 0.02, 0.05])
    twist = rng.normal(0, [0.2, 0.2, 0.5])
    return pose, twist, *state(P, pose, twist)


def gains(P, m=10.0, kd=60.0, kp=300.0):
    return rc.make_gains(m, kd, kp, P=P)


# ----------------------------------------------------------------------------- model pieces
def test_arm_model_matches_reference_model(pose0):
    """The controllers' closed-form arm model (H, C with gravity, J, Jdot qd, FK) equals the plant's
    numeric one, with off-axis centres of mass and gravity so every term is exercised."""
    P = rm.make_params(bases=[(0, 0), (1.2, 0), (1.23, 2.8)], l=[(1, 1), (0.9, 1.1), (1, 1)],
                       m=[(10, 8)] * 3, I=[(1.5, 0.8)] * 3,
                       com=[[(0.5, 0.07), (0.4, -0.05)], [(0.45, -0.03), (0.55, 0.02)],
                            [(0.5, 0.0), (0.5, 0.0)]],
                       m_obj=3, I_obj=0.5, grasp_points=[(-0.3, 0), (0.3, 0), (0, 0.2)],
                       k=120, d=50, gravity=(1.3, -9.81))
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.r_[rng.uniform(-np.pi, np.pi, 6), pose0]
        qd = rng.normal(0, 1.0, 9)
        M, c = rm.mass_matrix_numeric(P, q), rm.bias_numeric(P, q, qd)
        A, drift = rm.gap_jacobian(P, q), rm.gap_drift(P, q, qd)
        r = rc.grasp_offsets(P, q[-1])
        for i in range(3):
            sl = slice(2 * i, 2 * i + 2)
            a = rc.arm_terms(P, i, q[sl], qd[sl])
            assert np.allclose(a['H'], M[sl, sl], atol=1e-12)
            assert np.allclose(a['C'], c[sl], atol=1e-11)
            assert np.allclose(a['J'], A[sl, sl], atol=1e-12)
            # gap drift = Jdot qd - (grasp-point drift -omega^2 r_i)
            assert np.allclose(a['Jdqd'], drift[sl] - qd[-1] ** 2 * r[i], atol=1e-10)
            assert np.allclose(a['p'], rm.end_effector(P, q)[i], atol=1e-14)


def test_gain_conventions(P):
    g = gains(P)
    rho2 = P['I_obj'] / P['m_obj']
    assert np.allclose(g['M3'], [10, 10, 10 * rho2]) and np.allclose(g['K3'], [300, 300, 300 * rho2])
    # same natural frequency and damping ratio on every object axis
    wn = np.sqrt(g['K3'] / g['M3'])
    zeta = g['D3'] / (2 * np.sqrt(g['K3'] * g['M3']))
    assert np.ptp(wn) < 1e-12 and np.ptp(zeta) < 1e-12
    # M_des is a multiple of M_o with the default rho
    assert np.allclose(np.diag(rc.object_mass(P)) * 10 / P['m_obj'], g['M3'])
    for bad in (dict(m_des=-1, Kd=1, Kp=1), dict(m_des=1, Kd=-1, Kp=1), dict(m_des=1, Kd=1, Kp=-2)):
        with pytest.raises(ValueError):
            rc.make_gains(**bad, P=P)
    with pytest.raises(ValueError):
        rc.ForceTuning('PID')


def test_grasp_decomposition(P):
    rng = np.random.default_rng(0)
    for phi in rng.uniform(-np.pi, np.pi, 5):
        m = rc.internal_maps(P, phi)
        assert np.allclose(m['W'] @ m['Winv'], np.eye(6), atol=1e-12)
        assert np.allclose(m['G'] @ m['E'], 0, atol=1e-14)
        assert np.allclose(m['Ebar'] @ m['Gplus'], 0, atol=1e-14)
        # agrees with the plant model's own statics
        assert np.allclose(m['G'], rm.grasp_matrix(P, phi), atol=1e-15)
        assert np.allclose(m['Ebar'], rm.internal_force_map(P, phi)[1], atol=1e-14)
        # a pure tension t_12 pulls grasp 1 away from grasp 2
        r = rc.grasp_offsets(P, phi)
        f = (m['E'] @ np.array([1.0, 0, 0])).reshape(3, 2)
        assert f[0] @ (r[1] - r[0]) < 0 < f[1] @ (r[1] - r[0]) and np.allclose(f[2], 0)


def test_ee_desired_is_rigid_body_motion(P):
    """p_des_i and its derivatives are the grasp-point trajectory of the desired object motion."""
    x = lambda t: np.array([0.3 * t, 1 - 0.2 * t * t, 0.1 + 0.7 * t - 0.4 * t ** 3])  # noqa: E731
    t, h = 0.6, 1e-4
    xd = (x(t + h) - x(t - h)) / (2 * h)
    xdd = (x(t + h) - 2 * x(t) + x(t - h)) / h ** 2
    p, pd, pdd = rc.ee_desired(P, (x(t), xd, xdd))
    pp = lambda s: rc.ee_desired(P, (x(s), xd, xdd))[0]  # noqa: E731
    assert np.allclose(pd, (pp(t + h) - pp(t - h)) / (2 * h), atol=1e-7)
    assert np.allclose(pdd, (pp(t + h) - 2 * pp(t) + pp(t - h)) / h ** 2, atol=1e-5)


# ----------------------------------------------------------------------------- MIC statics
def test_mic_commanded_forces_resultant_and_tensions(P, pose0):
    """G F_des = F_req and E_bar F_des = t_cmd, open loop and closed loop (P, PI)."""
    rng = np.random.default_rng(1)
    g = gains(P, 10, 600, 3000)
    for tuning in (None, rc.ForceTuning('P', 2.0), rc.ForceTuning('PI', 5.0, 40.0)):
        for _ in range(5):
            pose, twist, q, qd = random_consistent(P, pose0, rng)
            des = (pose + rng.normal(0, 0.02, 3), rng.normal(0, 0.3, 3), rng.normal(0, 1, 3))
            F_c, t_des = rng.normal(0, 20, 3), rng.normal(0, 5, 3)
            f_meas = rng.normal(0, 5, (3, 2))
            tau, info = rc.mic_torques(P, q, qd, F_c, des, g, t_des, f_meas=f_meas,
                                       tuning=tuning, return_info=True)
            m = info['maps']
            F = info['F_des'].ravel()
            assert np.allclose(m['G'] @ F, info['F_req'], rtol=0, atol=1e-9)
            assert np.allclose(m['Ebar'] @ F, info['t_cmd'], rtol=0, atol=1e-9)
            # F_req is the object's inertia on the commanded acceleration minus the contact wrench
            assert np.allclose(info['F_req'], rc.object_mass(P) @ info['xdd_cmd'] - F_c, atol=1e-12)
            if tuning is None:
                assert np.allclose(info['t_cmd'], t_des)
            elif tuning.mode == 'P':
                t_meas = m['Ebar'] @ f_meas.ravel()
                assert np.allclose(info['t_cmd'], t_des + 2.0 * (t_des - t_meas), atol=1e-12)
            # torque = motion part + J^T F_des
            for i in range(3):
                sl = slice(2 * i, 2 * i + 2)
                A = rc.arm_terms(P, i, q[sl], qd[sl])
                assert np.allclose(info['tau_f'][sl], A['J'].T @ info['F_des'][i], atol=1e-10)


def test_mic_exact_on_rigid_plant_when_consistent(Pg, pose0):
    P = Pg
    """At a state on the desired trajectory the end-effector commands are the grasp points'
    accelerations: the plant's grasp forces equal F_des and the object follows xdd_cmd, for any
    desired acceleration, contact wrench and tension set point."""
    rng = np.random.default_rng(2)
    g = gains(P, 10, 600, 3000)
    for _ in range(6):
        pose, twist, q, qd = random_consistent(P, pose0, rng)
        des = (pose, twist, rng.normal(0, 2, 3))
        F_c, t_des = rng.normal(0, 20, 3), rng.normal(0, 5, 3)
        tau, info = rc.mic_torques(P, q, qd, F_c, des, g, t_des, return_info=True)
        qdd, f = rm.kkt_forward_dynamics(P, q, qd, tau, F_c)
        assert np.abs(f - info['F_des']).max() < 1e-6
        assert np.allclose(qdd[-3:], info['xdd_cmd'], atol=1e-9)
        assert np.allclose(rm.internal_forces(P, q, f), t_des, atol=1e-6)
        # closed loop: M_des e'' + Kd e' + Kp e = -F_c  with e = x_des - x
        e, ed, edd = des[0] - q[-3:], des[1] - qd[-3:], des[2] - qdd[-3:]
        assert np.allclose(g['M3'] * edd + g['D3'] * ed + g['K3'] * e, -F_c, atol=1e-8)


def test_mic_inconsistent_commands_follow_the_derived_coupling(Pg, pose0):
    P = Pg
    """Off the desired trajectory MIC's end-effector commands a_i differ from the grasp points'
    accelerations by delta_i = a_i - (G_i^T xdd_cmd + c_i).  Derived (docs 1.4):
    M_aug zdd = M_aug xdd_cmd + sum G_i Lambda_i delta_i,  f_i = F_des,i + Lambda_i (a_i - G_i^T zdd - c_i)."""
    rng = np.random.default_rng(4)
    g = gains(P)
    worst_delta = 0.0
    for _ in range(6):
        pose, twist, q, qd = random_consistent(P, pose0, rng)
        des = (pose + rng.normal(0, [0.02, 0.02, 0.1]), twist + rng.normal(0, 0.3, 3),
               rng.normal(0, 1, 3))
        F_c, t_des = rng.normal(0, 20, 3), rng.normal(0, 5, 3)
        tau, info = rc.mic_torques(P, q, qd, F_c, des, g, t_des, return_info=True)
        M_aug, _, aug = rc.augmented_object(P, q, qd)
        Gi, Lam, c = aug['G'], aug['Lam'], aug['c']
        delta = [info['a_cmd'][i] - Gi[i].T @ info['xdd_cmd'] - c[i] for i in range(3)]
        worst_delta = max(worst_delta, max(np.abs(d).max() for d in delta))
        zdd_pred = info['xdd_cmd'] + np.linalg.solve(
            M_aug, sum(Gi[i] @ Lam[i] @ delta[i] for i in range(3)))
        qdd, f = rm.kkt_forward_dynamics(P, q, qd, tau, F_c)
        assert np.allclose(qdd[-3:], zdd_pred, atol=1e-9)
        for i in range(3):
            f_pred = info['F_des'][i] + Lam[i] @ (info['a_cmd'][i] - Gi[i].T @ qdd[-3:] - c[i])
            assert np.allclose(f[i], f_pred, atol=1e-7)
    assert worst_delta > 1e-3            # the check is not vacuous


def test_aoc_exact_impedance_and_internal_force_disturbance(Pg, pose0):
    P = Pg
    """AOC on the rigid plant: zdd = xdd_cmd exactly at any state; the grasp forces carry the arms'
    inertial/velocity forces, so E_bar f = t_cmd - E_bar [mu_i + Lambda_i (G_i^T zdd + c_i)]_i."""
    rng = np.random.default_rng(5)
    g = gains(P)
    worst = 0.0
    for _ in range(6):
        pose, twist, q, qd = random_consistent(P, pose0, rng)
        des = (pose + rng.normal(0, 0.02, 3), twist + rng.normal(0, 0.3, 3), rng.normal(0, 1, 3))
        F_c, t_des = rng.normal(0, 20, 3), rng.normal(0, 5, 3)
        tau, info = rc.aoc_torques(P, q, qd, F_c, des, g, t_des, return_info=True)
        qdd, f = rm.kkt_forward_dynamics(P, q, qd, tau, F_c)
        zdd = qdd[-3:]
        assert np.allclose(zdd, info['xdd_cmd'], atol=1e-9)
        m, aug = info['maps'], info['aug']
        assert np.allclose(m['G'] @ f.ravel(), rc.object_mass(P) @ zdd + rc.object_bias(P) - F_c,
                           atol=1e-8)
        dyn = np.concatenate([aug['mu'][i] + aug['Lam'][i] @ (aug['G'][i].T @ zdd + aug['c'][i])
                              for i in range(3)])
        assert np.allclose(f.ravel(), info['u'].ravel() - dyn, atol=1e-8)
        assert np.allclose(m['Ebar'] @ f.ravel(), info['t_cmd'] - m['Ebar'] @ dyn, atol=1e-8)
        worst = max(worst, np.abs(m['Ebar'] @ dyn).max())
    assert worst > 0.1                    # AOC's tension error is real (Newtons here)


def test_oic_exact_on_rigid_plant(Pg, pose0):
    P = Pg
    """OIC's reflected accelerations are exactly the grasp points' (measured omega, r_i), so on
    the rigid plant zdd = xdd_cmd and f = F at any state, on or off the desired trajectory."""
    rng = np.random.default_rng(6)
    g = gains(P)
    for _ in range(6):
        pose, twist, q, qd = random_consistent(P, pose0, rng)
        des = (pose + rng.normal(0, 0.05, 3), twist + rng.normal(0, 0.3, 3), rng.normal(0, 1, 3))
        F_c, t_des = rng.normal(0, 20, 3), rng.normal(0, 5, 3)
        tau, info = rc.oic_torques(P, q, qd, F_c, des, g, t_des, return_info=True)
        qdd, f = rm.kkt_forward_dynamics(P, q, qd, tau, F_c)
        assert np.allclose(qdd[-3:], info['xdd_cmd'], atol=1e-9)
        assert np.abs(f - info['F_des']).max() < 1e-6
        # OIC's end-effector forces J^-T tau_i add up (through G) to AOC's augmented wrench
        _, info_aoc = rc.aoc_torques(P, q, qd, F_c, des, g, t_des, return_info=True)
        u = np.concatenate([np.linalg.solve(rc.arm_terms(P, i, q[2 * i:2 * i + 2],
                                                         qd[2 * i:2 * i + 2])['J'].T,
                                            tau[2 * i:2 * i + 2]) for i in range(3)])
        assert np.allclose(info['maps']['G'] @ u, info_aoc['F_aug'], atol=1e-9)


def test_rigid_closed_loop_tension_is_an_algebraic_loop(P, pose0):
    """On rigid grasps f = F_des instantly, so the sampled P loop is t_meas,k = t_cmd,k-1 and the
    tension error obeys e_k = -K_P e_k-1: it converges for K_P < 1 and diverges for K_P > 1."""
    q, qd = state(P, pose0)
    t_des = np.array([4.0, 3.0, 5.0])
    for K in (0.5, 1.5):
        out = rc.simulate(P, 'mic', q, qd, 0.012, rc.constant_desired(pose0), gains(P),
                          t_des_fn=lambda t: t_des, tuning=rc.ForceTuning('P', K))
        e = out['t_des'] - out['t_meas']                     # t_meas here: f with tau_k applied
        k = np.arange(len(e))[:, None]
        assert np.allclose(e, t_des * (-K) ** (k + 1), rtol=1e-6, atol=1e-6)
    # PI: t_cmd,k = t_des + K_t e_k + K_ti T_c S_k, S_k = S_k-1 + e_k, e_k = t_des - t_cmd,k-1
    # (t_meas,0 = 0: no torque before the first sample); characteristic polynomial
    # z^2 + (K_t + K_ti T_c - 1) z - K_t
    K, KI, dt = 0.4, 700.0, 1e-3
    out = rc.simulate(P, 'mic', q, qd, 0.03, rc.constant_desired(pose0), gains(P),
                      t_des_fn=lambda t: t_des, tuning=rc.ForceTuning('PI', K, KI), dt=dt)
    S, t_prev, pred = np.zeros(3), np.zeros(3), []
    for _ in range(len(out['t'])):
        e = t_des - t_prev
        S = S + e
        t_prev = t_des + K * e + KI * dt * S
        pred.append(t_prev)
    assert np.allclose(out['t_cmd'], pred, rtol=1e-6, atol=1e-6)
    roots = np.roots([1.0, K + KI * dt - 1.0, -K])
    assert np.all(np.abs(roots) < 1)                         # K_ti T_c = 0.7 < 2 (1 - K_t) = 1.2
    assert np.abs(out['t_des'][-1] - out['t_meas'][-1]).max() < 1e-2 * np.abs(t_des).max()


# ----------------------------------------------------------------------------- closed-loop impedance
@pytest.mark.slow
@pytest.mark.parametrize("law", LAWS)
def test_pose_error_decays_as_designated_impedance(P, pose0, law):
    """Rigid plant, no contact, desired fixed at the paper's initial pose, object started off it:
    x - x_des follows m e'' + Kd e' + Kp e = 0 on every axis (translational gains on x, y, the
    rho^2-scaled ones on phi), with the overshoot the damping ratio predicts."""
    g = gains(P, 10, 60, 300)
    err0 = np.array([0.02, -0.015, 0.04])
    q, qd = state(P, pose0 + err0)
    out = rc.simulate(P, law, q, qd, 1.5, rc.constant_desired(pose0), g)
    dev = out['q'][:, -3:] - pose0
    zeta = 60 / (2 * np.sqrt(300 * 10))
    overshoot = np.exp(-np.pi * zeta / np.sqrt(1 - zeta ** 2))      # 12.8 %
    for j in range(3):
        an = rc.impedance_response(out['t'], g['M3'][j], g['D3'][j], g['K3'][j], err0[j])
        assert np.abs(dev[:, j] - an).max() < 0.02 * abs(err0[j]), (law, j)
        measured_overshoot = np.max(-dev[:, j] / err0[j])        # excursion past x_des
        assert abs(measured_overshoot - overshoot) < 0.01, (law, j, measured_overshoot)
    assert np.abs(rm.gap(P, out['q'][-1])).max() < 1e-9      # still on the rigid constraint


@pytest.mark.slow
@pytest.mark.parametrize("law", LAWS)
def test_constant_contact_wrench_gives_compliance(P, pose0, law):
    """A constant wrench F on the object, fed back as F_c: x - x_des -> F / Kp per axis
    (K3 = Kp, Kp, Kp rho^2), along the analytic step response of the impedance."""
    g = gains(P, 10, 180, 1000)
    F = np.array([20.0, -10.0, 1.5])
    q, qd = state(P, pose0)
    out = rc.simulate(P, law, q, qd, 0.8, rc.constant_desired(pose0), g, wrench_fn=lambda t: F)
    dev = out['q'][:, -3:] - pose0
    ss = F / g['K3']
    for j in range(3):
        an = rc.impedance_response(out['t'], g['M3'][j], g['D3'][j], g['K3'][j], 0.0, forcing=F[j])
        assert np.abs(dev[:, j] - an).max() < 0.02 * abs(ss[j]), (law, j)
        assert abs(dev[-1, j] - ss[j]) < 0.02 * abs(ss[j]), (law, j)
    assert np.sign(dev[-1]).tolist() == np.sign(F).tolist()        # yields along the force


# ----------------------------------------------------------------------------- internal forces, flexible
T_DES = np.array([4.0, 3.0, 5.0])


@pytest.fixture(scope="module")
def flexible_runs(P, pose0):
    """MIC on the all-flexible plant, desired fixed at the initial pose, constant tension set
    point, three tunings."""
    q, qd = state(P, pose0)
    g = gains(P)
    runs = {}
    for name, tuning, T in (("open", rc.ForceTuning('open'), 1.5),
                            ("P", rc.ForceTuning('P', 20.0), 1.5),
                            ("PI", rc.ForceTuning('PI', 10.0, 100.0), 2.0)):
        runs[name] = rc.simulate(P, 'mic', q, qd, T, rc.constant_desired(pose0), g,
                                 t_des_fn=lambda t: T_DES, grasps=FLEX, tuning=tuning)
    return runs


def _final_tension_error(out):
    return np.abs(out['t_des'][-1] - out['t_meas'][-1]).max()


@pytest.mark.slow
def test_open_loop_tension_leaves_residual_on_flexible_plant(flexible_runs):
    e_open = _final_tension_error(flexible_runs["open"])
    # MIC's end-effector impedance holds each end-effector near its grasp point and so resists
    # the spring stretch that carries the tension: most of the set point is lost.
    assert e_open > 0.3 * T_DES.max()
    # settled: the residual is static, not a transient
    o = flexible_runs["open"]
    assert np.abs(o['t_meas'][-1] - o['t_meas'][-200]).max() < 1e-2


@pytest.mark.slow
def test_closed_loop_tension_on_flexible_plant(flexible_runs):
    e_open = _final_tension_error(flexible_runs["open"])
    e_P = _final_tension_error(flexible_runs["P"])
    e_PI = _final_tension_error(flexible_runs["PI"])
    assert e_P < 0.25 * e_open                 # P shrinks the static error ...
    assert e_P > 1e-2                          # ... but does not remove it
    assert e_PI < 5e-3                         # PI drives it to ~0
    assert np.abs(flexible_runs["PI"]['tau']).max() < 100.0   # within the paper's limits


@pytest.mark.slow
def test_mic_flexible_static_object_offset(P, pose0, flexible_runs):
    """At rest on flexible grasps MIC settles where its object law and the end-effector impedances
    balance: M_o e + sum G_i Lambda_i (p_des_i - p_i) = 0 (e = x_des - x), linearised
    M_aug e = sum G_i Lambda_i f_i / k_i, independent of Kp (docs 1.6)."""
    o = flexible_runs["PI"]
    q, qd = o['q'][-1], o['qd'][-1]
    e = pose0 - q[-3:]
    p_des, _, _ = rc.ee_desired(P, (pose0, np.zeros(3), np.zeros(3)))
    M_aug, _, aug = rc.augmented_object(P, q, qd)
    p = rm.end_effector(P, q)
    obj_term = rc.object_mass(P) @ e
    ee_term = sum(aug['G'][i] @ aug['Lam'][i] @ (p_des[i] - p[i]) for i in range(3))
    assert np.abs(obj_term + ee_term).max() < 0.02 * np.abs(obj_term).max()   # ~1 %: not quite at rest
    f = o['f'][-1]
    e_lin = np.linalg.solve(M_aug, sum(aug['G'][i] @ aug['Lam'][i] @ f[i] / P['k'][i]
                                       for i in range(3)))
    assert np.abs(e).max() > 0.01                                    # not vacuous (cm, degrees)
    assert np.allclose(e, e_lin, atol=0.03 * np.abs(e).max())
