"""The contact environment of a run: walls, object contact points and their pairs (docs/contacts.md).

A scenario gives its walls as ``[[obstacles]]`` (one table per wall) and the object's contact
points as ``contact_points = [[cx, cy], ...]`` (object frame, m), or the legacy single
``[obstacle]`` table with its own ``contact_point``. Every (wall, contact point) pair is a penalty
contact with regularised Coulomb friction; `plan_contacts` turns the tables into the pairs'
parameter rows (PAIR_PARAMS order, the layout of the generated ``<system>_contacts<n>`` kernel and
of ``coopdyn_derive.planar.contact``), `pair_names` labels them, and `contacts_numpy` is an independent
numpy implementation of the model (a cross-check of the CasADi one; not used by the compiled loop).
A wall with friction and no ``v_eps`` gets, in a run, the smallest regularisation its RK4 step
resolves (`run_v_eps`: `stable_v_eps` of the arms' `push_bound` and the contact's `point_mass`).

Rules:

- ``[obstacle]`` alone: one pair, its contact_point, no friction (mu = 0), exactly as before.
- ``[[obstacles]]``: every enabled wall with every contact point, wall-major (all points of the
  first wall, then all of the second, ...). The points are the top-level ``contact_points`` or, if
  that is absent, each wall's own ``contact_point = [cx, cy]`` or ``contact_points = [[...], ...]``
  (not both; and no wall may give its own when the top-level list is given).
- ``[obstacle]`` (enabled) together with ``[[obstacles]]`` or with ``contact_points``: refused.
  An empty or disabled ``[obstacle]`` counts as absent.
- Disabled walls (``enabled = false``) are validated, then dropped; labels keep counting them.
- No wall at all: one inactive pair (`NO_CONTACT`: K = 0, the wall 1e9 m behind the object).
"""
from __future__ import annotations


import numpy as np

from ..core.checks import floats as _floats, num as _num, unknown as _unknown
from ..core.errors import StateError

# The legacy single wall (an `obstacle` table): its field names and its kernels' 8 values.
WALL_NAMES = ("normal", "point", "contact_point", "stiffness", "damping")

PAIR_PARAMS = ("nx", "ny", "wx", "wy", "cx", "cy", "K", "D", "mu", "v_eps")
N_PAIR = len(PAIR_PARAMS)
V_EPS_DEFAULT = 1e-3   # m/s: below about this sliding speed friction acts like a viscous damper
# dt * (friction slope mu N / v_eps) / (mass) that a run's default v_eps keeps: explicit RK4 is
# stable on the negative real axis up to 2.785; the rest is room for the inertia and the push
# changing along the run (docs/contacts.md)
KAPPA = 2.0
NO_CONTACT = np.array([1.0, 0.0, -1e9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, V_EPS_DEFAULT])  # far behind: never touched
LEGACY_NAMES = ("normal", "point", "contact_point", "stiffness", "damping", "enabled")
OBSTACLE_NAMES = ("normal", "point", "stiffness", "damping", "mu", "v_eps", "enabled", "contact_point",
                  "contact_points")


# --- validation helpers (the style of coopdyn.control: every message names the field) -----------

