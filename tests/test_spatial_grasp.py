"""The spatial grasp map and internal forces (coopdyn_derive.spatial.grasp) against direct NumPy
constructions: net wrench by r x f sums, rotations by Pinocchio's quaternion, balancing forces by
NumPy's pseudo-inverse, ranks by NumPy's SVD."""
from __future__ import annotations

import itertools

import numpy as np
import pinocchio as pin
import pytest

from coopdyn_derive.spatial import grasp

ROWS = {"point": 3, "weld": 6}
COMBOS = [k for n in (2, 3, 4) for k in itertools.product(("point", "weld"), repeat=n)]
NON_DEGENERATE = [k for k in COMBOS if k != ("point", "point")]


def rotation(quat):
    q = pin.Quaternion(*[float(x) for x in quat])
    q.normalize()
    return q.toRotationMatrix()


def offsets(kinds):
    return np.cumsum([0] + [ROWS[k] for k in kinds])[:-1]


def layout(kinds, seed, spread=0.05):
    """Random grasp points (n, 3) and quaternion, with every grasp well apart from the lines and
    planes the basis needs (so that the layout is far from degenerate)."""
    rng = np.random.default_rng(seed)
    n = len(kinds)
    while True:
        P = rng.uniform(-0.4, 0.4, (n, 3))
        d = min(np.linalg.norm(P[i] - P[j]) for i in range(n) for j in range(i + 1, n))
        ok = d > 0.15
        if n >= 3:
            nrm = np.cross(P[1] - P[0], P[2] - P[0])
            ok &= np.linalg.norm(nrm) / max(np.linalg.norm(P[1] - P[0]), np.linalg.norm(P[2] - P[0])) > 0.1
            nrm /= np.linalg.norm(nrm)
            ok &= all(abs(nrm @ (P[j] - P[0])) > spread for j in range(3, n))
        if ok:
            return P, rng.normal(size=4)


def net_wrench(kinds, P, quat, w):
    """Net force and moment about the centre of mass of the stacked wrench w, summed directly."""
    R = rotation(quat)
    F, M = np.zeros(3), np.zeros(3)
    for o, kind, p in zip(offsets(kinds), kinds, P):
        f = w[o:o + 3]
        F += f
        M += np.cross(R @ p, f)
        if kind == "weld":
            M += w[o + 3:o + 6]
    return np.concatenate([F, M])


def force_map(kinds, P, quat):
    """(6, nw) map of the grasp forces only (moment columns zero), built directly."""
    R = rotation(quat)
    nw = sum(ROWS[k] for k in kinds)
    Gf = np.zeros((6, nw))
    for o, p in zip(offsets(kinds), P):
        r = R @ p
        Gf[:3, o:o + 3] = np.eye(3)
        Gf[3:, o:o + 3] = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    return Gf


def tension_wrench(kinds, P, quat, lines, t):
    """Stacked wrench of tensions t on lines (i, j): -t e at i, +t e at j, e from s_i to s_j."""
    R = rotation(quat)
    w = np.zeros(sum(ROWS[k] for k in kinds))
    off = offsets(kinds)
    for (i, j), tk in zip(lines, t):
        e = R @ (P[j] - P[i])
        e /= np.linalg.norm(e)
        w[off[i]:off[i] + 3] -= tk * e
        w[off[j]:off[j] + 3] += tk * e
    return w


def moment_wrench(kinds, P, quat, i, m):
    """A moment m at weld i balanced by the least-norm grasp forces (NumPy pseudo-inverse)."""
    w = np.zeros(sum(ROWS[k] for k in kinds))
    o = offsets(kinds)[i]
    w[o + 3:o + 6] = m
    Gf = force_map(kinds, P, quat)
    return w - np.linalg.pinv(Gf) @ np.concatenate([np.zeros(3), m])


@pytest.mark.parametrize("kinds", COMBOS, ids="-".join)
def test_grasp_map_is_the_sum_of_r_cross_f(kinds):
    P, quat = layout(kinds, 1)
    pos = np.array([0.3, -0.2, 0.9])
    G, E, E_bar, W, s = (np.array(x) for x in grasp.grasp_function(kinds)(pos, quat, P.reshape(-1)))
    rng = np.random.default_rng(2)
    for _ in range(3):
        w = rng.normal(size=G.shape[1])
        assert np.allclose(G @ w, net_wrench(kinds, P, quat, w), atol=1e-12)
    assert np.allclose(s, (pos[:, None] + rotation(quat) @ P.T), atol=1e-14)


