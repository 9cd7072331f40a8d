"""Assembly of a spatial system file: the inverse kinematics that puts each arm's tip on its grasp
target, and the checks of the assembled state (static holding torques, the flexible grasps' modes).

Used to write the initial joints of the bundled spatial systems (runtime/systems/two_panda_box.toml,
three_ur5_plate.toml) and by tests/test_spatial_bundled.py. Re-solve a file's joints from its
current ``initial_joints_deg`` (the starting guess) and print them::

    .venv/bin/python tests/spatial_assembly.py runtime/systems/two_panda_box.toml
    .venv/bin/python tests/spatial_assembly.py runtime/systems/three_ur5_plate.toml --tool-axis 0 0 -1

(``--write`` puts the solution into the file; ``--report`` prints an assembled file's numbers:
assembly error, limit margins, singular values, static torques, the flexible grasps' fastest mode).

A weld fixes the tip's pose (6 equations); a point grasp only its position (3), so for a point
grasp the tip's z axis can be required to point along a world direction (``--tool-axis``, 2 more
equations); the rest of the redundancy is resolved by damped least squares from the guess (the
minimum-norm step each iteration), so a guess near the wanted posture picks the branch.

The kinematics are `coopdyn.model.spatial.kinematics` (the runtime's NumPy forward kinematics),
the file is read raw (TOML) so that a file which does not assemble yet can be solved.
"""
from __future__ import annotations

import argparse
import math
import sys
import tomllib
import warnings
from pathlib import Path

import numpy as np

from coopdyn.model.spatial.kinematics import rpy_quaternion, tip_jacobian, tip_pose
from coopdyn.model.spatial.urdf import read_chain, rpy_matrix


def matrix_rpy(R) -> np.ndarray:
    """Fixed-axis roll, pitch, yaw [rad] of a rotation, R = Rz(yaw) Ry(pitch) Rx(roll) (the inverse
    of `rpy_matrix`; pitch in [-pi/2, pi/2], roll = 0 at the gimbal lock).

    Parameters
    ----------
    R : array_like, shape (3, 3)

    Returns
    -------
    ndarray, shape (3,)
    """
    R = np.asarray(R, dtype=float)
    p = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:
        return np.array([0.0, p, math.atan2(-R[0, 1], R[1, 1])])
    return np.array([math.atan2(R[2, 1], R[2, 2]), p, math.atan2(R[1, 0], R[0, 0])])


def _log_rotation(E) -> np.ndarray:
    """Rotation vector of E (angle below a half turn)."""
    w = 0.5 * np.array([E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]])
    s, c = np.linalg.norm(w), 0.5 * (np.trace(E) - 1.0)
    ang = math.atan2(s, c)
    return w if s < 1e-12 else w * (ang / s)


