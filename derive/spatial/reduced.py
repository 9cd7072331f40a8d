"""The spatial closed chain in reduced, drift-free coordinates, derived in CasADi SX.

The arms, grasps and modes are those of `coopdyn_derive.spatial.closed_chain` (same ``params``
layout, `closed_chain.pack_params`). A rigid arm i with n_i joints under a grasp of c_i rows
(3 point, 6 weld) keeps n_i - c_i independent joints (``independent[i]``, 0-based, e.g. from
`coopdyn.model.spatial.spec.default_independent`); its c_i dependent joints follow from the
object's pose. A flexible arm keeps all its joints. The reduced coordinates are

    z (7 + Z,)     the object's x, y, z [m] and scalar-first quaternion qw, qx, qy, qz, then per
                   arm in turn its independent joints (rigid) or all its joints (flexible)
    v (6 + Z,)     the object's centre-of-mass velocity [m/s] and angular velocity [rad/s], world
                   frame, then the rates of z's joints, same order
    qdep (D,)      the rigid arms' dependent joints in turn (ascending within an arm), D = sum c_i

Recovery. The loop-closure residual of rigid arm i is phi_i = (p_ti - s_i; log(R_ti R_gi^T)) for a
weld (the first 3 rows for a point grasp), s_i = p + R g_i, R_gi = R R_g(rpy_i). Its derivative
in the dependent joints is J_i's dependent columns J_dep (the rotation rows to first order in
the rotation error, so Newton's step stays quadratically convergent). K Newton steps
qdep <- qdep - J_dep^-1 phi, unrolled, warm-started from the ``qdep`` given; each solve by
Householder QR (backward stable, no pivoting needed, no squared condition number). Outputs: the
dependent joints, the residual max |phi_i| per rigid arm after the last step [m or rad, the
larger], and per rigid arm ``pivot`` = min_j |r_jj| of the QR of J_dep at the recovered joints:
r_jj is the distance of column j from the span of the columns before it, so
sigma_min(J_dep) <= pivot and pivot = 0 exactly when J_dep is singular (it is a cheap upper bound
of the smallest singular value, not the value itself; ``tests/test_spatial_reduced.py`` measures
the ratio). ``ok`` is 1 when every residual is below ``tol`` and every pivot above ``sv_tol``;
`check_recovery` turns a 0 into an error naming the arm, its dependent joints and the value.

Velocities. J_dep qd_dep = (v + w x r_i; w)[:c_i] - J_ind qd_ind at the recovered joints, by the
same QR (r_i = R g_i).

Dynamics. vdot is closed_chain's qdd at the recovered full state (q, qd), its entries picked into
v's layout: the object's 6, then the kept joints'. The alternative, projecting the KKT system
onto the reduced velocities (G^T M G vdot = G^T (F - M Gdot v) with qd = G v), needs G =
(-J_dep^-1 J_ind, ...) and its time derivative on top of the same arm terms and the same
recovery; the exact KKT solve by the Schur complement needs only the c x c constraint block. The
projected form was not built, so it is not counted: the KKT route's cost over closed_chain is the
recovery and the rate solve (vdot minus closed_chain in the table below), which the projected
form needs as well.

Integration (``step``). Runge-Kutta-Munthe-Kaas of order 4 on the object's orientation: over a
step from the unit quaternion q0, the orientation is exp(sigma) * q0 with sigma in R^3, sigma(0) = 0,
sigma' = dexp^-1_sigma(w) = w - sigma x w / 2 + sigma x (sigma x w) / 12, the series cut where
the dropped terms are O(|sigma|^4 |w|) = O(h^4) in sigma', O(h^5) over a step, and the
classical RK4 tableau runs on (p, sigma, kept joints, v). Each stage's quaternion is
exp(sigma_k) * q0, exactly unit up to rounding; the step ends with exp(sigma_1) * q0 divided by
its norm (a change of order 1e-16). The error is that of RK4: O(h^5) per step, O(h^4) over a run,
in every coordinate (sigma stays O(h |w|)). The
dependent joints are recovered at every stage, each warm-started from the previous stage's, and
once more at the step's end (what ``qdep`` returns, the next step's warm start).

A fixed choice of independent joints has its own singularities: where an arm's dependent
columns lose rank the chart ends, though the arm itself may be regular. Torque-free runs under
gravity from the test states reach one within 0.3 to 4 s (the recovery then reports ok = 0, as it
must); staying on one chart for a long run needs motion that keeps away from them, or a change of
independent joints at run time (not done here).

Counts of ``fn.n_instructions()`` (after ``ca.cse``, inputs and outputs included), K = 8 and
K_stage = 4 (the defaults), rerun with ``python tests/test_spatial_reduced.py``; closed_chain's own
count for comparison:

==========================================  =======  ==========  =====  ======  ============
arms, grasps, modes                         recover  full_state  vdot   step    closed_chain
==========================================  =======  ==========  =====  ======  ============
two Pandas, welds, RR                       15192    15631       22695  71500   8683
three UR5s, point grasps, RRR               7753     8153        13264  42294   6735
two Pandas, welds, RF                       7630     7887        13495  44178   6869
three UR5s, point grasps, FRF               2625     2819        7111   24765   5374
==========================================  =======  ==========  =====  ======  ============

One Newton step costs about 840 instructions per Panda under a weld (kinematics, 6 x 6 QR and
solve, the rotation's log) and 280 per UR5 under a point grasp (recover with K = 1: 3474 and
1852). With K = 4, K_stage = 2 the step takes 54760 (RR) and 33864 (RRR) instructions.
With ``predict=True`` (what the generated kernels use, derive/spatial/emit.py: the first stage
checks the converged start, the later stages and the step's end start from the joints the
dependent rates predict) and K_stage = 2, the two Pandas' RR step takes 50316 instructions.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from coopdyn.core.errors import SpecError

from coopdyn_derive.spatial import closed_chain as cc
from coopdyn_derive.spatial import dynamics as dyn
from coopdyn_derive.spatial import so3

ROWS = {"point": 3, "weld": 6}


class RecoveryError(RuntimeError):
    """The dependent joints of a rigid arm could not be recovered (no convergence, or a
    dependent Jacobian too close to singular)."""


class Layout:
    """Where every arm's joints sit in z, v and qdep.

    Attributes
    ----------
    arms : list of dict
        Per arm: ``n``, ``mode``, ``rows`` (constraint rows, 0 for a flexible arm), ``kept``
        (0-based joints in z), ``dep`` (0-based joints in qdep), ``z`` (slice into z's joint part,
        add 7 for z, 6 for v), ``d`` (slice into qdep), ``q`` (slice into the full joints).
    Z, D, N : int
        Kept joints, dependent joints, all joints.
    tol, sv_tol : float
        The recovery's tolerances (set by `reduced`).
    """

    def __init__(self, chains, grasps, modes, independent):
        self.arms, problems = [], []
        zat = dat = qat = 0
        if len(independent) != len(chains):
            raise SpecError("reduced", [f"independent: expected one entry per arm ({len(chains)}), "
                                        f"found {len(independent)}"], kind="reduced closed-chain model")
        for i, (ch, kind, mode, ind) in enumerate(zip(chains, grasps, modes, independent)):
            n = ch.n
            if mode == "F":
                kept, dep, rows = list(range(n)), [], 0
                if ind not in (None, (), []) and sorted(ind) != kept:
                    problems.append(f"independent[{i}]: a flexible arm keeps all its joints, expected None, "
                                    f"found {list(ind)!r}")
            else:
                rows = ROWS[kind]
                ind = [] if ind is None else [int(j) for j in ind]
                if len(ind) != n - rows or len(set(ind)) != len(ind) or any(j < 0 or j >= n for j in ind):
                    problems.append(f"independent[{i}]: a rigid {kind} on {n} joints expected {n - rows} distinct "
                                    f"0-based joints in 0..{n - 1}, found {ind!r}")
                    ind = list(range(max(n - rows, 0)))
                kept = sorted(ind)
                dep = [j for j in range(n) if j not in kept]
            self.arms.append(dict(n=n, mode=mode, kind=kind, rows=rows, kept=kept, dep=dep,
                                  z=slice(zat, zat + len(kept)), d=slice(dat, dat + len(dep)),
                                  q=slice(qat, qat + n)))
            zat, dat, qat = zat + len(kept), dat + len(dep), qat + n
        if problems:
            raise SpecError("reduced", problems, kind="reduced closed-chain model")
        self.Z, self.D, self.N = zat, dat, qat
        self.tol, self.sv_tol = 1e-12, 1e-6

    def rigid(self):
        return [(i, a) for i, a in enumerate(self.arms) if a["mode"] == "R"]

    def reduce(self, q, qd):
        """(z, v, qdep) of a full state (q (N + 7,), qd (N + 6,)), NumPy."""
        q, qd = np.asarray(q, float), np.asarray(qd, float)
        N = self.N
        zj = [q[a["q"]][a["kept"]] for a in self.arms]
        vj = [qd[a["q"]][a["kept"]] for a in self.arms]
        dj = [q[a["q"]][a["dep"]] for a in self.arms]
        return (np.concatenate([q[N:N + 7]] + zj), np.concatenate([qd[N:N + 6]] + vj),
                np.concatenate([np.zeros(0)] + dj))


# --- SX helpers -----------------------------------------------------------------------------

def _qr(A):
    """Householder QR of a square SX A: (list of reflectors (j, v, beta), R as a list of rows,
    min_j |r_jj|)."""
    n = A.size1()
    M = [[A[i, j] for j in range(n)] for i in range(n)]
    refl, piv = [], None
    for j in range(n):
        x = [M[i][j] for i in range(j, n)]
        nrm = ca.sqrt(sum(xi * xi for xi in x))
        alpha = -ca.if_else(x[0] >= 0, 1, -1) * nrm
        v = [x[0] - alpha] + x[1:]
        vtv = 2 * (nrm * nrm - alpha * x[0])  # |x - alpha e1|^2
        beta = 2 / vtv
        for c in range(j + 1, n):
            s = beta * sum(v[k] * M[j + k][c] for k in range(len(v)))
            for k in range(len(v)):
                M[j + k][c] = M[j + k][c] - s * v[k]
        M[j][j] = alpha
        refl.append((j, v, beta))
        a = ca.fabs(alpha)
        piv = a if piv is None else ca.fmin(piv, a)
    return refl, M, piv


def _qr_solve(fact, b):
    """A^-1 b (b an SX column) from `_qr`'s factorisation."""
    refl, M, _ = fact
    n = len(M)
    y = [b[i] for i in range(n)]
    for j, v, beta in refl:
        s = beta * sum(v[k] * y[j + k] for k in range(len(v)))
        for k in range(len(v)):
            y[j + k] = y[j + k] - s * v[k]
    x = [None] * n
    for i in range(n - 1, -1, -1):
        e = y[i]
        for c in range(i + 1, n):
            e = e - M[i][c] * x[c]
        x[i] = e / M[i][i]
    return ca.vertcat(*x)


