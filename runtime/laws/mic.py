"""Multiple Impedance Control (docs/controllers.md): every arm's end-effector follows its grasp
point on the desired object path with the designated impedance, and all of them apply the
object's commanded wrench (the object's impedance, distributed by the grasp map's
pseudo-inverse) plus the commanded internal forces."""
from coopdyn.laws.common import PARAMS, SIGNALS, STATES, Impedance, internal_loop, measured_signal  # noqa: F401


def control(c):
    imp = Impedance(c)
    t_cmd, _, t_int = internal_loop(c)
    F_res = c.M_o @ imp.object_accel(c) + c.b_o - c.F_c      # wrench the arms must put on the object
    F_cmd = c.grasp_map_pinv @ F_res + c.E @ t_cmd           # stacked grasp wrenches (nw,)
    dv = c.F_c / imp.M3  # the object's impedance response to contact, reflected to each grasp
    tau = []
    for i in range(c.n_arms):
        xd, vd, ad = c.task_des[i]
        mt, dt_, kt_ = imp.task(c.m_task[i])
        acc = ad + (dt_ * (vd - c.v_task[i]) + kt_ * (xd - c.x_task[i])) / mt + c.GT[i] @ dv
        null = c.posture_torque(i, c.p["Kp_null"], c.p["Kd_null"]) if c.redundant[i] else None
        tau.append(c.task_torque(i, acc, c.arm_wrench(F_cmd, i), null))
    return {"tau": tau, "states": {"t_int": t_int}, "signals": {"internal_meas": measured_signal(c)}}
