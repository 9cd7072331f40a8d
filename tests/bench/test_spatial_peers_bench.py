"""The spatial benchmark: coopdyn, MuJoCo and Pinocchio on two Franka Pandas
rigidly welded to a 3 kg box (tests/bench/spatial_peers.py builds the peers; coopdyn's system file
runtime/systems/two_panda_box.toml is the same scene), gravity on, dt = 1 ms. The goal for
coopdyn's RK4 step: at most MuJoCo's Euler mj_step and at most 0.3x its RK4 mj_step.

Timed (only under --benchmark-enable, as tests/bench/test_stepper_bench.py; skipped without the
optional `mujoco` package):

- mj_step, Euler and RK4: 100 steps of the torque-free fall from the assembled configuration at
  rest (0.1 s, before the first joint limit, at 0.21 s), per step; the reset to the keyframe is
  inside the timed call (one per 100 steps);
- mujoco.rollout, 64 trajectories x 2000 steps, 2 threads, zero controls, per trajectory-step;
- pin.constraintDynamics with the two 6-D rigid constraints, per call, at assembly at rest;
- coopdyn.simulate of two_panda_box, rigid welds (RR: Newton state recovery in every RK4 stage),
  every step recorded (record_every=1), per step with the call's set-up included: 0.5 s with the
  default joint PD holding the assembly, and 0.2 s of the torque-free fall (kp = kd = 0; the fall
  cannot go on past 0.27 s in RR, see `COOPDYN_FREE_SECONDS`);
- system.forward_dynamics(q, qd, check=False) (the exact KKT acceleration), per call, at assembly
  at rest, checked against pin.constraintDynamics.

Not timed: the largest weld opening of MuJoCo over the first 0.5 s of the torque-free fall (and
before its first joint limit), and Pinocchio's constraint residual over the same fall integrated by
semi-implicit Euler; coopdyn's over its torque-free fall (kp = kd = 0) until it stops, measured by
its own `constraint_residual` and by Pinocchio's kinematics, beside MuJoCo's over the same time;
printed after the tables when timing is enabled, with coopdyn's ratios to the peers.

Derived numbers (printed by tests/bench/conftest.py): us_per_step, us_per_trajectory_step,
us_per_call. Assertions check results only, never timings.
"""
import warnings

import numpy as np
import pytest

import coopdyn

mujoco = pytest.importorskip("mujoco")
pin = pytest.importorskip("pinocchio")

from bench import spatial_peers as sp  # noqa: E402
from coopdyn.model.spatial.urdf import LockedJointWarning  # noqa: E402

FALL_STEPS = 100            # 0.1 s: no joint limit is reached (the first one is at 0.21 s)
ROLLOUT = (64, 2000)        # trajectories, steps
ROLLOUT_THREADS = 2
COOPDYN_SECONDS = 0.5       # the simulate call timed with the default joint PD
# The torque-free fall in RR: arm l's six recovered joints (all but panda_joint5) lose rank at
# 0.274 s (smallest QR pivot 1.4e-4 < sing_tol 1e-3; with a smaller sing_tol Newton's method fails in
# the same step), so the timed free fall is 0.2 s and the weld residual is taken until the run stops.
COOPDYN_FREE_SECONDS = 0.2
# coopdyn's medians in us by name, and the peers', for the ratios printed after the tables.
_MEDIANS = {}


def _median_us(benchmark, per=1.0):
    """Median seconds per call (pytest-benchmark divides a round by its iterations) in us / per."""
    return benchmark.stats.stats.median / per * 1e6 if benchmark.enabled else None


def _timing_enabled(config):
    return config.getoption("benchmark_enable") or not config.getoption("benchmark_disable")


