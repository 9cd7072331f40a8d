"""Benchmarks of control laws on the law API (docs/laws.md): us per step of a 40 s controlled run with
each built-in law and with a user's law file (a PD law with an integral state and a signal),
single run and SIMD batch (64 members, 2 threads); the user law's generate+compile time into an
empty cache. Assertions check results only, never timings."""
import textwrap
from pathlib import Path

import numpy as np
import pytest

import coopdyn

PD_LAW = textwrap.dedent('''
    import casadi as ca
    PARAMS = {"Kp": 3000.0, "Kd": 600.0}
    STATES = {"integral": 3}
    SIGNALS = {"wrench_cmd": 3}

    def control(c):
        e = c.pose_des - c.pose
        F = c.p["Kp"] * e + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o - c.F_c
        f = c.grasp_map_pinv @ F + c.E @ c.t_des
        tau = c.jacobian_transpose_times(f) + ca.vertcat(*[c.C[i] for i in range(c.n_arms)])
        return {"tau": tau, "states": {"integral": c.states["integral"] + e * c.dt}, "signals": {"wrench_cmd": F}}
''')
N_STEPS = 40000


def _median(benchmark):
    return benchmark.stats.stats.median if benchmark.enabled else None


@pytest.fixture(scope="module")
def pd_law(tmp_path_factory):
    p = tmp_path_factory.mktemp("law") / "pd_law.py"
    p.write_text(PD_LAW)
    return p


@pytest.mark.parametrize("law", ["mic", "aoc", "oic", "pd_law.py"])
def test_controlled_run_per_law(benchmark, law, pd_law):
    """mic_flexible_contact (40 s, 1 kHz, metrics only) with each law: us per step."""
    system = coopdyn.load_system()
    ctrl = str(pd_law) if law.endswith(".py") else law
    lw = coopdyn.load_law(ctrl, system)  # generated and compiled here, not in the timing
    r = benchmark(coopdyn.run_scenario, "mic_flexible_contact", system=system, controller=ctrl, store=False)
    assert r.success and np.isfinite(r.metrics["pos_err_max"]) and r.metrics["contact_force_peak"] > 50.0
    benchmark.extra_info.update(law=law, n_instructions_law=lw.entry["kernel"]["n_instructions"], n_steps=N_STEPS)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_step"] = m / N_STEPS * 1e6


@pytest.mark.parametrize("law", ["mic", "pd_law.py"])
def test_simd_batch_per_law(benchmark, law, pd_law):
    """64 members of mic_flexible_contact (10 s, Kp 1000..4000), metrics only, 2 threads:
    us per trajectory-step."""
    if benchmark.disabled:
        pytest.skip("slow timing benchmark: runs only with --benchmark-enable (make bench)")
    system = coopdyn.load_system()
    ctrl = str(pd_law) if law.endswith(".py") else law
    coopdyn.load_law(ctrl, system)
    kps = np.linspace(1000.0, 4000.0, 64)
    b = benchmark.pedantic(coopdyn.rollout, args=("mic_flexible_contact",),
                           kwargs=dict(system=system, params={"Kp": kps}, threads=2,
                                       overrides={"duration": 10.0, "controller": ctrl}), rounds=3, iterations=1)
    assert b.metrics["success"].all()
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_traj_step"] = m / (64 * 10000) * 1e6


def test_user_law_generation(benchmark, pd_law, monkeypatch, tmp_path_factory):
    """Generating and compiling a user's law (both libraries) for three_arm into an empty cache."""
    system = coopdyn.load_system()

    def setup():
        monkeypatch.setenv("COOPDYN_CACHE_DIR", str(tmp_path_factory.mktemp("cache")))
        system._shared.pop("laws", None)
        return (), {}

    def load():
        law = coopdyn.load_law(pd_law, system)
        law.c_law(batch=True)
        return law

    law = benchmark.pedantic(load, setup=setup, rounds=1, iterations=1)
    assert law.params == ("Kp", "Kd")
    system._shared.pop("laws", None)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_generation"] = m * 1e6


EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "laws"


def test_example_hybrid_law_single_run(benchmark):
    """The shipped hybrid position/force law on its scenario (40 s, 1 kHz, metrics only): us per step."""
    system = coopdyn.load_system()
    law = coopdyn.load_law(EXAMPLE / "hybrid_force.py", system)
    r = benchmark(coopdyn.run_scenario, EXAMPLE / "hybrid_wall.toml", system=system, store=False)
    assert r.success and r.metrics["contact_force_steady"] == pytest.approx(50.0, abs=0.05)
    benchmark.extra_info.update(n_instructions_law=law.entry["kernel"]["n_instructions"], n_steps=N_STEPS)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_step"] = m / N_STEPS * 1e6


def test_example_hybrid_law_simd_batch(benchmark):
    """64 members of the hybrid law's scenario (F_des 20..80 N), metrics only, 2 threads, 40 s:
    us per trajectory-step."""
    if benchmark.disabled:
        pytest.skip("slow timing benchmark: runs only with --benchmark-enable (make bench)")
    system = coopdyn.load_system()
    b = benchmark.pedantic(coopdyn.rollout, args=(EXAMPLE / "hybrid_wall.toml",),
                           kwargs=dict(system=system, params={"F_des": np.linspace(20.0, 80.0, 64)}, threads=2),
                           rounds=2, iterations=1)
    assert b.metrics["success"].all()
    assert np.allclose(b.metrics["contact_force_steady"], np.linspace(20.0, 80.0, 64), atol=0.1)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_traj_step"] = m / (64 * N_STEPS) * 1e6
