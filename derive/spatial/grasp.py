"""The spatial grasp map and the virtual-linkage internal forces, in CasADi SX (docs/spatial_internal_forces.md).

An object (centre of mass at p, orientation the unit quaternion (w, x, y, z), scalar first) is held
at n grasps, grasp i at the point P_i of the object frame (from the centre of mass, m), so at
r_i = R P_i = s_i - p in the world. Grasp kinds: ``"point"`` (3 wrench components: a force) and
``"weld"`` (6: the force, then the moment about the grasp point). The stacked grasp wrench w holds
what each arm applies on the object, arm by arm, world frame (nw components in all).

`grasp_function(kinds)` is a CasADi Function

    pos (3,), quat (4,), points (3 n,)  ->  G (6, nw), E (nw, ni), E_bar (ni, nw), W (6 + ni, nw), s (3, n)

- G: w to the net wrench (force; moment about the centre of mass), world frame;
- E: the internal-force basis after the virtual linkage of Williams and Khatib (1993): first the
  tensions of the virtual truss `truss_lines(n)` (positive pulling the grasp points apart), then
  the internal moments at the welds (`internal_names`); every column is self-equilibrated, G E = 0;
- E_bar = (E^T E)^-1 E^T, so that the internal forces of a wrench are t = E_bar w;
- W = [G; E_bar], square (nw x nw) and invertible with inverse [G^+, E], G^+ = G^T (G G^T)^-1,
  when the layout is not degenerate (`degeneracy`), as the planar family's grasp map;
- s: the grasp points in the world, s_i = p + R P_i (m). Only s depends on pos: the maps do not.

The Function does not check the layout; `degeneracy(points, kinds)` names what makes it degenerate
and `grasp_map` (NumPy) evaluates the Function and marks a degenerate layout by NaN.

Counts of ``grasp_function(kinds).n_instructions()`` (after ``ca.cse``; most of it the LDL solve
of E^T E for E_bar): two points 233, two welds 1456, three points 573, three welds 5225, four
points 1533, four welds 12786.
"""
from __future__ import annotations

from functools import lru_cache

import casadi as ca

import numpy as np

from ..codegen.kernel import finish
from . import so3
from .so3 import quaternion_matrix

WRENCH_ROWS = {"point": 3, "weld": 6}   # wrench components per grasp kind
AXES = ("x", "y", "z")


def _check_kinds(kinds) -> tuple:
    kinds = tuple(kinds)
    bad = [f"grasps[{i}]: kind {k!r}" for i, k in enumerate(kinds) if k not in WRENCH_ROWS]
    if len(kinds) < 2 or bad:
        found = f"{len(kinds)} grasps" if len(kinds) < 2 else ", ".join(bad)
        raise ValueError(f"grasp kinds: expected 2 or more of 'point' or 'weld', found {found}")
    return kinds


def offsets(kinds) -> tuple:
    """First row of each grasp's wrench in the stacked wrench w.

    Parameters
    ----------
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp, at least 2.

    Returns
    -------
    tuple of int, length n
        Grasp i's force is w[o_i:o_i + 3] (N), a weld's moment w[o_i + 3:o_i + 6] (N m).

    Raises
    ------
    ValueError
        Fewer than 2 grasps or an unknown kind.
    """
    out, k = [], 0
    for kind in _check_kinds(kinds):
        out.append(k)
        k += WRENCH_ROWS[kind]
    return tuple(out)


def truss_lines(n: int) -> tuple:
    """The virtual truss: the lines (i, j), i < j, whose tensions are the internal forces.

    n = 2: the one line; n = 3: the triangle (0, 1), (0, 2), (1, 2); each further grasp j is joined
    to the three first grasps: (0, j), (1, j), (2, j). That adds a point with three bars to a rigid
    truss, so the truss stays rigid and statically determinate (3 n - 6 lines, each tension unique)
    as long as grasp j is off the plane of grasps 0, 1, 2, and every line of grasp j >= 3 disappears
    with that grasp alone.

    Parameters
    ----------
    n : int
        Number of grasps, at least 2.

    Returns
    -------
    tuple of (int, int)
        1 line for n = 2, 3 n - 6 for n >= 3, 0-based grasp indices.

    Raises
    ------
    ValueError
        n < 2.
    """
    if n < 2:
        raise ValueError(f"truss_lines: expected 2 or more grasps, found {n}")
    if n == 2:
        return ((0, 1),)
    return ((0, 1), (0, 2), (1, 2)) + tuple((i, j) for j in range(3, n) for i in range(3))


