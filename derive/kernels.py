"""The kernels emitted for one system structure: their CasADi functions, argument names and docs.

Conventions of every kernel: inputs and outputs are dense double vectors; matrices are flattened
row-major. Full coordinates q = (theta_11, theta_12, ..., theta_n1, theta_n2, x, y, phi).
Minimal state y = (z, zdot) with z = (x, y, phi, joints of the flexible arms in arm order).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

from . import model as M


@dataclass(frozen=True)
class Kernel:
    name: str            # C symbol, prefixed with the system (and mode) name
    fn: ca.Function
    doc: str


def _finish(name, ins, outs, in_names, out_names):
    outs = [ca.densify(o) for o in outs]
    try:
        outs = ca.cse(outs)
    except AttributeError:  # CasADi < 3.6 has no cse(); the SX graph is still shared
        pass
    return ca.Function(name, ins, outs, in_names, out_names)


def flex_arms(mode):
    return [i for i, m in enumerate(mode) if m == "F"]


def nz_of(mode):
    return 3 + 2 * len(flex_arms(mode))


def _wrap_near(angle, ref):
    return ref + (angle - ref) - 2 * math.pi * ca.floor((angle - ref + math.pi) / (2 * math.pi))


def _full_state(P, q, qd):
    """Object and arm states from full coordinates (trig of the given angles)."""
    n = P.n
    obj = M.Object(P, q[2 * n:2 * n + 3], qd[2 * n:2 * n + 3])
    arms = [M.ArmState(M.trig_of_angles(q[2 * i], q[2 * i + 1]), qd[2 * i:2 * i + 2]).evaluate(P, i)
            for i in range(n)]
    return obj, arms


def _minimal_state(P, mode, y):
    """Object and arm states from the minimal state; rigid arms by closed-form IK.

    Also returns, per arm, (c2, s2) of the elbow and the joint angles (rigid arms: from atan2,
    in (-pi, pi]; flexible arms: from the state).
    """
    n, nz = P.n, nz_of(mode)
    z, zd = y[:nz], y[nz:]
    obj = M.Object(P, z[0:3], zd[0:3])
    arms, elbow, angles = [], [], []
    fl = {i: k for k, i in enumerate(flex_arms(mode))}
    for i in range(n):
        if mode[i] == "R":
            trig, c2, s2 = M.ik_trig(P, i, obj.s_pt[i])
            J0 = M.ArmState(trig, ca.SX.zeros(2)).evaluate(P, i).J
            Jinv, _ = M.inv2(J0)
            a = M.ArmState(trig, Jinv @ obj.s_vel[i]).evaluate(P, i)
            th = ca.vertcat(ca.atan2(trig[1], trig[0]), ca.atan2(s2, c2))
        else:
            k = fl[i]
            th = z[3 + 2 * k:5 + 2 * k]
            a = M.ArmState(M.trig_of_angles(th[0], th[1]), zd[3 + 2 * k:5 + 2 * k]).evaluate(P, i)
            c2, s2 = ca.cos(th[1]), ca.sin(th[1])
        arms.append(a)
        elbow.append((c2, s2))
        angles.append(th)
    return obj, arms, elbow, angles


def _rk4(f, y, dt, *args):
    """One classical RK4 step of ydot = f(y, *args), args held over the step."""
    k1 = f(y, *args)
    k2 = f(y + dt / 2 * k1, *args)
    k3 = f(y + dt / 2 * k2, *args)
    k4 = f(y + dt * k3, *args)
    return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _continuous_angles(mode, angles, qref):
    """Joint angles (2n): rigid arms' atan2 angles shifted to lie within pi of qref."""
    return M.stack([_wrap_near(angles[i][j], qref[2 * i + j]) if mode[i] == "R" else angles[i][j]
                    for i in range(len(mode)) for j in range(2)])


def _gaps(P, mode, ang, obj):
    """|FK(angles) - grasp point| per arm, and their max over the rigid arms (the residual)."""
    res, dists = ca.SX(0), []
    for i in range(P.n):
        tr = M.trig_of_angles(ang[2 * i], ang[2 * i + 1])
        ee = ca.vertcat(P.arm(i, "base_x") + P.arm(i, "l1") * tr[0] + P.arm(i, "l2") * tr[2],
                        P.arm(i, "base_y") + P.arm(i, "l1") * tr[1] + P.arm(i, "l2") * tr[3])
        gap = ee - obj.s_pt[i]
        dists.append(ca.sqrt(ca.dot(gap, gap)))
        if mode[i] == "R":
            res = ca.fmax(res, dists[-1])
    return res, dists


