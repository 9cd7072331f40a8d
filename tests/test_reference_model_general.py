"""Self-checks of the general layer of the reference model (tests/reference_model.py): n-link
arms, weld grasps, gravity, joint damping, rotor inertia, mixed rigid/flexible grasps.

Test systems are written as parsed system-TOML dicts (the contract of ``params_from_system``);
their initial joints are the closed configurations rounded to 0.1 deg, as in the bundled files.
"""
import copy
import os
import sys
import tomllib

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_model as rm  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SYSTEMS_DIR = os.path.join(HERE, os.pardir, "runtime", "systems")


def _arm(base, l, m, I, q0deg, grasp, **kw):
    d = dict(base=base, link_lengths=l, link_masses=m, link_inertias=I,
             torque_limits=[100.0] * len(l), initial_joints_deg=q0deg, grasp=grasp)
    d.update(kw)
    return d


# three 3-link arms on point grasps: one redundant joint per arm (joint 1 independent)
THREE_3R = dict(
    name="test_three_3r", gravity=[0.0, 0.0], object=dict(mass=2.0, inertia=0.3),
    initial=dict(phi_deg=5.0, position=[0.3, 1.0]),
    arms=[_arm([-0.9, 0.0], [0.6, 0.6, 0.5], [4.0, 3.0, 2.0], [0.12, 0.09, 0.05],
               [60.0, 18.5, -94.0], dict(point=[-0.3, 0.0], type="rigid", stiffness=200.0,
                                         damping=30.0),
               com=[[0.3, 0.0], [0.25, 0.02], [0.2, -0.03]], rotor_inertias=[0.05, 0.03, 0.01]),
          _arm([1.5, 0.0], [0.7, 0.5, 0.5], [5.0, 3.0, 1.5], [0.2, 0.07, 0.04],
               [120.0, -23.4, 92.3], dict(point=[0.3, 0.0], type="rigid", stiffness=200.0,
                                          damping=30.0)),
          _arm([0.3, 2.6], [0.6, 0.6, 0.4], [4.0, 2.5, 1.5], [0.12, 0.08, 0.03],
               [-60.0, -33.2, -41.9], dict(point=[0.0, 0.2], type="rigid", stiffness=200.0,
                                           damping=30.0))])

# two 3-link arms welded to a tray in a vertical plane (gravity), damping and rotor inertia
TWO_WELD = dict(
    name="test_two_weld", gravity=[0.0, -9.81], object=dict(mass=1.5, inertia=0.1),
    initial=dict(phi_deg=0.0, position=[0.75, 1.0]),
    internal_forces=dict(links=[[1, 2]]),
    arms=[_arm([0.0, 0.0], [0.7, 0.6, 0.3], [4.0, 3.0, 1.0], [0.16, 0.09, 0.01],
               [123.2, -79.5, -43.7],
               dict(point=[-0.4, 0.0], kind="weld", angle_deg=0.0, type="rigid", stiffness=500.0,
                    damping=40.0, rot_stiffness=50.0, rot_damping=4.0),
               com=[[0.35, 0.01], [0.3, -0.02], [0.15, 0.0]], joint_damping=[0.8, 0.5, 0.2],
               rotor_inertias=[0.04, 0.02, 0.005]),
          _arm([1.5, 0.0], [0.7, 0.6, 0.3], [4.5, 2.5, 1.0], [0.18, 0.08, 0.01],
               [56.8, 79.5, 43.7],
               dict(point=[0.4, 0.0], kind="weld", angle_deg=180.0, type="rigid", stiffness=500.0,
                    damping=40.0, rot_stiffness=50.0, rot_damping=4.0),
               joint_damping=[0.6, 0.4, 0.3], rotor_inertias=[0.03, 0.02, 0.01])])

# mixed: a 3-link arm on a flexible weld, a 4-link arm on a rigid point grasp whose independent
# joints are 1 and 3 (not the default 1, 2); gravity with an in-plane component
MIXED = dict(
    name="test_mixed", gravity=[0.5, -9.81], object=dict(mass=1.2, inertia=0.08),
    initial=dict(phi_deg=10.0, position=[0.8, 1.1]),
    arms=[_arm([0.0, 0.2], [0.6, 0.5, 0.3], [3.5, 2.5, 1.0], [0.1, 0.05, 0.01],
               [115.1, -79.2, -25.8],
               dict(point=[-0.35, 0.05], kind="weld", angle_deg=0.0, type="flexible",
                    stiffness=400.0, damping=20.0, rot_stiffness=30.0, rot_damping=2.0),
               com=[[0.3, 0.02], [0.2, 0.0], [0.12, -0.02]], joint_damping=[0.5, 0.3, 0.1],
               rotor_inertias=[0.02, 0.01, 0.004]),
          _arm([1.6, -0.1], [0.5, 0.4, 0.4, 0.3], [3.0, 2.5, 2.0, 1.0],
               [0.07, 0.04, 0.03, 0.01], [100.0, -15.0, 20.0, 78.1],
               dict(point=[0.35, 0.0], type="rigid", stiffness=400.0, damping=20.0),
               independent_joints=[1, 3], joint_damping=[0.4, 0.3, 0.2, 0.1],
               rotor_inertias=[0.01, 0.01, 0.01, 0.01])])

