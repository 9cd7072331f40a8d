"""Many walls, many object contact points, regularised Coulomb friction (docs/contacts.md): the
CasADi model (coopdyn_derive.planar.contact) against today's single wall bit for bit and against an
independent numpy formulation (coopdyn.environment.contacts_numpy), the friction law's
properties, the resultant, the scenario parsing and its errors, and the energy balance of a rigid
body sliding on a floor."""
import doctest

import casadi as ca
import numpy as np
import pytest

import coopdyn
import coopdyn.environment as env
from coopdyn.errors import StateError
from coopdyn_derive.planar import contact as C
from coopdyn_derive.planar.task import WALL_PARAMS, wall_wrench

NP = len(C.PAIR_PARAMS)


@pytest.fixture(scope="module")
def fns():
    x, v, pp = ca.SX.sym("x", 3), ca.SX.sym("v", 3), ca.SX.sym("pp", NP)
    pair = ca.Function("pair", [x, v, pp], list(C.pair_contact(x, v, pp)))
    wall = ca.Function("wall", [x, v, pp[:8]], list(wall_wrench(x, v, pp[:8])))
    return pair, wall


def _out(res):
    return [np.array(r, dtype=float).ravel() for r in res]


def _random_pair(rng, pose, mu=0.0, v_eps=1e-3, depth_scale=1e-2):
    """A pair whose wall is placed so that the penetration is uniform in +-depth_scale."""
    th = rng.uniform(-np.pi, np.pi)
    n = np.array([np.cos(th), np.sin(th)])
    c = rng.normal(0, 0.3, 2)
    ph = pose[2]
    p = pose[:2] + np.array([np.cos(ph) * c[0] - np.sin(ph) * c[1], np.sin(ph) * c[0] + np.cos(ph) * c[1]])
    w = p + n * rng.uniform(-depth_scale, depth_scale)  # delta = n . (w - p)
    K = 10 ** rng.uniform(2, 5)
    D = rng.choice([0.0, 10 ** rng.uniform(0, 4)])
    return np.r_[n, w, c, K, D, mu, v_eps]


def _state(rng):
    return rng.normal(0, [0.3, 0.3, 1.0]), rng.normal(0, [0.3, 0.3, 1.0])


def _kernel_fn(n_pairs):
    return C.contact_kernel("test", n_pairs).fn


# --- the CasADi model ----------------------------------------------------------------------------

def test_params_layouts_agree():
    assert C.PAIR_PARAMS == ("nx", "ny", "wx", "wy", "cx", "cy", "K", "D", "mu", "v_eps")
    assert env.PAIR_PARAMS == C.PAIR_PARAMS
    assert C.PAIR_PARAMS[:8] == WALL_PARAMS


def test_one_frictionless_pair_is_wall_wrench_bit_for_bit(fns):
    """Force, wrench, point and depth are the same float64 numbers (signed zeros included) as
    task.wall_wrench's, in and out of contact, through pair_contact, contacts(n = 1) and the kernel."""
    pair, wall = fns
    k1 = _kernel_fn(1)
    rng = np.random.default_rng(1)
    inside = clipped = 0
    for _ in range(4000):
        x, v = _state(rng)
        p = _random_pair(rng, x)
        ref = _out(wall(x, v, p[:8]))
        got = _out(pair(x, v, p))
        f, pt, d, wr = _out(k1(x, v, p))
        for a, b in zip(got, ref):
            assert np.array_equal(a, b) and a.tobytes() == b.tobytes()
        for a, b in ((f, ref[0]), (wr, ref[1]), (pt, ref[2]), (d, ref[3])):
            assert np.array_equal(a, b) and a.tobytes() == b.tobytes()
        inside += ref[3][0] > 0
        clipped += ref[3][0] > 0 and not ref[0].any()
    assert 1000 < inside < 3000 and clipped > 50  # both sides of the wall and the max(0, .) were exercised


