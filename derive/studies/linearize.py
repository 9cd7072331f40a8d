"""The sampled closed loop over one control period as a CasADi function, and its Jacobian: the
discrete-time map x_next = Phi(x) of coopdyn.linearize (docs/stability.md).

The state of the sampled loop is x = (y, s, u): the plant's minimal state y (2 nz), the law's
states s (nx) and the torques u (nj) applied over the last period (the grasp-force sensor reads the
plant under them at the next sample). One period: recover q, qd from y; the wall's wrench; the
grasp forces under u (if the law measures them); the law; saturation at +-tau_max; n_sub RK4
steps with the wall in every stage. Phi(x) = (y after the steps, the law's next states, the
saturated torques). With the input anti_windup = 1 the law's anti-windup states keep their values while
any command is beyond its limit, as the loop holds them (their rows of A are then the
identity's); anti_windup = 0 always advances them.
"""
from __future__ import annotations

import casadi as ca

from ..planar import kernels as K
from ..laws import law as L

PERIOD_INPUTS = ("x", "p", "params", "sched", "task", "wall", "w", "q0", "qref", "tau_max", "t", "dt", "measuring",
                 "anti_windup")
PERIOD_OUTPUTS = ("x_next", "A")


def period_function(name: str, law: L.LawFile, structure, links, mode: str, n_sub: int, n_pairs=None):
    """(CasADi Function PERIOD_INPUTS -> (x_next, A = d x_next / d x, row-major), sizes dict)."""
    ks = {k.name.rsplit("_", 1)[-1]: k.fn for k in K.mode_kernels(name, structure, links, mode)
          + K.contact_mode_kernels(name, structure, links, mode, n_pairs)}
    ck = {k.name.rsplit("_", 1)[-1]: k.fn for k in K.control_kernels(name, structure, links, n_pairs)}
    law_fn, layout = L.law_function(f"{name}_law", law, structure, links)
    P = K.M.Params(structure)
    nz = K.nz_of(mode, P)
    ny, nx, nj = 2 * nz, layout["sizes"]["states"], P.nj
    nwp = K.contact_model(n_pairs)[0]
    sz = {"x": ny + nx + nj, "p": P.p.numel(), "params": layout["sizes"]["params"], "sched": layout["sizes"]["sched"],
          "task": 9, "wall": nwp, "w": 3, "q0": nj, "qref": nj, "tau_max": nj, "t": 1, "dt": 1, "measuring": 1,
          "anti_windup": 1}
    s = {k: ca.MX.sym(k, v) for k, v in sz.items()}
    x = s["x"]
    y, xs, u = x[:ny], x[ny:ny + nx], x[ny + nx:]
    q, qd, _ = ks["state"](y, s["qref"], s["p"])
    _, Fc, _, _ = ck["wall"](q[nj:], qd[nj:], s["wall"])
    fm = ks["fmeas"](y, u, s["w"], s["p"], s["wall"]) * s["measuring"]
    dt_c = s["dt"] * n_sub
    tau_cmd, xs_next, *_ = law_fn(s["t"], dt_c, q, qd, Fc, fm, s["measuring"], xs, s["p"], s["params"],
                                       s["task"], s["sched"], s["q0"])
    tau = ca.fmin(ca.fmax(tau_cmd, -s["tau_max"]), s["tau_max"])
    # the loop's anti-windup: while any command is beyond its limit, those states keep their values
    aw = [bool(a) for _, size, a in layout["states"] for _ in range(int(size))]
    if any(aw):
        tm = s["tau_max"]
        sat = ca.logic_and(s["anti_windup"] > 0,
                           sum(ca.logic_or(tau_cmd[i] > tm[i], tau_cmd[i] < -tm[i]) for i in range(nj)) > 0)
        xs_next = ca.vertcat(*[ca.if_else(sat, xs[i], xs_next[i]) if aw[i] else xs_next[i] for i in range(nx)])
    yk = y
    for _ in range(n_sub):
        yk = ks["cstep"](yk, tau, s["w"], s["p"], s["wall"], s["dt"])
    x_next = ca.vertcat(yk, xs_next, tau)
    A = ca.jacobian(x_next, x)
    mx = ca.Function(name, [s[k] for k in PERIOD_INPUTS], [x_next, ca.vec(A.T)], list(PERIOD_INPUTS),
                     list(PERIOD_OUTPUTS))
    # one flat SX graph with common subexpressions shared: a third of the MX version's C, which
    # calls every kernel's derivative functions separately
    sx = mx.expand()
    ins = sx.sx_in()
    outs = ca.cse([ca.densify(o) for o in sx.call(ins)])
    fn = ca.Function(name, ins, outs, list(PERIOD_INPUTS), list(PERIOD_OUTPUTS))
    return fn, {"ny": ny, "nx": nx, "nj": nj, "n": sz["x"], "sizes": sz}
