"""Forward sensitivities of the compiled closed loop (docs/sensitivity.md): the tangent kernels
the compiled loops call beside their own kernels when `coopdyn.sensitivity` asks for gradients,
and the C driver that propagates them.

The loop's state between control samples is x = (y, s, u): the plant's minimal state, the law's
states and the torques held since the last sample. theta = (p, lp, wp): the plant's, the law's and
the wall's parameters. For a direction (a column of S = dx/dtheta and its seed dtheta):

- at a control sample, `sample` differentiates what the loop does there: recover q, qd from y;
  the wall's wrench; the grasp forces under u (when measuring); the law; the saturation the loop
  applied (its flags are inputs: a saturated torque does not respond); and the integral costs'
  samples (coopdyn.signals: pose, end-effector, internal-force, torque and contact-force
  errors squared) from the record row under the new torques. Outputs: the costs c (5), and the
  tangents of the law's next states, of the applied torques and of c;
- at every RK4 step, `step` gives the step itself, y_next = cstep(y, tau, w, p, wp, dt), and its
  tangent dy_next = dcstep/d(y, tau, p, wp) . seed: one function, so the tangent reuses every
  nominal value of the step, and the loop takes y_next from it instead of calling cstep.

Both are printed by `simd.tangent_kernel`: what does not depend on the seeds is computed once,
as CasADi's scalar C computes it (so y_next is cstep's, bit for bit, and a sensitivity run's
trajectory is the plain run's), the tangents over SIMD lanes. Seeds of the parameter kinds no
direction moves (plant, law, wall: `KINDS`) are left out when the kernels are generated, so a
gradient in the gains does not pay for the plant parameters' derivatives.
"""
from __future__ import annotations

import casadi as ca

from ..planar import kernels as K
from ..laws import law as L
from ..codegen import simd

COST_TERMS = ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "contact_force_sq")
SAMPLE_INPUTS = ("y", "xs", "u", "p", "lp", "wp", "rho2", "sched", "task", "w", "q0", "qref", "tau_max", "t",
                 "dt_c", "measuring", "sat", "dy", "dxs", "du", "dth", "drho2", "dq0")
SAMPLE_OUTPUTS = ("c", "dxs_next", "dtau", "dc")
STEP_INPUTS = ("y", "tau", "w", "p", "wp", "dt", "dy", "dtau", "dth")
STEP_OUTPUTS = ("y_next", "dy_next")
SAMPLE_SEEDS = ("dy", "dxs", "du", "dth", "drho2", "dq0")
STEP_SEEDS = ("dy", "dtau", "dth")
# The parameter kinds, in theta's order: the plant's p, the law's lp, the wall's wp.
KINDS = ("plant", "law", "wall")


