"""coopdyn.Stepper: its trajectories equal the compiled simulate loop bit for bit (same dt, same
held torques), batch members equal single steppers bit for bit, failures freeze one member only,
and bad input gets field-named errors."""
import numpy as np
import pytest

import coopdyn
from coopdyn import StateError, environment

TWIST = (0.05, -0.03, 0.2)


def _start(system):
    q0, _ = system.initial_state()
    return system.consistent_state(q0[-3:], TWIST)


def _eq(a, b):
    """Bit for bit (NaN equal to NaN)."""
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


@pytest.mark.parametrize("mode", ["RRR", "RFR", "FFF"])
def test_single_stepper_equals_compiled_simulate_loop(three_arm, mode):
    q, qd = _start(three_arm)
    r = coopdyn.simulate(three_arm, 0.3, 1e-3, grasps=mode, initial=(q, qd), kp=300.0, kd=30.0)
    sim = coopdyn.Stepper(three_arm, grasps=mode, dt=1e-3, initial=(q, qd))
    assert sim.engine == "scalar" and sim.q.shape == (1, three_arm.nq)
    assert _eq(sim.q[0], r.q[0]) and _eq(sim.qd[0], r.qd[0])
    for k in range(len(r.t) - 1):
        assert sim.step(r.tau[k]) == 0
        assert _eq(sim.q[0], r.q[k + 1]) and _eq(sim.qd[0], r.qd[k + 1]), f"step {k}"
        assert sim.t[0] == r.t[k + 1]
    assert sim.status == ["running"]


def test_two_arm_system_and_simd_engine_for_one_member(two_arm):
    q, qd = _start(two_arm)
    r = coopdyn.simulate(two_arm, 0.2, 1e-3, grasps="RF", initial=(q, qd), kp=200.0, kd=20.0)
    a = coopdyn.Stepper(two_arm, grasps="RF", initial=(q, qd))
    b = coopdyn.Stepper(two_arm, grasps="RF", initial=(q, qd), engine="simd")
    assert a.nt == r.tau.shape[1]
    for k in range(len(r.t) - 1):
        a.step(r.tau[k])
        b.step(r.tau[k])
    assert _eq(a.q[0], r.q[-1]) and _eq(b.q[0], r.q[-1]) and _eq(b.qd[0], r.qd[-1])


def test_substeps_hold_the_torque(three_arm):
    q, qd = _start(three_arm)
    rng = np.random.default_rng(1)
    a = coopdyn.Stepper(three_arm, grasps="RFR", initial=(q, qd), substeps=4)
    b = coopdyn.Stepper(three_arm, grasps="RFR", initial=(q, qd))
    for _ in range(20):
        tau = rng.normal(0, 20, a.nt)
        a.step(tau)
        for _ in range(4):
            b.step(tau)
    assert _eq(a.q, b.q) and _eq(a.qd, b.qd) and _eq(a.t, b.t) and a.t[0] == pytest.approx(0.08)


def test_batch_members_equal_single_steppers(three_arm):
    """11 members (spare lanes), each its own mass, wrench and torques, one of them failing."""
    q, qd = _start(three_arm)
    n, mode = 11, "RFR"
    rng = np.random.default_rng(7)
    m_obj = np.linspace(2.0, 4.0, n)
    wrench = np.zeros((n, 3))
    wrench[4] = (-30.0, -30.0, 0.0)  # member 4 is pulled into arm 3's singularity
    taus = rng.normal(0, 5, (60, n, 6))
    taus[:, 4] = 0.0
    batch = coopdyn.Stepper(three_arm, grasps=mode, n=n, initial=(q, qd), substeps=10, wrench=wrench)
    batch.set_params({"m_obj": m_obj})
    assert batch.engine == "simd"
    singles = []
    for m in range(n):
        s = coopdyn.Stepper(three_arm, grasps=mode, initial=(q, qd), substeps=10, wrench=wrench[m])
        s.set_params({"m_obj": m_obj[m]})
        singles.append(s)
    for k in range(len(taus)):
        nf = batch.step(taus[k])
        for m, s in enumerate(singles):
            s.step(taus[k, m])
        assert nf == sum(s.failed[0] for s in singles)
    assert batch.failed.tolist() == [m == 4 for m in range(n)]
    for m, s in enumerate(singles):
        for name in ("q", "qd", "t", "tau"):
            assert _eq(getattr(batch, name)[m], getattr(s, name)[0]), (m, name)
        assert batch.status[m] == s.status[0]
    assert "(arm 3, recovered joints theta_31, theta_32)" in batch.status[4] and "singularity" in batch.status[4]
    assert batch.t[4] < batch.t[0] == pytest.approx(0.6)
    ob, os_ = batch.observe(), singles[3].observe()
    for name in ob:
        assert _eq(ob[name][3], os_[name][0]), name


