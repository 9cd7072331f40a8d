"""Independent pure-NumPy reference model of N planar serial arms holding one rigid object.

Written from the conventions in docs/errata.md and docs/model.md only, without SymPy/CasADi
or any import from the project, so that tests can cross-check the symbolically derived,
code-generated dynamics against it.  The module has two layers:

* the **legacy 2-link layer** (``make_params``, ``three_arm_params``, ``kkt_forward_dynamics``,
  ...):
  N 2-link arms, point grasps, no joint damping, parameters in a flat dict ``P``.  Kept unchanged
  so existing callers get the same numbers;
* the **general layer** (parameters ``S`` from ``params_from_system`` or ``params_from_legacy``):
  arms of any number n_i >= 2 of revolute links, gravity, viscous joint damping, rotor inertia,
  point or weld grasps, each rigid or flexible.  For 2-link point-grasp systems it reproduces the
  legacy layer to round-off (tests/test_reference_model_general.py; the legacy drift is a
  finite difference good to ~1e-13 |qd|^2, the general one is exact).

Conventions (general layer)
---------------------------
q = [theta_11..theta_1n1, theta_21..theta_2n2, ..., x, y, phi] (N = sum n_i + 3).  theta_i1 is
absolute from the world x axis, theta_ij (j >= 2) relative to link j-1, so the joint torque tau_ij
is exactly the generalized force on theta_ij and the absolute angle of link j is
psi_ij = theta_i1 + ... + theta_ij.  (x, y, phi) is the object's COM pose and the external
wrench (fx, fy, mz) at the COM (world frame) is exactly the generalized force on (x, y, phi).
Link j's COM is at (a, p) in link j's frame (a along the link from its proximal joint, p to the
left).  The end-effector is the distal tip of the last link.

Grasps.  Residual of arm i: r_i = [p_i - s_i] (point) or [p_i - s_i, psi_in - phi - angle_i]
(weld), p_i the tip, s_i = (x, y) + R(phi) g_i the grasp point.  All arms' residuals are stacked
in arm order (2 rows per point grasp, 3 per weld): the "grasp rows".  The grasp wrench of arm i
is (f_ix, f_iy, m_i), exerted by end-effector i ON THE OBJECT (world frame, force at s_i; m_i = 0
for a point grasp); the arm receives -f_i at its tip and -m_i on its last link.  The generalized
force of these wrenches is (J_s - J_p)^T f + (dphi/dq - dpsi/dq)^T m = -A_i^T w_i with
A_i = dr_i/dq, so a rigid grasp is a multiplier lam_i = w_i of the KKT system and a flexible grasp
adds Q -= A_i^T w_i with w_i = k r_i + d rdot_i (translational rows) and
m_i = k_rot e_i + d_rot edot_i (e_i = psi_in - phi - angle_i).

Method (ground truth = kinetic energy from link COM velocities and angular velocities)
--------------------------------------------------------------------------------------
* T(q, qd) = sum 0.5 m |v_com|^2 + 0.5 I omega^2 + 0.5 Ir thetadot^2 (+ object), the link
  velocities written directly from the chain (omega_j = cumulative joint rates).
* mass matrix: M = d^2 T / d qd^2, formed exactly as sum m Jv^T Jv + I Jw^T Jw + diag(Ir), the
  velocity Jacobians being the link velocities evaluated at qd = unit vectors (T is a quadratic
  form in qd, so this is exact, not an approximation).
* bias: c = Mdot qd - dT/dq + dV/dq (M qdd + c = Q), every derivative by complex step
  (h = 1e-20, round-off accuracy): Mdot qd = Im M(q + i h qd)/h @ qd.  V = gravity potential.
* damping: Q_damp = -b * thetadot (relative rates), separate from c.
* constraint Jacobian A = dr/dq by complex step on the residual.
* drift Adot qd: the residual RATE rdot(q, qd) is written independently from the chain velocities
  (tip velocity - grasp-point velocity, last-link rate - phidot); it is linear in qd and analytic
  in q, so Adot qd = d/ds rdot(q + s qd, qd) = Im rdot(q + i h qd, qd)/h exactly (round-off).
  The self-check verifies rdot(q, qd) = A(q) qd.
* forward dynamics: [[M, A_r^T], [A_r, 0]] [qdd; lam] = [Q - c; -Adot_r qd] (rigid rows only),
  Q = [tau; wrench] + Q_damp - A_f^T w_f.
* energy E = T + V_gravity + V_springs; power = tau . thetadot + wrench . (xd, yd, phid)
  - sum b thetadot^2 - sum_flexible (d |rdot_xy|^2 + d_rot edot^2), so that dE/dt = power.

Public functions of the general layer (S = parameter dict, see ``params_from_system``)
------------------------------------------------------------------------------------
Parameters / layout
    params_from_system(data) -> S         parsed system TOML dict -> S
    params_from_legacy(P, grasps=None, q0=None) -> S   legacy 2-link dict P -> S (point grasps)
    with_grasp_types(S, types) -> S        copy with grasp types replaced ('rigid'/'flexible')
    arm_slices(S) -> list of slices        joint coordinates of each arm in q
    n_coords(S) -> N;  n_joints(S);  n_grasp_rows(S) -> R (= 2n + n_weld)
    grasp_row_slices(S) -> list of slices  each arm's rows in the stacked residual (2 or 3)
    rigid_row_mask(S, types=None) -> bool (R,)
Kinematics (broadcast over leading dims of q, accept complex q)
    link_positions(S, q) -> list per arm of (..., n_i, 2) link COM positions
    link_velocities(S, q, qd) -> list per arm of ((..., n_i, 2) COM velocities, (..., n_i) omegas)
    tip_positions(S, q) -> (..., n, 2);  last_link_angles(S, q) -> (..., n)
    system_grasp_points(S, q) -> (..., n, 2)   s_i = (x, y) + R(phi) g_i
    grasp_residual(S, q) -> (..., R);  grasp_residual_rate(S, q, qd) -> (..., R)
    grasp_residual_jacobian(S, q) -> (R, N);  grasp_residual_drift(S, q, qd) -> (R,)
    constraints(S, q, types=None), constraints_jacobian(S, q, types=None),
    constraints_drift(S, q, qd, types=None)       the rigid rows of the above
    (the Jacobian, drift and everything below take a single 1-D state)
Dynamics
    mass_matrix(S, q) -> (N, N)           incl. rotor inertia
    bias(S, q, qd) -> (N,)                Coriolis/centrifugal + gravity, M qdd + c = Q
    damping_force(S, qd) -> (N,)          -b thetadot on the joints, 0 on the object
    flexible_wrenches(S, q, qd, types=None) -> (n, 3)   spring-damper wrench on the object (0 rigid)
    forward_dynamics(S, q, qd, tau, wrench=None, types=None) -> (qdd (N,), wrenches (n, 3))
    grasp_wrenches(S, q, qd, tau, wrench=None, types=None) -> (n, 3)
Energy
    system_kinetic_energy(S, q, qd), system_potential_energy(S, q) (gravity),
    system_spring_energy(S, q, types=None), system_energy(S, q, qd, types=None) (total),
    system_power(S, q, qd, tau, wrench=None, types=None)  dE/dt along the dynamics
Grasp statics
    wrench_vector(S, wrenches (n, 3)) -> w (2n + n_weld,)
    grasp_map(S, phi) -> G (3, len w);  internal_map(S, phi) -> (E, E_bar)
    decomposition_matrix(S, phi) -> W = [G; E_bar]
    system_internal_forces(S, phi, wrenches) -> E_bar w (tensions, then one moment per weld)
States
    system_consistent_state(S, pose, twist=(0, 0, 0), joints=None, joint_rates=None,
                            elbow_signs=None) -> (q, qd)
    system_initial_state(S, twist=(0, 0, 0)) -> (q, qd)
    elbow_signs_of(S, q) -> tuple of +-1
    closed_row_mask(S) -> bool (R,)       rows closed by system_consistent_state
"""
from itertools import combinations

