/* ---------------------------------------------------------------------------------------------
 * Fixed-step time loop of the spatial system @PRE@ (template derive/spatial/templates/loop.c).
 * The minimal state (z (NZ), v (NVZ)) is advanced by the RKMK4 kernel @PRE@_advance, which also
 * gives the full state at the step's end and the record of its start; the rigid arms' dependent
 * joints are recovered by Newton's method inside the kernels, warm-started from the last step's
 * (the start once by @PRE@_start_state). Joint torques come from a joint PD law held over each step (zero-order hold):
 *     tau = tau_bias + kp .* (q_hold - q) - kd .* qd,   clipped to +-tau_max.
 * Every `every` steps (and at the last one, by @PRE@_outputs) the record is written into
 * caller-owned buffers, time first: rec_X[r * size_X + j].
 * info[0] = records written, info[1] = status (0 ok, 1 non-finite state, 2 a rigid arm's
 * dependent Jacobian lost rank (its smallest QR pivot below sing_tol), 3 Newton's method did not
 * bring a rigid arm's loop-closure residual below @TOL@), info[2] = arm index (0-based, -1 none),
 * info[3] = step index at which the loop stopped; fail = (the offending pivot or residual, the
 * time of the step it happened in).
 * ------------------------------------------------------------------------------------------- */
#include <string.h>

static const int @PRE@_dep_index[@ND@ > 0 ? @ND@ : 1] = {@DEPIDX@};     /* q index of each dependent joint */
static const int @PRE@_rigid_arm[@NR@ > 0 ? @NR@ : 1] = {@RIGIDARM@};   /* arm of each rigid grasp */

/* Status of a recovery: 2 a pivot below sing_tol, 3 a residual above the Newton tolerance, 0 fine;
 * *bad = the arm, *value = its pivot or residual. */
