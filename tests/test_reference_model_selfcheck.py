"""Internal-consistency checks of the independent NumPy reference model (tests/reference_model.py)."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_model as rm  # noqa: E402

RNG = np.random.default_rng(12345)


def one_arm_params(com2_perp=0.0, grasp=(0.0, 0.0), gravity=(0.0, 0.0)):
    return rm.make_params(bases=[(0.1, -0.2)], l=[(1.1, 0.9)], m=[(7.0, 4.0)], I=[(0.6, 0.3)],
                          com=[[(0.45, 0.0), (0.35, com2_perp)]], m_obj=2.0, I_obj=0.4,
                          grasp_points=[grasp], k=80.0, d=0.0, gravity=gravity)


def paper_state(P=None, twist=(0.3, -0.2, 0.5)):
    P = rm.three_arm_params() if P is None else P
    q0 = rm.paper_initial_configuration(P)
    return rm.consistent_state(P, q0[6:], twist, rm.PAPER_ELBOW_SIGNS)


def rk4(f, x, dt, steps):
    for _ in range(steps):
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


# ------------------------------------------------------------------ mass matrix and bias
def test_mass_matrix_symmetric_positive_definite():
    P = rm.three_arm_params()
    for _ in range(5):
        q = RNG.uniform(-np.pi, np.pi, 9)
        M = rm.mass_matrix_numeric(P, q)
        assert np.allclose(M, M.T, atol=1e-13)
        assert np.linalg.eigvalsh(M).min() > 1e-3
        qd = RNG.normal(size=9)
        assert np.isclose(0.5 * qd @ M @ qd, rm.kinetic_energy(P, q, qd), rtol=1e-13)


def test_two_link_textbook_mass_matrix_and_coriolis():
    P = one_arm_params()
    l1 = P['l'][0, 0]
    (m1, m2), (I1, I2) = P['m'][0], P['I'][0]
    a1, a2 = P['com'][0, 0, 0], P['com'][0, 1, 0]
    for _ in range(5):
        q = RNG.uniform(-np.pi, np.pi, 5)
        qd = RNG.normal(size=5)
        c2 = np.cos(q[1])
        H11 = I1 + m1 * a1 ** 2 + I2 + m2 * (l1 ** 2 + a2 ** 2 + 2 * l1 * a2 * c2)
        H12 = I2 + m2 * (a2 ** 2 + l1 * a2 * c2)
        H22 = I2 + m2 * a2 ** 2
        M_ref = np.zeros((5, 5))
        M_ref[:2, :2] = [[H11, H12], [H12, H22]]
        M_ref[2:, 2:] = np.diag([P['m_obj'], P['m_obj'], P['I_obj']])
        assert np.allclose(rm.mass_matrix_numeric(P, q), M_ref, rtol=0, atol=1e-13)
        h = -m2 * l1 * a2 * np.sin(q[1])
        c_ref = np.array([h * (2 * qd[0] * qd[1] + qd[1] ** 2), -h * qd[0] ** 2, 0, 0, 0])
        assert np.allclose(rm.bias_numeric(P, q, qd), c_ref, rtol=0, atol=1e-12)


def test_gravity_bias_is_gradient_of_potential():
    P = one_arm_params(com2_perp=0.07, gravity=(0.0, -9.81))
    q = np.array([0.4, 0.7, 0.2, 0.3, 0.1])
    c = rm.bias_numeric(P, q, np.zeros(5))
    l1 = P['l'][0, 0]
    (m1, m2), g = P['m'][0], 9.81
    a1, (a2, p2) = P['com'][0, 0, 0], P['com'][0, 1]
    t1, t12 = q[0], q[0] + q[1]
    # y of COM2 = l1 sin t1 + a2 sin t12 + p2 cos t12
    dV1 = g * (m1 * a1 * np.cos(t1) + m2 * (l1 * np.cos(t1) + a2 * np.cos(t12) - p2 * np.sin(t12)))
    dV2 = g * m2 * (a2 * np.cos(t12) - p2 * np.sin(t12))
    assert np.allclose(c, [dV1, dV2, 0, P['m_obj'] * g, 0], atol=1e-12)


# ------------------------------------------------------------------ constraint kinematics
def test_jacobian_and_drift_against_hand_formulas():
    P = rm.three_arm_params()
    q = RNG.uniform(-np.pi, np.pi, 9)
    qd = RNG.normal(size=9) * 2.0
    A = rm.gap_jacobian(P, q)
    drift = rm.gap_drift(P, q, qd)
    ph, phd = q[8], qd[8]
    for i in range(3):
        t1, t12 = q[2 * i], q[2 * i] + q[2 * i + 1]
        w1, w12 = qd[2 * i], qd[2 * i] + qd[2 * i + 1]
        l1, l2 = P['l'][i]
        u1, u12 = np.array([np.cos(t1), np.sin(t1)]), np.array([np.cos(t12), np.sin(t12)])
        R = np.array([[np.cos(ph), -np.sin(ph)], [np.sin(ph), np.cos(ph)]])
        r = R @ P['grasp_points'][i]
        Ai = np.zeros((2, 9))
        Ai[:, 2 * i] = l1 * np.array([-u1[1], u1[0]]) + l2 * np.array([-u12[1], u12[0]])
        Ai[:, 2 * i + 1] = l2 * np.array([-u12[1], u12[0]])
        Ai[:, 6:8] = -np.eye(2)
        Ai[:, 8] = -np.array([-r[1], r[0]])
        assert np.allclose(A[2 * i:2 * i + 2], Ai, atol=1e-14)
        d_ref = -l1 * u1 * w1 ** 2 - l2 * u12 * w12 ** 2 + r * phd ** 2
        assert np.allclose(drift[2 * i:2 * i + 2], d_ref, rtol=0, atol=1e-10 * (1 + qd @ qd))


def test_consistent_state_satisfies_constraints_and_reproduces_table():
    P = rm.three_arm_params()
    q, qd = paper_state(P)
    rigid = np.ones(3, bool)
    assert np.abs(rm.phi(P, q, rigid)).max() < 1e-12
    assert np.abs(rm.constraint_jacobian(P, q, rigid) @ qd).max() < 1e-12
    assert np.allclose(qd[6:], [0.3, -0.2, 0.5])
    # docs/errata.md: the corrected table puts the arms within ~0.6 mm of one object pose
    q_tab = rm.paper_initial_configuration(P)
    assert np.abs(rm.phi(P, q_tab, rigid)).max() < 1e-3
    ang = np.rad2deg(q[:6]).reshape(3, 2)
    dang = (ang - rm.PAPER_ARM_ANGLES_DEG + 180) % 360 - 180
    assert np.abs(dang).max() < 0.2


# ------------------------------------------------------------------ forward dynamics
def test_multiplier_sign_one_arm_pushes_free_object():
    P = one_arm_params()                       # grasp point at the object COM
    q, qd = rm.consistent_state(P, (1.2, 0.8, 0.3), (0, 0, 0), (1,))
    tau = np.array([6.0, -2.5])
    qdd, f = rm.kkt_forward_dynamics(P, q, qd, tau, grasps=('rigid',))
    a_obj = qdd[2:4]
    a_ee = rm.gap_jacobian(P, q)[:, :2] @ qdd[:2]     # at rest: EE acceleration = J qdd
    assert np.allclose(a_ee, a_obj, atol=1e-12)        # constraint holds at acceleration level
    assert np.allclose(P['m_obj'] * a_obj, f[0], atol=1e-10)   # Newton: object feels +f
    assert f[0] @ a_ee > 0                              # pushed the way the end-effector moves
    # the arm feels -f: H thdd = tau + J^T (-f)
    J = rm.gap_jacobian(P, q)[:, :2]
    H = rm.mass_matrix_numeric(P, q)[:2, :2]
    assert np.allclose(H @ qdd[:2], tau - J.T @ f[0], atol=1e-10)


@pytest.mark.parametrize("grasps", [('rigid', 'rigid', 'rigid'), ('rigid', 'flexible', 'rigid')])
def test_object_newton_euler_from_grasp_forces(grasps):
    P = rm.three_arm_params()
    P['gravity'] = np.array([0.5, -9.81])
    q, qd = paper_state(P)
    q[2:4] += [0.01, -0.02]                     # stretch the flexible spring (if any)
    qd[2:4] += [0.3, 0.1]
    w = np.array([4.0, -3.0, 1.5])
    qdd, f = rm.kkt_forward_dynamics(P, q, qd, RNG.normal(size=6) * 20, w, grasps)
    wrench = rm.grasp_matrix(P, q[8]) @ f.ravel() + w
    wrench[:2] += P['m_obj'] * P['gravity']
    assert np.allclose(np.array([P['m_obj'], P['m_obj'], P['I_obj']]) * qdd[6:], wrench,
                       atol=1e-9)
    rigid = rm.rigid_mask_of(grasps, 3)
    acc = rm.constraint_jacobian(P, q, rigid) @ qdd + rm.constraint_drift(P, q, qd, rigid)
    assert np.abs(acc).max() < 1e-8
    if 'flexible' in grasps:
        A = rm.gap_jacobian(P, q)
        fl = P['k'][1] * rm.gap(P, q)[2:4] + P['d'][1] * (A @ qd)[2:4]
        assert np.allclose(f[1], fl) and np.linalg.norm(fl) > 1.0


@pytest.mark.slow
@pytest.mark.parametrize("grasps,gravity,perp", [
    (('rigid', 'rigid', 'rigid'), (0.0, 0.0), 0.0),
    (('rigid', 'flexible', 'flexible'), (0.0, -9.81), 0.05),
])
def test_energy_conservation_rk4(grasps, gravity, perp):
    P = rm.three_arm_params()
    P['d'][:] = 0.0
    P['gravity'] = np.array(gravity)
    P['com'][:, :, 1] = perp
    q, qd = paper_state(P, twist=(0.4, -0.3, 0.8))
    if 'flexible' in grasps:
        q[2:6] += [0.01, -0.015, -0.01, 0.02]
        qd[2:6] += [0.2, -0.3, 0.1, 0.2]
    n = 9
    tau = np.zeros(6)

    def rhs(x):
        qdd, _ = rm.kkt_forward_dynamics(P, x[:n], x[n:], tau, None, grasps)
        return np.concatenate([x[n:], qdd])

    E0 = rm.total_energy(P, q, qd, grasps)
    T0 = rm.kinetic_energy(P, q, qd)
    x = rk4(rhs, np.concatenate([q, qd]), 1e-4, 2000)
    E1 = rm.total_energy(P, x[:n], x[n:], grasps)
    scale = max(abs(E0), T0)
    assert abs(E1 - E0) / scale < 1e-6
    assert np.linalg.norm(x[n:] - qd) > 1e-2          # something actually moved


# ------------------------------------------------------------------ grasp statics
def test_grasp_and_internal_force_maps():
    P = rm.three_arm_params()
    for ph in (0.0, np.deg2rad(5.0), 2.3):
        G = rm.grasp_matrix(P, ph)
        E, Eb = rm.internal_force_map(P, ph)
        assert E.shape == (6, 3)
        assert np.allclose(G @ E, 0, atol=1e-14)
        assert np.allclose(Eb @ E, np.eye(3), atol=1e-14)
        W = rm.grasp_decomposition_matrix(P, ph)
        assert W.shape == (6, 6) and np.linalg.cond(W) < 1e3
        f = RNG.normal(size=6)
        assert np.allclose(np.linalg.solve(W, W @ f), f)
    # pure tension on link (1,2): grasp forces pull 1 and 2 apart along the line joining them
    q = np.zeros(9)
    f = np.array([[-5.0, 0.0], [5.0, 0.0], [0.0, 0.0]])
    assert np.allclose(rm.internal_forces(P, q, f), [5.0, 0.0, 0.0])
    assert np.allclose(rm.grasp_matrix(P, 0.0) @ f.ravel(), 0)
    # resultant moment: force +y at grasp 2 (0.3, 0) gives mz = +0.3
    assert np.allclose(rm.grasp_matrix(P, 0.0) @ [0, 0, 0, 1, 0, 0], [0, 1, 0.3])


def test_two_grasps_single_link():
    P = rm.make_params(bases=[(0, 0), (1, 0)], l=[(1, 1)] * 2, m=[(1, 1)] * 2, I=[(.1, .1)] * 2,
                       com=[[(.5, 0), (.5, 0)]] * 2, m_obj=1, I_obj=.1,
                       grasp_points=[(-.2, .1), (.2, -.1)], k=1, d=1)
    assert P['links'] == [(0, 1)]
    E, Eb = rm.internal_force_map(P, 0.7)
    assert E.shape == (4, 1) and np.allclose(Eb @ E, 1) and np.allclose(rm.grasp_matrix(P, .7) @ E, 0)
