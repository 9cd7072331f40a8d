"""Forward sensitivities of the compiled closed loop (docs/sensitivity.md): the tangent
kernels the scalar loop calls beside its own kernels when `coopdyn.sensitivity` asks for
gradients, and the C driver that propagates them over SIMD lanes, one direction per lane.

The loop's state between control samples is x = (y, s, u): the plant's minimal state, the law's
states and the torques held since the last sample. theta = (p, lp, wp): the plant's, the law's and
the wall's parameters. For a direction (a column of S = dx/dtheta and its seed dtheta):

- at a control sample, `sample` differentiates what the loop does there: recover q, qd from y;
  the wall's wrench; the grasp forces under u (when measuring); the law; the saturation the loop
  applied (its flags are inputs: a saturated torque does not respond); and the integral costs'
  samples (coopdyn.signals: pose, end-effector, internal-force, torque and contact-force
  errors squared) from the record row under the new torques. Outputs: the costs c (5), and the
  tangents of the law's next states, of the applied torques and of c;
- at every RK4 step, `step` differentiates the step: dy_next = dcstep/d(y, tau, p, wp) . seed.

The driver (`driver_c`) holds S (per direction) and the costs' gradients, and applies the anti-
windup holds the loop applied. The nominal trajectory is the plain loop's own: these kernels only
read it, so a sensitivity run's trajectory is the plain run's bit for bit.
"""
from __future__ import annotations

import casadi as ca

from . import kernels as K
from . import law as L
from . import simd

COST_TERMS = ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "contact_force_sq")
SAMPLE_INPUTS = ("y", "xs", "u", "p", "lp", "wp", "rho2", "sched", "task", "w", "q0", "qref", "tau_max", "t",
                 "dt_c", "measuring", "sat", "dy", "dxs", "du", "dth", "drho2")
SAMPLE_OUTPUTS = ("c", "dxs_next", "dtau", "dc")
STEP_INPUTS = ("y", "tau", "w", "p", "wp", "dt", "dy", "dtau", "dth")
STEP_OUTPUTS = ("dy_next",)


