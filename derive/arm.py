"""Lagrangian dynamics of one planar 2-link revolute arm, derived in SymPy.

The arm is written in terms of the cosines and sines of its two *absolute* link angles,
(c1, s1) of a1 = theta1 and (c12, s12) of a12 = theta1 + theta2, instead of the angles themselves.
Every result is then a polynomial in these trig values, the joint rates and the parameters, so the
kernels need no transcendental function once the trig values are known; a rigid arm gets them
from closed-form inverse kinematics with one square root and no atan2.

Derivatives with respect to the joint angles use the chain rule on the trig variables:
    d/dtheta1 = D(a1) + D(a12),   d/dtheta2 = D(a12),   D(a) = -s(a) d/dc(a) + c(a) d/ds(a).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class ArmModel:
    """SymPy expressions of one arm. Inputs: `trig` (c1, s1, c12, s12), `rates` (w1, w2),
    `params` (the ARM_PARAMS used here) and `gravity` (gx, gy). Outputs are SymPy matrices."""
    trig: tuple
    rates: tuple
    params: dict
    gravity: tuple
    ee: sp.Matrix        # (2, 1) end-effector position
    J: sp.Matrix         # (2, 2) d ee / d theta
    Jdq: sp.Matrix       # (2, 1) Jdot qdot
    H: sp.Matrix         # (2, 2) mass matrix
    C: sp.Matrix         # (2, 1) velocity and gravity terms: H qdd + C = tau + J^T f_ee
    T: sp.Expr           # kinetic energy
    V: sp.Expr           # gravitational potential energy


def derive_arm() -> ArmModel:
    c1, s1, c12, s12 = sp.symbols("c1 s1 c12 s12", real=True)
    w1, w2 = sp.symbols("w1 w2", real=True)
    names = ("base_x", "base_y", "l1", "l2", "m1", "m2", "I1", "I2", "com1_a", "com1_p", "com2_a", "com2_p")
    P = {n: sp.Symbol(n, real=True) for n in names}
    gx, gy = sp.symbols("gravity_x gravity_y", real=True)

    def R(c, s):
        return sp.Matrix([[c, -s], [s, c]])

    def D(expr, c, s):
        return -s * sp.diff(expr, c) + c * sp.diff(expr, s)

    def d_theta1(e):
        return D(e, c1, s1) + D(e, c12, s12)

    def d_theta2(e):
        return D(e, c12, s12)

    base = sp.Matrix([P["base_x"], P["base_y"]])
    u1 = sp.Matrix([c1, s1])
    u12 = sp.Matrix([c12, s12])
    r1 = base + R(c1, s1) * sp.Matrix([P["com1_a"], P["com1_p"]])
    r2 = base + P["l1"] * u1 + R(c12, s12) * sp.Matrix([P["com2_a"], P["com2_p"]])
    ee = base + P["l1"] * u1 + P["l2"] * u12
    rates = sp.Matrix([w1, w2])

    def velocity(r):  # dr/dt = sum_j dr/dtheta_j * w_j
        return d_theta1(r) * w1 + d_theta2(r) * w2

    v1, v2 = velocity(r1), velocity(r2)
    om1, om2 = w1, w1 + w2
    T = sp.Rational(1, 2) * (P["m1"] * (v1.T * v1)[0] + P["I1"] * om1 ** 2
                             + P["m2"] * (v2.T * v2)[0] + P["I2"] * om2 ** 2)
    T = sp.expand(T)
    g = sp.Matrix([gx, gy])
    V = sp.expand(-(P["m1"] * (g.T * r1)[0] + P["m2"] * (g.T * r2)[0]))

    H = sp.Matrix(2, 2, lambda a, b: sp.expand(sp.diff(T, rates[a], rates[b])))
    p_mom = H * rates                                   # dT/dqdot (T is quadratic in the rates)
    dTdq = sp.Matrix([d_theta1(T), d_theta2(T)])
    dVdq = sp.Matrix([d_theta1(V), d_theta2(V)])
    dpdt_vel = sp.Matrix([d_theta1(p_mom[a]) * w1 + d_theta2(p_mom[a]) * w2 for a in range(2)])
    C = (dpdt_vel - dTdq + dVdq).applyfunc(sp.expand)

    J = sp.Matrix.hstack(d_theta1(ee), d_theta2(ee))
    Jq = J * rates
    Jdq = (sp.Matrix([d_theta1(Jq[a]) * w1 + d_theta2(Jq[a]) * w2 for a in range(2)])).applyfunc(sp.expand)
    return ArmModel(trig=(c1, s1, c12, s12), rates=(w1, w2), params=P, gravity=(gx, gy),
                    ee=ee, J=J, Jdq=Jdq, H=H, C=C, T=T, V=V)
