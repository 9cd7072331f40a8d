"""The controllers as CasADi expressions (laws and their derivation: docs/controllers.md).

Every law sees the measured full coordinates q, qd, the measured contact wrench F_c on the
object, the measured grasp forces f_meas (for the closed internal-force loop) and the state of the
tension integrator, and returns the commanded torques. Gains are run-time parameters
(CTRL_PARAMS): m_des, Kd, Kp are the paper's translational gains; the rotational counterparts are
the same times rho^2 (rho a length, by default the object's radius of gyration), so the object's
rotation gets the same natural frequency and damping ratio as its translation.

Internal-force tuning: t_cmd = t_des + Kt (t_des - t_meas) + Kti * integral(t_des - t_meas),
t_meas = E_bar f_meas, the integral a rectangle sum over control periods Tc including the current
sample. Kt = Kti = 0 is the open loop of Eq. 27. The desired tensions go from t_des_a to t_des_b,
linearly over [t_switch, t_switch + t_ramp] (a step when t_ramp = 0; equal values: constant).
There is no known external wrench input: any wrench other than the contact is a disturbance.
"""
from __future__ import annotations

import casadi as ca

from . import model as M
from .task import PATH_PARAMS, path_expressions

CONTROLLERS = ("mic", "aoc", "oic")


def ctrl_param_names(n_links: int, posture=()) -> tuple[str, ...]:
    """Controller parameters: the paper's gains, the tension loop, the desired internal forces
    (n_links of them: virtual-link tensions, then weld moments) and, for systems with redundant
    arms, the null-space posture gains and the posture of each joint of those arms (`posture`:
    names like "theta_12")."""
    names = (("m_des", "Kd", "Kp", "rho", "Kt", "Kti", "Tc", "t_switch", "t_ramp")
             + tuple(f"t_des_a{k + 1}" for k in range(n_links))
             + tuple(f"t_des_b{k + 1}" for k in range(n_links)))
    if posture:
        names += ("Kp_null", "Kd_null") + tuple(f"posture_{nm[len('theta_'):]}" for nm in posture)
    return names


def posture_joints(P: M.Params) -> list[str]:
    """Coordinate names of the joints of the redundant arms (more joints than grasp equations)."""
    return [f"theta_{i + 1}{j + 1}" for i, a in enumerate(P.arms) if a.n > a.m for j in range(a.n)]


class Gains:
    def __init__(self, cp, n_links, posture=()):
        names = ctrl_param_names(n_links, posture)
        g = {nm: cp[i] for i, nm in enumerate(names)}
        self.g = g
        self.m, self.kd, self.kp, rho = g["m_des"], g["Kd"], g["Kp"], g["rho"]
        self.rho2 = rho ** 2
        s = ca.vertcat(1, 1, rho ** 2)
        self.M3, self.D3, self.K3 = self.m * s, self.kd * s, self.kp * s
        self.kt, self.kti, self.tc = g["Kt"], g["Kti"], g["Tc"]
        self.t_switch, self.t_ramp = g["t_switch"], g["t_ramp"]
        self.t_des_a = ca.vertcat(*[g[f"t_des_a{k + 1}"] for k in range(n_links)])
        self.t_des_b = ca.vertcat(*[g[f"t_des_b{k + 1}"] for k in range(n_links)])

    def task(self, m):
        """(mass, damping, stiffness) vectors of an m-dimensional end-effector impedance: the
        translational gains, and for the weld's orientation the rotational ones (times rho^2)."""
        if m == 2:
            return self.m, self.kd, self.kp
        s = ca.vertcat(1, 1, self.rho2)
        return self.m * s, self.kd * s, self.kp * s


