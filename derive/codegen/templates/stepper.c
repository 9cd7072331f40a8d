/* ---------------------------------------------------------------------------------------------
 * Stepper of @PRE@, one member at a time (template derive/templates/stepper.c).
 * Each step does for a member exactly what @PRE@_simulate does per time step, so held torques give
 * its trajectory bit for bit: torques clipped to +-tau_max (if clip), RK4 with the wall force in
 * every stage (@PRE@_cstep), a non-finite step blamed as in the loop, then the state recovered
 * (@PRE@_state, qref the last angles) and checked. A member with status != 0 is frozen.
 * ------------------------------------------------------------------------------------------- */

/* Recover q, qd, s2 of every member from y and qref and check them (start or reset). */
CASADI_SYMBOL_EXPORT long long @PRE@_stepper_init(@PRE@_stepper_t* c)
{
  enum { NY = @ST_NY@, NR = @ST_NR@, NQ = @ST_NQ@, NS = @ST_NS@, NP = @ST_NP@ };
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long m, n_failed = 0;
  int i;
  for (m = 0; m < c->n_mem; ++m) {
    casadi_real *q = c->q + m * NQ, *qd = c->qd + m * NQ, *s2 = c->s2 + m * NS, *qref = c->qref + m * NR;
    long long bad = -1;
    arg[0] = c->y + m * NY; arg[1] = qref; arg[2] = c->p + m * NP;
    out[0] = q; out[1] = qd; out[2] = s2;
    @PRE@_state(arg, out, iw, w, 0);
    c->status[m] = @PRE@_check_state(q, qd, s2, c->sing_tol, &bad);
    c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
    if (c->status[m]) ++n_failed;
    else for (i = 0; i < NR; ++i) qref[i] = q[i];
  }
  return n_failed;
}

/* Every running member: clip tau_in into tau; if rec, a record row of @ST_NOUT@ + @ST_NT@ + 1 values goes to
 * rec + m * (@ST_NOUT@ + @ST_NT@ + 1): @PRE@_outputs' outputs in order at the current state under tau, then
 * tau, then t; if advance, n_sub RK4 steps with tau held. Returns the number of frozen members. */
CASADI_SYMBOL_EXPORT long long @PRE@_stepper_step(@PRE@_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { NY = @ST_NY@, NR = @ST_NR@, NQ = @ST_NQ@, NS = @ST_NS@, NT = @ST_NT@, NP = @ST_NP@, NWP = @ST_NWP@ };
  casadi_real y_new[NY], dt_v = c->dt;
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long m, s, n_failed = 0;
  int i;
  for (m = 0; m < c->n_mem; ++m) {
    casadi_real *y = c->y + m * NY, *qref = c->qref + m * NR, *q = c->q + m * NQ, *qd = c->qd + m * NQ;
    casadi_real *s2 = c->s2 + m * NS, *tau = c->tau + m * NT;
    const casadi_real *tin = c->tau_in + m * NT, *tm = c->tau_max + m * NT, *p = c->p + m * NP;
    const casadi_real *wx = c->w_ext + m * 3, *wp = c->wp + m * NWP;
    long long st = c->status[m], bad = -1;
    if (st) { ++n_failed; continue; }
    for (i = 0; i < NT; ++i) if (!isfinite(tin[i])) st = 5;
    if (st) { c->status[m] = st; c->bad[m] = -1; ++n_failed; continue; }
    for (i = 0; i < NT; ++i) {
      casadi_real v = tin[i];
      tau[i] = !c->clip ? v : (v > tm[i] ? tm[i] : (v < -tm[i] ? -tm[i] : v));
    }
    if (rec) {
      casadi_real* row = rec + m * (@ST_NOUT@ + NT + 1);
      arg[0] = y; arg[1] = qref; arg[2] = tau; arg[3] = wx; arg[4] = p;
      @ST_OUTPTRS@
      @PRE@_outputs(arg, out, iw, w, 0);
      for (i = 0; i < NT; ++i) row[@ST_NOUT@ + i] = tau[i];
      row[@ST_NOUT@ + NT] = c->t[m];
    }
    if (!advance) continue;
    for (s = 0; s < c->n_sub; ++s) {
      arg[0] = y; arg[1] = tau; arg[2] = wx; arg[3] = p; arg[4] = wp; arg[5] = &dt_v;
      out[0] = y_new;
      @PRE@_cstep(arg, out, iw, w, 0);
      for (i = 0; i < NY; ++i) if (!isfinite(y_new[i])) st = 1;
      if (st) { st = @PRE@_blame_divergence(s2, &bad); break; }
      for (i = 0; i < NY; ++i) y[i] = y_new[i];
      c->k[m] += 1;
      arg[0] = y; arg[1] = qref; arg[2] = p;
      out[0] = q; out[1] = qd; out[2] = s2;
      @PRE@_state(arg, out, iw, w, 0);
      st = @PRE@_check_state(q, qd, s2, c->sing_tol, &bad);
      if (st) break;
      for (i = 0; i < NR; ++i) qref[i] = q[i];
    }
    c->t[m] = (casadi_real)c->k[m] * c->dt;
    if (st) { c->status[m] = st; c->bad[m] = bad; ++n_failed; }
  }
  return n_failed;
}

/* The plant part of the record row (@ST_NROW@ values, manifest "record_layout" up to penetration) of
 * every member at its current state under its last applied torques, to row + m * @ST_NROW@. */
CASADI_SYMBOL_EXPORT void @PRE@_stepper_observe(@PRE@_stepper_t* c, casadi_real* row)
{
  enum { NY = @ST_NY@, NR = @ST_NR@, NT = @ST_NT@, NP = @ST_NP@, NWP = @ST_NWP@ };
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long m;
  for (m = 0; m < c->n_mem; ++m) {
    arg[0] = c->y + m * NY; arg[1] = c->qref + m * NR; arg[2] = c->tau + m * NT; arg[3] = c->w_ext + m * 3;
    arg[4] = c->p + m * NP; arg[5] = c->wp + m * NWP;
    out[0] = row + m * @ST_NROW@;
    @PRE@_crecord(arg, out, iw, w, 0);
  }
}