def internal_names(kinds) -> tuple:
    """Names of the internal forces, in the order of E's columns (and E_bar's rows).

    ``t_i_j``: tension of line (i, j) (N, positive pulling apart). Three or more grasps:
    ``m_i_x``, ``m_i_y``, ``m_i_z``, weld i's internal moment about the world axes (N m). Two
    grasps: ``m_i_u``, ``m_i_v``, weld i's bending moments about the two axes across the line
    (`bending_axes`), then, with two welds, ``m_twist``: the moment +m e at grasp 1 and -m e at
    grasp 0, e the unit vector from grasp 0 to grasp 1.

    Parameters
    ----------
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp, at least 2.

    Returns
    -------
    tuple of str
        ni names: 1 + 2 k (+ 1 if k = 2) for two grasps, 3 n - 6 + 3 k for n >= 3, k welds.

    Raises
    ------
    ValueError
        Fewer than 2 grasps or an unknown kind.
    """
    kinds = _check_kinds(kinds)
    n = len(kinds)
    welds = [i for i, k in enumerate(kinds) if k == "weld"]
    names = [f"t_{i}_{j}" for i, j in truss_lines(n)]
    if n == 2:
        names += [f"m_{i}_{a}" for i in welds for a in ("u", "v")]
        if len(welds) == 2:
            names.append("m_twist")
    else:
        names += [f"m_{i}_{a}" for i in welds for a in AXES]
    return tuple(names)


def _unit(v):
    return v / ca.norm_2(v)


def bending_axes(d):
    """Two unit axes u, v across the line of two grasps, from d = P_1 - P_0 in the object frame.

    u = e x a / |e x a|, v = e x u, e = d / |d| and a the object-frame axis least aligned with e
    (the first of x, y, z on a tie), so (e, u, v) is right-handed, |e x a| >= sqrt(2/3) and, the
    grasp points being fixed in the object, the choice never switches as the object moves.

    Parameters
    ----------
    d : SX or array_like, shape (3,)
        Object frame, m; nonzero.

    Returns
    -------
    u, v : SX, shape (3, 1)
        Object frame, unit.
    """
    d = ca.SX(ca.vertcat(*[d[k] for k in range(3)]))
    e = _unit(d)
    ax, ay, az = ca.fabs(e[0]), ca.fabs(e[1]), ca.fabs(e[2])
    pick_x = ca.logic_and(ax <= ay, ax <= az)
    pick_y = ca.logic_and(ca.logic_not(pick_x), ay <= az)
    a = ca.vertcat(ca.if_else(pick_x, 1, 0), ca.if_else(pick_y, 1, 0),
                   ca.if_else(ca.logic_or(pick_x, pick_y), 0, 1))
    u = _unit(ca.cross(e, a))
    return u, ca.cross(e, u)


def _inv3(A):
    """Inverse of a 3 x 3 SX by its adjugate."""
    c = [[A[(i + 1) % 3, (j + 1) % 3] * A[(i + 2) % 3, (j + 2) % 3]
          - A[(i + 1) % 3, (j + 2) % 3] * A[(i + 2) % 3, (j + 1) % 3] for j in range(3)] for i in range(3)]
    det = A[0, 0] * c[0][0] + A[0, 1] * c[0][1] + A[0, 2] * c[0][2]
    return ca.vertcat(*[ca.horzcat(*[c[j][i] for j in range(3)]) for i in range(3)]) / det


