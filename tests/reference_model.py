"""Independent pure-NumPy reference model of N planar 2-link arms holding one rigid object.

Written from the conventions in /work/shared/paper/NOTES.md only, without SymPy/CasADi or any
import from the project, so that tests can cross-check the symbolically derived, code-generated
dynamics against it.

Coordinates q = [th_11, th_12, ..., th_n1, th_n2, x, y, phi] (N = 2n + 3): th_i1 absolute from the
world x axis, th_i2 relative to link 1; (x, y, phi) is the object's COM pose.  Because th_i2 is
relative, the joint torques (tau_i1, tau_i2) are exactly the generalized forces on (th_i1, th_i2);
the external wrench (fx, fy, mz) at the COM is exactly the generalized force on (x, y, phi).

Ground truth: the kinetic energy is computed directly from the link COM velocities and angular
velocities.  Everything else is derived from it numerically:

* mass matrix   : exact quadratic-form extraction M_ab = T(e_a+e_b) - T(e_a) - T(e_b)
                  (exact up to round-off, ~1e-15 relative).
* bias c(q, qd) : c = Mdot qd - dT/dq + dV/dq, every derivative by complex step (h = 1e-20),
                  accurate to round-off (~1e-14 relative); Mdot qd = Im M(q + i h qd) / h.
* constraint Jacobian A : complex step on the gap p_i - s_i (round-off accuracy).
* drift Adot qd : 4th-order central difference in s of g(s) = A(q + s qd) qd, where g itself is
                  the complex step Im gap(q + s qd + i h qd) / h; the step is |s qd| = 1e-3, so
                  the error is ~1e-12 * |qd|^2 (truncation ~1e-13, round-off ~1e-13).
All kinematic functions broadcast over leading dimensions of q (and qd) and accept complex q.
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
    """The paper system of NOTES.md (COM at mid-link, flexible k = 120, d = 50, no gravity)."""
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
