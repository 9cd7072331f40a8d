"""Plain NumPy geometry needed before any kernel is built: 2-link kinematics, closed-form
inverse kinematics, the grasp map and assembly of a configuration onto the grasp constraints.

The generated kernels compute the same quantities; tests check that the two agree.
"""
from __future__ import annotations

import math

import numpy as np


def rot(phi: float) -> np.ndarray:
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s], [s, c]])


def arm_fk(base, lengths, th1: float, th2: float) -> np.ndarray:
    """End-effector position (2,) of a 2-link arm; th1 absolute, th2 relative."""
    l1, l2 = lengths
    return np.array([base[0] + l1 * math.cos(th1) + l2 * math.cos(th1 + th2),
                     base[1] + l1 * math.sin(th1) + l2 * math.sin(th1 + th2)])


def arm_ik(base, lengths, target, elbow: float) -> tuple[float, float]:
    """Joint angles (th1, th2) putting the end-effector at `target`; sign(sin th2) = elbow.

    Raises ValueError when the target is out of reach.
    """
    l1, l2 = lengths
    dx, dy = target[0] - base[0], target[1] - base[1]
    d2 = dx * dx + dy * dy
    c2 = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    if abs(c2) > 1.0:
        raise ValueError(f"distance {math.sqrt(d2):.4f} m outside the reach "
                         f"[{abs(l1 - l2):.4f}, {l1 + l2:.4f}] m")
    s2 = math.copysign(math.sqrt(max(0.0, 1 - c2 * c2)), elbow)
    th2 = math.atan2(s2, c2)
    th1 = math.atan2(dy, dx) - math.atan2(l2 * s2, l1 + l2 * c2)
    return th1, th2


def wrap_near(angle: float, ref: float) -> float:
    """`angle` shifted by a multiple of 2 pi to lie within pi of `ref`."""
    return ref + (angle - ref + math.pi) % (2 * math.pi) - math.pi


def grasp_map(points, links, phi: float):
    """Grasp matrix and virtual-linkage maps of point grasps.

    points: (n, 2) grasp points in the object frame; links: 2n-3 pairs (i, j), 0-based.
    Returns G (3, 2n), E (2n, 2n-3), E_bar (2n-3, 2n), W = [G; E_bar] (2n, 2n).
    """
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    r = pts @ rot(phi).T
    G = np.zeros((3, 2 * n))
    for i in range(n):
        G[0, 2 * i] = G[1, 2 * i + 1] = 1.0
        G[2, 2 * i], G[2, 2 * i + 1] = -r[i, 1], r[i, 0]
    E = np.zeros((2 * n, len(links)))
    for c, (i, j) in enumerate(links):
        e = r[j] - r[i]
        nrm = np.linalg.norm(e)
        e = e / nrm if nrm > 0 else e
        E[2 * i:2 * i + 2, c] = -e
        E[2 * j:2 * j + 2, c] = e
    EtE = E.T @ E
    E_bar = np.linalg.solve(EtE, E.T) if np.linalg.matrix_rank(EtE) == len(links) else np.zeros(E.T.shape)
    return G, E, E_bar, np.vstack([G, E_bar])


def assemble(spec, pose=None):
    """Object pose (3,) and joint angles (2n,) that satisfy every grasp constraint exactly.

    With `pose` None the pose comes from the file: phi from `initial.phi_deg`, position from
    `initial.position` or, if absent, the mean of the positions the arms' initial joints imply.
    Elbow branches and angle ranges follow the file's initial joints. Raises ValueError with a
    message naming the field when the arms do not close on the object or cannot reach it.
    """
    if pose is None:
        phi = spec.initial_phi
        R = rot(phi)
        centres = np.array([arm_fk(a.base, a.link_lengths, *a.initial_joints) - R @ np.asarray(a.grasp.point)
                            for a in spec.arms])
        centre = np.asarray(spec.initial_position) if spec.initial_position else centres.mean(axis=0)
        dev = np.linalg.norm(centres - centre, axis=1)
        if dev.max() > spec.assembly_tolerance:
            worst = int(dev.argmax())
            detail = ", ".join(f"arm {i + 1}: ({c[0]:.4f}, {c[1]:.4f})" for i, c in enumerate(centres))
            raise ValueError(
                f"field 'arms[{worst}].initial_joints_deg': the initial configuration does not close on "
                f"the object: the arms' end-effectors put the object centre at {detail}; arm {worst + 1} "
                f"is {dev.max():.4f} m from ({centre[0]:.4f}, {centre[1]:.4f}), more than "
                f"initial.assembly_tolerance = {spec.assembly_tolerance} m. Check the joint angles "
                f"(and their signs) against the grasp points.")
        pose = (float(centre[0]), float(centre[1]), phi)
    arms = [(a.base, a.link_lengths, a.grasp.point, 1.0 if math.sin(a.initial_joints[1]) >= 0 else -1.0,
             a.initial_joints) for a in spec.arms]
    return np.asarray(pose, dtype=float), ik_all(arms, pose)


def ik_all(arms, pose):
    """Joint angles (2n,) putting every end-effector on its grasp point at object `pose`.

    arms: per arm (base, lengths, grasp point, elbow sign, reference angles); each angle is
    shifted by 2 pi multiples to lie within pi of its reference. Raises ValueError naming the arm.
    """
    x, y, phi = (float(v) for v in pose)
    R = rot(phi)
    q = np.zeros(2 * len(arms))
    problems = []
    for i, (base, lengths, gp, elbow, ref) in enumerate(arms):
        s = np.array([x, y]) + R @ np.asarray(gp)
        try:
            th1, th2 = arm_ik(base, lengths, s, elbow)
        except ValueError as e:
            problems.append(f"field 'arms[{i}].grasp.point': arm {i + 1} cannot reach its grasp point "
                            f"({s[0]:.4f}, {s[1]:.4f}) at object pose ({x:.4f}, {y:.4f}, "
                            f"{math.degrees(phi):.2f} deg): {e}")
            continue
        q[2 * i] = wrap_near(th1, ref[0])
        q[2 * i + 1] = wrap_near(th2, ref[1])
    if problems:
        raise ValueError("; ".join(problems))
    return q
