"""Forward kinematics and the tip Jacobian of a `Chain` in NumPy (the runtime's own, independent of
the CasADi derivation in `coopdyn_derive.spatial.dynamics`): the system-file reader checks the
initial assembly and chooses independent joints with it, without the derive extra.

Conventions are those of `coopdyn.model.spatial.chain`: joint i's frame is the previous body's
frame times ``Joint.origin`` times the joint's motion (a rotation by q_i about ``Joint.axis`` for
revolute and continuous joints, a translation by q_i along it for prismatic ones); the tip frame is
the last joint's frame times ``Chain.tip``. The base frame (``base_link``) sits in the world at
(``base_pos``, R = Rz(yaw) Ry(pitch) Rx(roll) of ``base_rpy``), as a URDF ``<origin>``.
"""
from __future__ import annotations

import numpy as np

from .chain import Chain
from .urdf import rpy_matrix


def axis_rotation(axis, angle) -> np.ndarray:
    """The rotation by `angle` about the unit vector `axis` (Rodrigues' formula).

    Parameters
    ----------
    axis : array_like, shape (3,)
        Unit axis.
    angle : float
        Angle [rad].

    Returns
    -------
    ndarray, shape (3, 3)
    """
    x, y, z = (float(a) for a in axis)
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * (K @ K)


def _check(chain: Chain, q, base_pos, base_rpy):
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (chain.n,):
        raise ValueError(f"{chain.source}: q has {q.size} entries, expected {chain.n} (one per movable joint "
                         f"from '{chain.base_link}' to '{chain.tip_link}')")
    base_pos = np.asarray(base_pos, dtype=float).reshape(-1)
    base_rpy = np.asarray(base_rpy, dtype=float).reshape(-1)
    if base_pos.shape != (3,) or base_rpy.shape != (3,):
        raise ValueError(f"{chain.source}: base_pos and base_rpy must have 3 entries each, found "
                         f"{base_pos.size} and {base_rpy.size}")
    return q, base_pos, base_rpy


def joint_frames(chain: Chain, q, base_pos=(0.0, 0.0, 0.0), base_rpy=(0.0, 0.0, 0.0)):
    """The world pose of every joint frame (after its motion) and of the tip frame.

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (n,)
        Joint positions [rad or m], chain order.
    base_pos : array_like, shape (3,)
        Position of the base frame in the world [m].
    base_rpy : array_like, shape (3,)
        Fixed-axis roll, pitch, yaw of the base frame in the world [rad].

    Returns
    -------
    frames : list of ndarray, each (4, 4)
        Joint i's frame in the world, i = 0 .. n-1.
    tip : ndarray, shape (4, 4)
        The tip frame in the world.

    Raises
    ------
    ValueError
        `q` does not have one entry per joint, or the base pose not three entries each.
    """
    q, base_pos, base_rpy = _check(chain, q, base_pos, base_rpy)
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(base_rpy)
    T[:3, 3] = base_pos
    frames = []
    for j, qi in zip(chain.joints, q):
        M = np.eye(4)
        if j.type == "prismatic":
            M[:3, 3] = qi * np.asarray(j.axis, dtype=float)
        else:
            M[:3, :3] = axis_rotation(j.axis, qi)
        T = T @ np.asarray(j.origin, dtype=float) @ M
        frames.append(T)
    return frames, T @ np.asarray(chain.tip, dtype=float)


def tip_pose(chain: Chain, q, base_pos=(0.0, 0.0, 0.0), base_rpy=(0.0, 0.0, 0.0)):
    """The tip frame in the world.

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (n,)
        Joint positions [rad or m].
    base_pos : array_like, shape (3,)
        Base frame position in the world [m].
    base_rpy : array_like, shape (3,)
        Base frame roll, pitch, yaw [rad] (R = Rz(yaw) Ry(pitch) Rx(roll)).

    Returns
    -------
    p : ndarray, shape (3,)
        Tip frame origin in the world [m].
    R : ndarray, shape (3, 3)
        Tip frame orientation in the world (columns: its axes).

    Raises
    ------
    ValueError
        Wrong sizes (see `joint_frames`).
    """
    _, T = joint_frames(chain, q, base_pos, base_rpy)
    return T[:3, 3].copy(), T[:3, :3].copy()


def tip_jacobian(chain: Chain, q, base_pos=(0.0, 0.0, 0.0), base_rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    """The geometric Jacobian of the tip frame, world frame.

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (n,)
        Joint positions [rad or m].
    base_pos, base_rpy : array_like, shape (3,)
        Base frame pose in the world [m, rad] (see `tip_pose`).

    Returns
    -------
    ndarray, shape (6, n)
        Rows 0-2: the tip origin's velocity [m/s] per unit joint rate; rows 3-5: the tip frame's
        angular velocity [rad/s] per unit joint rate; both in world axes.

    Raises
    ------
    ValueError
        Wrong sizes (see `joint_frames`).
    """
    frames, T = joint_frames(chain, q, base_pos, base_rpy)
    p_tip = T[:3, 3]
    J = np.zeros((6, chain.n))
    for i, (j, F) in enumerate(zip(chain.joints, frames)):
        # The motion about (along) the axis leaves the axis fixed, so the frame after it serves.
        z = F[:3, :3] @ np.asarray(j.axis, dtype=float)
        if j.type == "prismatic":
            J[:3, i] = z
        else:
            J[:3, i] = np.cross(z, p_tip - F[:3, 3])
            J[3:, i] = z
    return J


def rotation_angle(R) -> float:
    """The angle [rad] of a rotation matrix (0 .. pi), robust near 0 and pi.

    Parameters
    ----------
    R : array_like, shape (3, 3)

    Returns
    -------
    float
    """
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = 0.5 * (np.trace(R) - 1.0)
    return float(np.arctan2(s, c))


def rpy_quaternion(rpy) -> np.ndarray:
    """The unit quaternion (scalar first) of fixed-axis roll, pitch, yaw.

    Parameters
    ----------
    rpy : array_like, shape (3,)
        Roll, pitch, yaw [rad], R = Rz(yaw) Ry(pitch) Rx(roll).

    Returns
    -------
    ndarray, shape (4,)
        (qw, qx, qy, qz), qw >= 0.
    """
    r, p, y = (0.5 * float(a) for a in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    q = np.array([cr * cp * cy + sr * sp * sy,
                  sr * cp * cy - cr * sp * sy,
                  cr * sp * cy + sr * cp * sy,
                  cr * cp * sy - sr * sp * cy])
    return q if q[0] >= 0 else -q