def controller(law: str, P: M.Params, links, t, q, qd, F_c, f_meas, t_int, cp, pp):
    """Commanded torques of `law` and what it computed on the way (dict of SX)."""
    n = P.n
    posture = posture_joints(P)
    ni = len(links) + len(P.welds)
    gains = Gains(cp, ni, posture)
    obj, arms = _measured(P, q, qd)
    x_des, v_des, a_des = path_expressions(t, pp)
    e, ed = x_des - q[P.nj:], v_des - qd[P.nj:]
    xdd_cmd = a_des + (gains.D3 * ed + gains.K3 * e + F_c) / gains.M3
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    M_o = ca.diag(ca.vertcat(m_o, m_o, I_o))
    b_o = -ca.vertcat(m_o * P.gravity, 0)
    G, E, E_bar = M.internal_map(P, obj, links)
    G_plus = G.T @ M.ldl_solve(G @ G.T, ca.SX.eye(3))
    ramp = ca.if_else(gains.t_ramp > 0, ca.fmin(ca.fmax((t - gains.t_switch) / gains.t_ramp, 0), 1),
                      ca.if_else(t < gains.t_switch, 0, 1))
    t_des = gains.t_des_a + ramp * (gains.t_des_b - gains.t_des_a)
    t_meas = E_bar @ f_meas
    t_err = t_des - t_meas
    # PI on the tension error with the integral up to and including this sample (Tc = control
    # period): t_int holds the sum of the previous samples; the loop adds t_err * Tc afterwards
    t_cmd = t_des + gains.kt * t_err + gains.kti * (t_int + t_err * gains.tc)

    # desired end-effector motion: the grasp points of the object moving on its desired path (and,
    # for a weld, the last link's angle following the object's)
    c, s = ca.cos(x_des[2]), ca.sin(x_des[2])
    ee_des, ee_vel_des, ee_acc_des = [], [], []
    for i in range(n):
        gx, gy = P.arm(i, "grasp_x"), P.arm(i, "grasp_y")
        r = ca.vertcat(c * gx - s * gy, s * gx + c * gy)
        ee_des.append(x_des[0:2] + r)
        ee_vel_des.append(v_des[0:2] + v_des[2] * M.perp(r))
        ee_acc_des.append(a_des[0:2] + a_des[2] * M.perp(r) - v_des[2] ** 2 * r)

    def task_des(i):  # desired task position, velocity, acceleration (2, or 3 for a weld)
        if P.arms[i].kind != "weld":
            return ee_des[i], ee_vel_des[i], ee_acc_des[i]
        return (ca.vertcat(ee_des[i], x_des[2] + P.arm(i, "angle")), ca.vertcat(ee_vel_des[i], v_des[2]),
                ca.vertcat(ee_acc_des[i], a_des[2]))

    def task_now(i, a):
        x = ca.vertcat(a.ee, a.psi) if P.arms[i].kind == "weld" else a.ee
        return x, a.Jc @ a.qd

    def wrench_cmd(F, i):
        o = P.arms[i].w_off
        return F[o:o + P.arms[i].m]

    def null_torque(i, a):
        """Posture impedance of a redundant arm: Kp_null (posture - q) - Kd_null qd (N m)."""
        ai = P.arms[i]
        post = ca.vertcat(*[gains.g[f"posture_{i + 1}{j + 1}"] for j in range(ai.n)])
        th = P.joints(i, q)
        return gains.g["Kp_null"] * (post - th) - gains.g["Kd_null"] * a.qd

    def redundant(i, a):
        """Dynamically consistent task-space terms of a redundant arm: Lambda (m x m), J_bar^T (m x n)
        and the null-space projector N^T = I - Jc^T J_bar^T (n x n)."""
        X = M.ldl_solve(a.H, a.Jc.T)                 # H^-1 Jc^T
        Lam, _ = M.inv_small(a.Jc @ X)
        JbT = Lam @ X.T                              # J_bar^T = Lambda Jc H^-1
        NT = ca.SX.eye(P.arms[i].n) - a.Jc.T @ JbT
        return Lam, JbT, NT

    tau = []
    if law == "aoc":
        M_aug, mu_aug = M_o, ca.SX.zeros(3)
        extra = {}
        for i, a in enumerate(arms):
            GiT = obj.GiT(i)
            if P.arms[i].n == P.arms[i].m:
                Jinv, _ = M.inv_small(a.Jc)
                Lam = Jinv.T @ a.H @ Jinv
                mu = Jinv.T @ a.C - Lam @ a.Jdqc
            else:
                Lam, JbT, NT = redundant(i, a)
                mu = JbT @ a.C - Lam @ a.Jdqc
                extra[i] = NT @ (a.C + null_torque(i, a))
            M_aug = M_aug + GiT.T @ Lam @ GiT
            mu_aug = mu_aug + GiT.T @ (mu + Lam @ obj.grasp_acc_bias(i))
        F_res = M_aug @ xdd_cmd + mu_aug + b_o - F_c
        F_cmd = G_plus @ F_res + E @ t_cmd
        for i, a in enumerate(arms):
            ti = a.Jc.T @ wrench_cmd(F_cmd, i)
            tau.append(ti + extra[i] if i in extra else ti)
    else:
        F_res = M_o @ xdd_cmd + b_o - F_c
        F_cmd = G_plus @ F_res + E @ t_cmd
        dv = F_c / gains.M3  # the object's impedance response to contact, reflected to each grasp
        for i, a in enumerate(arms):
            GiT = obj.GiT(i)
            if law == "mic":
                xd, vd, ad = task_des(i)
                x, v = task_now(i, a)
                mt, dt_, kt_ = gains.task(P.arms[i].m)
                acc = ad + (dt_ * (vd - v) + kt_ * (xd - x)) / mt + GiT @ dv
            elif law == "oic":
                acc = GiT @ xdd_cmd + obj.grasp_acc_bias(i)
            else:
                raise ValueError(f"unknown controller {law!r}")
            if P.arms[i].n == P.arms[i].m:
                Jinv, _ = M.inv_small(a.Jc)
                tau.append(a.H @ (Jinv @ (acc - a.Jdqc)) + a.C + a.Jc.T @ wrench_cmd(F_cmd, i))
            else:
                Lam, JbT, NT = redundant(i, a)
                tau.append(a.C + a.Jc.T @ (Lam @ (acc - a.Jdqc) + wrench_cmd(F_cmd, i))
                           + NT @ null_torque(i, a))
    return {"tau": ca.vertcat(*tau), "t_cmd": t_cmd, "t_des": t_des, "t_meas": t_meas, "t_err": t_err,
            "F_cmd": F_cmd, "F_res": F_res, "pose_des": x_des, "ee_des": ca.vertcat(*ee_des),
            "xdd_cmd": xdd_cmd}


def _measured(P, q, qd):
    obj = M.Object(P, q[P.nj:P.nj + 3], qd[P.nj:P.nj + 3])
    arms = []
    for i, ai in enumerate(P.arms):
        th = [q[ai.q_off + j] for j in range(ai.n)]
        arms.append(M.arm_from_angles(P, i, th, P.joints(i, qd)))
    return obj, arms


assert len(PATH_PARAMS) == 7
