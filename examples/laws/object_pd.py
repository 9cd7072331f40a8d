"""The smallest useful law (docs/laws.md, "A minimal law"): a PD on the object's pose, the
commanded wrench shared by the grasp map's pseudo-inverse (plus the desired internal forces)
and applied by J^T, with the arms' bias torques (Coriolis, gravity, joint damping) cancelled."""
import casadi as ca

PARAMS = {"Kp": 400.0, "Kd": 80.0}   # N/m and N s/m (the rotation takes the same numbers per rad)


def control(c):
    F = c.p["Kp"] * (c.pose_des - c.pose) + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o
    f = c.grasp_map_pinv @ F + c.E @ c.t_des            # grasp wrenches (n_wrench,)
    tau = c.jacobian_transpose_times(f) + ca.vertcat(*c.C)
    return {"tau": tau}