def _quat_mul(a, b):
    aw, av, bw, bv = a[0], a[1:4], b[0], b[1:4]
    return ca.vertcat(aw * bw - ca.dot(av, bv), aw * bv + bw * av + so3.cross(av, bv))


def _quat_exp(sig):
    """exp of the rotation vector sig as a unit quaternion (cos(t/2), sin(t/2) sig / t), t = |sig|,
    by its series below t^2 = 1e-6 (error below 1e-20)."""
    x = ca.dot(sig, sig)
    small = x < 1e-6
    xs = ca.if_else(small, 1, x)
    t = ca.sqrt(xs)
    c = ca.if_else(small, 1 - x / 8 + x * x / 384, ca.cos(t / 2))
    s = ca.if_else(small, 0.5 - x / 48 + x * x / 3840, ca.sin(t / 2) / t)
    return ca.vertcat(c, s * sig)


class _Model:
    """The SX building blocks shared by the Functions."""

    def __init__(self, chains, grasps, modes, independent, snap):
        self.chains, self.grasps, self.modes, self.snap = list(chains), list(grasps), modes, snap
        cc._check(self.chains, self.grasps, modes)
        self.L = Layout(self.chains, self.grasps, modes, independent)
        self.layout = cc._layout(self.chains)
        self.n_params = self.layout[-1][1] + self.layout[-1][2]

    def fields(self, P):
        return {f: P[a:a + s] for f, a, s in self.layout}

    def _pose(self, z):
        p, quat = z[0:3], z[3:7]
        return p, so3.quat_matrix(quat[0], quat[1:4])

    def _kin(self, i, qi, F):
        J_ = dyn._Joints(self.chains[i], qi, self.snap)
        pt, Rt, J, _ = dyn._kinematics(J_, F[f"arm{i}.base_pos"], F[f"arm{i}.base_rpy"])
        return pt, Rt, J

    def _arm_q(self, i, zj, qdep):
        """Arm i's full joints from its kept ones and its dependent ones (SX)."""
        a = self.L.arms[i]
        qi = [None] * a["n"]
        for k, j in enumerate(a["kept"]):
            qi[j] = zj[k]
        for k, j in enumerate(a["dep"]):
            qi[j] = qdep[k]
        return ca.vertcat(*qi)

    def _residual(self, i, pt, Rt, p, R, F):
        rows = self.L.arms[i]["rows"]
        s = p + ca.mtimes(R, F[f"arm{i}.grasp_pos"])
        phi = pt - s
        if rows == 6:
            Rg = ca.mtimes(R, so3.rpy_matrix(F[f"arm{i}.grasp_rpy"]))
            phi = ca.vertcat(phi, so3.log_rotation(ca.mtimes(Rt, Rg.T)))
        return phi

    def recover(self, z, qdep, F, K):
        """SX: recovered qdep, residual per rigid arm, pivot per rigid arm, and per rigid arm
        (full joints, J, QR of J_dep) at the recovered joints."""
        p, R = self._pose(z)
        zj = z[7:]
        out_d, res, piv, at = [], [], [], {}
        for i, a in self.L.rigid():
            d = qdep[a["d"]]
            zi = zj[a["z"]]
            for _ in range(K + 1):
                qi = self._arm_q(i, zi, d)
                pt, Rt, J = self._kin(i, qi, F)
                phi = self._residual(i, pt, Rt, p, R, F)
                Jd = J[:a["rows"], a["dep"]]
                fact = _qr(Jd)
                if _ < K:
                    d = d - _qr_solve(fact, phi)
            out_d.append(d)
            res.append(ca.mmax(ca.fabs(phi)))
            piv.append(fact[2])
            at[i] = (qi, J, fact)
        return (ca.vertcat(*out_d) if out_d else ca.SX.zeros(0), ca.vertcat(*res) if res else ca.SX.zeros(0),
                ca.vertcat(*piv) if piv else ca.SX.zeros(0), at)

    def full_state(self, z, v, qdep, F, K):
        """SX full (q, qd) with the recovered dependent joints and rates, and the recovery outputs."""
        d, res, piv, at = self.recover(z, qdep, F, K)
        p, R = self._pose(z)
        vel, w = v[0:3], v[3:6]
        zj, vj = z[7:], v[6:]
        qs, qds = [], []
        for i, a in enumerate(self.L.arms):
            if a["mode"] == "F":
                qs.append(zj[a["z"]])
                qds.append(vj[a["z"]])
                continue
            qi, J, fact = at[i]
            r = ca.mtimes(R, F[f"arm{i}.grasp_pos"])
            target = ca.vertcat(vel + so3.cross(w, r), w)[:a["rows"]]
            rhs = target - ca.mtimes(J[:a["rows"], a["kept"]], vj[a["z"]]) if a["kept"] else target
            qd_dep = _qr_solve(fact, rhs)
            qdi = [None] * a["n"]
            for k, j in enumerate(a["kept"]):
                qdi[j] = vj[a["z"]][k]
            for k, j in enumerate(a["dep"]):
                qdi[j] = qd_dep[k]
            qs.append(qi)
            qds.append(ca.vertcat(*qdi))
        q = ca.vertcat(*qs, z[0:7])
        qd = ca.vertcat(*qds, v[0:6])
        return q, qd, d, res, piv

    def pick(self, qdd):
        """v's layout from the full (N + 6,) accelerations."""
        N = self.L.N
        parts = [qdd[N:N + 6]]
        for a in self.L.arms:
            if a["kept"]:
                parts.append(qdd[a["q"]][a["kept"]])
        return ca.vertcat(*parts)


