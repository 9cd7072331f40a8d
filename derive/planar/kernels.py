"""The kernels emitted for one system structure: their CasADi functions, argument names and docs.

Conventions of every kernel: inputs and outputs are dense double vectors; matrices are flattened
row-major. Full coordinates q = (theta_11, theta_12, ..., theta_n1, theta_n2, x, y, phi).
Minimal state y = (z, zdot) with z = (x, y, phi, joints of the flexible arms in arm order).
"""
from __future__ import annotations

import math
import casadi as ca

from coopdyn.loop import signals

from ..codegen.kernel import Kernel, finish as _finish  # noqa: F401  (Kernel: emit's type)
from . import model as M


def flex_arms(mode):
    return [i for i, m in enumerate(mode) if m == "F"]


def z_layout(P, mode):
    """Offsets in z of each arm's coordinates: rigid arms' independent joints after the pose, then
    the flexible arms' joints, arm order within each group. Returns (nz, {arm: offset})."""
    off, k = {}, 3
    for i, a in enumerate(P.arms):
        if mode[i] == "R" and a.independent:
            off[i] = k
            k += len(a.independent)
    for i, a in enumerate(P.arms):
        if mode[i] == "F":
            off[i] = k
            k += a.n
    return k, off


def nz_of(mode, P):
    return z_layout(P, mode)[0]


def _wrap_near(angle, ref):
    return ref + (angle - ref) - 2 * math.pi * ca.floor((angle - ref + math.pi) / (2 * math.pi))


def _arm_angles(P, i, q):
    return [q[P.arms[i].q_off + j] for j in range(P.arms[i].n)]


def _full_state(P, q, qd):
    """Object and arm states from full coordinates (trig of the given angles)."""
    obj = M.Object(P, q[P.nj:P.nj + 3], qd[P.nj:P.nj + 3])
    arms = []
    for i in range(P.n):
        th = _arm_angles(P, i, q)
        arms.append(M.arm_from_angles(P, i, th, P.joints(i, qd)))
    return obj, arms


def _minimal_state(P, mode, y):
    """Object and arm states from the minimal state; rigid arms by closed-form IK.

    Also returns, per arm, (c2, s2) of the recovered elbow and the joint angles (recovered
    joints of rigid arms: from atan2, in (-pi, pi]; the others: from the state).
    """
    nz, off = z_layout(P, mode)
    z, zd = y[:nz], y[nz:]
    obj = M.Object(P, z[0:3], zd[0:3])
    arms, elbow, angles = [], [], []
    for i, ai in enumerate(P.arms):
        if mode[i] == "R":
            th = [None] * ai.n
            for c, j in enumerate(ai.independent):
                th[j] = z[off[i] + c]
            psi = obj.phi + P.arm(i, "angle") if ai.kind == "weld" else None
            trig, c2, s2, rel_angle = M.chain_ik(P, i, obj.s_pt[i], th, psi)
            for j in ai.dependent:
                th[j] = rel_angle(j)
            thd_ind = ca.vertcat(*[zd[off[i] + c] for c in range(len(ai.independent))]) \
                if ai.independent else None
            a = M.ArmState(trig, M.rigid_velocity(P, i, obj, trig, thd_ind)).evaluate(P, i)
        else:
            k = off[i]
            th = [z[k + j] for j in range(ai.n)]
            a = M.arm_from_angles(P, i, th, zd[k:k + ai.n])
            je = ai.dependent[1] if len(ai.dependent) > 1 else ai.n - 1
            c2, s2 = ca.cos(th[je]), ca.sin(th[je])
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


def _continuous_angles(P, mode, angles, qref):
    """Joint angles (nj): recovered angles of rigid arms shifted to lie within pi of qref."""
    out = []
    for i, ai in enumerate(P.arms):
        for j in range(ai.n):
            v = angles[i][j]
            if mode[i] == "R" and j in ai.dependent:
                v = _wrap_near(v, qref[ai.q_off + j])
            out.append(v)
    return M.stack(out)