def _zdd(mode, dyn):
    return ca.vertcat(dyn["zdd_o"], *[dyn["qdd"][i] for i in flex_arms(mode)])


def common_kernels(sys_name, n, links):
    P = M.Params(n)
    nq = 2 * n + 3
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    ks = []

    th, thd = ca.SX.sym("th", 2), ca.SX.sym("thd", 2)
    ap, g = ca.SX.sym("ap", M._N_DYN), ca.SX.sym("g", 2)
    ee, J, Jdq, H, C, _, _ = M.arm_terms()(M.trig_of_angles(th[0], th[1]), thd, ap, g)
    ks.append(Kernel(f"{sys_name}_arm", _finish(
        f"{sys_name}_arm", [th, thd, ap, g], [ee, M.row_major(J), Jdq, M.row_major(H), C],
        ["th", "thd", "arm_params", "gravity"], ["ee", "J", "Jdq", "H", "C"]),
        "One arm: end-effector (2), Jacobian J (2x2), Jdot*qdot (2), mass matrix H (2x2), "
        "velocity+gravity terms C (2) with H qdd + C = tau - J^T f. arm_params = the first 12 "
        "ARM_PARAMS of that arm."))

    obj, arms = _full_state(P, q, qd)
    gap = M.stack([arms[i].ee - obj.s_pt[i] for i in range(n)])
    A = ca.jacobian(gap, q)
    Adq = ca.jtimes(A @ qd, q, qd)
    ks.append(Kernel(f"{sys_name}_constraints", _finish(
        f"{sys_name}_constraints", [q, qd, P.p], [gap, M.row_major(A), Adq],
        ["q", "qd", "p"], ["phi", "A", "Adot_qd"]),
        f"Grasp constraints of all arms as if rigid: phi = p_i - s_i ({2 * n}), A = dphi/dq "
        f"({2 * n}x{nq}), Adot*qdot ({2 * n}); arm i owns rows 2i, 2i+1."))

    Mfull = ca.SX.zeros(nq, nq)
    cfull = []
    for i, a in enumerate(arms):
        Mfull[2 * i:2 * i + 2, 2 * i:2 * i + 2] = a.H
        cfull.append(a.C)
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    Mfull[2 * n:, 2 * n:] = ca.diag(ca.vertcat(m_o, m_o, I_o))
    cfull.append(ca.vertcat(-m_o * P.gravity, 0))
    ks.append(Kernel(f"{sys_name}_mass", _finish(
        f"{sys_name}_mass", [q, qd, P.p], [M.row_major(Mfull), M.stack(cfull)], ["q", "qd", "p"], ["M", "c"]),
        f"Unconstrained full-coordinate dynamics M qdd + c = (tau, w): M ({nq}x{nq}), c ({nq})."))

    phi = ca.SX.sym("phi")
    o2 = M.Object(P, ca.vertcat(0, 0, phi), ca.SX.zeros(3))
    G, E, Eb = M.internal_map(P, o2, links)
    ks.append(Kernel(f"{sys_name}_grasp_map", _finish(
        f"{sys_name}_grasp_map", [phi, P.p], [M.row_major(G), M.row_major(E), M.row_major(Eb),
                                            M.row_major(ca.vertcat(G, Eb))],
        ["phi", "p"], ["G", "E", "E_bar", "W"]),
        f"Grasp matrix G (3x{2 * n}), virtual-linkage map E ({2 * n}x{len(links)}), "
        f"E_bar = (E^T E)^-1 E^T, W = [G; E_bar] ({2 * n}x{2 * n})."))
    return ks