def tangent_functions(name: str, law: L.LawFile, structure, links, mode: str, n_pairs=None):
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

    Returns
    -------
    sample : casadi.Function
        SAMPLE_INPUTS -> SAMPLE_OUTPUTS.
    step : casadi.Function
        STEP_INPUTS -> STEP_OUTPUTS.
    sizes : dict
        ny, nx, nj, np, nlp, nwp, nth and the sizes of every input.
    """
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
          "dy": ny, "dxs": nx, "du": nj, "dth": nth, "drho2": 1}
    s = {k: ca.SX.sym(k, v) for k, v in sz.items()}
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
    wrt = ca.vertcat(y, xs, u, p, lp, wp, s["rho2"])
    seed = ca.vertcat(s["dy"], s["dxs"], s["du"], s["dth"], s["drho2"])
    outs = [c] + [ca.jtimes(v, wrt, seed) for v in (xs_next, tau, c)]
    outs = ca.cse([ca.densify(o) for o in outs])
    sample = ca.Function(f"{name}_{mode}_sens_sample", [s[k] for k in SAMPLE_INPUTS], outs,
                         list(SAMPLE_INPUTS), list(SAMPLE_OUTPUTS))

    t2 = {k: ca.SX.sym(k, v) for k, v in {"y": ny, "tau": nj, "w": 3, "p": npar, "wp": nwp, "dt": 1,
                                          "dy": ny, "dtau": nj, "dth": nth}.items()}
    y_next = ks["cstep"](t2["y"], t2["tau"], t2["w"], t2["p"], t2["wp"], t2["dt"])
    dth = t2["dth"]
    wrt2 = ca.vertcat(t2["y"], t2["tau"], t2["p"], t2["wp"])
    seed2 = ca.vertcat(t2["dy"], t2["dtau"], dth[:npar], dth[npar + nlp:])
    step = ca.Function(f"{name}_{mode}_sens_step", [t2[k] for k in STEP_INPUTS],
                       ca.cse([ca.densify(ca.jtimes(y_next, wrt2, seed2))]), list(STEP_INPUTS), list(STEP_OUTPUTS))
    meta = {"ny": ny, "nx": nx, "nj": nj, "np": npar, "nlp": nlp, "nwp": nwp, "nth": nth, "n_arms": n_arms,
            "anti_windup": [int(a) for nm, size, a in _states(layout) for _ in range(size)],
            "sizes": sz, "cost_terms": list(COST_TERMS)}
    return sample, step, meta


def _states(layout):
    return [(nm, int(size), bool(aw)) for nm, size, aw in layout["states"]]


def driver_c(sample: ca.Function, step: ca.Function, meta: dict, prefix: str = "cd_sens") -> str:
    """C of the sensitivity library: the two tangent kernels over SIMD lanes and the driver that
    the scalar loop calls through cd_sens_t (templates/run_common.c).

    Parameters
    ----------
    sample, step : casadi.Function
        From tangent_functions.
    meta : dict
        Its sizes.
    prefix : str
        Name prefix of the exported symbols: <prefix>_sample, <prefix>_step, <prefix>_lanes.

    Returns
    -------
    str
        C source (needs cd_math.h's lane type, which it includes inline).
    """
    ny, nx, nj, nth = meta["ny"], meta["nx"], meta["nj"], meta["nth"]
    ns = ny + nx + nj
    nc = len(COST_TERMS)
    from .emit import BATCH_PREAMBLE
    code = [BATCH_PREAMBLE, simd.vector_kernel(sample, "sens_sample_v"), simd.vector_kernel(step, "sens_step_v")]

    def n(k):
        return max(1, meta["sizes"][k])
    decl = "\n".join(f"  cdv a_{k}[{n(k)}];" for k in SAMPLE_INPUTS)
    outs = {"c": nc, "dxs_next": max(1, nx), "dtau": nj, "dc": nc}
    decl += "\n" + "\n".join(f"  cdv r_{k}[{v}];" for k, v in outs.items())
    # the loop's in[] order for a sample (run_common.c, cd_sens_t):
    # y, xs, u, p, lp, wp, sched, task, w, q0, qref, tau_max, t, dt_c, measuring, sat, hold, tau
    loop_in = ("y", "xs", "u", "p", "lp", "wp", "sched", "task", "w", "q0", "qref", "tau_max", "t", "dt_c",
               "measuring", "sat")
    fill = "\n".join(f"  cd_bcast(a_{k}, in[{i}], {meta['sizes'][k]});" for i, k in enumerate(loop_in))
    aw = ", ".join(str(a) for a in meta["anti_windup"]) or "0"
    code.append(f"""
/* ---- the driver (derive/sensitivity.py): S per direction, the costs and their gradients ---- */
#define NY {ny}
#define NX {nx}
#define NJ {nj}
#define NS {ns}
#define NTH {nth}
#define NC {nc}
static const int anti_windup[{max(1, nx)}] = {{{aw}}};
typedef struct {{
  long long nd;               /* directions */
  casadi_real* S;             /* NS x nd: S[j * NS + i] = d x_i / d direction j */
  const casadi_real* seed;    /* NTH x nd: d theta / d direction j */
  const casadi_real* drho2;   /* nd: d rho^2 / d direction j */
  casadi_real rho2, w0, w1, t_end, wq;  /* rho^2; the window [w0, w1) and the end [s]; the weight [s] */
  casadi_real* J;             /* NC: the integral costs over the window */
  casadi_real* dJ;            /* NC x nd: dJ[j * NC + m] */
  casadi_real* tpk;           /* 1: the peak |applied torque| over every sample */
  casadi_real* dtpk;          /* nd: its derivative at the first sample of the peak */
  long long n_samples, n_steps;
}} cd_sens_ctx;

static void cd_bcast(cdv* dst, const casadi_real* src, long long n)
{{
  long long i;
  for (i = 0; i < n; ++i) dst[i] = cd_splat(src[i]);
}}

CASADI_SYMBOL_EXPORT int {prefix}_lanes(void) {{ return CD_LANES; }}

/* At a control sample, after the law and the saturation: in = (y, xs, u: the state before the
 * sample; p, lp, wp, sched, task, w, q0, qref, tau_max, t, dt_c, measuring, sat (the loop's
 * saturation flags), hold (1: the anti-windup states were held), tau (the applied torques)). */
CASADI_SYMBOL_EXPORT int {prefix}_sample(void* vctx, const casadi_real* const* in)
{{
  cd_sens_ctx* c = (cd_sens_ctx*)vctx;
  const cdv* arg[{len(SAMPLE_INPUTS)}];
  cdv* res[4];
{decl}
  const casadi_real t = in[12][0], hold = in[16][0], *tau = in[17];
  const casadi_real wgt = (t >= c->w0 && t < c->w1 && t < c->t_end) ? c->wq : 0.0;
  long long j0, j, i, l, m;
{fill}
  a_rho2[0] = cd_splat(c->rho2);
""" + "".join(f"  arg[{i}] = a_{k};\n" for i, k in enumerate(SAMPLE_INPUTS))
        + "".join(f"  res[{i}] = r_{k};\n" for i, k in enumerate(outs)) + f"""
  for (j0 = 0; j0 < c->nd || j0 == 0; j0 += CD_LANES) {{
    for (l = 0; l < CD_LANES; ++l) {{
      j = j0 + l;
      for (i = 0; i < NY; ++i) a_dy[i][l] = j < c->nd ? c->S[j * NS + i] : 0.0;
      for (i = 0; i < NX; ++i) a_dxs[i][l] = j < c->nd ? c->S[j * NS + NY + i] : 0.0;
      for (i = 0; i < NJ; ++i) a_du[i][l] = j < c->nd ? c->S[j * NS + NY + NX + i] : 0.0;
      for (i = 0; i < NTH; ++i) a_dth[i][l] = j < c->nd ? c->seed[j * NTH + i] : 0.0;
      a_drho2[0][l] = j < c->nd ? c->drho2[j] : 0.0;
    }}
    sens_sample_v(arg, res);
    if (j0 == 0)
      for (m = 0; m < NC; ++m) c->J[m] += wgt * r_c[m][0];
    for (l = 0; l < CD_LANES && j0 + l < c->nd; ++l) {{
      j = j0 + l;
      for (i = 0; i < NX; ++i) if (!(hold != 0.0 && anti_windup[i])) c->S[j * NS + NY + i] = r_dxs_next[i][l];
      for (i = 0; i < NJ; ++i) c->S[j * NS + NY + NX + i] = r_dtau[i][l];
      for (m = 0; m < NC; ++m) c->dJ[j * NC + m] += wgt * r_dc[m][l];
    }}
    if (c->nd == 0) break;
  }}
  for (i = 0; i < NJ; ++i)  /* the peak torque (strict: its first sample, as the metric) */
    if (fabs(tau[i]) > c->tpk[0]) {{
      c->tpk[0] = fabs(tau[i]);
      for (j = 0; j < c->nd; ++j) c->dtpk[j] = (tau[i] < 0 ? -1.0 : 1.0) * c->S[j * NS + NY + NX + i];
    }}
  ++c->n_samples;
  return 0;
}}

/* Before an RK4 step of dt: in = (y, tau, w, p, wp, dt). */
CASADI_SYMBOL_EXPORT int {prefix}_step(void* vctx, const casadi_real* const* in)
{{
  cd_sens_ctx* c = (cd_sens_ctx*)vctx;
  const cdv* arg[{len(STEP_INPUTS)}];
  cdv* res[1];
  cdv b_y[NY], b_tau[NJ], b_w[3], b_p[{meta['np']}], b_wp[{meta['nwp']}], b_dt[1], b_dy[NY], b_dtau[NJ], b_dth[NTH];
  cdv r_dy[NY];
  long long j0, j, i, l;
  cd_bcast(b_y, in[0], NY); cd_bcast(b_tau, in[1], NJ); cd_bcast(b_w, in[2], 3);
  cd_bcast(b_p, in[3], {meta['np']}); cd_bcast(b_wp, in[4], {meta['nwp']}); cd_bcast(b_dt, in[5], 1);
  arg[0] = b_y; arg[1] = b_tau; arg[2] = b_w; arg[3] = b_p; arg[4] = b_wp; arg[5] = b_dt;
  arg[6] = b_dy; arg[7] = b_dtau; arg[8] = b_dth; res[0] = r_dy;
  for (j0 = 0; j0 < c->nd; j0 += CD_LANES) {{
    for (l = 0; l < CD_LANES; ++l) {{
      j = j0 + l;
      for (i = 0; i < NY; ++i) b_dy[i][l] = j < c->nd ? c->S[j * NS + i] : 0.0;
      for (i = 0; i < NJ; ++i) b_dtau[i][l] = j < c->nd ? c->S[j * NS + NY + NX + i] : 0.0;
      for (i = 0; i < NTH; ++i) b_dth[i][l] = j < c->nd ? c->seed[j * NTH + i] : 0.0;
    }}
    sens_step_v(arg, res);
    for (l = 0; l < CD_LANES && j0 + l < c->nd; ++l)
      for (i = 0; i < NY; ++i) c->S[(j0 + l) * NS + i] = r_dy[i][l];
  }}
  ++c->n_steps;
  return 0;
}}
""")
    return "\n".join(code)
