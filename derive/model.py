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

from coopdyn.spec import ARM_PARAMS, param_names

from .arm import derive_arm


def sympy_arm_to_casadi() -> ca.Function:
    m = derive_arm()
    pnames = list(m.params)
    ins = list(m.trig) + list(m.rates) + [m.params[n] for n in pnames] + list(m.gravity)
    outs = [m.ee, m.J, m.Jdq, m.H, m.C, sp.Matrix([m.T]), sp.Matrix([m.V])]
    flat = [e for M in outs for e in M.T]  # column-major, as CasADi reshapes
    f = sp.lambdify(ins, flat, modules=[{}], cse=True)
    trig, rates = ca.SX.sym("trig", 4), ca.SX.sym("rates", 2)
    ap, g = ca.SX.sym("ap", len(pnames)), ca.SX.sym("g", 2)
    vals = f(*ca.vertsplit(trig), *ca.vertsplit(rates), *ca.vertsplit(ap), *ca.vertsplit(g))
    vals = [ca.SX(v) for v in vals]
    sizes = [(2, 1), (2, 2), (2, 1), (2, 2), (2, 1), (1, 1), (1, 1)]
    res, k = [], 0
    for r, c in sizes:
        res.append(ca.reshape(ca.vertcat(*vals[k:k + r * c]), r, c))
        k += r * c
    return ca.Function("arm_terms", [trig, rates, ap, g], res,
                       ["trig", "rates", "ap", "g"], ["ee", "J", "Jdq", "H", "C", "T", "V"])


ARM_TERMS = None


def arm_terms():
    global ARM_TERMS
    if ARM_TERMS is None:
        ARM_TERMS = sympy_arm_to_casadi()
    return ARM_TERMS


# SymPy's arm parameters are the first 12 of ARM_PARAMS, in the same order.
_N_DYN = 12
assert ARM_PARAMS[:_N_DYN] == ("base_x", "base_y", "l1", "l2", "m1", "m2", "I1", "I2",
                               "com1_a", "com1_p", "com2_a", "com2_p")


class Params:
    """Named views of the run-time parameter vector p (an SX column)."""

    def __init__(self, n_arms: int):
        self.n = n_arms
        self.names = param_names(n_arms)
        self.p = ca.SX.sym("p", len(self.names))
        self.index = {nm: i for i, nm in enumerate(self.names)}

    def arm(self, i: int, name: str):
        return self.p[self.index[f"arm{i + 1}.{name}"]]

    def arm_dyn(self, i: int):
        k = self.index[f"arm{i + 1}.base_x"]
        return self.p[k:k + _N_DYN]

    def g(self, name: str):
        return self.p[self.index[name]]

    @property
    def gravity(self):
        return ca.vertcat(self.g("gravity_x"), self.g("gravity_y"))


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


def trig_of_angles(th1, th2):
    a12 = th1 + th2
    return ca.vertcat(ca.cos(th1), ca.sin(th1), ca.cos(a12), ca.sin(a12))


def ik_trig(P: Params, i: int, target):
    """Closed-form IK of arm i: trig (c1, s1, c12, s12) and (c2, s2) putting its tip at target.

    Out of reach gives NaN (the square root of a negative number), which the callers report.
    """
    l1, l2 = P.arm(i, "l1"), P.arm(i, "l2")
    dx = target[0] - P.arm(i, "base_x")
    dy = target[1] - P.arm(i, "base_y")
    d2 = dx * dx + dy * dy
    c2 = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    s2 = P.arm(i, "elbow") * ca.sqrt(1 - c2 * c2)
    a, b = l1 + l2 * c2, l2 * s2
    c1 = (a * dx + b * dy) / d2
    s1 = (a * dy - b * dx) / d2
    c12 = (dx - l1 * c1) / l2
    s12 = (dy - l1 * s1) / l2
    return ca.vertcat(c1, s1, c12, s12), c2, s2


class Object:
    """Object pose quantities: position, rotation, grasp offsets r_i = R g_i and rates."""

    def __init__(self, P: Params, pose, twist):
        self.x, self.y, self.phi = pose[0], pose[1], pose[2]
        self.c, self.s = ca.cos(self.phi), ca.sin(self.phi)
        self.v = twist[0:2]
        self.om = twist[2]
        self.twist = twist
        self.r, self.s_pt, self.s_vel = [], [], []
        for i in range(P.n):
            gx, gy = P.arm(i, "grasp_x"), P.arm(i, "grasp_y")
            r = ca.vertcat(self.c * gx - self.s * gy, self.s * gx + self.c * gy)
            self.r.append(r)
            self.s_pt.append(ca.vertcat(self.x, self.y) + r)
            self.s_vel.append(self.v + self.om * perp(r))

    def GiT(self, i):  # (2, 3): grasp-point velocity = GiT * twist
        r = self.r[i]
        return ca.vertcat(ca.horzcat(1, 0, -r[1]), ca.horzcat(0, 1, r[0]))