# the mixed system with arm 2 on a rigid weld instead: a redundant 4-link weld (joint 1 free)
WELD4 = copy.deepcopy(MIXED)
WELD4['name'] = "test_weld4"
del WELD4['arms'][1]['independent_joints']
WELD4['arms'][1]['initial_joints_deg'] = [100.0, -33.4, 60.0, 37.9]
WELD4['arms'][1]['grasp'].update(kind="weld", angle_deg=154.5, rot_stiffness=5.0,
                                 rot_damping=0.5)

# four 2-link arms around a square plate, mixed types, one flexible weld on a 2-link arm
FOUR = dict(
    name="test_four", object=dict(mass=2.0, inertia=0.12),
    initial=dict(phi_deg=0.0, position=[0.0, 0.0]),
    internal_forces=dict(links=[[1, 2], [2, 3], [3, 4], [4, 1], [1, 3]]),
    arms=[_arm([1.2, 0.3], [0.6, 0.6], [3.0, 2.0], [0.1, 0.06], [160.7, 75.5],
               dict(point=[0.3, 0.0], type="rigid", stiffness=300.0, damping=20.0)),
          _arm([-0.3, 1.2], [0.6, 0.6], [3.0, 2.0], [0.1, 0.06], [-109.3, 75.5],
               dict(point=[0.0, 0.3], type="flexible", kind="weld", angle_deg=-33.8,
                    stiffness=300.0, damping=20.0, rot_stiffness=10.0, rot_damping=1.0)),
          _arm([-1.2, -0.3], [0.6, 0.6], [3.0, 2.0], [0.1, 0.06], [-19.3, 75.5],
               dict(point=[-0.3, 0.0], type="rigid", stiffness=300.0, damping=20.0)),
          _arm([0.3, -1.2], [0.6, 0.6], [3.0, 2.0], [0.1, 0.06], [70.7, 75.5],
               dict(point=[0.0, -0.3], type="flexible", stiffness=300.0, damping=20.0))])

SYSTEMS = dict(three_3r=THREE_3R, two_weld=TWO_WELD, mixed=MIXED, weld4=WELD4, four=FOUR)


def params(name):
    return rm.params_from_system(copy.deepcopy(SYSTEMS[name]))


def random_state(S, rng, twist_scale=0.5, flex_offset=0.01):
    """Consistent state near the initial one with random independent joints and rates; flexible
    grasps then displaced and moving."""
    q0, _ = rm.system_initial_state(S)
    pose = q0[-3:] + rng.normal(0, [0.02, 0.02, 0.05])
    joints = [q0[sl][list(a['independent'])] + rng.normal(0, 0.05, len(a['independent']))
              for a, sl in zip(S['arms'], rm.arm_slices(S))]
    rates = [rng.normal(0, 0.5, len(a['independent'])) for a in S['arms']]
    q, qd = rm.system_consistent_state(S, pose, rng.normal(0, twist_scale, 3), joints, rates)
    for a, sl in zip(S['arms'], rm.arm_slices(S)):
        if a['type'] == 'flexible':
            q[sl] += rng.normal(0, flex_offset, sl.stop - sl.start)
            qd[sl] += rng.normal(0, 0.1, sl.stop - sl.start)
    return q, qd


def rk4(f, x, dt, steps, record=None):
    for _ in range(steps):
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        if record is not None:
            record.append(x)
    return x


def _cs_directional(f, x, v, h=1e-20):
    return np.imag(f(x + 1j * h * v)) / h


# ------------------------------------------------------------------ parameters and states
@pytest.mark.parametrize("name", list(SYSTEMS))
def test_initial_state_closes_and_reproduces_the_rounded_table(name):
    S = params(name)
    q, qd = rm.system_initial_state(S, twist=(0.1, -0.2, 0.3))
    closed = rm.closed_row_mask(S)
    assert np.abs(rm.grasp_residual(S, q)[closed]).max() < 1e-12
    assert np.abs((rm.grasp_residual_jacobian(S, q) @ qd)[closed]).max() < 1e-12
    assert np.allclose(qd[-3:], [0.1, -0.2, 0.3])
    for a, sl in zip(S['arms'], rm.arm_slices(S)):
        d = np.rad2deg(q[sl] - a['q0'])
        assert np.abs((d + 180) % 360 - 180).max() < 0.2          # tables rounded to 0.1 deg
        assert np.allclose(q[sl][list(a['independent'])], a['q0'][list(a['independent'])])
    # plain Newton on the closed rows over the dependent joints, from the table, lands on the
    # same configuration as the closed-form solve (same branch)
    x = q.copy()
    for a, sl in zip(S['arms'], rm.arm_slices(S)):
        x[sl] = a['q0']
    dep = [np.arange(x.size)[sl][j] for a, sl in zip(S['arms'], rm.arm_slices(S))
           for j in range(a['l'].size) if j not in a['independent']]
    for _ in range(30):
        r = rm.grasp_residual(S, x)[closed]
        x[dep] -= np.linalg.lstsq(rm.grasp_residual_jacobian(S, x)[closed][:, dep], r,
                                  rcond=None)[0]
    assert np.abs(rm.grasp_residual(S, x)[closed]).max() < 1e-13
    assert np.abs(x - q).max() < 1e-10