@pytest.mark.parametrize("kinds", COMBOS, ids="-".join)
def test_self_equilibrated_basis_of_the_documented_size(kinds):
    n, k = len(kinds), kinds.count("weld")
    names = grasp.internal_names(kinds)
    expected = {(2, 0): 1, (2, 1): 1 + 2, (2, 2): 1 + 5}.get((n, k), 3 * n - 6 + 3 * k)
    assert len(names) == expected
    assert sum(nm.startswith("t_") for nm in names) == (1 if n == 2 else 3 * n - 6)
    for seed in range(5):
        P, quat = layout(kinds, 10 + seed)
        G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
        assert E.shape == (G.shape[1], expected)
        # the basis spans all that G does not see
        assert np.linalg.matrix_rank(G) + expected == G.shape[1]
        assert np.linalg.matrix_rank(E) == expected
        assert np.abs(G @ E).max() < 1e-12


@pytest.mark.parametrize("kinds", NON_DEGENERATE, ids="-".join)
def test_W_square_invertible_with_inverse_pinv_and_E(kinds):
    for seed in range(3):
        P, quat = layout(kinds, 20 + seed)
        assert grasp.degeneracy(P, kinds) == []
        G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
        nw = G.shape[1]
        assert W.shape == (nw, nw)
        assert np.linalg.cond(W) < 1e3
        assert np.allclose(E_bar @ E, np.eye(E.shape[1]), atol=1e-12)
        G_pinv = np.linalg.pinv(G)
        assert np.allclose(W @ np.hstack([G_pinv, E]), np.eye(nw), atol=1e-10)


def test_truss_lines():
    assert grasp.truss_lines(2) == ((0, 1),)
    assert grasp.truss_lines(3) == ((0, 1), (0, 2), (1, 2))
    assert grasp.truss_lines(4) == ((0, 1), (0, 2), (1, 2), (0, 3), (1, 3), (2, 3))
    assert grasp.truss_lines(5)[6:] == ((0, 4), (1, 4), (2, 4))
    assert len(grasp.truss_lines(7)) == 3 * 7 - 6


@pytest.mark.parametrize("kinds", [k for k in NON_DEGENERATE if len(k) >= 3], ids="-".join)
def test_known_tensions_and_moments_recovered(kinds):
    P, quat = layout(kinds, 30)
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    lines = grasp.truss_lines(len(kinds))
    welds = [i for i, kd in enumerate(kinds) if kd == "weld"]
    rng = np.random.default_rng(31)
    t = rng.normal(scale=20.0, size=len(lines))
    m = rng.normal(scale=3.0, size=(len(welds), 3))
    w = tension_wrench(kinds, P, quat, lines, t)
    for i, mi in zip(welds, m):
        w += moment_wrench(kinds, P, quat, i, mi)
    assert np.abs(net_wrench(kinds, P, quat, w)).max() < 1e-12   # the built wrench is internal
    assert np.allclose(E_bar @ w, np.concatenate([t, m.reshape(-1)]), atol=1e-10)
    # with a resultant added, t is still recovered through W's inverse [G^+, E]
    F = rng.normal(size=6)
    w2 = np.linalg.pinv(G) @ F + w
    assert np.allclose(W @ w2, np.concatenate([F, t, m.reshape(-1)]), atol=1e-10)


def across_axes(P, quat):
    """The documented bending axes of two grasps (least-aligned object axis), rotated to the world."""
    e = (P[1] - P[0]) / np.linalg.norm(P[1] - P[0])
    a = np.eye(3)[int(np.argmin(np.abs(e)))]
    u = np.cross(e, a)
    u /= np.linalg.norm(u)
    R = rotation(quat)
    return R @ e, R @ u, R @ np.cross(e, u)


@pytest.mark.parametrize("kinds", [("weld", "point"), ("point", "weld"), ("weld", "weld")], ids="-".join)
def test_two_grasps_known_tension_bending_and_twist(kinds):
    P, quat = layout(kinds, 40)
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    e, u, v = across_axes(P, quat)
    welds = [i for i, kd in enumerate(kinds) if kd == "weld"]
    rng = np.random.default_rng(41)
    t = 15.0
    bend = rng.normal(size=(len(welds), 2))
    w = tension_wrench(kinds, P, quat, [(0, 1)], [t])
    for i, (bu, bv) in zip(welds, bend):
        w += moment_wrench(kinds, P, quat, i, bu * u + bv * v)
    expected = [t] + list(bend.reshape(-1))
    if len(welds) == 2:
        twist = 2.5
        w[3:6] -= twist * e
        w[9:12] += twist * e
        expected.append(twist)
    assert np.abs(net_wrench(kinds, P, quat, w)).max() < 1e-12
    assert np.allclose(E_bar @ w, expected, atol=1e-10)


@pytest.mark.parametrize("kinds", [("point", "point"), ("weld", "weld"), ("point", "weld", "point"),
                                   ("weld", "point", "weld", "point")], ids="-".join)
