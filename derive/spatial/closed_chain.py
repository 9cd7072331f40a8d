"""The spatial closed chain in full coordinates: several arms (`coopdyn.model.spatial.chain.Chain`)
holding one rigid object, each by a point grasp or a weld, each grasp rigid ("R") or flexible
("F"), derived in CasADi SX.

`closed_chain(chains, grasps, modes)` is a CasADi Function of

    q (N + 7,)     joints of every arm in turn [rad or m], then the object's centre of mass
                   x, y, z [m] and its orientation as a scalar-first quaternion qw, qx, qy, qz
                   (any nonzero quaternion: the rotation is built from it divided by its norm)
    qd (N + 6,)    joint rates, then the object's centre-of-mass velocity [m/s] and angular
                   velocity [rad/s], both in the world frame
    tau (N,)       joint torques (forces) [N m or N]
    wrench (6,)    force [N] and moment [N m] on the object at its centre of mass, world frame
    params (P,)    the run-time parameters, layout below (`param_names`, `pack_params`)

giving

    qdd (N + 6,)   accelerations, qd's layout [rad/s^2 or m/s^2; m/s^2; rad/s^2]
    grasp_wrenches (G,)  per arm, what it applies on the object in the world frame: the force
                   [N] (3), and for a weld the moment about the grasp point [N m] (3 more)
    energy ()      kinetic + gravity potential + grasp spring energy [J]
    power ()       power of the torques, the wrench, the joint dampers and the grasp dampers [W]

with N the joints of all arms and G the sum of 3 per point grasp and 6 per weld.

Grasps. The grasp target of arm i is s_i = p + R g_i with orientation R_gi = R R_g(rpy_i) (p, R
the object's pose, g_i and rpy_i parameters in the object's frame, R_g(rpy) = Rz Ry Rx as URDF's
rpy). Rigid: the tip frame's origin p_ti stays at s_i (3 constraints) and for a weld its rotation
R_ti at R_gi (3 more, at velocity level omega_ti - omega = 0); the constraint forces come from
the KKT system [M A^T; A 0] (qdd; lambda) = (F; -Adot qd) at acceleration level, exact and without
stabilisation, solved by its Schur complement A M^-1 A^T with M block diagonal (the arms' H, the
object's m 1 and I = R I_b R^T). Flexible: the tip gets the force
f_i = k (s_i - p_ti) + d (sdot_i - pdot_ti) at p_ti and the object -f_i at s_i; a flexible weld
adds the moment m_i = k_rot theta_i + d_rot (omega - omega_ti) on the tip and -m_i on the object,
theta_i the rotation vector of R_gi R_ti^T (assumed below a half turn); its potential is
k/2 |s_i - p_ti|^2 + k_rot/2 |theta_i|^2. The object moves by Newton-Euler:
m vdot = m g + forces, I omegadot + omega x I omega = moments.

Parameters, in this order (`param_names` gives every entry's name):

    gravity (3)                                       [m/s^2], shared, world frame
    per arm i, n_i joints:
        arm<i>.base_pos (3), arm<i>.base_rpy (3)      base_link's pose in the world [m, rad]
        arm<i>.damping (n_i), arm<i>.rotor (n_i)      joint dampers, rotor inertias
        arm<i>.grasp_pos (3), arm<i>.grasp_rpy (3)    g_i [m] and rpy_i [rad] in the object frame
        arm<i>.k, arm<i>.d, arm<i>.k_rot, arm<i>.d_rot   [N/m, N s/m, N m/rad, N m s/rad]
    object: object.m (1) [kg], object.I_b (6) ixx, ixy, ixz, iyy, iyz, izz [kg m^2] about the
        centre of mass in the object frame

k, d are unused by a rigid grasp, k_rot, d_rot by a point grasp or a rigid one (kept so that the
layout depends on the arms only). The arms' link inertials are constants (`dynamics.arm_terms`
with ``params="constants"``).

Counts of ``fn.n_instructions()`` (after ``ca.cse``, inputs and outputs included), rerun with
``python tests/test_spatial_closed_chain.py``:

==========================================  ======  ======  ======
arms, grasps                                all R   all F   mixed
==========================================  ======  ======  ======
two Pandas, welds (RR / FF / RF)            8683    5929    6869
three UR5s, point grasps (RRR / FFF / FRF)  6735    4967    5374
==========================================  ======  ======  ======
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from coopdyn.core.errors import SpecError
from coopdyn.model.spatial.chain import Chain

from coopdyn_derive.spatial import dynamics as dyn
from coopdyn_derive.spatial import so3

GRASPS = ("point", "weld")
MODES = ("R", "F")
INPUTS = ("q", "qd", "tau", "wrench", "params")
OUTPUTS = ("qdd", "grasp_wrenches", "energy", "power")
ARM_FIELDS = ("base_pos", "base_rpy", "damping", "rotor", "grasp_pos", "grasp_rpy", "k", "d", "k_rot", "d_rot")
OBJECT_FIELDS = ("m", "I_b")


def _field_sizes(n):
    return {"base_pos": 3, "base_rpy": 3, "damping": n, "rotor": n, "grasp_pos": 3, "grasp_rpy": 3,
            "k": 1, "d": 1, "k_rot": 1, "d_rot": 1}


def _layout(chains):
    """[(name, start, size)] of every parameter field, in the flat vector's order."""
    out, at = [("gravity", 0, 3)], 3
    for i, ch in enumerate(chains):
        for f, sz in _field_sizes(ch.n).items():
            out.append((f"arm{i}.{f}", at, sz))
            at += sz
    for f, sz in (("object.m", 1), ("object.I_b", 6)):
        out.append((f, at, sz))
        at += sz
    return out


