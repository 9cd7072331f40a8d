
/* ---------------------------------------------------------------------------------------------
 * Desired object pose, velocity, acceleration (out: 9) at time t from the task data of
 * runtime/tasks.py: data[0] = 0 the S path (@SYS@_path on data + 1), 1 knots (quintic Hermite
 * segments, templates/task_eval.c). arg, res, iw, w: work arrays for @SYS@_path.
 * ------------------------------------------------------------------------------------------- */
static void @PRE@_task(casadi_real t, const casadi_real* data, casadi_real* out, const casadi_real** arg,
                       casadi_real** res, casadi_int* iw, casadi_real* w)
{
  if (data[0] == 0.0) {
    arg[0] = &t; arg[1] = data + 1;
    res[0] = out; res[1] = out + 3; res[2] = out + 6;
    @SYS@_path(arg, res, iw, w, 0);
  } else {
    cd_knots_eval(t, data, out, out + 3, out + 6);
  }
}

/* @PRE@_task as a kernel for Python (coopdyn.envs): arg = (t (1), task data), res = (pose (3),
 * vel (3), acc (3)); iw, w unused (its own work arrays). */
CASADI_SYMBOL_EXPORT int @PRE@_task_eval(const casadi_real** arg, casadi_real** res, casadi_int* iw,
                                         casadi_real* w, int mem)
{
  casadi_real out[9], ww[@WORK_W@];
  casadi_int iww[@WORK_IW@ + 1];
  const casadi_real* a[@WORK_ARG@];
  casadi_real* r[@WORK_RES@];
  int i;
  (void)iw; (void)w; (void)mem;
  @PRE@_task(arg[0][0], arg[1], out, a, r, iww, ww);
  for (i = 0; i < 3; ++i) { res[0][i] = out[i]; res[1][i] = out[3 + i]; res[2][i] = out[6 + i]; }
  return 0;
}