def solve_joints(chain, q_guess, position, rotation=None, tool_axis=None, base=(0.0, 0.0, 0.0),
                 base_rpy=(0.0, 0.0, 0.0), tol=1e-12, max_iter=500, damping=1e-9):
    """Joints that put the chain's tip frame at `position` (and `rotation`, or its z axis along
    `tool_axis`), by damped least squares on the world-frame tip Jacobian.

    Parameters
    ----------
    chain : coopdyn.model.spatial.chain.Chain
    q_guess : array_like, shape (n,)
        Starting joints [rad or m]; of a redundant arm's solutions, the iteration ends near it.
    position : array_like, shape (3,)
        Wanted tip origin in the world [m].
    rotation : array_like, shape (3, 3), optional
        Wanted tip orientation in the world (a weld).
    tool_axis : array_like, shape (3,), optional
        Wanted world direction of the tip's z axis (normalised here); ignored with `rotation`.
    base, base_rpy : array_like, shape (3,)
        Base frame pose in the world [m, rad].
    tol : float
        Convergence: largest position error [m] and orientation error [rad] below it.
    max_iter : int
    damping : float
        Levenberg damping lambda^2 of the step dq = J^T (J J^T + lambda^2 1)^-1 e.

    Returns
    -------
    q : ndarray, shape (n,)
    error : float
        The largest remaining error entry [m or rad].

    Raises
    ------
    RuntimeError
        When the error does not fall below `tol` in `max_iter` iterations (the target is out of
        reach, or the guess is too far).
    """
    q = np.array(q_guess, dtype=float)
    p_t = np.asarray(position, dtype=float)
    axis = None if tool_axis is None or rotation is not None else np.asarray(tool_axis, float) / np.linalg.norm(tool_axis)
    err = np.inf
    for _ in range(max_iter):
        p, R = tip_pose(chain, q, base, base_rpy)
        J = tip_jacobian(chain, q, base, base_rpy)
        rows, es = [J[:3]], [p_t - p]
        if rotation is not None:
            rows.append(J[3:])
            es.append(_log_rotation(np.asarray(rotation, float) @ R.T))
        elif axis is not None:
            z = R[:, 2]
            # dz/dt = omega x z = -[z]x omega: the rows of the achieved axis, as J's are of p
            S = np.array([[0.0, -z[2], z[1]], [z[2], 0.0, -z[0]], [-z[1], z[0], 0.0]])
            rows.append(-S @ J[3:])
            es.append(axis - z)
        A, e = np.vstack(rows), np.concatenate(es)
        err = float(np.max(np.abs(e)))
        if err < tol:
            return q, err
        q = q + A.T @ np.linalg.solve(A @ A.T + damping * np.eye(A.shape[0]), e)
    raise RuntimeError(f"{chain.source}: inverse kinematics to '{chain.tip_link}' ended at error {err:.3g} "
                       f"after {max_iter} iterations, expected below {tol:g}")


def _read(path):
    path = Path(path)
    with open(path, "rb") as f:
        return path, tomllib.load(f)


def file_targets(path):
    """Per arm of a spatial system file (read raw): its chain, base pose, guess and grasp target.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    list of dict
        name, chain, base (3,) [m], base_rpy (3,) [rad], guess (n,) [rad] (the file's
        initial_joints_deg), kind ("point" or "weld"), position (3,) [m] and rotation (3, 3)
        (the weld's target orientation; None for a point grasp), world frame.
    """
    path, data = _read(path)
    p = np.asarray(data["initial"]["position"], float)
    R = rpy_matrix(np.radians(data["initial"].get("rpy_deg", [0.0, 0.0, 0.0])))
    out = []
    for i, a in enumerate(data["arms"]):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the locked fingers' note
            chain = read_chain(path.parent / a["urdf"], a.get("base_link"), a["tip_link"], where=f"arms[{i}]")
        g = a["grasp"]
        kind = g.get("kind", "point")
        out.append({"name": a.get("name", f"arm{i + 1}"), "chain": chain,
                    "base": np.asarray(a["base"], float),
                    "base_rpy": np.radians(a.get("base_rpy_deg", [0.0, 0.0, 0.0])),
                    "guess": np.radians(a["initial_joints_deg"]), "kind": kind,
                    "position": p + R @ np.asarray(g["point"], float),
                    "rotation": R @ rpy_matrix(np.radians(g["rpy_deg"])) if kind == "weld" else None})
    return out


def solve_file(path, tool_axis=None, tol=1e-12):
    """Solve every arm of a spatial system file from its current joints (see `solve_joints`).

    Parameters
    ----------
    path : str or Path
    tool_axis : array_like, shape (3,), optional
        World direction of the tip's z axis for the point grasps.
    tol : float

    Returns
    -------
    list of (name, q (n,) [rad], error [m or rad])
    """
    return [(t["name"], *solve_joints(t["chain"], t["guess"], t["position"], t["rotation"], tool_axis,
                                      t["base"], t["base_rpy"], tol=tol))
            for t in file_targets(path)]