def test_frozen_member_and_nan_torque(three_arm):
    sim = coopdyn.Stepper(three_arm, n=3)
    tau = np.zeros((3, sim.nt))
    tau[1, 2] = np.nan
    assert sim.step(tau) == 1
    q1 = sim.q[1].copy()
    assert sim.step(np.zeros(sim.nt)) == 1  # member 1 stays frozen
    assert _eq(sim.q[1], q1) and sim.t[1] == 0.0 and sim.t[0] == pytest.approx(2e-3)
    assert sim.status[0] == "running" and "NaN or Inf" in sim.status[1]
    sim.reset(members=[1])
    assert sim.status == ["running"] * 3 and sim.t[1] == 0.0
    sim.reset()
    assert _eq(sim.q[0], sim.q[1]) and np.all(sim.t == 0)


def test_torques_are_clipped(three_arm):
    sim = coopdyn.Stepper(three_arm)
    sim.step(np.full(sim.nt, 1e6))
    assert _eq(sim.tau[0], three_arm.torque_limits)
    raw = coopdyn.Stepper(three_arm, clip_torques=False)
    raw.step(np.full(sim.nt, 1e3))
    assert np.all(raw.tau[0] == 1e3)


def test_observe_equals_the_record_kernel(three_arm):
    q, qd = _start(three_arm)
    obstacle = {"normal": [0.0, 1.0], "point": [0.0, float(q[-2]) + 0.01], "contact_point": [0.0, 0.0],
                "stiffness": 5e4, "damping": 50.0}
    sim = coopdyn.Stepper(three_arm, grasps="RRR", initial=(q, qd), obstacles=obstacle)
    ks = three_arm.kernels("RRR")
    from coopdyn.control import wall_params
    wp = wall_params(obstacle)
    y = three_arm.to_minimal(q, qd, "RRR")
    qref = q[:sim.nt].copy()
    tau = np.full(sim.nt, 3.0)
    touched = []
    for _ in range(30):  # the same loop through the checked Python kernel bindings
        sim.step(tau)
        y = ks["cstep"](y, tau, np.zeros(3), three_arm.params, wp, [1e-3])[0]
        qq, qqd, _ = ks["state"](y, qref, three_arm.params)
        qref = qq[:sim.nt].copy()
        assert _eq(sim.q[0], qq) and _eq(sim.qd[0], qqd)
        touched.append(sim.observe(["f_contact"])["f_contact"][0, 1])
    assert max(touched) > 0  # the wall pushed the object up
    obs = sim.observe(["f_contact", "ee_pos", "penetration"])
    row = ks["crecord"](y, qref, tau, np.zeros(3), three_arm.params, wp)[0]
    layout = dict((nm, (sum(s for _, s in three_arm.manifest["record_layout"][:i]), sz))
                  for i, (nm, sz) in enumerate(three_arm.manifest["record_layout"]))
    for nm, v in obs.items():
        off, sz = layout[nm]
        assert _eq(np.reshape(v[0], -1), row[off:off + sz]), nm