def mode_kernels(sys_name, n, links, mode):
    P = M.Params(n)
    nq, nz = 2 * n + 3, nz_of(mode)
    pre = f"{sys_name}_{mode}"
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    tau, w = ca.SX.sym("tau", 2 * n), ca.SX.sym("w", 3)
    ks = []

    obj, arms = _full_state(P, q, qd)
    dyn = M.dynamics(P, mode, obj, arms, tau, w)
    qdd = M.stack(dyn["qdd"] + [dyn["zdd_o"]])
    f = M.stack(dyn["f"])
    _, _, Eb = M.internal_map(P, obj, links)
    E, pw = M.energy_power(P, mode, obj, arms, tau, w)
    ks.append(Kernel(f"{pre}_fd", _finish(
        f"{pre}_fd", [q, qd, tau, w, P.p],
        [qdd, f, Eb @ f, M.row_major(dyn["K"]), dyn["V"], E, pw],
        ["q", "qd", "tau", "w", "p"], ["qdd", "f", "t", "K", "V", "energy", "power"]),
        f"Forward dynamics from full coordinates (grasps {mode}): qdd ({nq}), grasp forces f ({2 * n}, "
        f"end-effector on object), internal forces t ({len(links)}, tension > 0), reduced K ({nz}x{nz}) "
        f"and V ({nz}) with K zdd = V, energy, power."))

    y = ca.SX.sym("y", 2 * nz)
    obj, arms, elbow, angles = _minimal_state(P, mode, y)
    dyn = M.dynamics(P, mode, obj, arms, tau, w)
    ydot = ca.vertcat(y[nz:], _zdd(mode, dyn))
    rhs = _finish(f"{pre}_rhs", [y, tau, w, P.p], [ydot], ["y", "tau", "w", "p"], ["ydot"])
    ks.append(Kernel(f"{pre}_rhs", rhs, f"Minimal-state right-hand side ydot ({2 * nz}) for y ({2 * nz})."))

    dt = ca.SX.sym("dt")
    y_next = _rk4(rhs, y, dt, tau, w, P.p)
    ks.append(Kernel(f"{pre}_step", _finish(f"{pre}_step", [y, tau, w, P.p, dt], [y_next],
                                            ["y", "tau", "w", "p", "dt"], ["y_next"]),
                     "One classical RK4 step of the minimal state, tau and w held constant."))

    qref = ca.SX.sym("qref", 2 * n)
    ang = _continuous_angles(mode, angles, qref)
    q_full = ca.vertcat(ang, y[0:3])
    qd_full = ca.vertcat(*[a.qd for a in arms], y[nz:nz + 3])
    sing = M.stack([elbow[i][1] for i in range(n)])
    ks.append(Kernel(f"{pre}_state", _finish(
        f"{pre}_state", [y, qref, P.p], [q_full, qd_full, sing], ["y", "qref", "p"], ["q", "qd", "s2"]),
        f"Full coordinates q, qd ({nq}) from the minimal state; rigid-arm angles by IK, shifted by "
        f"multiples of 2 pi to lie within pi of qref ({2 * n}); s2 = sin(theta_i2) per arm ({n}): "
        f"0 at an elbow singularity, NaN when a grasp point is out of reach."))

    Eb = M.internal_map(P, obj, links)[2]
    f = M.stack(dyn["f"])
    qdd_full = ca.vertcat(*dyn["qdd"], dyn["zdd_o"])
    res, stretch = _gaps(P, mode, ang, obj)
    E, pw = M.energy_power(P, mode, obj, arms, tau, w)
    ks.append(Kernel(f"{pre}_outputs", _finish(
        f"{pre}_outputs", [y, qref, tau, w, P.p],
        [q_full, qd_full, qdd_full, f, Eb @ f, res, E, pw, M.stack(stretch)],
        ["y", "qref", "tau", "w", "p"],
        ["q", "qd", "qdd", "f", "t", "residual", "energy", "power", "gap"]),
        f"Everything recorded per sample: q, qd, qdd ({nq}), grasp forces ({2 * n}), internal forces "
        f"({len(links)}), rigid-grasp residual (max over rigid arms of |FK(q_i) - s_i|, m), energy (J), "
        f"power of torques, wrench and dampers (W), |p_i - s_i| per arm ({n})."))
    return ks


# ---------------------------------------------------------------------------------------------
# Controlled runs (issue 3): task environment, controllers, contact-aware step and record.

N_REACH = 512


