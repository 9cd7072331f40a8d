"""The closed-chain model of a cooperative system, built as CasADi SX graphs.

Per-arm terms come from the SymPy derivation in `arm.py`; this module assembles the system:
grasp constraints and their Jacobians, the grasp matrix and the virtual-linkage maps, and the
reduced equations of motion.

Reduced equations (see docs/model.md for the derivation). For a rigid grasp i the end-effector
acceleration equals the grasp-point acceleration, J_i qdd_i + Jdq_i = G_i^T zdd_o + c_i with
c_i = -omega^2 r_i; the arm's equation H_i qdd_i + C_i = tau_i - J_i^T f_i then gives
f_i = J_i^-T (tau_i - C_i) - Lambda_i (G_i^T zdd_o + c_i - Jdq_i), Lambda_i = J_i^-T H_i J_i^-1.
Substituted into the object's Newton-Euler equation M_o zdd_o = w + m_o g + sum_i G_i f_i:

    K_o zdd_o = V_o,   K_o = M_o + sum_rigid G_i Lambda_i G_i^T,
    V_o = w + m_o g + sum_rigid G_i [J_i^-T (tau_i - C_i) - Lambda_i (c_i - Jdq_i)] + sum_flex G_i f_i.

A flexible arm keeps its own coordinates: H_i qdd_i = tau_i - C_i - J_i^T f_i with the
spring-damper force f_i = k_i (p_i - s_i) + d_i (pdot_i - sdot_i). The independent coordinates are
z = (x, y, phi, joints of the flexible arms); K = blockdiag(K_o, H_flex...), V = (V_o, ...).
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import sympy as sp

from coopdyn.model.planar.spec import arm_dyn_names, param_names

from .arm import derive_arm


def sympy_arm_to_casadi(n: int = 2) -> ca.Function:
    m = derive_arm(n)
    pnames = list(m.params)
    ins = list(m.trig) + list(m.rates) + [m.params[nm] for nm in pnames] + list(m.gravity)
    outs = [m.ee, m.J, m.Jdq, m.H, m.C, sp.Matrix([m.T]), sp.Matrix([m.V])]
    flat = [e for M in outs for e in M.T]  # column-major, as CasADi reshapes
    f = sp.lambdify(ins, flat, modules=[{}], cse=True)
    trig, rates = ca.SX.sym("trig", 2 * n), ca.SX.sym("rates", n)
    ap, g = ca.SX.sym("ap", len(pnames)), ca.SX.sym("g", 2)
    vals = f(*ca.vertsplit(trig), *ca.vertsplit(rates), *ca.vertsplit(ap), *ca.vertsplit(g))
    vals = [ca.SX(v) for v in vals]
    sizes = [(2, 1), (2, n), (2, 1), (n, n), (n, 1), (1, 1), (1, 1)]
    res, k = [], 0
    for r, c in sizes:
        res.append(ca.reshape(ca.vertcat(*vals[k:k + r * c]), r, c))
        k += r * c
    return ca.Function("arm_terms", [trig, rates, ap, g], res,
                       ["trig", "rates", "ap", "g"], ["ee", "J", "Jdq", "H", "C", "T", "V"])


_ARM_TERMS: dict[int, ca.Function] = {}


def arm_terms(n: int = 2):
    """The arm-terms Function of an n-link arm: the SymPy Lagrangian (arm.py) for the paper's
    2-link arms, recursive kinematics and Newton-Euler (arm_recursive.py, the same quantities in
    a third of the operations) for three links and more."""
    if n not in _ARM_TERMS:
        if n == 2:
            _ARM_TERMS[n] = sympy_arm_to_casadi(n)
        else:
            from .arm_recursive import arm_terms_recursive
            _ARM_TERMS[n] = arm_terms_recursive(n)
    return _ARM_TERMS[n]


def n_dyn(n: int) -> int:
    """How many leading arm parameters the SymPy Lagrangian takes (2 + 5n)."""
    return len(arm_dyn_names(n))


_N_DYN = n_dyn(2)  # the paper's 2-link arms: base, l, m, I, com (12)


@dataclass(frozen=True)
class ArmInfo:
    """Structure of one arm: links, grasp kind, independent and dependent joints (0-based),
    offsets of its joints in q and of its wrench components in the stacked grasp wrench."""
    n: int
    kind: str
    independent: tuple
    dependent: tuple
    q_off: int
    w_off: int

    @property
    def m(self) -> int:
        return 3 if self.kind == "weld" else 2


def arm_infos(structure) -> list[ArmInfo]:
    """ArmInfo per arm from an int (2-link point arms) or SystemSpec.structure()["arms"]."""
    if isinstance(structure, int):
        structure = [{"n_links": 2, "kind": "point", "independent": []}] * structure
    out, qo, wo = [], 0, 0
    for a in structure:
        n, kind = int(a["n_links"]), a["kind"]
        ind = tuple(a["independent"])
        dep = tuple(j for j in range(n) if j not in ind)
        out.append(ArmInfo(n, kind, ind, dep, qo, wo))
        qo += n
        wo += 3 if kind == "weld" else 2
    return out


class Params:
    """Named views of the run-time parameter vector p (an SX column), and the structure."""

    def __init__(self, structure):
        self.arms = arm_infos(structure)
        self.n = len(self.arms)
        self.nj = sum(a.n for a in self.arms)
        self.nq = self.nj + 3
        self.nw = sum(a.m for a in self.arms)
        self.welds = [i for i, a in enumerate(self.arms) if a.kind == "weld"]
        self.names = param_names([(a.n, a.kind) for a in self.arms])
        self.p = ca.SX.sym("p", len(self.names))
        self.index = {nm: i for i, nm in enumerate(self.names)}

    def arm(self, i: int, name: str):
        return self.p[self.index[f"arm{i + 1}.{name}"]]

    def arm_vec(self, i: int, prefix: str):
        return ca.vertcat(*[self.arm(i, f"{prefix}{j + 1}") for j in range(self.arms[i].n)])

    def arm_dyn(self, i: int):
        k = self.index[f"arm{i + 1}.base_x"]
        return self.p[k:k + n_dyn(self.arms[i].n)]

    def g(self, name: str):
        return self.p[self.index[name]]

    @property
    def gravity(self):
        return ca.vertcat(self.g("gravity_x"), self.g("gravity_y"))

    def joints(self, i: int, v):
        """Arm i's slice of a joint-indexed vector (q, qd, tau)."""
        a = self.arms[i]
        return v[a.q_off:a.q_off + a.n]