@pytest.mark.parametrize("pair", [(0, 1), (1, 0)])
def test_tension_positive_pulling_apart(kinds, pair):
    i, j = pair
    P, quat = layout(kinds, 50)
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    R = rotation(quat)
    e = R @ (P[j] - P[i])
    e /= np.linalg.norm(e)
    F = 12.0
    w = np.zeros(G.shape[1])
    off = offsets(kinds)
    w[off[j]:off[j] + 3] = F * e    # grasp j pulled away from grasp i ...
    w[off[i]:off[i] + 3] = -F * e   # ... and grasp i away from grasp j
    got = E_bar @ w
    expected = np.zeros(len(got))
    expected[0] = F                 # line (0, 1) comes first, whichever way it is pulled
    assert np.allclose(got, expected, atol=1e-10)
    assert np.allclose(E_bar @ -w, -expected, atol=1e-10)    # pushed together: negative


@pytest.mark.parametrize("kinds", [("weld", "weld"), ("weld", "point", "weld"), ("weld", "weld", "weld"),
                                   ("point", "weld", "weld", "point")], ids="-".join)
def test_equal_and_opposite_weld_moments_are_moments_only(kinds):
    P, quat = layout(kinds, 60)
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    names = grasp.internal_names(kinds)
    welds = [i for i, kd in enumerate(kinds) if kd == "weld"]
    a, b = welds[:2]
    m = np.array([1.5, -2.0, 0.7])
    w = np.zeros(G.shape[1])
    off = offsets(kinds)
    w[off[a] + 3:off[a] + 6] = m
    w[off[b] + 3:off[b] + 6] = -m
    got = dict(zip(names, E_bar @ w))
    tensions = [got[nm] for nm in names if nm.startswith("t_")]
    assert np.abs(tensions).max() < 1e-12
    if len(kinds) == 2:
        e, u, v = across_axes(P, quat)
        assert np.isclose(got["m_twist"], -m @ e, atol=1e-12)    # -m at grasp 1: twist -m.e
        assert np.allclose([got["m_0_u"], got["m_0_v"], got["m_1_u"], got["m_1_v"]],
                           [m @ u, m @ v, -m @ u, -m @ v], atol=1e-12)
    else:
        for i, sign in ((a, 1.0), (b, -1.0)):
            assert np.allclose([got[f"m_{i}_{x}"] for x in "xyz"], sign * m, atol=1e-12)
        rest = [got[nm] for nm in names if nm.startswith("m_") and int(nm.split("_")[1]) not in (a, b)]
        assert np.abs(rest).max(initial=0.0) < 1e-12


def test_bending_axes_right_handed_and_across_the_line():
    import casadi as ca
    for d in ([0.3, 0.1, -0.2], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0], [-0.2, 0.5, 0.0]):
        u, v = (np.array(ca.DM(x)).reshape(-1) for x in grasp.bending_axes(ca.DM(d)))
        e = np.array(d) / np.linalg.norm(d)
        assert np.allclose(np.column_stack([e, u, v]).T @ np.column_stack([e, u, v]), np.eye(3), atol=1e-14)
        assert np.isclose(np.linalg.det(np.column_stack([e, u, v])), 1.0)
        _, u_ref, v_ref = across_axes(np.array([np.zeros(3), d]), [1, 0, 0, 0])
        assert np.allclose(u, u_ref) and np.allclose(v, v_ref)


def test_maps_follow_the_pose_only_through_the_rotation():
    kinds = ("weld", "point", "weld")
    P, quat = layout(kinds, 70)
    f = grasp.grasp_function(kinds)
    a = [np.array(x) for x in f([0, 0, 0], quat, P.reshape(-1))]
    b = [np.array(x) for x in f([1.0, -2.0, 0.5], 3.0 * quat, P.reshape(-1))]   # moved, quaternion scaled
    for x, y in zip(a[:4], b[:4]):
        assert np.allclose(x, y, atol=1e-13)


def test_row_major_outputs():
    kinds = ("point", "weld", "point")
    P, quat = layout(kinds, 80)
    args = ([0.1, 0.2, 0.3], quat, P.reshape(-1))
    mats = grasp.grasp_function(kinds)(*args)
    flat = grasp.grasp_function(kinds, row_major=True)(*args)
    for M, v in zip(mats, flat):
        assert np.array_equal(np.array(M).reshape(-1), np.array(v).reshape(-1))