static long long @PRE@_check_recovery(const casadi_real* res, const casadi_real* piv, casadi_real sing_tol,
                                      long long* bad, casadi_real* value)
{
  int i;
  for (i = 0; i < @NR@; ++i) {
    if (!(piv[i] >= sing_tol)) { *bad = @PRE@_rigid_arm[i]; *value = piv[i]; return 2; }
  }
  for (i = 0; i < @NR@; ++i) {
    if (!(res[i] <= @TOL@)) { *bad = @PRE@_rigid_arm[i]; *value = res[i]; return 3; }
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int @PRE@_simulate(
    const casadi_real* y0, const casadi_real* qref0, const casadi_real* p, const casadi_real* w_ext,
    const casadi_real* tau_bias, const casadi_real* kp, const casadi_real* kd,
    const casadi_real* q_hold, const casadi_real* tau_max,
    casadi_real dt, long long n_steps, long long every, casadi_real sing_tol,
    casadi_real* rec_t, casadi_real* rec_q, casadi_real* rec_qd, casadi_real* rec_qdd,
    casadi_real* rec_tau, casadi_real* rec_f, casadi_real* rec_int, casadi_real* rec_res,
    casadi_real* rec_energy, casadi_real* rec_power, casadi_real* rec_gap,
    casadi_real* y_final, long long* info, casadi_real* fail)
{
  enum { NA = @NA@, NJ = @NJ@, NF = @NF@, NQ = @NQ@, NV = @NV@, NZ = @NZ@, NVZ = @NVZ@, ND = @ND@,
         NR = @NR@, NL = @NL@ };
  casadi_real z[NZ], v[NVZ], z_new[NZ], v_new[NVZ], qdep[ND + 1], qdep_new[ND + 1];
  casadi_real q[NQ], qd[NV], q_new[NQ], qd_new[NV], res[NR + 1], piv[NR + 1], ok, tau[NJ];
  casadi_real scratch[NV + NF + NL + 3 + NA];
  casadi_real dt_v = dt, value = 0;
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long k, r = 0, status = 0, bad = -1;
  int i;
  for (i = 0; i < NZ; ++i) z[i] = y0[i];
  for (i = 0; i < NVZ; ++i) v[i] = y0[NZ + i];
  for (i = 0; i < ND; ++i) qdep[i] = qref0[@PRE@_dep_index[i]];
  fail[0] = 0; fail[1] = 0;
  /* the full state at the start: one Newton step from the given joints */
  arg[0] = z; arg[1] = v; arg[2] = qdep; arg[3] = p;
  out[0] = q; out[1] = qd; out[2] = qdep_new; out[3] = res; out[4] = piv; out[5] = &ok;
  @PRE@_start_state(arg, out, iw, w, 0);
  status = @PRE@_check_recovery(res, piv, sing_tol, &bad, &value);
  for (i = 0; i < NQ && !status; ++i) if (!isfinite(q[i])) status = 1;
  for (i = 0; i < NV && !status; ++i) if (!isfinite(qd[i])) status = 1;
  k = 0;
  if (status) fail[0] = value;
  for (i = 0; i < ND; ++i) qdep[i] = qdep_new[i];
  for (k = 0; !status; ++k) {
    int rec_now = k % every == 0 || k == n_steps;
    for (i = 0; i < NJ; ++i) {
      casadi_real t = tau_bias[i] + kp[i] * (q_hold[i] - q[i]) - kd[i] * qd[i];
      tau[i] = t > tau_max[i] ? tau_max[i] : (t < -tau_max[i] ? -tau_max[i] : t);
    }
    if (k == n_steps) {  /* the last sample: no step after it */
      arg[0] = q; arg[1] = qd; arg[2] = tau; arg[3] = w_ext; arg[4] = p;
      out[0] = rec_qdd + r * NV; out[1] = rec_f + r * NF; out[2] = rec_int + r * NL; out[3] = rec_res + r;
      out[4] = rec_energy + r; out[5] = rec_power + r; out[6] = rec_gap + r * NA;
      @PRE@_outputs(arg, out, iw, w, 0);
    } else {  /* the step, with the record of its start (scratch rows when not recorded) */
      casadi_real* row = rec_now ? 0 : scratch;  /* 0: write into the record */
      arg[0] = z; arg[1] = v; arg[2] = qdep; arg[3] = tau; arg[4] = w_ext; arg[5] = p; arg[6] = &dt_v;
      out[0] = z_new; out[1] = v_new; out[2] = qdep_new; out[3] = res; out[4] = piv; out[5] = &ok;
      out[6] = q_new; out[7] = qd_new;
      out[8] = row ? row : rec_qdd + r * NV; out[9] = row ? row + NV : rec_f + r * NF;
      out[10] = row ? row + NV + NF : rec_int + r * NL; out[11] = row ? row + NV + NF + NL : rec_res + r;
      out[12] = row ? row + NV + NF + NL + 1 : rec_energy + r; out[13] = row ? row + NV + NF + NL + 2 : rec_power + r;
      out[14] = row ? row + NV + NF + NL + 3 : rec_gap + r * NA;
      @PRE@_advance(arg, out, iw, w, 0);
    }
    if (rec_now) {
      memcpy(rec_q + r * NQ, q, sizeof q);
      memcpy(rec_qd + r * NV, qd, sizeof qd);
      rec_t[r] = (casadi_real)k * dt;
      for (i = 0; i < NJ; ++i) rec_tau[r * NJ + i] = tau[i];
      ++r;
    }
    if (k == n_steps) break;
    status = @PRE@_check_recovery(res, piv, sing_tol, &bad, &value);
    for (i = 0; i < NZ && !status; ++i) if (!isfinite(z_new[i])) status = 1;
    for (i = 0; i < NVZ && !status; ++i) if (!isfinite(v_new[i])) status = 1;
    for (i = 0; i < NQ && !status; ++i) if (!isfinite(q_new[i])) status = 1;
    for (i = 0; i < NV && !status; ++i) if (!isfinite(qd_new[i])) status = 1;
    if (status) { fail[0] = value; fail[1] = (casadi_real)k * dt; break; }
    for (i = 0; i < NZ; ++i) z[i] = z_new[i];
    for (i = 0; i < NVZ; ++i) v[i] = v_new[i];
    for (i = 0; i < ND; ++i) qdep[i] = qdep_new[i];
    memcpy(q, q_new, sizeof q);
    memcpy(qd, qd_new, sizeof qd);
  }
  for (i = 0; i < NZ; ++i) y_final[i] = z[i];
  for (i = 0; i < NVZ; ++i) y_final[NZ + i] = v[i];
  info[0] = r; info[1] = status; info[2] = bad; info[3] = k;
  return (int)status;
}