def perp(r):
    return ca.vertcat(-r[1], r[0])


def cross2(r, f):
    return r[0] * f[1] - r[1] * f[0]


def inv2(M):
    det = M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    return ca.vertcat(ca.horzcat(M[1, 1], -M[0, 1]), ca.horzcat(-M[1, 0], M[0, 0])) / det, det


def ldl_solve(K, B):
    """Solve K X = B for symmetric positive definite K (n x n SX), without square roots."""
    n = K.shape[0]
    L = [[None] * n for _ in range(n)]
    D = [None] * n
    for j in range(n):
        D[j] = K[j, j] - sum((L[j][k] ** 2 * D[k] for k in range(j)), ca.SX(0))
        for i in range(j + 1, n):
            L[i][j] = (K[i, j] - sum((L[i][k] * L[j][k] * D[k] for k in range(j)), ca.SX(0))) / D[j]
    cols = []
    for c in range(B.shape[1]):
        y = [None] * n
        for i in range(n):
            y[i] = B[i, c] - sum((L[i][k] * y[k] for k in range(i)), ca.SX(0))
        x = [None] * n
        for i in reversed(range(n)):
            x[i] = y[i] / D[i] - sum((L[k][i] * x[k] for k in range(i + 1, n)), ca.SX(0))
        cols.append(ca.vertcat(*x))
    return ca.horzcat(*cols)