@pytest.mark.parametrize("name", ["three_3r", "two_weld", "mixed", "weld4"])
def test_consistent_state_random_and_other_branch(name):
    S = params(name)
    rng = np.random.default_rng(3)
    q0, _ = rm.system_initial_state(S)
    signs0 = rm.elbow_signs_of(S, q0)
    for flip in (False, True):
        signs = tuple(-s for s in signs0) if flip else signs0
        joints = [q0[sl][list(a['independent'])] + rng.normal(0, 0.05, len(a['independent']))
                  for a, sl in zip(S['arms'], rm.arm_slices(S))]
        rates = [rng.normal(0, 0.5, len(a['independent'])) for a in S['arms']]
        twist = rng.normal(0, 0.5, 3)
        q, qd = rm.system_consistent_state(S, q0[-3:], twist, joints, rates, signs)
        assert np.abs(rm.grasp_residual(S, q)).max() < 1e-12
        assert np.abs(rm.grasp_residual_rate(S, q, qd)).max() < 1e-12
        assert rm.elbow_signs_of(S, q) == signs
        for a, sl, j, r in zip(S['arms'], rm.arm_slices(S), joints, rates):
            assert np.allclose(q[sl][list(a['independent'])], j, rtol=0, atol=0)
            assert np.allclose(qd[sl][list(a['independent'])], r, rtol=0, atol=0)


def test_params_from_system_defaults_and_errors():
    S = params("three_3r")
    a = S['arms'][1]
    assert np.allclose(a['com'], [[0.35, 0], [0.25, 0], [0.25, 0]])      # mid-link default
    assert a['kind'] == 'point' and a['independent'] == (0,) and np.all(a['b'] == 0)
    assert S['links'] == [(0, 1), (0, 2), (1, 2)]
    assert params("two_weld")['arms'][0]['independent'] == ()
    assert params("mixed")['arms'][1]['independent'] == (0, 2)

    def bad(edit):
        D = copy.deepcopy(TWO_WELD)
        edit(D)
        with pytest.raises(ValueError):
            rm.params_from_system(D)

    bad(lambda D: D['arms'][0].update(link_lengths=[1.0], link_masses=[1.0], link_inertias=[.1],
                                      torque_limits=[1.0], initial_joints_deg=[0.0],
                                      com=[[.5, 0]], joint_damping=[0], rotor_inertias=[0]))
    bad(lambda D: D['arms'][0].update(link_masses=[1.0, 2.0]))
    bad(lambda D: D['arms'][0].update(independent_joints=[4]))
    bad(lambda D: D['arms'][0].update(independent_joints=[1]))     # a 3-link weld has none
    bad(lambda D: D['arms'][0].update(joint_damping=[-1.0, 0, 0]))
    bad(lambda D: D['arms'][0]['grasp'].update(kind="glue"))
    bad(lambda D: D['arms'][0]['grasp'].update(type="flexible", rot_damping=-1.0))
    bad(lambda D: (D['arms'][0]['grasp'].update(type="flexible"),
                   D['arms'][0]['grasp'].pop('rot_stiffness')))
    D4 = copy.deepcopy(FOUR)
    del D4['internal_forces']
    with pytest.raises(ValueError):
        rm.params_from_system(D4)
    D2 = copy.deepcopy(FOUR)
    D2['arms'][1]['grasp']['type'] = 'rigid'                        # rigid weld on 2 links
    with pytest.raises(ValueError):
        rm.params_from_system(D2)


