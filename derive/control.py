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


def ctrl_param_names(n_links: int) -> tuple[str, ...]:
    return (("m_des", "Kd", "Kp", "rho", "Kt", "Kti", "Tc", "t_switch", "t_ramp")
            + tuple(f"t_des_a{k + 1}" for k in range(n_links))
            + tuple(f"t_des_b{k + 1}" for k in range(n_links)))


class Gains:
    def __init__(self, cp, n_links):
        names = ctrl_param_names(n_links)
        g = {nm: cp[i] for i, nm in enumerate(names)}
        self.m, self.kd, self.kp, rho = g["m_des"], g["Kd"], g["Kp"], g["rho"]
        s = ca.vertcat(1, 1, rho ** 2)
        self.M3, self.D3, self.K3 = self.m * s, self.kd * s, self.kp * s
        self.kt, self.kti, self.tc = g["Kt"], g["Kti"], g["Tc"]
        self.t_switch, self.t_ramp = g["t_switch"], g["t_ramp"]
        self.t_des_a = ca.vertcat(*[g[f"t_des_a{k + 1}"] for k in range(n_links)])
        self.t_des_b = ca.vertcat(*[g[f"t_des_b{k + 1}"] for k in range(n_links)])


def controller(law: str, P: M.Params, links, t, q, qd, F_c, f_meas, t_int, cp, pp):
    """Commanded torques of `law` and what it computed on the way (dict of SX)."""
    n = P.n
    gains = Gains(cp, len(links))
    obj, arms = _measured(P, q, qd)
    x_des, v_des, a_des = path_expressions(t, pp)
    e, ed = x_des - q[2 * n:], v_des - qd[2 * n:]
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

    # desired end-effector motion: the grasp points of the object moving on its desired path
    c, s = ca.cos(x_des[2]), ca.sin(x_des[2])
    ee_des, ee_vel_des, ee_acc_des = [], [], []
    for i in range(n):
        gx, gy = P.arm(i, "grasp_x"), P.arm(i, "grasp_y")
        r = ca.vertcat(c * gx - s * gy, s * gx + c * gy)
        ee_des.append(x_des[0:2] + r)
        ee_vel_des.append(v_des[0:2] + v_des[2] * M.perp(r))
        ee_acc_des.append(a_des[0:2] + a_des[2] * M.perp(r) - v_des[2] ** 2 * r)

    tau = []
    if law == "aoc":
        M_aug, mu_aug = M_o, ca.SX.zeros(3)
        for i, a in enumerate(arms):
            Jinv, _ = M.inv2(a.J)
            Lam = Jinv.T @ a.H @ Jinv
            mu = Jinv.T @ a.C - Lam @ a.Jdq
            GiT = obj.GiT(i)
            M_aug = M_aug + GiT.T @ Lam @ GiT
            mu_aug = mu_aug + GiT.T @ (mu + Lam @ (-obj.om ** 2 * obj.r[i]))
        F_res = M_aug @ xdd_cmd + mu_aug + b_o - F_c
        F_cmd = G_plus @ F_res + E @ t_cmd
        for i, a in enumerate(arms):
            tau.append(a.J.T @ F_cmd[2 * i:2 * i + 2])
    else:
        F_res = M_o @ xdd_cmd + b_o - F_c
        F_cmd = G_plus @ F_res + E @ t_cmd
        dv = F_c / gains.M3  # the object's impedance response to contact, reflected to each grasp
        for i, a in enumerate(arms):
            GiT = obj.GiT(i)
            if law == "mic":
                acc = ee_acc_des[i] + (gains.kd * (ee_vel_des[i] - a.J @ a.qd)
                                       + gains.kp * (ee_des[i] - a.ee)) / gains.m + GiT @ dv
            elif law == "oic":
                acc = GiT @ xdd_cmd - obj.om ** 2 * obj.r[i]
            else:
                raise ValueError(f"unknown controller {law!r}")
            Jinv, _ = M.inv2(a.J)
            tau.append(a.H @ (Jinv @ (acc - a.Jdq)) + a.C + a.J.T @ F_cmd[2 * i:2 * i + 2])
    return {"tau": ca.vertcat(*tau), "t_cmd": t_cmd, "t_des": t_des, "t_meas": t_meas, "t_err": t_err,
            "F_cmd": F_cmd, "F_res": F_res, "pose_des": x_des, "ee_des": ca.vertcat(*ee_des),
            "xdd_cmd": xdd_cmd}


def _measured(P, q, qd):
    n = P.n
    obj = M.Object(P, q[2 * n:2 * n + 3], qd[2 * n:2 * n + 3])
    arms = [M.ArmState(M.trig_of_angles(q[2 * i], q[2 * i + 1]), qd[2 * i:2 * i + 2]).evaluate(P, i)
            for i in range(n)]
    return obj, arms


assert len(PATH_PARAMS) == 7