@dataclass
class ArmState:
    trig: ca.SX
    qd: ca.SX
    ee: ca.SX = None
    J: ca.SX = None
    Jdq: ca.SX = None
    H: ca.SX = None
    C: ca.SX = None
    T: ca.SX = None
    V: ca.SX = None

    def evaluate(self, P: Params, i: int):
        self.ee, self.J, self.Jdq, self.H, self.C, self.T, self.V = arm_terms()(
            self.trig, self.qd, P.arm_dyn(i), P.gravity)
        return self


def dynamics(P: Params, mode: str, obj: Object, arms: list, tau, w):
    """Reduced dynamics. mode: one letter per arm, 'R' rigid or 'F' flexible.

    Returns a dict: zdd_o (3), qdd per arm (list of 2), f per arm (list of 2), K (nz x nz), V (nz),
    spring stretch and relative velocity per flexible arm.
    """
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    K_o = ca.diag(ca.vertcat(m_o, m_o, I_o))
    V_o = w + ca.vertcat(m_o * P.gravity, 0)
    c_acc, Jinv, Lam, f, qdd = {}, {}, {}, {}, {}
    flex_rows = []
    for i, a in enumerate(arms):
        tau_i = tau[2 * i:2 * i + 2]
        GiT = obj.GiT(i)
        if mode[i] == "R":
            Ji, _ = inv2(a.J)
            Jinv[i] = Ji
            Lam[i] = Ji.T @ a.H @ Ji
            c_acc[i] = -obj.om ** 2 * obj.r[i]
            K_o = K_o + GiT.T @ Lam[i] @ GiT
            V_o = V_o + GiT.T @ (Ji.T @ (tau_i - a.C) - Lam[i] @ (c_acc[i] - a.Jdq))
        else:
            stretch = a.ee - obj.s_pt[i]
            rel_vel = a.J @ a.qd - obj.s_vel[i]
            f[i] = P.arm(i, "k") * stretch + P.arm(i, "d") * rel_vel
            V_o = V_o + GiT.T @ f[i]
            rhs = tau_i - a.C - a.J.T @ f[i]
            flex_rows.append((i, rhs))
            Hi, _ = inv2(a.H)
            qdd[i] = Hi @ rhs
    zdd_o = ldl_solve(K_o, V_o)
    for i, a in enumerate(arms):
        if mode[i] == "R":
            tau_i = tau[2 * i:2 * i + 2]
            qdd[i] = Jinv[i] @ (obj.GiT(i) @ zdd_o + c_acc[i] - a.Jdq)
            f[i] = Jinv[i].T @ (tau_i - a.C - a.H @ qdd[i])
    nz = 3 + 2 * len(flex_rows)
    K = ca.SX.zeros(nz, nz)
    K[0:3, 0:3] = K_o
    V = [V_o]
    for k, (i, rhs) in enumerate(flex_rows):
        K[3 + 2 * k:5 + 2 * k, 3 + 2 * k:5 + 2 * k] = arms[i].H
        V.append(rhs)
    return {"zdd_o": zdd_o, "qdd": [qdd[i] for i in range(P.n)], "f": [f[i] for i in range(P.n)],
            "K": K, "V": ca.vertcat(*V)}


def energy_power(P: Params, mode: str, obj: Object, arms: list, tau, w):
    """Total mechanical energy (kinetic + gravity + springs) and the power of torques, wrench
    and grasp dampers (dE/dt must equal it)."""
    m_o, I_o = P.g("m_obj"), P.g("I_obj")
    E = 0.5 * m_o * ca.dot(obj.v, obj.v) + 0.5 * I_o * obj.om ** 2
    E = E - m_o * ca.dot(P.gravity, ca.vertcat(obj.x, obj.y))
    power = ca.dot(w, obj.twist)
    for i, a in enumerate(arms):
        E = E + a.T + a.V
        power = power + ca.dot(tau[2 * i:2 * i + 2], a.qd)
        if mode[i] == "F":
            stretch = a.ee - obj.s_pt[i]
            rel_vel = a.J @ a.qd - obj.s_vel[i]
            E = E + 0.5 * P.arm(i, "k") * ca.dot(stretch, stretch)
            power = power - P.arm(i, "d") * ca.dot(rel_vel, rel_vel)
    return E, power


def internal_map(P: Params, obj: Object, links):
    """G (3 x 2n), E (2n x nl), E_bar (nl x 2n) at the object's current orientation."""
    n = P.n
    G = ca.SX.zeros(3, 2 * n)
    for i in range(n):
        G[:, 2 * i:2 * i + 2] = obj.GiT(i).T
    E = ca.SX.zeros(2 * n, len(links))
    for c, (i, j) in enumerate(links):
        d = obj.r[j] - obj.r[i]
        e = d / ca.sqrt(ca.dot(d, d))
        E[2 * i:2 * i + 2, c] = -e
        E[2 * j:2 * j + 2, c] = e
    E_bar = ldl_solve(E.T @ E, E.T)
    return G, E, E_bar


def stack(vs):
    return ca.vertcat(*vs)


def row_major(M):
    """Matrix -> row-major column vector, the layout every kernel output uses."""
    return ca.vec(M.T)
