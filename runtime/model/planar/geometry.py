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


def _u(a: float) -> np.ndarray:
    return np.array([math.cos(a), math.sin(a)])


def chain_fk(base, lengths, theta) -> tuple[np.ndarray, float]:
    """Tip position (2,) and absolute angle of the last link of a planar serial arm.

    theta: joint angles (n,), theta_1 absolute, the others relative to the previous link.
    """
    p = np.asarray(base, dtype=float).copy()
    a = 0.0
    for l, th in zip(lengths, theta):
        a += th
        p = p + l * _u(a)
    return p, a


def _virtual_links(lengths, theta, j, k, n_eff):
    """The rigid groups of a chain whose dependent joints are j < k (0-based): group A = links
    j..k-1 seen from link j's frame, group B = links k..n_eff-1 seen from link k's frame.
    Returns (V_A, V_B) as vectors (2,) in those frames."""
    VA, b = np.zeros(2), 0.0
    for m in range(j, k):
        if m > j:
            b += theta[m]
        VA = VA + lengths[m] * _u(b)
    VB, g = np.zeros(2), 0.0
    for m in range(k, n_eff):
        if m > k:
            g += theta[m]
        VB = VB + lengths[m] * _u(g)
    return VA, VB


def elbow_sine(arm, theta) -> float:
    """Sine of the recovered elbow of `arm` (an ArmSpec) at joints theta: the angle from the
    first virtual link (joint j to joint k) to the second (joint k to the tip, or to the wrist for a
    weld), j < k the two joints recovered by inverse kinematics. For a 2-link arm: sin(theta_2)."""
    n, dep = arm.n_links, arm.dependent_joints
    j, k = dep[0], dep[1]
    n_eff = n - 1 if arm.grasp.kind == "weld" else n
    VA, VB = _virtual_links(arm.link_lengths, theta, j, k, n_eff)
    rel = sum(theta[j + 1:k + 1])  # angle of link k's frame in link j's frame
    dA = VA
    dB = rot(rel) @ VB
    return float((dA[0] * dB[1] - dA[1] * dB[0]) / (np.linalg.norm(dA) * np.linalg.norm(dB)))


def chain_ik(base, lengths, kind, dependent, theta, target, elbow, psi=None) -> np.ndarray:
    """Joint angles (n,) of an arm whose dependent joints put its tip at `target` (and, for a weld,
    its last link at absolute angle `psi`), the other joints kept at their values in `theta`.

    dependent: 0-based joints recovered (2 for a point grasp, 3 for a weld with the last joint
    among them); the two IK joints j < k solve a two-link problem on the rigid groups between
    them. elbow: sign of the sine of the recovered elbow. Raises ValueError when out of reach.
    """
    th = np.asarray(theta, dtype=float).copy()
    n = len(lengths)
    tgt = np.asarray(target, dtype=float)
    n_eff = n
    if kind == "weld":
        tgt = tgt - lengths[n - 1] * _u(psi)
        n_eff = n - 1
    j, k = dependent[0], dependent[1]
    a_prev, O = 0.0, np.asarray(base, dtype=float).copy()
    for m in range(j):
        a_prev += th[m]
        O = O + lengths[m] * _u(a_prev)
    VA, VB = _virtual_links(lengths, th, j, k, n_eff)
    LA, LB = float(np.linalg.norm(VA)), float(np.linalg.norm(VB))
    alA, alB = math.atan2(VA[1], VA[0]), math.atan2(VB[1], VB[0])
    dx, dy = tgt[0] - O[0], tgt[1] - O[1]
    d2 = dx * dx + dy * dy
    c2 = (d2 - LA * LA - LB * LB) / (2 * LA * LB)
    if abs(c2) > 1.0:
        raise ValueError(f"distance {math.sqrt(d2):.4f} m outside the reach "
                         f"[{abs(LA - LB):.4f}, {LA + LB:.4f}] m")
    s2 = math.copysign(math.sqrt(max(0.0, 1 - c2 * c2)), elbow)
    A_abs = math.atan2(dy, dx) - math.atan2(LB * s2, LA + LB * c2)
    a_j = A_abs - alA
    th[j] = a_j - a_prev
    beta = sum(th[j + 1:k])  # link k-1's angle in link j's frame
    th[k] = math.atan2(s2, c2) - alB + alA - beta
    a_k = a_j + beta + th[k]
    if kind == "weld":
        a_last_eff = a_k + sum(th[k + 1:n_eff])
        th[n - 1] = psi - a_last_eff
    return th


