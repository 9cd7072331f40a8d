"""Lagrangian dynamics of one planar serial arm with n revolute links, derived in SymPy.

The arm is written in terms of the cosines and sines of its *absolute* link angles
a_j = theta_1 + ... + theta_j, (c_j, s_j) for j = 1..n (named c1, s1, c12, s12, c123, ... as the
angle sums they stand for), instead of the angles themselves. Every result is then a polynomial
in these trig values, the joint rates and the parameters, so the kernels need no transcendental
function once the trig values are known; a rigid arm gets them from closed-form inverse
kinematics with one square root and no atan2.

Derivatives with respect to the joint angles use the chain rule on the trig variables:
    d/dtheta_k = sum_{j >= k} D(a_j),   D(a) = -s(a) d/dc(a) + c(a) d/ds(a),
since theta_k (relative) turns every link from k on. For n = 2 this is exactly the 2-link
derivation of the paper's arms (same symbols, same expressions).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from coopdyn.model.planar.spec import arm_dyn_names


@dataclass(frozen=True)
class ArmModel:
    """SymPy expressions of one n-link arm. Inputs: `trig` (c1, s1, c12, s12, ...: 2n),
    `rates` (w1..wn), `params` (arm_dyn_names(n)) and `gravity` (gx, gy). Outputs are SymPy
    matrices; joint damping and rotor inertia are added in model.py (they are not in T, V)."""
    n: int
    trig: tuple
    rates: tuple
    params: dict
    gravity: tuple
    ee: sp.Matrix        # (2, 1) end-effector (tip of the last link) position
    J: sp.Matrix         # (2, n) d ee / d theta
    Jdq: sp.Matrix       # (2, 1) Jdot qdot
    H: sp.Matrix         # (n, n) mass matrix
    C: sp.Matrix         # (n, 1) velocity and gravity terms: H qdd + C = tau + J^T f_ee
    T: sp.Expr           # kinetic energy
    V: sp.Expr           # gravitational potential energy


def trig_names(n: int) -> list[str]:
    """c1, s1, c12, s12, c123, s123, ... (absolute angle of link j = sum of the first j joints)."""
    out = []
    for j in range(1, n + 1):
        tag = "".join(str(k) for k in range(1, j + 1)) if n <= 9 else f"_{j}"
        out += [f"c{tag}", f"s{tag}"]
    return out


@lru_cache(maxsize=None)
def derive_arm(n: int = 2) -> ArmModel:
    tr = sp.symbols(" ".join(trig_names(n)), real=True)
    cs = [(tr[2 * j], tr[2 * j + 1]) for j in range(n)]
    w = sp.symbols(" ".join(f"w{j}" for j in range(1, n + 1)), real=True)
    w = tuple(w) if n > 1 else (w,)
    P = {nm: sp.Symbol(nm, real=True) for nm in arm_dyn_names(n)}
    gx, gy = sp.symbols("gravity_x gravity_y", real=True)

    def R(c, s):
        return sp.Matrix([[c, -s], [s, c]])

    def D(expr, c, s):
        return -s * sp.diff(expr, c) + c * sp.diff(expr, s)

    def d_theta(e, k):  # derivative with respect to joint k (0-based)
        return sum((D(e, *cs[j]) for j in range(k + 1, n)), D(e, *cs[k]))

    base = sp.Matrix([P["base_x"], P["base_y"]])
    u = [sp.Matrix([c, s]) for c, s in cs]
    l = [P[f"l{j + 1}"] for j in range(n)]
    coms, joint = [], base
    for j in range(n):
        coms.append(joint + R(*cs[j]) * sp.Matrix([P[f"com{j + 1}_a"], P[f"com{j + 1}_p"]]))
        joint = joint + l[j] * u[j]
    ee = joint
    rates = sp.Matrix(w)

    def velocity(r):  # dr/dt = sum_k dr/dtheta_k * w_k
        return sum((d_theta(r, k) * w[k] for k in range(1, n)), d_theta(r, 0) * w[0])

    T = 0
    om = 0
    for j in range(n):
        v = velocity(coms[j])
        om = om + w[j]
        T = T + P[f"m{j + 1}"] * (v.T * v)[0] + P[f"I{j + 1}"] * om ** 2
    T = sp.expand(sp.Rational(1, 2) * T)
    g = sp.Matrix([gx, gy])
    V = sp.expand(-sum((P[f"m{j + 1}"] * (g.T * coms[j])[0] for j in range(n)), 0))

    H = sp.Matrix(n, n, lambda a, b: sp.expand(sp.diff(T, rates[a], rates[b])))
    p_mom = H * rates                                   # dT/dqdot (T is quadratic in the rates)

    def ddt(e):  # time derivative through the angles (e has no rate-dependence to track here)
        return sum((d_theta(e, k) * w[k] for k in range(1, n)), d_theta(e, 0) * w[0])

    dTdq = sp.Matrix([d_theta(T, k) for k in range(n)])
    dVdq = sp.Matrix([d_theta(V, k) for k in range(n)])
    dpdt_vel = sp.Matrix([ddt(p_mom[a]) for a in range(n)])
    C = (dpdt_vel - dTdq + dVdq).applyfunc(sp.expand)

    J = sp.Matrix.hstack(*[d_theta(ee, k) for k in range(n)])
    Jq = J * rates
    Jdq = (sp.Matrix([ddt(Jq[a]) for a in range(2)])).applyfunc(sp.expand)
    return ArmModel(n=n, trig=tuple(tr), rates=tuple(w), params=P, gravity=(gx, gy),
                    ee=ee, J=J, Jdq=Jdq, H=H, C=C, T=T, V=V)