def _vec2(v, where, what="2 finite coordinates [m]"):
    bad = v is None or isinstance(v, (str, bytes, dict, bool))
    if not bad:
        try:
            a = np.asarray(v, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            bad = True
        else:
            bad = a.shape != (2,) or not np.all(np.isfinite(a))
    if bad:
        raise StateError(f"{where}: expected {what}, got {v!r}")
    return a


def _normal(v, where):
    n = _vec2(v, where, "a non-zero 2-vector")
    if np.linalg.norm(n) == 0:
        raise StateError(f"{where}: expected a non-zero 2-vector, got {v!r}")
    return n / np.linalg.norm(n)


def _table(v, where):
    if not isinstance(v, dict):
        raise StateError(f"{where}: expected a table (dict) of settings, got {v!r}")
    return v


def _enabled(d, where):
    en = d.get("enabled", True)
    if not isinstance(en, (bool, np.bool_)):
        raise StateError(f"{where}.enabled: expected True or False, got {en!r}")
    return bool(en)


def _points(v, where):
    """A non-empty list of [cx, cy] (object frame, m) -> (k, 2)."""
    if v is None or isinstance(v, (str, bytes, dict)) or not hasattr(v, "__len__") or len(v) == 0:
        raise StateError(f"{where}: expected a non-empty list of object-frame points [[cx, cy], ...] [m], got {v!r}")
    return np.array([_vec2(p, f"{where}[{j}]") for j, p in enumerate(v)])


def _legacy_active(obstacle):
    """The legacy [obstacle] table if it describes a wall, None if absent, empty or disabled."""
    if obstacle is None:
        return None
    d = _table(obstacle, "obstacle")
    if not d or not _enabled(d, "obstacle"):
        return None
    return d


def _legacy_row(d):
    """(nx, ny, wx, wy, cx, cy, K, D, 0, V_EPS_DEFAULT): coopdyn.control.wall_params' numbers, then no friction."""
    _unknown(d, LEGACY_NAMES, "obstacle")
    n = _normal(d.get("normal", (1.0, 0.0)), "obstacle.normal")
    pt = _vec2(d.get("point"), "obstacle.point")
    cp = _vec2(d.get("contact_point"), "obstacle.contact_point")
    return np.array([n[0], n[1], pt[0], pt[1], cp[0], cp[1], _num(d, "stiffness", "obstacle", positive=True),
                     _num(d, "damping", "obstacle", nonneg=True), 0.0, V_EPS_DEFAULT])


def _plan(obstacles, obstacle, contact_points, default_v_eps=None):
    legacy = _legacy_active(obstacle)
    top = None if contact_points is None else _points(contact_points, "contact_points")
    if legacy is not None:
        if obstacles is not None:
            raise StateError("obstacle: the legacy [obstacle] table and [[obstacles]] cannot be used together; "
                             "move the wall into [[obstacles]] (or disable [obstacle] with enabled = false)")
        if top is not None:
            raise StateError("contact_points: the legacy [obstacle] table has its own contact_point; "
                             "use [[obstacles]] with contact_points instead")
        return _legacy_row(legacy)[None, :], ["wall1/point1"]
    if obstacles is None:
        return NO_CONTACT[None, :].copy(), ["none"]
    if isinstance(obstacles, dict):
        raise StateError("obstacles: expected a list of tables, one per wall (write [[obstacles]] in TOML, "
                         f"not [obstacles]), got a single table {obstacles!r}")
    if isinstance(obstacles, (str, bytes)) or not hasattr(obstacles, "__iter__"):
        raise StateError(f"obstacles: expected a list of tables, one per wall ([[obstacles]]), got {obstacles!r}")
    rows, names = [], []
    for i, wall in enumerate(obstacles):
        where = f"obstacles[{i}]"
        d = _table(wall, where)
        _unknown(d, OBSTACLE_NAMES, where)
        on = _enabled(d, where)
        n = _normal(d.get("normal"), f"{where}.normal")
        w = _vec2(d.get("point"), f"{where}.point")
        K = _num(d, "stiffness", where, positive=True)
        D = _num(d, "damping", where, nonneg=True)
        mu = _num(d, "mu", where, 0.0, nonneg=True)
        v_eps = _num(d, "v_eps", where, V_EPS_DEFAULT, positive=True)
        own = [k for k in ("contact_point", "contact_points") if k in d]
        if top is not None and own:
            raise StateError(f"{where}.{own[0]}: the top-level contact_points already give every wall's contact "
                             "points; drop one of the two")
        if len(own) == 2:
            raise StateError(f"{where}: give contact_point or contact_points, not both")
        if top is not None:
            pts = top
        elif own == ["contact_point"]:
            pts = _vec2(d["contact_point"], f"{where}.contact_point")[None, :]
        elif own == ["contact_points"]:
            pts = _points(d["contact_points"], f"{where}.contact_points")
        else:
            raise StateError(f"{where}: no contact point; give the top-level contact_points = [[cx, cy], ...] "
                             "(object frame, m) or this wall's contact_point = [cx, cy]")
        if not on:
            continue
        if "v_eps" not in d and mu > 0 and default_v_eps is not None:
            v_eps = float(default_v_eps(mu, n, pts))
        for j, c in enumerate(pts):
            rows.append([n[0], n[1], w[0], w[1], c[0], c[1], K, D, mu, v_eps])
            names.append(f"wall{i + 1}/point{j + 1}")
    if not rows:
        return NO_CONTACT[None, :].copy(), ["none"]
    return np.array(rows, dtype=float), names


# --- public API --------------------------------------------------------------------------------

def plan_contacts(obstacles=None, obstacle=None, contact_points=None, *, default_v_eps=None) -> np.ndarray:
    """The contact pairs of a scenario, validated: one row of PAIR_PARAMS per (wall, point) pair.

    Parameters
    ----------
    obstacles : list of dict or None
        The ``[[obstacles]]`` tables, one per wall. Keys: ``normal`` (2, required; normalised; points
        into free space), ``point`` (2, m, required; on the wall), ``stiffness`` (N/m, > 0, required),
        ``damping`` (N s/m, >= 0, required), ``mu`` (Coulomb coefficient, >= 0, default 0), ``v_eps``
        (m/s, > 0: the friction regularisation; default below), ``enabled`` (default true) and, only
        when `contact_points` is None, the wall's own ``contact_point`` (2, m) or ``contact_points``.
    obstacle : dict or None
        The legacy ``[obstacle]`` table (normal, point, contact_point, stiffness, damping, enabled):
        one frictionless pair. Empty or disabled: absent. Refused together with `obstacles` or
        `contact_points`.
    contact_points : list of [cx, cy] or None
        The object's contact points in the object frame [m] (e.g. the corners of its outline),
        shared by every wall.
    default_v_eps : callable, optional
        ``default_v_eps(mu, normal, points) -> v_eps`` [m/s]: the regularisation of a wall with
        friction (mu > 0) that gives no ``v_eps``; `normal` (2,) is its unit normal, `points`
        (k, 2) its contact points [m, object frame]. A run passes `run_v_eps` (the step, object and
        arms of the run fix it). Without it, and for walls without friction, `V_EPS_DEFAULT`.

    Returns
    -------
    numpy.ndarray, (n_pairs, 10)
        Rows (nx, ny, wx, wy, cx, cy, K, D, mu, v_eps), wall-major in the order of `obstacles` and of
        the points; disabled walls left out. No wall: the one inactive row `NO_CONTACT`.

    Raises
    ------
    coopdyn.StateError
        A field is missing, unknown or invalid; the message names it (e.g. ``obstacles[2].normal``).

    Examples
    --------
    >>> walls = [{"normal": [-1, 0], "point": [1.2, 0], "stiffness": 1e5, "damping": 5e3, "mu": 0.3},
    ...          {"normal": [0, 1], "point": [0, -0.5], "stiffness": 1e5, "damping": 5e3}]
    >>> plan_contacts(walls, None, [[0.35, 0.1], [0.35, -0.1]]).shape
    (4, 10)
    >>> pair_names(walls, None, [[0.35, 0.1], [0.35, -0.1]])
    ['wall1/point1', 'wall1/point2', 'wall2/point1', 'wall2/point2']
    """
    return _plan(obstacles, obstacle, contact_points, default_v_eps)[0]


def stable_v_eps(mu: float, normal_force: float, mass: float, dt: float) -> float:
    """The smallest regularisation velocity an explicit step resolves: mu N dt / (KAPPA m).

    Below v_eps the friction is a viscous damper of slope mu lam / v_eps [N s/m]; an RK4 step dt
    on a mass m resolves it while dt (mu lam / v_eps) / m stays below about 2.8, and chatters (the
    sliding velocity jumps from step to step) beyond. This keeps dt (mu N / v_eps) / m = KAPPA.

    Parameters
    ----------
    mu : float
        Coulomb coefficient [-].
    normal_force : float
        The largest normal force N the contact is expected to carry [N].
    mass : float
        The inertia the contact point has along the wall [kg].
    dt : float
        The integration step [s].

    Returns
    -------
    float
        v_eps [m/s], never below `V_EPS_DEFAULT`.
    """
    return max(V_EPS_DEFAULT, mu * normal_force * dt / (KAPPA * mass))


def push_bound(system, q, normal, wrench=(0.0, 0.0, 0.0)) -> float:
    """The largest force that can press the object along -`normal` (into a wall) at `q`.

    Each arm pushes at most min_k tau_max,k / |J_k . n| along n within its torque limits (J_k the
    column of joint k of its end-effector Jacobian: joint k carries tau_k = J_k . f); the arms'
    bounds are summed, plus the object's weight and the external wrench along the normal.

    Parameters
    ----------
    system : coopdyn.System
        Its parameters (lengths, gravity, object mass) and torque limits are used.
    q : array_like, (nq,)
        Coordinates [rad, m].
    normal : array_like, (2,)
        Unit wall normal.
    wrench : array_like, (3,)
        Constant external wrench on the object [N, N, N m].

    Returns
    -------
    float
        N [N].
    """
    n = np.asarray(normal, dtype=float)
    P = system.param_dict()
    offs = list(system.joint_offsets) + [system.nj]
    load = P["m_obj"] * np.array([P["gravity_x"], P["gravity_y"]]) + np.asarray(wrench, dtype=float)[:2]
    push = abs(load @ n)
    for i in range(system.n_arms):
        lever = np.abs(n @ system.arm_terms(i, q)["J"])  # m: the torque per newton along n at each joint
        push += np.min(system.torque_limits[offs[i]:offs[i + 1]] / np.maximum(lever, 1e-9))
    return float(push)


def point_mass(system, mode: str, q, normal, points) -> float:
    """The inertia the lightest of `points` has along the wall tangent t = (-n_y, n_x) at `q`.

    1 / (e^T K^-1 e), K the reduced mass matrix of `mode` (the arms' inertia included where the
    grasps are rigid) and e = (t_x, t_y, r x t) the point's tangential velocity per object twist
    (r = R(phi) c its lever arm).

    Parameters
    ----------
    system : coopdyn.System
    mode : str
        Grasp mode, e.g. ``"RRR"``.
    q : array_like, (nq,)
        Coordinates [rad, m], consistent with the rigid grasps.
    normal : array_like, (2,)
        Unit wall normal.
    points : array_like, (k, 2)
        Contact points [m, object frame].

    Returns
    -------
    float
        m_eff [kg].
    """
    q = np.asarray(q, dtype=float)
    K = system.reduced_equations(q, np.zeros_like(q), grasps=mode, constraint_tol=None)[0]
    mobility = np.linalg.inv(K)[:3, :3]  # z starts with the object's pose x, y, phi
    n = np.asarray(normal, dtype=float)
    t = np.array([-n[1], n[0]])
    c, s = np.cos(q[-1]), np.sin(q[-1])
    worst = 0.0
    for cx, cy in np.atleast_2d(points):
        r = np.array([c * cx - s * cy, s * cx + c * cy])
        e = np.array([t[0], t[1], r[0] * t[1] - r[1] * t[0]])
        worst = max(worst, e @ mobility @ e)
    return 1.0 / worst


def run_v_eps(system, mode: str, q, dt: float, wrench=(0.0, 0.0, 0.0)):
    """The `default_v_eps` of a run (docs/contacts.md): `stable_v_eps` of the wall's `push_bound`
    and the `point_mass` of its lightest contact point, at the run's start.

    Parameters
    ----------
    system : coopdyn.System
        The run's system.
    mode : str
        The run's grasp mode, e.g. ``"RRR"``.
    q : array_like, (nq,)
        The run's initial coordinates [rad, m], consistent with the rigid grasps.
    dt : float
        The run's RK4 step [s].
    wrench : array_like, (3,)
        The constant external wrench on the object [N, N, N m].

    Returns
    -------
    callable
        ``(mu, normal (2,), points (k, 2)) -> v_eps`` [m/s], as `plan_contacts` takes it.
    """
    def v_eps(mu, normal, points):
        return stable_v_eps(mu, push_bound(system, q, normal, wrench), point_mass(system, mode, q, normal, points), dt)
    return v_eps


def pair_names(obstacles=None, obstacle=None, contact_points=None) -> list[str]:
    """Labels of the pairs of `plan_contacts` (same arguments, same order), for signals and plots.

    Returns
    -------
    list of str, (n_pairs,)
        ``"wall<i>/point<j>"``, 1-based: wall i is ``obstacles[i - 1]`` (disabled walls keep their
        number), point j the j-th contact point of that wall. The legacy table: ``"wall1/point1"``;
        no wall: ``"none"``.
    """
    return _plan(obstacles, obstacle, contact_points)[1]


def pad_pairs(pairs, n_pairs: int) -> np.ndarray:
    """`pairs` followed by inactive rows (`NO_CONTACT`) up to `n_pairs` rows, for a kernel compiled
    for `n_pairs` pairs (an inactive pair adds exact zeros to the resultant wrench).

    Parameters
    ----------
    pairs : array_like, (k, 10)
        Rows of PAIR_PARAMS, k <= n_pairs.
    n_pairs : int
        The kernel's number of pairs.

    Returns
    -------
    numpy.ndarray, (n_pairs, 10)
    """
    pairs = np.atleast_2d(np.asarray(pairs, dtype=float))
    if pairs.ndim != 2 or pairs.shape[1] != N_PAIR:
        raise StateError(f"pairs: expected rows of {N_PAIR} contact parameters ({', '.join(PAIR_PARAMS)}), "
                         f"got shape {pairs.shape}")
    if pairs.shape[0] > n_pairs:
        raise StateError(f"contact_points: the scenario has {pairs.shape[0]} (wall, point) pairs but the kernels "
                         f"were generated for at most {n_pairs}")
    return np.vstack([pairs, np.tile(NO_CONTACT, (n_pairs - pairs.shape[0], 1))])


def contacts_numpy(pose, twist, pairs):
    """The contact model in numpy, formulated with complex numbers (independent of the CasADi one).

    With z = x + i y for plane vectors: r = c e^(i phi), v_c = v + i omega r, a . b = Re(conj(a) b),
    a x b = Im(conj(a) b), tangent t = i n.

    Parameters
    ----------
    pose : array_like, (3,)
        Object pose x, y [m], phi [rad].
    twist : array_like, (3,)
        Object twist vx, vy [m/s], omega [rad/s].
    pairs : array_like, (n_pairs, 10) or (10,)
        Rows of PAIR_PARAMS (as from `plan_contacts`).

    Returns
    -------
    forces : numpy.ndarray, (n_pairs, 2)
        Force of each pair on the object [N].
    points : numpy.ndarray, (n_pairs, 2)
        World contact points [m].
    depths : numpy.ndarray, (n_pairs,)
        Penetrations [m], > 0 in contact.
    wrench : numpy.ndarray, (3,)
        Resultant (Fx, Fy [N], Mz [N m]) at the object's centre of mass.
    """
    pose, twist = np.asarray(pose, dtype=float), np.asarray(twist, dtype=float)
    P = np.atleast_2d(np.asarray(pairs, dtype=float))
    n = P[:, 0] + 1j * P[:, 1]
    w = P[:, 2] + 1j * P[:, 3]
    c = P[:, 4] + 1j * P[:, 5]
    K, D, mu, v_eps = P[:, 6], P[:, 7], P[:, 8], P[:, 9]
    r = c * np.exp(1j * pose[2])
    p = pose[0] + 1j * pose[1] + r
    vc = twist[0] + 1j * twist[1] + 1j * twist[2] * r
    dot = lambda a, b: (np.conj(a) * b).real  # noqa: E731
    depth = -dot(n, p - w)
    lam = np.where(depth > 0, np.maximum(0.0, K * depth - D * dot(n, vc)), 0.0)
    t = 1j * n
    vt = dot(t, vc)
    ft = np.where(mu > 0, -mu * lam * vt / np.hypot(vt, v_eps), 0.0)
    F = lam * n + ft * t
    M = (np.conj(r) * F).imag
    forces = np.column_stack([F.real, F.imag])
    return forces, np.column_stack([p.real, p.imag]), depth, np.array([F.real.sum(), F.imag.sum(), M.sum()])


def wall_enabled(wall) -> dict | None:
    """The obstacle table without `enabled` (as scenario files accept it), or None if disabled."""
    if not wall:
        return None
    wall = dict(wall)
    en = wall.pop("enabled", True)
    if not isinstance(en, (bool, np.bool_)):
        raise StateError(f"obstacle.enabled: expected True or False, got {en!r}")
    return wall if en else None


def wall_params(wall) -> np.ndarray:
    """(nx, ny, wx, wy, cx, cy, K, D); None, {} or enabled = False: no wall (K = 0)."""
    wall = wall_enabled(wall)
    if not wall:
        return np.array([1.0, 0.0, -1e9, 0.0, 0.0, 0.0, 0.0, 0.0])  # far behind the object: never touched
    _unknown(wall, WALL_NAMES, "obstacle")
    n = _floats(wall.get("normal", (1.0, 0.0)), "obstacle.normal")
    if n.size != 2 or not np.isfinite(n).all() or np.linalg.norm(n) == 0:
        raise StateError(f"obstacle.normal: expected a non-zero 2-vector, got {n}")
    n = n / np.linalg.norm(n)
    pt = _floats(wall.get("point"), "obstacle.point")
    cp = _floats(wall.get("contact_point"), "obstacle.contact_point")
    for nm, v in (("point", pt), ("contact_point", cp)):
        if v.size != 2 or not np.isfinite(v).all():
            raise StateError(f"obstacle.{nm}: expected 2 finite coordinates [m], got {v}")
    return np.array([n[0], n[1], pt[0], pt[1], cp[0], cp[1], _num(wall, "stiffness", "obstacle", positive=True),
                     _num(wall, "damping", "obstacle", nonneg=True)])
