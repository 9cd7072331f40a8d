"""Independent reference of the spatial closed chain in full coordinates
(`coopdyn_derive.spatial.closed_chain`): NumPy and Pinocchio, no code shared with the derivation.

Per arm Pinocchio's CRBA, RNEA, frame Jacobian (LOCAL_WORLD_ALIGNED) and classical acceleration
(through `spatial_reference.reference_terms`), the arm's potential from Pinocchio's joint
placements; the object's Newton-Euler equations, the grasp constraint Jacobians, the spring and
damper forces (rotation vectors by ``pin.log3``) and the full KKT matrix [M A^T; A 0] solved by
``numpy.linalg.solve``, all written here. Also: closed configurations (bases placed where the grasps
close), velocities on the rigid grasps' constraint manifold and the quaternion's rate.

Parameters come as a dict: ``gravity`` (3,), ``arms`` a list of dicts with ``base_pos``,
``base_rpy``, ``damping``, ``rotor``, ``grasp_pos``, ``grasp_rpy``, ``k``, ``d``, ``k_rot``,
``d_rot``, and ``object`` with ``m`` and ``I_b`` (3, 3).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

import spatial_reference as sr


@dataclass
class RefArm:
    """One arm of the reference: Pinocchio model, its base and tip frames, grasp kind, mode."""
    model: object
    base: str
    tip: str
    grasp: str  # "point" or "weld"
    mode: str  # "R" or "F"

    @property
    def n(self):
        return self.model.nv


def hat(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def quat_to_matrix(quat):
    """Rotation of the scalar-first quaternion (normalised first)."""
    qw, qx, qy, qz = np.asarray(quat, dtype=float) / np.linalg.norm(quat)
    return pin.Quaternion(qw, qx, qy, qz).toRotationMatrix()


def matrix_to_quat(R):
    """Scalar-first unit quaternion of R."""
    Q = pin.Quaternion(np.asarray(R, dtype=float))
    return np.array([Q.w, Q.x, Q.y, Q.z])


def quat_rate(quat, omega):
    """d quat / dt for the world-frame angular velocity omega: 1/2 (0, omega) * quat."""
    w, x = quat[0], np.asarray(quat[1:])
    return 0.5 * np.concatenate([[-omega @ x], w * omega + np.cross(omega, x)])


def split(arms, q, qd):
    """Per-arm (q_i, qd_i) and the object's (p, quat, v, omega)."""
    out, at = [], 0
    for a in arms:
        out.append((q[at:at + a.n], qd[at:at + a.n]))
        at += a.n
    return out, q[at:at + 3], q[at + 3:at + 7], qd[at:at + 3], qd[at + 3:at + 6]


def arm_potential(arm, qi, base_pos, base_rpy, gravity):
    """-sum m_k g . c_k over the moving bodies, from Pinocchio's joint placements."""
    model = arm.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, qi)
    M_wb = pin.SE3(pin.rpy.rpyToMatrix(*base_rpy), np.asarray(base_pos, dtype=float))
    M_wo = M_wb * data.oMf[model.getFrameId(arm.base)].inverse()
    V = 0.0
    for j in range(1, model.njoints):
        c = (M_wo * data.oMi[j]).act(model.inertias[j].lever)
        V -= model.inertias[j].mass * float(np.asarray(gravity) @ c)
    return V