def tangent_functions(name: str, law: L.LawFile, structure, links, mode: str, n_pairs=None, kinds=KINDS):
    """(sample, step, sizes): the two tangent functions (SX, one direction) of the sampled loop.

    Parameters
    ----------
    name : str
        The system's name (kernel names).
    law : LawFile
        The control law.
    structure, links :
        SystemSpec.structure()["arms"] and the virtual links.
    mode : str
        Grasp mode (e.g. "FFF").
    n_pairs : int or None
        Contact pairs (None: the single legacy wall).
    kinds : sequence of str
        The parameter kinds (among KINDS) a direction may move; the seeds of the others are zero
        in these functions (their dth entries are not read).

    Returns
    -------
    sample : casadi.Function
        SAMPLE_INPUTS -> SAMPLE_OUTPUTS.
    step : casadi.Function
        STEP_INPUTS -> STEP_OUTPUTS: the contact-aware RK4 step and its tangent.
    sizes : dict
        ny, nx, nj, nw, np, nlp, nwp, nth, the kinds and the sizes of every input.

    Raises
    ------
    ValueError
        An unknown kind.
    """
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise ValueError(f"kinds: {bad} are not parameter kinds (known: {', '.join(KINDS)})")
    ks = {k.name.rsplit("_", 1)[-1]: k.fn for k in K.mode_kernels(name, structure, links, mode)
          + K.contact_mode_kernels(name, structure, links, mode, n_pairs)}
    ck = {k.name.rsplit("_", 1)[-1]: k.fn for k in K.control_kernels(name, structure, links, n_pairs)}
    law_fn, layout = L.law_function(f"{name}_law", law, structure, links)
    P = K.M.Params(structure)
    nz = K.nz_of(mode, P)
    ny, nx, nj, n_arms = 2 * nz, layout["sizes"]["states"], P.nj, P.n
    nwp = K.contact_model(n_pairs)[0]
    npar, nlp, nsch = P.p.numel(), layout["sizes"]["params"], layout["sizes"]["sched"]
    nth = npar + nlp + nwp
    rec = K.record_layout(structure, len(links), n_pairs)
    off, pos = {}, 0
    for nm, sz in rec:
        off[nm] = (pos, sz)
        pos += sz
    sz = {"y": ny, "xs": nx, "u": nj, "p": npar, "lp": nlp, "wp": nwp, "rho2": 1, "sched": nsch, "task": 9,
          "w": 3, "q0": nj, "qref": nj, "tau_max": nj, "t": 1, "dt_c": 1, "measuring": 1, "sat": nj,
          "dy": ny, "dxs": nx, "du": nj, "dth": nth, "drho2": 1, "dq0": nj}
    s = {k: ca.SX.sym(k, v) for k, v in sz.items()}
    kind_of = ["plant"] * npar + ["law"] * nlp + ["wall"] * nwp

    def seeds(dth):  # dth with the entries of the kinds left out replaced by structural zeros
        return ca.vertcat(*[dth[i] if kind_of[i] in kinds else ca.SX(0) for i in range(nth)]) if nth else dth
    y, xs, u, p, lp, wp = s["y"], s["xs"], s["u"], s["p"], s["lp"], s["wp"]
    q, qd, _ = ks["state"](y, s["qref"], p)
    _, Fc, _, _ = ck["wall"](q[nj:], qd[nj:], wp)
    fm = ks["fmeas"](y, u, s["w"], p, wp) * s["measuring"]
    tau_cmd, xs_next, ee_des, t_des, _, task_des = law_fn(s["t"], s["dt_c"], q, qd, Fc, fm, s["measuring"], xs, p,
                                                          lp, s["task"], s["sched"], s["q0"])
    # the loop's saturation, with its flags: a clipped torque is the constant limit
    tmax = s["tau_max"]
    tau = ca.vertcat(*[ca.if_else(s["sat"][i], ca.fmin(ca.fmax(tau_cmd[i], -tmax[i]), tmax[i]), tau_cmd[i])
                       for i in range(nj)])
    row = ks["crecord"](y, s["qref"], tau, s["w"], p, wp)

    def part(nm):
        a, b = off[nm]
        return row[a:a + b]

    e = task_des[0:3] - y[0:3]  # the law's target pose (the task's unless it publishes one), as the loop records
    ee = part("ee_pos")
    t_meas = part("internal")
    fcv = part("f_contact")
    fcx = sum(fcv[2 * i] for i in range(fcv.numel() // 2))
    fcy = sum(fcv[2 * i + 1] for i in range(fcv.numel() // 2))
    c = ca.vertcat(e[0] ** 2 + e[1] ** 2 + s["rho2"] * e[2] ** 2,
                   ca.sumsqr(ee_des - ee), ca.sumsqr(t_meas - t_des), ca.sumsqr(tau), fcx ** 2 + fcy ** 2)
    # q0, the joints at the start, is the law's posture reference: it moves with the geometric
    # plant parameters (the closed chain closes elsewhere), so it has a seed too
    wrt = ca.vertcat(y, xs, u, p, lp, wp, s["rho2"], s["q0"])
    seed = ca.vertcat(s["dy"], s["dxs"], s["du"], seeds(s["dth"]), s["drho2"],
                      s["dq0"] if "plant" in kinds else ca.SX.zeros(nj))
    outs = [c] + [ca.jtimes(v, wrt, seed) for v in (xs_next, tau, c)]
    outs = ca.cse([ca.densify(o) for o in outs])
    sample = ca.Function(f"{name}_{mode}_sens_sample", [s[k] for k in SAMPLE_INPUTS], outs,
                         list(SAMPLE_INPUTS), list(SAMPLE_OUTPUTS))

    t2 = {k: ca.SX.sym(k, v) for k, v in {"y": ny, "tau": nj, "w": 3, "p": npar, "wp": nwp, "dt": 1,
                                          "dy": ny, "dtau": nj, "dth": nth}.items()}
    y_next = ks["cstep"](t2["y"], t2["tau"], t2["w"], t2["p"], t2["wp"], t2["dt"])
    dth = seeds(t2["dth"])
    wrt2 = ca.vertcat(t2["y"], t2["tau"], t2["p"], t2["wp"])
    seed2 = ca.vertcat(t2["dy"], t2["dtau"], dth[:npar], dth[npar + nlp:])
    step = ca.Function(f"{name}_{mode}_sens_step", [t2[k] for k in STEP_INPUTS],
                       ca.cse([ca.densify(y_next), ca.densify(ca.jtimes(y_next, wrt2, seed2))]),
                       list(STEP_INPUTS), list(STEP_OUTPUTS))
    meta = {"ny": ny, "nx": nx, "nj": nj, "nw": P.nw, "np": npar, "nlp": nlp, "nwp": nwp, "nth": nth, "n_arms": n_arms,
            "anti_windup": [int(a) for nm, size, a in _states(layout) for _ in range(size)],
            "sizes": sz, "cost_terms": list(COST_TERMS), "kinds": [k for k in KINDS if k in kinds]}
    return sample, step, meta


def start_function(name: str, structure, links) -> ca.Function:
    """d phi / d p at the start: how the grasp constraints' residuals (the system's constraints
    kernel, phi = p_i - s_i per arm, and each weld's angle) move with the plant parameters at fixed
    q. With their Jacobian in q it gives the start's joints' derivatives: the start closes the
    chain, phi(q0(p), p) = 0, so A_dep dq0_dep = -(d phi / d p) dp.

    Parameters
    ----------
    name : str
        The system's name.
    structure, links :
        SystemSpec.structure()["arms"] and the virtual links.

    Returns
    -------
    casadi.Function
        (q (nq), p (np)) -> dphi_dp (nw x np, row-major).
    """
    cons = {k.name.rsplit("_", 1)[-1]: k.fn for k in K.common_kernels(name, structure, links)}["constraints"]
    P = K.M.Params(structure)
    q, p = ca.SX.sym("q", P.nq), ca.SX.sym("p", P.p.numel())
    gap = cons(q, ca.SX.zeros(P.nq), p)[0]
    return ca.Function(f"{name}_sens_start", [q, p], [ca.densify(K.M.row_major(ca.jacobian(gap, p)))],
                       ["q", "p"], ["dphi_dp"])


def _start_c(start: ca.Function, prefix: str) -> str:
    """The start function as scalar C and its export <prefix>_start(q, p, dphi_dp)."""
    return simd.tangent_kernel(start, "sens_start_n", set(), set()) + f"""
CASADI_SYMBOL_EXPORT void {prefix}_start(const casadi_real* q, const casadi_real* p, casadi_real* dphi_dp)
{{
  const casadi_real* narg[2] = {{q, p}};
  casadi_real* nres[1] = {{dphi_dp}};
  sens_start_n(narg, 0, nres, 0);
}}
"""


def _states(layout):
    return [(nm, int(size), bool(aw)) for nm, size, aw in layout["states"]]


def driver_c(sample: ca.Function, step: ca.Function, meta: dict, start: ca.Function, prefix: str = "cd_sens") -> str:
    """C of the sensitivity library of single runs: the two tangent kernels, directions in SIMD
    lanes (CD_LANES of them per block, set when compiling: -DCD_LANES=1, 4, 8, ...), and the driver
    that the scalar loop calls through cd_sens_t (templates/run_common.c).

    Parameters
    ----------
    sample, step : casadi.Function
        From tangent_functions.
    meta : dict
        Its sizes.
    start : casadi.Function
        From start_function.
    prefix : str
        Name prefix of the exported symbols: <prefix>_sample, <prefix>_step, <prefix>_lanes,
        <prefix>_start.

    Returns
    -------
    str
        C source (needs cd_math.h's lane type, which it includes inline).
    """
    ny, nx, nj, nth = meta["ny"], meta["nx"], meta["nj"], meta["nth"]
    nc = len(COST_TERMS)
    t_in = {SAMPLE_INPUTS.index(k) for k in SAMPLE_SEEDS}
    code = [simd.BATCH_PREAMBLE,
            simd.tangent_kernel(sample, "sens_sample_t", t_in, {1, 2, 3}),
            simd.tangent_kernel(step, "sens_step_t", {STEP_INPUTS.index(k) for k in STEP_SEEDS}, {1}),
            _start_c(start, prefix)]
    fill, aw, si = _driver_inputs(meta)
    code.append(f"""
/* ---- the driver (derive/sensitivity.py): S per direction, the costs and their gradients ---- */
#define NY {ny}
#define NX {nx}
#define NJ {nj}
#define NS ({ny} + {nx} + {nj})
#define NTH {nth}
#define NC {nc}
static const int anti_windup[{max(1, nx)}] = {{{aw}}};
/* The directions come in blocks of CD_LANES, direction b * CD_LANES + l in lane l of block b;
 * every array of lanes is 64-byte aligned. */
typedef struct {{
  long long nb;               /* blocks of directions (at least 1) */
  cdv* S;                     /* nb x NS: S[b * NS + i] = d x_i / d the directions of block b */
  const cdv* seed;            /* nb x NTH: d theta / d direction */
  const cdv* drho2;           /* nb: d rho^2 / d direction */
  const cdv* dq0;             /* nb x NJ: d q0 / d direction, the start's joints */
  casadi_real rho2, w0, w1, t_end, wq;  /* rho^2; the window [w0, w1) and the end [s]; the weight [s] */
  casadi_real* J;             /* NC: the integral costs over the window */
  cdv* dJ;                    /* nb x NC */
  casadi_real* tpk;           /* 1: the peak |applied torque| over every sample */
  cdv* dtpk;                  /* nb: its derivative at the first sample of the peak */
  long long n_samples, n_steps;
}} cd_sens_ctx;

CASADI_SYMBOL_EXPORT int {prefix}_lanes(void) {{ return CD_LANES; }}

/* At a control sample, after the law and the saturation: in = (y, xs, u: the state before the
 * sample; p, lp, wp, sched, task, w, q0, qref, tau_max, t, dt_c, measuring, sat (the loop's
 * saturation flags), hold (1: the anti-windup states were held), tau (the applied torques)). */
CASADI_SYMBOL_EXPORT int {prefix}_sample(void* vctx, const casadi_real* const* in)
{{
  cd_sens_ctx* c = (cd_sens_ctx*)vctx;
  const casadi_real* narg[{len(SAMPLE_INPUTS)}] = {{0}};
  const cdv* targ[{len(SAMPLE_INPUTS)}] = {{0}};
  casadi_real r_c[NC], *nres[4] = {{0}};
  cdv r_dxs[{max(1, nx)}], r_dtau[NJ], r_dc[NC], *tres[4] = {{0}};
  const casadi_real t = in[12][0], hold = in[16][0], *tau = in[17];
  const casadi_real wgt = (t >= c->w0 && t < c->w1 && t < c->t_end) ? c->wq : 0.0;
  long long b, i, m;
{fill}
  narg[{SAMPLE_INPUTS.index("rho2")}] = &c->rho2;
  nres[0] = r_c; tres[1] = r_dxs; tres[2] = r_dtau; tres[3] = r_dc;
  for (b = 0; b < c->nb; ++b) {{
    cdv* S = c->S + b * NS;
    targ[{si["dy"]}] = S; targ[{si["dxs"]}] = S + NY; targ[{si["du"]}] = S + NY + NX;
    targ[{si["dth"]}] = c->seed + b * NTH; targ[{si["drho2"]}] = c->drho2 + b; targ[{si["dq0"]}] = c->dq0 + b * NJ;
    sens_sample_t(narg, targ, nres, tres);
    if (b == 0)
      for (m = 0; m < NC; ++m) c->J[m] += wgt * r_c[m];
    for (i = 0; i < NX; ++i) if (!(hold != 0.0 && anti_windup[i])) S[NY + i] = r_dxs[i];
    for (i = 0; i < NJ; ++i) S[NY + NX + i] = r_dtau[i];
    for (m = 0; m < NC; ++m) c->dJ[b * NC + m] += cd_splat(wgt) * r_dc[m];
  }}
  for (i = 0; i < NJ; ++i)  /* the peak torque (strict: its first sample, as the metric) */
    if (fabs(tau[i]) > c->tpk[0]) {{
      c->tpk[0] = fabs(tau[i]);
      for (b = 0; b < c->nb; ++b) c->dtpk[b] = cd_splat(tau[i] < 0 ? -1.0 : 1.0) * c->S[b * NS + NY + NX + i];
    }}
  ++c->n_samples;
  return 0;
}}

/* An RK4 step of dt: in = (y, tau, w, p, wp, dt). Writes the next state to y_next (the loop's
 * cstep, bit for bit) and the tangents to S. */
CASADI_SYMBOL_EXPORT int {prefix}_step(void* vctx, const casadi_real* const* in, casadi_real* y_next)
{{
  cd_sens_ctx* c = (cd_sens_ctx*)vctx;
  const casadi_real* narg[{len(STEP_INPUTS)}] = {{in[0], in[1], in[2], in[3], in[4], in[5]}};
  const cdv* targ[{len(STEP_INPUTS)}] = {{0}};
  casadi_real* nres[2] = {{y_next, 0}};
  cdv r_dy[NY], *tres[2] = {{0, r_dy}};
  long long b, i;
  for (b = 0; b < c->nb; ++b) {{  /* every block computes the same y_next */
    cdv* S = c->S + b * NS;
    targ[6] = S; targ[7] = S + NY + NX; targ[8] = c->seed + b * NTH;
    sens_step_t(narg, targ, nres, tres);
    for (i = 0; i < NY; ++i) S[i] = r_dy[i];
  }}
  ++c->n_steps;
  return 0;
}}
""")
    return "\n".join(code)


def driver_members_c(sample: ca.Function, step: ca.Function, meta: dict, prefix: str = "cd_sens_v") -> str:
    """C of the sensitivity library of batches: members in the SIMD lanes of the batch loop
    (CD_LANES, as its library), CD_ND directions each (set when compiling: -DCD_ND=p), and the
    driver that the batch loop calls through cd_sens_v_t (templates/run_common.c).

    Every value is computed with the operations of `driver_c`'s, lane by lane, so a member's
    gradient equals its single run's bit for bit.

    Parameters
    ----------
    sample, step : casadi.Function
        From tangent_functions.
    meta : dict
        Its sizes.
    prefix : str
        Name prefix of the exported symbols: <prefix>_sample, <prefix>_step, <prefix>_lanes,
        <prefix>_nd.

    Returns
    -------
    str
        C source (needs cd_math.h's lane type, which it includes inline).
    """
    ny, nx, nj, nth = meta["ny"], meta["nx"], meta["nj"], meta["nth"]
    nc = len(COST_TERMS)
    t_in = {SAMPLE_INPUTS.index(k) for k in SAMPLE_SEEDS}
    code = [simd.BATCH_PREAMBLE, "#ifndef CD_ND\n#error \"compile with -DCD_ND=<directions>\"\n#endif\n",
            simd.tangent_kernel(sample, "sens_sample_m", t_in, {1, 2, 3}, members=True),
            simd.tangent_kernel(step, "sens_step_m", {STEP_INPUTS.index(k) for k in STEP_SEEDS}, {1}, members=True)]
    fill, aw, si = _driver_inputs(meta)
    code.append(f"""
/* ---- the batch driver (derive/sensitivity.py): per block of CD_LANES members, S of CD_ND
 * directions each, the costs and their gradients ---- */
#define NY {ny}
#define NX {nx}
#define NJ {nj}
#define NS ({ny} + {nx} + {nj})
#define NTH {nth}
#define NC {nc}
#define ND CD_ND
static const int anti_windup[{max(1, nx)}] = {{{aw}}};
/* Block b holds members b * CD_LANES + l in lane l; its arrays of lanes are 64-byte aligned. */
typedef struct {{
  long long n_mem;            /* members of the batch call */
  cdv* S;                     /* per block NS x ND: S[(b * NS + i) * ND + d] = d x_i / d direction d */
  const cdv* seed;            /* per block NTH x ND */
  const cdv* drho2;           /* per block ND */
  const cdv* dq0;             /* per block NJ x ND: d q0 / d direction, the start's joints */
  const casadi_real* rho2;    /* per member */
  casadi_real w0, w1, t_end, wq;  /* the window [w0, w1) and the end [s]; the weight [s] */
  casadi_real* J;             /* per member NC: the integral costs over the window */
  cdv* dJ;                    /* per block NC x ND */
  casadi_real* tpk;           /* per member: the peak |applied torque| */
  cdv* dtpk;                  /* per block ND: its derivative at the first sample of the peak */
  long long n_samples, n_steps;
}} cd_sens_v_ctx;

CASADI_SYMBOL_EXPORT int {prefix}_lanes(void) {{ return CD_LANES; }}
CASADI_SYMBOL_EXPORT int {prefix}_nd(void) {{ return CD_ND; }}

/* At a control sample of the block of members m0 .. m0 + CD_LANES - 1, after the law and the
 * saturation: in as the single run's (templates/run_common.c, cd_sens_v_t), over lanes. Lanes
 * that no longer run (active[l] = 0) keep their costs and gradients. */
CASADI_SYMBOL_EXPORT int {prefix}_sample(void* vctx, long long m0, const int* active, const cdv* const* in)
{{
  cd_sens_v_ctx* c = (cd_sens_v_ctx*)vctx;
  const long long b = m0 / CD_LANES;
  cdv* S = c->S + b * NS * ND;
  cdv* dJ = c->dJ + b * NC * ND;
  const cdv* narg[{len(SAMPLE_INPUTS)}] = {{0}};
  const cdv* targ[{len(SAMPLE_INPUTS)}] = {{0}};
  cdv rho2, r_c[NC], *nres[4] = {{0}};
  cdv r_dxs[{max(1, nx)} * ND], r_dtau[NJ * ND], r_dc[NC * ND], *tres[4] = {{0}};
  const casadi_real t = in[12][0][0];
  const cdv hold = in[16][0], *tau = in[17];
  const casadi_real wgt = (t >= c->w0 && t < c->w1 && t < c->t_end) ? c->wq : 0.0;
  cdl act, held = hold != cd_splat(0.0);
  long long i, m, d;
  int l;
  for (l = 0; l < CD_LANES; ++l) {{
    act[l] = active[l] ? -1 : 0;
    rho2[l] = c->rho2[m0 + l < c->n_mem ? m0 + l : c->n_mem - 1];
  }}
{fill}
  narg[{SAMPLE_INPUTS.index("rho2")}] = &rho2;
  nres[0] = r_c; tres[1] = r_dxs; tres[2] = r_dtau; tres[3] = r_dc;
  targ[{si["dy"]}] = S; targ[{si["dxs"]}] = S + NY * ND; targ[{si["du"]}] = S + (NY + NX) * ND;
  targ[{si["dth"]}] = c->seed + b * NTH * ND; targ[{si["drho2"]}] = c->drho2 + b * ND;
  targ[{si["dq0"]}] = c->dq0 + b * NJ * ND;
  sens_sample_m(narg, targ, nres, tres);
  for (l = 0; l < CD_LANES; ++l)
    if (active[l])
      for (m = 0; m < NC; ++m) c->J[(m0 + l) * NC + m] += wgt * r_c[m][l];
  for (i = 0; i < NX; ++i) {{
    cdl upd = anti_windup[i] ? act & ~held : act;
    for (d = 0; d < ND; ++d) S[(NY + i) * ND + d] = cd_sel(upd, r_dxs[i * ND + d], S[(NY + i) * ND + d]);
  }}
  for (i = 0; i < NJ * ND; ++i) S[(NY + NX) * ND + i] = cd_sel(act, r_dtau[i], S[(NY + NX) * ND + i]);
  for (i = 0; i < NC * ND; ++i) dJ[i] = cd_sel(act, dJ[i] + cd_splat(wgt) * r_dc[i], dJ[i]);
  for (l = 0; l < CD_LANES; ++l) {{  /* the peak torque (strict: its first sample, as the metric) */
    casadi_real* tpk = c->tpk + m0 + l;
    if (!active[l]) continue;
    for (i = 0; i < NJ; ++i)
      if (fabs(tau[i][l]) > *tpk) {{
        *tpk = fabs(tau[i][l]);
        for (d = 0; d < ND; ++d)
          c->dtpk[b * ND + d][l] = (tau[i][l] < 0 ? -1.0 : 1.0) * S[(NY + NX + i) * ND + d][l];
      }}
  }}
  ++c->n_samples;
  return 0;
}}

/* An RK4 step of the block: in = (y, tau, w, p, wp, dt) over lanes. Writes the next state to
 * y_next (the batch loop's cstep_v, bit for bit) and the tangents to S. */
CASADI_SYMBOL_EXPORT int {prefix}_step(void* vctx, long long m0, const cdv* const* in, cdv* y_next)
{{
  cd_sens_v_ctx* c = (cd_sens_v_ctx*)vctx;
  const long long b = m0 / CD_LANES;
  cdv* S = c->S + b * NS * ND;
  const cdv* narg[{len(STEP_INPUTS)}] = {{in[0], in[1], in[2], in[3], in[4], in[5]}};
  const cdv* targ[{len(STEP_INPUTS)}] = {{0}};
  cdv* nres[2] = {{y_next, 0}};
  cdv r_dy[NY * ND], *tres[2] = {{0, r_dy}};
  long long i;
  targ[6] = S; targ[7] = S + (NY + NX) * ND; targ[8] = c->seed + b * NTH * ND;
  sens_step_m(narg, targ, nres, tres);
  for (i = 0; i < NY * ND; ++i) S[i] = r_dy[i];
  ++c->n_steps;
  return 0;
}}
""")
    return "\n".join(code)


def operation_counts(sample: ca.Function, step: ca.Function) -> dict:
    """{"sample": [nominal, tangent], "step": [nominal, tangent]}: the operations of each kernel
    that run once per call and once per direction (simd.split_counts; the cost model of
    coopdyn.sensitivity_batch's layouts)."""
    return {"sample": list(simd.split_counts(sample, {SAMPLE_INPUTS.index(k) for k in SAMPLE_SEEDS})),
            "step": list(simd.split_counts(step, {STEP_INPUTS.index(k) for k in STEP_SEEDS}))}


# The loops' in[] order for a sample (run_common.c, cd_sens_t; then hold, tau).
LOOP_INPUTS = ("y", "xs", "u", "p", "lp", "wp", "sched", "task", "w", "q0", "qref", "tau_max", "t", "dt_c",
               "measuring", "sat")


def _driver_inputs(meta):
    """(C lines filling the sample kernel's arguments from the loop's in[], the anti-windup
    states' list, the seeded sample inputs' indices): shared by the single and batch drivers."""
    fill = "\n".join(f"  narg[{SAMPLE_INPUTS.index(k)}] = in[{i}];" for i, k in enumerate(LOOP_INPUTS))
    aw = ", ".join(str(a) for a in meta["anti_windup"]) or "0"
    return fill, aw, {k: SAMPLE_INPUTS.index(k) for k in SAMPLE_SEEDS}
