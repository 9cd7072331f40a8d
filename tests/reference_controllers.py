"""Pure-NumPy reference prototype of the three cooperative-manipulation controllers of
docs/controllers.md: MIC (with open-loop / P / PI internal-force tuning), AOC and OIC, plus a tiny
RK4 closed-loop simulator on reference_model.kkt_forward_dynamics with a zero-order-hold
controller.

Written from docs/controllers.md and docs/errata.md only; nothing is imported from the
project.  The controllers use their own closed-form 2-link arm model (arm_terms); the plant is the
independent numeric model of reference_model.py, so a test of "exact model" behaviour is a real
cross-check of two implementations.

Conventions (docs/errata.md): q = (th_11, th_12, ..., th_n1, th_n2, x, y, phi); th_i1 absolute, th_i2
relative; grasp force f_i = force of end-effector i ON the object (world frame, at the grasp
point); arm:  H_i qdd_i + C_i = tau_i - J_i^T f_i;  object:  M_o zdd + b_o = w + sum_i G_i f_i.
Errors are  e = x_des - x  (desired minus actual), as in the paper's Eq. 21-22.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import reference_model as rm


# ----------------------------------------------------------------------------- small helpers
def rot(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


def perp(v):
    """+90 deg rotation: (x, y) -> (-y, x);  omega x r  in the plane is  omega * perp(r)."""
    return np.array([-v[1], v[0]])


def n_arms(P):
    return len(P['bases'])


# ----------------------------------------------------------------------------- gains
def make_gains(m_des, Kd, Kp, rho=None, P=None):
    """The designated impedance.

    Translational gains (m_des, Kd, Kp) are the paper's scalars, used on x and y of the object
    and on both axes of every end-effector.  The rotational counterparts are the translational
    ones times rho^2 (one common length scale):

        M_des = diag(m, m, m rho^2),  Kd = diag(kd, kd, kd rho^2),  Kp = diag(kp, kp, kp rho^2)

    rho defaults to the object's radius of gyration sqrt(I_o / m_o) (M_des is then a scalar
    multiple of M_o).  A common factor keeps the natural frequency and damping ratio of the
    rotation equal to the translational ones, which is what makes MIC's per-end-effector
    impedance consistent with the object's to first order (docs/controllers.md, section 1.5).
    """
    if rho is None:
        if P is None:
            raise ValueError("rho or P (for the radius of gyration) is required")
        rho = float(np.sqrt(P['I_obj'] / P['m_obj']))
    for name, v in (('m_des', m_des), ('Kd', Kd), ('Kp', Kp), ('rho', rho)):
        if not np.isfinite(v) or v < 0 or (name in ('m_des', 'rho') and v == 0):
            raise ValueError(f"gain {name} must be positive (got {v})")
    s = np.array([1.0, 1.0, rho * rho])
    return dict(m_des=float(m_des), Kd=float(Kd), Kp=float(Kp), rho=float(rho),
                M3=m_des * s, D3=Kd * s, K3=Kp * s)


# ----------------------------------------------------------------------------- arm model
def arm_terms(P, i, qi, qdi):
    """Closed-form model of arm i (controller side): dict with
    H (2x2), C (2,) incl. gravity, J (2x2), Jdqd = Jdot qd (2,), p (2,) end-effector, pd (2,)."""
    l1, l2 = P['l'][i]
    m1, m2 = P['m'][i]
    I1, I2 = P['I'][i]
    (a1, b1), (a2, b2) = P['com'][i]
    g = np.asarray(P['gravity'], float)
    t1, t2 = qi
    w1, w2 = qdi
    c1, s1, c12, s12 = np.cos(t1), np.sin(t1), np.cos(t1 + t2), np.sin(t1 + t2)
    c2, s2 = np.cos(t2), np.sin(t2)
    cc1, cc2 = a1 * a1 + b1 * b1, a2 * a2 + b2 * b2
    h = l1 * (a2 * c2 - b2 * s2)
    hp = -l1 * (a2 * s2 + b2 * c2)                       # dh/dtheta2
    H = np.array([[I1 + m1 * cc1 + I2 + m2 * (l1 * l1 + cc2 + 2 * h), I2 + m2 * (cc2 + h)],
                  [I2 + m2 * (cc2 + h), I2 + m2 * cc2]])
    C = np.array([m2 * hp * (2 * w1 * w2 + w2 * w2), -m2 * hp * w1 * w1])
    # gravity: V = -g . (m1 r1 + m2 r2),  dV/dth = -g . (m1 dr1/dth + m2 dr2/dth)
    R1c, R12c = rot(t1) @ np.array([a1, b1]), rot(t1 + t2) @ np.array([a2, b2])
    dr1 = perp(R1c)
    dr2_1 = l1 * np.array([-s1, c1]) + perp(R12c)
    dr2_2 = perp(R12c)
    C = C + np.array([-g @ (m1 * dr1 + m2 * dr2_1), -g @ (m2 * dr2_2)])
    J = np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])
    Jdqd = -l1 * w1 * w1 * np.array([c1, s1]) - l2 * (w1 + w2) ** 2 * np.array([c12, s12])
    p = np.asarray(P['bases'][i], float) + l1 * np.array([c1, s1]) + l2 * np.array([c12, s12])
    return dict(H=H, C=C, J=J, Jdqd=Jdqd, p=p, pd=J @ qdi)


def task_space_terms(A):
    """Lambda = J^-T H J^-1 and mu = J^-T C - Lambda Jdot qd (task-space arm:  Lambda pdd + mu = J^-T tau - f)."""
    Jinv = np.linalg.inv(A['J'])
    Lam = Jinv.T @ A['H'] @ Jinv
    mu = Jinv.T @ A['C'] - Lam @ A['Jdqd']
    return Lam, mu


# ----------------------------------------------------------------------------- object / grasp statics
def object_mass(P):
    return np.diag([P['m_obj'], P['m_obj'], P['I_obj']])


def object_bias(P):
    """b_o in  M_o zdd + b_o = w + G f :  gravity on the object, b_o = -(m_o g, 0)."""
    g = np.asarray(P['gravity'], float)
    return -np.array([P['m_obj'] * g[0], P['m_obj'] * g[1], 0.0])


def grasp_offsets(P, phi):
    return (rot(phi) @ np.asarray(P['grasp_points'], float).T).T        # r_i = R(phi) g_i, (n, 2)


def grasp_blocks(P, phi):
    """G_i (3x2) per arm and G (3 x 2n)."""
    r = grasp_offsets(P, phi)
    Gi = [np.array([[1.0, 0.0], [0.0, 1.0], [-ri[1], ri[0]]]) for ri in r]
    return Gi, np.hstack(Gi)


def internal_maps(P, phi):
    """E (2n x L), E_bar = (E^T E)^-1 E^T, G^+ = G^T (G G^T)^-1, W = [G; E_bar], W^-1 = [G^+, E]."""
    r = grasp_offsets(P, phi)
    n = len(r)
    links = P['links']
    E = np.zeros((2 * n, len(links)))
    for k, (i, j) in enumerate(links):
        e = (r[j] - r[i]) / np.linalg.norm(r[j] - r[i])
        E[2 * i:2 * i + 2, k] = -e
        E[2 * j:2 * j + 2, k] = e
    Ebar = np.linalg.solve(E.T @ E, E.T)
    _, G = grasp_blocks(P, phi)
    Gp = G.T @ np.linalg.inv(G @ G.T)
    return dict(E=E, Ebar=Ebar, G=G, Gplus=Gp, W=np.vstack([G, Ebar]), Winv=np.hstack([Gp, E]))


# ----------------------------------------------------------------------------- desired motion
def ee_desired(P, des):
    """End-effector desired paths derived from the object's (one rigid body carrying g_i):
    p_des_i = x_des + R(phi_des) g_i,  pd = v_des + w_des perp(r),  pdd = a_des + wd_des perp(r) - w_des^2 r."""
    x, xd, xdd = (np.asarray(a, float) for a in des)
    r = grasp_offsets(P, x[2])
    p = x[:2] + r
    pd = xd[:2] + xd[2] * np.array([perp(ri) for ri in r])
    pdd = xdd[:2] + xdd[2] * np.array([perp(ri) for ri in r]) - xd[2] ** 2 * r
    return p, pd, pdd


def object_command(q, qd, F_c, des, gains):
    """Object impedance:  xdd_cmd = xdd_des + M_des^-1 (Kd ed + Kp e + F_c),  e = x_des - x.
    With xdd = xdd_cmd:  M_des e'' + Kd e' + Kp e = -F_c  (equivalently (x - x_des) obeys  = +F_c)."""
    x, xd = np.asarray(q)[-3:], np.asarray(qd)[-3:]
    x_des, xd_des, xdd_des = (np.asarray(a, float) for a in des)
    e, ed = x_des - x, xd_des - xd
    return xdd_des + (gains['D3'] * ed + gains['K3'] * e + np.asarray(F_c, float)) / gains['M3']


