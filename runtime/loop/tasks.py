"""Desired object trajectories: the scenario's ``[path]`` table turned into one flat task data
vector, and its evaluation in NumPy (the compiled loop evaluates the same vector in C:
``derive/codegen/templates/task_eval.c``).

Three kinds (``path.kind``), described with their formulas in docs/tasks.md:

``"s_curve"`` (default)
    The S path of ``coopdyn_derive.planar.task.path_expressions``: fields L, A, t0, T, start.
``"waypoints"``
    ``times`` and ``poses`` (x, y, phi) joined by quintic Hermite segments, at rest at every
    waypoint (``velocity = "rest"``) or passing through the interior ones (``"through"``).
``"table"``
    A CSV file with columns t, x, y, phi and optionally vx, vy, omega.

Data vector layout (float64):

- s_curve: ``[0.0, x0, y0, phi0, L, A, t0, T]`` (8 numbers);
- waypoints and table: ``[1.0, K, knot_0, ..., knot_{K-1}]`` (2 + 10 K numbers), each knot
  ``t, x, y, phi, vx, vy, omega, ax, ay, alpha`` (:data:`KNOT_WIDTH` = 10): time [s], pose
  [m, m, rad], rates [m/s, m/s, rad/s] and accelerations [m/s^2, m/s^2, rad/s^2].

Before the first knot time the pose is held at the first knot's pose, after the last at the last
knot's pose, with zero rates and accelerations. Every plan has zero rates and accelerations at its
first and last knot, so the hold joins the motion with continuous acceleration.
"""
from __future__ import annotations

import csv
import math
import numbers
from pathlib import Path

import numpy as np

from ..core.checks import num as _num, unknown as _unknown
from ..core.errors import StateError

KNOT_WIDTH = 10  # t, x, y, phi, vx, vy, omega, ax, ay, alpha
KINDS = ("s_curve", "waypoints", "table")
S_CURVE, KNOTS = 0.0, 1.0  # the tag in data[0]
S_CURVE_NAMES = ("kind", "L", "A", "t0", "T", "start")
WAYPOINT_NAMES = ("kind", "times", "poses", "velocity")
TABLE_NAMES = ("kind", "file")
VELOCITY_RULES = ("rest", "through")
TABLE_COLUMNS = ("t", "x", "y", "phi", "vx", "vy", "omega")
END_RATE_TOL = 1e-9  # |rate| at a table's first and last row below which it counts as rest


# ------------------------------------------------------------------------------------------ validation
def _is_num(v):
    return not isinstance(v, (bool, np.bool_)) and isinstance(v, (numbers.Real, np.floating, np.integer))


def _list(v, where, what):
    if isinstance(v, (str, bytes, dict)) or not hasattr(v, "__len__"):
        raise StateError(f"{where}: expected {what}, got {v!r}")
    return list(v)


# ------------------------------------------------------------------------------------------ planning
def plan_path(table: dict | None, start_pose, base_dir=None) -> np.ndarray:
    """The task data vector of a scenario's ``[path]`` table.

    Parameters
    ----------
    table : dict or None
        The ``[path]`` table. ``kind`` is ``"s_curve"`` (default; fields L [m], A [m], t0 [s],
        T [s], start), ``"waypoints"`` (fields times [s], poses [[m, m, rad], ...], velocity
        ``"rest"`` or ``"through"``) or ``"table"`` (field file: a CSV file). None or {}: the
        s_curve defaults (L = A = 0: hold the start pose).
    start_pose : array_like, shape (3,)
        The object's initial pose (x [m], y [m], phi [rad]); the s_curve starts there unless
        ``start`` is given. Unused by the other kinds.
    base_dir : str or Path, optional
        Directory a relative ``file`` of a table is resolved against (the scenario file's
        folder); default: the current directory.

    Returns
    -------
    ndarray, shape (8,) or (2 + 10 K,), float64
        s_curve: ``[0.0, x0, y0, phi0, L, A, t0, T]``; waypoints and table:
        ``[1.0, K, then K knots of t, x, y, phi, vx, vy, omega, ax, ay, alpha]`` (SI units).

    Raises
    ------
    StateError
        The table is not a dict, has unknown keys, an unknown kind, or a field is invalid (the
        message names the field, e.g. ``path.times[2]``, or the file, row and column of a CSV).
    """
    if table is None:
        table = {}
    if not isinstance(table, dict):
        raise StateError(f"path: expected a table (dict) of settings, got {table!r}")
    kind = table.get("kind", "s_curve")
    if not isinstance(kind, str) or kind not in KINDS:
        raise StateError(f"path.kind: expected one of {', '.join(repr(k) for k in KINDS)}, got {kind!r}")
    if kind == "s_curve":
        return _plan_s_curve(table, start_pose)
    if kind == "waypoints":
        return _plan_waypoints(table)
    return _plan_table(table, base_dir)


