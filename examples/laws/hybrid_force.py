"""Hybrid position/force control of the object against a wall (docs/laws.md, "A law of your own:
hybrid position/force control").

Position (impedance) control of the object along the wall's tangent and in rotation; along the
wall's normal, once the object has touched the wall, force control: the measured normal contact
force is regulated to F_des [N] by a PI on the force error with velocity damping. Before the first
touch all three axes follow the desired path (the approach is the path's). The commanded object
acceleration is distributed to the arms as in OIC: the required object wrench through the grasp
map's pseudo-inverse plus the desired internal forces, each arm driven to its grasp point's
acceleration under the commanded object motion.

Along the normal, in contact (m_des the designated mass, d = -n pointing into the wall, s the
object's position along d, lambda the measured normal force, z its error's integral):

    m_des s'' = Kf (F_des - lambda) + Kfi z - Dn s',     z' = F_des - lambda

which settles at lambda = F_des (docs/laws.md derives it and the gain conditions).

The law publishes its own targets (pose_des, twist_des, accel_des): the path along the tangent
and in rotation; once force control is engaged the normal axis has no position target, so there
the target is the object's own normal position and velocity, and the commanded acceleration. The
recorded pose_des and the position-error metrics then measure the tangential and rotational
tracking, not the intended offset from the path along the normal.
"""
import casadi as ca

PARAMS = {
    "m_des": 10.0,      # kg, designated mass of every axis (rotational: m_des rho^2)
    "Kp": 3000.0,       # N/m, tangential stiffness (rotational: Kp rho^2; rho cancels)
    "Kd": 600.0,        # N s/m, tangential damping (rotational: Kd rho^2)
    "F_des": 50.0,      # N, desired normal contact force (pressing into the wall)
    "Kf": 0.5,          # 1, proportional gain on the force error
    "Kfi": 20.0,        # 1/s, integral gain on the force error
    "Dn": 2000.0,       # N s/m, damping of the object's velocity along the normal
    "t_force": 1e9,     # s, engage force control at this time even without contact (default never)
    "nx": -1.0,         # the wall's normal (pointing out of the wall, towards the object);
    "ny": 0.0,          # normalised here. Default: the bundled contact scenarios' wall
    "Kp_null": 50.0,    # N m/rad, posture stiffness of redundant arms (null space)
    "Kd_null": 20.0,    # N m s/rad, posture damping of redundant arms
}
STATES = {
    # integral of the force error [N s]; advances only in contact; held while a joint saturates
    "f_int": {"size": 1, "anti_windup": True},
    # 0 until the object first touches the wall (or t_force), then 1 for good: force control engaged
    "engaged": 1,
}
SIGNALS = {
    "f_normal": {"size": 1, "unit": "N", "description": "measured normal contact force (pressing into the wall)"},
    "f_error": {"size": 1, "unit": "N", "description": "force error F_des - f_normal (F_des before engagement too)"},
    "force_mode": {"size": 1, "unit": "1", "description": "1 while the normal axis is force controlled"},
    "f_integral": {"size": 1, "unit": "N s", "description": "integral of the force error (state f_int)"},
}


def control(c):
    p = c.p
    nrm = ca.sqrt(p["nx"] ** 2 + p["ny"] ** 2)
    n = ca.vertcat(p["nx"], p["ny"]) / nrm          # wall normal, out of the wall
    tg = ca.vertcat(-n[1], n[0])                      # wall tangent

    # measured normal force: the wall pushes along +n, so lambda = n . F_c (>= 0)
    lam = ca.dot(n, c.F_c[0:2])
    in_contact = lam > 0
    engaged = ca.fmax(c.states["engaged"], ca.if_else(ca.logic_or(in_contact, c.t >= p["t_force"]), 1, 0))

    # pose and velocity errors (desired minus actual)
    e, ed = c.pose_des - c.pose, c.twist_des - c.twist
    a_pos = c.accel_des[0:2] + (p["Kd"] * ed[0:2] + p["Kp"] * e[0:2]) / p["m_des"]   # position control
    a_tan = ca.dot(tg, a_pos)
    a_phi = c.accel_des[2] + (p["Kd"] * ed[2] + p["Kp"] * e[2]) / p["m_des"]           # (Kd rho^2 ..)/(m_des rho^2)

    # force control along the normal (d = -n, into the wall)
    e_f = p["F_des"] - lam
    z = c.states["f_int"]
    z_next = ca.if_else(ca.logic_and(engaged > 0, in_contact), z + e_f * c.dt, z)
    s_dot = -ca.dot(n, c.twist[0:2])
    a_into = (p["Kf"] * e_f + p["Kfi"] * z_next - p["Dn"] * s_dot) / p["m_des"]
    a_nrm = ca.if_else(engaged > 0, -a_into, ca.dot(n, a_pos))

    xdd_cmd = ca.vertcat(a_tan * tg + a_nrm * n, a_phi)
    F_req = c.M_o @ xdd_cmd + c.b_o - c.F_c                 # wrench the arms must put on the object
    F_cmd = c.grasp_map_pinv @ F_req + c.E @ c.t_des         # stacked grasp wrenches (nw,)
    tau = []
    for i in range(c.n_arms):
        acc = c.GT[i] @ xdd_cmd + c.grasp_acc_bias[i]        # the grasp point's acceleration
        null = c.posture_torque(i, p["Kp_null"], p["Kd_null"]) if c.redundant[i] else None
        tau.append(c.task_torque(i, acc, c.arm_wrench(F_cmd, i), null))

    # the targets it tracks, published for the record and the metrics: the path, except along the
    # normal once force control is engaged, where there is no position target: the object's own
    # normal position and velocity, and the commanded normal acceleration
    def along_normal(des, actual):
        return ca.vertcat(des[0:2] + ca.if_else(engaged > 0, ca.dot(n, actual - des[0:2]), 0) * n, des[2])

    return {"tau": tau, "states": {"f_int": z_next, "engaged": engaged},
            "signals": {"f_normal": lam, "f_error": e_f, "force_mode": engaged,
                        "f_integral": z_next},
            "pose_des": along_normal(c.pose_des, c.pose[0:2]), "twist_des": along_normal(c.twist_des, c.twist[0:2]),
            "accel_des": along_normal(c.accel_des, a_nrm * n)}
