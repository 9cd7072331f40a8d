"""Benchmarks of Python in the loop (docs/stepper.md): Stepper.step for one member and for batches, the
fast forward_dynamics, simulate(torques=callback) per step, the Gymnasium environments, and, if
the optional `mujoco` package is installed, MuJoCo's mj_forward / mj_step from Python on a chain
of the same shape (three planar 2-link arms closed through one free object) for comparison.

Derived numbers (printed by tests/bench/conftest.py): us_per_call, us_per_member_step, ...
Assertions check results only, never timings.
"""
import numpy as np
import pytest

import coopdyn

TWIST = (0.05, -0.03, 0.2)
TAU = np.array([1.5, -0.8, 1.2, -0.5, 0.9, -0.3])


@pytest.fixture(scope="module")
def system():
    return coopdyn.load_system().build(["RRR"], batch=True)


@pytest.fixture(scope="module")
def state(system):
    q0, _ = system.initial_state()
    return system.consistent_state(q0[-3:], TWIST)


def _median_us(benchmark, per=1.0):
    """Median seconds per call (pytest-benchmark divides a round by its iterations) in us / per."""
    return benchmark.stats.stats.median / per * 1e6 if benchmark.enabled else None


@pytest.mark.parametrize("with_tau", [True, False], ids=["step(tau)", "step()"])
def test_stepper_one_member(benchmark, system, state, with_tau):
    """sim.step for one member (RRR, substeps=1): a numpy copy of tau (or none) and one ctypes call.
    From rest with zero torque (an equilibrium: the member never fails however long it is timed;
    the kernels' cost does not depend on the state)."""
    sim = coopdyn.Stepper(system, grasps="RRR")
    tau = np.zeros(sim.nt)
    f = (lambda: sim.step(tau)) if with_tau else sim.step
    benchmark.pedantic(f, rounds=200, iterations=200, warmup_rounds=5)
    assert sim.status == ["running"] and np.all(np.isfinite(sim.q))
    if (m := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = m


@pytest.mark.parametrize("members", [8, 256])
def test_stepper_batch(benchmark, system, state, members):
    """sim.step on a batch (SIMD lanes): per call and per member-step."""
    sim = coopdyn.Stepper(system, grasps="RRR", n=members)  # at rest, zero torque: never fails
    tau = np.zeros((members, sim.nt))
    benchmark.pedantic(sim.step, args=(tau,), rounds=50, iterations=20, warmup_rounds=2)
    assert not sim.failed.any()
    if (m := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = m
        benchmark.extra_info["us_per_member_step"] = m / members
        benchmark.extra_info["lanes"] = system.batch_loop("RRR")[1]


@pytest.mark.parametrize("path", ["fast", "checked"])
def test_forward_dynamics_paths(benchmark, system, state, path):
    """system.forward_dynamics: check=False (preallocated ndarray inputs) vs the checked path."""
    q, qd = state
    kw = {"check": False} if path == "fast" else {}
    qdd = benchmark.pedantic(system.forward_dynamics, args=(q, qd, TAU), kwargs=kw, rounds=200, iterations=50)
    assert np.array_equal(qdd, system.forward_dynamics(q, qd, TAU))
    if (m := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = m


def test_callback_simulate(benchmark, system, state):
    """simulate(torques=callback) on the stepper, a joint PD in numpy as the callback, 2 s (the
    torques are clipped to the limits by simulate, as MuJoCo's ctrlrange clips them below)."""
    qh = state[0][:6].copy()

    def pd(t, q, qd):
        return 300.0 * (qh - q[:6]) - 30.0 * qd[:6]

    res = benchmark.pedantic(coopdyn.simulate, args=(system, 2.0, 1e-3), rounds=10, iterations=1, warmup_rounds=1,
                             kwargs={"initial": state, "grasps": "RRR", "torques": pd})
    assert res.success and len(res) == 2001
    if (m := _median_us(benchmark, 2001)) is not None:
        benchmark.extra_info["us_per_step"] = m


def test_callback_simulate_trivial(benchmark, system, state):
    """The same with a callback that returns a constant array: the loop's own cost per step."""
    z = np.zeros(6)
    res = benchmark.pedantic(coopdyn.simulate, args=(system, 2.0, 1e-3), rounds=10, iterations=1, warmup_rounds=1,
                             kwargs={"initial": state, "grasps": "RRR", "torques": lambda t, q, qd: z})
    assert res.success
    if (m := _median_us(benchmark, 2001)) is not None:
        benchmark.extra_info["us_per_step"] = m


@pytest.mark.parametrize("members", [1, 64])
def test_gym_env_step(benchmark, system, members):
    """CooperativeCarry / CooperativeCarryVector.step, residual on the scenario's law (1 ms)."""
    envs = pytest.importorskip("coopdyn.envs")
    if members == 1:
        env = envs.CooperativeCarry("mic_rigid_contact", residual=True, system=system)
        a = np.zeros(env.action_space.shape)
    else:
        env = envs.CooperativeCarryVector(members, "mic_rigid_contact", residual=True, system=system)
        a = np.zeros(env.action_space.shape)
    env.reset(seed=0)
    benchmark.pedantic(env.step, args=(a,), rounds=100, iterations=10)
    if (m := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = m
        benchmark.extra_info["us_per_member_step"] = m / members


# -- MuJoCo for comparison (optional) -------------------------------------------------------------
_ARM = """
<body name="a{i}" pos="{bx} {by} 0" euler="0 0 {th1}">
  <joint name="j{i}1" type="hinge" axis="0 0 1"/>
  <geom type="capsule" fromto="0 0 0 1 0 0" size="0.03" mass="10"/>
  <body pos="1 0 0" euler="0 0 {th2}">
    <joint name="j{i}2" type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size="0.03" mass="8"/>
    <site name="ee{i}" pos="1 0 0"/>
  </body>
</body>"""


def _mujoco_model(system, integrator):
    """Three planar 2-link arms (the three_arm system's bases, lengths, masses, start angles) and
    the free planar object, the end-effectors welded to the grasp points by connect constraints;
    contacts off (the chain has none), `integrator` Euler (MuJoCo's default) or RK4 (as ours)."""
    mujoco = pytest.importorskip("mujoco")
    q0, _ = system.initial_state()
    P = system.param_dict()
    arms = "".join(_ARM.format(i=i + 1, bx=P[f"arm{i + 1}.base_x"], by=P[f"arm{i + 1}.base_y"],
                               th1=np.degrees(q0[2 * i]), th2=np.degrees(q0[2 * i + 1])) for i in range(3))
    x, y, phi = q0[-3:]
    grasps = "".join(f'<site name="g{i + 1}" pos="{P[f"arm{i + 1}.grasp_x"]} {P[f"arm{i + 1}.grasp_y"]} 0"/>'
                     for i in range(3))
    xml = f"""<mujoco><option timestep="0.001" gravity="0 0 0" integrator="{integrator}">
      <flag contact="disable"/></option>
    <compiler angle="degree"/>
    <worldbody>{arms}
      <body name="obj" pos="{x} {y} 0" euler="0 0 {np.degrees(phi)}">
        <joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="hinge" axis="0 0 1"/>
        <geom type="box" size="0.3 0.2 0.02" mass="3"/>{grasps}
      </body></worldbody>
    <equality>{''.join(f'<connect site1="ee{i + 1}" site2="g{i + 1}"/>' for i in range(3))}</equality>
    <actuator>{''.join(f'<motor joint="j{i + 1}{j + 1}" ctrllimited="true" ctrlrange="-100 100"/>'
                       for i in range(3) for j in range(2))}</actuator></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    return mujoco, m, mujoco.MjData(m)


@pytest.mark.parametrize("integrator", ["Euler", "RK4"])
@pytest.mark.parametrize("what", ["mj_forward", "mj_step", "mj_step_python_controller"])
def test_mujoco_reference(benchmark, system, what, integrator):
    mujoco, m, d = _mujoco_model(system, integrator)
    mujoco.mj_forward(m, d)
    if what == "mj_forward":
        benchmark.pedantic(mujoco.mj_forward, args=(m, d), rounds=200, iterations=50)
    elif what == "mj_step":
        benchmark.pedantic(mujoco.mj_step, args=(m, d), rounds=200, iterations=50)
    else:
        qh = d.qpos[:6].copy()

        def step():
            d.ctrl[:] = 300.0 * (qh - d.qpos[:6]) - 30.0 * d.qvel[:6]  # clipped by ctrlrange
            mujoco.mj_step(m, d)
        benchmark.pedantic(step, rounds=200, iterations=50)
    assert np.all(np.isfinite(d.qpos))
    if (med := _median_us(benchmark)) is not None:
        benchmark.extra_info["us_per_call"] = med