def test_inactive_pairs_add_exact_zeros():
    """NO_CONTACT, a far wall and a penetrated wall with K = D = 0 (and friction) leave the resultant
    of an active pair unchanged bit for bit; their forces are zeros."""
    rng = np.random.default_rng(2)
    k1, k4 = _kernel_fn(1), _kernel_fn(4)
    for _ in range(500):
        x, v = _state(rng)
        act = _random_pair(rng, x, mu=rng.uniform(0, 1))
        dead = _random_pair(rng, x, mu=0.7)
        dead[6:8] = 0.0  # K = D = 0, possibly penetrated
        far = _random_pair(rng, x, mu=0.5)
        far[2:4] = x[:2] - 1e6 * far[:2]  # the object a million metres out in free space
        for order in ([act, env.NO_CONTACT, dead, far], [env.NO_CONTACT, dead, act, far]):
            f4, _, d4, w4 = _out(k4(x, v, np.concatenate(order)))
            f1, _, _, w1 = _out(k1(x, v, act))
            assert np.array_equal(w4, w1)
            i = next(j for j, r in enumerate(order) if r is act)
            assert np.array_equal(f4[2 * i:2 * i + 2], f1)
            others = [j for j in range(4) if j != i]
            assert all(not f4[2 * j:2 * j + 2].any() for j in others)
            assert d4[[j for j in others if order[j] is far][0]] < -1e5


def test_casadi_and_numpy_agree_with_friction_and_many_pairs():
    rng = np.random.default_rng(3)
    for n_pairs in (1, 2, 5):
        fn = _kernel_fn(n_pairs)
        for _ in range(300):
            x, v = _state(rng)
            pairs = np.array([_random_pair(rng, x, mu=rng.choice([0.0, rng.uniform(0, 1.5)]),
                                           v_eps=10 ** rng.uniform(-4, -1)) for _ in range(n_pairs)])
            f, pt, d, wr = _out(fn(x, v, pairs.ravel()))
            fr, ptr, dr, wrr = env.contacts_numpy(x, v, pairs)
            for a, b in ((f, fr.ravel()), (pt, ptr.ravel()), (d, dr), (wr, wrr)):
                scale = 1.0 + np.abs(b).max()
                np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * scale)


def _pair_parts(x, v, pairs, f):
    """Normal force, friction and sliding velocity of each pair from the kernel's forces."""
    n, c = pairs[:, 0:2], pairs[:, 4:6]
    R = np.array([[np.cos(x[2]), -np.sin(x[2])], [np.sin(x[2]), np.cos(x[2])]])
    r = c @ R.T
    vc = v[:2] + v[2] * np.column_stack([-r[:, 1], r[:, 0]])
    t = np.column_stack([-n[:, 1], n[:, 0]])
    F = f.reshape(-1, 2)
    return np.sum(F * n, 1), np.sum(F * t, 1), np.sum(vc * t, 1)


def test_friction_opposes_sliding_is_bounded_and_the_wall_never_pulls():
    rng = np.random.default_rng(4)
    fn = _kernel_fn(3)
    slid = 0
    for _ in range(2000):
        x, v = _state(rng)
        pairs = np.array([_random_pair(rng, x, mu=rng.uniform(0, 1.5), v_eps=10 ** rng.uniform(-4, -1))
                          for _ in range(3)])
        f, _, d, _ = _out(fn(x, v, pairs.ravel()))
        lam, ft, vt = _pair_parts(x, v, pairs, f)
        mu, v_eps = pairs[:, 8], pairs[:, 9]
        assert np.all(lam >= -1e-9 * (1 + np.abs(f).max()))             # never pulls
        assert np.all(lam[d <= 0] == 0) and np.all(ft[d <= 0] == 0)     # no force out of contact
        assert np.all(ft * vt <= 1e-12)                                   # friction power <= 0
        assert np.all(np.abs(ft) <= mu * lam * (1 + 1e-12) + 1e-12)      # |f_t| <= mu lam
        # the regularised law itself: |f_t| = mu lam |v_t| / sqrt(v_t^2 + v_eps^2)
        np.testing.assert_allclose(np.abs(ft), mu * lam * np.abs(vt) / np.hypot(vt, v_eps),
                                   rtol=1e-9, atol=1e-9)
        slid += np.sum((np.abs(vt) > 100 * v_eps) & (lam > 0))
    assert slid > 100


