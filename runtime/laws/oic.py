"""Object Impedance Control (docs/controllers.md): the object's designated impedance gives one
commanded object acceleration; every arm's end-effector is driven to its grasp point's
acceleration under it, and the arms apply the object's commanded wrench plus the commanded
internal forces."""
from coopdyn.laws.common import PARAMS, SIGNALS, STATES, Impedance, internal_loop, measured_signal  # noqa: F401


def control(c):
    imp = Impedance(c)
    t_cmd, _, t_int = internal_loop(c)
    xdd_cmd = imp.object_accel(c)
    F_res = c.M_o @ xdd_cmd + c.b_o - c.F_c
    F_cmd = c.grasp_map_pinv @ F_res + c.E @ t_cmd
    tau = []
    for i in range(c.n_arms):
        acc = c.GT[i] @ xdd_cmd + c.grasp_acc_bias[i]
        null = c.posture_torque(i, c.p["Kp_null"], c.p["Kd_null"]) if c.redundant[i] else None
        tau.append(c.task_torque(i, acc, c.arm_wrench(F_cmd, i), null))
    return {"tau": tau, "states": {"t_int": t_int}, "signals": {"internal_meas": measured_signal(c)}}