def static_torques(spec, terms=None):
    """Joint torques that hold a spatial system at rest at its initial state, with the grasp
    wrenches shared so that the largest torque relative to its limit is small: the torques
    tau_i = g_i(q) + J_i^T w_i, w_i the wrench arm i applies on the object (force, and for a weld
    the moment about the grasp point, world frame), with G w = -(m g; 0) (the object at rest),
    w = G^+ (-(m g; 0)) + N t and t by least squares of tau_j / limit_j over all joints.

    Parameters
    ----------
    spec : coopdyn.model.spatial.spec.SpatialSpec
    terms : callable, optional
        terms(i, arm) -> (J (6, n), gravity torques (n,)) of arm i at its initial joints, at rest
        (world frame; H qdd + g = tau + J^T (wrench on the tip)). Default: the CasADi derivation,
        `coopdyn_derive.spatial.dynamics.arm_terms`.

    Returns
    -------
    dict
        ``tau``: list of ndarray (n_i,) [N m]; ``ratio``: list of ndarray, |tau| / torque limit;
        ``tau_min_norm``, ``ratio_min_norm``: the same for the minimum-norm wrench (t = 0);
        ``wrench``: ndarray (nw,) of the shared wrenches.
    """
    from coopdyn_derive.spatial import grasp as gr
    if terms is None:
        terms = _derived_terms(spec)
    kinds = [a.grasp.kind for a in spec.arms]
    quat = rpy_quaternion(spec.initial_rpy)
    G = gr.grasp_map([a.grasp.point for a in spec.arms], kinds, quat, spec.initial_position)[0]
    b = -np.concatenate([spec.object_mass * np.asarray(spec.gravity), np.zeros(3)])
    w0 = np.linalg.lstsq(G, b, rcond=None)[0]
    _, s, Vt = np.linalg.svd(G)
    N = Vt[int(np.sum(s > 1e-10 * s[0])):].T
    JT, C, lim, blocks, k = [], [], [], [], 0
    for i, a in enumerate(spec.arms):
        J, g = terms(i, a)
        r = a.grasp.n_constraints
        blocks.append((k, k + r))
        JT.append(np.asarray(J)[:r].T)
        C.append(np.asarray(g, float))
        lim.append(np.asarray(a.torque_limits, float))
        k += r
    nw = k

    def tau_of(w):
        return [c + jt @ w[s0:s1] for c, jt, (s0, s1) in zip(C, JT, blocks)]

    D = np.concatenate(lim)
    base = np.concatenate(tau_of(w0)) / D
    # tau is affine in w: each internal-force direction's column is tau(n_j) - tau(0)
    tau_zero = np.concatenate(tau_of(np.zeros(nw)))
    cols = np.column_stack([np.concatenate(tau_of(N[:, j])) - tau_zero for j in range(N.shape[1])]) / D[:, None]
    t = np.linalg.lstsq(cols, -base, rcond=None)[0]
    w = w0 + N @ t
    tau, tau0 = tau_of(w), tau_of(w0)
    return {"tau": tau, "ratio": [np.abs(x) / l for x, l in zip(tau, lim)], "tau_min_norm": tau0,
            "ratio_min_norm": [np.abs(x) / l for x, l in zip(tau0, lim)], "wrench": w}


def _derived_terms(spec):
    from coopdyn_derive.spatial import dynamics as dyn
    fns = {}

    def terms(i, a):
        key = a.urdf_sha256 + a.tip_link
        if key not in fns:
            fns[key] = dyn.arm_terms(a.chain, name="arm_terms")
        n = a.n_joints
        out = fns[key](q=np.asarray(a.initial_joints), qd=np.zeros(n), base_pos=np.asarray(a.base),
                       base_rpy=np.asarray(a.base_rpy), gravity=np.asarray(spec.gravity),
                       damping=np.asarray(a.joint_damping), rotor=np.asarray(a.rotor_inertias))
        return np.array(out["J"].full()), np.array(out["C"].full()).reshape(-1)
    return terms