# ------------------------------------------------------------------ kinematics
@pytest.mark.parametrize("name", list(SYSTEMS))
def test_residual_rate_jacobian_and_drift(name):
    S = params(name)
    rng = np.random.default_rng(5)
    N = rm.n_coords(S)
    for _ in range(3):
        q = rng.uniform(-np.pi, np.pi, N)
        qd = rng.normal(0, 1.5, N)
        A = rm.grasp_residual_jacobian(S, q)
        # the rate is written from the chain velocities, the Jacobian by complex step
        assert np.abs(rm.grasp_residual_rate(S, q, qd) - A @ qd).max() < 1e-13 * (1 + abs(qd).max())
        # drift against a 4th-order finite difference of A(q + s qd) qd
        h = 1e-3
        g = [rm.grasp_residual_jacobian(S, q + s * h * qd) @ qd for s in (-2, -1, 1, 2)]
        fd = (g[0] - 8 * g[1] + 8 * g[2] - g[3]) / (12 * h)
        assert np.abs(rm.grasp_residual_drift(S, q, qd) - fd).max() < 1e-8 * (1 + qd @ qd)
    # weld rows: d(psi - phi)/dq = [1 .. 1 on the arm's joints, 0, 0, -1]
    for a, sl, rs in zip(S['arms'], rm.arm_slices(S), rm.grasp_row_slices(S)):
        if a['kind'] == 'weld':
            ref = np.zeros(N)
            ref[sl], ref[-1] = 1.0, -1.0
            assert np.array_equal(A[rs.start + 2], ref)


# ------------------------------------------------------------------ mass matrix and bias
@pytest.mark.parametrize("name", list(SYSTEMS))
def test_mass_matrix_quadratic_form_and_rotor_inertia(name):
    S = params(name)
    rng = np.random.default_rng(11)
    N = rm.n_coords(S)
    S0 = copy.deepcopy(S)
    for a in S0['arms']:
        a['Ir'] = np.zeros_like(a['Ir'])
    Ir = np.concatenate([a['Ir'] for a in S['arms']] + [np.zeros(3)])
    for _ in range(3):
        q, qd = rng.uniform(-np.pi, np.pi, N), rng.normal(size=N)
        M = rm.mass_matrix(S, q)
        assert np.allclose(M, M.T, rtol=0, atol=1e-14) and np.linalg.eigvalsh(M).min() > 1e-4
        assert np.isclose(0.5 * qd @ M @ qd, rm.system_kinetic_energy(S, q, qd), rtol=1e-13)
        assert np.allclose(M - rm.mass_matrix(S0, q), np.diag(Ir), rtol=0, atol=1e-14)
        assert np.allclose(rm.bias(S, q, qd), rm.bias(S0, q, qd), rtol=0, atol=1e-12)


def test_three_link_arm_with_locked_last_joint_is_a_two_link_arm():
    """Independent check of the n-link composition: with theta_3 held (rate 0) a 3-link arm is a
    legacy 2-link arm whose link 2 is links 2 and 3 merged (mass, COM, inertia combined)."""
    l, m, I = [1.1, 0.7, 0.4], [5.0, 3.0, 2.0], [0.5, 0.2, 0.05]
    com = [[0.5, 0.03], [0.3, -0.04], [0.15, 0.05]]
    D = dict(name="one", gravity=[0.7, -9.81], object=dict(mass=2.0, inertia=0.4),
             arms=[_arm([0.1, -0.2], l, m, I, [0, 0, 0], dict(point=[0.0, 0.0], type="flexible"),
                        com=com)])
    S = rm.params_from_system(D)
    rng = np.random.default_rng(2)
    for _ in range(4):
        q = rng.uniform(-np.pi, np.pi, 6)
        qd = rng.normal(size=6)
        qd[2] = 0.0
        c3 = np.array([l[1], 0.0]) + rm._rot(q[2], np.array(com[2]))
        mm = m[1] + m[2]
        cc = (m[1] * np.array(com[1]) + m[2] * c3) / mm
        II = I[1] + I[2] + m[1] * np.sum((com[1] - cc) ** 2) + m[2] * np.sum((c3 - cc) ** 2)
        P = rm.make_params(bases=[(0.1, -0.2)], l=[(l[0], l[1])], m=[(m[0], mm)], I=[(I[0], II)],
                           com=[[com[0], cc]], m_obj=2.0, I_obj=0.4, grasp_points=[(0, 0)],
                           k=0.0, d=0.0, gravity=(0.7, -9.81))
        keep = [0, 1, 3, 4, 5]
        M = rm.mass_matrix(S, q)[np.ix_(keep, keep)]
        c = rm.bias(S, q, qd)[keep]
        assert np.allclose(M, rm.mass_matrix_numeric(P, q[keep]), rtol=0, atol=1e-13)
        assert np.allclose(c, rm.bias_numeric(P, q[keep], qd[keep]), rtol=0, atol=1e-12)


def test_gravity_bias_is_minus_generalized_weight():
    S = params("mixed")
    q, _ = rm.system_initial_state(S)
    N = rm.n_coords(S)
    g = S['gravity']
    Q = np.zeros(N)
    for i, a in enumerate(S['arms']):
        J = np.imag(rm.link_positions(S, q + 1j * 1e-20 * np.eye(N))[i]) / 1e-20   # (N, n_i, 2)
        Q += np.einsum('akx,k,x->a', J, a['m'], g)
    Q[-3:-1] += S['m_obj'] * g
    assert np.allclose(rm.bias(S, q, np.zeros(N)), -Q, rtol=0, atol=1e-12)