@pytest.mark.parametrize("integrator", ["Euler", "RK4"])
def test_mj_step(benchmark, integrator):
    m, d = sp.two_panda_box_mujoco(integrator)
    key = m.key("assembled").id

    def fall():
        mujoco.mj_resetDataKeyframe(m, d, key)
        for _ in range(FALL_STEPS):
            mujoco.mj_step(m, d)
    benchmark.pedantic(fall, rounds=100, iterations=1, warmup_rounds=3)
    assert np.all(np.isfinite(d.qpos))
    assert not np.any(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT)
    assert d.qpos[2 * 7 + 2] < sp.BOX_CENTRE[2]  # the box fell
    if (med := _median_us(benchmark, FALL_STEPS)) is not None:
        benchmark.extra_info["us_per_step"] = med
        _MEDIANS[f"mj_step {integrator}"] = med


def test_mujoco_rollout(benchmark):
    """mujoco.rollout of the Euler scene: 64 copies of the assembled state at rest, 2000 steps each
    (2 s of the fall, joint limits reached), zero controls, 2 threads; outputs preallocated."""
    from mujoco import rollout
    m, d = sp.two_panda_box_mujoco("Euler")
    nbatch, nstep = ROLLOUT
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    x0 = np.zeros(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, x0, spec)
    initial = np.tile(x0, (nbatch, 1))
    control = np.zeros((nbatch, nstep, m.nu))
    state = np.zeros((nbatch, nstep, x0.size))
    datas = [mujoco.MjData(m) for _ in range(ROLLOUT_THREADS)]
    benchmark.pedantic(rollout.rollout, args=(m, datas, initial, control),
                       kwargs={"nstep": nstep, "state": state}, rounds=3, iterations=1, warmup_rounds=1)
    assert np.all(np.isfinite(state))
    # every trajectory is the same fall: rollout's threads agree with each other
    assert np.array_equal(state[0, -1], state[-1, -1])
    if (med := _median_us(benchmark, nbatch * nstep)) is not None:
        benchmark.extra_info["us_per_trajectory_step"] = med