def arm_fk(base, lengths, th1: float, th2: float) -> np.ndarray:
    """End-effector position (2,) of a 2-link arm; th1 absolute, th2 relative."""
    return chain_fk(base, lengths, (th1, th2))[0]


def grasp_map(points, links, phi: float, kinds=None):
    """Grasp matrix and virtual-linkage maps (docs/model.md, "Internal forces").

    points: (n, 2) grasp points in the object frame; links: 2n-3 pairs (i, j), 0-based; kinds:
    "point"/"weld" per grasp (default all point). The stacked grasp wrench w has 2 components per
    point grasp (fx, fy) and 3 per weld (fx, fy, m), arm by arm (nw in all). Internal forces: the
    2n-3 virtual-link tensions, then one internal moment per weld.
    Returns G (3, nw), E (nw, nw-3), E_bar (nw-3, nw), W = [G; E_bar] (nw, nw).
    """
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    kinds = ["point"] * n if kinds is None else list(kinds)
    r = pts @ rot(phi).T
    off, k = [], 0
    for kd in kinds:
        off.append(k)
        k += 3 if kd == "weld" else 2
    nw = k
    G = np.zeros((3, nw))
    for i in range(n):
        o = off[i]
        G[0, o] = G[1, o + 1] = 1.0
        G[2, o], G[2, o + 1] = -r[i, 1], r[i, 0]
        if kinds[i] == "weld":
            G[2, o + 2] = 1.0
    welds = [i for i in range(n) if kinds[i] == "weld"]
    E = np.zeros((nw, len(links) + len(welds)))
    for c, (i, j) in enumerate(links):
        e = r[j] - r[i]
        nrm = np.linalg.norm(e)
        e = e / nrm if nrm > 0 else e
        E[off[i]:off[i] + 2, c] = -e
        E[off[j]:off[j] + 2, c] = e
    if welds:
        Gf = G.copy()
        for i in welds:
            Gf[:, off[i] + 2] = 0.0
        bal = -Gf.T @ np.linalg.solve(Gf @ Gf.T, np.array([0.0, 0.0, 1.0]))
        for c, i in enumerate(welds):
            col = bal.copy()
            col[off[i] + 2] = 1.0
            E[:, len(links) + c] = col
    EtE = E.T @ E
    E_bar = np.linalg.solve(EtE, E.T) if np.linalg.matrix_rank(EtE) == E.shape[1] else np.zeros(E.T.shape)
    return G, E, E_bar, np.vstack([G, E_bar])


