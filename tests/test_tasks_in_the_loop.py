"""Tasks and environments in the compiled loop: waypoint and table trajectories evaluated in C
equal coopdyn.tasks' NumPy evaluation; the reach check covers them; many walls and contact points
with friction give the forces of the independent NumPy contact model at the recorded states;
the legacy wall is the same run as one pair; batches equal single runs."""
import textwrap

import numpy as np
import pytest

import coopdyn
from coopdyn import environment, tasks


def _waypoints(system, velocity="through"):
    q0, _ = system.initial_state()
    x0 = q0[-3:]
    return {"kind": "waypoints", "times": [0.5, 2.0, 3.5], "velocity": velocity,
            "poses": [x0.tolist(), (x0 + [0.06, 0.03, 0.08]).tolist(), (x0 + [0.1, 0.0, 0.0]).tolist()]}


@pytest.mark.parametrize("velocity", ["rest", "through"])
def test_waypoints_in_the_loop_equal_the_numpy_task(three_arm, velocity):
    path = _waypoints(three_arm, velocity)
    r = coopdyn.run(three_arm, "mic", duration=4.0, grasps="FFF", path=path, record_every=1)
    data = tasks.plan_path(path, three_arm.initial_state()[0][-3:])
    pose, vel, acc = tasks.evaluate(data, r.t)
    for got, want in ((r.pose_des, pose), (r.vel_des, vel), (r.acc_des, acc)):
        assert np.abs(got - want).max() <= 1e-12 * max(1.0, np.abs(want).max())
    assert np.abs(r.pose_des[-1] - path["poses"][-1]).max() == 0.0
    assert np.abs(r.pose - r.pose_des).max() < 5e-3  # MIC follows it
    # the SIMD batch runs it too, every member equal to its single run
    b = coopdyn.rollout("mic_flexible", params={"Kp": [3000.0, 1000.0]}, record=1,
                        overrides={"duration": 4.0, "path": path}, system=three_arm)
    one = coopdyn.run_scenario("mic_flexible", duration=4.0, path=path, system=three_arm, record_every=1,
                               gains={"Kp": 1000.0})
    for k, v in one.signals.items():
        assert np.array_equal(v, b.signals[1].signals[k], equal_nan=True), k


def test_table_task_from_a_scenario_folder(three_arm, tmp_path):
    q0, _ = three_arm.initial_state()
    x0 = q0[-3:]
    ts = np.linspace(0.0, 3.0, 13)
    s = 0.5 - 0.5 * np.cos(np.pi * ts / 3.0)
    rows = ["t,x,y,phi"] + [",".join(repr(float(c)) for c in (t, x0[0] + 0.08 * v, x0[1] + 0.02 * v, x0[2]))
                            for t, v in zip(ts, s)]
    (tmp_path / "traj.csv").write_text("\n".join(rows) + "\n")
    sc = tmp_path / "table.toml"
    sc.write_text(textwrap.dedent('''
        name = "table"
        base = "mic_flexible"
        duration = 3.5
        record_every = 1
        [path]
        kind = "table"
        file = "traj.csv"
    '''))
    r = coopdyn.run_scenario(sc, system=three_arm)
    data = tasks.plan_path({"kind": "table", "file": str(tmp_path / "traj.csv")}, x0)
    pose = tasks.evaluate(data, r.t)[0]
    assert np.abs(r.pose_des - pose).max() <= 1e-12
    assert np.abs(r.pose_des[-1, :2] - (x0[:2] + [0.08, 0.02])).max() < 1e-12
    assert r.attrs["path_params"] == {"kind": "knots", "knots": 13}


