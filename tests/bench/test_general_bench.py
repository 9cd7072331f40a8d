"""Benchmarks of general arms: for three_arm (the paper), three_arm_3r (redundant
3-link arms) and two_arm_weld (welded 3-link arms): operation counts of the RHS and of one RK4
step (manifest), us per RK4 step of the compiled joint-PD loop, and us per trajectory-step of a
SIMD batch of MIC runs. Assertions check results only, never timings."""
import numpy as np
import pytest

import coopdyn

SYSTEMS = {"three_arm": ("RRR", "mic_rigid_contact"), "three_arm_3r": ("RRR", "mic_3r_contact"),
           "two_arm_weld": ("RR", "mic_weld_carry")}
DURATION, DT = 10.0, 1e-3
N_STEPS = int(round(DURATION / DT))


def _median(benchmark):
    return benchmark.stats.stats.median if benchmark.enabled else None


def _ops(system, mode):
    by = {k["name"]: k["n_instructions"] for k in system.manifest["kernels"]}
    pre = f"{system._kname}_{mode}"
    return {"n_instructions_rhs": by[f"{pre}_rhs"], "n_instructions_step": by[f"{pre}_step"],
            "n_instructions_state": by[f"{pre}_state"]}


@pytest.mark.parametrize("name", sorted(SYSTEMS))
def test_rk4_step_general(benchmark, name):
    """The compiled joint-PD loop (state recovery, PD, one RK4 step per step), 10 s, 2 samples kept."""
    system = coopdyn.load_system(name)
    mode = SYSTEMS[name][0]
    q0, _ = system.initial_state()
    state = system.consistent_state(q0[-3:], (0.02, -0.01, 0.05))
    system.kernels(mode)

    def run():
        return coopdyn.simulate(system, DURATION, DT, initial=state, grasps=mode, record_every=N_STEPS,
                                kp=50.0, kd=5.0)

    r = benchmark(run)
    assert r.success and r.constraint_residual.max() < 1e-9
    benchmark.extra_info.update(_ops(system, mode), n_steps=N_STEPS)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_step"] = m / N_STEPS * 1e6


@pytest.mark.parametrize("name", sorted(SYSTEMS))
def test_simd_batch_mic_general(benchmark, name):
    """64 members of the system's MIC scenario (10 s, Kp 300..3000), metrics only, SIMD engine,
    2 threads: us per trajectory-step."""
    if benchmark.disabled:
        pytest.skip("slow timing benchmark: runs only with --benchmark-enable (make bench)")
    system = coopdyn.load_system(name)
    scenario = SYSTEMS[name][1]
    members = 64
    kps = np.geomspace(300.0, 3000.0, members)
    b = benchmark.pedantic(coopdyn.rollout, args=(scenario,),
                           kwargs=dict(system=system, params={"Kp": kps}, threads=2, engine="simd",
                                       overrides={"duration": DURATION}), rounds=3, iterations=1)
    assert b.metrics["success"].all() and len(b) == members
    benchmark.extra_info.update(_ops(system, SYSTEMS[name][0]))
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_trajectory_step"] = m / (members * (N_STEPS + 1)) * 1e6