def assemble(spec, pose=None):
    """Object pose (3,) and joint angles (n_joints,) that satisfy every grasp constraint exactly.

    With `pose` None the pose comes from the file: phi from `initial.phi_deg`, position from
    `initial.position` or, if absent, the mean of the positions the arms' initial joints imply.
    Independent joints keep the file's values; the dependent ones are recovered in closed form
    with the elbow branches and angle ranges of the file's initial joints. Raises ValueError with
    a message naming the field when the arms do not close on the object or cannot reach it.
    """
    if pose is None:
        phi = spec.initial_phi
        R = rot(phi)
        centres, twists = [], []
        for a in spec.arms:
            tip, psi = chain_fk(a.base, a.link_lengths, a.initial_joints)
            centres.append(tip - R @ np.asarray(a.grasp.point))
            twists.append(psi - phi - a.grasp.angle if a.grasp.kind == "weld" else 0.0)
        centres = np.array(centres)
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
        for i, tw in enumerate(twists):
            tw = (tw + math.pi) % (2 * math.pi) - math.pi
            if abs(tw) > math.radians(1.0):
                raise ValueError(
                    f"field 'arms[{i}].grasp.angle_deg': arm {i + 1}'s last link is at "
                    f"{math.degrees(tw + spec.arms[i].grasp.angle + phi):.3f} deg in the initial joints, "
                    f"i.e. {math.degrees(tw):.3f} deg from phi + angle_deg (more than 1 deg): check "
                    f"angle_deg or the initial joints.")
        pose = (float(centre[0]), float(centre[1]), phi)
    arms = [arm_geometry(a) for a in spec.arms]
    return np.asarray(pose, dtype=float), ik_all(arms, pose)


def arm_geometry(a, values=None) -> dict:
    """What ik_all needs of one ArmSpec; `values` (a dict of its run-time parameters without
    the `armI.` prefix) overrides the file's numbers."""
    v = values or {}
    n = a.n_links
    if not a.can_be_rigid:
        # a weld on an arm with fewer joints than its 3 equations (it can only be flexible): the
        # tip is put on its grasp point, the angle is left to the rotational spring
        kind, dep, ind = "point", tuple(range(n - 2, n)), tuple(range(n - 2))
    else:
        kind, dep, ind = a.grasp.kind, a.dependent_joints, a.independent_joints
    return {"base": (v.get("base_x", a.base[0]), v.get("base_y", a.base[1])),
            "lengths": tuple(v.get(f"l{j + 1}", a.link_lengths[j]) for j in range(n)),
            "point": (v.get("grasp_x", a.grasp.point[0]), v.get("grasp_y", a.grasp.point[1])),
            "elbow": v.get("elbow", a.elbow_sign()), "ref": a.initial_joints, "kind": kind,
            "angle": v.get("angle", a.grasp.angle), "dependent": dep, "independent": ind}


def ik_all(arms, pose, joints=None):
    """Joint angles (n_joints,) putting every end-effector on its grasp point at object `pose`.

    arms: per arm a dict from `arm_geometry` (or the legacy 2-link tuple (base, lengths, grasp
    point, elbow sign, reference angles)); each recovered angle is shifted by 2 pi multiples to
    lie within pi of its reference. joints: per arm, values of its independent joints (default
    the reference values). Raises ValueError naming the arm.
    """
    x, y, phi = (float(v) for v in pose)
    R = rot(phi)
    out = []
    problems = []
    for i, g in enumerate(arms):
        if not isinstance(g, dict):
            base, lengths, gp, elbow, ref = g
            g = {"base": base, "lengths": tuple(lengths), "point": gp, "elbow": elbow, "ref": ref,
                 "kind": "point", "angle": 0.0, "dependent": (0, 1), "independent": ()}
        s = np.array([x, y]) + R @ np.asarray(g["point"])
        th = np.array(g["ref"], dtype=float)
        if joints is not None and joints[i] is not None:
            th[list(g["independent"])] = joints[i]
        try:
            th = chain_ik(g["base"], g["lengths"], g["kind"], g["dependent"], th, s, g["elbow"],
                          phi + g["angle"])
        except ValueError as e:
            problems.append(f"field 'arms[{i}].grasp.point': arm {i + 1} cannot reach its grasp point "
                            f"({s[0]:.4f}, {s[1]:.4f}) at object pose ({x:.4f}, {y:.4f}, "
                            f"{math.degrees(phi):.2f} deg): {e}")
            continue
        for j in g["dependent"]:
            th[j] = wrap_near(th[j], g["ref"][j])
        out.append(th)
    if problems:
        raise ValueError("; ".join(problems))
    return np.concatenate(out)