def control_kernels(sys_name, n, links):
    from . import control as C
    from .task import PATH_PARAMS, WALL_PARAMS, path_expressions, wall_wrench
    P = M.Params(n)
    nq, nl = 2 * n + 3, len(links)
    ks = []
    t = ca.SX.sym("t")
    pp, wp = ca.SX.sym("pp", len(PATH_PARAMS)), ca.SX.sym("wp", len(WALL_PARAMS))
    pose, vel, acc = path_expressions(t, pp)
    ks.append(Kernel(f"{sys_name}_path", _finish(f"{sys_name}_path", [t, pp], [pose, vel, acc],
                                                 ["t", "path"], ["pose", "vel", "acc"]),
                     "Desired object pose, velocity, acceleration (3 each) on the S path at time t."))
    x, v = ca.SX.sym("pose", 3), ca.SX.sym("twist", 3)
    F, wr, pc, delta = wall_wrench(x, v, wp)
    ks.append(Kernel(f"{sys_name}_wall", _finish(f"{sys_name}_wall", [x, v, wp], [F, wr, pc, delta],
                                                 ["pose", "twist", "wall"], ["force", "wrench", "point", "depth"]),
                     "Penalty wall: its force on the object (2), that force as a wrench at the centre of mass "
                     "(3), the world contact point (2), the penetration (1, m, > 0 in contact)."))
    # workspace check of a desired path: |sin theta_i2| of every arm holding the desired grasp
    # points, at N_REACH times in one call (CasADi map)
    o = M.Object(P, pose, ca.SX.zeros(3))
    s2s = ca.vertcat(*[M.ik_trig(P, i, o.s_pt[i])[2] for i in range(n)])
    one = ca.Function(f"{sys_name}_reach1", [t, pp, P.p], [s2s])
    tv, ppm, pm = ca.MX.sym("t", 1, N_REACH), ca.MX.sym("path", pp.numel()), ca.MX.sym("p", P.p.numel())
    s2m = one.map(N_REACH, "serial")(tv, ppm, pm)  # a loop in the generated C, not N copies
    ks.append(Kernel(f"{sys_name}_reach", ca.Function(
        f"{sys_name}_reach", [ca.vec(tv), ppm, pm], [ca.vec(s2m)], ["t", "path", "p"], ["s2"]),
        f"sin(theta_i2) of every arm (as if rigid) holding the desired grasp points at {N_REACH} times t: "
        f"column-major ({n} x {N_REACH}), i.e. arm fastest; NaN where out of reach."))
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    Fc, fm, ti = ca.SX.sym("F_c", 3), ca.SX.sym("f_meas", 2 * n), ca.SX.sym("t_int", nl)
    cp = ca.SX.sym("cp", len(C.ctrl_param_names(nl)))
    for law in C.CONTROLLERS:
        o = C.controller(law, P, links, t, q, qd, Fc, fm, ti, cp, pp)
        outs = ["tau", "t_cmd", "t_des", "t_meas", "t_err", "F_cmd", "pose_des", "ee_des"]
        ks.append(Kernel(f"{sys_name}_{law}", _finish(
            f"{sys_name}_{law}", [t, q, qd, Fc, fm, ti, P.p, cp, pp], [o[k] for k in outs],
            ["t", "q", "qd", "F_c", "f_meas", "t_int", "p", "ctrl", "path"], outs),
            f"{law.upper()} law (docs/controllers.md): commanded torques ({2 * n}) from measured q, qd "
            f"({nq}), contact wrench F_c (3), grasp forces f_meas ({2 * n}) and the tension-error "
            f"integral t_int ({nl}); also t_cmd, t_des, t_meas, t_err ({nl}), commanded grasp forces "
            f"({2 * n}), desired pose (3) and end-effector positions ({2 * n})."))
    return ks


RECORD_PLANT = (("q", "nq"), ("qd", "nq"), ("f_grasp", "2n"), ("internal", "nl"), ("energy", "1"),
                ("constraint_residual", "1"), ("ee_pos", "2n"), ("f_contact", "2"), ("contact_point", "2"),
                ("penetration", "1"))
RECORD_CTRL = (("pose_des", "3"), ("vel_des", "3"), ("acc_des", "3"), ("ee_pos_des", "2n"), ("internal_des", "nl"),
               ("internal_meas", "nl"), ("tau_cmd", "2n"),
               ("tau", "2n"), ("saturated", "2n"))