/* ---------------------------------------------------------------------------------------------
 * Controlled run of @PRE@ with a control law (template derive/templates/control_loop.c): law->f
 * is the law's kernel (derive/law.py: LAW_INPUTS -> LAW_OUTPUTS, its own library), cd_law_t in run_common.c.
 * Plant: RK4 steps of dt with the wall force inside every stage. Controller: sampled every n_sub
 * steps (zero-order hold), torques saturated at +-tau_max after the law. At each control sample it
 * measures q, qd, the wall's wrench on the object and, if measure_forces, the grasp forces under
 * the torques still applied (a force sensor's reading just before the update); the task gives the
 * desired pose, velocity and acceleration; the law's states take their next values, except the
 * anti-windup ones while a joint saturated. Desired signals in the record are those of the last
 * control sample (what the controller is holding) and the law's targets: its outputs ee_des, t_des
 * and task_des (desired pose, velocity, acceleration), which are the task's and the schedule's
 * unless the law publishes its own.
 * task_data: runtime/tasks.py's vector (@PRE@_task). lp (law->nlp): the law's parameters; sched
 * (@NSCH@): the desired internal-force schedule; qref0 is also the law's q0.
 * Every `every` steps (and at the last) one record row of @NREC@ values goes to rec + r * @NREC@
 * (NBASE = @NREC@ values, layout: manifest "record_layout", then law->nsig law signals) and the time to rec_t[r].
 * sat_time (2n): seconds each joint spent saturated. info as in @PRE@_simulate.
 * metrics (NULL or @NMET@ values, manifest "metric_names"): summary metrics accumulated at every
 * control sample and the last step, whatever `every` is (docs: coopdyn.signals), mpar = (settle,
 * tail, t_end, t_inflection) in s, rho^2 [m^2], the control period [s].
 * rec NULL: nothing is stored per sample (metrics only; memory independent of the duration).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int @PRE@_law_run(
    const cd_law_t* law, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p, const casadi_real* lp,
    const casadi_real* sched, const casadi_real* task_data,
    const casadi_real* wp, const casadi_real* w_ext, const casadi_real* tau_max,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long measure_forces, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, const casadi_real* mpar, casadi_real* metrics, const cd_sens_t* sens)
{
  enum { NA = @NA@, NJ = @NJ@, NF = @NF@, NQ = @NQ@, NY = 2 * @NZ@, NL = @NL@, NBASE = @NREC@, NPLANT = @NPLANT@ };
  const long long NX = law->nx, NSIG = law->nsig, NREC = NBASE + law->nsig;
  const long long* anti_windup = law->anti_windup;
  casadi_real lw[law->sz_w > 0 ? law->sz_w : 1];
  casadi_int liw[law->sz_iw > 0 ? law->sz_iw : 1];
  const casadi_real* larg[law->sz_arg > 13 ? law->sz_arg : 13];
  casadi_real* lres[law->sz_res > 6 ? law->sz_res : 6];
  casadi_real y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ], tau_cmd[NJ];
  casadi_real sat[NJ], wall_f[2 * @NPAIR@], wall_w[3], wall_p[2 * @NPAIR@], wall_d[@NPAIR@], f_meas[NF];
  casadi_real xs[NX > 0 ? NX : 1], xs_next[NX > 0 ? NX : 1], sig[NSIG > 0 ? NSIG : 1], t_des[NL > 0 ? NL : 1], task[9];
  casadi_real ee_des[2 * NA], task_des[9], dt_v = dt, t_ctrl = dt * (casadi_real)n_sub, meas = measure_forces ? 1.0 : 0.0;
  int any_sat = 0, rec_now, met_now;
  casadi_real w[@WORK_W@];
  casadi_int iw[@WORK_IW@ + 1];
  const casadi_real* arg[@WORK_ARG@];
  casadi_real* out[@WORK_RES@];
  long long k, r = 0, status = 0, bad = -1, i;
  casadi_real rowbuf[NREC], xs_prev[NX > 0 ? NX : 1], u_prev[NJ], hold;
  const casadi_real* sin_[18];
  @PRE@_acc acc;
  for (i = 0; i < NY; ++i) y[i] = y0[i];
  for (i = 0; i < NJ; ++i) { qref[i] = qref0[i]; tau[i] = 0; tau_cmd[i] = 0; sat[i] = 0; sat_time[i] = 0; }
  for (i = 0; i < NX; ++i) xs[i] = 0;
  @PRE@_acc_init(&acc);
  for (k = 0; ; ++k) {
    casadi_real t = (casadi_real)k * dt;
    arg[0] = y; arg[1] = qref; arg[2] = p;
    out[0] = q; out[1] = qd; out[2] = s2;
    @PRE@_state(arg, out, iw, w, 0);
    status = @PRE@_check_state(q, qd, s2, sing_tol, &bad);
    if (status) break;
    for (i = 0; i < NJ; ++i) qref[i] = q[i];
    if (k % n_sub == 0) {
      arg[0] = q + NJ; arg[1] = qd + NJ; arg[2] = wp;
      out[0] = wall_f; out[1] = wall_w; out[2] = wall_p; out[3] = wall_d;
      @SYS@_wall(arg, out, iw, w, 0);
      if (measure_forces) {
        arg[0] = y; arg[1] = tau; arg[2] = w_ext; arg[3] = p; arg[4] = wp;
        out[0] = f_meas;
        @PRE@_fmeas(arg, out, iw, w, 0);
      } else {
        for (i = 0; i < NF; ++i) f_meas[i] = 0;
      }
      @PRE@_task(t, task_data, task, arg, out, iw, w);
      if (sens) {  /* the state before the sample, for the sensitivities */
        for (i = 0; i < NX; ++i) xs_prev[i] = xs[i];
        for (i = 0; i < NJ; ++i) u_prev[i] = tau[i];
      }
      larg[0] = &t; larg[1] = &t_ctrl; larg[2] = q; larg[3] = qd; larg[4] = wall_w; larg[5] = f_meas; larg[6] = &meas;
      larg[7] = xs; larg[8] = p; larg[9] = lp; larg[10] = task; larg[11] = sched; larg[12] = qref0;
      lres[0] = tau_cmd; lres[1] = xs_next; lres[2] = ee_des; lres[3] = t_des; lres[4] = sig; lres[5] = task_des;
      if (law->f(larg, lres, liw, lw, 0)) status = 1;
      for (i = 0; i < NJ; ++i) if (!isfinite(tau_cmd[i])) status = 1;  /* before clipping hides it */
      if (status) break;
      any_sat = 0;
      for (i = 0; i < NJ; ++i) {
        casadi_real c = tau_cmd[i];
        sat[i] = (c > tau_max[i] || c < -tau_max[i]) ? 1.0 : 0.0;
        any_sat |= sat[i] > 0;
        tau[i] = c > tau_max[i] ? tau_max[i] : (c < -tau_max[i] ? -tau_max[i] : c);
      }
      /* the law's states; anti-windup ones are held while any joint is saturated */
      for (i = 0; i < NX; ++i) if (!(any_sat && anti_windup[i])) xs[i] = xs_next[i];
      if (sens) {
        hold = any_sat ? 1.0 : 0.0;
        sin_[0] = y; sin_[1] = xs_prev; sin_[2] = u_prev; sin_[3] = p; sin_[4] = lp; sin_[5] = wp; sin_[6] = sched;
        sin_[7] = task; sin_[8] = w_ext; sin_[9] = qref0; sin_[10] = qref; sin_[11] = tau_max; sin_[12] = &t;
        sin_[13] = &t_ctrl; sin_[14] = &meas; sin_[15] = sat; sin_[16] = &hold; sin_[17] = tau;
        sens->sample(sens->ctx, sin_);
      }
    }
    rec_now = k % every == 0 || k == n_steps;
    met_now = metrics && (k % n_sub == 0 || k == n_steps);
    if (rec_now || met_now) {
      casadi_real* row = rec && rec_now ? rec + r * NREC : rowbuf;
      casadi_real* row0 = row;
      arg[0] = y; arg[1] = qref; arg[2] = tau; arg[3] = w_ext; arg[4] = p; arg[5] = wp;
      out[0] = row;
      @PRE@_crecord(arg, out, iw, w, 0);
      row += NPLANT;
      for (i = 0; i < 9; ++i) *row++ = task_des[i];
      for (i = 0; i < 2 * NA; ++i) *row++ = ee_des[i];
      for (i = 0; i < NL; ++i) *row++ = t_des[i];
      for (i = 0; i < NJ; ++i) *row++ = tau_cmd[i];
      for (i = 0; i < NJ; ++i) *row++ = tau[i];
      for (i = 0; i < NJ; ++i) *row++ = sat[i];
      for (i = 0; i < NSIG; ++i) *row++ = sig[i];
      if (rec_now) {
        if (rec) rec_t[r] = t;
        ++r;
      }
      if (met_now) @PRE@_acc_row(&acc, row0, t, mpar);
    }
    if (k == n_steps) break;
    for (i = 0; i < NJ; ++i) if (sat[i] > 0) sat_time[i] += dt;
    if (sens) {  /* the step and its tangents in one */
      sin_[0] = y; sin_[1] = tau; sin_[2] = w_ext; sin_[3] = p; sin_[4] = wp; sin_[5] = &dt_v;
      sens->step(sens->ctx, sin_, y_new);
    } else {
      arg[0] = y; arg[1] = tau; arg[2] = w_ext; arg[3] = p; arg[4] = wp; arg[5] = &dt_v;
      out[0] = y_new;
      @PRE@_cstep(arg, out, iw, w, 0);
    }
    for (i = 0; i < NY; ++i) if (!isfinite(y_new[i])) status = 1;
    if (status) { status = @PRE@_blame_divergence(s2, &bad); break; }
    for (i = 0; i < NY; ++i) y[i] = y_new[i];
  }
  for (i = 0; i < NY; ++i) y_final[i] = y[i];
  info[0] = r; info[1] = status; info[2] = bad; info[3] = k;
  if (metrics) @PRE@_acc_finish(&acc, sat_time, metrics);
  return (int)status;
}