def test_damping_force():
    S = params("two_weld")
    qd = np.arange(1.0, 10.0)
    b = np.concatenate([a['b'] for a in S['arms']])
    assert np.array_equal(rm.damping_force(S, qd), np.r_[-b * qd[:6], 0, 0, 0])


# ------------------------------------------------------------------ forward dynamics
@pytest.mark.parametrize("name,types", [("three_3r", None), ("three_3r", "RFR"),
                                        ("two_weld", None), ("two_weld", "RF"),
                                        ("two_weld", "FF"), ("mixed", None), ("mixed", "RR"),
                                        ("weld4", None), ("weld4", "RR"), ("four", None)])
def test_kkt_constraints_and_object_newton_euler(name, types):
    S = rm.with_grasp_types(params(name), types) if types else params(name)
    rng = np.random.default_rng(17)
    N = rm.n_coords(S)
    for _ in range(3):
        q, qd = random_state(S, rng)
        tau = rng.normal(0, 10, N - 3)
        w = rng.normal(0, 5, 3)
        qdd, W = rm.forward_dynamics(S, q, qd, tau, w)
        assert W.shape == (len(S['arms']), 3)
        scale = 1 + np.abs(qdd).max()
        # rigid rows: A qdd + Adot qd = 0
        acc = rm.constraints_jacobian(S, q) @ qdd + rm.constraints_drift(S, q, qd)
        assert np.all(np.abs(acc) < 1e-10 * scale)
        # the object obeys Newton-Euler under the grasp wrenches, gravity and the wrench
        G = rm.grasp_map(S, q[-1])
        res = G @ rm.wrench_vector(S, W) + w
        res[:2] += S['m_obj'] * S['gravity']
        mo = np.array([S['m_obj'], S['m_obj'], S['I_obj']])
        assert np.allclose(mo * qdd[-3:], res, rtol=0, atol=1e-10 * (1 + np.abs(res).max()))
        # each arm: M qdd + c = tau - b thetadot - A_i^T w_i on its joints
        M, c = rm.mass_matrix(S, q), rm.bias(S, q, qd)
        Aall = rm.grasp_residual_jacobian(S, q)
        lhs = M @ qdd + c - np.r_[tau, w] - rm.damping_force(S, qd)
        for a, sl, rs, wi in zip(S['arms'], rm.arm_slices(S), rm.grasp_row_slices(S), W):
            nr = rs.stop - rs.start
            assert np.allclose(lhs[sl], -Aall[rs, sl].T @ wi[:nr], rtol=0, atol=1e-9 * scale)
            if a['kind'] == 'point':
                assert wi[2] == 0.0
        # flexible wrenches follow the spring-damper law
        r, rd = rm.grasp_residual(S, q), rm.grasp_residual_rate(S, q, qd)
        for a, rs, wi in zip(S['arms'], rm.grasp_row_slices(S), W):
            if a['type'] == 'flexible':
                ref = [a['k'] * r[rs][0] + a['d'] * rd[rs][0],
                       a['k'] * r[rs][1] + a['d'] * rd[rs][1], 0.0]
                if a['kind'] == 'weld':
                    ref[2] = a['k_rot'] * r[rs][2] + a['d_rot'] * rd[rs][2]
                assert np.allclose(wi, ref, rtol=1e-13, atol=1e-13)
        assert np.allclose(rm.grasp_wrenches(S, q, qd, tau, w), W, rtol=0, atol=0)


def test_weld_wrench_signs_single_arm():
    """Physical sign check, independent of any formula: one rigid weld at the object's COM, the
    arm made immovable by huge rotor inertias, the object at rest: an external wrench on the
    object is resisted by the end-effector, so the grasp wrench on the object is minus the
    applied one (force and moment)."""
    D = copy.deepcopy(TWO_WELD)
    D['arms'] = D['arms'][:1]
    D['gravity'] = [0.0, 0.0]
    D['internal_forces'] = dict(links=[])
    D['initial'] = dict(phi_deg=0.0)                  # position: assembled from the arm
    D['arms'][0]['grasp']['point'] = [0.0, 0.0]
    D['arms'][0]['rotor_inertias'] = [1e7] * 3
    S = rm.params_from_system(D)
    q, qd = rm.system_initial_state(S)
    assert np.abs(rm.grasp_residual(S, q)).max() < 1e-12
    for wext in ([0.0, 0.0, 1.0], [2.0, -1.0, 0.0], [0.5, 1.5, -0.7]):
        qdd, W = rm.forward_dynamics(S, q, qd, np.zeros(3), wext)
        assert np.allclose(W[0], -np.array(wext), rtol=0, atol=1e-5)
        assert np.isclose(qdd[-1], qdd[:3].sum(), rtol=0, atol=1e-14)  # the weld holds