import numpy as np

CS_H = 1e-20          # complex-step size
DRIFT_STEP = 1e-3     # |step in q| for the drift finite difference


# ----------------------------------------------------------------------------- helpers
def _rot(a, c):
    """R(a) @ c for angle array a (...,) and c (..., 2) -> (..., 2)."""
    ca, sa = np.cos(a), np.sin(a)
    return np.stack([ca * c[..., 0] - sa * c[..., 1], sa * c[..., 0] + ca * c[..., 1]], axis=-1)


def _perp(v):
    """Rotate by +90 deg: (x, y) -> (-y, x)."""
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


def _u(a):
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


def _n(P):
    return len(P['bases'])


def _split(P, q):
    n = _n(P)
    q = np.asarray(q)
    return q[..., 0:2 * n:2], q[..., 1:2 * n:2], q[..., 2 * n:2 * n + 2], q[..., 2 * n + 2]


def rigid_mask_of(grasps, n):
    if grasps is None:
        return np.ones(n, bool)
    return np.array([g == 'rigid' for g in grasps], bool)


# ----------------------------------------------------------------------------- kinematics
def link_com_positions(P, q):
    """World COM positions of the links, (..., n, 2 links, 2)."""
    th1, th2, _, _ = _split(P, q)
    b, l, c = np.asarray(P['bases']), np.asarray(P['l']), np.asarray(P['com'])
    r1 = b + _rot(th1, c[:, 0])
    r2 = b + l[:, 0, None] * _u(th1) + _rot(th1 + th2, c[:, 1])
    return np.stack([r1, r2], axis=-2)


def link_com_velocities(P, q, qd):
    """COM velocities (..., n, 2, 2) and angular velocities (..., n, 2) of the links."""
    th1, th2, _, _ = _split(P, q)
    w1, w2r, _, _ = _split(P, qd)
    w2 = w1 + w2r
    l, c = np.asarray(P['l']), np.asarray(P['com'])
    v1 = w1[..., None] * _perp(_rot(th1, c[:, 0]))
    v2 = (w1[..., None] * l[:, 0, None] * _perp(_u(th1))
          + w2[..., None] * _perp(_rot(th1 + th2, c[:, 1])))
    return np.stack([v1, v2], axis=-2), np.stack([w1, w2], axis=-1)


def end_effector(P, q):
    """Tips of link 2, (..., n, 2)."""
    th1, th2, _, _ = _split(P, q)
    b, l = np.asarray(P['bases']), np.asarray(P['l'])
    return b + l[:, 0, None] * _u(th1) + l[:, 1, None] * _u(th1 + th2)


def grasp_points(P, q):
    """World grasp points s_i = (x, y) + R(phi) g_i, (..., n, 2)."""
    _, _, xy, ph = _split(P, q)
    g = np.asarray(P['grasp_points'])
    return xy[..., None, :] + _rot(ph[..., None], g)


def gap(P, q):
    """p_i - s_i for every arm, flattened (..., 2n)."""
    d = end_effector(P, q) - grasp_points(P, q)
    return d.reshape(d.shape[:-2] + (-1,))


def phi(P, q, rigid_mask):
    """Constraint residual p_i - s_i of the rigid grasps, (..., 2 n_rigid)."""
    rows = np.repeat(np.asarray(rigid_mask, bool), 2)
    return gap(P, q)[..., rows]


# ----------------------------------------------------------------------------- energies
def kinetic_energy(P, q, qd):
    v, w = link_com_velocities(P, q, qd)
    m, I = np.asarray(P['m']), np.asarray(P['I'])
    qd = np.asarray(qd)
    n = _n(P)
    vo, wo = qd[..., 2 * n:2 * n + 2], qd[..., 2 * n + 2]
    # plain products (no conj) keep the function analytic for the complex step
    T = 0.5 * np.sum(m * np.sum(v * v, axis=-1), axis=(-1, -2))
    T = T + 0.5 * np.sum(I * w * w, axis=(-1, -2))
    return T + 0.5 * P['m_obj'] * np.sum(vo * vo, axis=-1) + 0.5 * P['I_obj'] * wo * wo


def potential_energy(P, q):
    """Gravity potential V = -sum m g . r_com (spring potential not included)."""
    gv = np.asarray(P['gravity'], float)
    r = link_com_positions(P, q)
    _, _, xy, _ = _split(P, q)
    V = -np.sum(np.asarray(P['m']) * (r @ gv), axis=(-1, -2))
    return V - P['m_obj'] * (xy @ gv)


def spring_energy(P, q, grasps):
    flex = ~rigid_mask_of(grasps, _n(P))
    d = end_effector(P, q) - grasp_points(P, q)
    return 0.5 * np.sum(np.asarray(P['k'])[flex] * np.sum(d[..., flex, :] ** 2, axis=-1), axis=-1)


def total_energy(P, q, qd, grasps=None):
    E = kinetic_energy(P, q, qd) + potential_energy(P, q)
    return E + (spring_energy(P, q, grasps) if grasps is not None else 0.0)


# ----------------------------------------------------------------------------- dynamics terms
def mass_matrix_numeric(P, q):
    """Exact extraction from the quadratic form T(q, .); works for complex q too."""
    N = np.shape(q)[-1]
    I = np.eye(N)
    Ta = kinetic_energy(P, q, I)                                   # (N,)
    Tab = kinetic_energy(P, q, I[:, None, :] + I[None, :, :])      # (N, N)
    M = Tab - Ta[:, None] - Ta[None, :]
    M[np.diag_indices(N)] = 2.0 * Ta
    return M


def _cs_grad(f, q):
    """Complex-step gradient of a scalar analytic function f(q)."""
    q = np.asarray(q, float)
    return np.imag(f(q + 1j * CS_H * np.eye(q.size))) / CS_H


def bias_numeric(P, q, qd):
    """c(q, qd) in M qdd + c = Q: Coriolis/centrifugal + gravity (complex step, ~1e-14 rel)."""
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    Mdot_qd = np.imag(mass_matrix_numeric(P, q + 1j * CS_H * qd)) / CS_H @ qd
    dTdq = _cs_grad(lambda Q: kinetic_energy(P, Q, qd), q)
    dVdq = _cs_grad(lambda Q: potential_energy(P, Q), q)
    return Mdot_qd - dTdq + dVdq


def gap_jacobian(P, q):
    """d(p_i - s_i)/dq for all arms, (2n, N), by complex step."""
    q = np.asarray(q, float)
    return (np.imag(gap(P, q + 1j * CS_H * np.eye(q.size))) / CS_H).T


def constraint_jacobian(P, q, rigid_mask):
    rows = np.repeat(np.asarray(rigid_mask, bool), 2)
    return gap_jacobian(P, q)[rows]


def gap_drift(P, q, qd):
    """Adot qd for all arms, (2n,): d/ds [A(q + s qd) qd] at s = 0 (see module docstring)."""
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    nv = np.linalg.norm(qd)
    if nv == 0.0:
        return np.zeros(2 * _n(P))
    h = DRIFT_STEP / nv
    s = np.array([-2.0, -1.0, 1.0, 2.0])[:, None] * h
    g = np.imag(gap(P, q + s * qd + 1j * CS_H * qd)) / CS_H        # A(q + s qd) qd, (4, 2n)
    return (g[0] - 8.0 * g[1] + 8.0 * g[2] - g[3]) / (12.0 * h)