def required_wrench(P, xdd_cmd, F_c, w_known=None):
    """Resultant wrench the grasp forces must supply:  F_req = M_o xdd_cmd + b_o - F_c - w_known."""
    w = np.zeros(3) if w_known is None else np.asarray(w_known, float)
    return object_mass(P) @ xdd_cmd + object_bias(P) - np.asarray(F_c, float) - w


# ----------------------------------------------------------------------------- internal-force tuning
@dataclass
class ForceTuning:
    """Internal-force set point shaping, t_cmd from t_des and the measured tensions.

    mode 'open':  t_cmd = t_des                                   (paper Eq. 27, Fig. 2)
    mode 'P'   :  t_cmd = t_des + K_P (t_des - t_meas)            (paper Fig. 3)
    mode 'PI'  :  t_cmd = t_des + K_P e_t + K_I * integral(e_t dt), e_t = t_des - t_meas
    The integral is advanced by one control period dt per call (rectangle rule, state in
    `integral`); the controller must be called exactly once per period.
    """
    mode: str = 'open'
    K_P: float = 0.0
    K_I: float = 0.0
    integral: np.ndarray | None = field(default=None)

    def __post_init__(self):
        if self.mode not in ('open', 'P', 'PI'):
            raise ValueError(f"unknown internal-force mode {self.mode!r}")
        if self.K_P < 0 or self.K_I < 0:
            raise ValueError("internal-force gains must be >= 0")

    def command(self, t_des, t_meas, dt):
        t_des = np.asarray(t_des, float)
        if self.mode == 'open':
            return t_des.copy()
        e = t_des - np.asarray(t_meas, float)
        t_cmd = t_des + self.K_P * e
        if self.mode == 'PI':
            if self.integral is None:
                self.integral = np.zeros_like(t_des)
            self.integral = self.integral + e * dt
            t_cmd = t_cmd + self.K_I * self.integral
        return t_cmd