# ------------------------------------------------------------------ energy and power
@pytest.mark.parametrize("name,types", [("mixed", None), ("two_weld", "RF"), ("three_3r", "FRF"),
                                        ("weld4", "FF"), ("four", None)])
def test_energy_rate_equals_power_instantaneous(name, types):
    """dE/dt = dE/dq qd + dE/dqd qdd (complex step, exact) equals the power expression."""
    S = rm.with_grasp_types(params(name), types) if types else params(name)
    rng = np.random.default_rng(23)
    N = rm.n_coords(S)
    for _ in range(3):
        q, qd = random_state(S, rng)
        tau, w = rng.normal(0, 10, N - 3), rng.normal(0, 5, 3)
        qdd, _ = rm.forward_dynamics(S, q, qd, tau, w)
        dE = (_cs_directional(lambda x: rm.system_energy(S, x, qd), q, qd)
              + _cs_directional(lambda v: rm.system_energy(S, q, v), qd, qdd))
        Pw = rm.system_power(S, q, qd, tau, w)
        assert abs(dE - Pw) < 1e-10 * (1 + abs(Pw) + np.abs(qdd).max())


@pytest.mark.parametrize("name,types", [("mixed", None), ("two_weld", "RF")])
def test_energy_balance_along_trajectory(name, types):
    """Damping, flexible springs (translational and rotational), gravity, rotor inertia:
    E(T) - E(0) = integral of the power, along an RK4 trajectory; dampers dissipate."""
    S = rm.with_grasp_types(params(name), types) if types else params(name)
    rng = np.random.default_rng(29)
    N = rm.n_coords(S)
    q, qd = random_state(S, rng, flex_offset=0.02)
    tau = rng.normal(0, 3, N - 3)
    w = np.array([1.0, 2.0, -0.3])

    def rhs(x):      # state (q, qd, work): the work of the power integrated with the same stages
        qdd = rm.forward_dynamics(S, x[:N], x[N:2 * N], tau, w)[0]
        return np.concatenate([x[N:2 * N], qdd, [rm.system_power(S, x[:N], x[N:2 * N], tau, w)]])

    errs = []
    for dt in (2e-3, 1e-3):         # same horizon 0.06 s; the mismatch must be RK4 error only
        traj = [np.concatenate([q, qd, [0.0]])]
        rk4(rhs, traj[0], dt, int(round(0.06 / dt)), traj)
        traj = np.array(traj)
        E = np.array([rm.system_energy(S, x[:N], x[N:2 * N]) for x in traj])
        errs.append(abs(E[-1] - E[0] - traj[-1, -1]))
    assert errs[1] < 1e-6 * np.abs(E - E[0]).max(), errs
    assert errs[1] < errs[0] / 10, errs                          # 4th-order convergence to 0
    Pd = np.array([rm.system_power(S, x[:N], x[N:2 * N], 0 * tau, None) for x in traj])
    assert np.all(Pd <= 0) and Pd.min() < -1e-3                   # dampers dissipate
    assert np.abs(E - E[0]).max() > 1e-3                          # something happened
    assert np.abs(rm.constraints(S, traj[-1, :N])).max() < 1e-8   # rigid rows stay closed
    assert abs(traj[-1, -1]) > 1e-2


# ------------------------------------------------------------------ rigid = limit of stiff flexible
def test_stiff_flexible_weld_converges_to_rigid_weld():
    S = params("two_weld")
    S['gravity'] = np.array([0.0, -9.81])
    q, qd = rm.system_initial_state(S, twist=(0.2, -0.1, 0.4))
    N = rm.n_coords(S)
    tau = np.array([5.0, 3.0, 1.0, -4.0, -2.0, -1.0])
    T, dt = 0.04, 2.5e-4
    steps = int(round(T / dt))

    def run(Sx):
        def rhs(x):
            return np.concatenate([x[N:], rm.forward_dynamics(Sx, x[:N], x[N:], tau)[0]])
        x = rk4(rhs, np.concatenate([q, qd]), dt, steps)
        return x, rm.forward_dynamics(Sx, x[:N], x[N:], tau)[1]

    x_r, W_r = run(S)
    errs = []
    for k in (1e4, 1e6):
        Sf = rm.with_grasp_types(S, "RF")
        a = Sf['arms'][1]
        a.update(k=k, d=2 * np.sqrt(k * 2.0), k_rot=0.02 * k, d_rot=2 * np.sqrt(0.02 * k * 0.05))
        x_f, W_f = run(Sf)
        errs.append((np.abs(x_f[N - 3:N] - x_r[N - 3:N]).max(), np.abs(W_f - W_r).max()))
    (e_pose1, e_w1), (e_pose2, e_w2) = errs
    assert e_pose2 < 0.2 * e_pose1 and e_w2 < 0.2 * e_w1
    assert e_pose2 < 1e-5 and e_w2 < 0.05 * np.abs(W_r).max()