def test_reach_check_covers_waypoints(three_arm):
    path = _waypoints(three_arm)
    path["poses"][1] = (np.array(path["poses"][1]) + [2.0, 0.0, 0.0]).tolist()  # far out of reach
    with pytest.raises(coopdyn.StateError, match=r"path: at t = 1.\d\d s .* out of reach"):
        coopdyn.run(three_arm, "mic", duration=4.0, path=path)
    # a 2 ms excursion between two of the 512 evenly spaced samples: found at its knot
    x0 = three_arm.initial_state()[0][-3:]
    far = (x0 + [2.0, 0.0, 0.0]).tolist()
    spike = {"kind": "waypoints", "times": [0.5, 2.0, 2.001, 2.002, 3.5],
             "poses": [x0.tolist(), x0.tolist(), far, x0.tolist(), x0.tolist()]}
    ts = np.linspace(0.0, 4.0, 512)
    assert np.abs(tasks.evaluate(tasks.plan_path(spike, x0), ts)[0] - x0).max() < 0.5  # the samples miss it
    with pytest.raises(coopdyn.StateError, match=r"path: at t = 2.00 s .* out of reach"):
        coopdyn.run(three_arm, "mic", duration=4.0, path=spike)


def test_waypoints_in_the_vector_environment_equal_single_envs(three_arm):
    """The vector environment samples the law over SIMD lanes (knots evaluated per lane), a single
    environment with the scalar kernels: the same observations and rewards."""
    pytest.importorskip("gymnasium")
    from coopdyn import envs
    path = _waypoints(three_arm)
    venv = envs.CooperativeCarryVector(3, "mic_flexible", residual=True, duration=1.0, path=path, system=three_arm)
    singles = [envs.CooperativeCarry("mic_flexible", residual=True, duration=1.0, path=path, system=three_arm)
               for _ in range(3)]
    assert venv.sim.engine == "simd" and singles[0].sim.engine == "scalar"
    obs, _ = venv.reset(seed=1)
    for e in singles:
        e.reset(seed=1)
    rng = np.random.default_rng(0)
    for k in range(700):  # past the first waypoint time (0.5 s): the knots are in play
        act = rng.normal(0, 2, venv.action_space.shape)
        obs, rew, *_ = venv.step(act)
        for m, e in enumerate(singles):
            o, r, *_ = e.step(act[m])
            assert np.array_equal(obs[m], o) and rew[m] == r, k
    assert np.abs(venv._p.pose_des - three_arm.initial_state()[0][-3:]).max() > 1e-3


def _walls(sc):
    ob = dict(sc["obstacle"])
    cp = ob.pop("contact_point")
    return ob, cp


def test_the_legacy_wall_as_one_pair_is_the_same_run(three_arm):
    """The [obstacle] table (bundled kernels) and the same wall in [[obstacles]] with mu = 0
    (generated pair kernels): the same numbers, bit for bit."""
    ob, cp = _walls(coopdyn.load_scenario("mic_rigid_contact"))
    a = coopdyn.run_scenario("mic_rigid_contact", duration=28.0, system=three_arm, record_every=10)
    b = coopdyn.run_scenario("mic_rigid_contact", duration=28.0, system=three_arm, record_every=10,
                             obstacle={"enabled": False}, obstacles=[dict(ob, contact_point=cp)])
    assert b.f_contact.shape == (len(b), 1, 2) and b.penetration.shape == (len(b), 1)
    assert a.metrics["contact_force_peak"] > 100.0
    for k in ("q", "qd", "tau", "f_grasp", "internal"):
        assert np.array_equal(a.signals[k], b.signals[k]), k
    assert np.array_equal(a.f_contact, b.f_contact[:, 0]) and np.array_equal(a.penetration, b.penetration[:, 0])
    assert a.metrics == b.metrics


