/* ---------------------------------------------------------------------------------------------
 * Control sample of the @LAW@ law for every running member of a @PRE@ stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (@PRE@_fmeas), the law (@SYS@_@LAW@) and the path (@SYS@_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, @SL_NEE@),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void @PRE@_@LAW@_sample_v(@PRE@_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = @ST_NY@, NQ = @ST_NQ@, NT = @ST_NT@, NP = @ST_NP@, NWP = @ST_NWP@, NL = @SL_NL@,
         NF = @SL_NF@, NEE = @SL_NEE@, NCP = @SL_NCP@, NPP = @SL_NPP@ };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      @SYS@_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      @PRE@_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      @SYS@_@LAW@_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; @SYS@_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}