def _ldl_solve(K, B):
    """X with K X = B, K symmetric positive definite (SX), by an LDL^T factorisation."""
    n = K.shape[0]
    L = [[None] * n for _ in range(n)]
    D = [None] * n
    for j in range(n):
        D[j] = K[j, j] - sum((L[j][k] * L[j][k] * D[k] for k in range(j)), ca.SX(0))
        for i in range(j + 1, n):
            L[i][j] = (K[i, j] - sum((L[i][k] * L[j][k] * D[k] for k in range(j)), ca.SX(0))) / D[j]
    cols = []
    for c in range(B.shape[1]):
        y = [None] * n
        for i in range(n):
            y[i] = B[i, c] - sum((L[i][k] * y[k] for k in range(i)), ca.SX(0))
        x = [None] * n
        for i in reversed(range(n)):
            x[i] = y[i] / D[i] - sum((L[k][i] * x[k] for k in range(i + 1, n)), ca.SX(0))
        cols.append(ca.vertcat(*x))
    return ca.horzcat(*cols)


def grasp_expressions(kinds, pos, quat, points):
    """G, E, E_bar, W and the world grasp points as SX expressions (see the module docstring).

    Parameters
    ----------
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp, at least 2.
    pos : SX, shape (3,)
        Object centre of mass in the world, m.
    quat : SX, shape (4,)
        Object orientation, scalar-first quaternion (normalised inside).
    points : SX, shape (3 n,)
        Grasp points in the object frame from the centre of mass, grasp by grasp, m.

    Returns
    -------
    G : SX, shape (6, nw)
        Stacked grasp wrench (N, N m) to the net (force; moment about the centre of mass).
    E : SX, shape (nw, ni)
        Internal-force basis, columns in the order of `internal_names`.
    E_bar : SX, shape (ni, nw)
        (E^T E)^-1 E^T: internal forces t = E_bar w (N, N m).
    W : SX, shape (6 + ni, nw)
        [G; E_bar]; square for every layout but two point grasps (7 x 6).
    s : SX, shape (3, n)
        Grasp points in the world, m.

    Raises
    ------
    ValueError
        Fewer than 2 grasps, an unknown kind, or ``points`` not of 3 n entries.
    """
    kinds = _check_kinds(kinds)
    n = len(kinds)
    if points.numel() != 3 * n:
        raise ValueError(f"grasp points: expected 3 x {n} = {3 * n} entries for {n} grasps, found {points.numel()}")
    off = offsets(kinds)
    nw = sum(WRENCH_ROWS[k] for k in kinds)
    welds = [i for i, k in enumerate(kinds) if k == "weld"]
    R = quaternion_matrix(quat)
    P = [ca.vertcat(*[points[3 * i + k] for k in range(3)]) for i in range(n)]
    r = [R @ P[i] for i in range(n)]

    G = ca.SX.zeros(6, nw)
    for i in range(n):
        o = off[i]
        G[0:3, o:o + 3] = ca.SX.eye(3)
        G[3:6, o:o + 3] = so3.skew(r[i])
        if kinds[i] == "weld":
            G[3:6, o + 3:o + 6] = ca.SX.eye(3)

    cols = []
    for i, j in truss_lines(n):
        e = R @ _unit(P[j] - P[i])
        col = ca.SX.zeros(nw, 1)
        col[off[i]:off[i] + 3] = -e
        col[off[j]:off[j] + 3] = e
        cols.append(col)

    # A unit moment a at a weld, balanced by the grasp forces of least norm, which are
    # f_j = mu x rho_j, rho_j = r_j - centroid, J mu = -a, J = sum(|rho|^2 I - rho rho^T)
    # (the planar family's -G_f^+ e_3). For two grasps J is singular along the line, the
    # moment is then across it and mu = -a / sum|rho|^2.
    c = sum(r, ca.SX.zeros(3, 1)) / n
    rho = [ri - c for ri in r]
    if n == 2:
        u_o, v_o = bending_axes(P[1] - P[0])
        across = [R @ u_o, R @ v_o]
        inv_J = ca.SX.eye(3) / (ca.dot(rho[0], rho[0]) + ca.dot(rho[1], rho[1]))
        axes = across
    else:
        J = sum((ca.dot(q, q) * ca.SX.eye(3) - q @ q.T for q in rho), ca.SX.zeros(3, 3))
        inv_J = _inv3(J)
        axes = [ca.SX.eye(3)[:, k] for k in range(3)]
    for i in welds:
        for a in axes:
            mu = -inv_J @ a
            col = ca.SX.zeros(nw, 1)
            for j in range(n):
                col[off[j]:off[j] + 3] = ca.cross(mu, rho[j])
            col[off[i] + 3:off[i] + 6] = col[off[i] + 3:off[i] + 6] + a
            cols.append(col)
    if n == 2 and len(welds) == 2:
        e = R @ _unit(P[1] - P[0])
        col = ca.SX.zeros(nw, 1)
        col[off[0] + 3:off[0] + 6] = -e
        col[off[1] + 3:off[1] + 6] = e
        cols.append(col)
    E = ca.horzcat(*cols)
    E_bar = _ldl_solve(E.T @ E, E.T)
    W = ca.vertcat(G, E_bar)
    s = ca.horzcat(*[pos + ri for ri in r])
    return G, E, E_bar, W, s