@pytest.mark.slow
def test_many_walls_and_points_with_friction_match_the_numpy_contact_model(three_arm):
    sc = coopdyn.load_scenario("mic_rigid_contact")
    ob, _ = _walls(sc)
    walls = [dict(ob, mu=0.4, v_eps=0.02),
             {"normal": [0.0, -1.0], "point": [0.0, 1.21], "stiffness": 1e5, "damping": 5e3, "mu": 0.2, "v_eps": 0.02}]
    points = [[0.35, 0.04], [0.35, -0.04], [0.0, 0.3]]
    r = coopdyn.run_scenario("mic_rigid_contact", duration=30.0, system=three_arm, record_every=20,
                             obstacle={"enabled": False}, obstacles=walls, contact_points=points)
    assert r.success and r.f_contact.shape == (len(r), 6, 2)
    assert r.attrs["contact_pairs"][:4] == ["wall1/point1", "wall1/point2", "wall1/point3", "wall2/point1"]
    pairs = environment.plan_contacts(walls, None, points)
    touching = 0
    for k in range(0, len(r), 5):
        F, pc, d, _ = environment.contacts_numpy(r.pose[k], r.qd[k, -3:], pairs)
        assert np.abs(r.f_contact[k] - F).max() <= 1e-9 * max(1.0, np.abs(F).max())
        assert np.abs(r.contact_point[k] - pc).max() <= 1e-12 and np.abs(r.penetration[k] - d).max() <= 1e-12
        touching += int((d > 0).any())
    assert touching > 10  # the run presses the wall for a while, so the check sees real contact
    # the metric is the resultant's peak
    res = np.linalg.norm(r.f_contact.sum(axis=1), axis=1)
    assert r.metrics["contact_force_peak"] >= res.max() - 1e-9
    b = coopdyn.rollout("mic_rigid_contact", system=three_arm, params={"wall_K": [1e5, 5e4]}, record=20,
                        overrides={"duration": 30.0, "obstacle": {"enabled": False}, "obstacles": walls,
                                   "contact_points": points})
    for k, v in r.signals.items():
        assert np.array_equal(v, b.signals[0].signals[k], equal_nan=True), k
    assert b.signals[1].attrs["wall_params"]["K5"] == 5e4  # wall_K sets every wall's stiffness


def _sliding_velocity(r, wall, point):
    """The recorded velocity of an object point along a wall's tangent t = (-n_y, n_x), (T,) [m/s]."""
    n = np.asarray(wall["normal"], dtype=float) / np.linalg.norm(wall["normal"])
    t = np.array([-n[1], n[0]])
    ph, (vx, vy, om) = r.pose[:, 2], r.qd[:, -3:].T
    rx = np.cos(ph) * point[0] - np.sin(ph) * point[1]
    ry = np.sin(ph) * point[0] + np.cos(ph) * point[1]
    return (vx - om * ry) * t[0] + (vy + om * rx) * t[1]


def test_friction_without_v_eps_does_not_chatter_at_the_bundled_contact_and_step(three_arm):
    """mic_flexible_contact with mu = 2 on its wall (K = 1e5 N/m, D = 5e3 N s/m, dt = 1 ms): with
    v_eps = 1e-3 m/s, the old default, the contact point's sliding velocity changes sign hundreds
    of times a second while the object presses the wall; with the default chosen for the run it
    never does. An explicit v_eps is kept."""
    ob, cp = _walls(coopdyn.load_scenario("mic_flexible_contact"))
    wall = dict(ob, contact_point=cp, mu=2.0)
    runs = {v: coopdyn.run_scenario("mic_flexible_contact", duration=30.0, system=three_arm, obstacle={"enabled": False},
                                    obstacles=[wall if v is None else dict(wall, v_eps=v)])
            for v in (None, 1e-3)}
    assert runs[1e-3].attrs["wall_params"]["v_eps1"] == 1e-3
    assert runs[None].attrs["wall_params"]["v_eps1"] > 1e-3
    for v, r in runs.items():
        pressed = (r.t > 26.0) & (r.penetration[:, 0] > 0)
        assert pressed.sum() > 3000  # the last 4 s in contact
        flips = np.sum(np.diff(np.sign(_sliding_velocity(r, wall, cp)[pressed])) != 0) / (pressed.sum() * r.attrs["dt"])
        assert (flips > 100) if v == 1e-3 else (flips == 0), (v, flips)


def test_push_bound_is_the_force_the_torque_limited_arms_press_with(three_arm):
    """At the end of mic_rigid_contact the arms press the wall with their joints saturated: the
    wall force is then the bound (within the share the tangential force and moment take)."""
    r = coopdyn.run_scenario("mic_rigid_contact", system=three_arm, record_every=100)
    assert min(r.signals["saturation_time"][::2]) > 5.0  # every arm's shoulder saturated for the last seconds
    bound = environment.push_bound(three_arm, r.signals["q"][-1], coopdyn.load_scenario("mic_rigid_contact")
                                   ["obstacle"]["normal"])
    assert 0.95 * bound < np.linalg.norm(r.f_contact[-1]) <= bound