def _gaps(P, mode, ang, obj):
    """|FK(angles) - grasp point| per arm (m), and the max over the rigid arms of it and, for rigid
    welds, of |angle gap| (rad): the constraint residual."""
    res, dists = ca.SX(0), []
    for i, ai in enumerate(P.arms):
        th = _arm_angles(P, i, ang)
        tr = M.trig_of_angles(*th)
        x, y = P.arm(i, "base_x"), P.arm(i, "base_y")
        for j in range(ai.n):
            x = x + P.arm(i, f"l{j + 1}") * tr[2 * j]
            y = y + P.arm(i, f"l{j + 1}") * tr[2 * j + 1]
        gap = ca.vertcat(x, y) - obj.s_pt[i]
        dists.append(ca.sqrt(ca.dot(gap, gap)))
        if mode[i] == "R":
            res = ca.fmax(res, dists[-1])
            if ai.kind == "weld":
                tw = sum(th[1:], th[0]) - obj.phi - P.arm(i, "angle")
                res = ca.fmax(res, ca.fabs(tw - 2 * math.pi * ca.floor((tw + math.pi) / (2 * math.pi))))
    return res, dists


def common_kernels(sys_name, structure, links):
    P = M.Params(structure)
    nq, nw, ni = P.nq, P.nw, len(links) + len(P.welds)
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    ks = []

    for n in sorted({a.n for a in P.arms}):
        th, thd = ca.SX.sym("th", n), ca.SX.sym("thd", n)
        ap, g = ca.SX.sym("ap", M.n_dyn(n) + 2 * n), ca.SX.sym("g", 2)
        nd = M.n_dyn(n)
        ee, J, Jdq, H, C, _, _ = M.arm_with_drives(n, M.trig_of_angles(*ca.vertsplit(th)), thd, ap[:nd],
                                                   ap[nd:nd + n], ap[nd + n:], g)
        nm = f"{sys_name}_arm" + ("" if n == 2 else str(n))
        ks.append(Kernel(nm, _finish(
            nm, [th, thd, ap, g], [ee, M.row_major(J), Jdq, M.row_major(H), C],
            ["th", "thd", "arm_params", "gravity"], ["ee", "J", "Jdq", "H", "C"]),
            f"One {n}-link arm: end-effector (2), Jacobian J (2x{n}), Jdot*qdot (2), mass matrix H ({n}x{n}, "
            f"rotor inertias included), velocity+gravity+joint-damping terms C ({n}) with H qdd + C = tau - J^T f. "
            f"arm_params = the arm's base, l, m, I, com ({M.n_dyn(n)}), then b ({n}) and Ir ({n})."))

    obj, arms = _full_state(P, q, qd)
    rows = []
    for i, ai in enumerate(P.arms):
        rows.append(arms[i].ee - obj.s_pt[i])
        if ai.kind == "weld":
            rows.append(arms[i].psi - obj.phi - P.arm(i, "angle"))
    gap = M.stack(rows)
    A = ca.jacobian(gap, q)
    Adq = ca.jtimes(A @ qd, q, qd)
    ks.append(Kernel(f"{sys_name}_constraints", _finish(
        f"{sys_name}_constraints", [q, qd, P.p], [gap, M.row_major(A), Adq],
        ["q", "qd", "p"], ["phi", "A", "Adot_qd"]),
        f"Grasp constraints of all arms as if rigid: phi ({nw}) = p_i - s_i per arm, and for a weld "
        f"psi_i - phi - angle_i; A = dphi/dq ({nw}x{nq}), Adot*qdot ({nw}); arm by arm."))

    Mfull = ca.SX.zeros(nq, nq)
    cfull = []
    for i, a in enumerate(arms):
        o, n = P.arms[i].q_off, P.arms[i].n
        Mfull[o:o + n, o:o + n] = a.H
        cfull.append(a.C)
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    Mfull[P.nj:, P.nj:] = ca.diag(ca.vertcat(m_o, m_o, I_o))
    cfull.append(ca.vertcat(-m_o * P.gravity, 0))
    ks.append(Kernel(f"{sys_name}_mass", _finish(
        f"{sys_name}_mass", [q, qd, P.p], [M.row_major(Mfull), M.stack(cfull)], ["q", "qd", "p"], ["M", "c"]),
        f"Unconstrained full-coordinate dynamics M qdd + c = (tau, w): M ({nq}x{nq}), c ({nq}); joint "
        f"damping is in c, rotor inertia in M."))

    phi = ca.SX.sym("phi")
    o2 = M.Object(P, ca.vertcat(0, 0, phi), ca.SX.zeros(3))
    G, E, Eb = M.internal_map(P, o2, links)
    ks.append(Kernel(f"{sys_name}_grasp_map", _finish(
        f"{sys_name}_grasp_map", [phi, P.p], [M.row_major(G), M.row_major(E), M.row_major(Eb),
                                            M.row_major(ca.vertcat(G, Eb))],
        ["phi", "p"], ["G", "E", "E_bar", "W"]),
        f"Grasp matrix G (3x{nw}), virtual-linkage map E ({nw}x{ni}), "
        f"E_bar = (E^T E)^-1 E^T, W = [G; E_bar] ({nw}x{nw})."))
    return ks