def inv3(M):
    """Inverse of a 3x3 SX matrix by its adjugate, and its determinant."""
    a = [[M[r, c] for c in range(3)] for r in range(3)]
    cof = [[a[(r + 1) % 3][(c + 1) % 3] * a[(r + 2) % 3][(c + 2) % 3]
            - a[(r + 1) % 3][(c + 2) % 3] * a[(r + 2) % 3][(c + 1) % 3] for c in range(3)] for r in range(3)]
    det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2]
    inv = ca.vertcat(*[ca.horzcat(*[cof[c][r] for c in range(3)]) for r in range(3)]) / det
    return inv, det


def inv_small(M):
    return inv2(M) if M.shape[0] == 2 else inv3(M)


def trig_of_angles(*th):
    """(cos, sin) of the absolute link angles, th = joint angles (th_1 absolute, then relative)."""
    out, a = [], None
    for t in th:
        a = t if a is None else a + t
        out += [ca.cos(a), ca.sin(a)]
    return ca.vertcat(*out)


def ik_trig(P: Params, i: int, target, origin=None, lengths=None):
    """Closed-form two-link IK: trig (c1, s1, c12, s12) of the two (virtual) links from `origin`
    (default the arm's base) with `lengths` (default l1, l2) putting the tip at target, and
    (c2, s2) of the elbow, sign(s2) = the arm's elbow parameter.

    Out of reach gives NaN (the square root of a negative number), which the callers report.
    """
    if origin is None:
        origin = ca.vertcat(P.arm(i, "base_x"), P.arm(i, "base_y"))
    l1, l2 = (P.arm(i, "l1"), P.arm(i, "l2")) if lengths is None else lengths
    dx = target[0] - origin[0]
    dy = target[1] - origin[1]
    d2 = dx * dx + dy * dy
    c2 = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    s2 = P.arm(i, "elbow") * ca.sqrt(1 - c2 * c2)
    a, b = l1 + l2 * c2, l2 * s2
    c1 = (a * dx + b * dy) / d2
    s1 = (a * dy - b * dx) / d2
    c12 = (dx - l1 * c1) / l2
    s12 = (dy - l1 * s1) / l2
    return ca.vertcat(c1, s1, c12, s12), c2, s2


def rotate_trig(c, s, cr, sr):
    """(cos, sin) of a + r from those of a and r."""
    return c * cr - s * sr, s * cr + c * sr