def param_names(chains) -> list:
    """Names of the ``params`` entries: ``gravity[0]``, ``arm0.base_pos[0]``, ..., ``object.I_b[5]``
    (scalar fields without an index: ``arm0.k``, ``object.m``).

    Parameters
    ----------
    chains : sequence of Chain

    Returns
    -------
    list of str, length P
    """
    names = []
    for f, _, sz in _layout(chains):
        names += [f] if sz == 1 else [f"{f}[{j}]" for j in range(sz)]
    return names


def pack_params(chains, gravity, arms, obj) -> np.ndarray:
    """The flat ``params`` vector from named values.

    Parameters
    ----------
    chains : sequence of Chain
    gravity : array_like, shape (3,)
        [m/s^2], world frame.
    arms : sequence of dict
        One per chain, keys `ARM_FIELDS` (sizes as in the module docstring).
    obj : dict
        ``m`` [kg] and ``I_b``: a 3 x 3 symmetric matrix or its six entries ixx, ixy, ixz, iyy,
        iyz, izz [kg m^2].

    Returns
    -------
    ndarray, shape (P,)

    Raises
    ------
    ValueError
        Naming the arm and the field that is missing or has the wrong size.
    """
    if len(arms) != len(chains):
        raise ValueError(f"pack_params: expected {len(chains)} arm dicts (one per chain), found {len(arms)}")
    problems, parts = [], []

    def put(where, value, size):
        v = np.asarray(value, dtype=float).reshape(-1)
        if v.size != size:
            problems.append(f"{where}: expected {size} numbers, found {v.size}")
            v = np.zeros(size)
        parts.append(v)

    put("gravity", gravity, 3)
    for i, (ch, a) in enumerate(zip(chains, arms)):
        for f, sz in _field_sizes(ch.n).items():
            if f not in a:
                problems.append(f"arm{i}.{f}: missing")
                parts.append(np.zeros(sz))
            else:
                put(f"arm{i}.{f}", a[f], sz)
    put("object.m", obj.get("m", np.nan), 1)
    Ib = np.asarray(obj.get("I_b", np.zeros(0)), dtype=float)
    if Ib.shape == (3, 3):
        Ib = Ib[[0, 0, 0, 1, 1, 2], [0, 1, 2, 1, 2, 2]]
    put("object.I_b", Ib, 6)
    if problems:
        raise ValueError("pack_params: " + "; ".join(problems))
    return np.concatenate(parts)