def grasp_function(kinds, name: str = "grasp_map", row_major: bool = False) -> ca.Function:
    """The CasADi Function of `grasp_expressions` (common subexpressions shared).

    Parameters
    ----------
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp, at least 2.
    name : str
        Function (and C symbol) name.
    row_major : bool
        False: matrix outputs G (6, nw), E (nw, ni), E_bar (ni, nw), W (6 + ni, nw), s (3, n).
        True: each flattened row by row into a column, the layout of the generated kernels.

    Returns
    -------
    casadi.Function
        Inputs ``pos`` (3,), ``quat`` (4,), ``points`` (3 n,); outputs ``G``, ``E``, ``E_bar``,
        ``W``, ``s``.

    Raises
    ------
    ValueError
        Fewer than 2 grasps or an unknown kind.
    """
    kinds = _check_kinds(kinds)
    pos, quat, points = ca.SX.sym("pos", 3), ca.SX.sym("quat", 4), ca.SX.sym("points", 3 * len(kinds))
    outs = list(grasp_expressions(kinds, pos, quat, points))
    if row_major:
        outs = [ca.vec(o.T) for o in outs]
    return finish(name, [pos, quat, points], outs, ["pos", "quat", "points"], ["G", "E", "E_bar", "W", "s"])


@lru_cache(maxsize=32)
def _cached(kinds):
    return grasp_function(kinds)


def _as_points(points, n, where):
    P = np.asarray(points, dtype=float)
    if P.shape != (n, 3) or not np.all(np.isfinite(P)):
        raise ValueError(f"{where}: expected {n} finite grasp points of 3 coordinates (shape ({n}, 3)), "
                         f"found shape {P.shape}" + ("" if P.shape != (n, 3) else " with non-finite entries"))
    return P


def two_point_note(kinds) -> bool:
    """True for two point grasps: G has rank 5 there (no moment about their line)."""
    return tuple(kinds) == ("point", "point")


def degeneracy(points, kinds, tol: float = 1e-6, names=None) -> list:
    """What makes a grasp layout degenerate, one message per problem (empty: not degenerate).

    Checked, a length of at most ``tol`` counting as zero: coincident grasp points; two point grasps (G has rank 5: no moment about their line);
    three or more grasps on one line (no rank-6 force map, the tensions dependent); grasps 0, 1, 2
    on one line (the truss's base triangle); for four or more grasps, a grasp j >= 3 in the plane
    of grasps 0, 1, 2 (its three lines cannot hold it across that plane: the truss is not rigid).
    The layout is that of the object frame; the pose does not change it.

    Parameters
    ----------
    points : array_like, shape (n, 3)
        Grasp points in the object frame, m.
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp.
    tol : float
        Length tolerance (> 0), m: distances between grasps, a layout's spread across a line and
        distances off a plane of at most ``tol`` count as zero.
    names : sequence of str, optional
        A label per grasp for the messages (default ``grasps[i]``).

    Returns
    -------
    list of str
        Each names the grasps, what is degenerate, the distance found and the consequence.

    Raises
    ------
    ValueError
        Unknown kinds, fewer than 2 grasps, points of the wrong shape, names of the wrong length,
        or tol <= 0.
    """
    return [msg for _, msg in _find_problems(points, kinds, tol, names)]