def chain_ik(P: Params, i: int, target, th, psi=None):
    """Recover arm i's dependent joints in closed form (see runtime/model/planar/geometry.chain_ik for the
    construction): the two IK joints j < k solve a two-link problem on the rigid groups of links
    between them (group A = links j..k-1, group B = links k..end, or ..n-2 for a weld, whose last
    link is at absolute angle psi). th: SX list of the arm's joint angles, only the independent
    entries used.

    Returns the trig (2n) of the absolute link angles, the elbow (c2, s2) of the virtual two-link
    problem, and a function giving the recovered relative angle of a dependent joint (atan2).
    """
    a = P.arms[i]
    n = a.n
    j, k = a.dependent[0], a.dependent[1]
    n_eff = n - 1 if a.kind == "weld" else n
    L = [P.arm(i, f"l{m + 1}") for m in range(n)]
    tgt = target
    if a.kind == "weld":
        cp, sp_ = ca.cos(psi), ca.sin(psi)
        tgt = ca.vertcat(target[0] - L[n - 1] * cp, target[1] - L[n - 1] * sp_)
    trig = [None] * n
    origin = ca.vertcat(P.arm(i, "base_x"), P.arm(i, "base_y"))
    a_prev = None
    for m in range(j):  # the links before j: independent joints only
        a_prev = th[m] if a_prev is None else a_prev + th[m]
        trig[m] = (ca.cos(a_prev), ca.sin(a_prev))
        origin = origin + L[m] * ca.vertcat(*trig[m])

    def group(first, last):  # links first..last-1 in the frame of link `first`
        if last - first == 1:
            return None, L[first]
        rel, V = [(ca.SX(1), ca.SX(0))], ca.vertcat(L[first], 0)
        b = None
        for m in range(first + 1, last):
            b = th[m] if b is None else b + th[m]
            cb, sb = ca.cos(b), ca.sin(b)
            rel.append((cb, sb))
            V = V + L[m] * ca.vertcat(cb, sb)
        return (rel, V), ca.sqrt(ca.dot(V, V))

    gA, LA = group(j, k)
    gB, LB = group(k, n_eff)
    tr2, c2, s2 = ik_trig(P, i, tgt, origin, (LA, LB))

    def place(g, first, c, s, Lg):
        if g is None:
            trig[first] = (c, s)
            return
        rel, V = g
        for m, (cb, sb) in enumerate(rel):  # a_m = dir - alpha + beta_m
            cr = (cb * V[0] + sb * V[1]) / Lg
            sr = (sb * V[0] - cb * V[1]) / Lg
            trig[first + m] = rotate_trig(c, s, cr, sr)

    place(gA, j, tr2[0], tr2[1], LA)
    place(gB, k, tr2[2], tr2[3], LB)
    if a.kind == "weld":
        trig[n - 1] = (cp, sp_)

    def rel_angle(m):
        if m == j and j == 0:
            return ca.atan2(trig[0][1], trig[0][0])
        if m == k and gA is None and gB is None:
            return ca.atan2(s2, c2)
        c0, s0 = trig[m - 1] if m > 0 else (ca.SX(1), ca.SX(0))
        c1, s1 = trig[m]
        return ca.atan2(s1 * c0 - c1 * s0, c1 * c0 + s1 * s0)

    return ca.vertcat(*[x for cs in trig for x in cs]), c2, s2, rel_angle


class Object:
    """Object pose quantities: position, rotation, grasp offsets r_i = R g_i and rates."""

    def __init__(self, P: Params, pose, twist):
        self.x, self.y, self.phi = pose[0], pose[1], pose[2]
        self.c, self.s = ca.cos(self.phi), ca.sin(self.phi)
        self.v = twist[0:2]
        self.om = twist[2]
        self.twist = twist
        self.kinds = [a.kind for a in P.arms]
        self.r, self.s_pt, self.s_vel = [], [], []
        for i in range(P.n):
            gx, gy = P.arm(i, "grasp_x"), P.arm(i, "grasp_y")
            r = ca.vertcat(self.c * gx - self.s * gy, self.s * gx + self.c * gy)
            self.r.append(r)
            self.s_pt.append(ca.vertcat(self.x, self.y) + r)
            self.s_vel.append(self.v + self.om * perp(r))

    def GiT(self, i):  # (m, 3): grasp-point velocity (and, for a weld, angular velocity) = GiT * twist
        r = self.r[i]
        rows = [ca.horzcat(1, 0, -r[1]), ca.horzcat(0, 1, r[0])]
        if self.kinds[i] == "weld":
            rows.append(ca.horzcat(0, 0, 1))
        return ca.vertcat(*rows)

    def grasp_vel(self, i):
        return ca.vertcat(self.s_vel[i], self.om) if self.kinds[i] == "weld" else self.s_vel[i]

    def grasp_acc_bias(self, i):  # grasp-point acceleration = GiT zdd + this
        c = -self.om ** 2 * self.r[i]
        return ca.vertcat(c, 0) if self.kinds[i] == "weld" else c