def mode_kernels(sys_name, structure, links, mode):
    P = M.Params(structure)
    nq, nz, nj, nw = P.nq, nz_of(mode, P), P.nj, P.nw
    ni = len(links) + len(P.welds)
    pre = f"{sys_name}_{mode}"
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    tau, w = ca.SX.sym("tau", nj), ca.SX.sym("w", 3)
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
        f"Forward dynamics from full coordinates (grasps {mode}): qdd ({nq}), grasp wrenches f ({nw}, "
        f"end-effector on object), internal forces t ({ni}, tension > 0, then weld moments), reduced K "
        f"({nz}x{nz}) and V ({nz}) with K zdd = V, energy, power."))

    y = ca.SX.sym("y", 2 * nz)
    obj, arms, elbow, angles = _minimal_state(P, mode, y)
    dyn = M.dynamics(P, mode, obj, arms, tau, w)
    ydot = ca.vertcat(y[nz:], dyn["zdd"])
    rhs = _finish(f"{pre}_rhs", [y, tau, w, P.p], [ydot], ["y", "tau", "w", "p"], ["ydot"])
    ks.append(Kernel(f"{pre}_rhs", rhs, f"Minimal-state right-hand side ydot ({2 * nz}) for y ({2 * nz})."))

    dt = ca.SX.sym("dt")
    y_next = _rk4(rhs, y, dt, tau, w, P.p)
    ks.append(Kernel(f"{pre}_step", _finish(f"{pre}_step", [y, tau, w, P.p, dt], [y_next],
                                            ["y", "tau", "w", "p", "dt"], ["y_next"]),
                     "One classical RK4 step of the minimal state, tau and w held constant."))

    qref = ca.SX.sym("qref", nj)
    ang = _continuous_angles(P, mode, angles, qref)
    q_full = ca.vertcat(ang, y[0:3])
    qd_full = ca.vertcat(*[a.qd for a in arms], y[nz:nz + 3])
    sing = M.stack([elbow[i][1] for i in range(P.n)])
    ks.append(Kernel(f"{pre}_state", _finish(
        f"{pre}_state", [y, qref, P.p], [q_full, qd_full, sing], ["y", "qref", "p"], ["q", "qd", "s2"]),
        f"Full coordinates q, qd ({nq}) from the minimal state; recovered angles of rigid arms by IK, shifted "
        f"by multiples of 2 pi to lie within pi of qref ({nj}); s2 = sine of each arm's recovered elbow "
        f"({P.n}): 0 at a singularity, NaN when a grasp point is out of reach."))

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
        f"Everything recorded per sample: q, qd, qdd ({nq}), grasp wrenches ({nw}), internal forces "
        f"({ni}), rigid-grasp residual (max over rigid arms of |FK(q_i) - s_i| in m and, for welds, of the "
        f"angle gap in rad), energy (J), power of torques, wrench and dampers (W), |p_i - s_i| per arm ({P.n})."))
    return ks