def constraint_drift(P, q, qd, rigid_mask):
    return gap_drift(P, q, qd)[np.repeat(np.asarray(rigid_mask, bool), 2)]


def flexible_forces(P, q, qd, grasps):
    """Spring-damper force on the object for every arm ((n, 2); zero rows for rigid arms)."""
    n = _n(P)
    flex = ~rigid_mask_of(grasps, n)
    d = gap(P, q).reshape(n, 2)
    dd = (gap_jacobian(P, q) @ qd).reshape(n, 2)
    f = np.asarray(P['k'])[:, None] * d + np.asarray(P['d'])[:, None] * dd
    return np.where(flex[:, None], f, 0.0)


def kkt_forward_dynamics(P, q, qd, tau, wrench=None, grasps=None):
    """Full-coordinate Lagrange-multiplier forward dynamics.

    Solves [[M, A^T], [A, 0]] [qdd; lam] = [Q - c; -Adot qd] with A the rigid-grasp rows.
    A rigid grasp's object force f_i acts on the object at s_i and -f_i on the end-effector, i.e.
    generalized force (J_s - J_p)^T f_i = -A_i^T f_i, hence lam_i = f_i.  Flexible grasps enter Q
    the same way, Q += -A_i^T f_i with f_i = k_i gap_i + d_i gapdot_i.
    Returns qdd (N,) and grasp forces f (n, 2) (force of end-effector i on the object, world).
    """
    n = _n(P)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    N = q.size
    grasps = tuple(grasps) if grasps is not None else ('rigid',) * n
    rigid = rigid_mask_of(grasps, n)
    Q = np.zeros(N)
    Q[:2 * n] = np.ravel(tau)
    if wrench is not None:
        Q[2 * n:] += np.asarray(wrench, float)
    Aall = gap_jacobian(P, q)
    f = flexible_forces(P, q, qd, grasps)
    Q -= Aall.T @ f.ravel()
    M, c = mass_matrix_numeric(P, q), bias_numeric(P, q, qd)
    rows = np.repeat(rigid, 2)
    A = Aall[rows]
    m = A.shape[0]
    K = np.block([[M, A.T], [A, np.zeros((m, m))]])
    rhs = np.concatenate([Q - c, -gap_drift(P, q, qd)[rows]])
    sol = np.linalg.solve(K, rhs)
    f[rigid] = sol[N:].reshape(-1, 2)
    return sol[:N], f


# ----------------------------------------------------------------------------- grasp statics
def grasp_matrix(P, phi_angle):
    """G (3, 2n): G f = resultant wrench (fx, fy, mz) at the object COM."""
    r = _rot(np.asarray(phi_angle, float), np.asarray(P['grasp_points'], float))
    G = np.zeros((3, 2 * len(r)))
    for i, (rx, ry) in enumerate(r):
        G[:, 2 * i:2 * i + 2] = [[1.0, 0.0], [0.0, 1.0], [-ry, rx]]
    return G


def internal_force_map(P, phi_angle):
    """(E, E_bar): E (2n, n_links), column (i, j): -e_ij at grasp i, +e_ij at grasp j."""
    r = _rot(np.asarray(phi_angle, float), np.asarray(P['grasp_points'], float))
    links = P['links']
    E = np.zeros((2 * len(r), len(links)))
    for k, (i, j) in enumerate(links):
        e = (r[j] - r[i]) / np.linalg.norm(r[j] - r[i])
        E[2 * i:2 * i + 2, k] = -e
        E[2 * j:2 * j + 2, k] = e
    return E, np.linalg.solve(E.T @ E, E.T)


def internal_forces(P, q, f):
    """Tensions t = E_bar f (positive = tension)."""
    return internal_force_map(P, np.asarray(q)[-1])[1] @ np.ravel(f)


def grasp_decomposition_matrix(P, phi_angle):
    """W = [G; E_bar]."""
    return np.vstack([grasp_matrix(P, phi_angle), internal_force_map(P, phi_angle)[1]])


# ----------------------------------------------------------------------------- paper system
def make_params(bases, l, m, I, com, m_obj, I_obj, grasp_points, k, d, gravity=(0.0, 0.0),
                links=None):
    n = len(bases)
    return dict(bases=np.array(bases, float), l=np.array(l, float), m=np.array(m, float),
                I=np.array(I, float), com=np.array(com, float), m_obj=float(m_obj),
                I_obj=float(I_obj), grasp_points=np.array(grasp_points, float),
                k=np.array(k, float) * np.ones(n), d=np.array(d, float) * np.ones(n),
                gravity=np.array(gravity, float),
                links=list(links) if links is not None else list(combinations(range(n), 2)))


def three_arm_params():
    """The paper system of docs/errata.md (COM at mid-link, flexible k = 120, d = 50, no gravity)."""
    return make_params(bases=[(0, 0), (1.2, 0), (1.23, 2.8)], l=[(1, 1)] * 3, m=[(10, 8)] * 3,
                       I=[(1.5, 0.8)] * 3, com=[[(0.5, 0), (0.5, 0)]] * 3, m_obj=3.0, I_obj=0.5,
                       grasp_points=[(-0.3, 0), (0.3, 0), (0, 0.2)], k=120.0, d=50.0)


PAPER_ARM_ANGLES_DEG = np.array([[155.0, -125.0], [69.1, 108.6], [254.8, -31.4]])
PAPER_PHI_DEG = 5.0
PAPER_ELBOW_SIGNS = (-1, 1, -1)


def paper_initial_configuration(P=None):
    """q of the corrected table: the arm angles, phi = 5 deg, (x, y) = mean over arms of
    p_i - R(phi) g_i (the arms agree to ~0.6 mm because the table is rounded)."""
    P = three_arm_params() if P is None else P
    q = np.zeros(9)
    q[:6] = np.deg2rad(PAPER_ARM_ANGLES_DEG).ravel()
    q[8] = np.deg2rad(PAPER_PHI_DEG)
    centres = end_effector(P, q) - _rot(q[8], P['grasp_points'])
    q[6:8] = centres.mean(axis=0)
    return q


def consistent_state(P, pose, twist, elbow_signs):
    """(q, qd) with every end-effector exactly on its grasp point (closed-form 2-link IK;
    elbow sign = sign of sin th_i2) and qd_i = J_i^-1 (v_o + omega x r_i)."""
    n = _n(P)
    pose, twist = np.asarray(pose, float), np.asarray(twist, float)
    r = _rot(pose[2], np.asarray(P['grasp_points'], float))
    s = pose[:2] + r
    sd = twist[:2] + twist[2] * _perp(r)
    q, qd = np.zeros(2 * n + 3), np.zeros(2 * n + 3)
    q[2 * n:], qd[2 * n:] = pose, twist
    for i in range(n):
        l1, l2 = P['l'][i]
        dx, dy = s[i] - P['bases'][i]
        c2 = (dx * dx + dy * dy - l1 * l1 - l2 * l2) / (2 * l1 * l2)
        if abs(c2) > 1.0:
            raise ValueError(f"grasp point {i} out of reach of arm {i}")
        t2 = elbow_signs[i] * np.arccos(c2)
        t1 = np.arctan2(dy, dx) - np.arctan2(l2 * np.sin(t2), l1 + l2 * np.cos(t2))
        J = np.array([[-l1 * np.sin(t1) - l2 * np.sin(t1 + t2), -l2 * np.sin(t1 + t2)],
                      [l1 * np.cos(t1) + l2 * np.cos(t1 + t2), l2 * np.cos(t1 + t2)]])
        q[2 * i:2 * i + 2] = t1, t2
        qd[2 * i:2 * i + 2] = np.linalg.solve(J, sd[i])
    return q, qd


