"""The arm terms of one spatial arm, derived in CasADi SX from a `chain.Chain` by recursive
rigid-body algorithms.

`arm_terms(chain)` is a CasADi Function of the arm's state and run-time parameters

    q (n,), qd (n,), base_pos (3,), base_rpy (3,), gravity (3,), damping (n,), rotor (n,)
    [, inertial (10 n,) with ``params="symbolic"``]

giving the terms the closed-chain model needs

    p (3,)      tip frame origin in the world [m]
    R (9,)      tip frame rotation in the world, row-major (R[0, 0], R[0, 1], ..., R[2, 2])
    J (6, n)    tip Jacobian in the world frame: rows 0-2 the linear velocity of the tip frame's
                origin [m/s per joint rate], rows 3-5 the angular velocity [rad/s per joint rate]
    Jdq (6,)    Jdot qd: the tip's classical acceleration at qdd = 0, same rows [m/s^2; rad/s^2]
    H (n, n)    joint-space inertia, rotor inertias added to the diagonal [kg m^2 or kg]
    C (n,)      Coriolis, centrifugal, gravity and damping torques [N m or N], so that
                H qdd + C = tau + J^T (f; m), with (f; m) the wrench on the tip in the world
                frame at the tip frame's origin

The base frame (the chain's ``base_link``) sits at ``base_pos`` in the world, turned by the
fixed-axis roll-pitch-yaw ``base_rpy`` = (r, p, y): R_base = Rz(y) Ry(p) Rx(r), as URDF's rpy.
``gravity`` is the gravitational acceleration in the world frame (e.g. (0, 0, -9.81)), ``damping``
the viscous joint damping b (C gets b qd), ``rotor`` the reflected rotor inertias (an armature).

Algorithms, chosen by CasADi instruction count; every recursion but the first runs in the joints'
own frames, where a joint's motion is a rotation about (or a shift along) a constant axis:

- forward kinematics in the world frame: every joint's axis z_k and origin o_k, from which J's
  columns are (z_k x (p - o_k); z_k) for a revolute joint and (z_k; 0) for a prismatic one;
- recursive Newton-Euler at qdd = 0 for C, gravity entering as the base's acceleration -g; its
  forward pass gives the last body's velocity and acceleration, hence Jdot qd without a
  recursion of its own (the -g it carries is added back at the tip);
- the composite rigid-body algorithm for H, composite inertias kept as (m, m c, inertia about the
  joint frame's origin) and turned into the parent's frame by the joint's rotation, then by the
  origin's constant one (free when it is a signed permutation, as in most URDF files). H by
  columns of Newton-Euler (``h_algorithm="rnea_columns"``) costs more and is kept for comparison.

Counts of ``fn.n_instructions()`` (after ``ca.cse``, inputs and outputs included), rerun with
``python tests/spatial_reference.py``:

===============================================  ===========  ===========  ===========  ===========
arm, tip                                         constants    symbolic     H (CRBA)     H (columns)
===============================================  ===========  ===========  ===========  ===========
Panda, panda_link0 -> panda_hand (7 joints)      1954         2081         597          1420
UR5, base_link -> tool0 (6 joints)               1206         1807         319          442
===============================================  ===========  ===========  ===========  ===========

(all six outputs; the H columns count the Function of H alone, constants). Without snapping
(``snap=0``) the Panda takes 2512 instructions, the UR5 1284.

``params="constants"`` (the default) folds the chain's link inertials in as numbers; the
kinematics (joint origins and axes) are always constants. ``params="symbolic"`` makes them an input
``inertial`` of 10 numbers per body, in the order of `INERTIAL_FIELDS` (`inertial_values` gives the
chain's own), so that one compiled kernel serves a changed payload or identified parameters. It
costs 6 % more instructions on the Panda, whose inertias are full, and 50 % more on the UR5, whose
diagonal inertias and centres on an axis leave many zeros for the constants to fold away; hence
the default.

Rotation entries of the joint origins and of the tip frame, and axis components, within ``snap``
of 0 or +-1 are set to exactly 0 or +-1 before the derivation: URDF files write quarter turns as
1.5707963267948966 or 1.57079632679, whose cosines (6e-17, 4.9e-12) would otherwise enter the
arithmetic as nonzero constants. The change to the model is below ``snap`` (default 1e-9) in each
entry; ``snap=0`` keeps the file's numbers exactly.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from coopdyn.core.errors import SpecError

from coopdyn.model.spatial.chain import JOINT_TYPES, Chain

from . import so3

PARAMS = ("constants", "symbolic")
INPUTS = ("q", "qd", "base_pos", "base_rpy", "gravity", "damping", "rotor")
OUTPUTS = ("p", "R", "J", "Jdq", "H", "C")
INERTIAL_FIELDS = ("mass", "com_x", "com_y", "com_z", "ixx", "ixy", "ixz", "iyy", "iyz", "izz")


# --- the chain's constants ------------------------------------------------------------------

def check_chain(chain: Chain) -> None:
    """Check that a `Chain` can be derived: shapes, finite numbers, unit axes, rotations.

    Parameters
    ----------
    chain : Chain
        The arm.

    Raises
    ------
    SpecError
        Naming ``chain.source`` and listing every problem found (joint, field, what was
        expected, what was found).
    """
    problems = []
    if len(chain.joints) == 0:
        problems.append(f"chain {chain.base_link} -> {chain.tip_link}: no movable joint; expected at least one")

    def frame(what, T):
        T = np.asarray(T, dtype=float)
        if T.shape != (4, 4):
            problems.append(f"{what}: expected a 4 x 4 transform, found shape {T.shape}")
            return
        if not np.all(np.isfinite(T)):
            problems.append(f"{what}: expected finite numbers, found {T.tolist()}")
            return
        R = T[:3, :3]
        err = float(np.max(np.abs(R.T @ R - np.eye(3))))
        if err > 1e-6 or np.linalg.det(R) < 0:
            problems.append(f"{what}: expected a proper rotation in the upper-left 3 x 3, found one off by {err:.3g}"
                            f" (determinant {np.linalg.det(R):.6g})")
        if not np.allclose(T[3], [0, 0, 0, 1]):
            problems.append(f"{what}: expected a last row (0, 0, 0, 1), found {T[3].tolist()}")

    for j in chain.joints:
        where = f"joint {j.name!r}"
        if j.type not in JOINT_TYPES:
            problems.append(f"{where}: type expected one of {', '.join(JOINT_TYPES)}, found {j.type!r}")
        frame(f"{where} origin", j.origin)
        a = np.asarray(j.axis, dtype=float)
        if a.shape != (3,) or not np.all(np.isfinite(a)) or abs(np.linalg.norm(a) - 1) > 1e-6:
            problems.append(f"{where}: axis expected a unit 3-vector, found {a.tolist()}")
        b = j.body
        com, inertia = np.asarray(b.com, dtype=float), np.asarray(b.inertia, dtype=float)
        if not (np.isfinite(b.mass) and b.mass >= 0):
            problems.append(f"{where} body: mass expected a finite number >= 0, found {b.mass!r}")
        if com.shape != (3,) or not np.all(np.isfinite(com)):
            problems.append(f"{where} body: com expected a finite 3-vector, found {com.tolist()}")
        if inertia.shape != (3, 3) or not np.all(np.isfinite(inertia)):
            problems.append(f"{where} body: inertia expected a finite 3 x 3 matrix, found {inertia.tolist()}")
        elif not np.allclose(inertia, inertia.T, rtol=0, atol=1e-12 * max(1.0, float(np.max(np.abs(inertia))))):
            problems.append(f"{where} body: inertia expected symmetric, found {inertia.tolist()}")
        if not np.isfinite(j.damping) or j.damping < 0:
            problems.append(f"{where}: damping expected a finite number >= 0, found {j.damping!r}")
    frame("tip", chain.tip)
    if problems:
        raise SpecError(chain.source, problems, kind=f"chain {chain.base_link} -> {chain.tip_link}")


def _snapped(x, tol):
    """x with entries within tol of 0, 1 or -1 replaced by those values."""
    x = np.array(x, dtype=float)
    for v in (0.0, 1.0, -1.0):
        x[np.abs(x - v) <= tol] = v
    return x


def inertial_names(chain: Chain) -> list:
    """Names of the ``inertial`` input's entries, ``<joint>.<field>`` for each body in turn.

    Parameters
    ----------
    chain : Chain

    Returns
    -------
    list of str, length 10 n
        Fields as `INERTIAL_FIELDS`: mass [kg], centre of mass [m] and inertia about it
        [kg m^2], both in the joint's frame.
    """
    return [f"{j.name}.{f}" for j in chain.joints for f in INERTIAL_FIELDS]


def inertial_values(chain: Chain) -> np.ndarray:
    """The chain's own link inertials in the layout of the ``inertial`` input.

    Parameters
    ----------
    chain : Chain

    Returns
    -------
    ndarray, shape (10 n,)
        Per body: mass [kg], com (3,) [m], ixx, ixy, ixz, iyy, iyz, izz [kg m^2].
    """
    out = []
    for j in chain.joints:
        b = j.body
        I = np.asarray(b.inertia, dtype=float)
        out += [float(b.mass), *np.asarray(b.com, dtype=float), I[0, 0], I[0, 1], I[0, 2], I[1, 1], I[1, 2], I[2, 2]]
    return np.array(out)


def nominal_inputs(chain: Chain) -> dict:
    """Inputs other than the state at the chain's own values: the base at the world origin,
    gravity (0, 0, -9.81), the URDF's damping, no rotor inertia (and the chain's inertials).

    Parameters
    ----------
    chain : Chain

    Returns
    -------
    dict
        ``base_pos`` (3,), ``base_rpy`` (3,), ``gravity`` (3,) [m/s^2], ``damping`` (n,),
        ``rotor`` (n,) and ``inertial`` (10 n,), numpy arrays.
    """
    return {"base_pos": np.zeros(3), "base_rpy": np.zeros(3), "gravity": np.array([0.0, 0.0, -9.81]),
            "damping": np.array([j.damping for j in chain.joints], dtype=float),
            "rotor": np.zeros(chain.n), "inertial": inertial_values(chain)}


# --- small SX helpers -----------------------------------------------------------------------

def _coordinate_axis(axis):
    """(k, sign) when axis is +-e_k exactly, else None."""
    nz = np.flatnonzero(axis)
    if len(nz) == 1 and abs(axis[nz[0]]) == 1.0:
        return int(nz[0]), float(np.sign(axis[nz[0]]))
    return None


def _axis_rotation(axis, c, s):
    """Rotation by the angle with cosine c and sine s about the constant unit axis, as SX 3 x 3."""
    ca_axis = _coordinate_axis(axis)
    R = ca.SX.eye(3)
    if ca_axis is not None:
        k, sign = ca_axis
        i, j = (k + 1) % 3, (k + 2) % 3
        ss = s if sign > 0 else -s
        R[i, i], R[j, j], R[i, j], R[j, i] = c, c, -ss, ss
        return R
    K = ca.SX(np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]]))
    omc = 1 - c
    return c * ca.SX.eye(3) + s * K + omc * ca.SX(np.outer(axis, axis))


def _rotate_symmetric(R, A):
    """R A R^T of a symmetric 3 x 3 A (SX), computing the six distinct entries only."""
    M = ca.mtimes(A, R.T)
    out = ca.SX.zeros(3, 3)
    for i in range(3):
        for j in range(i, 3):
            out[i, j] = ca.dot(R[i, :].T, M[:, j])
            out[j, i] = out[i, j]
    return out


def _skew_products_sym(p, h_new, h_old):
    """-[p]x[h_new]x - [h_old]x[p]x, symmetric when h_new = h_old + m p (the parallel-axis step)."""
    pn, po = ca.dot(p, h_new), ca.dot(p, h_old)
    out = ca.SX.zeros(3, 3)
    for i in range(3):
        for j in range(i, 3):
            e = -h_new[i] * p[j] - p[i] * h_old[j]
            if i == j:
                e = e + pn + po
            out[i, j] = e
            out[j, i] = e
    return out


# --- the derivation -------------------------------------------------------------------------

def _bodies(chain, params):
    """Per body (m, h = m c, inertia about the joint frame's origin) as SX, and the inertial input."""
    n = chain.n
    if params == "symbolic":
        x = ca.SX.sym("inertial", 10 * n)
        rows = [x[10 * i:10 * i + 10] for i in range(n)]
    else:
        x = None
        vals = inertial_values(chain)
        rows = [ca.SX(vals[10 * i:10 * i + 10]) for i in range(n)]
    out = []
    for r in rows:
        m, c = r[0], r[1:4]
        Ic = ca.vertcat(ca.horzcat(r[4], r[5], r[6]), ca.horzcat(r[5], r[7], r[8]), ca.horzcat(r[6], r[8], r[9]))
        h = m * c
        # parallel axis: I_O = I_c + m ((c.c) 1 - c c^T), built symmetric entry by entry
        cc = ca.dot(c, h)
        IO = ca.SX.zeros(3, 3)
        for a in range(3):
            for b in range(a, 3):
                IO[a, b] = IO[b, a] = Ic[a, b] - c[a] * h[b] + (cc if a == b else 0)
        if params == "constants":  # fold the numbers now
            IO, h = ca.SX(ca.evalf(IO)), ca.SX(ca.evalf(h))
        out.append((m, h, IO))
    return out, x


class _Joints:
    """The chain's constant kinematics (snapped) and each joint's pose in its parent body's
    frame as SX: rotation R[i] = R0[i] Rq[i] and translation p[i]."""

    def __init__(self, chain, q, snap):
        self.n = chain.n
        self.R0 = [_snapped(np.asarray(j.origin, float)[:3, :3], snap) for j in chain.joints]
        self.axes = [_snapped(np.asarray(j.axis, float), snap) for j in chain.joints]
        self.revolute = [j.type in ("revolute", "continuous") for j in chain.joints]
        self.tip_R = _snapped(np.asarray(chain.tip, float)[:3, :3], snap)
        self.tip_p = np.asarray(chain.tip, float)[:3, 3].copy()
        self.A = [ca.SX(a) for a in self.axes]
        self.Rq, self.R, self.p = [], [], []
        for i, j in enumerate(chain.joints):
            p0 = ca.SX(np.asarray(j.origin, float)[:3, 3])
            if self.revolute[i]:
                rq, p = _axis_rotation(self.axes[i], ca.cos(q[i]), ca.sin(q[i])), p0
            else:
                rq, p = ca.SX.eye(3), p0 + ca.mtimes(ca.SX(self.R0[i]), self.A[i]) * q[i]
            self.Rq.append(rq)
            self.R.append(ca.mtimes(ca.SX(self.R0[i]), rq))
            self.p.append(p)

    def subspace_component(self, i, n_part, f_part):
        """S_i^T of a force (n_part, f_part) in joint i's frame."""
        return ca.dot(self.A[i], n_part if self.revolute[i] else f_part)

    def force_to_parent(self, i, n_part, f_part):
        """A force (moment about the origin, force) in joint i's frame, in its parent's frame."""
        f = ca.mtimes(self.R[i], f_part)
        return ca.mtimes(self.R[i], n_part) + so3.cross(self.p[i], f), f


def _kinematics(J_, base_pos, base_rpy):
    """World-frame forward kinematics: tip position, tip rotation (SX 3 x 3), J (6 x n), and
    the last joint's frame (rotation, origin) in the world."""
    Rw, pw = so3.rpy_matrix(base_rpy), base_pos
    z, o = [], []
    for i in range(J_.n):
        pw = pw + ca.mtimes(Rw, J_.p[i])
        Rw = ca.mtimes(ca.mtimes(Rw, ca.SX(J_.R0[i])), J_.Rq[i])
        z.append(ca.mtimes(Rw, J_.A[i]))
        o.append(pw)
    p_tip = pw + ca.mtimes(Rw, ca.SX(J_.tip_p))
    R_tip = ca.mtimes(Rw, ca.SX(J_.tip_R))
    J = ca.SX.zeros(6, J_.n)
    for i in range(J_.n):
        if J_.revolute[i]:
            J[0:3, i] = so3.cross(z[i], p_tip - o[i])
            J[3:6, i] = z[i]
        else:
            J[0:3, i] = z[i]
    return p_tip, R_tip, J, (Rw, pw)


def _rnea(J_, bodies, qd, a_base):
    """Newton-Euler at qdd = 0 with the base accelerating at a_base (-g in the base frame).

    Returns the joint forces S^T f (list of SX), and the last body's velocity (w, v) and
    spatial acceleration (alpha, a) in its own frame."""
    n = J_.n
    w_prev, v_prev, al_prev, a_prev = ca.SX.zeros(3), ca.SX.zeros(3), ca.SX.zeros(3), a_base
    forces = []
    for i in range(n):
        RT = J_.R[i].T
        w = ca.mtimes(RT, w_prev)
        v = ca.mtimes(RT, v_prev + so3.cross(w_prev, J_.p[i]))
        al = ca.mtimes(RT, al_prev)
        a = ca.mtimes(RT, a_prev + so3.cross(al_prev, J_.p[i]))
        sqd = J_.A[i] * qd[i]
        if J_.revolute[i]:
            w = w + sqd
            al = al + so3.cross(w, sqd)
            a = a + so3.cross(v, sqd)
        else:
            v = v + sqd
            a = a + so3.cross(w, sqd)
        m, h, IO = bodies[i]
        # I a + v x* I v, rearranged (Jacobi identity) around the origin's classical acceleration
        a_c = a + so3.cross(w, v)
        n_f = ca.mtimes(IO, al) + so3.cross(w, ca.mtimes(IO, w)) + so3.cross(h, a_c)
        f_f = m * a_c + so3.cross(al, h) + so3.cross(w, so3.cross(w, h))
        forces.append([n_f, f_f])
        w_prev, v_prev, al_prev, a_prev = w, v, al, a
    tau = [None] * n
    for i in range(n - 1, -1, -1):
        tau[i] = J_.subspace_component(i, *forces[i])
        if i > 0:
            dn, df = J_.force_to_parent(i, *forces[i])
            forces[i - 1] = [forces[i - 1][0] + dn, forces[i - 1][1] + df]
    return tau, (w_prev, v_prev), (al_prev, a_prev)


def _crba(J_, bodies):
    """Joint-space inertia by the composite rigid-body algorithm (no rotors), SX n x n."""
    n = J_.n
    H = ca.SX.zeros(n, n)
    comp = [list(b) for b in bodies]
    for i in range(n - 1, -1, -1):
        m, h, IO = comp[i]
        if J_.revolute[i]:
            Fn, Ff = ca.mtimes(IO, J_.A[i]), so3.cross(J_.A[i], h)
        else:
            Fn, Ff = so3.cross(h, J_.A[i]), m * J_.A[i]
        H[i, i] = J_.subspace_component(i, Fn, Ff)
        for j in range(i, 0, -1):  # the force S_i carries, in the frames below
            Fn, Ff = J_.force_to_parent(j, Fn, Ff)
            H[i, j - 1] = H[j - 1, i] = J_.subspace_component(j - 1, Fn, Ff)
        if i > 0:  # composite inertia into the parent's frame: rotate, then shift by p[i]
            # by Rq, then by the constant R0 (a signed permutation, free, in most URDF files)
            IO_r = _rotate_symmetric(ca.SX(J_.R0[i]), _rotate_symmetric(J_.Rq[i], IO))
            h_r = ca.mtimes(J_.R[i], h)
            h_p = h_r + m * J_.p[i]
            IO_p = IO_r + _skew_products_sym(J_.p[i], h_p, h_r)
            mp, hp, Ip = comp[i - 1]
            comp[i - 1] = [mp + m, hp + h_p, Ip + IO_p]
    return H


def _rnea_columns(J_, bodies):
    """Joint-space inertia column by column, H[:, j] = RNEA(q, 0, e_j) without gravity (rows
    i >= j; the rest by symmetry). Kept to measure against `_crba`."""
    n = J_.n
    H = ca.SX.zeros(n, n)
    for j in range(n):
        al, a = (J_.A[j], ca.SX.zeros(3)) if J_.revolute[j] else (ca.SX.zeros(3), J_.A[j])
        forces = []
        for k in range(j, n):
            if k > j:
                RT = J_.R[k].T
                al, a = ca.mtimes(RT, al), ca.mtimes(RT, a + so3.cross(al, J_.p[k]))
            m, h, IO = bodies[k]
            forces.append([ca.mtimes(IO, al) + so3.cross(h, a), m * a + so3.cross(al, h)])
        for k in range(n - 1, j - 1, -1):
            Fn, Ff = forces[k - j]
            H[k, j] = H[j, k] = J_.subspace_component(k, Fn, Ff)
            if k > j:
                dn, df = J_.force_to_parent(k, Fn, Ff)
                forces[k - j - 1] = [forces[k - j - 1][0] + dn, forces[k - j - 1][1] + df]
    return H


H_ALGORITHMS = {"crba": _crba, "rnea_columns": _rnea_columns}


def arm_terms(chain: Chain, params: str = "constants", snap: float = 1e-9, name: str = "arm_terms",
              h_algorithm: str = "crba") -> ca.Function:
    """The CasADi Function of one arm's terms (see the module docstring for inputs and outputs).

    Parameters
    ----------
    chain : Chain
        The arm, base to tip.
    params : {"constants", "symbolic"}
        Link inertials folded in as numbers, or an input ``inertial`` (10 n,) in the layout of
        `inertial_names`.
    snap : float
        Tolerance below which constant rotation entries and axis components are set to exactly
        0 or +-1 (0 to keep every number as given).
    name : str
        The Function's name (the C symbol when generated).
    h_algorithm : {"crba", "rnea_columns"}
        How H is built; "rnea_columns" (more instructions) is kept for the measurement.

    Returns
    -------
    casadi.Function
        Inputs `INPUTS` (and ``inertial``), outputs `OUTPUTS`; common subexpressions shared.

    Raises
    ------
    SpecError
        When the chain fails `check_chain`.
    ValueError
        When ``params``, ``snap`` or ``h_algorithm`` is not one of the accepted values.
    """
    if params not in PARAMS:
        raise ValueError(f"arm_terms: params expected one of {', '.join(map(repr, PARAMS))}, found {params!r}")
    if not (isinstance(snap, (int, float)) and snap >= 0):
        raise ValueError(f"arm_terms: snap expected a tolerance >= 0, found {snap!r}")
    if h_algorithm not in H_ALGORITHMS:
        raise ValueError(f"arm_terms: h_algorithm expected one of {', '.join(map(repr, H_ALGORITHMS))}, "
                         f"found {h_algorithm!r}")
    check_chain(chain)
    n = chain.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    base_pos, base_rpy, g = ca.SX.sym("base_pos", 3), ca.SX.sym("base_rpy", 3), ca.SX.sym("gravity", 3)
    damping, rotor = ca.SX.sym("damping", n), ca.SX.sym("rotor", n)
    bodies, inertial = _bodies(chain, params)
    J_ = _Joints(chain, q, snap)

    p_tip, R_tip, J, (Rn, _) = _kinematics(J_, base_pos, base_rpy)
    g_base = ca.mtimes(so3.rpy_matrix(base_rpy).T, g)
    tau, (w, v), (al, a) = _rnea(J_, bodies, qd, -g_base)
    C = ca.vertcat(*tau) + damping * qd
    # Jdot qd: the tip's classical acceleration from the last body's; the -g the recursion
    # carries as the base's acceleration is added back
    r = ca.SX(J_.tip_p)
    a_t = a + so3.cross(al, r) + so3.cross(w, v + so3.cross(w, r))
    Jdq = ca.vertcat(ca.mtimes(Rn, a_t) + g, ca.mtimes(Rn, al))
    H = H_ALGORITHMS[h_algorithm](J_, bodies) + ca.diag(rotor)

    R_rows = ca.vertcat(*[R_tip[r_, c_] for r_ in range(3) for c_ in range(3)])
    ins = [q, qd, base_pos, base_rpy, g, damping, rotor]
    in_names = list(INPUTS)
    if inertial is not None:
        ins.append(inertial)
        in_names.append("inertial")
    outs = [p_tip, R_rows, J, Jdq, H, C]
    outs = ca.cse([ca.densify(x) for x in outs])
    return ca.Function(name, ins, outs, in_names, list(OUTPUTS))


def instruction_count(fn: ca.Function, outputs=None) -> int:
    """CasADi instructions of fn, or of the Function of some of its outputs only (after ``ca.cse``).

    Parameters
    ----------
    fn : casadi.Function
        An SX Function such as `arm_terms` returns.
    outputs : sequence of str, optional
        Output names to keep (all when None).

    Returns
    -------
    int
        ``n_instructions()`` of the (reduced) Function, inputs and outputs included.
    """
    if outputs is None:
        return int(fn.n_instructions())
    ins = [fn.sx_in(i) for i in range(fn.n_in())]
    outs = fn.call(ins)
    keep = [outs[fn.index_out(o)] for o in outputs]
    sub = ca.Function(fn.name() + "_sub", ins, ca.cse(keep), fn.name_in(), list(outputs))
    return int(sub.n_instructions())