# ---------------------------------------------------------------------------------------------
# Controlled runs: task environment, controllers, contact-aware step and record.

N_REACH = 512


def contact_model(n_pairs):
    """(number of parameters, f(pose, twist, params) -> force, wrench, point, depth) of the contact
    environment: None the single legacy wall (task.wall_wrench, WALL_PARAMS), else n_pairs
    wall/point pairs with friction (derive/planar/contact.py), forces, points and depths pair after pair."""
    from .task import WALL_PARAMS, wall_wrench
    if n_pairs is None:
        return len(WALL_PARAMS), wall_wrench
    from . import contact
    def f(pose, twist, wp):
        F, pc, d, wr = contact.contacts(pose, twist, wp, n_pairs)
        return F, wr, pc, d
    return n_pairs * contact.N_PAIR, f


def control_kernels(sys_name, structure, links, n_pairs=None):
    from .task import PATH_PARAMS, path_expressions
    P = M.Params(structure)
    n, nj = P.n, P.nj
    ks = []
    t = ca.SX.sym("t")
    nwp, wall_wrench = contact_model(n_pairs)
    pp, wp = ca.SX.sym("pp", len(PATH_PARAMS)), ca.SX.sym("wp", nwp)
    pose, vel, acc = path_expressions(t, pp)
    ks.append(Kernel(f"{sys_name}_path", _finish(f"{sys_name}_path", [t, pp], [pose, vel, acc],
                                                 ["t", "path"], ["pose", "vel", "acc"]),
                     "Desired object pose, velocity, acceleration (3 each) on the S path at time t."))
    x, v = ca.SX.sym("pose", 3), ca.SX.sym("twist", 3)
    F, wr, pc, delta = wall_wrench(x, v, wp)
    ks.append(Kernel(f"{sys_name}_wall", _finish(f"{sys_name}_wall", [x, v, wp], [F, wr, pc, delta],
                                                 ["pose", "twist", "wall"], ["force", "wrench", "point", "depth"]),
                     "Penalty wall(s): the force on the object (2 per pair), their resultant as a wrench at the "
                     "centre of mass (3), the world contact points (2 per pair), the penetrations (1 per pair, m, "
                     "> 0 in contact)."))
    # workspace check of a desired path: the sine of every arm's recovered elbow holding the desired
    # grasp points (redundant arms: their independent joints at the posture q0), at N_REACH poses
    # in one call (CasADi map)
    pose_s, q0 = ca.SX.sym("pose", 3), ca.SX.sym("q0", nj)
    o = M.Object(P, pose_s, ca.SX.zeros(3))
    s2s = []
    for i, ai in enumerate(P.arms):
        if ai.n == 2 and ai.kind == "point":
            s2s.append(M.ik_trig(P, i, o.s_pt[i])[2])
            continue
        th = [q0[ai.q_off + j] if j in ai.independent else None for j in range(ai.n)]
        psi = pose_s[2] + P.arm(i, "angle") if ai.kind == "weld" else None
        s2s.append(M.chain_ik(P, i, o.s_pt[i], th, psi)[2])
    one = ca.Function(f"{sys_name}_reach1", [pose_s, P.p, q0], [ca.vertcat(*s2s)])
    xm, pm, qm = ca.MX.sym("poses", 3, N_REACH), ca.MX.sym("p", P.p.numel()), ca.MX.sym("q0", nj)
    s2m = one.map(N_REACH, "serial")(xm, pm, qm)  # a loop in the generated C, not N copies
    ks.append(Kernel(f"{sys_name}_reach", ca.Function(
        f"{sys_name}_reach", [ca.vec(xm), pm, qm], [ca.vec(s2m)], ["poses", "p", "q0"], ["s2"]),
        f"Sine of every arm's recovered elbow (as if rigid) holding the grasp points of {N_REACH} object poses "
        f"(column-major 3 x {N_REACH}, pose fastest), redundant arms' independent joints at q0 ({nj}): "
        f"column-major ({n} x {N_REACH}), i.e. arm fastest; NaN where out of reach."))
    return ks