# =============================================================================================
# General layer: n-link arms, gravity, joint damping, rotor inertia, point/weld grasps
# =============================================================================================
GRASP_TYPES = ('rigid', 'flexible')
GRASP_KINDS = ('point', 'weld')


# ----------------------------------------------------------------------------- parameters
def _arm(name, base, l, m, I, com, b, Ir, tau_max, q0, grasp_point, gtype, kind, angle, k, d,
         k_rot, d_rot, independent):
    l = np.asarray(l, float)
    n = l.size
    return dict(name=name, base=np.asarray(base, float), l=l, m=np.asarray(m, float),
                I=np.asarray(I, float), com=np.asarray(com, float).reshape(n, 2),
                b=np.asarray(b, float) * np.ones(n), Ir=np.asarray(Ir, float) * np.ones(n),
                tau_max=np.asarray(tau_max, float) * np.ones(n), q0=np.asarray(q0, float),
                grasp_point=np.asarray(grasp_point, float), type=gtype, kind=kind,
                angle=float(angle), k=float(k), d=float(d), k_rot=float(k_rot),
                d_rot=float(d_rot), independent=tuple(int(j) for j in independent))


def _default_links(n):
    if n <= 3:
        return list(combinations(range(n), 2))
    return None


def params_from_system(data):
    """Build the general parameter dict ``S`` from a parsed system TOML dict.

    Parameters
    ----------
    data : dict
        The system file as parsed by ``tomllib``.  Fields used (the system-file contract, docs/model.md): ``name``,
        ``gravity = [gx, gy]`` (optional, default 0), ``[object] mass, inertia``,
        ``[initial] phi_deg, position`` (position optional), optional
        ``[internal_forces] links = [[i, j], ...]`` (1-based), and ``[[arms]]`` with ``base``,
        ``link_lengths``, ``link_masses``, ``link_inertias`` (centroidal), optional ``com``
        (default mid-link ``[l/2, 0]``), ``torque_limits``, ``initial_joints_deg``, optional
        ``joint_damping``, ``rotor_inertias`` (default 0), optional ``independent_joints``
        (1-based) and ``[arms.grasp]`` with ``point``, ``type`` ("rigid" | "flexible"),
        ``kind`` ("point" | "weld", default point), ``angle_deg`` (weld), ``stiffness``,
        ``damping``, ``rot_stiffness``, ``rot_damping``.

    Returns
    -------
    S : dict
        ``name``, ``arms`` (list of per-arm dicts with keys ``base, l, m, I, com, b, Ir, tau_max,
        q0`` (initial joints, rad), ``grasp_point, type, kind, angle`` (rad), ``k, d, k_rot,
        d_rot, independent`` (0-based joint indices)), ``m_obj, I_obj, gravity`` (2,),
        ``links`` (0-based pairs), ``phi0`` (rad) and ``position0`` ((2,) or None).

    Notes
    -----
    Every function reads ``S`` when called, so ``S`` may be edited in place (e.g.
    ``S['gravity'] = ...``, ``S['arms'][i]['com'][j, 1] = ...``, ``S['arms'][i]['type'] = ...``).

    Raises
    ------
    ValueError
        Inconsistent lengths, fewer than 2 links, unknown type/kind, a rigid weld on a 2-link
        arm, a bad ``independent_joints`` list, or 4+ arms without ``[internal_forces] links``.
    """
    errors = []
    arms = []
    for ia, a in enumerate(data['arms']):
        tag = f"arms[{ia}]"
        l = np.asarray(a['link_lengths'], float)
        n = l.size
        if n < 2:
            errors.append(f"{tag}.link_lengths: an arm needs at least 2 links")
        lists = dict(link_masses=a['link_masses'], link_inertias=a['link_inertias'],
                     torque_limits=a.get('torque_limits', [np.inf] * n),
                     initial_joints_deg=a['initial_joints_deg'],
                     joint_damping=a.get('joint_damping', [0.0] * n),
                     rotor_inertias=a.get('rotor_inertias', [0.0] * n))
        com = a.get('com', [[li / 2.0, 0.0] for li in l])
        for key, v in list(lists.items()) + [('com', com)]:
            if len(v) != n:
                errors.append(f"{tag}.{key}: length {len(v)} != {n} links")
        g = a['grasp']
        kind, gtype = g.get('kind', 'point'), g.get('type', 'rigid')
        if kind not in GRASP_KINDS:
            errors.append(f"{tag}.grasp.kind: {kind!r}")
        if gtype not in GRASP_TYPES:
            errors.append(f"{tag}.grasp.type: {gtype!r}")
        ncon = 3 if kind == 'weld' else 2
        if kind == 'weld' and gtype == 'rigid' and n < 3:
            errors.append(f"{tag}.grasp: a rigid weld needs at least 3 links")
        if 'independent_joints' in a:
            indep = [int(j) - 1 for j in a['independent_joints']]
        else:
            indep = list(range(max(n - ncon, 0)))
        if any(j < 0 or j >= n for j in indep) or len(set(indep)) != len(indep):
            errors.append(f"{tag}.independent_joints: out of range or repeated")
        elif len(indep) != max(n - ncon, 0):
            errors.append(f"{tag}.independent_joints: {len(indep)} given, {max(n - ncon, 0)} "
                          f"needed")
        for key in ('joint_damping', 'rotor_inertias', 'link_masses', 'link_inertias'):
            if np.any(np.asarray(lists[key], float) < 0):
                errors.append(f"{tag}.{key}: negative")
        for key in ('stiffness', 'damping', 'rot_stiffness', 'rot_damping'):
            if g.get(key, 0.0) < 0:
                errors.append(f"{tag}.grasp.{key}: negative")
        if kind == 'weld' and gtype == 'flexible' and 'rot_stiffness' not in g:
            errors.append(f"{tag}.grasp.rot_stiffness: required for a flexible weld")
        if errors:
            continue
        arms.append(_arm(a.get('name', f"arm{ia + 1}"), a['base'], l, lists['link_masses'],
                         lists['link_inertias'], com, lists['joint_damping'],
                         lists['rotor_inertias'], lists['torque_limits'],
                         np.deg2rad(np.asarray(lists['initial_joints_deg'], float)),
                         g['point'], gtype, kind, np.deg2rad(g.get('angle_deg', 0.0)),
                         g.get('stiffness', 0.0), g.get('damping', 0.0),
                         g.get('rot_stiffness', 0.0), g.get('rot_damping', 0.0), indep))
    n_arms = len(data['arms'])
    links = data.get('internal_forces', {}).get('links')
    if links is not None:
        links = [(int(i) - 1, int(j) - 1) for i, j in links]
        if n_arms >= 2 and len(links) != 2 * n_arms - 3:
            errors.append(f"internal_forces.links: {len(links)} given, {2 * n_arms - 3} needed")
    else:
        links = _default_links(n_arms)
        if links is None:
            errors.append("internal_forces.links: required with 4 or more arms")
    if errors:
        raise ValueError("; ".join(errors))
    ini = data.get('initial', {})
    pos = ini.get('position')
    return dict(name=data.get('name', ''), arms=arms, m_obj=float(data['object']['mass']),
                I_obj=float(data['object']['inertia']),
                gravity=np.asarray(data.get('gravity', (0.0, 0.0)), float), links=links,
                phi0=float(np.deg2rad(ini.get('phi_deg', 0.0))),
                position0=None if pos is None else np.asarray(pos, float))