# The summary metrics the compiled loop accumulates, in its output order (coopdyn.metrics defines them).
METRIC_NAMES = ("pos_err_max", "pos_err_rms", "phi_err_max", "y_err_steady", "phi_err_steady", "ee_err_max",
                "ee_err_rms", "contact_force_peak", "contact_force_steady", "contact_start", "internal_err_max",
                "internal_err_rms", "internal_err_peak_time", "internal_err_max_post_impact",
                "err_max_inflection", "grasp_force_peak", "torque_peak", "saturation_time_max",
                "constraint_residual_max", "vel_err_steady_max", "omega_err_steady_max", "energy_max",
                "energy_final", "phi_err_rms")


def metric_names(n):
    """METRIC_NAMES, then per arm its peak torque and its longest joint saturation time."""
    return list(METRIC_NAMES) + [f"torque_peak_arm{i + 1}" for i in range(n)] + \
        [f"saturation_time_arm{i + 1}" for i in range(n)]


def record_layout(n, nl):
    size = {"nq": 2 * n + 3, "2n": 2 * n, "nl": nl, "1": 1, "2": 2, "3": 3}
    return [(name, size[s]) for name, s in RECORD_PLANT + RECORD_CTRL]


def contact_mode_kernels(sys_name, n, links, mode):
    from .task import WALL_PARAMS, wall_wrench
    P = M.Params(n)
    nz = nz_of(mode)
    pre = f"{sys_name}_{mode}"
    y = ca.SX.sym("y", 2 * nz)
    tau, w = ca.SX.sym("tau", 2 * n), ca.SX.sym("w", 3)
    wp = ca.SX.sym("wp", len(WALL_PARAMS))
    ks = []

    def rhs_of(yy):
        obj, arms, _, _ = _minimal_state(P, mode, yy)
        _, wr, _, _ = wall_wrench(ca.vertcat(obj.x, obj.y, obj.phi), obj.twist, wp)
        dyn = M.dynamics(P, mode, obj, arms, tau, w + wr)
        return ca.vertcat(yy[nz:], _zdd(mode, dyn))

    crhs = ca.Function("crhs", [y, tau, w, P.p, wp], [rhs_of(y)])
    dt = ca.SX.sym("dt")
    ks.append(Kernel(f"{pre}_cstep", _finish(f"{pre}_cstep", [y, tau, w, P.p, wp, dt],
                                             [_rk4(crhs, y, dt, tau, w, P.p, wp)],
                                             ["y", "tau", "w", "p", "wall", "dt"], ["y_next"]),
                     "RK4 step with the wall force inside every stage; tau and w held."))

    qref = ca.SX.sym("qref", 2 * n)
    obj, arms, elbow, angles = _minimal_state(P, mode, y)
    F, wr, pc, delta = wall_wrench(ca.vertcat(obj.x, obj.y, obj.phi), obj.twist, wp)
    dyn = M.dynamics(P, mode, obj, arms, tau, w + wr)
    ks.append(Kernel(f"{pre}_fmeas", _finish(f"{pre}_fmeas", [y, tau, w, P.p, wp], [M.stack(dyn["f"])],
                                             ["y", "tau", "w", "p", "wall"], ["f"]),
                     f"Grasp forces ({2 * n}) at state y under torques tau with the wall in the dynamics: "
                     "what a force sensor at each grasp reads (the controller's measurement)."))
    ang = _continuous_angles(mode, angles, qref)
    f = M.stack(dyn["f"])
    Eb = M.internal_map(P, obj, links)[2]
    E, _ = M.energy_power(P, mode, obj, arms, tau, w + wr)
    res, _ = _gaps(P, mode, ang, obj)
    row = [ca.vertcat(ang, y[0:3]), ca.vertcat(*[a.qd for a in arms], y[nz:nz + 3]), f, Eb @ f, E, res,
           ca.vertcat(*[a.ee for a in arms]), F, pc, delta]
    ks.append(Kernel(f"{pre}_crecord", _finish(
        f"{pre}_crecord", [y, qref, tau, w, P.p, wp], [ca.vertcat(*row)],
        ["y", "qref", "tau", "w", "p", "wall"], ["row"]),
        "The plant part of a controlled run's record row: " + ", ".join(nm for nm, _ in RECORD_PLANT)
        + " (sizes in the manifest's record layout); grasp forces with the wall in the dynamics."))
    return ks