def closed_chain_params(spec):
    """The ``params`` vector of `coopdyn_derive.spatial.closed_chain` for a spec (every grasp's
    stiffness and damping as the file gives them, 0 where absent).

    Parameters
    ----------
    spec : SpatialSpec

    Returns
    -------
    ndarray, shape (P,)
    """
    from coopdyn_derive.spatial import closed_chain as cc
    arms = [{"base_pos": a.base, "base_rpy": a.base_rpy, "damping": a.joint_damping, "rotor": a.rotor_inertias,
             "grasp_pos": a.grasp.point, "grasp_rpy": a.grasp.rpy, "k": a.grasp.stiffness or 0.0,
             "d": a.grasp.damping or 0.0, "k_rot": a.grasp.rot_stiffness or 0.0,
             "d_rot": a.grasp.rot_damping or 0.0} for a in spec.arms]
    return cc.pack_params([a.chain for a in spec.arms], spec.gravity, arms,
                          {"m": spec.object_mass, "I_b": np.asarray(spec.object_inertia)})


def initial_state(spec):
    """(q (N + 7,), qd (N + 6,)) of the initial state at rest, closed_chain's layout."""
    q = np.concatenate([np.asarray(a.initial_joints) for a in spec.arms] + [np.asarray(spec.initial_position),
                        rpy_quaternion(spec.initial_rpy)])
    return q, np.zeros(spec.nv)


def flexible_modes(spec, tau=None):
    """Eigenvalues of the all-flexible closed chain linearised at the initial state at rest
    (`coopdyn_derive.spatial.closed_chain` with every grasp "F", the file's stiffness and damping).

    The state is (joints, object position, object rotation vector in the world) and the rates;
    the object's rotation is perturbed on the left, q_obj = exp(dtheta) q_0, matching the world
    angular velocity of qd.

    Parameters
    ----------
    spec : SpatialSpec
    tau : array_like, shape (N,), optional
        Joint torques held during the linearisation (default zero; they only shift the
        operating point's gravity terms).

    Returns
    -------
    ndarray, shape (2 (N + 6),), complex
        Eigenvalues [1/s], sorted by modulus.
    """
    import casadi as ca
    from coopdyn_derive.spatial import closed_chain as cc
    N = spec.n_joints
    fn = cc.closed_chain([a.chain for a in spec.arms], [a.grasp.kind for a in spec.arms], "F" * spec.n_arms)
    q0, _ = initial_state(spec)
    dx = ca.SX.sym("dx", N + 6)
    qd = ca.SX.sym("qd", N + 6)
    th = dx[N + 3:N + 6]
    # exp(dtheta) as a quaternion, to first order (enough for the Jacobian at dtheta = 0)
    e = ca.vertcat(1, 0.5 * th)
    w0, v0 = q0[N + 3], ca.DM(q0[N + 4:N + 7])
    qw = e[0] * w0 - ca.dot(e[1:], v0)
    qv = e[0] * v0 + w0 * e[1:] + ca.cross(e[1:], v0)
    q = ca.vertcat(ca.DM(q0[:N + 3]) + dx[:N + 3], qw, qv)
    tau = np.zeros(N) if tau is None else np.asarray(tau, float)
    qdd = fn(q=q, qd=qd, tau=tau, wrench=np.zeros(6), params=closed_chain_params(spec))["qdd"]
    jac = ca.Function("lin", [dx, qd], [ca.jacobian(qdd, dx), ca.jacobian(qdd, qd)])
    A21, A22 = (np.array(x.full()) for x in jac(np.zeros(N + 6), np.zeros(N + 6)))
    n = N + 6
    A = np.block([[np.zeros((n, n)), np.eye(n)], [A21, A22]])
    lam = np.linalg.eigvals(A)
    return lam[np.argsort(np.abs(lam))]


