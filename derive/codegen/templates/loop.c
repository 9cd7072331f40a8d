/* ---------------------------------------------------------------------------------------------
 * Fixed-step time loop of @PRE@ (template derive/templates/loop.c).
 * Minimal state y (NY = 2 NZ) is integrated with the classical RK4 kernel @PRE@_step; joint
 * torques come from a joint PD law held constant over each step (zero-order hold):
 *     tau = tau_bias + kp .* remainder(q_hold - q, 2 pi) - kd .* qd,   clipped to +-tau_max.
 * Every `every` steps (and at the last one) the outputs kernel is recorded into caller-owned
 * buffers, time first: rec_X[r * size_X + j].
 * info[0] = records written, info[1] = status (0 ok, 1 non-finite state, 2 elbow singularity of a
 * rigid arm (|s2| < sing_tol, or the step diverged with |s2| < 0.05), 3 grasp point out of reach of a rigid arm), info[2] = arm index (0-based, -1 none),
 * info[3] = step index at which the loop stopped.
 * ------------------------------------------------------------------------------------------- */
/* check_state, blame_divergence: templates/run_common.c (above in the generated file). */

CASADI_SYMBOL_EXPORT int @PRE@_simulate(
    const casadi_real* y0, const casadi_real* qref0, const casadi_real* p, const casadi_real* w_ext,
    const casadi_real* tau_bias, const casadi_real* kp, const casadi_real* kd,
    const casadi_real* q_hold, const casadi_real* tau_max,
    casadi_real dt, long long n_steps, long long every, casadi_real sing_tol,
    casadi_real* rec_t, casadi_real* rec_q, casadi_real* rec_qd, casadi_real* rec_qdd,
    casadi_real* rec_tau, casadi_real* rec_f, casadi_real* rec_int, casadi_real* rec_res,
    casadi_real* rec_energy, casadi_real* rec_power, casadi_real* rec_gap,
    casadi_real* y_final, long long* info)
{
  enum { NA = @NA@, NJ = @NJ@, NF = @NF@, NQ = @NQ@, NY = 2 * @NZ@, NL = @NL@ };
  casadi_real y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ];
  casadi_real dt_v = dt;
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long k, r = 0, status = 0, bad = -1;
  int i;
  for (i = 0; i < NY; ++i) y[i] = y0[i];
  for (i = 0; i < NJ; ++i) qref[i] = qref0[i];
  for (k = 0; ; ++k) {
    arg[0] = y; arg[1] = qref; arg[2] = p;
    out[0] = q; out[1] = qd; out[2] = s2;
    @PRE@_state(arg, out, iw, w, 0);
    status = @PRE@_check_state(q, qd, s2, sing_tol, &bad);
    if (status) break;
    for (i = 0; i < NJ; ++i) {
      casadi_real t = tau_bias[i] + kp[i] * remainder(q_hold[i] - q[i], 2.0 * M_PI) - kd[i] * qd[i];
      tau[i] = t > tau_max[i] ? tau_max[i] : (t < -tau_max[i] ? -tau_max[i] : t);
      qref[i] = q[i];
    }
    if (k % every == 0 || k == n_steps) {
      arg[0] = y; arg[1] = qref; arg[2] = tau; arg[3] = w_ext; arg[4] = p;
      out[0] = rec_q + r * NQ; out[1] = rec_qd + r * NQ; out[2] = rec_qdd + r * NQ;
      out[3] = rec_f + r * NF; out[4] = rec_int + r * NL; out[5] = rec_res + r;
      out[6] = rec_energy + r; out[7] = rec_power + r; out[8] = rec_gap + r * NA;
      @PRE@_outputs(arg, out, iw, w, 0);
      rec_t[r] = (casadi_real)k * dt;
      for (i = 0; i < NJ; ++i) rec_tau[r * NJ + i] = tau[i];
      ++r;
    }
    if (k == n_steps) break;
    arg[0] = y; arg[1] = tau; arg[2] = w_ext; arg[3] = p; arg[4] = &dt_v;
    out[0] = y_new;
    @PRE@_step(arg, out, iw, w, 0);
    for (i = 0; i < NY; ++i) {
      if (!isfinite(y_new[i])) status = 1;
    }
    if (status) { status = @PRE@_blame_divergence(s2, &bad); break; }
    for (i = 0; i < NY; ++i) y[i] = y_new[i];
  }
  for (i = 0; i < NY; ++i) y_final[i] = y[i];
  info[0] = r; info[1] = status; info[2] = bad; info[3] = k;
  return (int)status;
}

/* Benchmark helper: n_rep evaluations of @PRE@_rhs, each fed by the last (so none can be skipped);
 * the state moves by at most 1e-12 per call. Returns the last ydot in ydot. */
CASADI_SYMBOL_EXPORT void @PRE@_repeat_rhs(const casadi_real* y0, const casadi_real* tau,
    const casadi_real* w_ext, const casadi_real* p, long long n_rep, casadi_real* ydot)
{
  enum { NY = 2 * @NZ@ };
  casadi_real y[NY], w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long k;
  int i;
  for (i = 0; i < NY; ++i) y[i] = y0[i];
  for (k = 0; k < n_rep; ++k) {
    arg[0] = y; arg[1] = tau; arg[2] = w_ext; arg[3] = p; out[0] = ydot;
    @PRE@_rhs(arg, out, iw, w, 0);
    y[NY - 1] += 1e-12 * ydot[NY - 1];
  }
}