def reference(arms, q, qd, tau, wrench, P):
    """The closed chain's accelerations, grasp wrenches, energy and power, and the rigid grasps'
    constraint Jacobian.

    Returns
    -------
    dict
        qdd (N + 6,), grasp_wrenches (G,) stacked per arm (3 point, 6 weld), energy, power,
        A (c, N + 6) and Adq (c,) = Adot qd of the rigid grasps' rows.
    """
    q, qd, tau, wrench = (np.asarray(x, dtype=float) for x in (q, qd, tau, wrench))
    per_arm, p, quat, v, w = split(arms, q, qd)
    N = sum(a.n for a in arms)
    g = np.asarray(P["gravity"], dtype=float)
    R = quat_to_matrix(quat)
    m, I = P["object"]["m"], R @ np.asarray(P["object"]["I_b"]) @ R.T
    Mfull = np.zeros((N + 6, N + 6))
    F = np.zeros(N + 6)
    Mfull[N:N + 3, N:N + 3] = m * np.eye(3)
    Mfull[N + 3:, N + 3:] = I
    F[N:N + 3] = m * g + wrench[:3]
    F[N + 3:] = wrench[3:] - np.cross(w, I @ w)
    energy = 0.5 * m * v @ v + 0.5 * w @ I @ w - m * g @ p
    power = wrench[:3] @ v + wrench[3:] @ w
    A_rows, b_rows, gw, rigid = [], [], [], []
    at = 0
    for arm, a, (qi, qdi) in zip(arms, P["arms"], per_arm):
        n = arm.n
        t = sr.reference_terms(arm.model, arm.base, arm.tip, qi, qdi, a["base_pos"], a["base_rpy"], g,
                               np.asarray(a["damping"]), np.asarray(a["rotor"]))
        sl = slice(at, at + n)
        Mfull[sl, sl] = t["H"]
        F[sl] = tau[sl] - t["C"]
        energy += 0.5 * qdi @ t["H"] @ qdi + arm_potential(arm, qi, a["base_pos"], a["base_rpy"], g)
        power += tau[sl] @ qdi - np.asarray(a["damping"]) @ (qdi * qdi)
        r = R @ np.asarray(a["grasp_pos"], dtype=float)
        s = p + r
        Rg = R @ pin.rpy.rpyToMatrix(*a["grasp_rpy"])
        if arm.mode == "F":
            vt, wt = t["J"][:3] @ qdi, t["J"][3:] @ qdi
            e, edot = s - t["p"], v + np.cross(w, r) - vt
            f = a["k"] * e + a["d"] * edot
            energy += 0.5 * a["k"] * e @ e
            power -= a["d"] * edot @ edot
            tip_wrench = np.concatenate([f, np.zeros(3)])
            F[N:N + 3] -= f
            F[N + 3:] -= np.cross(r, f)
            if arm.grasp == "weld":
                th = pin.log3(Rg @ t["R"].T)
                mt = a["k_rot"] * th + a["d_rot"] * (w - wt)
                energy += 0.5 * a["k_rot"] * th @ th
                power -= a["d_rot"] * (w - wt) @ (w - wt)
                tip_wrench[3:] = mt
                F[N + 3:] -= mt
                gw.append(-np.concatenate([f, mt]))
            else:
                gw.append(-f)
            F[sl] += t["J"].T @ tip_wrench
        else:
            rows = 3 if arm.grasp == "point" else 6
            # phi = p_t - s (and the orientation): d/dt gives J qd_i - v - w x r (and w_t - w)
            Ai = np.zeros((rows, N + 6))
            Ai[:, sl] = t["J"][:rows]
            Ai[:3, N:N + 3] = -np.eye(3)
            Ai[:3, N + 3:] = hat(r)
            bi = t["Jdq"][:rows].copy()
            bi[:3] -= np.cross(w, np.cross(w, r))
            if rows == 6:
                Ai[3:, N + 3:] = -np.eye(3)
            A_rows.append(Ai)
            b_rows.append(bi)
            gw.append(None)
            rigid.append((len(gw) - 1, rows))
        at += n
    c = sum(r for _, r in rigid)
    A = np.vstack(A_rows) if A_rows else np.zeros((0, N + 6))
    b = np.concatenate(b_rows) if b_rows else np.zeros(0)
    K = np.block([[Mfull, A.T], [A, np.zeros((c, c))]])
    sol = np.linalg.solve(K, np.concatenate([F, -b]))
    qdd, lam = sol[:N + 6], sol[N + 6:]
    # the generalised constraint force -A^T lambda, read on the object's coordinates per grasp
    at_l = 0
    for k, rows in rigid:
        li = lam[at_l:at_l + rows]
        gen = -A[at_l:at_l + rows].T @ li
        f_obj, mom_com = gen[N:N + 3], gen[N + 3:]
        r = R @ np.asarray(P["arms"][k]["grasp_pos"], dtype=float)
        wr = [f_obj] if rows == 3 else [f_obj, mom_com - np.cross(r, f_obj)]
        gw[k] = np.concatenate(wr)
        at_l += rows
    return {"qdd": qdd, "grasp_wrenches": np.concatenate(gw), "energy": float(energy), "power": float(power),
            "A": A, "Adq": b}


def tip_pose(arm, qi):
    """(p, R) of the tip frame in the arm's base frame at joints qi."""
    model = arm.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, qi)
    M = data.oMf[model.getFrameId(arm.base)].inverse() * data.oMf[model.getFrameId(arm.tip)]
    return np.array(M.translation), np.array(M.rotation)


def closing_bases(arms, qs, p, R, grasp_pos, grasp_rpy):
    """Base poses (base_pos, base_rpy) per arm that put every tip on its grasp target
    (p + R g_i, R R_g(rpy_i)) at joints qs."""
    out = []
    for arm, qi, gp, gr in zip(arms, qs, grasp_pos, grasp_rpy):
        M_target = pin.SE3(R @ pin.rpy.rpyToMatrix(*gr), p + R @ np.asarray(gp, dtype=float))
        pt, Rt = tip_pose(arm, qi)
        M_wb = M_target * pin.SE3(Rt, pt).inverse()
        out.append((np.array(M_wb.translation), np.array(pin.rpy.matrixToRpy(M_wb.rotation))))
    return out


def project_velocity(A, qd):
    """qd projected onto the null space of A (least-squares, A of full row rank or not)."""
    if A.shape[0] == 0:
        return qd
    return qd - np.linalg.pinv(A) @ (A @ qd)
