"""Augmented Object Control (docs/controllers.md): the arms' task-space inertias are lumped into
the object's (the augmented object), whose commanded wrench is distributed by the grasp map's
pseudo-inverse, plus the commanded internal forces; each arm applies its share by J^T alone."""
import casadi as ca

from coopdyn.laws.common import PARAMS, SIGNALS, STATES, Impedance, internal_loop, measured_signal  # noqa: F401


def control(c):
    imp = Impedance(c)
    t_cmd, _, t_int = internal_loop(c)
    xdd_cmd = imp.object_accel(c)
    M_aug, mu_aug = c.M_o, ca.SX.zeros(3)
    extra = {}
    for i in range(c.n_arms):
        Lam, GT = c.Lambda[i], c.GT[i]
        if c.redundant[i]:  # the null-space posture impedance, plus the part of C the task cannot see
            extra[i] = c.null_T[i] @ (c.C[i] + c.posture_torque(i, c.p["Kp_null"], c.p["Kd_null"]))
        M_aug = M_aug + GT.T @ Lam @ GT
        mu_aug = mu_aug + GT.T @ (c.mu[i] + Lam @ c.grasp_acc_bias[i])
    F_res = M_aug @ xdd_cmd + mu_aug + c.b_o - c.F_c
    F_cmd = c.grasp_map_pinv @ F_res + c.E @ t_cmd
    tau = []
    for i in range(c.n_arms):
        ti = c.J[i].T @ c.arm_wrench(F_cmd, i)
        tau.append(ti + extra[i] if i in extra else ti)
    return {"tau": tau, "states": {"t_int": t_int}, "signals": {"internal_meas": measured_signal(c)}}