def test_pinocchio_constraint_dynamics(benchmark):
    S = sp.PinocchioScene()
    v = np.zeros(S.model.nv)
    tau = np.zeros(S.model.nv)
    a = benchmark.pedantic(S.acceleration, args=(S.q0, v, tau), rounds=200, iterations=50, warmup_rounds=5)
    assert np.all(np.isfinite(a)) and a[2 * 7 + 2] < 0  # the box accelerates down
    if (med := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = med
        _MEDIANS["pin.constraintDynamics"] = med


class _PrintOpenings:
    """Prints the weld openings after the benchmark tables (a plugin registered by the test)."""

    def __init__(self, lines):
        self.lines = lines

    def pytest_terminal_summary(self, terminalreporter):
        terminalreporter.write_sep("-", "weld openings in a torque-free fall (not timed)")
        for line in self.lines:
            terminalreporter.write_line(line)


def test_weld_openings(benchmark, request):
    """The weld openings (not timed: the benchmark fixture, one round, only makes --benchmark-only,
    as `make bench` runs, keep this test)."""
    r = benchmark.pedantic(sp.weld_openings, rounds=1, iterations=1)
    for name, v in r.items():
        assert np.isfinite(v["position"]) and v["position"] > 0, name
        assert np.isfinite(v["angle"]) and v["angle"] > 0, name
    for name in ("mujoco_euler", "mujoco_rk4"):
        assert r[name]["position_before_limit"] <= r[name]["position"]
    if _timing_enabled(request.config):
        request.config.pluginmanager.register(_PrintOpenings(sp.format_openings(r)), "spatial_peers_openings")


# -- coopdyn on the same scene -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def system():
    with warnings.catch_warnings():  # the Panda's finger joints locked at zero, as in the peers' scene
        warnings.simplefilter("ignore", LockedJointWarning)
        return coopdyn.load_system("two_panda_box")


def _pin_q(q):
    """coopdyn's q (joints, x y z, qw qx qy qz) as the Pinocchio scene's (joints, x y z, qx qy qz qw)."""
    return np.r_[q[:14], q[14:17], q[18:21], q[17]]


class _PrintLines:
    """Prints a titled block after the benchmark tables; ``lines`` is called then (a plugin)."""

    def __init__(self, title, lines):
        self.title, self.lines = title, lines

    def pytest_terminal_summary(self, terminalreporter):
        lines = self.lines()
        if lines:
            terminalreporter.write_sep("-", self.title)
            for line in lines:
                terminalreporter.write_line(line)


def _ratio_lines():
    m = _MEDIANS
    pairs = [(f"coopdyn RK4 step ({k[len('simulate '):]})", k, peer) for k in sorted(m) if k.startswith("simulate ")
             for peer in ("mj_step Euler", "mj_step RK4")]
    pairs.append(("coopdyn forward_dynamics", "forward_dynamics", "pin.constraintDynamics"))
    return [f"{name} / {peer}: {m[k] / m[peer]:.3g} ({m[k]:.4g} us / {m[peer]:.4g} us)"
            for name, k, peer in pairs if k in m and peer in m]


def _register_ratios(config):
    if not config.pluginmanager.has_plugin("spatial_coopdyn_ratios"):
        config.pluginmanager.register(_PrintLines("coopdyn against the peers (medians of this run)", _ratio_lines),
                                      "spatial_coopdyn_ratios")


def test_coopdyn_scene_is_the_peers(system):
    """two_panda_box.toml's initial state is the peers' assembled configuration, at rest, and its box
    has the peers' mass and inertia."""
    q0, qd0 = system.initial_state()
    qa = sp.assembled_configuration()
    np.testing.assert_allclose(q0[:14], np.r_[qa["l"], qa["r"]], rtol=0, atol=1e-9)
    np.testing.assert_allclose(q0[14:], np.r_[sp.BOX_CENTRE, 1.0, 0.0, 0.0, 0.0], rtol=0, atol=1e-12)
    assert np.all(qd0 == 0)
    par = system.param_dict()
    assert par["m_obj"] == sp.BOX_MASS
    np.testing.assert_allclose([par["I_obj.xx"], par["I_obj.yy"], par["I_obj.zz"]], sp.box_inertia(), rtol=1e-12)
    assert (par["gravity_x"], par["gravity_y"], par["gravity_z"]) == sp.GRAVITY
    S = sp.PinocchioScene()
    assert max(S.residual(_pin_q(q0))) < 1e-9  # the welds closed in the peers' kinematics too


@pytest.mark.parametrize("variant", ["pd", "free"])
def test_coopdyn_simulate(benchmark, request, system, variant):
    """coopdyn.simulate, RR, dt = 1 ms, every step recorded: per RK4 step (with the state recovery
    and the outputs kernel at every step, and the call's set-up: initial state, checks, result).
    "pd": the default joint PD holding the assembly for 0.5 s; "free": kp = kd = 0, 0.2 s of the fall."""
    seconds = COOPDYN_SECONDS if variant == "pd" else COOPDYN_FREE_SECONDS
    gains = {} if variant == "pd" else {"kp": 0.0, "kd": 0.0, "tau_bias": 0.0}
    n = int(round(seconds / sp.DT))

    def run():
        return coopdyn.simulate(system, duration=seconds, dt=sp.DT, record_every=1, **gains)
    r = benchmark.pedantic(run, rounds=30 if variant == "pd" else 60, iterations=1, warmup_rounds=2)
    assert r.success and r.t.shape == (n + 1,) and r.t[-1] == pytest.approx(seconds)
    assert np.all(np.isfinite(r.q)) and r.constraint_residual.max() < 1e-9
    drop = sp.BOX_CENTRE[2] - r.q[-1, 16]
    if variant == "pd":
        assert abs(drop) < 0.05  # held: the default PD on top of the holding torques
    else:
        # falling: the collapsing arms pull it down at about g (0.21 m in 0.2 s; free fall 0.196 m)
        assert drop > 0.25 * 9.81 * seconds ** 2
    if (med := _median_us(benchmark, n)) is not None:
        benchmark.extra_info["us_per_step"] = med
        _MEDIANS[f"simulate {variant}"] = med
        _register_ratios(request.config)


def test_coopdyn_forward_dynamics(benchmark, request, system):
    """system.forward_dynamics(q, qd, check=False) at assembly at rest, zero torques: the exact KKT
    acceleration, equal to pin.constraintDynamics' on the same scene."""
    q0, qd0 = system.initial_state()
    a = benchmark.pedantic(system.forward_dynamics, args=(q0, qd0), kwargs={"check": False},
                           rounds=200, iterations=50, warmup_rounds=5)
    S = sp.PinocchioScene()
    a_pin = S.acceleration(_pin_q(q0), np.zeros(S.model.nv), np.zeros(S.model.nv))
    # at rest, the box world aligned: Pinocchio's local spatial acceleration is coopdyn's (a, alpha)
    np.testing.assert_allclose(a, a_pin, rtol=0, atol=1e-8 * np.max(np.abs(a_pin)))
    if (med := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = med
        _MEDIANS["forward_dynamics"] = med
        _register_ratios(request.config)


def test_coopdyn_weld_residual(benchmark, request, system):
    """Torque-free fall (kp = kd = 0, gravity on) for up to `sp.FALL_SECONDS`: coopdyn's
    constraint_residual, the welds' opening in Pinocchio's kinematics of coopdyn's q, and MuJoCo's
    and Pinocchio's (semi-implicit Euler) openings over the same time (the run stops early, see
    `COOPDYN_FREE_SECONDS`). Not timed: the benchmark fixture (one round) only keeps the test under
    --benchmark-only."""
    r = benchmark.pedantic(coopdyn.simulate, args=(system,), rounds=1, iterations=1,
                           kwargs={"duration": sp.FALL_SECONDS, "dt": sp.DT, "record_every": 1, "kp": 0.0, "tau_bias": 0.0,
                                   "kd": 0.0, "raise_on_failure": False})
    t_end = float(r.t[-1])
    assert t_end >= COOPDYN_FREE_SECONDS  # the timed free fall stays inside the run
    res = float(r.constraint_residual.max())
    S = sp.PinocchioScene()
    openings = np.array([S.residual(_pin_q(q)) for q in r.q])
    pos, ang = openings.max(axis=0)
    assert np.isfinite(res) and res < 1e-9
    assert pos < 1e-9 and ang < 1e-9
    if _timing_enabled(request.config):
        steps = int(round(t_end / sp.DT))
        ran = f"the whole {sp.FALL_SECONDS:g} s" if r.success else r.message
        lines = [f"coopdyn RK4, RR: {ran}",
                 f"coopdyn RK4, RR, over {t_end:g} s ({steps} steps): constraint_residual max {res:.3g} (m or rad); "
                 f"welds in Pinocchio's kinematics {pos:.3g} m, {ang:.3g} rad"]
        for integ in ("Euler", "RK4"):
            mj = sp.mujoco_fall(integ, t_end)
            lim = "none" if mj["first_limit"] is None else f"{mj['first_limit']:.3f} s"
            lines.append(f"mujoco_{integ.lower()} over the same {t_end:g} s: {mj['position']:.3g} m, "
                         f"{mj['angle']:.3g} rad (first joint limit {lim}; before it "
                         f"{mj['position_before_limit']:.3g} m, {mj['angle_before_limit']:.3g} rad)")
        p_pin, a_pin = S.fall(t_end)
        lines.append(f"pinocchio_semi_implicit_euler over the same {t_end:g} s: {p_pin:.3g} m, {a_pin:.3g} rad")
        request.config.pluginmanager.register(
            _PrintLines("coopdyn's weld residual in the torque-free fall (not timed)", lambda: lines),
            "spatial_coopdyn_residual")