@pytest.mark.parametrize("mode", ["FFF", "RRR", "RFF"])
def test_point_mass_is_what_a_tangential_force_at_the_point_accelerates(three_arm, mode):
    """From the plant at rest: a force f along the wall at the contact point accelerates that point
    along the wall by f / point_mass (flexible grasps: the object alone, 1 / (1/m + (r . n)^2 / I);
    a rigid grasp adds its arm's inertia)."""
    q, qd = three_arm.initial_state()
    n, c = np.array([-1.0, 0.0]), np.array([0.35, 0.0])
    t = np.array([-n[1], n[0]])
    ph = q[-1]
    r = np.array([np.cos(ph) * c[0] - np.sin(ph) * c[1], np.sin(ph) * c[0] + np.cos(ph) * c[1]])
    f = 1.0
    w = np.r_[f * t, r[0] * f * t[1] - r[1] * f * t[0]]
    dq = (three_arm.forward_dynamics(q, qd, wrench=w, grasps=mode)
          - three_arm.forward_dynamics(q, qd, grasps=mode))[-3:]  # linear in the wrench at rest
    acc = t @ (dq[:2] + dq[2] * np.array([-r[1], r[0]]))
    m_eff = environment.point_mass(three_arm, mode, q, n, [c])
    assert acc == pytest.approx(f / m_eff, rel=1e-9)
    P = three_arm.param_dict()
    free = 1.0 / (1.0 / P["m_obj"] + (r @ n) ** 2 / P["I_obj"])
    assert m_eff == pytest.approx(free, rel=1e-9) if mode == "FFF" else m_eff > 1.04 * free


def test_contact_settings_are_checked(three_arm):
    ob, cp = _walls(coopdyn.load_scenario("mic_rigid_contact"))
    with pytest.raises(coopdyn.StateError, match="obstacles"):
        coopdyn.run_scenario("mic_rigid_contact", duration=0.1, system=three_arm, obstacles=[dict(ob, contact_point=cp)])
    with pytest.raises(coopdyn.StateError, match=r"obstacles\[0\].mu"):
        coopdyn.run_scenario("mic_rigid_contact", duration=0.1, system=three_arm, obstacle={"enabled": False},
                             obstacles=[dict(ob, contact_point=cp, mu=-1.0)])


@pytest.mark.slow
def test_processes_creating_the_same_contact_variant_share_one(tmp_path):
    """Three processes ask for the same contact-pair kernels on an empty cache at once: one
    generates them (under a file lock), the others wait and load the same folder."""
    import os
    import subprocess
    import sys
    code = ("import coopdyn; s = coopdyn.load_system('two_arm_bar').with_contacts(2); "
            "print(s.name, s.n_pairs, s._shared['folder'])")
    env = dict(os.environ, COOPDYN_CACHE_DIR=str(tmp_path / "cache"))
    procs = [subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for _ in range(3)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), [e[-2000:] for _, e in outs]
    lines = {o.strip() for o, _ in outs}
    assert len(lines) == 1 and lines.pop().startswith("two_arm_bar 2 ")
    assert len(list((tmp_path / "cache" / "generated").glob("two_arm_bar_contacts2*"))) == 1


def test_a_child_path_table_without_kind_keeps_the_bases_kind(tmp_path, three_arm):
    x0 = three_arm.initial_state()[0][-3:]
    (tmp_path / "base.toml").write_text(textwrap.dedent(f'''
        name = "base"
        base = "mic_flexible"
        duration = 4.0
        [path]
        kind = "waypoints"
        times = [0.5, 2.0, 3.5]
        poses = [{x0.tolist()}, {(x0 + [0.06, 0.03, 0.08]).tolist()}, {(x0 + [0.1, 0.0, 0.0]).tolist()}]
    '''))
    (tmp_path / "child.toml").write_text('name = "child"\nbase = "base.toml"\n[path]\nvelocity = "through"\n')
    sc = coopdyn.load_scenario(tmp_path / "child.toml")
    assert sc["path"]["kind"] == "waypoints" and sc["path"]["velocity"] == "through" and len(sc["path"]["times"]) == 3
    assert coopdyn.run_scenario(tmp_path / "child.toml", system=three_arm, duration=1.0).success