def _plan_s_curve(path, start_pose):
    """The checks and numbers of coopdyn.control.path_params, with the kind tag in front."""
    _unknown(path, S_CURVE_NAMES, "path")
    raw = path.get("start", start_pose)
    try:
        start = np.asarray(raw, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise StateError(f"path.start: expected numbers, got {raw!r}") from None
    L, A = _num(path, "L", "path", 0.0), _num(path, "A", "path", 0.0)
    if L < 0 or (L == 0 and A != 0):
        raise StateError(f"path.L: the S path needs L > 0 (it leaves and arrives heading along +x), got {L}; "
                         "use L = A = 0 to hold a fixed pose")
    if start.shape != (3,) or not np.all(np.isfinite(start)):
        raise StateError(f"path.start: expected the start pose (x, y, phi), 3 finite numbers, got {raw!r}")
    return np.array([S_CURVE, start[0], start[1], start[2], L, A,
                     _num(path, "t0", "path", 0.0, nonneg=True), _num(path, "T", "path", 1.0, positive=True)])


def _check_times(t, where, names):
    """names(k): the field/row name of sample k for messages."""
    for k in range(1, len(t)):
        if not t[k] > t[k - 1]:
            raise StateError(f"{names(k)}: expected times strictly increasing, "
                             f"got {float(t[k])!r} after {float(t[k - 1])!r}")


def _plan_waypoints(path):
    _unknown(path, WAYPOINT_NAMES, "path")
    for key in ("times", "poses"):
        if key not in path:
            raise StateError(f"path.{key}: missing (required for kind = 'waypoints')")
    times = _list(path["times"], "path.times", "a list of times [s]")
    poses = _list(path["poses"], "path.poses", "a list of poses [[x, y, phi], ...]")
    if len(times) < 2:
        raise StateError(f"path.times: expected at least 2 times, got {len(times)}")
    for k, v in enumerate(times):
        if not _is_num(v) or not math.isfinite(v):
            raise StateError(f"path.times[{k}]: expected a finite number [s], got {v!r}")
        if v < 0:
            raise StateError(f"path.times[{k}]: expected a time >= 0 [s], got {v!r}")
    t = np.array(times, dtype=float)
    _check_times(t, "path.times", lambda k: f"path.times[{k}]")
    if len(poses) != len(times):
        raise StateError(f"path.poses: expected one pose per time ({len(times)}), got {len(poses)}")
    p = np.empty((len(poses), 3))
    for k, q in enumerate(poses):
        ok = (not isinstance(q, (str, bytes, dict)) and hasattr(q, "__len__") and len(q) == 3
              and all(_is_num(c) and math.isfinite(c) for c in q))
        if not ok:
            raise StateError(f"path.poses[{k}]: expected a pose [x, y, phi] of 3 finite numbers (m, m, rad), got {q!r}")
        p[k] = [float(c) for c in q]
    rule = path.get("velocity", "rest")
    if not isinstance(rule, str) or rule not in VELOCITY_RULES:
        raise StateError(f"path.velocity: expected one of {', '.join(repr(r) for r in VELOCITY_RULES)}, got {rule!r}")
    v, a = np.zeros_like(p), np.zeros_like(p)
    if rule == "through" and len(t) > 2:
        # interior waypoint k: rate and acceleration of the parabola through waypoints k-1, k, k+1
        # (secant slopes s0, s1 over h0, h1; with equal spacing v is the Catmull-Rom slope)
        h0, h1 = (t[1:-1] - t[:-2])[:, None], (t[2:] - t[1:-1])[:, None]
        s0, s1 = (p[1:-1] - p[:-2]) / h0, (p[2:] - p[1:-1]) / h1
        v[1:-1] = (h1 * s0 + h0 * s1) / (h0 + h1)
        a[1:-1] = 2.0 * (s1 - s0) / (h0 + h1)
    return pack_knots(t, p, v, a)


def _read_csv(file: Path, shown: str):
    """Header names and the float rows of a CSV file; blank lines are skipped (rows count them)."""
    try:
        text = file.read_text()
    except FileNotFoundError:
        raise StateError(f"path.file: no such file {shown!r} (looked for {file})") from None
    except (OSError, UnicodeDecodeError) as e:
        raise StateError(f"path.file: cannot read {shown!r} ({file}): {e}") from None
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(text.splitlines())) if any(c.strip() for c in r)]
    if not rows:
        raise StateError(f"path.file: {shown}: empty file; expected a header row naming the columns "
                         f"t, x, y, phi (and optionally vx, vy, omega)")
    hrow, header = rows[0]
    names = [c.strip() for c in header]
    for j, nm in enumerate(names):
        if nm not in TABLE_COLUMNS:
            raise StateError(f"path.file: {shown} row {hrow} column {j + 1}: unknown column name {nm!r} "
                             f"(known: {', '.join(TABLE_COLUMNS)}; the first row must be the header)")
        if nm in names[:j]:
            raise StateError(f"path.file: {shown} row {hrow}: column {nm!r} appears twice")
    for nm in ("t", "x", "y", "phi"):
        if nm not in names:
            raise StateError(f"path.file: {shown} row {hrow}: expected a column {nm!r} in the header, got {names}")
    rates = [nm for nm in ("vx", "vy", "omega") if nm in names]
    if rates and len(rates) != 3:
        raise StateError(f"path.file: {shown} row {hrow}: expected all of the rate columns vx, vy, omega or none, "
                         f"got {rates}")
    data = []
    for i, r in rows[1:]:
        if len(r) != len(names):
            raise StateError(f"path.file: {shown} row {i}: expected {len(names)} cells ({', '.join(names)}), "
                             f"got {len(r)}")
        vals = []
        for nm, c in zip(names, r):
            try:
                x = float(c)
            except ValueError:
                raise StateError(f"path.file: {shown} row {i} column {nm}: expected a number, "
                                 f"got {c.strip()!r}") from None
            if not math.isfinite(x):
                raise StateError(f"path.file: {shown} row {i} column {nm}: expected a finite number, got {c.strip()!r}")
            vals.append(x)
        data.append((i, vals))
    if len(data) < 2:
        raise StateError(f"path.file: {shown}: expected at least 2 data rows below the header, got {len(data)}")
    return names, data


