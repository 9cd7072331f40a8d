/* ---------------------------------------------------------------------------------------------
 * Stepper context of @PRE@ (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = @ST_NY@ minimal-state values, NR = @ST_NR@ reference angles,
 * NQ = @ST_NQ@ coordinates, NS = @ST_NS@ elbow sines, NT = @ST_NT@ torques, 3 wrench values,
 * NP = @ST_NP@ plant parameters and NWP = @ST_NWP@ wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as @PRE@_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} @PRE@_stepper_t;

CASADI_SYMBOL_EXPORT long long @PRE@_stepper_sizes(long long* out)
{
  out[0] = sizeof(@PRE@_stepper_t); out[1] = @ST_NY@; out[2] = @ST_NR@; out[3] = @ST_NQ@; out[4] = @ST_NS@;
  out[5] = @ST_NT@; out[6] = @ST_NP@; out[7] = @ST_NWP@; out[8] = @ST_NOUT@; out[9] = @ST_NROW@;
  return 10;
}