def params_from_legacy(P, grasps=None, q0=None):
    """General parameters ``S`` equivalent to a legacy 2-link dict ``P`` (point grasps).

    The values are copied (later edits of ``P`` do not reach ``S``).  Without ``q0`` the initial
    joints are zero, so ``system_consistent_state`` needs ``elbow_signs`` (default +1).

    Parameters
    ----------
    P : dict
        Legacy parameters (``make_params``).
    grasps : sequence of {'rigid', 'flexible'}, optional
        Grasp types (default all rigid, as ``kkt_forward_dynamics``).
    q0 : array_like (2n + 3,), optional
        Legacy configuration whose joints become the initial joints (elbow branches).
    """
    n = _n(P)
    grasps = ('rigid',) * n if grasps is None else tuple(grasps)
    q0j = np.zeros(2 * n) if q0 is None else np.asarray(q0, float)[:2 * n]
    arms = [_arm(f"arm{i + 1}", P['bases'][i], P['l'][i], P['m'][i], P['I'][i], P['com'][i],
                 0.0, 0.0, np.inf, q0j[2 * i:2 * i + 2], P['grasp_points'][i], grasps[i],
                 'point', 0.0, P['k'][i], P['d'][i], 0.0, 0.0, ())
            for i in range(n)]
    return dict(name='legacy', arms=arms, m_obj=float(P['m_obj']), I_obj=float(P['I_obj']),
                gravity=np.asarray(P['gravity'], float), links=list(P['links']),
                phi0=0.0 if q0 is None else float(q0[-1]),
                position0=None if q0 is None else np.asarray(q0, float)[-3:-1])


def with_grasp_types(S, types):
    """Copy of ``S`` with the grasp types replaced (``types``: one 'rigid'/'flexible' per arm,
    or a string like 'RF')."""
    types = _types(S, types)
    out = dict(S)
    out['arms'] = [dict(a, type=t) for a, t in zip(S['arms'], types)]
    return out


def _types(S, types):
    if types is None:
        return tuple(a['type'] for a in S['arms'])
    if isinstance(types, str) and set(types) <= {'R', 'F'}:
        types = ['rigid' if t == 'R' else 'flexible' for t in types]
    types = tuple(types)
    if len(types) != len(S['arms']) or not set(types) <= set(GRASP_TYPES):
        raise ValueError(f"grasp types {types!r}")
    return types


def arm_slices(S):
    """Slices of each arm's joint coordinates in q."""
    out, o = [], 0
    for a in S['arms']:
        out.append(slice(o, o + a['l'].size))
        o += a['l'].size
    return out


def n_joints(S):
    return sum(a['l'].size for a in S['arms'])


def n_coords(S):
    return n_joints(S) + 3


def grasp_row_slices(S):
    """Slices of each arm's rows in the stacked grasp residual (2 for point, 3 for weld)."""
    out, o = [], 0
    for a in S['arms']:
        r = 3 if a['kind'] == 'weld' else 2
        out.append(slice(o, o + r))
        o += r
    return out


def n_grasp_rows(S):
    return sum(3 if a['kind'] == 'weld' else 2 for a in S['arms'])


def rigid_row_mask(S, types=None):
    """Boolean mask (R,) of the grasp rows that are rigid constraints."""
    types = _types(S, types)
    mask = np.zeros(n_grasp_rows(S), bool)
    for sl, t in zip(grasp_row_slices(S), types):
        mask[sl] = t == 'rigid'
    return mask


# ----------------------------------------------------------------------------- kinematics
def _chain(a, th):
    """Absolute link angles psi (..., n) and joint origins o (..., n + 1, 2), o_0 = base."""
    psi = np.cumsum(th, axis=-1)
    steps = a['l'][:, None] * _u(psi)                                   # (..., n, 2)
    base = np.broadcast_to(a['base'], psi.shape[:-1] + (1, 2))
    return psi, np.concatenate([base, base + np.cumsum(steps, axis=-2)], axis=-2)


def _chain_rates(a, th, thd):
    """Link angles psi (..., n), angular velocities omega (..., n) and joint-origin velocities
    od (..., n + 1, 2), od_0 = 0, od_{j+1} = od_j + omega_j l_j perp(u(psi_j))."""
    psi = np.cumsum(th, axis=-1)
    om = np.cumsum(thd, axis=-1)
    steps = om[..., None] * a['l'][:, None] * _perp(_u(psi))             # (..., n, 2)
    zero = np.zeros(steps.shape[:-2] + (1, 2))
    return psi, om, np.concatenate([zero, np.cumsum(steps, axis=-2)], axis=-2)


def _obj(q):
    return q[..., -3:-1], q[..., -1]


def link_positions(S, q):
    """World COM positions of every link, a list per arm of (..., n_i, 2)."""
    q = np.asarray(q)
    out = []
    for a, sl in zip(S['arms'], arm_slices(S)):
        psi, o = _chain(a, q[..., sl])
        out.append(o[..., :-1, :] + _rot(psi, a['com']))
    return out


def link_velocities(S, q, qd):
    """Link COM velocities and angular velocities, a list per arm of ((..., n_i, 2), (..., n_i)).

    Written directly from the chain: omega_j = sum_{k<=j} thetadot_k, the velocity of a point c
    (link frame) of link j is od_j + omega_j perp(R(psi_j) c), od_{j+1} = od_j
    + omega_j l_j perp(u(psi_j)).  Linear in qd; q and qd broadcast against each other.
    """
    q, qd = np.asarray(q), np.asarray(qd)
    out = []
    for a, sl in zip(S['arms'], arm_slices(S)):
        psi, om, od = _chain_rates(a, q[..., sl], qd[..., sl])
        out.append((od[..., :-1, :] + om[..., None] * _perp(_rot(psi, a['com'])), om))
    return out


def tip_positions(S, q):
    """End-effector (last-link tip) positions, (..., n, 2)."""
    q = np.asarray(q)
    return np.stack([_chain(a, q[..., sl])[1][..., -1, :]
                     for a, sl in zip(S['arms'], arm_slices(S))], axis=-2)


def last_link_angles(S, q):
    """Absolute angle psi_in of every arm's last link, (..., n)."""
    q = np.asarray(q)
    return np.stack([np.sum(q[..., sl], axis=-1) for sl in arm_slices(S)], axis=-1)


def system_grasp_points(S, q):
    """World grasp points s_i = (x, y) + R(phi) g_i, (..., n, 2)."""
    q = np.asarray(q)
    xy, ph = _obj(q)
    return np.stack([xy + _rot(ph, a['grasp_point']) for a in S['arms']], axis=-2)


def grasp_residual(S, q):
    """Stacked grasp residual r (..., R): per arm p_i - s_i, then psi_in - phi - angle_i for a
    weld (arm order)."""
    q = np.asarray(q)
    p, s = tip_positions(S, q), system_grasp_points(S, q)
    psi = last_link_angles(S, q)
    ph = q[..., -1]
    parts = []
    for i, a in enumerate(S['arms']):
        parts.append(p[..., i, :] - s[..., i, :])
        if a['kind'] == 'weld':
            parts.append((psi[..., i] - ph - a['angle'])[..., None])
    return np.concatenate(parts, axis=-1)