def _plan_table(path, base_dir):
    from scipy.interpolate import CubicSpline

    _unknown(path, TABLE_NAMES, "path")
    if "file" not in path:
        raise StateError("path.file: missing (required for kind = 'table': a CSV file with columns t, x, y, phi)")
    fname = path["file"]
    if not isinstance(fname, (str, Path)) or not str(fname):
        raise StateError(f"path.file: expected a file name (string), got {fname!r}")
    file = Path(fname)
    if not file.is_absolute() and base_dir is not None:
        file = Path(base_dir) / file
    names, data = _read_csv(file, str(fname))
    rownum = [i for i, _ in data]
    M = np.array([vals for _, vals in data])
    col = {nm: M[:, j] for j, nm in enumerate(names)}
    t = col["t"]
    if t[0] < 0:
        raise StateError(f"path.file: {fname} row {rownum[0]} column t: expected a time >= 0 [s], got {float(t[0])!r}")
    _check_times(t, "path.file", lambda k: f"path.file: {fname} row {rownum[k]} column t")
    p = np.column_stack([col["x"], col["y"], col["phi"]])
    if "vx" in col:
        v = np.column_stack([col["vx"], col["vy"], col["omega"]])
        for k in (0, len(t) - 1):
            for j, nm in enumerate(("vx", "vy", "omega")):
                if abs(v[k, j]) > END_RATE_TOL:
                    raise StateError(f"path.file: {fname} row {rownum[k]} column {nm}: expected 0 at the first "
                                     f"and last row (the pose is held at rest before and after the table), "
                                     f"got {float(v[k, j])!r}")
        v[[0, -1]] = 0.0
        # accelerations: the derivative of a clamped cubic spline of each rate column (0 at both ends)
        a = CubicSpline(t, v, axis=0, bc_type="clamped")(t, 1)
    else:
        # a clamped cubic spline of each pose column (zero end slopes): its rates and accelerations
        s = CubicSpline(t, p, axis=0, bc_type="clamped")
        v, a = s(t, 1), s(t, 2)
        v[[0, -1]] = 0.0  # exact zeros (the clamped condition holds to round-off)
    a[[0, -1]] = 0.0  # rest at both ends: the hold joins with continuous acceleration
    return pack_knots(t, p, v, a)


