"""The peers' side of the spatial benchmark: MuJoCo and Pinocchio on two
Franka Pandas rigidly welded to a 3 kg box (tests/bench/spatial_peers.py builds both), gravity on,
dt = 1 ms. coopdyn's own RK4 step on the same scene is to be set beside these (the issue's goal: at
most MuJoCo's Euler mj_step and at most 0.3x its RK4 mj_step).

Timed (only under --benchmark-enable, as tests/bench/test_stepper_bench.py; skipped without the
optional `mujoco` package):

- mj_step, Euler and RK4: 100 steps of the torque-free fall from the assembled configuration at
  rest (0.1 s, before the first joint limit, at 0.21 s), per step; the reset to the keyframe is
  inside the timed call (one per 100 steps);
- mujoco.rollout, 64 trajectories x 2000 steps, 2 threads, zero controls, per trajectory-step;
- pin.constraintDynamics with the two 6-D rigid constraints, per call, at assembly at rest.

Not timed: the largest weld opening of MuJoCo over the first 0.5 s of the torque-free fall (and
before its first joint limit), and Pinocchio's constraint residual over the same fall integrated by
semi-implicit Euler, printed after the tables when timing is enabled.

Derived numbers (printed by tests/bench/conftest.py): us_per_step, us_per_trajectory_step,
us_per_call. Assertions check results only, never timings.
"""
import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")
pin = pytest.importorskip("pinocchio")

from bench import spatial_peers as sp  # noqa: E402

FALL_STEPS = 100            # 0.1 s: no joint limit is reached (the first one is at 0.21 s)
ROLLOUT = (64, 2000)        # trajectories, steps
ROLLOUT_THREADS = 2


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


class _PrintOpenings:
    """Prints the weld openings after the benchmark tables (a plugin registered by the test)."""

    def __init__(self, lines):
        self.lines = lines

    def pytest_terminal_summary(self, terminalreporter):
        terminalreporter.write_sep("-", "weld openings in a torque-free fall (not timed)")
        for line in self.lines:
            terminalreporter.write_line(line)


def test_weld_openings(request):
    r = sp.weld_openings()
    for name, v in r.items():
        assert np.isfinite(v["position"]) and v["position"] > 0, name
        assert np.isfinite(v["angle"]) and v["angle"] > 0, name
    for name in ("mujoco_euler", "mujoco_rk4"):
        assert r[name]["position_before_limit"] <= r[name]["position"]
    if _timing_enabled(request.config):
        request.config.pluginmanager.register(_PrintOpenings(sp.format_openings(r)), "spatial_peers_openings")