def _tension_command(P, phi, t_des, f_meas, tuning, dt):
    maps = internal_maps(P, phi)
    t_meas = None if f_meas is None else maps['Ebar'] @ np.ravel(f_meas)
    if tuning is None or tuning.mode == 'open':
        t_cmd = np.asarray(t_des, float).copy()
    else:
        if t_meas is None:
            raise ValueError("closed-loop internal-force tuning needs f_meas")
        t_cmd = tuning.command(t_des, t_meas, dt)
    return maps, t_meas, t_cmd


# ----------------------------------------------------------------------------- the laws
def mic_torques(P, q, qd, F_c, des, gains, t_des, f_meas=None, tuning=None, dt=1e-3,
                w_known=None, return_info=False):
    """Multiple Impedance Control (docs/controllers.md section 1).

    Object:   xdd_cmd = xdd_des + M_des^-1 (Kd ed + Kp e + F_c);  F_req = M_o xdd_cmd + b_o - F_c - w
              F_des = W^-1 [F_req; t_cmd]  (= G^+ F_req + E t_cmd)
    Arm i:    a_i = pdd_des_i + (Kd (pd_des_i - pd_i) + Kp (p_des_i - p_i) + F_c,i) / m_des,
              F_c,i = m_des G_i^T M_des^-1 F_c   (= F_c,xy + perp(r_i) m_c,z / rho^2)
              tau_i = H_i J_i^-1 (a_i - Jdot_i qd_i) + C_i + J_i^T F_des,i
    """
    n = n_arms(P)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    F_c = np.asarray(F_c, float)
    phi = q[-1]
    xdd_cmd = object_command(q, qd, F_c, des, gains)
    F_req = required_wrench(P, xdd_cmd, F_c, w_known)
    maps, t_meas, t_cmd = _tension_command(P, phi, t_des, f_meas, tuning, dt)
    F_des = (maps['Winv'] @ np.concatenate([F_req, t_cmd])).reshape(n, 2)
    Gi, _ = grasp_blocks(P, phi)
    p_des, pd_des, pdd_des = ee_desired(P, des)
    m, kd, kp = gains['m_des'], gains['Kd'], gains['Kp']
    Fc_scaled = F_c / gains['M3']                       # M_des^-1 F_c
    tau = np.zeros(2 * n)
    a_cmd = np.zeros((n, 2))
    tau_m = np.zeros(2 * n)
    for i in range(n):
        sl = slice(2 * i, 2 * i + 2)
        A = arm_terms(P, i, q[sl], qd[sl])
        Fci = m * (Gi[i].T @ Fc_scaled)
        a_cmd[i] = pdd_des[i] + (kd * (pd_des[i] - A['pd']) + kp * (p_des[i] - A['p']) + Fci) / m
        tau_m[sl] = A['H'] @ np.linalg.solve(A['J'], a_cmd[i] - A['Jdqd']) + A['C']
        tau[sl] = tau_m[sl] + A['J'].T @ F_des[i]
    if return_info:
        return tau, dict(xdd_cmd=xdd_cmd, F_req=F_req, F_des=F_des, t_cmd=t_cmd, t_meas=t_meas,
                         a_cmd=a_cmd, tau_m=tau_m, tau_f=tau - tau_m, maps=maps)
    return tau