def pack_knots(t, pose, vel, acc) -> np.ndarray:
    """The data vector ``[1.0, K, knots...]`` of K knots.

    Parameters
    ----------
    t : array_like, shape (K,)
        Knot times [s], strictly increasing, K >= 2.
    pose, vel, acc : array_like, shape (K, 3)
        Pose (x, y, phi) [m, m, rad], its rates [m/s, m/s, rad/s] and accelerations
        [m/s^2, m/s^2, rad/s^2] at the knots.

    Returns
    -------
    ndarray, shape (2 + 10 K,), float64

    Raises
    ------
    StateError
        Fewer than 2 knots, mismatched shapes, non-finite numbers or times not strictly increasing.
    """
    t = np.asarray(t, dtype=float).reshape(-1)
    K = t.size
    arrs = [np.asarray(x, dtype=float) for x in (pose, vel, acc)]
    if K < 2 or any(x.shape != (K, 3) for x in arrs):
        raise StateError(f"pack_knots: expected K >= 2 times and (K, 3) poses, rates and accelerations, got "
                         f"{t.shape}, {[x.shape for x in arrs]}")
    knots = np.column_stack([t, *arrs])
    if not np.isfinite(knots).all() or not np.all(np.diff(t) > 0):
        raise StateError("pack_knots: expected finite numbers and strictly increasing times")
    return np.concatenate([[KNOTS, float(K)], knots.reshape(-1)])


# ------------------------------------------------------------------------------------------ evaluation
def _knots(data):
    """(K, 10) knot array of a knot data vector (checked)."""
    K = data[1]
    if not (K >= 2 and K == int(K)) or data.size != 2 + KNOT_WIDTH * int(K):
        raise StateError(f"task data: expected [1.0, K >= 2, then 10 K knot values], got K = {K!r} and "
                         f"{data.size} numbers")
    return data[2:].reshape(int(K), KNOT_WIDTH)


def _as_data(data):
    data = np.asarray(data, dtype=float).reshape(-1)
    if data.size < 1 or data[0] not in (S_CURVE, KNOTS):
        raise StateError(f"task data: expected a vector tagged 0.0 (s_curve) or 1.0 (knots), got "
                         f"{data[:1].tolist()}")
    if data[0] == S_CURVE and data.size != 8:
        raise StateError(f"task data: an s_curve vector has 8 numbers, got {data.size}")
    return data


def segment_coefficients(k0, k1):
    """Coefficients of the quintic Hermite segment between two knots (rows of 10).

    With tau = t - t_a (t_a the first knot's time, h = t_b - t_a) the segment is
    ``p0 + v0 tau + a0/2 tau^2 + b3 tau^3 + b4 tau^4 + b5 tau^5`` per coordinate.

    Parameters
    ----------
    k0, k1 : ndarray, shape (..., 10)
        The knots at both ends.

    Returns
    -------
    (h, b3, b4, b5) : ndarray, shapes (...,) and (..., 3) each
        Segment length [s] and the coefficients [unit/s^3, unit/s^4, unit/s^5].
    """
    h = k1[..., 0] - k0[..., 0]
    hh = h[..., None]
    p0, v0, a0 = k0[..., 1:4], k0[..., 4:7], k0[..., 7:10]
    p1, v1, a1 = k1[..., 1:4], k1[..., 4:7], k1[..., 7:10]
    d = p1 - p0
    h2 = hh * hh
    # the same operations in the same order as cd_knots_eval (task_eval.c)
    c3 = 10.0 * d - (6.0 * v0 + 4.0 * v1) * hh - (1.5 * a0 - 0.5 * a1) * h2
    c4 = -15.0 * d + (8.0 * v0 + 7.0 * v1) * hh + (1.5 * a0 - a1) * h2
    c5 = 6.0 * d - (3.0 * v0 + 3.0 * v1) * hh - (0.5 * a0 - 0.5 * a1) * h2
    h3 = h2 * hh
    return h, c3 / h3, c4 / (h3 * hh), c5 / (h3 * h2)


def _segment_eval(k0, k1, tau):
    """Pose, rate, acceleration (..., 3) of the segment k0 -> k1 at tau = t - t_a (...,)."""
    _, b3, b4, b5 = segment_coefficients(k0, k1)
    p0, v0, a0 = k0[..., 1:4], k0[..., 4:7], k0[..., 7:10]
    u = tau[..., None]
    pos = p0 + u * (v0 + u * (0.5 * a0 + u * (b3 + u * (b4 + u * b5))))
    vel = v0 + u * (a0 + u * (3.0 * b3 + u * (4.0 * b4 + u * (5.0 * b5))))
    acc = a0 + u * (6.0 * b3 + u * (12.0 * b4 + u * (20.0 * b5)))
    return pos, vel, acc