def grasp_residual_rate(S, q, qd):
    """d r / dt (..., R) written from the chain velocities (tip velocity - grasp-point velocity
    including the object's rotation; last-link rate - phidot).  Independent of the Jacobian."""
    q, qd = np.asarray(q), np.asarray(qd)
    _, ph = _obj(q)
    vo, phd = qd[..., -3:-1], qd[..., -1]
    parts = []
    for a, sl in zip(S['arms'], arm_slices(S)):
        _, om, od = _chain_rates(a, q[..., sl], qd[..., sl])
        sd = vo + phd[..., None] * _perp(_rot(ph, a['grasp_point']))
        parts.append(od[..., -1, :] - sd)
        if a['kind'] == 'weld':
            parts.append((om[..., -1] - phd)[..., None])
    return np.concatenate(parts, axis=-1)


def grasp_residual_jacobian(S, q):
    """A = d r / d q, (R, N), by complex step on ``grasp_residual``."""
    q = np.asarray(q, float)
    return (np.imag(grasp_residual(S, q + 1j * CS_H * np.eye(q.size))) / CS_H).T


def grasp_residual_drift(S, q, qd):
    """Adot qd (R,) = Im rdot(q + i h qd, qd) / h (exact: rdot is linear in qd, analytic in q)."""
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    return np.imag(grasp_residual_rate(S, q + 1j * CS_H * qd, qd)) / CS_H


def constraints(S, q, types=None):
    """Residual of the rigid grasp rows."""
    return grasp_residual(S, q)[..., rigid_row_mask(S, types)]


def constraints_jacobian(S, q, types=None):
    """Jacobian of the rigid grasp rows, (R_rigid, N)."""
    return grasp_residual_jacobian(S, q)[rigid_row_mask(S, types)]


def constraints_drift(S, q, qd, types=None):
    """Adot qd of the rigid grasp rows."""
    return grasp_residual_drift(S, q, qd)[rigid_row_mask(S, types)]


# ----------------------------------------------------------------------------- energies
def system_kinetic_energy(S, q, qd):
    """T(q, qd): links (translation + rotation), rotors 0.5 Ir thetadot^2, object."""
    qd = np.asarray(qd)
    T = 0.0
    for a, sl, (v, w) in zip(S['arms'], arm_slices(S), link_velocities(S, q, qd)):
        # plain products (no conj) keep T analytic in q for the complex step
        T = T + 0.5 * np.sum(a['m'] * np.sum(v * v, axis=-1) + a['I'] * w * w, axis=-1)
        T = T + 0.5 * np.sum(a['Ir'] * qd[..., sl] * qd[..., sl], axis=-1)
    vo, wo = qd[..., -3:-1], qd[..., -1]
    return T + 0.5 * S['m_obj'] * np.sum(vo * vo, axis=-1) + 0.5 * S['I_obj'] * wo * wo


def system_potential_energy(S, q):
    """Gravity potential V = -sum m g . r_com (links and object)."""
    gv = np.asarray(S['gravity'], float)
    q = np.asarray(q)
    V = -S['m_obj'] * (q[..., -3:-1] @ gv)
    for a, r in zip(S['arms'], link_positions(S, q)):
        V = V - np.sum(a['m'] * (r @ gv), axis=-1)
    return V


def system_spring_energy(S, q, types=None):
    """0.5 k |p - s|^2 (+ 0.5 k_rot e^2 for a weld) over the flexible grasps."""
    r = grasp_residual(S, q)
    V = 0.0
    for a, sl, t in zip(S['arms'], grasp_row_slices(S), _types(S, types)):
        if t != 'flexible':
            continue
        ri = r[..., sl]
        V = V + 0.5 * a['k'] * np.sum(ri[..., :2] ** 2, axis=-1)
        if a['kind'] == 'weld':
            V = V + 0.5 * a['k_rot'] * ri[..., 2] ** 2
    return V


def system_energy(S, q, qd, types=None):
    """Total energy: kinetic + gravity + flexible-grasp springs."""
    return (system_kinetic_energy(S, q, qd) + system_potential_energy(S, q)
            + system_spring_energy(S, q, types))


# ----------------------------------------------------------------------------- dynamics terms
def mass_matrix(S, q):
    """M(q) (N, N) = d^2 T / d qd^2, incl. rotor inertia; q 1-D, real or complex."""
    q = np.asarray(q)
    N = q.shape[-1]
    E = np.eye(N)
    M = np.zeros((N, N), dtype=np.result_type(q.dtype, float))
    for a, sl, (v, w) in zip(S['arms'], arm_slices(S), link_velocities(S, q, E)):
        # v (N, n_i, 2): column a of the COM velocity Jacobians; no conjugation (analytic)
        M = M + np.einsum('akx,bkx,k->ab', v, v, a['m']) + np.einsum('ak,bk,k->ab', w, w, a['I'])
        idx = np.arange(N)[sl]
        M[idx, idx] += a['Ir']
    M[N - 3, N - 3] += S['m_obj']
    M[N - 2, N - 2] += S['m_obj']
    M[N - 1, N - 1] += S['I_obj']
    return M


def bias(S, q, qd):
    """c(q, qd) in M qdd + c = Q: Coriolis/centrifugal + gravity (not damping).

    c = Mdot qd - dT/dq + dV/dq, all by complex step.
    """
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    E = 1j * CS_H * np.eye(q.size)
    Mdot_qd = np.imag(mass_matrix(S, q + 1j * CS_H * qd)) / CS_H @ qd
    dTdq = np.imag(system_kinetic_energy(S, q + E, qd)) / CS_H
    dVdq = np.imag(system_potential_energy(S, q + E)) / CS_H
    return Mdot_qd - dTdq + dVdq


def damping_force(S, qd):
    """Generalized joint-damping force (N,): -b_ij thetadot_ij on the joints, 0 on the object."""
    qd = np.asarray(qd, float)
    Q = np.zeros(qd.shape)
    for a, sl in zip(S['arms'], arm_slices(S)):
        Q[..., sl] = -a['b'] * qd[..., sl]
    return Q


def _flexible_row_wrench(S, q, qd, types):
    """Spring-damper wrench in grasp-row layout (R,), zero on rigid rows."""
    r = grasp_residual(S, q)
    rd = grasp_residual_rate(S, q, qd)
    w = np.zeros(r.shape)
    for a, sl, t in zip(S['arms'], grasp_row_slices(S), types):
        if t == 'flexible':
            kd = np.array([a['k'], a['k'], a['k_rot']])[:sl.stop - sl.start]
            dd = np.array([a['d'], a['d'], a['d_rot']])[:sl.stop - sl.start]
            w[sl] = kd * r[sl] + dd * rd[sl]
    return w


def _rows_to_wrenches(S, w):
    out = np.zeros((len(S['arms']), 3))
    for i, sl in enumerate(grasp_row_slices(S)):
        out[i, :sl.stop - sl.start] = w[sl]
    return out


def flexible_wrenches(S, q, qd, types=None):
    """Wrench (fx, fy, m) of every flexible grasp on the object, (n, 3); zero rows for rigid.

    f = k (p - s) + d (pdot - sdot); weld: m = k_rot (psi - phi - angle) + d_rot (psidot - phidot).
    """
    return _rows_to_wrenches(S, _flexible_row_wrench(S, np.asarray(q, float),
                                                     np.asarray(qd, float), _types(S, types)))