def augmented_object(P, q, qd):
    """M_aug = M_o + sum G_i Lambda_i G_i^T and mu_aug = sum G_i (mu_i + Lambda_i c_i), c_i = -omega^2 r_i,
    from the arms' task-space terms, as if every grasp were rigid."""
    n = n_arms(P)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    phi, om = q[-1], qd[-1]
    Gi, _ = grasp_blocks(P, phi)
    r = grasp_offsets(P, phi)
    M_aug = object_mass(P).copy()
    mu_aug = np.zeros(3)
    Lams, mus, cs, arms = [], [], [], []
    for i in range(n):
        sl = slice(2 * i, 2 * i + 2)
        A = arm_terms(P, i, q[sl], qd[sl])
        Lam, mu = task_space_terms(A)
        c = -om * om * r[i]
        M_aug += Gi[i] @ Lam @ Gi[i].T
        mu_aug += Gi[i] @ (mu + Lam @ c)
        Lams.append(Lam), mus.append(mu), cs.append(c), arms.append(A)
    return M_aug, mu_aug, dict(Lam=Lams, mu=mus, c=cs, arms=arms, G=Gi)


def aoc_torques(P, q, qd, F_c, des, gains, t_des, f_meas=None, tuning=None, dt=1e-3,
                w_known=None, return_info=False):
    """Augmented Object Control (docs/controllers.md section 2).

    xdd_cmd as MIC;  F_aug = M_aug xdd_cmd + mu_aug + b_o - F_c - w;  u = W^-1 [F_aug; t_cmd];
    tau_i = J_i^T u_i.
    """
    n = n_arms(P)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    F_c = np.asarray(F_c, float)
    xdd_cmd = object_command(q, qd, F_c, des, gains)
    M_aug, mu_aug, aug = augmented_object(P, q, qd)
    w = np.zeros(3) if w_known is None else np.asarray(w_known, float)
    F_aug = M_aug @ xdd_cmd + mu_aug + object_bias(P) - F_c - w
    maps, t_meas, t_cmd = _tension_command(P, q[-1], t_des, f_meas, tuning, dt)
    u = (maps['Winv'] @ np.concatenate([F_aug, t_cmd])).reshape(n, 2)
    tau = np.concatenate([aug['arms'][i]['J'].T @ u[i] for i in range(n)])
    if return_info:
        return tau, dict(xdd_cmd=xdd_cmd, F_aug=F_aug, u=u, M_aug=M_aug, mu_aug=mu_aug,
                         t_cmd=t_cmd, t_meas=t_meas, maps=maps, aug=aug)
    return tau