# ------------------------------------------------------------------ grasp statics
@pytest.mark.parametrize("name", list(SYSTEMS))
def test_grasp_map_self_equilibrium_and_invertible_W(name):
    S = params(name)
    n = len(S['arms'])
    nw = sum(a['kind'] == 'weld' for a in S['arms'])
    for ph in (0.0, 0.3, -2.1):
        G = rm.grasp_map(S, ph)
        E, Eb = rm.internal_map(S, ph)
        assert G.shape == (3, 2 * n + nw) and E.shape == (2 * n + nw, 2 * n - 3 + nw)
        assert np.abs(G @ E).max() < 1e-14
        assert np.allclose(Eb @ E, np.eye(E.shape[1]), rtol=0, atol=1e-13)
        W = rm.decomposition_matrix(S, ph)
        assert W.shape == (2 * n + nw,) * 2 and np.linalg.cond(W) < 1e3
        # weld columns: unit internal moment, force part minimal-norm (in the range of G_f^T)
        rows_m = [rs.start + 2 for a, rs in zip(S['arms'], rm.grasp_row_slices(S))
                  if a['kind'] == 'weld']
        Gf = G.copy()
        Gf[:, rows_m] = 0.0
        for c, rw in enumerate(rows_m, start=2 * n - 3):
            col = E[:, c]
            assert col[rw] == 1.0 and np.all(col[[r for r in rows_m if r != rw]] == 0)
            f = col.copy()
            f[rows_m] = 0.0
            y = np.linalg.lstsq(Gf.T, f, rcond=None)[0]
            assert np.allclose(Gf.T @ y, f, atol=1e-14)
        # virtual-link columns carry no moment
        assert np.all(E[rows_m, :2 * n - 3] == 0)


def test_internal_forces_tension_and_moment():
    S = params("two_weld")               # grasp points (-0.4, 0) and (0.4, 0), one link (1, 2)
    # pure tension 5 N: arm 1 pulls -x, arm 2 pulls +x
    W = np.array([[-5.0, 0.0, 0.0], [5.0, 0.0, 0.0]])
    assert np.allclose(rm.system_internal_forces(S, 0.0, W), [5.0, 0.0, 0.0], atol=1e-14)
    # equal and opposite moments +-1 with no force: a resultant-free "twist" of the tray
    W = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    w = rm.wrench_vector(S, W)
    assert np.allclose(rm.grasp_map(S, 0.0) @ w, 0)
    t = rm.system_internal_forces(S, 0.0, W)
    E, _ = rm.internal_map(S, 0.0)
    assert np.allclose(E @ t, w, atol=1e-14)            # exactly representable as internal
    # round trip through W for arbitrary wrenches
    rng = np.random.default_rng(1)
    w = rng.normal(size=6)
    Wm = rm.decomposition_matrix(S, 0.4)
    Gm, (Em, Ebm) = rm.grasp_map(S, 0.4), rm.internal_map(S, 0.4)
    assert np.allclose(Em @ (Ebm @ w) + np.linalg.pinv(Gm) @ (Gm @ w), w, atol=1e-12)
    assert np.allclose(np.linalg.solve(Wm, Wm @ w), w)


# ------------------------------------------------------------------ legacy layer as a special case
def _legacy_cases():
    P3 = rm.three_arm_params()
    P3['gravity'] = np.array([0.5, -9.81])
    P3['com'][:, 1, 1] = [0.05, -0.03, 0.02]
    P2 = rm.make_params(bases=[(0, 0), (1.5, 0)], l=[(0.9, 0.8), (1.0, 0.7)], m=[(6, 4), (7, 3)],
                        I=[(0.5, 0.25), (0.6, 0.15)],
                        com=[[(.45, 0), (.35, 0)], [(.5, 0), (.3, .05)]],
                        m_obj=2.0, I_obj=0.24, grasp_points=[(-0.45, 0), (0.45, 0)], k=300.0,
                        d=20.0, gravity=(1.3, -9.81))
    return [(P3, rm.PAPER_ELBOW_SIGNS, rm.paper_initial_configuration(P3)[6:]),
            (P2, (1, 1), np.array([0.75, 1.0, 0.0]))]