def _find_problems(points, kinds, tol, names) -> list:
    """(code, message) per problem of `degeneracy`, code "two_points" for the rank-5 note only."""
    kinds = _check_kinds(kinds)
    n = len(kinds)
    P = _as_points(points, n, "degeneracy")
    names = [f"grasps[{i}]" for i in range(n)] if names is None else list(names)
    if len(names) != n:
        raise ValueError(f"degeneracy: expected {n} names, found {len(names)}")
    if not tol > 0:
        raise ValueError(f"degeneracy: expected tol > 0, found {tol}")
    dist = np.linalg.norm(P[:, None, :] - P[None, :, :], axis=-1)
    eps = tol
    out = []
    for i in range(n):
        for j in range(i + 1, n):
            if dist[i, j] <= eps:
                out.append(("layout", f"{names[i]} and {names[j]}: coincident grasp points ({dist[i, j]:.3g} m "
                                       f"apart): their line has no direction; E, E_bar and W are undefined"))
    if out:
        return out
    if two_point_note(kinds):
        out.append(("two_points", f"{names[0]} and {names[1]}: two point grasps cannot resist a moment about "
                                 f"the line through them: G has rank 5, E is the one tension and "
                                 f"W = [G; E_bar] is 7 x 6"))
        return out
    if n >= 3:
        rho = P - P.mean(axis=0)
        spread = np.linalg.svd(rho, compute_uv=False)[1]
        if spread <= eps:
            out.append(("layout", f"{', '.join(names)}: grasp points on one line (spread across it "
                                   f"{spread:.3g} m): the line's tensions are dependent and no forces "
                                   f"balance a moment about it; E, E_bar and W are undefined"))
            return out
        normal = np.cross(P[1] - P[0], P[2] - P[0])
        height = float(np.linalg.norm(normal)) / max(dist[0, 1], dist[0, 2], dist[1, 2])
        if height <= eps:
            out.append(("layout", f"{names[0]}, {names[1]}, {names[2]}: the truss's base triangle is flat "
                                   f"(height {height:.3g} m): its tensions are dependent; E_bar and W "
                                   f"are undefined"))
            return out
        normal = normal / np.linalg.norm(normal)
        for j in range(3, n):
            off = abs(float(normal @ (P[j] - P[0])))
            if off <= eps:
                out.append(("layout", f"{names[j]}: in the plane of {names[0]}, {names[1]}, {names[2]} ({off:.3g} "
                                       f"m off it): its three truss lines cannot hold it across that "
                                       f"plane, the tensions are dependent; E_bar and W are undefined"))
    return out


def grasp_map(points, kinds, quat=(1.0, 0.0, 0.0, 0.0), pos=(0.0, 0.0, 0.0)):
    """G, E, E_bar and W evaluated in NumPy (through `grasp_function`).

    Parameters
    ----------
    points : array_like, shape (n, 3)
        Grasp points in the object frame from the centre of mass, m.
    kinds : sequence of str
        ``"point"`` or ``"weld"`` per grasp.
    quat : array_like, shape (4,)
        Object orientation, scalar-first quaternion (nonzero).
    pos : array_like, shape (3,)
        Object centre of mass, m (the maps do not depend on it).

    Returns
    -------
    G : ndarray, shape (6, nw)
    E : ndarray, shape (nw, ni)
    E_bar : ndarray, shape (ni, nw)
    W : ndarray, shape (6 + ni, nw)
        As `grasp_expressions`. Two point grasps: G has rank 5, E the tension (6, 1), W (7, 6). A
        layout `degeneracy` reports otherwise: G as computed (always valid), E, E_bar and W full
        of NaN.

    Raises
    ------
    ValueError
        Unknown kinds, points of the wrong shape or a zero quaternion.
    """
    kinds = _check_kinds(kinds)
    P = _as_points(points, len(kinds), "grasp_map")
    q = np.asarray(quat, dtype=float).reshape(-1)
    if q.shape != (4,) or not np.linalg.norm(q) > 0:
        raise ValueError(f"grasp_map: expected a nonzero quaternion (w, x, y, z), found {quat!r}")
    G, E, E_bar, W, _ = (np.array(x) for x in _cached(kinds)(np.asarray(pos, dtype=float), q, P.reshape(-1)))
    if any(code == "layout" for code, _ in _find_problems(P, kinds, 1e-6, None)):
        E, E_bar, W = (np.full(x.shape, np.nan) for x in (E, E_bar, W))
    return G, E, E_bar, W
