"""Many penalty contacts with regularised Coulomb friction, as CasADi expressions.

A *pair* is one wall (a half-plane) and one point of the object. Every pair is a penalty contact;
the wrench on the object is the sum over pairs. The model (docs/contacts.md):

    r = R(phi) c                    contact point c [m] (object frame) in world axes
    p = (x, y) + r                  world contact point [m]
    v_c = (vx, vy) + omega perp(r)  its velocity [m/s], perp(a) = (-a_y, a_x)
    delta = -n . (p - w)            depth behind the wall [m] (> 0 in contact)
    lam = max(0, K delta - D n . v_c) if delta > 0 else 0          normal force [N], never pulls
    t = perp(n) = (-n_y, n_x)       wall tangent
    v_t = t . v_c                   sliding velocity [m/s]
    f_t = -mu lam v_t / sqrt(v_t^2 + v_eps^2)                       friction [N], |f_t| < mu lam
    F = lam n + f_t t               force on the object [N]
    wrench = (F, r x F)             at the object's centre of mass [N, N m]

The normal force is exactly `task.wall_wrench`'s. With mu = 0 the friction term is an exact +0.0
that is subtracted (x - 0.0 == x bit for bit, signed zeros included), so a single pair with mu = 0
reproduces `task.wall_wrench` bit for bit.

Pair parameters (PAIR_PARAMS order, 10 per pair): unit normal (nx, ny) pointing into free space,
a point on the wall (wx, wy) [m], the contact point (cx, cy) in the object frame [m], stiffness
K [N/m], damping D [N s/m], friction coefficient mu [-] and regularisation velocity v_eps [m/s]
(> 0; below about v_eps the friction acts like a viscous damper of coefficient mu lam / v_eps).
"""
from __future__ import annotations

import casadi as ca

from ..codegen.kernel import Kernel, finish as _finish

PAIR_PARAMS = ("nx", "ny", "wx", "wy", "cx", "cy", "K", "D", "mu", "v_eps")
N_PAIR = len(PAIR_PARAMS)


def pair_contact(pose, twist, pp):
    """One wall and one object point: force, wrench, world point and depth.

    Parameters
    ----------
    pose : casadi.SX, (3,)
        Object pose (x, y [m], phi [rad]).
    twist : casadi.SX, (3,)
        Object twist (vx, vy [m/s], omega [rad/s]).
    pp : casadi.SX, (10,)
        Pair parameters in PAIR_PARAMS order.

    Returns
    -------
    F : casadi.SX, (2,)
        Force of the wall on the object [N] (normal plus friction).
    wrench : casadi.SX, (3,)
        That force at the object's centre of mass: (Fx, Fy [N], r x F [N m]).
    point : casadi.SX, (2,)
        World contact point [m].
    depth : casadi.SX, (1,)
        Penetration delta [m], > 0 in contact.
    """
    nx, ny, wx, wy, cx, cy, K, D, mu, v_eps = ca.vertsplit(pp)
    # normal force: the same expressions, in the same order, as task.wall_wrench
    c, s = ca.cos(pose[2]), ca.sin(pose[2])
    rc = ca.vertcat(c * cx - s * cy, s * cx + c * cy)
    pc = pose[0:2] + rc
    vc = twist[0:2] + twist[2] * ca.vertcat(-rc[1], rc[0])
    n = ca.vertcat(nx, ny)
    delta = -ca.dot(n, pc - ca.vertcat(wx, wy))
    lam = ca.if_else(delta > 0, ca.fmax(0, K * delta - D * ca.dot(n, vc)), 0)
    Fn = lam * n
    Mn = rc[0] * Fn[1] - rc[1] * Fn[0]
    # friction: g = -f_t = mu lam v_t / sqrt(v_t^2 + v_eps^2), its force -g t and moment r x (-g t) are
    # subtracted from the normal force's. With mu = 0 (mu < 0 is refused by the parser) the subtracted
    # terms are the literal +0.0 of if_else, and x - 0.0 is x bit for bit (-0.0 included), so F and
    # the wrench are task.wall_wrench's exactly; a 0/0 at v_eps = 0 never shows then either. (The
    # normal moment is built from Fn, not from F: CasADi moves products into if_else nodes, so
    # r x (Fn - 0) would round signed zeros differently from wall_wrench's r x Fn.)
    t = ca.vertcat(-ny, nx)
    vt = ca.dot(t, vc)
    g = mu * lam * vt / ca.sqrt(vt * vt + v_eps * v_eps)
    Ff = g * t
    slip = mu > 0
    F = Fn - ca.if_else(slip, Ff, ca.SX.zeros(2))
    M = Mn - ca.if_else(slip, rc[0] * Ff[1] - rc[1] * Ff[0], 0)
    return F, ca.vertcat(F, M), pc, delta


