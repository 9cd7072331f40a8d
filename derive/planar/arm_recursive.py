"""Terms of one planar n-link arm by recursive kinematics and recursive Newton-Euler, in CasADi.

The same quantities as the SymPy Lagrangian of `arm.py` (ee, J, Jdot qd, H, C, T, V) from the
same inputs (trig values of the absolute link angles, joint rates, arm parameters, gravity), in
O(n^2) operations instead of the Lagrangian's expanded polynomials: the kernels of arms with three
or more links use these (the paper's 2-link arms keep the SymPy expressions, so their kernels do
not change); tests/test_arm_and_primitives.py checks the two formulations against each other.

With u_j = (c_j, s_j), perp(a) = (-a_y, a_x), joint positions o_1 = base, o_{j+1} = o_j + l_j u_j,
centres of mass r_j = o_j + com_a,j u_j + com_p,j perp(u_j) and absolute link rates
W_j = w_1 + ... + w_j (theta_k relative turns every link from k on):

* dr_j/dtheta_k = perp(r_j - o_k) for k <= j (0 otherwise), so J[:, k] = perp(ee - o_k) and
  H_ab = sum_{j >= max(a, b)} [m_j (r_j - o_a) . (r_j - o_b) + I_j];
* with qdd = 0 every link's angular acceleration is zero and point accelerations are centripetal,
  a(o_{j+1}) = a(o_j) - W_j^2 l_j u_j, a(r_j) = a(o_j) - W_j^2 (r_j - o_j), starting from
  a(o_1) = -g (gravity as a base acceleration): C = tau(q, qd, qdd = 0) of Newton-Euler,
  C_k = sum_{j >= k} (r_j - o_k) x m_j a(r_j);  Jdot qd = a(ee) + g (the tip's acceleration at qdd = 0).
"""
from __future__ import annotations

import casadi as ca

from coopdyn.model.planar.spec import arm_dyn_names


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _perp(a):
    return ca.vertcat(-a[1], a[0])


def arm_terms_recursive(n: int) -> ca.Function:
    """CasADi Function (trig (2n), rates (n), ap (2 + 5n), g (2)) -> ee, J (2xn), Jdq, H (nxn), C, T, V."""
    trig, rates = ca.SX.sym("trig", 2 * n), ca.SX.sym("rates", n)
    names = arm_dyn_names(n)
    ap, g = ca.SX.sym("ap", len(names)), ca.SX.sym("g", 2)
    P = {nm: ap[i] for i, nm in enumerate(names)}
    u = [ca.vertcat(trig[2 * j], trig[2 * j + 1]) for j in range(n)]
    o = [ca.vertcat(P["base_x"], P["base_y"])]
    for j in range(n):
        o.append(o[j] + P[f"l{j + 1}"] * u[j])
    ee = o[n]
    rc = [o[j] + P[f"com{j + 1}_a"] * u[j] + P[f"com{j + 1}_p"] * _perp(u[j]) for j in range(n)]
    W, acc = [], None
    for j in range(n):
        acc = rates[j] if acc is None else acc + rates[j]
        W.append(acc)
    m = [P[f"m{j + 1}"] for j in range(n)]
    inertia = [P[f"I{j + 1}"] for j in range(n)]

    J = ca.horzcat(*[_perp(ee - o[k]) for k in range(n)])
    H = ca.SX.zeros(n, n)
    d = {(j, k): rc[j] - o[k] for j in range(n) for k in range(j + 1)}
    for a in range(n):
        for b in range(a, n):
            h = 0
            for j in range(b, n):
                h = h + m[j] * ca.dot(d[(j, a)], d[(j, b)]) + inertia[j]
            H[a, b] = h
            H[b, a] = h
    # Newton-Euler at qdd = 0 with gravity as a base acceleration
    a_o = -g
    force = []
    for j in range(n):
        W2 = W[j] * W[j]
        a_c = a_o - W2 * (rc[j] - o[j])
        force.append(m[j] * a_c)
        a_o = a_o - W2 * P[f"l{j + 1}"] * u[j]
    Jdq = a_o + g
    C = ca.vertcat(*[sum((_cross(d[(j, k)], force[j]) for j in range(k + 1, n)), _cross(d[(k, k)], force[k]))
                     for k in range(n)])
    v = []  # centre-of-mass velocities: sum_k perp(r_j - o_k) w_k
    for j in range(n):
        vj = rates[0] * _perp(d[(j, 0)])
        for k in range(1, j + 1):
            vj = vj + rates[k] * _perp(d[(j, k)])
        v.append(vj)
    T = 0.5 * sum((m[j] * ca.dot(v[j], v[j]) + inertia[j] * W[j] * W[j] for j in range(1, n)),
                  m[0] * ca.dot(v[0], v[0]) + inertia[0] * W[0] * W[0])
    V = -sum((m[j] * ca.dot(g, rc[j]) for j in range(1, n)), m[0] * ca.dot(g, rc[0]))
    return ca.Function("arm_terms", [trig, rates, ap, g], [ee, J, Jdq, H, C, T, V],
                       ["trig", "rates", "ap", "g"], ["ee", "J", "Jdq", "H", "C", "T", "V"])