def test_friction_saturates_at_mu_lam_and_is_viscous_below_v_eps(fns):
    """Floor n = (0, 1), tangent t = (-1, 0): F_x = -mu lam vx / sqrt(vx^2 + v_eps^2)."""
    pair, _ = fns
    base = np.array([0.0, 1.0, 0.0, 0.001, 0.0, 0.0, 1e4, 0.0, 0.5, 1e-3])  # floor 1 mm above the point
    lam = 1e4 * 1e-3
    for vx, expect in ((1.0, -0.5 * lam / np.hypot(1.0, 1e-3)),
                       (1e3, -0.5 * lam),                       # saturated: Coulomb
                       (-1e-6, 0.5 * lam / 1e-3 * 1e-6)):       # viscous: coefficient mu lam / v_eps
        F, *_ = _out(pair(np.zeros(3), [vx, 0.0, 0.0], base))
        assert F[1] == lam
        assert F[0] == pytest.approx(expect, rel=1e-6) and abs(F[0]) < 0.5 * lam


def test_the_resultant_is_the_sum_of_the_pair_wrenches(fns):
    pair, _ = fns
    rng = np.random.default_rng(5)
    fn = _kernel_fn(4)
    for _ in range(300):
        x, v = _state(rng)
        pairs = np.array([_random_pair(rng, x, mu=rng.uniform(0, 1)) for _ in range(4)])
        f, pt, _, wr = _out(fn(x, v, pairs.ravel()))
        total = None
        for k in range(4):
            wk = _out(pair(x, v, pairs[k]))[1]
            total = wk if total is None else total + wk
        assert np.array_equal(wr, total)  # summed in pair order: the same float operations
        F, r = f.reshape(-1, 2), pt.reshape(-1, 2) - x[:2]
        moment = np.sum(r[:, 0] * F[:, 1] - r[:, 1] * F[:, 0])
        np.testing.assert_allclose(wr, [F[:, 0].sum(), F[:, 1].sum(), moment], rtol=1e-12,
                                   atol=1e-12 * (1 + np.abs(F).max()))


def test_contact_kernel_names_and_shapes():
    k = C.contact_kernel("three_arm", 6)
    assert k.name == "three_arm_contacts6" and k.fn.name() == k.name
    assert [k.fn.name_in(i) for i in range(3)] == ["pose", "twist", "pairs"]
    assert [k.fn.size1_in(i) for i in range(3)] == [3, 3, 60]
    assert [k.fn.name_out(i) for i in range(4)] == ["force", "point", "depth", "wrench"]
    assert [k.fn.size1_out(i) for i in range(4)] == [12, 12, 6, 3]
    assert k.doc
    with pytest.raises(ValueError, match="n_pairs"):
        C.contacts(ca.SX.sym("x", 3), ca.SX.sym("v", 3), ca.SX.sym("p", 10), 0)


# --- parsing -------------------------------------------------------------------------------------

WALL_A = {"normal": [-2.0, 0.0], "point": [1.2, 0.0], "stiffness": 1e5, "damping": 5e3, "mu": 0.3, "v_eps": 2e-3}
WALL_B = {"normal": [0.0, 1.0], "point": [0.0, -0.5], "stiffness": 2e4, "damping": 100.0}
CORNERS = [[0.35, 0.1], [0.35, -0.1], [-0.35, -0.1]]


def test_legacy_table_is_wall_params_plus_no_friction():
    sc = coopdyn.load_scenario("mic_rigid_contact")["obstacle"]  # the paper's wall, numbers frozen here
    assert np.array_equal(env.plan_contacts(None, sc, None), [[-1, 0, 1.1722, 0, 0.35, 0, 1e5, 5e3, 0, 1e-3]])
    wall_params = getattr(__import__("coopdyn.control").control, "wall_params", None)
    if wall_params is None:
        pytest.skip("coopdyn.control.wall_params is gone: nothing left to compare with")
    tables = [coopdyn.load_scenario(n).get("obstacle") for n in coopdyn.bundled_scenarios()]
    tables += [None, {}, {"enabled": False, "point": [0, 0]},
               {"normal": [1.0, 1.0], "point": [0.1, 0.2], "contact_point": [0.3, -0.1], "stiffness": 7.0,
                "damping": 0, "enabled": True},
               {"point": [0.1, 0.2], "contact_point": [0.3, -0.1], "stiffness": 7.0, "damping": 1.0}]
    assert any(t for t in tables)
    for t in tables:
        pairs = env.plan_contacts(None, t, None)
        assert pairs.shape == (1, NP)
        assert np.array_equal(pairs[0, :8], wall_params(t))
        assert pairs[0, 8] == 0.0 and pairs[0, 9] == env.V_EPS_DEFAULT
        assert env.pair_names(None, t, None) == (["wall1/point1"] if t and t.get("enabled", True) else ["none"])