def oic_torques(P, q, qd, F_c, des, gains, t_des, f_meas=None, tuning=None, dt=1e-3,
                w_known=None, return_info=False):
    """Object Impedance Control (docs/controllers.md section 3).

    xdd_cmd, F_req, F = W^-1 [F_req; t_cmd] as MIC;  a_i = G_i^T xdd_cmd + c_i,  c_i = -omega^2 r_i
    (measured object pose and rate);  tau_i = H_i J_i^-1 (a_i - Jdot_i qd_i) + C_i + J_i^T F_i.
    """
    n = n_arms(P)
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    F_c = np.asarray(F_c, float)
    phi, om = q[-1], qd[-1]
    xdd_cmd = object_command(q, qd, F_c, des, gains)
    F_req = required_wrench(P, xdd_cmd, F_c, w_known)
    maps, t_meas, t_cmd = _tension_command(P, phi, t_des, f_meas, tuning, dt)
    F = (maps['Winv'] @ np.concatenate([F_req, t_cmd])).reshape(n, 2)
    Gi, _ = grasp_blocks(P, phi)
    r = grasp_offsets(P, phi)
    tau = np.zeros(2 * n)
    a_cmd = np.zeros((n, 2))
    for i in range(n):
        sl = slice(2 * i, 2 * i + 2)
        A = arm_terms(P, i, q[sl], qd[sl])
        a_cmd[i] = Gi[i].T @ xdd_cmd - om * om * r[i]
        tau[sl] = A['H'] @ np.linalg.solve(A['J'], a_cmd[i] - A['Jdqd']) + A['C'] + A['J'].T @ F[i]
    if return_info:
        return tau, dict(xdd_cmd=xdd_cmd, F_req=F_req, F_des=F, t_cmd=t_cmd, t_meas=t_meas,
                         a_cmd=a_cmd, maps=maps)
    return tau


LAWS = dict(mic=mic_torques, aoc=aoc_torques, oic=oic_torques)


# ----------------------------------------------------------------------------- closed-loop simulator
def constant_desired(pose):
    pose = np.asarray(pose, float)
    z = np.zeros(3)
    return lambda t: (pose, z, z)