def test_field_named_errors(three_arm):
    with pytest.raises(StateError, match="'n'"):
        coopdyn.Stepper(three_arm, n=0)
    with pytest.raises(StateError, match="'dt'"):
        coopdyn.Stepper(three_arm, dt=-1.0)
    with pytest.raises(StateError, match="'substeps'"):
        coopdyn.Stepper(three_arm, substeps=1.5)
    with pytest.raises(StateError, match="'engine'"):
        coopdyn.Stepper(three_arm, engine="gpu")
    q, qd = three_arm.initial_state()
    with pytest.raises(StateError, match=r"initial\[0\]"):
        coopdyn.Stepper(three_arm, initial=(q[:4], qd))
    with pytest.raises(StateError, match="initial.*member 0.*rigid grasp"):
        coopdyn.Stepper(three_arm, initial=(q + 0.1, qd))
    sim = coopdyn.Stepper(three_arm, n=2)
    with pytest.raises(StateError, match=r"'tau'.*\(6,\) or \(2, 6\).*\(5,\)"):
        sim.step(np.zeros(5))
    with pytest.raises(StateError, match="unknown parameter 'mass'"):
        sim.set_params({"mass": 1.0})
    with pytest.raises(StateError, match="m_obj.*> 0"):
        sim.set_params({"m_obj": [1.0, -1.0]})
    with pytest.raises(StateError, match="unknown signal 'force'"):
        sim.observe(["force"])
    with pytest.raises(StateError, match="'members'"):
        sim.reset(members=[5])


@pytest.mark.parametrize("mode", ["RFR", "RRR"])
def test_callback_simulate_replaying_torques_equals_compiled_loop(three_arm, mode):
    """simulate(torques=callback) runs on the stepper: fed the compiled run's torques it gives
    every recorded signal of that run bit for bit."""
    q, qd = _start(three_arm)
    a = coopdyn.simulate(three_arm, 0.3, 1e-3, grasps=mode, initial=(q, qd), kp=300.0, kd=30.0, record_every=7)
    full = coopdyn.simulate(three_arm, 0.3, 1e-3, grasps=mode, initial=(q, qd), kp=300.0, kd=30.0)
    b = coopdyn.simulate(three_arm, 0.3, 1e-3, grasps=mode, initial=(q, qd), record_every=7,
                         torques=lambda t, qq, qqd: full.tau[int(round(t / 1e-3))])
    assert b.success and len(a) == len(b)
    for name in ("t", "q", "qd", "qdd", "tau", "grasp_forces", "internal_forces", "constraint_residual", "energy",
                 "power", "grasp_gap"):
        assert _eq(getattr(a, name), getattr(b, name)), name


def test_callback_failures(three_arm):
    with pytest.raises(coopdyn.SimulationError, match="(arm 3).*singularity") as ei:
        coopdyn.simulate(three_arm, 2.0, 1e-3, wrench=(-30.0, -30.0, 0.0), torques=lambda t, q, qd: np.zeros(6))
    c = coopdyn.simulate(three_arm, 2.0, 1e-3, kp=0.0, kd=0.0, wrench=(-30.0, -30.0, 0.0), raise_on_failure=False)
    r = ei.value.result
    assert c.message == r.message and _eq(c.q, r.q) and r.attrs["y_last"] == c.attrs["y_last"]
    r = coopdyn.simulate(three_arm, 0.1, 1e-3, raise_on_failure=False,
                         torques=lambda t, q, qd: np.full(6, np.nan) if t > 0.05 else np.zeros(6))
    assert not r.success and "expected 6 finite values" in r.message and r.t[-1] == pytest.approx(0.05)
    r = coopdyn.simulate(three_arm, 0.1, 1e-3, raise_on_failure=False, torques=lambda t, q, qd: np.zeros(4))
    assert not r.success and "expected 6 finite values" in r.message and len(r) == 0


@pytest.mark.parametrize("name,mode", [("three_arm_3r", "RRR"), ("three_arm_3r", "RFR"), ("two_arm_weld", "RR"),
                                       ("two_arm_weld", "FR"), ("four_arm", "RFRF")])