def test_no_wall_is_one_inactive_pair():
    for args in ((None, None, None), ([], None, None), ([dict(WALL_A, enabled=False)], None, CORNERS),
                 (None, {"enabled": False}, None), (None, None, CORNERS)):
        pairs = env.plan_contacts(*args)
        assert np.array_equal(pairs, [[1, 0, -1e9, 0, 0, 0, 0, 0, 0, 1e-3]])
        assert env.pair_names(*args) == ["none"]


def test_walls_times_points_wall_major_with_defaults_and_stable_names():
    walls = [WALL_A, dict(WALL_B, enabled=False), WALL_B]
    pairs = env.plan_contacts(walls, None, CORNERS)
    assert pairs.shape == (6, NP)
    np.testing.assert_array_equal(pairs[:3, 0:2], [[-1, 0]] * 3)          # normal normalised
    np.testing.assert_array_equal(pairs[:, 4:6], CORNERS * 2)              # wall-major
    np.testing.assert_array_equal(pairs[:3, 6:], [[1e5, 5e3, 0.3, 2e-3]] * 3)
    np.testing.assert_array_equal(pairs[3:, 6:], [[2e4, 100.0, 0.0, 1e-3]] * 3)  # mu = 0, v_eps = 1e-3
    assert env.pair_names(walls, None, CORNERS) == [f"wall{i}/point{j}" for i in (1, 3) for j in (1, 2, 3)]
    own = [dict(WALL_A, contact_point=[0.35, 0.0]), dict(WALL_B, contact_points=CORNERS[:2])]
    pairs = env.plan_contacts(own)
    np.testing.assert_array_equal(pairs[:, 4:6], [[0.35, 0.0]] + CORNERS[:2])
    assert env.pair_names(own) == ["wall1/point1", "wall2/point1", "wall2/point2"]


def test_default_v_eps_is_asked_only_for_walls_with_friction_that_give_none():
    calls = []

    def default(mu, normal, points):
        calls.append((mu, np.array(normal), np.array(points)))
        return 0.25
    wall_c = dict(WALL_A, normal=[0.0, -3.0], mu=0.7)
    del wall_c["v_eps"]
    walls = [WALL_A, WALL_B, wall_c, dict(wall_c, enabled=False)]
    pairs = env.plan_contacts(walls, None, CORNERS[:2], default_v_eps=default)
    np.testing.assert_array_equal(pairs[:, 9], [2e-3] * 2 + [env.V_EPS_DEFAULT] * 2 + [0.25] * 2)
    assert len(calls) == 1  # once per wall: not for the explicit one, the frictionless one, the disabled one
    mu, normal, points = calls[0]
    assert mu == 0.7 and np.array_equal(normal, [0.0, -1.0]) and np.array_equal(points, CORNERS[:2])
    np.testing.assert_array_equal(env.plan_contacts(walls, None, CORNERS[:2])[4:, 9], [env.V_EPS_DEFAULT] * 2)


def test_pad_pairs():
    pairs = env.plan_contacts([WALL_A], None, CORNERS[:2])
    padded = env.pad_pairs(pairs, 4)
    assert padded.shape == (4, NP) and np.array_equal(padded[:2], pairs)
    assert np.array_equal(padded[2:], [env.NO_CONTACT] * 2)
    with pytest.raises(StateError, match="at most 1"):
        env.pad_pairs(pairs, 1)