@dataclass
class ArmState:
    """One arm's terms at its trig values and joint rates. Joint damping (b) enters C
    (H qdd + C = tau - Jc^T f) and rotor inertia (Ir) H and T. `psi`: the continuous absolute
    angle of the last link when the joint angles are known (flexible weld springs)."""
    trig: ca.SX
    qd: ca.SX
    psi: ca.SX = None
    ee: ca.SX = None
    J: ca.SX = None
    Jdq: ca.SX = None
    H: ca.SX = None
    C: ca.SX = None
    T: ca.SX = None
    V: ca.SX = None
    Jc: ca.SX = None      # constraint Jacobian: J, plus a row of ones for a weld
    Jdqc: ca.SX = None

    def evaluate(self, P: Params, i: int):
        a = P.arms[i]
        self.ee, self.J, self.Jdq, self.H, self.C, self.T, self.V = arm_with_drives(
            a.n, self.trig, self.qd, P.arm_dyn(i), P.arm_vec(i, "b"), P.arm_vec(i, "Ir"), P.gravity)
        if a.kind == "weld":
            self.Jc = ca.vertcat(self.J, ca.SX.ones(1, a.n))
            self.Jdqc = ca.vertcat(self.Jdq, 0)
        else:
            self.Jc, self.Jdqc = self.J, self.Jdq
        return self


def arm_with_drives(n, trig, qd, dyn, b, Ir, g):
    """arm_terms of an n-link arm plus its drives: joint damping b (in C) and reflected rotor
    inertia Ir (in H and T). Returns ee, J, Jdq, H, C, T, V."""
    ee, J, Jdq, H, C, T, V = arm_terms(n)(trig, qd, dyn, g)
    return ee, J, Jdq, H + ca.diag(Ir), C + b * qd, T + 0.5 * ca.dot(Ir, qd * qd), V


def arm_from_angles(P: Params, i: int, th, qd):
    """The evaluated ArmState of arm i at joint angles th (list of SX) and rates qd; psi = the
    last link's absolute angle (their sum)."""
    return ArmState(trig_of_angles(*th), qd, psi=sum(th[1:], th[0])).evaluate(P, i)


def rigid_velocity(P: Params, i: int, obj: Object, trig, thd_ind):
    """Joint rates (n) of rigid arm i moving with the object: Jc_D thd_D + Jc_I thd_I = G_i^T twist."""
    a = P.arms[i]
    J0 = ArmState(trig, ca.SX.zeros(a.n)).evaluate(P, i).Jc
    JD = ca.horzcat(*[J0[:, j] for j in a.dependent])
    JDinv, _ = inv_small(JD)
    rhs = obj.grasp_vel(i)
    if a.independent:
        JI = ca.horzcat(*[J0[:, j] for j in a.independent])
        rhs = rhs - JI @ thd_ind
    thd_dep = JDinv @ rhs
    out = [None] * a.n
    for c, j in enumerate(a.dependent):
        out[j] = thd_dep[c]
    for c, j in enumerate(a.independent):
        out[j] = thd_ind[c]
    return ca.vertcat(*out)


def flex_wrench(P: Params, i: int, obj: Object, a: ArmState):
    """Spring-damper wrench of flexible grasp i on the object: force (2), plus moment for a weld."""
    stretch = a.ee - obj.s_pt[i]
    rel_vel = a.J @ a.qd - obj.s_vel[i]
    f = P.arm(i, "k") * stretch + P.arm(i, "d") * rel_vel
    if P.arms[i].kind == "weld":
        twist = a.psi - obj.phi - P.arm(i, "angle")
        m = P.arm(i, "k_rot") * twist + P.arm(i, "d_rot") * (ca.sum1(a.qd) - obj.om)
        f = ca.vertcat(f, m)
    return f


def _embed(rows_of, n, cols):
    """n x cols SX with row rows_of[c] = given row vectors (others zero)."""
    M = ca.SX.zeros(n, cols)
    for j, row in rows_of.items():
        M[j, :] = row
    return M