def test_stepper_on_general_arms_equals_simulate_scalar_and_simd(bundled, name, mode):
    """Redundant arms, welds (stacked wrenches) and four arms: the one-member stepper (scalar and
    SIMD engines) and a 3-member batch replay the compiled joint-PD loop bit for bit."""
    system = bundled(name)
    q0, _ = system.initial_state()
    q, qd = system.consistent_state(q0[-3:], (0.02, -0.01, 0.05))
    r = coopdyn.simulate(system, 0.2, 1e-3, grasps=mode, initial=(q, qd), kp=100.0, kd=10.0)
    a = coopdyn.Stepper(system, grasps=mode, initial=(q, qd))
    b = coopdyn.Stepper(system, grasps=mode, initial=(q, qd), engine="simd")
    c = coopdyn.Stepper(system, grasps=mode, initial=(q, qd), n=3)
    assert a.nt == system.nj
    for k in range(len(r.t) - 1):
        a.step(r.tau[k])
        b.step(r.tau[k])
        c.step(np.tile(r.tau[k], (3, 1)))
    for s in (a, b):
        assert _eq(s.q[0], r.q[-1]) and _eq(s.qd[0], r.qd[-1])
    assert all(_eq(c.q[i], r.q[-1]) for i in range(3))
    # observe: the stacked grasp wrench (2 per point grasp, 3 per weld) of the fd kernel
    f = np.asarray(a.observe(["f_grasp"])["f_grasp"]).reshape(-1)
    d = system.dynamics(a.q[0], a.qd[0], r.tau[-2], grasps=mode)
    want = np.concatenate([d.wrench[i, :arm.grasp.n_constraints] for i, arm in enumerate(system.spec.arms)])
    assert f.size == system.nw and np.allclose(f, want, rtol=1e-9, atol=1e-9)


# Two walls with Coulomb friction and three object points (mic_rigid_contact's plant, a short push):
# the right wall (normal -x) is a few mm from the two leading points at the start and the path
# drives the object into it, the floor (normal +y) meets the bottom point, so the object slides
# along both walls with friction while pressing them.
WALLS = [{"normal": [-1.0, 0.0], "point": [0.61, 0.0], "stiffness": 1e5, "damping": 5e3, "mu": 0.3, "v_eps": 0.02},
         {"normal": [0.0, 1.0], "point": [0.0, 0.85], "stiffness": 1e5, "damping": 5e3, "mu": 0.5, "v_eps": 0.02}]
POINTS = [[0.35, 0.05], [0.35, -0.05], [0.0, -0.1]]
CONTACTS = dict(obstacle={"enabled": False}, obstacles=WALLS, contact_points=POINTS)


def _contact_run(three_arm, system=None, walls=WALLS, **kw):
    from coopdyn.scenario import scenario_args
    _, args = scenario_args("mic_rigid_contact", system=three_arm, duration=0.3, record_every=1,
                            path={"L": 0.08, "A": -0.02, "T": 0.3}, **dict(CONTACTS, obstacles=walls))
    return coopdyn.run(system or three_arm, **{**args, **kw})


def test_contact_pairs_replayed_through_the_stepper_equal_run(three_arm):
    """coopdyn.run with 2 walls, friction and 3 contact points; its applied torques replayed through
    a one-member stepper (scalar and SIMD engines) give its states and every pair's contact force,
    point and depth bit for bit, and those forces are the numpy contact model's."""
    r = _contact_run(three_arm)
    pen = r.penetration > 0
    assert r.success and r.f_contact.shape == (len(r), 6, 2)
    assert pen[:, 0].any() and pen[:, 1].any() and pen[:, 5].any()  # both walls, three pairs in contact
    assert np.abs(r.f_contact[:, 5, 0]).max() > 10.0 and np.abs(r.f_contact[:, 1, 1]).max() > 10.0  # friction
    sims = [coopdyn.Stepper(three_arm, grasps="RRR", initial=(r.q[0], r.qd[0]), **CONTACTS, engine=e)
            for e in ("scalar", "simd")]
    assert sims[0].system.n_pairs == 6 and sims[0].contact_pairs == r.attrs["contact_pairs"]
    pairs = environment.plan_contacts(WALLS, None, POINTS)
    for k in range(len(r) - 1):
        for sim in sims:
            assert sim.step(r.tau[k]) == 0
            o = sim.observe(["f_contact", "contact_point", "penetration", "ee_pos"])
            assert np.array_equal(sim.q[0], r.q[k + 1]) and np.array_equal(sim.qd[0], r.qd[k + 1]), k
            for name, v in o.items():  # ee_pos: flat (2 per arm) in the stepper, (arms, 2) in a run
                assert np.array_equal(v[0], r.signals[name][k + 1].reshape(v[0].shape)), (k, name)
        if k % 20 == 0:
            F, pc, d, _ = environment.contacts_numpy(sim.q[0, -3:], sim.qd[0, -3:], pairs)
            assert np.abs(o["f_contact"][0] - F).max() <= 1e-9 * max(1.0, np.abs(F).max())
            assert np.abs(o["contact_point"][0] - pc).max() <= 1e-12 and np.abs(o["penetration"][0] - d).max() <= 1e-12