BAD = [
    (dict(obstacles=[WALL_A, WALL_B, dict(WALL_B, normal=[0, 0])], contact_points=CORNERS),
     r"obstacles\[2\]\.normal: expected a non-zero 2-vector"),
    (dict(obstacles=[dict(WALL_A, normal=[1, 2, 3])], contact_points=CORNERS), r"obstacles\[0\]\.normal"),
    (dict(obstacles=[{k: v for k, v in WALL_A.items() if k != "normal"}], contact_points=CORNERS),
     r"obstacles\[0\]\.normal"),
    (dict(obstacles=[dict(WALL_A, point="here")], contact_points=CORNERS), r"obstacles\[0\]\.point: expected 2"),
    (dict(obstacles=[{k: v for k, v in WALL_A.items() if k != "stiffness"}], contact_points=CORNERS),
     r"obstacles\[0\]\.stiffness: missing"),
    (dict(obstacles=[dict(WALL_A, stiffness=0)], contact_points=CORNERS), r"obstacles\[0\]\.stiffness: expected a number > 0"),
    (dict(obstacles=[WALL_B, dict(WALL_A, damping=-1)], contact_points=CORNERS),
     r"obstacles\[1\]\.damping: expected a number >= 0"),
    (dict(obstacles=[dict(WALL_A, mu=-0.1)], contact_points=CORNERS), r"obstacles\[0\]\.mu: expected a number >= 0"),
    (dict(obstacles=[dict(WALL_A, mu="0.3")], contact_points=CORNERS), r"obstacles\[0\]\.mu: expected a finite number"),
    (dict(obstacles=[dict(WALL_A, mu=True)], contact_points=CORNERS), r"obstacles\[0\]\.mu: expected a finite number"),
    (dict(obstacles=[dict(WALL_A, v_eps=0.0)], contact_points=CORNERS), r"obstacles\[0\]\.v_eps: expected a number > 0"),
    (dict(obstacles=[dict(WALL_A, enabled="no")], contact_points=CORNERS), r"obstacles\[0\]\.enabled: expected True or False"),
    (dict(obstacles=[dict(WALL_A, friction=0.3)], contact_points=CORNERS),
     r"obstacles\[0\]: unknown key \['friction'\] \(known: normal, point, stiffness, damping, mu, v_eps"),
    (dict(obstacles=[dict(WALL_A, enabled=False, mu=-1)], contact_points=CORNERS), r"obstacles\[0\]\.mu"),
    (dict(obstacles=[WALL_A], contact_points=[[0, 0], [1, "x"]]), r"contact_points\[1\]: expected 2 finite"),
    (dict(obstacles=[WALL_A], contact_points=[[0, 0], [1, 2, 3]]), r"contact_points\[1\]: expected 2 finite"),
    (dict(obstacles=[WALL_A], contact_points=[[0, 0], [np.nan, 0]]), r"contact_points\[1\]"),
    (dict(obstacles=[WALL_A], contact_points=[]), r"contact_points: expected a non-empty list"),
    (dict(obstacles=[WALL_A], contact_points=[0.3, 0.1]), r"contact_points\[0\]: expected 2 finite"),
    (dict(obstacles=WALL_A, contact_points=CORNERS), r"obstacles: expected a list of tables.*\[\[obstacles\]\]"),
    (dict(obstacles=3, contact_points=CORNERS), r"obstacles: expected a list of tables"),
    (dict(obstacles=[WALL_A, "wall"], contact_points=CORNERS), r"obstacles\[1\]: expected a table"),
    (dict(obstacles=[WALL_A], obstacle={"point": [0, 0], "contact_point": [0, 0], "stiffness": 1, "damping": 0}),
     r"obstacle: the legacy \[obstacle\] table and \[\[obstacles\]\] cannot be used together"),
    (dict(obstacle={"point": [0, 0], "contact_point": [0, 0], "stiffness": 1, "damping": 0}, contact_points=CORNERS),
     r"contact_points: the legacy \[obstacle\] table has its own contact_point"),
    (dict(obstacles=[dict(WALL_A, contact_point=[0, 0])], contact_points=CORNERS),
     r"obstacles\[0\]\.contact_point: the top-level contact_points already"),
    (dict(obstacles=[dict(WALL_A, contact_point=[0, 0], contact_points=[[0, 0]])]),
     r"obstacles\[0\]: give contact_point or contact_points, not both"),
    (dict(obstacles=[dict(WALL_A, contact_point=[0, 0]), WALL_B]), r"obstacles\[1\]: no contact point"),
    (dict(obstacles=[dict(WALL_A, contact_points=[[0, 0], [0]])]), r"obstacles\[0\]\.contact_points\[1\]: expected 2"),
    (dict(obstacle={"point": [0, 0], "contact_point": [0, 0], "stiffness": 1, "damping": 0, "mu": 0.2}),
     r"obstacle: unknown key \['mu'\] \(known: normal, point, contact_point, stiffness, damping, enabled\)"),
    (dict(obstacle={"point": [0, 0], "contact_point": [0, 0], "stiffness": -1, "damping": 0}),
     r"obstacle\.stiffness: expected a number > 0"),
    (dict(obstacle={"point": [0, 0], "stiffness": 1, "damping": 0}), r"obstacle\.contact_point: expected 2"),
    (dict(obstacle={"point": [0, 0], "contact_point": [0, 0], "stiffness": 1, "damping": 0, "enabled": 1}),
     r"obstacle\.enabled: expected True or False"),
    (dict(obstacle=[1, 2]), r"obstacle: expected a table"),
]