def contacts(pose, twist, cp, n_pairs):
    """Every pair of `cp` and their resultant wrench.

    Parameters
    ----------
    pose, twist : casadi.SX, (3,)
        Object pose (x, y [m], phi [rad]) and twist (vx, vy [m/s], omega [rad/s]).
    cp : casadi.SX, (10 n_pairs,)
        The pairs' parameters, pair after pair, each in PAIR_PARAMS order.
    n_pairs : int
        Number of pairs (>= 1).

    Returns
    -------
    forces : casadi.SX, (2 n_pairs,)
        Force of each pair on the object [N], (Fx, Fy) pair after pair.
    points : casadi.SX, (2 n_pairs,)
        World contact points [m], pair after pair.
    depths : casadi.SX, (n_pairs,)
        Penetrations [m], > 0 in contact.
    wrench : casadi.SX, (3,)
        Resultant wrench at the centre of mass (Fx, Fy [N], Mz [N m]): the pairs' wrenches summed
        in pair order (for n_pairs = 1, the pair's wrench itself).
    """
    n_pairs = int(n_pairs)
    if n_pairs < 1:
        raise ValueError(f"contacts: n_pairs must be >= 1, got {n_pairs}")
    if cp.numel() != N_PAIR * n_pairs:
        raise ValueError(f"contacts: cp has {cp.numel()} entries, expected {N_PAIR} x {n_pairs}")
    Fs, ps, ds, total = [], [], [], None
    for k in range(n_pairs):
        F, wr, pc, d = pair_contact(pose, twist, cp[N_PAIR * k:N_PAIR * (k + 1)])
        Fs.append(F)
        ps.append(pc)
        ds.append(d)
        total = wr if total is None else total + wr
    return ca.vertcat(*Fs), ca.vertcat(*ps), ca.vertcat(*ds), total


def contact_kernel(sys_name, n_pairs):
    """The kernel f"{sys_name}_contacts{n_pairs}": (pose 3, twist 3, pairs 10 n_pairs) ->
    (force 2 n_pairs, point 2 n_pairs, depth n_pairs, wrench 3)."""
    name = f"{sys_name}_contacts{n_pairs}"
    x, v = ca.SX.sym("pose", 3), ca.SX.sym("twist", 3)
    cp = ca.SX.sym("pairs", N_PAIR * n_pairs)
    F, pc, d, wr = contacts(x, v, cp, n_pairs)
    fn = _finish(name, [x, v, cp], [F, pc, d, wr], ["pose", "twist", "pairs"], ["force", "point", "depth", "wrench"])
    return Kernel(name, fn,
                  f"Penalty contacts with regularised Coulomb friction, {n_pairs} (wall, object point) pairs "
                  f"of {N_PAIR} parameters each ({', '.join(PAIR_PARAMS)}): each pair's force on the object "
                  f"(2 per pair, N), world contact point (2 per pair, m) and penetration (1 per pair, m, > 0 in "
                  "contact), and the resultant wrench at the centre of mass (3).")