# --- SX helpers -----------------------------------------------------------------------------

def _ldl_solve(M, B):
    """M^-1 B for a symmetric positive definite SX M (n x n) by M = L D L^T, B (n x k)."""
    n = M.size1()
    L = [[None] * n for _ in range(n)]
    Dinv = [None] * n
    D = [None] * n
    for j in range(n):
        d = M[j, j]
        for k in range(j):
            d = d - L[j][k] * L[j][k] * D[k]
        D[j], Dinv[j] = d, 1 / d
        for i in range(j + 1, n):
            e = M[i, j]
            for k in range(j):
                e = e - L[i][k] * L[j][k] * D[k]
            L[i][j] = e * Dinv[j]
    cols = []
    for c in range(B.size2()):
        y = [B[i, c] for i in range(n)]
        for i in range(n):
            for k in range(i):
                y[i] = y[i] - L[i][k] * y[k]
        y = [y[i] * Dinv[i] for i in range(n)]
        for i in range(n - 1, -1, -1):
            for k in range(i + 1, n):
                y[i] = y[i] - L[k][i] * y[k]
        cols.append(ca.vertcat(*y))
    return ca.horzcat(*cols)


def _inverse_sym3(A):
    """Inverse of a symmetric 3 x 3 SX by its adjugate."""
    c00 = A[1, 1] * A[2, 2] - A[1, 2] * A[1, 2]
    c01 = A[0, 2] * A[1, 2] - A[0, 1] * A[2, 2]
    c02 = A[0, 1] * A[1, 2] - A[0, 2] * A[1, 1]
    c11 = A[0, 0] * A[2, 2] - A[0, 2] * A[0, 2]
    c12 = A[0, 1] * A[0, 2] - A[0, 0] * A[1, 2]
    c22 = A[0, 0] * A[1, 1] - A[0, 1] * A[0, 1]
    inv_det = 1 / (A[0, 0] * c00 + A[0, 1] * c01 + A[0, 2] * c02)
    return inv_det * ca.vertcat(ca.horzcat(c00, c01, c02), ca.horzcat(c01, c11, c12), ca.horzcat(c02, c12, c22))


def _arm_potential(chain, q, base_pos, base_rpy, g, snap):
    """-sum m_k g . c_k over the arm's bodies, c_k their centres of mass in the world."""
    J_ = dyn._Joints(chain, q, snap)
    Rw, pw = so3.rpy_matrix(base_rpy), base_pos
    V = 0
    for i, j in enumerate(chain.joints):
        pw = pw + ca.mtimes(Rw, J_.p[i])
        Rw = ca.mtimes(Rw, J_.R[i])
        if j.body.mass != 0:
            c = pw + ca.mtimes(Rw, ca.SX(np.asarray(j.body.com, dtype=float)))
            V = V - float(j.body.mass) * ca.dot(g, c)
    return V


def _check(chains, grasps, modes):
    problems = []
    if len(chains) == 0:
        problems.append("chains: expected at least one arm, found none")
    for i, ch in enumerate(chains):
        if not isinstance(ch, Chain):
            problems.append(f"chains[{i}]: expected a Chain, found {type(ch).__name__}")
    if len(grasps) != len(chains):
        problems.append(f"grasps: expected one kind per arm ({len(chains)}), found {len(grasps)}: {list(grasps)!r}")
    for i, g in enumerate(grasps):
        if g not in GRASPS:
            problems.append(f"grasps[{i}]: expected one of {', '.join(GRASPS)}, found {g!r}")
    if not isinstance(modes, str) or len(modes) != len(chains) or any(c not in MODES for c in modes):
        problems.append(f"modes: expected a string of {len(chains)} letters R (rigid) or F (flexible), "
                        f"one per arm, found {modes!r}")
    if problems:
        raise SpecError("closed_chain", problems, kind="closed-chain model")
    for ch in chains:
        dyn.check_chain(ch)