@pytest.mark.parametrize("kwargs, message", BAD, ids=[m.split(":")[0].replace("\\", "") + f"-{i}" for i, (_, m) in enumerate(BAD)])
def test_bad_environments_are_refused_naming_the_field(kwargs, message):
    with pytest.raises(StateError, match=message):
        env.plan_contacts(**kwargs)
    with pytest.raises(StateError, match=message):
        env.pair_names(**kwargs)


def test_environment_docstring_examples_run():
    tests = [t for t in doctest.DocTestFinder().find(env, "coopdyn.environment") if t.examples]
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for t in tests:
        runner.run(t)
    res = runner.summarize(verbose=False)
    assert res.attempted > 0 and res.failed == 0


# --- the default regularisation: resolved by the explicit step ----------------------------------

def _slide(v_eps, load, m=2.0, N=100.0, mu=0.5, dt=1e-3, v0=0.5, duration=1.0):
    """RK4 of a point of mass m pressed with N onto a wall, under a tangential load, starting to
    slide at v0: m v' = load - mu N v / sqrt(v^2 + v_eps^2). Returns v after every step."""
    f = lambda v: (load - mu * N * v / np.hypot(v, v_eps)) / m  # noqa: E731
    v, out = v0, []
    for _ in range(int(round(duration / dt))):
        k1 = f(v)
        k2 = f(v + dt / 2 * k1)
        k3 = f(v + dt / 2 * k2)
        k4 = f(v + dt * k3)
        v = v + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(v)
    return np.array(out)


def test_the_stable_v_eps_lets_a_sliding_point_stop_or_creep_as_the_law_says_and_a_smaller_one_chatters():
    """With stable_v_eps the step resolves the friction's damper: a point sliding at 0.5 m/s stops
    (after m v0 / (mu N) = 0.02 s), and under a load F < mu N it creeps at the regularised law's
    v_eps F / sqrt((mu N)^2 - F^2), without a single reversal of its acceleration. Three times
    smaller (dt mu N / (v_eps m) = 6, beyond RK4's 2.785) the velocity jumps at every step, and
    1e-3 m/s, the old default, never stops."""
    m, N, mu, dt = 2.0, 100.0, 0.5, 1e-3
    v_eps = env.stable_v_eps(mu, N, m, dt)
    assert v_eps > env.V_EPS_DEFAULT
    reversals = lambda v: int(np.sum(np.diff(np.sign(np.diff(v))) != 0))  # noqa: E731
    stop = _slide(v_eps, 0.0)[100:]  # from 0.1 s on
    assert abs(stop[-1]) < 1e-12 and reversals(stop) <= 1
    F = 0.5 * mu * N
    creep = _slide(v_eps, F)[100:]
    assert creep[-1] == pytest.approx(v_eps * F / np.sqrt((mu * N) ** 2 - F ** 2), rel=1e-9)
    assert reversals(creep) == 0
    for load in (0.0, F):
        assert reversals(_slide(v_eps / 3, load)[100:]) > 500
    assert _slide(env.V_EPS_DEFAULT, 0.0)[-1] > 1e-3  # slides on at mm/s instead of stopping


# --- physics: a box on a floor under gravity -----------------------------------------------------