def _ok(res, piv, tol, sv_tol):
    if res.numel() == 0:
        return ca.SX(1)
    return ca.logic_and(ca.mmax(res) < tol, ca.mmin(piv) > sv_tol)


def _check_args(K, tol, sv_tol, name="K"):
    problems = []
    if not (isinstance(K, (int, np.integer)) and 1 <= K <= 50):
        problems.append(f"{name}: expected a whole number of Newton steps in 1..50, found {K!r}")
    if not (isinstance(tol, (int, float)) and tol > 0):
        problems.append(f"tol: expected a positive tolerance [m, rad], found {tol!r}")
    if not (isinstance(sv_tol, (int, float)) and sv_tol >= 0):
        problems.append(f"sv_tol: expected a tolerance >= 0, found {sv_tol!r}")
    if problems:
        raise SpecError("reduced", problems, kind="reduced closed-chain model")


def reduced(chains, grasps, modes, independent, K: int = 8, K_stage: int = 4, tol: float = 1e-12,
            sv_tol: float = 1e-6, snap: float = 1e-9, prefix: str = "reduced", predict: bool = False,
            with_step: bool = True) -> dict:
    """The reduced closed chain's CasADi Functions (conventions in the module docstring).

    Parameters
    ----------
    chains, grasps, modes
        As `closed_chain.closed_chain`.
    independent : sequence
        Per arm: the 0-based independent joints of a rigid arm (n_i - c_i of them), None for a
        flexible arm.
    K : int
        Newton steps per recovery (unrolled) in ``recover``, ``full_state`` and ``vdot``.
    K_stage : int
        Newton steps per recovery inside ``step``, where each warm start is the previous stage's
        solution, O(h) away (quadratic convergence; 3 steps fell short of 1e-12 once, at 1.3e-12, near a pivot of 0.07 on
        the Pandas, hence 4).
    tol : float
        Largest accepted final loop-closure residual [m, rad].
    sv_tol : float
        Smallest accepted QR pivot of a dependent Jacobian (see the module docstring).
    snap : float
        As `closed_chain.closed_chain` (the same constant kinematics in both).
    prefix : str
        The Functions' names start with it.
    predict : bool
        False: each recovery in ``step`` starts from the previous one's joints (``qdep_warm``
        itself for the first stage). True: ``qdep_warm`` must be converged at z (the first
        stage then takes no Newton step, only checks it), each later stage starts from the
        joints the dependent rates predict, qdep_warm + c h qd_dep of the stage before (an
        O(h^2) error, so K_stage = 2 Newton steps reach rounding), and the end of the step from
        qdep_warm + h/6 (qd_dep1 + 2 qd_dep2 + 2 qd_dep3 + qd_dep4), the RK4 combination of the
        stages' dependent rates (O(h^5)), followed by one Newton step.
    with_step : bool
        False leaves out ``vdot``, ``step`` and ``advance`` (a caller that needs only the
        recoveries of this K, and builds the step from another call).

    Returns
    -------
    dict of casadi.Function and the `Layout`
        Inputs named ``qdep_warm`` (the warm start), outputs ``qdep`` (the recovered joints).
        ``recover``: (z (7 + Z), qdep_warm (D), params (P)) -> (qdep (D) [rad or m], residual (R,)
        [m or rad], pivot (R,), ok ()), R the rigid arms;
        ``full_state``: (z, v, qdep, params) -> (q (N + 7), qd (N + 6), qdep, residual, pivot, ok);
        ``vdot``: (z, v, qdep, tau (N), wrench (6), params) -> (vdot (6 + Z), qdep, residual,
        pivot, ok);
        ``step``: (z, v, qdep_warm, tau, wrench, params, h ()) [h in s] -> (z_next, v_next, qdep at the end,
        residual (the largest over the step's five recoveries), pivot (the smallest), ok);
        ``advance`` (with ``predict`` only): ``step``'s inputs -> ``step``'s outputs, then the full
        state (q (N + 7), qd (N + 6)) at the step's start and at its end;
        ``layout``: the `Layout`.

    Raises
    ------
    SpecError
        When the arms, grasps, modes or independent joints do not fit together, or K, tol,
        sv_tol are out of range.
    """
    _check_args(K, tol, sv_tol)
    _check_args(K_stage, tol, sv_tol, name="K_stage")
    m = _Model(chains, grasps, modes, independent, snap)
    L = m.L
    L.tol, L.sv_tol = tol, sv_tol
    z, v = ca.SX.sym("z", 7 + L.Z), ca.SX.sym("v", 6 + L.Z)
    qdep, P = ca.SX.sym("qdep", L.D), ca.SX.sym("params", m.n_params)
    tau, wrench, h = ca.SX.sym("tau", L.N), ca.SX.sym("wrench", 6), ca.SX.sym("h")
    F = m.fields(P)
    out = {"layout": L}

    d, res, piv, _ = m.recover(z, qdep, F, K)
    out["recover"] = _function(f"{prefix}_recover", [z, qdep, P], ["z", "qdep_warm", "params"],
                               [d, res, piv, _ok(res, piv, tol, sv_tol)], ["qdep", "residual", "pivot", "ok"])
    q, qd, d, res, piv = m.full_state(z, v, qdep, F, K)
    out["full_state"] = _function(f"{prefix}_full_state", [z, v, qdep, P], ["z", "v", "qdep_warm", "params"],
                                  [q, qd, d, res, piv, _ok(res, piv, tol, sv_tol)],
                                  ["q", "qd", "qdep", "residual", "pivot", "ok"])
    if not with_step:
        return out
    cfn = cc.closed_chain(m.chains, m.grasps, modes, name=f"{prefix}_cc", snap=snap)

    def vdot_of(z_, v_, qdep_, K_=K, rates=False):
        q_, qd_, d_, r_, p_ = m.full_state(z_, v_, qdep_, F, K_)
        qdd = cfn(q_, qd_, tau, wrench, P)[0]
        if rates:  # the dependent joints' rates, qdep's order
            return m.pick(qdd), d_, r_, p_, ca.vertcat(*[qd_[a["q"]][a["dep"]] for _, a in L.rigid()])
        return m.pick(qdd), d_, r_, p_

    vd, d, res, piv = vdot_of(z, v, qdep)
    out["vdot"] = _function(f"{prefix}_vdot", [z, v, qdep, tau, wrench, P],
                            ["z", "v", "qdep_warm", "tau", "wrench", "params"],
                            [vd, d, res, piv, _ok(res, piv, tol, sv_tol)], ["vdot", "qdep", "residual", "pivot", "ok"])

    # RKMK4: y = (p, sigma, kept joints, v), the orientation exp(sigma) q0
    q0 = z[3:7] / ca.norm_2(z[3:7])

    full = []  # each stage's full (q, qd)

    def stage(p_, sig, zj, v_, qdep_, K_):
        z_ = ca.vertcat(p_, _quat_mul(_quat_exp(sig), q0), zj)
        q_, qd_, d_, r_, pv_ = m.full_state(z_, v_, qdep_, F, K_)
        full.append((q_, qd_))
        a = m.pick(cfn(q_, qd_, tau, wrench, P)[0])
        rd_ = ca.vertcat(*[qd_[a_["q"]][a_["dep"]] for _, a_ in L.rigid()])
        w = v_[3:6]
        sdot = w - 0.5 * so3.cross(sig, w) + so3.cross(sig, so3.cross(sig, w)) / 12
        return (v_[0:3], sdot, v_[6:], a), d_, r_, pv_, rd_

    y0 = (z[0:3], ca.SX.zeros(3), z[7:], v)
    ks, ress, pivs, rates, dq = [], [], [], [], qdep
    for c in (0.0, 0.5, 0.5, 1.0):
        y = y0 if not ks else tuple(a + c * h * k for a, k in zip(y0, ks[-1]))
        if predict:
            warm, K_ = (qdep, 0) if not ks else (qdep + c * h * rates[-1], K_stage)
        else:
            warm, K_ = dq, K_stage
        k, dq, r_, pv_, rd_ = stage(*y, warm, K_)
        ks.append(k)
        ress.append(r_)
        pivs.append(pv_)
        rates.append(rd_)
    y1 = tuple(a + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4) for a, k1, k2, k3, k4 in zip(y0, *ks))
    quat1 = _quat_mul(_quat_exp(y1[1]), q0)
    quat1 = quat1 / ca.norm_2(quat1)
    z1 = ca.vertcat(y1[0], quat1, y1[2])
    if predict:
        warm = qdep + h / 6 * (rates[0] + 2 * rates[1] + 2 * rates[2] + rates[3])
        q1, qd1, d1, r1, pv1 = m.full_state(z1, y1[3], warm, F, 1)
    else:
        d1, r1, pv1, _ = m.recover(z1, dq, F, K_stage)
    ress.append(r1)
    pivs.append(pv1)
    if L.D:
        res_all = _rowwise(ress, ca.fmax)
        piv_all = _rowwise(pivs, ca.fmin)
    else:
        res_all, piv_all = ca.SX.zeros(0), ca.SX.zeros(0)
    out["step"] = _function(f"{prefix}_step", [z, v, qdep, tau, wrench, P, h],
                            ["z", "v", "qdep_warm", "tau", "wrench", "params", "h"],
                            [z1, y1[3], d1, res_all, piv_all, _ok(res_all, piv_all, tol, sv_tol)],
                            ["z_next", "v_next", "qdep", "residual", "pivot", "ok"])
    if predict:  # the step with the full states at its start (the first stage's) and its end
        out["advance"] = _function(f"{prefix}_advance", [z, v, qdep, tau, wrench, P, h],
                                   ["z", "v", "qdep_warm", "tau", "wrench", "params", "h"],
                                   [z1, y1[3], d1, res_all, piv_all, _ok(res_all, piv_all, tol, sv_tol),
                                    full[0][0], full[0][1], q1, qd1],
                                   ["z_next", "v_next", "qdep", "residual", "pivot", "ok", "q", "qd",
                                    "q_next", "qd_next"])
    return out