def test_contact_pairs_batch_members_that_differ_equal_their_runs(three_arm):
    """Five members, each replaying its own run: the scenario's, softer walls (set_params wall_K
    and wall_D on every wall), a heavier object, another start and an external wrench. Two lane
    blocks with four lanes, spare lanes with eight."""
    soft = [dict(w, stiffness=4e4, damping=2e3) for w in WALLS]
    q0, _ = three_arm.initial_state()
    start = three_arm.consistent_state(q0[-3:] + (0.002, 0.001, 0.01), (0.01, 0.0, 0.0))
    heavy = three_arm.with_params(m_obj=3.6)
    runs = [_contact_run(three_arm), _contact_run(three_arm, walls=soft), _contact_run(three_arm, system=heavy),
            _contact_run(three_arm, initial=start), _contact_run(three_arm, wrench=(20.0, -10.0, 1.0))]
    assert all(r.success for r in runs)
    assert len({r.q[-1].tobytes() for r in runs}) == 5  # the members differ
    q = np.stack([r.q[0] for r in runs])
    qd = np.stack([r.qd[0] for r in runs])
    wrench = np.zeros((5, 3))
    wrench[4] = (20.0, -10.0, 1.0)
    batch = coopdyn.Stepper(three_arm, grasps="RRR", n=5, initial=(q, qd), wrench=wrench, **CONTACTS)
    batch.set_params({"wall_K": [1e5, 4e4, 1e5, 1e5, 1e5], "wall_D": [5e3, 2e3, 5e3, 5e3, 5e3],
                      "m_obj": [three_arm.param_dict()["m_obj"], three_arm.param_dict()["m_obj"], 3.6] + [
                          three_arm.param_dict()["m_obj"]] * 2})
    assert batch.engine == "simd"
    for k in range(len(runs[0]) - 1):
        assert batch.step(np.stack([r.tau[k] for r in runs])) == 0
        o = batch.observe(["f_contact", "contact_point", "penetration"])
        for m, r in enumerate(runs):
            assert np.array_equal(batch.q[m], r.q[k + 1]) and np.array_equal(batch.qd[m], r.qd[k + 1]), (k, m)
            for name, v in o.items():
                assert np.array_equal(v[m], r.signals[name][k + 1]), (k, m, name)