def rk4_gain(z):
    """|R(z)| of the classical Runge-Kutta method, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (stable
    for a mode lambda at step dt when |R(lambda dt)| <= 1)."""
    z = np.asarray(z, dtype=complex)
    return np.abs(1 + z + z ** 2 / 2 + z ** 3 / 6 + z ** 4 / 24)


def report(path, dt=1e-3) -> list:
    """The assembled state's numbers of a spatial system file that loads (`coopdyn.load_spec`):
    per arm the assembly error, the smallest joint-limit margin and the default independent
    joints' smallest singular value; the static torques' largest fraction of the limits; the
    fastest linearised mode with every grasp flexible.

    Parameters
    ----------
    path : str or Path
    dt : float
        Step [s] the modes are compared with.

    Returns
    -------
    list of str
        Lines to print.
    """
    import coopdyn
    from coopdyn.model.spatial.spec import constraint_rows, dependent_sv
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        spec = coopdyn.load_spec(path)
    out = []
    for i, a in enumerate(spec.arms):
        p, R = a.tip_pose()
        s, Rg = spec.grasp_target(i)
        ang = np.linalg.norm(_log_rotation(Rg @ R.T)) if a.grasp.kind == "weld" else float("nan")
        q = np.asarray(a.initial_joints)
        margin = min(min(x - j.lower, j.upper - x) for x, j in zip(q, a.chain.joints))
        sv = dependent_sv(a.tip_jacobian()[constraint_rows(a.grasp.kind)], a.independent_joints)
        out.append(f"{a.name}: assembly {np.linalg.norm(p - s):.2e} m, {ang:.2e} rad; limit margin "
                   f"{margin:.3f} rad; independent joints {[j + 1 for j in a.independent_joints]}, "
                   f"dependent smallest singular value {sv:.4f}")
    st = static_torques(spec)
    for a, t, r, r0 in zip(spec.arms, st["tau"], st["ratio"], st["ratio_min_norm"]):
        out.append(f"{a.name}: static torques [{', '.join(f'{x:.3f}' for x in t)}] N m, largest "
                   f"{r.max():.1%} of its limit (minimum-norm wrench: {r0.max():.1%})")
    lam = flexible_modes(spec, np.concatenate(st["tau"]))
    fast = lam[np.argmax(np.abs(lam))]
    out.append(f"all grasps flexible: fastest mode {fast.real:.1f} {fast.imag:+.1f}i 1/s, |lambda| dt = "
               f"{abs(fast) * dt:.3f}, 2 pi / |lambda| = {2 * np.pi / abs(fast) / dt:.1f} dt; RK4 gain "
               f"of the decaying modes at most {rk4_gain(lam[lam.real < -1e-9] * dt).max():.6f}")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file", help="a spatial system file (TOML)")
    ap.add_argument("--tool-axis", nargs=3, type=float, default=None,
                    help="world direction of the tip's z axis for point grasps (e.g. 0 0 -1)")
    ap.add_argument("--digits", type=int, default=9, help="decimals of the printed degrees")
    ap.add_argument("--report", action="store_true",
                    help="print the assembled file's numbers (`report`) instead of solving")
    ap.add_argument("--write", action="store_true",
                    help="replace the file's initial_joints_deg lines (in arm order) by the solution")
    args = ap.parse_args(argv)
    if args.report:
        print("\n".join(report(args.file)))
        return 0
    lines = []
    for name, q, err in solve_file(args.file, args.tool_axis):
        lines.append(f"initial_joints_deg = [{', '.join(f'{x:.{args.digits}f}' for x in np.degrees(q))}]")
        print(f"# {name}: error {err:.2e}\n{lines[-1]}")
    if args.write:
        text = Path(args.file).read_text().split("\n")
        at = [k for k, t in enumerate(text) if t.startswith("initial_joints_deg")]
        if len(at) != len(lines):
            raise SystemExit(f"{args.file}: {len(at)} initial_joints_deg lines, expected {len(lines)} (one per arm)")
        for k, t in zip(at, lines):
            text[k] = t
        Path(args.file).write_text("\n".join(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())