def dynamics(P: Params, mode: str, obj: Object, arms: list, tau, w):
    """Reduced dynamics (docs/model.md). mode: one letter per arm, 'R' rigid or 'F' flexible.

    z = (x, y, phi, independent joints of the rigid arms, joints of the flexible arms), in arm
    order. Returns a dict: zdd_o (3), qdd per arm (list), f per arm (list of 2 or 3: the wrench
    of the end-effector on the object), zdd (nz), K (nz x nz), V (nz).
    """
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    K_o = ca.diag(ca.vertcat(m_o, m_o, I_o))
    V_o = w + ca.vertcat(m_o * P.gravity, 0)
    info, f, qdd = {}, {}, {}
    flex_rows, red = [], []   # red: rigid arms with independent joints
    for i, a in enumerate(arms):
        ai = P.arms[i]
        tau_i = P.joints(i, tau)
        GiT = obj.GiT(i)
        if mode[i] == "R":
            c_acc = obj.grasp_acc_bias(i)
            if not ai.independent:
                Ji, _ = inv_small(a.Jc)
                Lam = Ji.T @ a.H @ Ji
                K_o = K_o + GiT.T @ Lam @ GiT
                V_o = V_o + GiT.T @ (Ji.T @ (tau_i - a.C) - Lam @ (c_acc - a.Jdqc))
                info[i] = (Ji, c_acc)
            else:
                JD = ca.horzcat(*[a.Jc[:, j] for j in ai.dependent])
                JI = ca.horzcat(*[a.Jc[:, j] for j in ai.independent])
                JDinv, _ = inv_small(JD)
                A_o, A_I, a0 = JDinv @ GiT, -JDinv @ JI, JDinv @ (c_acc - a.Jdqc)
                S_o = _embed({j: A_o[c, :] for c, j in enumerate(ai.dependent)}, ai.n, 3)
                S_I = _embed({j: A_I[c, :] for c, j in enumerate(ai.dependent)}
                             | {j: ca.SX.eye(len(ai.independent))[c, :] for c, j in enumerate(ai.independent)},
                             ai.n, len(ai.independent))
                s0 = _embed({j: a0[c] for c, j in enumerate(ai.dependent)}, ai.n, 1)
                HS_o, HS_I = a.H @ S_o, a.H @ S_I
                gen = tau_i - a.C - a.H @ s0
                K_o = K_o + S_o.T @ HS_o
                V_o = V_o + S_o.T @ gen
                red.append((i, S_o, S_I, s0, S_I.T @ HS_o, S_I.T @ HS_I, S_I.T @ gen, JDinv))
        else:
            f[i] = flex_wrench(P, i, obj, a)
            V_o = V_o + GiT.T @ f[i]
            rhs = tau_i - a.C - a.Jc.T @ f[i]
            flex_rows.append((i, rhs))
            qdd[i] = inv2(a.H)[0] @ rhs if ai.n == 2 else ldl_solve(a.H, rhs)
    nr = 3 + sum(len(P.arms[i].independent) for i, *_ in red)
    if red:
        K_r = ca.SX.zeros(nr, nr)
        K_r[0:3, 0:3] = K_o
        V_r = [V_o]
        k = 3
        for i, S_o, S_I, s0, KIo, KII, VI, _ in red:
            ni = KII.shape[0]
            K_r[k:k + ni, 0:3] = KIo
            K_r[0:3, k:k + ni] = KIo.T
            K_r[k:k + ni, k:k + ni] = KII
            V_r.append(VI)
            k += ni
        V_r = ca.vertcat(*V_r)
        zdd_r = ldl_solve(K_r, V_r)
    else:
        K_r, V_r = K_o, V_o
        zdd_r = ldl_solve(K_o, V_o)
    zdd_o = zdd_r[0:3]
    for i, a in enumerate(arms):
        if mode[i] == "R" and i in info:
            Ji, c_acc = info[i]
            tau_i = P.joints(i, tau)
            qdd[i] = Ji @ (obj.GiT(i) @ zdd_o + c_acc - a.Jdqc)
            f[i] = Ji.T @ (tau_i - a.C - a.H @ qdd[i])
    k = 3
    for i, S_o, S_I, s0, _, _, _, JDinv in red:
        ni = S_I.shape[1]
        a, ai = arms[i], P.arms[i]
        qdd[i] = S_o @ zdd_o + S_I @ zdd_r[k:k + ni] + s0
        k += ni
        res = P.joints(i, tau) - a.C - a.H @ qdd[i]
        f[i] = JDinv.T @ ca.vertcat(*[res[j] for j in ai.dependent])
    nz = nr + sum(P.arms[i].n for i, _ in flex_rows)
    K = ca.SX.zeros(nz, nz)
    K[0:nr, 0:nr] = K_r
    V = [V_r]
    k = nr
    zdd = [zdd_r]
    for i, rhs in flex_rows:
        ni = P.arms[i].n
        K[k:k + ni, k:k + ni] = arms[i].H
        V.append(rhs)
        zdd.append(qdd[i])
        k += ni
    return {"zdd_o": zdd_o, "qdd": [qdd[i] for i in range(P.n)], "f": [f[i] for i in range(P.n)],
            "zdd": ca.vertcat(*zdd), "K": K, "V": ca.vertcat(*V)}