def test_friction_default_is_the_runs_for_every_member(three_arm):
    """Walls with friction and no v_eps: each member gets the regularisation a run from its start
    (state, external wrench) would choose (coopdyn.environment.run_v_eps), planned at reset, so
    replayed torques give the runs' states bit for bit, single and batched."""
    walls = [{k: v for k, v in w.items() if k != "v_eps"} for w in WALLS]
    q0, _ = three_arm.initial_state()
    start = three_arm.consistent_state(q0[-3:] + (0.002, 0.001, 0.01), (0.01, 0.0, 0.0))
    w = (20.0, -10.0, 1.0)
    runs = [_contact_run(three_arm, walls=walls), _contact_run(three_arm, walls=walls, initial=start),
            _contact_run(three_arm, walls=walls, wrench=w)]
    assert all(r.success for r in runs) and len({r.q[-1].tobytes() for r in runs}) == 3
    v = [environment.run_v_eps(three_arm, "RRR", r.q[0], 1e-3, ww)(0.5, np.array([0.0, 1.0]), np.array(POINTS))
         for r, ww in zip(runs, [(0.0, 0.0, 0.0), (0.0, 0.0, 0.0), w])]
    assert min(v) > 1e-3 and v[2] != v[0]  # the default acts, and depends on the member's start
    contacts = dict(CONTACTS, obstacles=walls)
    wrench = np.zeros((3, 3))
    wrench[2] = w
    # the runs' own starts (the default v_eps is planned from the start a run is given, not from the
    # recorded first sample, which the state recovery rounds differently)
    q00, qd00 = three_arm.initial_state()
    q, qd = np.stack([q00, start[0], q00]), np.stack([qd00, start[1], qd00])
    batch = coopdyn.Stepper(three_arm, grasps="RRR", n=3, initial=(q, qd), wrench=wrench, **contacts)
    single = coopdyn.Stepper(three_arm, grasps="RRR", wrench=w, **contacts)
    for k in range(len(runs[0]) - 1):
        assert batch.step(np.stack([r.tau[k] for r in runs])) == 0 and single.step(runs[2].tau[k]) == 0
        for m, r in enumerate(runs):
            assert np.array_equal(batch.q[m], r.q[k + 1]) and np.array_equal(batch.qd[m], r.qd[k + 1]), (k, m)
        assert np.array_equal(single.q[0], runs[2].q[k + 1]), k
    # two RK4 steps per control period: the run's dt is the stepper's dt, not dt / substeps
    slow = _contact_run(three_arm, walls=walls, control_dt=2e-3, record_every=2)
    held = coopdyn.Stepper(three_arm, grasps="RRR", substeps=2, **contacts)
    assert slow.success and len(slow) > 100
    for k in range(len(slow) - 1):
        assert held.step(slow.tau[k]) == 0
        assert np.array_equal(held.q[0], slow.q[k + 1]) and np.array_equal(held.qd[0], slow.qd[k + 1]), k


def test_obstacle_errors_name_the_argument_and_the_wall_as_runs_do(three_arm):
    bad = [WALLS[0], dict(WALLS[1], normal=[0.0, 0.0])]
    with pytest.raises(StateError) as run_err:
        coopdyn.run(three_arm, duration=0.01, obstacles=bad, contact_points=POINTS)
    with pytest.raises(StateError, match=r"^obstacles\[1\]\.normal: expected a non-zero 2-vector") as e:
        coopdyn.Stepper(three_arm, obstacles=bad, contact_points=POINTS)
    assert str(e.value) == str(run_err.value)
    with pytest.raises(StateError, match=r"obstacles\[0\]\.mu: expected a number >= 0"):
        coopdyn.Stepper(three_arm, obstacles=[dict(WALLS[0], mu=-0.1)], contact_points=POINTS)
    with pytest.raises(StateError, match=r"obstacles\[1\]: no contact point"):
        coopdyn.Stepper(three_arm, obstacles=[dict(WALLS[0], contact_point=[0.35, 0.0]), WALLS[1]])
    with pytest.raises(StateError, match=r"contact_points\[1\]"):
        coopdyn.Stepper(three_arm, obstacles=WALLS, contact_points=[[0.3, 0.0], [0.1]])
    legacy = {"normal": [-1.0, 0.0], "point": [0.61, 0.0], "contact_point": [0.35, 0.0], "stiffness": 1e5,
              "damping": 5e3}
    with pytest.raises(StateError, match=r"^obstacle: the legacy \[obstacle\] table and \[\[obstacles\]\]"):
        coopdyn.Stepper(three_arm, obstacle=legacy, obstacles=WALLS, contact_points=POINTS)
    with pytest.raises(StateError, match=r"argument 'obstacle' \(member 1\): obstacle.stiffness"):
        coopdyn.Stepper(three_arm, n=2, obstacle=[legacy, dict(legacy, stiffness=-1.0)])
    with pytest.raises(StateError, match=r"argument 'obstacle': expected None, one table or 2"):
        coopdyn.Stepper(three_arm, n=2, obstacle=[legacy])
    with pytest.raises(StateError, match=r"argument 'obstacle' \(member 0\): expected a table \(dict\) or None"):
        coopdyn.Stepper(three_arm, n=2, obstacle=["wall", legacy])
    with pytest.raises(StateError, match=r"argument 'obstacle': expected None, a table \(dict\) or a list of 2"):
        coopdyn.Stepper(three_arm, n=2, obstacle="wall")
    with pytest.raises(StateError, match=r"argument 'obstacles': a single table is the legacy \[obstacle\] wall"):
        coopdyn.Stepper(three_arm, obstacles=legacy, obstacle=legacy)
    with pytest.raises(StateError, match=r"argument 'obstacle': one legacy wall per member cannot"):
        coopdyn.Stepper(three_arm, n=2, obstacle=[legacy, None], obstacles=WALLS, contact_points=POINTS)
    with pytest.raises(StateError, match=r"argument 'obstacles': system 'three_arm' has kernels for 6 contact pairs"):
        coopdyn.Stepper(three_arm.with_contacts(6))