def forward_dynamics(S, q, qd, tau, wrench=None, types=None):
    """Full-coordinate Lagrange-multiplier (KKT) forward dynamics, mixed grasp kinds and types.

    Solves [[M, A_r^T], [A_r, 0]] [qdd; lam] = [Q - c; -Adot_r qd] with
    Q = [tau; wrench] - b thetadot - A_f^T w_f.

    Parameters
    ----------
    S : dict
        General parameters.
    q, qd : array_like (N,)
    tau : array_like (sum n_i,)
        Joint torques, arm order.
    wrench : array_like (3,), optional
        External wrench (fx, fy, mz) on the object at its COM, world frame.
    types : sequence or str, optional
        Grasp types overriding ``S`` ('rigid'/'flexible' per arm or e.g. 'RFR').

    Returns
    -------
    qdd : ndarray (N,)
    wrenches : ndarray (n, 3)
        Grasp wrench (fx, fy, m) that end-effector i exerts on the object (multipliers for rigid
        grasps, spring-damper for flexible ones; m = 0 for point grasps).
    """
    types = _types(S, types)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    N = q.size
    Q = np.zeros(N)
    Q[:N - 3] = np.ravel(tau)
    if wrench is not None:
        Q[N - 3:] += np.asarray(wrench, float)
    Q += damping_force(S, qd)
    Aall = grasp_residual_jacobian(S, q)
    wrows = _flexible_row_wrench(S, q, qd, types)
    Q -= Aall.T @ wrows
    M, c = mass_matrix(S, q), bias(S, q, qd)
    rig = rigid_row_mask(S, types)
    A = Aall[rig]
    m = A.shape[0]
    K = np.block([[M, A.T], [A, np.zeros((m, m))]])
    rhs = np.concatenate([Q - c, -grasp_residual_drift(S, q, qd)[rig]])
    sol = np.linalg.solve(K, rhs)
    wrows[rig] = sol[N:]
    return sol[:N], _rows_to_wrenches(S, wrows)


def grasp_wrenches(S, q, qd, tau, wrench=None, types=None):
    """Grasp wrenches (n, 3) (fx, fy, m) of the end-effectors on the object (see
    ``forward_dynamics``)."""
    return forward_dynamics(S, q, qd, tau, wrench, types)[1]


def system_power(S, q, qd, tau, wrench=None, types=None):
    """Power of torques, external wrench, joint dampers and grasp dampers (= dE/dt).

    tau . thetadot + wrench . (xd, yd, phid) - sum b thetadot^2
    - sum_flexible (d |pdot - sdot|^2 + d_rot (psidot - phidot)^2).  Rigid grasps do no work.
    """
    types = _types(S, types)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    P = np.ravel(tau) @ qd[:-3] + damping_force(S, qd) @ qd
    if wrench is not None:
        P += np.asarray(wrench, float) @ qd[-3:]
    rd = grasp_residual_rate(S, q, qd)
    for a, sl, t in zip(S['arms'], grasp_row_slices(S), types):
        if t == 'flexible':
            P -= a['d'] * (rd[sl][0] ** 2 + rd[sl][1] ** 2)
            if a['kind'] == 'weld':
                P -= a['d_rot'] * rd[sl][2] ** 2
    return P


# ----------------------------------------------------------------------------- grasp statics
def wrench_vector(S, wrenches):
    """Stack grasp wrenches (n, 3) into w: [f_ix, f_iy] per point grasp, [f_ix, f_iy, m_i] per
    weld, arm order (length 2n + n_weld)."""
    wrenches = np.asarray(wrenches, float)
    return np.concatenate([wrenches[i, :3 if a['kind'] == 'weld' else 2]
                           for i, a in enumerate(S['arms'])])


def grasp_map(S, phi_angle):
    """G (3, 2n + n_weld): G w = resultant wrench (fx, fy, mz) at the object COM.

    Force columns [I2; (r_i x .)] with r_i = R(phi) g_i; a weld's moment column is (0, 0, 1).
    """
    G = np.zeros((3, n_grasp_rows(S)))
    for a, sl in zip(S['arms'], grasp_row_slices(S)):
        rx, ry = _rot(np.asarray(phi_angle, float), a['grasp_point'])
        G[:, sl.start:sl.start + 2] = [[1.0, 0.0], [0.0, 1.0], [-ry, rx]]
        if a['kind'] == 'weld':
            G[:, sl.start + 2] = [0.0, 0.0, 1.0]
    return G


def internal_map(S, phi_angle):
    """(E, E_bar) of the internal wrenches.

    E (len w, 2n - 3 + n_weld): first the virtual-link columns (link (i, j), e_ij the unit vector
    from grasp point i to j: -e_ij in arm i's force rows, +e_ij in arm j's), then one column per
    weld k: +1 in its moment row and -G_f^+ e_3 in the force rows, G_f = G with its moment
    columns zeroed, G_f^+ = G_f^T (G_f G_f^T)^-1.  G E = 0; E_bar = (E^T E)^-1 E^T.
    """
    n = len(S['arms'])
    if n < 2:
        raise ValueError("internal forces need at least two grasps")
    rs = grasp_row_slices(S)
    r = np.array([_rot(np.asarray(phi_angle, float), a['grasp_point']) for a in S['arms']])
    welds = [i for i, a in enumerate(S['arms']) if a['kind'] == 'weld']
    E = np.zeros((n_grasp_rows(S), len(S['links']) + len(welds)))
    for c, (i, j) in enumerate(S['links']):
        e = (r[j] - r[i]) / np.linalg.norm(r[j] - r[i])
        E[rs[i].start:rs[i].start + 2, c] = -e
        E[rs[j].start:rs[j].start + 2, c] = e
    if welds:
        G = grasp_map(S, phi_angle)
        Gf = G.copy()
        for i in welds:
            Gf[:, rs[i].start + 2] = 0.0
        f_unit = Gf.T @ np.linalg.solve(Gf @ Gf.T, np.array([0.0, 0.0, 1.0]))
        for c, i in enumerate(welds, start=len(S['links'])):
            E[:, c] = -f_unit
            E[rs[i].start + 2, c] = 1.0
    return E, np.linalg.solve(E.T @ E, E.T)


def decomposition_matrix(S, phi_angle):
    """W = [G; E_bar], square (2n + n_weld) and invertible."""
    return np.vstack([grasp_map(S, phi_angle), internal_map(S, phi_angle)[1]])


def system_internal_forces(S, phi_angle, wrenches):
    """Internal forces E_bar w: virtual-link tensions (positive = tension), then one internal
    moment per weld (arm order).  ``wrenches`` (n, 3) as returned by ``forward_dynamics``."""
    return internal_map(S, phi_angle)[1] @ wrench_vector(S, wrenches)


# ----------------------------------------------------------------------------- states
def _n_state_constraints(a):
    return 3 if (a['kind'] == 'weld' and a['l'].size >= 3) else 2


def closed_row_mask(S):
    """Boolean mask (R,) of the grasp rows that ``system_consistent_state`` closes: all rows
    except the angle row of a (flexible) weld on a 2-link arm."""
    mask = np.ones(n_grasp_rows(S), bool)
    for a, sl in zip(S['arms'], grasp_row_slices(S)):
        mask[sl.start + _n_state_constraints(a):sl.stop] = False
    return mask


def _dependent(a):
    n = a['l'].size
    return [j for j in range(n) if j not in a['independent']]