def test_two_point_grasps_rank_five_and_what_is_returned():
    kinds = ("point", "point")
    P, quat = layout(kinds, 90)
    problems = grasp.degeneracy(P, kinds, names=["arms[0]", "arms[1]"])
    assert len(problems) == 1 and "arms[0] and arms[1]" in problems[0] and "rank 5" in problems[0]
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    assert np.linalg.matrix_rank(G) == 5
    assert E.shape == (6, 1) and W.shape == (7, 6) and np.linalg.matrix_rank(W) == 6
    # the moment about the line through the grasps is what no grasp wrench produces
    R = rotation(quat)
    e = R @ (P[1] - P[0])
    e /= np.linalg.norm(e)
    r0 = R @ P[0]
    unreachable = np.concatenate([np.cross(r0, e), e])   # e.M - (e x r0).F = 0 for every w
    assert np.abs(unreachable @ G).max() < 1e-12
    assert np.allclose(E_bar @ tension_wrench(kinds, P, quat, [(0, 1)], [7.0]), [7.0])


def raw(kinds, P, quat=(1.0, 0.0, 0.0, 0.0)):
    with np.errstate(all="ignore"):
        return [np.array(x) for x in grasp.grasp_function(kinds)([0, 0, 0], quat, P.reshape(-1))]


@pytest.mark.parametrize("kinds", [("point", "weld"), ("point", "point", "point"), ("weld", "weld", "weld", "point")],
                         ids="-".join)
def test_coincident_points_detected(kinds):
    P, quat = layout(kinds, 100)
    P[1] = P[0] + 1e-9
    problems = grasp.degeneracy(P, kinds)
    assert any("grasps[0] and grasps[1]: coincident" in p for p in problems)
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    assert np.isnan(E).all() and np.isnan(W).all() and np.isfinite(G).all()


@pytest.mark.parametrize("kinds", [("point", "point", "point"), ("weld", "point", "weld"),
                                   ("point", "point", "point", "weld")], ids="-".join)
def test_collinear_points_detected(kinds):
    P = np.array([[t, 2 * t - 0.1, 0.3 - t] for t in np.linspace(-0.3, 0.4, len(kinds))])
    problems = grasp.degeneracy(P, kinds)
    assert len(problems) == 1 and "on one line" in problems[0]
    G, E, *_ = raw(kinds, P)
    if "weld" not in kinds:
        assert np.linalg.matrix_rank(G) == 5       # and G has lost the moment about the line
    # the truss's lines on one line: the tensions are dependent
    nt = len(grasp.truss_lines(len(kinds)))
    assert np.linalg.matrix_rank(E[:, :nt]) < nt


@pytest.mark.parametrize("kinds", [("point",) * 4, ("weld", "point", "weld", "point"), ("point",) * 5],
                         ids="-".join)
def test_coplanar_fourth_grasp_detected(kinds):
    P, quat = layout(kinds, 110)
    normal = np.cross(P[1] - P[0], P[2] - P[0])
    normal /= np.linalg.norm(normal)
    P[3] -= normal * (normal @ (P[3] - P[0]))           # grasp 3 into the plane of 0, 1, 2
    problems = grasp.degeneracy(P, kinds)
    assert len(problems) == 1 and problems[0].startswith("grasps[3]: in the plane of grasps[0]")
    G, E, *_ = raw(kinds, P, quat)
    assert np.linalg.matrix_rank(G) == 6                # G is fine: the basis is not
    assert np.linalg.matrix_rank(E) < E.shape[1]
    G, E, E_bar, W = grasp.grasp_map(P, kinds, quat)
    assert np.isnan(W).all()


def test_flat_base_triangle_detected():
    kinds = ("point",) * 4
    P = np.array([[0.0, 0.0, 0.0], [0.2, 0.1, 0.0], [0.4, 0.2, 0.0], [0.1, 0.3, 0.2]])
    problems = grasp.degeneracy(P, kinds)
    assert len(problems) == 1 and "base triangle is flat" in problems[0]
    G, E, *_ = raw(kinds, P)
    assert np.linalg.matrix_rank(G) == 6 and np.linalg.matrix_rank(E) < E.shape[1]


def test_bad_input_named():
    with pytest.raises(ValueError, match=r"grasps\[1\]: kind 'glue'"):
        grasp.grasp_function(("point", "glue"))
    with pytest.raises(ValueError, match="found 1 grasps"):
        grasp.internal_names(("weld",))
    with pytest.raises(ValueError, match=r"shape \(3, 3\).*found shape \(2, 3\)"):
        grasp.grasp_map(np.zeros((2, 3)), ("point",) * 3)
    with pytest.raises(ValueError, match="nonzero quaternion"):
        grasp.grasp_map(np.eye(3), ("point",) * 3, quat=(0, 0, 0, 0))
    with pytest.raises(ValueError, match="expected 2 names, found 3"):
        grasp.degeneracy(np.eye(2, 3), ("point", "weld"), names=["a", "b", "c"])