def energy_power(P: Params, mode: str, obj: Object, arms: list, tau, w):
    """Total mechanical energy (kinetic incl. rotors + gravity + grasp springs) and the power of
    torques, wrench, grasp dampers and joint dampers (dE/dt must equal it)."""
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    E = 0.5 * m_o * ca.dot(obj.v, obj.v) + 0.5 * I_o * obj.om ** 2
    E = E - m_o * ca.dot(P.gravity, ca.vertcat(obj.x, obj.y))
    power = ca.dot(w, obj.twist)
    for i, a in enumerate(arms):
        E = E + a.T + a.V
        power = power + ca.dot(P.joints(i, tau), a.qd) - ca.dot(P.arm_vec(i, "b"), a.qd * a.qd)
        if mode[i] == "F":
            stretch = a.ee - obj.s_pt[i]
            rel_vel = a.J @ a.qd - obj.s_vel[i]
            E = E + 0.5 * P.arm(i, "k") * ca.dot(stretch, stretch)
            power = power - P.arm(i, "d") * ca.dot(rel_vel, rel_vel)
            if P.arms[i].kind == "weld":
                tw = a.psi - obj.phi - P.arm(i, "angle")
                rate = ca.sum1(a.qd) - obj.om
                E = E + 0.5 * P.arm(i, "k_rot") * tw * tw
                power = power - P.arm(i, "d_rot") * rate * rate
    return E, power


def internal_map(P: Params, obj: Object, links):
    """G (3 x nw), E (nw x ni), E_bar (ni x nw) at the object's current orientation; nw = 2 per
    point grasp + 3 per weld, ni = len(links) + number of welds (docs/model.md)."""
    n, nw = P.n, P.nw
    G = ca.SX.zeros(3, nw)
    for i in range(n):
        o, m = P.arms[i].w_off, P.arms[i].m
        G[:, o:o + m] = obj.GiT(i).T
    E = ca.SX.zeros(nw, len(links) + len(P.welds))
    for c, (i, j) in enumerate(links):
        d = obj.r[j] - obj.r[i]
        e = d / ca.sqrt(ca.dot(d, d))
        oi, oj = P.arms[i].w_off, P.arms[j].w_off
        E[oi:oi + 2, c] = -e
        E[oj:oj + 2, c] = e
    if P.welds:
        Gf = ca.SX(G)
        for i in P.welds:
            Gf[:, P.arms[i].w_off + 2] = 0
        bal = -Gf.T @ ldl_solve(Gf @ Gf.T, ca.vertcat(0, 0, 1))
        for c, i in enumerate(P.welds):
            col = ca.SX(bal)
            col[P.arms[i].w_off + 2] = 1
            E[:, len(links) + c] = col
    E_bar = ldl_solve(E.T @ E, E.T)
    return G, E, E_bar


def stack(vs):
    return ca.vertcat(*vs)


def row_major(M):
    """Matrix -> row-major column vector, the layout every kernel output uses."""
    return ca.vec(M.T)