def _two_r_vectors(a, th, j, k, nlinks):
    """For the sub-chain of links 0..nlinks-1 with unknown joints j < k (others from th):
    alpha (absolute angle before joint j), vectors a_v, b_v and offset gamma with
    tip - o_j = R(alpha + theta_j) [a_v + R(gamma + theta_k) b_v]."""
    l = a['l']
    alpha = np.sum(th[:j])
    av, c = np.zeros(2), 0.0
    for m in range(j, k):
        if m > j:
            c += th[m]
        av += l[m] * _u(c)
    gamma = np.sum(th[j + 1:k])
    bv, d = np.zeros(2), 0.0
    for m in range(k, nlinks):
        if m > k:
            d += th[m]
        bv += l[m] * _u(d)
    return alpha, av, bv, gamma


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _state_plan(a):
    """(dependent joints used for the 2R solve (j, k), number of links of that sub-chain,
    weld joint m or None)."""
    dep = _dependent(a)
    n = a['l'].size
    if _n_state_constraints(a) == 3:
        j, k, m = dep[:3]
        return (j, k), m, m
    j, k = dep[:2]
    return (j, k), n, None


def _elbow_sign(a, th):
    (j, k), nl, _ = _state_plan(a)
    _, av, bv, gamma = _two_r_vectors(a, th, j, k, nl)
    s = _cross(av, _rot(gamma + th[k], bv))
    return 1.0 if s >= 0 else -1.0


def elbow_signs_of(S, q):
    """Elbow branch of every arm at q: sign of a x R(gamma + theta_k) b for the two joints solved
    by the 2R inverse kinematics (for a 2-link arm: sign of sin theta_i2, as the legacy layer)."""
    q = np.asarray(q, float)
    return tuple(_elbow_sign(a, q[sl]) for a, sl in zip(S['arms'], arm_slices(S)))


def _solve_2r(a, th, j, k, nl, target, sign, arm_index):
    alpha, av, bv, gamma = _two_r_vectors(a, th, j, k, nl)
    o_j = a['base'] + sum((a['l'][m] * _u(np.sum(th[:m + 1])) for m in range(j)), np.zeros(2))
    dvec = np.asarray(target, float) - o_j
    na, nb = np.linalg.norm(av), np.linalg.norm(bv)
    ce = (dvec @ dvec - na * na - nb * nb) / (2 * na * nb)
    if abs(ce) > 1.0:
        raise ValueError(f"arm {arm_index + 1}: grasp out of reach (joints {j + 1}, {k + 1})")
    eta = sign * np.arccos(ce)
    th = th.copy()
    th[k] = eta - np.arctan2(bv[1], bv[0]) + np.arctan2(av[1], av[0]) - gamma
    wv = av + _rot(gamma + th[k], bv)
    beta = np.arctan2(dvec[1], dvec[0]) - np.arctan2(wv[1], wv[0])
    th[j] = beta - alpha
    return th


def system_consistent_state(S, pose, twist=(0.0, 0.0, 0.0), joints=None, joint_rates=None,
                            elbow_signs=None, newton_iterations=4):
    """A state (q, qd) in which every grasp (rigid or flexible) is exactly closed.

    Parameters
    ----------
    S : dict
    pose, twist : array_like (3,)
        Object (x, y, phi) and (xd, yd, phid).
    joints, joint_rates : sequence per arm of array_like, optional
        Values (rad, rad/s) of each arm's independent joints, in the order of
        ``S['arms'][i]['independent']`` (0-based; from ``independent_joints``).  Default: the
        initial joints of the system file, and zero rates.
    elbow_signs : sequence of +-1, optional
        Branch of every arm's 2R solve (see ``elbow_signs_of``); default the branch of the
        initial joints.
    newton_iterations : int
        Newton polishing steps on the arm's residual after the closed-form solve.

    Returns
    -------
    q, qd : ndarray (N,)

    Notes
    -----
    Point grasp: the two dependent joints j < k are found in closed form: with the others fixed,
    tip - o_j = R(alpha + theta_j) [a + R(gamma + theta_k) b], a 2R problem with link vectors a, b.
    Weld (n_i >= 3): the absolute angle of the link of the last dependent joint m follows from
    psi_in = phi + angle_i, so joint m's position is known; the two other dependent joints
    place it (2R), then theta_m closes the angle.  A flexible weld on a 2-link arm only closes the
    point.  Each recovered joint is taken as the 2 pi representative nearest its initial
    (table) value.  Newton steps on the residual (complex-step Jacobian over the dependent
    joints) then polish to round-off.  Rates: A_D thetadot_D = -(A_I thetadot_I + A_obj twist).
    """
    pose, twist = np.asarray(pose, float), np.asarray(twist, float)
    N = n_coords(S)
    q, qd = np.zeros(N), np.zeros(N)
    q[-3:], qd[-3:] = pose, twist
    s = system_grasp_points(S, q)
    slices = arm_slices(S)
    rows = grasp_row_slices(S)
    for i, (a, sl) in enumerate(zip(S['arms'], slices)):
        th = a['q0'].astype(float).copy()
        ind = list(a['independent'])
        if joints is not None:
            th[ind] = np.asarray(joints[i], float)
        if joint_rates is not None:
            qd[np.arange(N)[sl][ind]] = np.asarray(joint_rates[i], float)
        sign = _elbow_sign(a, th) if elbow_signs is None else float(elbow_signs[i])
        (j, k), nl, m = _state_plan(a)
        if m is None:
            th = _solve_2r(a, th, j, k, nl, s[i], sign, i)
            dep = [j, k]
        else:
            psi_n = pose[2] + a['angle']
            psi_m = psi_n - np.sum(th[m + 1:])
            o_m = s[i] - sum((a['l'][p] * _u(psi_m + np.sum(th[m + 1:p + 1]))
                              for p in range(m, a['l'].size)), np.zeros(2))
            th = _solve_2r(a, th, j, k, nl, o_m, sign, i)
            th[m] = psi_m - np.sum(th[:m])
            dep = [j, k, m]
        # each recovered joint: the 2 pi representative nearest the initial (table) value
        th[dep] = a['q0'][dep] + (th[dep] - a['q0'][dep] + np.pi) % (2 * np.pi) - np.pi
        q[sl] = th
        # Newton polish on this arm's closing rows
        cols = np.arange(N)[sl][dep]
        nr = len(dep)
        rr = np.arange(rows[i].start, rows[i].start + nr)
        for _ in range(newton_iterations):
            res = grasp_residual(S, q)[rr]
            if np.abs(res).max() == 0.0:
                break
            J = grasp_residual_jacobian(S, q)[np.ix_(rr, cols)]
            q[cols] -= np.linalg.solve(J, res)
    A = grasp_residual_jacobian(S, q)
    for i, (a, sl) in enumerate(zip(S['arms'], slices)):
        dep = _dependent(a)[:_n_state_constraints(a)]
        cols = np.arange(N)[sl][dep]
        rr = np.arange(rows[i].start, rows[i].start + len(dep))
        JD = A[np.ix_(rr, cols)]
        if np.linalg.cond(JD) > 1e10:
            raise ValueError(f"arm {i + 1}: singular sub-chain at joints {[c + 1 for c in dep]}")
        qd[cols] = 0.0
        qd[cols] = -np.linalg.solve(JD, A[rr] @ qd)
    return q, qd


def system_initial_state(S, twist=(0.0, 0.0, 0.0)):
    """Consistent state at the system file's initial configuration: phi = phi_deg, position =
    ``[initial] position`` or else the mean over arms of p_i - R(phi) g_i at the initial joints;
    independent joints at their initial values."""
    N = n_coords(S)
    q = np.zeros(N)
    for a, sl in zip(S['arms'], arm_slices(S)):
        q[sl] = a['q0']
    q[-1] = S['phi0']
    if S.get('position0') is not None:
        q[-3:-1] = S['position0']
    else:
        q[-3:-1] = np.mean(tip_positions(S, q) - np.array([_rot(q[-1], a['grasp_point'])
                                                           for a in S['arms']]), axis=0)
    return system_consistent_state(S, q[-3:], twist)