@pytest.mark.parametrize("case", [0, 1])
def test_general_layer_equals_legacy_for_two_link_point_grasps(case):
    P, signs, pose = _legacy_cases()[case]
    n = rm._n(P)
    rng = np.random.default_rng(31 + case)
    S = rm.params_from_legacy(P)
    worst = 0.0
    for k in range(4):
        twist = rng.normal(0, 0.5, 3)
        q, qd = rm.consistent_state(P, pose + rng.normal(0, 0.01, 3), twist, signs)
        q2, qd2 = rm.system_consistent_state(S, q[-3:], twist, elbow_signs=signs)
        dq = (q2 - q + np.pi) % (2 * np.pi) - np.pi            # same angles modulo 2 pi
        assert np.abs(dq).max() < 1e-12 and np.abs(qd2 - qd).max() < 1e-12
        if k % 2:
            q = q + rng.normal(0, 0.01, q.size)
            qd = qd + rng.normal(0, 0.1, q.size)
        M = rm.mass_matrix(S, q)
        checks = [(M, rm.mass_matrix_numeric(P, q)),
                  (rm.bias(S, q, qd), rm.bias_numeric(P, q, qd)),
                  (rm.grasp_residual(S, q), rm.gap(P, q)),
                  (rm.grasp_residual_jacobian(S, q), rm.gap_jacobian(P, q)),
                  (rm.grasp_residual_drift(S, q, qd), rm.gap_drift(P, q, qd)),
                  (rm.system_kinetic_energy(S, q, qd), rm.kinetic_energy(P, q, qd)),
                  (rm.system_potential_energy(S, q), rm.potential_energy(P, q))]
        for mode in ["R" * n, "F" * n, "RF" + "R" * (n - 2)]:
            g = tuple('rigid' if m == 'R' else 'flexible' for m in mode)
            tau, w = rng.normal(0, 20, 2 * n), rng.normal(0, 5, 3)
            qdd_o, f_o = rm.kkt_forward_dynamics(P, q, qd, tau, w, g)
            qdd_n, W_n = rm.forward_dynamics(S, q, qd, tau, w, mode)
            checks += [(qdd_n, qdd_o), (W_n[:, :2], f_o), (W_n[:, 2], np.zeros(n)),
                       (rm.system_energy(S, q, qd, mode), rm.total_energy(P, q, qd, g)),
                       (rm.flexible_wrenches(S, q, qd, mode)[:, :2],
                        rm.flexible_forces(P, q, qd, g)),
                       (rm.system_internal_forces(S, q[-1], W_n), rm.internal_forces(P, q, f_o))]
        ph = q[-1]
        checks += [(rm.grasp_map(S, ph), rm.grasp_matrix(P, ph)),
                   (rm.internal_map(S, ph)[0], rm.internal_force_map(P, ph)[0]),
                   (rm.internal_map(S, ph)[1], rm.internal_force_map(P, ph)[1]),
                   (rm.decomposition_matrix(S, ph), rm.grasp_decomposition_matrix(P, ph))]
        for new, old in checks:
            err = np.abs(np.asarray(new) - np.asarray(old)).max() / max(1.0, np.abs(old).max())
            worst = max(worst, err)
    assert worst < 1e-12, worst


@pytest.mark.parametrize("fname", ["three_arm.toml", "two_arm_bar.toml"])
def test_params_from_bundled_system_files_match_legacy(fname):
    path = os.path.join(SYSTEMS_DIR, fname)
    if not os.path.exists(path):
        pytest.skip(f"{fname} not bundled")
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    S = rm.params_from_system(data)
    arms = data['arms']
    P = rm.make_params(bases=[a['base'] for a in arms], l=[a['link_lengths'] for a in arms],
                       m=[a['link_masses'] for a in arms], I=[a['link_inertias'] for a in arms],
                       com=[a['com'] for a in arms], m_obj=data['object']['mass'],
                       I_obj=data['object']['inertia'],
                       grasp_points=[a['grasp']['point'] for a in arms],
                       k=[a['grasp']['stiffness'] for a in arms],
                       d=[a['grasp']['damping'] for a in arms], gravity=data.get('gravity', (0, 0)),
                       links=[(i - 1, j - 1) for i, j in
                              data.get('internal_forces', {}).get('links', [[1, 2]])])
    q, qd = rm.system_initial_state(S, twist=(0.1, 0.2, -0.3))
    assert np.abs(rm.constraints(S, q, "R" * len(arms))).max() < 1e-12
    rng = np.random.default_rng(0)
    tau, w = rng.normal(0, 20, 2 * len(arms)), rng.normal(0, 5, 3)
    for mode in ("R" * len(arms), "F" * len(arms)):
        g = tuple('rigid' if m == 'R' else 'flexible' for m in mode)
        qdd_o, f_o = rm.kkt_forward_dynamics(P, q, qd, tau, w, g)
        qdd_n, W_n = rm.forward_dynamics(S, q, qd, tau, w, mode)
        assert np.abs(qdd_n - qdd_o).max() < 1e-12 * max(1, np.abs(qdd_o).max())
        assert np.abs(W_n[:, :2] - f_o).max() < 1e-12 * max(1, np.abs(f_o).max())
    if fname == "three_arm.toml":           # the paper's corrected table (docs/errata.md)
        q_tab = rm.paper_initial_configuration(rm.three_arm_params())
        assert np.abs(q[-3:] - q_tab[-3:]).max() < 1e-3