def _eval_knots(knots, ts):
    K = knots.shape[0]
    tk = knots[:, 0]
    # segment k holds t_k <= t < t_{k+1} (a time exactly at a knot starts the next segment)
    k = np.clip(np.searchsorted(tk, ts, side="right") - 1, 0, K - 2)
    pos, vel, acc = _segment_eval(knots[k], knots[k + 1], ts - tk[k])
    before, after = ts < tk[0], ts >= tk[-1]
    for mask, kn in ((before, knots[0]), (after, knots[-1])):
        pos[mask] = kn[1:4]
        vel[mask] = 0.0
        acc[mask] = 0.0
    return pos, vel, acc


def _eval_s_curve(pp, ts):
    x0, y0, phi0, L, A, t0, T = pp
    tau_raw = (ts - t0) / T
    tau = np.clip(tau_raw, 0.0, 1.0)
    moving = (tau_raw > 0.0) & (tau_raw < 1.0)
    s = tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)
    s_t = np.where(moving, 30 * tau ** 2 * (1 - tau) ** 2 / T, 0.0)
    s_tt = np.where(moving, 60 * tau * (1 - tau) * (1 - 2 * tau) / T ** 2, 0.0)
    w = 2 * math.pi * s
    sw, cw = np.sin(w), np.cos(w)
    x_s, x_ss = L, 0.0
    y_s, y_ss = A * (1 - cw), 2 * math.pi * A * sw
    if L != 0:
        g_sss = 4 * math.pi ** 2 * A * cw  # d y_ss / ds
        n = L * L + y_s * y_s
        phi = phi0 + np.arctan2(y_s, L)
        phi_s = L * y_ss / n
        phi_ss = L * g_sss / n - 2 * L * y_s * y_ss * y_ss / (n * n)
    else:
        phi, phi_s, phi_ss = np.full_like(s, phi0), np.zeros_like(s), np.zeros_like(s)
    pose = np.column_stack([x0 + L * s, y0 + A * (s - sw / (2 * math.pi)), phi])
    d1 = np.column_stack([np.full_like(s, x_s), y_s, phi_s])
    d2 = np.column_stack([np.full_like(s, x_ss), y_ss, phi_ss])
    vel = d1 * s_t[:, None]
    acc = d2 * (s_t * s_t)[:, None] + d1 * s_tt[:, None]
    return pose, vel, acc


def evaluate(data, ts):
    """Desired pose, rates and accelerations of a task data vector at the times `ts`.

    Parameters
    ----------
    data : array_like
        A vector of :func:`plan_path` (s_curve or knots).
    ts : float or array_like, shape (N,)
        Times [s].

    Returns
    -------
    pose : ndarray, shape (N, 3)
        x [m], y [m], phi [rad].
    vel : ndarray, shape (N, 3)
        Rates [m/s, m/s, rad/s].
    acc : ndarray, shape (N, 3)
        Accelerations [m/s^2, m/s^2, rad/s^2].

    Raises
    ------
    StateError
        `data` is not a task data vector (unknown tag, wrong length, K < 2).
    """
    data = _as_data(data)
    ts = np.atleast_1d(np.asarray(ts, dtype=float)).reshape(-1)
    if data[0] == S_CURVE:
        return _eval_s_curve(data[1:], ts)
    return _eval_knots(_knots(data), ts)


def duration_hint(data) -> float:
    """End time of the motion [s]: t0 + T of an s_curve, the last knot time otherwise.

    Parameters
    ----------
    data : array_like
        A vector of :func:`plan_path`.

    Returns
    -------
    float

    Raises
    ------
    StateError
        `data` is not a task data vector.
    """
    data = _as_data(data)
    if data[0] == S_CURVE:
        return float(data[6] + data[7])
    return float(_knots(data)[-1, 0])


def middle_time(data) -> float:
    """The middle of the motion [s]: an s_curve's inflection t0 + T/2, else halfway between the
    first and last knot (the window of the metric err_max_inflection)."""
    data = _as_data(data)
    if data[0] == S_CURVE:
        return float(data[6] + 0.5 * data[7])
    k = _knots(data)
    return float(0.5 * (k[0, 0] + k[-1, 0]))
