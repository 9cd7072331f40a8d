"""The task environment as CasADi expressions: the planned S-shaped object path and the
penalty wall (obstacle).

Path parameters (run-time, PATH_PARAMS order): start pose (x0, y0, phi0), travel L along x and A
along y, start time t0 and duration T. With tau = clamp((t - t0) / T, 0, 1) and the quintic
rest-to-rest timing law s = 10 tau^3 - 15 tau^4 + 6 tau^5 (continuous acceleration):

    x(s) = x0 + L s,   y(s) = y0 + A (s - sin(2 pi s) / (2 pi)),   phi(s) = phi0 + atan2(y'(s), x'(s))

The curve is an S: it leaves and arrives parallel to the x axis and its curvature changes sign at
s = 1/2 (the inflection point). The orientation follows the direction of the desired velocity,
offset so that it starts at phi0 (L > 0; with L = A = 0 the path is the fixed pose (x0, y0, phi0)). Velocities and accelerations are exact time derivatives (CasADi
differentiates the expressions).

Wall parameters (WALL_PARAMS order): unit normal (nx, ny) pointing into free space, a point on the
wall (wx, wy), the contact point of the object in the object frame (cx, cy), stiffness K and
damping D. With penetration delta = -n . (x + R c - w) and contact-point velocity v_c, the wall
pushes with F = max(0, K delta - D n . v_c) n while delta > 0, and never pulls.
"""
from __future__ import annotations

import math

import casadi as ca

PATH_PARAMS = ("x0", "y0", "phi0", "L", "A", "t0", "T")
WALL_PARAMS = ("nx", "ny", "wx", "wy", "cx", "cy", "K", "D")


def path_expressions(t, pp):
    """Desired pose, velocity, acceleration (3 each) at time t (SX scalar); pp: SX (7,)."""
    x0, y0, phi0, L, A, t0, T = ca.vertsplit(pp)
    tau = ca.fmin(ca.fmax((t - t0) / T, 0), 1)
    s = tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)
    xs = x0 + L * s
    ys = y0 + A * (s - ca.sin(2 * math.pi * s) / (2 * math.pi))
    dxs = L
    dys = A * (1 - ca.cos(2 * math.pi * s))
    # heading of the path; a path with L = 0 has none and keeps phi0 (and needs A = 0: run() checks)
    phis = phi0 + ca.if_else(dxs != 0, ca.atan2(dys, dxs), 0)
    pose = ca.vertcat(xs, ys, phis)
    vel = ca.jacobian(pose, t)
    acc = ca.jacobian(vel, t)
    return pose, vel, acc


def wall_wrench(pose, twist, wp):
    """Wall force (2), the wrench it puts on the object at its centre of mass (3), the world
    contact point (2) and the penetration (1). wp: SX (8,)."""
    nx, ny, wx, wy, cx, cy, K, D = ca.vertsplit(wp)
    c, s = ca.cos(pose[2]), ca.sin(pose[2])
    rc = ca.vertcat(c * cx - s * cy, s * cx + c * cy)
    pc = pose[0:2] + rc
    vc = twist[0:2] + twist[2] * ca.vertcat(-rc[1], rc[0])
    n = ca.vertcat(nx, ny)
    delta = -ca.dot(n, pc - ca.vertcat(wx, wy))
    lam = ca.if_else(delta > 0, ca.fmax(0, K * delta - D * ca.dot(n, vc)), 0)
    F = lam * n
    wrench = ca.vertcat(F, rc[0] * F[1] - rc[1] * F[0])
    return F, wrench, pc, delta
