"""Small SX helpers of rotations shared by the spatial derivations: cross products, skew matrices,
fixed-axis roll-pitch-yaw (R = Rz(y) Ry(p) Rx(r), as URDF), scalar-first quaternions and the
rotation vector (log map)."""
from __future__ import annotations

import casadi as ca


def cross(a, b):
    return ca.vertcat(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def skew(a):
    return ca.vertcat(ca.horzcat(0, -a[2], a[1]), ca.horzcat(a[2], 0, -a[0]), ca.horzcat(-a[1], a[0], 0))


def rpy_matrix(rpy):
    cr, sr = ca.cos(rpy[0]), ca.sin(rpy[0])
    cp, sp = ca.cos(rpy[1]), ca.sin(rpy[1])
    cy, sy = ca.cos(rpy[2]), ca.sin(rpy[2])
    cysp, sysp = cy * sp, sy * sp
    R = ca.SX.zeros(3, 3)
    R[0, 0], R[0, 1], R[0, 2] = cy * cp, cysp * sr - sy * cr, cysp * cr + sy * sr
    R[1, 0], R[1, 1], R[1, 2] = sy * cp, sysp * sr + cy * cr, sysp * cr - cy * sr
    R[2, 0], R[2, 1], R[2, 2] = -sp, cp * sr, cp * cr
    return R


def quat_matrix(qw, qv):
    """Rotation of the quaternion (qw, qv) divided by its norm: 1 + 2 (qw [v] + [v]^2) / |q|^2."""
    s = 2 / (qw * qw + ca.dot(qv, qv))
    K = skew(qv)
    return ca.SX.eye(3) + s * (qw * K + ca.mtimes(K, K))


def quaternion_matrix(quat):
    """Rotation matrix of a scalar-first quaternion (w, x, y, z), divided by its squared norm so
    that any nonzero quaternion gives a rotation.

    Parameters
    ----------
    quat : SX or array_like, shape (4,)

    Returns
    -------
    SX, shape (3, 3)
        R with v_world = R v_object.
    """
    return quat_matrix(quat[0], ca.vertcat(quat[1], quat[2], quat[3]))


def log_rotation(E):
    """Rotation vector of the rotation E (SX 3 x 3), angle below a half turn.

    theta = angle / sin(angle) * vee(E - E^T) / 2, the factor by its series near angle 0 where the
    closed form is 0 / 0."""
    w = 0.5 * ca.vertcat(E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1])  # sin(angle) * axis
    c = 0.5 * (E[0, 0] + E[1, 1] + E[2, 2] - 1)
    x = ca.dot(w, w)
    small = x < 1e-8
    xs = ca.if_else(small, 1, x)
    sn = ca.sqrt(xs)
    factor = ca.if_else(small, 1 + x / 6 + 3 * x * x / 40, ca.atan2(sn, c) / sn)
    return factor * w