def test_legacy_wall_arguments_keep_their_meaning(three_arm):
    """The single [obstacle] table (as obstacles= or obstacle=) and one table per member run on the
    system's own single-wall kernels; a list of n legacy tables in obstacles= keeps its old
    per-member reading (with a FutureWarning) unless obstacle= or contact_points says otherwise."""
    q, qd = _start(three_arm)
    y = float(q[-2])
    walls = [{"normal": [0.0, 1.0], "point": [0.0, y + d], "contact_point": [0.0, 0.0], "stiffness": 5e4,
              "damping": 50.0} for d in (0.01, 0.02)]
    tau = np.full(6, 3.0)
    singles = [coopdyn.Stepper(three_arm, grasps="RRR", initial=(q, qd), obstacles=w) for w in walls]
    by_kw = coopdyn.Stepper(three_arm, grasps="RRR", initial=(q, qd), obstacle=walls[0])
    per_member = coopdyn.Stepper(three_arm, grasps="RRR", n=2, initial=(q, qd), obstacle=walls)
    with pytest.warns(FutureWarning, match="one wall per member"):
        old = coopdyn.Stepper(three_arm, grasps="RRR", n=2, initial=(q, qd), obstacles=walls)
    shared = coopdyn.Stepper(three_arm, grasps="RRR", n=2, initial=(q, qd), obstacles=walls, obstacle=None)
    with pytest.warns(FutureWarning, match="one wall per member"):  # one member: the same old reading
        old1 = coopdyn.Stepper(three_arm, grasps="RRR", initial=(q, qd), obstacles=walls[:1])
    with pytest.warns(FutureWarning, match="one wall per member"):
        no_wall = coopdyn.Stepper(three_arm, grasps="RRR", initial=(q, qd), obstacles=[None])
    assert old1.system is three_arm and no_wall.system is three_arm and old1.contact_pairs is None
    assert singles[0].system is three_arm and old.system is three_arm and singles[0].contact_pairs is None
    assert shared.system.n_pairs == 2 and shared.contact_pairs == ["wall1/point1", "wall2/point1"]
    assert singles[0].observe(["f_contact"])["f_contact"].shape == (1, 2)
    assert shared.observe(["f_contact"])["f_contact"].shape == (2, 2, 2)
    for k in range(10):
        for s in singles + [by_kw, per_member, old, shared, old1, no_wall]:
            s.step(tau)
        f = [s.observe(["f_contact"])["f_contact"][0].copy() for s in singles]
        assert f[0][1] > 0 and f[1][1] > f[0][1], k  # the second wall is deeper
        assert _eq(by_kw.q, singles[0].q) and _eq(old1.q, singles[0].q)
        assert not no_wall.observe(["f_contact"])["f_contact"].any()
        for m in range(2):
            assert _eq(per_member.q[m], singles[m].q[0]) and _eq(old.q[m], singles[m].q[0])
            assert _eq(per_member.observe(["f_contact"])["f_contact"][m], f[m])
        fs = shared.observe(["f_contact"])["f_contact"]  # both walls push every member
        assert np.all(fs[:, :, 1] > 0) and _eq(fs[0], fs[1])
    assert not _eq(shared.q[0], singles[1].q[0])