def closed_chain(chains, grasps, modes, name: str = "closed_chain", snap: float = 1e-9) -> ca.Function:
    """The CasADi Function of the closed chain (inputs `INPUTS`, outputs `OUTPUTS`, see the
    module docstring).

    Parameters
    ----------
    chains : sequence of Chain
        The arms, in the order of q.
    grasps : sequence of {"point", "weld"}
        Each arm's grasp.
    modes : str
        One letter per arm: "R" rigid, "F" flexible (spring-damper).
    name : str
        The Function's name.
    snap : float
        Passed to `dynamics.arm_terms` (and used for the arms' potential energy).

    Returns
    -------
    casadi.Function
        Common subexpressions shared (``ca.cse``).

    Raises
    ------
    SpecError
        When the arms, grasps or modes do not fit together, or a chain fails
        `dynamics.check_chain`.
    """
    chains, grasps = list(chains), list(grasps)
    _check(chains, grasps, modes)
    ns = [ch.n for ch in chains]
    N = sum(ns)
    q, qd = ca.SX.sym("q", N + 7), ca.SX.sym("qd", N + 6)
    tau, wrench = ca.SX.sym("tau", N), ca.SX.sym("wrench", 6)
    layout = _layout(chains)
    P = ca.SX.sym("params", layout[-1][1] + layout[-1][2])
    field = {f: P[a:a + s] for f, a, s in layout}
    g = field["gravity"]

    # the object
    p, qw, qv = q[N:N + 3], q[N + 3], q[N + 4:N + 7]
    v, w = qd[N:N + 3], qd[N + 3:N + 6]
    R = so3.quat_matrix(qw, qv)
    m = field["object.m"]
    ib = field["object.I_b"]
    Ib = ca.vertcat(ca.horzcat(ib[0], ib[1], ib[2]), ca.horzcat(ib[1], ib[3], ib[4]), ca.horzcat(ib[2], ib[4], ib[5]))
    I = dyn._rotate_symmetric(R, Ib)
    Iinv = dyn._rotate_symmetric(R, _inverse_sym3(Ib))
    Iw = ca.mtimes(I, w)
    F_obj = m * g + wrench[0:3]
    M_obj = wrench[3:6] - so3.cross(w, Iw)
    energy = 0.5 * m * ca.dot(v, v) + 0.5 * ca.dot(w, Iw) - m * ca.dot(g, p)
    power = ca.dot(wrench[0:3], v) + ca.dot(wrench[3:6], w)

    arm_eqs, rigid_arms, gw = [], [], [None] * len(chains)  # arm_eqs: H qdd_i = rhs per arm
    at = 0
    for i, (ch, kind, mode) in enumerate(zip(chains, grasps, modes)):
        n = ch.n
        qi, qdi, ti = q[at:at + n], qd[at:at + n], tau[at:at + n]
        f_ = {f: field[f"arm{i}.{f}"] for f in ARM_FIELDS}
        terms = dyn.arm_terms(ch, snap=snap, name=f"arm{i}_terms")
        pt, Rt, J, Jdq, H, C = terms(qi, qdi, f_["base_pos"], f_["base_rpy"], g, f_["damping"], f_["rotor"])
        Rt = ca.reshape(Rt, 3, 3).T  # row-major
        r = ca.mtimes(R, f_["grasp_pos"])
        s = p + r
        Rg = ca.mtimes(R, so3.rpy_matrix(f_["grasp_rpy"]))
        energy = energy + 0.5 * ca.dot(qdi, ca.mtimes(H, qdi)) + _arm_potential(ch, qi, f_["base_pos"], f_["base_rpy"], g, snap)
        power = power + ca.dot(ti, qdi) - ca.dot(f_["damping"] * qdi, qdi)
        rhs = ti - C
        if mode == "F":
            vt, wt = ca.mtimes(J[0:3, :], qdi), ca.mtimes(J[3:6, :], qdi)
            e, edot = s - pt, v + so3.cross(w, r) - vt
            f = f_["k"] * e + f_["d"] * edot
            energy = energy + 0.5 * f_["k"] * ca.dot(e, e)
            power = power - f_["d"] * ca.dot(edot, edot)
            F_obj = F_obj - f
            M_obj = M_obj - so3.cross(r, f)
            tip = ca.vertcat(f, ca.SX.zeros(3))
            gw[i] = -f
            if kind == "weld":
                th = so3.log_rotation(ca.mtimes(Rg, Rt.T))
                mt = f_["k_rot"] * th + f_["d_rot"] * (w - wt)
                energy = energy + 0.5 * f_["k_rot"] * ca.dot(th, th)
                power = power - f_["d_rot"] * ca.dot(w - wt, w - wt)
                M_obj = M_obj - mt
                tip = ca.vertcat(f, mt)
                gw[i] = ca.vertcat(-f, -mt)
            rhs = rhs + ca.mtimes(J.T, tip)
        rows = 3 if kind == "point" else 6
        if mode == "R":
            # constraint rows on (qd_i, v, w): [J_i, -1, [r]x] for the position, [J_i, 0, -1] for the orientation
            Ao = ca.vertcat(ca.horzcat(-ca.SX.eye(3), so3.skew(r)), ca.horzcat(ca.SX.zeros(3, 3), -ca.SX.eye(3)))[:rows, :]
            b = Jdq[:rows] - ca.vertcat(so3.cross(w, so3.cross(w, r)), ca.SX.zeros(3))[:rows]
            rigid_arms.append((i, at, n, J[:rows, :], Ao, b))
        arm_eqs.append((H, rhs, n, at))
        at += n

    # free accelerations and, per rigid arm, H^-1 J_c^T
    qdd_f, HinvJT = ca.SX.zeros(N + 6), {}
    for idx, (H, rhs, n, a0) in enumerate(arm_eqs):
        cols = [rhs]
        rig = [ra for ra in rigid_arms if ra[0] == idx]
        if rig:
            cols.append(rig[0][3].T)
        sol = _ldl_solve(H, ca.horzcat(*cols))
        qdd_f[a0:a0 + n] = sol[:, 0]
        if rig:
            HinvJT[idx] = sol[:, 1:]
    qdd_f[N:N + 3] = F_obj / m
    qdd_f[N + 3:N + 6] = ca.mtimes(Iinv, M_obj)
    qdd = qdd_f
    if rigid_arms:
        Minv_o = ca.diagcat(ca.SX.eye(3) / m, Iinv)
        # the Schur complement S = A M^-1 A^T, from M^-1 A^T by blocks (arm rows, object rows)
        blocks = []
        for (i, a0, n, Jc, Ao, b) in rigid_arms:
            blocks.append((HinvJT[i], ca.mtimes(Minv_o, Ao.T)))
        S_rows = []
        for (i, a0, n, Jc, Ao, b) in rigid_arms:
            row = []
            for (j, _, _, Jcj, Aoj, _), (hj, oj) in zip(rigid_arms, blocks):
                blk = ca.mtimes(Ao, oj)
                if i == j:
                    blk = blk + ca.mtimes(Jc, hj)
                row.append(blk)
            S_rows.append(ca.horzcat(*row))
        S = ca.vertcat(*S_rows)
        resid = ca.vertcat(*[ca.mtimes(Jc, qdd_f[a0:a0 + n]) + ca.mtimes(Ao, qdd_f[N:N + 6]) + b
                             for (i, a0, n, Jc, Ao, b) in rigid_arms])
        lam = _ldl_solve(S, resid)
        qdd = ca.SX(qdd_f)
        at_l = 0
        for (i, a0, n, Jc, Ao, b), (hj, oj) in zip(rigid_arms, blocks):
            rows = Jc.size1()
            li = lam[at_l:at_l + rows]
            qdd[a0:a0 + n] = qdd[a0:a0 + n] - ca.mtimes(hj, li)
            qdd[N:N + 6] = qdd[N:N + 6] - ca.mtimes(oj, li)
            gw[i] = li  # -A^T lambda on the object: force lambda_p at s_i, moment lambda_o
            at_l += rows
    outs = ca.cse([ca.densify(x) for x in (qdd, ca.vertcat(*gw), energy, power)])
    return ca.Function(name, [q, qd, tau, wrench, P], outs, list(INPUTS), list(OUTPUTS))