M_BOX, HALF = 1.0, (0.2, 0.1)
I_BOX = M_BOX * ((2 * HALF[0]) ** 2 + (2 * HALF[1]) ** 2) / 12
G = 10.0
K_FLOOR = 1e4


def _box_run(mu, D, y0, v0, duration, dt=1e-4):
    """RK4 of a free box (corners as contact points) on the floor y = 0 under gravity; returns the
    states and the energy E = kinetic + m g y + sum 0.5 K max(delta, 0)^2 at every step."""
    corners = [[s * HALF[0], t * HALF[1]] for s in (1, -1) for t in (1, -1)]
    pairs = env.plan_contacts([{"normal": [0, 1], "point": [0, 0], "stiffness": K_FLOOR, "damping": D, "mu": mu}],
                              None, corners)
    Minv = np.array([1 / M_BOX, 1 / M_BOX, 1 / I_BOX])

    def f(s):
        w = env.contacts_numpy(s[:3], s[3:], pairs)[3]
        return np.r_[s[3:], Minv * (w + [0.0, -M_BOX * G, 0.0])]

    def energy(s):
        d = env.contacts_numpy(s[:3], s[3:], pairs)[2]
        return (0.5 * M_BOX * (s[3] ** 2 + s[4] ** 2) + 0.5 * I_BOX * s[5] ** 2 + M_BOX * G * s[1]
                + 0.5 * K_FLOOR * np.sum(np.maximum(d, 0) ** 2))

    s = np.r_[y0, v0].astype(float)
    S, E = [s], [energy(s)]
    for _ in range(int(round(duration / dt))):
        k1 = f(s)
        k2 = f(s + dt / 2 * k1)
        k3 = f(s + dt / 2 * k2)
        k4 = f(s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        S.append(s)
        E.append(energy(s))
    return np.array(S), np.array(E)


def test_box_sliding_with_friction_loses_energy_monotonically_and_stops_where_coulomb_says():
    """d/dt (kinetic + gravity + springs) = sum f_t v_t - D (n . v_c)^2 (or -K delta n . v_c where the
    normal force is clipped at 0): never positive. Sliding at 1 m/s with mu = 0.5 the box stops after
    about v^2 / (2 mu g) = 0.1 m."""
    rest = HALF[1] - M_BOX * G / (4 * K_FLOOR) * 2  # two corners on the floor carry the weight
    S, E = _box_run(mu=0.5, D=50.0, y0=[0.0, rest, 0.0], v0=[1.0, 0.0, 0.0], duration=0.4)
    dE = np.diff(E)
    assert dE.max() <= 1e-9 * E[0], dE.max()
    assert E[-1] < E[0] - 0.45  # the 0.5 J of kinetic energy is gone
    assert abs(S[-1, 3]) < 1e-3 and abs(S[-1, 5]) < 1e-2
    assert S[-1, 0] == pytest.approx(1.0 ** 2 / (2 * 0.5 * G), rel=0.1)


def test_box_bouncing_without_friction_or_damping_conserves_energy():
    """mu = 0, D = 0: the contacts are conservative springs 0.5 K delta^2; a tumbling box dropped on
    the floor keeps its energy to the integrator's accuracy while corners make and break contact."""
    S, E = _box_run(mu=0.0, D=0.0, y0=[0.0, 0.15, 0.2], v0=[0.5, -0.5, 2.0], duration=0.6)
    depth = np.array([env.contacts_numpy(s[:3], s[3:], env.plan_contacts(
        [{"normal": [0, 1], "point": [0, 0], "stiffness": K_FLOOR, "damping": 0}], None,
        [[a * HALF[0], b * HALF[1]] for a in (1, -1) for b in (1, -1)]))[2] for s in S[::50]])
    assert (depth > 0).any() and (depth.max(axis=1) < 0).any()  # it touched and it flew
    # RK4 with dt = 1e-4 s: the drift is ~1e-5 of E, made where a corner touches or leaves the floor
    # (the force K max(delta, 0) has a kink there); a damped or frictional contact loses far more
    assert np.abs(E - E[0]).max() < 1e-4 * abs(E[0])
    assert S[-1, 3] == pytest.approx(0.5)  # no friction: the horizontal momentum is kept