def simulate(P, law, q0, qd0, T, des_fn, gains, t_des_fn=None, grasps=None, tuning=None,
             wrench_fn=None, dt=1e-3, tau_limit=None):
    """Classical RK4 (step dt) on reference_model.kkt_forward_dynamics, controller sampled at every
    step (control period = dt) and held (zero-order hold) over the step.

    The controller at t_k sees the state (q_k, qd_k), the contact wrench F_c = wrench_fn(t_k) (also
    applied to the plant, held over the step) and the grasp forces measured at t_k: for flexible
    grasps the spring-damper force (a function of the state); for rigid grasps the constraint
    force at t_k with the torque still applied just before the update (tau_{k-1}).
    Returns a dict of arrays sampled at t_k (f: grasp forces at t_k with tau_k applied).
    """
    n = n_arms(P)
    grasps = tuple(grasps) if grasps is not None else ('rigid',) * n
    ctrl = LAWS[law] if isinstance(law, str) else law
    t_des_fn = t_des_fn or (lambda t: np.zeros(len(P['links'])))
    wrench_fn = wrench_fn or (lambda t: np.zeros(3))
    closed = tuning is not None and tuning.mode != 'open'
    rigid_any = any(g == 'rigid' for g in grasps)
    K = int(round(T / dt))
    q, qd = np.array(q0, float), np.array(qd0, float)
    N = q.size
    out = dict(t=np.arange(K + 1) * dt, q=np.zeros((K + 1, N)), qd=np.zeros((K + 1, N)),
               tau=np.zeros((K + 1, 2 * n)), f=np.zeros((K + 1, n, 2)),
               F_cmd=np.zeros((K + 1, n, 2)), t_cmd=np.zeros((K + 1, len(P['links']))),
               t_meas=np.zeros((K + 1, len(P['links']))), t_des=np.zeros((K + 1, len(P['links']))),
               xdd_cmd=np.zeros((K + 1, 3)), zdd=np.zeros((K + 1, 3)))
    tau_prev = np.zeros(2 * n)

    def f_dyn(qq, vv, tau, w):
        qdd, _ = rm.kkt_forward_dynamics(P, qq, vv, tau, w, grasps)
        return qdd

    for k in range(K + 1):
        t = k * dt
        w = np.asarray(wrench_fn(t), float)
        if rigid_any and closed:
            _, f_meas = rm.kkt_forward_dynamics(P, q, qd, tau_prev, w, grasps)
        else:
            f_meas = rm.flexible_forces(P, q, qd, grasps)   # rigid rows unused (open loop)
        tau, info = ctrl(P, q, qd, w, des_fn(t), gains, t_des_fn(t), f_meas=f_meas,
                         tuning=tuning, dt=dt, return_info=True)
        if tau_limit is not None:
            tau = np.clip(tau, -tau_limit, tau_limit)
        qdd1, f1 = rm.kkt_forward_dynamics(P, q, qd, tau, w, grasps)
        out['q'][k], out['qd'][k], out['tau'][k], out['f'][k] = q, qd, tau, f1
        out['F_cmd'][k] = info.get('F_des', info.get('u'))
        out['t_cmd'][k] = info['t_cmd']
        out['t_des'][k] = t_des_fn(t)
        out['t_meas'][k] = internal_maps(P, q[-1])['Ebar'] @ f1.ravel()
        out['xdd_cmd'][k], out['zdd'][k] = info['xdd_cmd'], qdd1[-3:]
        if k == K:
            break
        if not np.all(np.isfinite(q)):
            raise FloatingPointError(f"simulation diverged at t = {t:.3f} s")
        k1q, k1v = qd, qdd1
        k2q, k2v = qd + 0.5 * dt * k1v, f_dyn(q + 0.5 * dt * k1q, qd + 0.5 * dt * k1v, tau, w)
        k3q, k3v = qd + 0.5 * dt * k2v, f_dyn(q + 0.5 * dt * k2q, qd + 0.5 * dt * k2v, tau, w)
        k4q, k4v = qd + dt * k3v, f_dyn(q + dt * k3q, qd + dt * k3v, tau, w)
        q = q + dt / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q)
        qd = qd + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
        tau_prev = tau
    return out


# ----------------------------------------------------------------------------- analytic reference
def impedance_response(t, m, kd, kp, e0, ed0=0.0, forcing=0.0):
    """Solution of  m x'' + kd x' + kp x = forcing,  x(0) = e0, x'(0) = ed0  (scalar, any damping)."""
    t = np.asarray(t, float)
    xs = forcing / kp
    a, v = e0 - xs, ed0
    s = -kd / (2.0 * m)
    disc = s * s - kp / m
    if abs(disc) < 1e-12 * kp / m:                          # critically damped
        return (a + (v - s * a) * t) * np.exp(s * t) + xs
    w = np.sqrt(complex(disc))
    l1, l2 = s + w, s - w
    x = ((v - l2 * a) * np.exp(l1 * t) - (v - l1 * a) * np.exp(l2 * t)) / (l1 - l2)
    return x.real + xs