def _rowwise(cols, op):
    acc = cols[0]
    for c in cols[1:]:
        acc = op(acc, c)
    return acc


def _function(name, ins, in_names, outs, out_names):
    outs = ca.cse([ca.densify(ca.SX(x)) for x in outs])
    return ca.Function(name, ins, outs, in_names, out_names)


def check_recovery(out, layout: Layout, chains, where: str = "recovery") -> None:
    """Raise when a recovery failed: the arm, its dependent joints and the offending value named.

    Parameters
    ----------
    out : dict
        The outputs ``residual``, ``pivot`` (and ``ok``) of a Function from `reduced`, numbers.
    layout : Layout
    chains : sequence of Chain
        For the joint names.
    where : str
        Prefix of the message (e.g. the time of the step).

    Raises
    ------
    RecoveryError
        Listing every rigid arm whose residual is above the tolerance or whose pivot is below it.
    """
    res = np.asarray(out["residual"], float).reshape(-1)
    piv = np.asarray(out["pivot"], float).reshape(-1)
    ok = float(np.asarray(out["ok"], float).reshape(-1)[0]) if "ok" in out else 1.0
    if ok == 1.0:
        return
    problems = []
    for k, (i, a) in enumerate(layout.rigid()):
        if res[k] < layout.tol and piv[k] > layout.sv_tol:
            continue
        names = ", ".join(chains[i].joints[j].name for j in a["dep"])
        problems.append(f"arm{i} (dependent joints {names}): loop-closure residual {res[k]:.3e}, "
                        f"dependent Jacobian's smallest QR pivot {piv[k]:.3e}")
    raise RecoveryError(f"{where}: the dependent joints could not be recovered; " + "; ".join(problems))