# The record row (coopdyn.signals.RECORD, the one declaration): the plant kernel's part, then the
# loop's; then the law's own SIGNALS (derive/laws/law.py), in their declaration order.
RECORD_PLANT = signals.record("plant")
RECORD_CTRL = signals.record("control")
# The summary metrics the compiled loop accumulates, in its output order (coopdyn.signals.METRICS).
METRIC_NAMES = tuple(m.name for m in signals.METRICS)


def metric_names(n):
    """METRIC_NAMES, then per arm its peak torque and its longest joint saturation time."""
    return list(METRIC_NAMES) + [f"torque_peak_arm{i + 1}" for i in range(n)] + \
        [f"saturation_time_arm{i + 1}" for i in range(n)]


def record_layout(structure, nl, n_pairs=None):
    """(name, size) of each signal of a controlled run's record row. structure: the number of
    2-link point-grasp arms or SystemSpec.structure()["arms"]; nl: virtual links; n_pairs: contact
    pairs (None: the single legacy wall)."""
    P = M.Params(structure)
    c = n_pairs or 1
    size = {"nq": P.nq, "nj": P.nj, "nw": P.nw, "2n": 2 * P.n, "ni": nl + len(P.welds), "1": 1, "2": 2, "3": 3,
            "2c": 2 * c, "c": c}
    return [(name, size[s]) for name, s in RECORD_PLANT + RECORD_CTRL]


def contact_mode_kernels(sys_name, structure, links, mode, n_pairs=None):
    nwp, wall_wrench = contact_model(n_pairs)
    P = M.Params(structure)
    nz = nz_of(mode, P)
    pre = f"{sys_name}_{mode}"
    y = ca.SX.sym("y", 2 * nz)
    tau, w = ca.SX.sym("tau", P.nj), ca.SX.sym("w", 3)
    wp = ca.SX.sym("wp", nwp)
    ks = []

    def rhs_of(yy):
        obj, arms, _, _ = _minimal_state(P, mode, yy)
        _, wr, _, _ = wall_wrench(ca.vertcat(obj.x, obj.y, obj.phi), obj.twist, wp)
        dyn = M.dynamics(P, mode, obj, arms, tau, w + wr)
        return ca.vertcat(yy[nz:], dyn["zdd"])

    crhs = ca.Function("crhs", [y, tau, w, P.p, wp], [rhs_of(y)])
    dt = ca.SX.sym("dt")
    ks.append(Kernel(f"{pre}_cstep", _finish(f"{pre}_cstep", [y, tau, w, P.p, wp, dt],
                                             [_rk4(crhs, y, dt, tau, w, P.p, wp)],
                                             ["y", "tau", "w", "p", "wall", "dt"], ["y_next"]),
                     "RK4 step with the wall force inside every stage; tau and w held."))

    qref = ca.SX.sym("qref", P.nj)
    obj, arms, elbow, angles = _minimal_state(P, mode, y)
    F, wr, pc, delta = wall_wrench(ca.vertcat(obj.x, obj.y, obj.phi), obj.twist, wp)
    dyn = M.dynamics(P, mode, obj, arms, tau, w + wr)
    ks.append(Kernel(f"{pre}_fmeas", _finish(f"{pre}_fmeas", [y, tau, w, P.p, wp], [M.stack(dyn["f"])],
                                             ["y", "tau", "w", "p", "wall"], ["f"]),
                     f"Grasp wrenches ({P.nw}) at state y under torques tau with the wall in the dynamics: "
                     "what a force sensor at each grasp reads (the controller's measurement)."))
    ang = _continuous_angles(P, mode, angles, qref)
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
