"""Benchmarks (pytest-benchmark): compiled RHS cost, Python call overhead, compiled RK4 loop,
closed-loop controlled runs (controller, contact and saturation in the compiled loop) and their
Python-side setup, first-use compile and code generation. `make bench` runs them with timing and
prints the derived per-call numbers (extra_info keys us_per_*, tests/bench/conftest.py); under
plain `pytest` (--benchmark-disable) each benchmarked call runs once, and the compile/generate
ones are skipped.

Assertions check results only, never timings.
"""
import ctypes
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn import build, stamp

_dp = ctypes.POINTER(ctypes.c_double)
N_REP = 20000
DURATION, DT = 40.0, 1e-3
N_STEPS = int(round(DURATION / DT))
TWIST = (0.05, -0.03, 0.2)
TAU = np.array([1.5, -0.8, 1.2, -0.5, 0.9, -0.3])
MAIN = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def system():
    return coopdyn.load_system()


@pytest.fixture(scope="module")
def state(system):
    q0, _ = system.initial_state()
    return system.consistent_state(q0[-3:], TWIST)


def _ops(system, *suffixes, mode=None):
    """n_instructions from the manifest, keyed by kernel name, for <sys>[_<mode>]_<suffix>."""
    pre = system._kname + (f"_{mode}" if mode else "")
    want = {f"{pre}_{s}" for s in suffixes}
    kernels = system.manifest["kernels"] + [e["kernel"] for e in system.manifest["laws"].values()]
    return {f"n_instructions[{k['name']}]": k["n_instructions"] for k in kernels
            if k["name"] in want or k["name"] in {f"{pre}_law_{s}" for s in suffixes}}


def _median(benchmark):
    return benchmark.stats.stats.median if benchmark.enabled else None


def _skip_unless_benchmarking(benchmark):
    if benchmark.disabled:
        pytest.skip("slow timing benchmark: runs only with --benchmark-enable (make bench)")


@pytest.mark.parametrize("mode", ["RRR", "RFR", "FFF"])
def test_rhs_kernel(benchmark, system, state, mode):
    """One reduced-RHS evaluation in C, timed as N_REP back-to-back calls inside C."""
    ks = system._mode_kernels(mode)
    f = getattr(ks["_lib"], f"{system._kname}_{mode}_repeat_rhs")
    f.restype = None
    f.argtypes = [_dp, _dp, _dp, _dp, ctypes.c_longlong, _dp]
    y0 = np.ascontiguousarray(system.to_minimal(*state, mode))
    w = np.zeros(3)
    p = np.ascontiguousarray(system.params)
    ydot = np.full(y0.size, np.nan)
    P = lambda a: a.ctypes.data_as(_dp)  # noqa: E731
    args = (P(y0), P(TAU), P(w), P(p))

    ref = ks["rhs"](y0, TAU, w, p)[0]
    f(*args, 1, P(ydot))
    assert np.all(np.isfinite(ydot))
    np.testing.assert_allclose(ydot, ref, rtol=0, atol=1e-9)
    assert np.abs(ref[y0.size // 2:]).max() > 0  # a nontrivial evaluation point

    ydot[:] = np.nan
    benchmark(f, *args, N_REP, P(ydot))
    # the state drifts by <= 1e-12 * ydot per call, so the last ydot stays close to the first
    assert np.all(np.isfinite(ydot))
    np.testing.assert_allclose(ydot, ref, rtol=1e-6, atol=1e-6)
    benchmark.extra_info.update(_ops(system, "rhs", mode=mode), n_rep=N_REP, nz=y0.size // 2)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_rhs_median"] = m / N_REP * 1e6


def test_python_call(benchmark, system, state):
    """system.forward_dynamics through ctypes: Python overhead plus one fd kernel call."""
    q, qd = state
    qdd = benchmark(system.forward_dynamics, q, qd, TAU)
    assert qdd.shape == (system.nq,) and np.all(np.isfinite(qdd))
    # rigid grasps hold at acceleration level: A qdd + Adot qd = 0
    _, A, Adq = system.constraints(q, qd)
    assert np.abs(A @ qdd + Adq).max() < 1e-9
    # and the object accelerations agree with the reduced RHS kernel
    y = system.to_minimal(q, qd, "RRR")
    zdd = system._mode_kernels("RRR")["rhs"](y, TAU, np.zeros(3), system.params)[0][3:]
    np.testing.assert_allclose(qdd[-3:], zdd, rtol=0, atol=1e-9)
    benchmark.extra_info.update(_ops(system, "fd", mode="RRR"))


@pytest.mark.parametrize("record_every", [N_STEPS, 1], ids=["record_2", "record_all"])
@pytest.mark.parametrize("mode", ["RRR", "FFF"])
def test_rk4_step_in_loop(benchmark, system, state, mode, record_every):
    """The compiled time loop: state recovery, joint PD and one RK4 step per step."""
    def run(every):
        return coopdyn.simulate(system, duration=DURATION, dt=DT, initial=state, grasps=mode,
                                record_every=every)

    res = benchmark(run, record_every)
    assert res.success, res.message
    assert len(res.t) == (2 if record_every == N_STEPS else N_STEPS + 1)
    assert res.t[-1] == pytest.approx(DURATION)
    assert np.all(np.isfinite(res.q)) and np.all(np.isfinite(res.qd))
    assert res.constraint_residual.max() < 1e-9
    # recording must not change the trajectory: same final state with the other record_every
    other = run(1 if record_every != 1 else N_STEPS)
    np.testing.assert_allclose(res.q[-1], other.q[-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.qd[-1], other.qd[-1], rtol=0, atol=1e-12)
    benchmark.extra_info.update(_ops(system, "state", "step", "outputs", mode=mode),
                                n_steps=N_STEPS, n_records=len(res.t))
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_step"] = m / N_STEPS * 1e6


CONTROLLED = ["mic_flexible_contact", "mic_rigid_contact", "aoc_flexible_contact", "oic_flexible_contact"]


@pytest.mark.parametrize("record_every, metrics", [(1, True), (N_STEPS, True), (N_STEPS, False)],
                         ids=["record_all", "record_2", "record_2_no_metrics"])
@pytest.mark.parametrize("scenario", CONTROLLED)
def test_controlled_run(benchmark, system, scenario, record_every, metrics):
    """A bundled 40 s scenario through coopdyn.run_scenario: the compiled closed loop (controller at
    1 kHz, penalty wall, saturation, RK4) plus the Python-side setup (scenario file, parameter
    checks, check_path: see test_run_setup_overhead) and unpacking of the recorded rows. Metrics
    accumulate at every control period (a record row per step) unless metrics=False."""
    sc = coopdyn.load_scenario(scenario)
    controller, mode = sc["controller"], system.mode(sc.get("grasps"))
    duration, dt = float(sc["duration"]), float(sc.get("dt", 1e-3))
    n_steps = int(round(duration / dt))
    assert n_steps == N_STEPS  # the per-step number below divides by 40000 steps

    def run(every):
        return coopdyn.run_scenario(scenario, system=system, record_every=every, raise_on_failure=False,
                                    metrics=metrics)

    res = benchmark(run, record_every)
    assert res.success, res.message
    assert res.attrs["controller"] == controller and res.attrs["grasps"] == mode
    assert len(res.t) == (2 if record_every == N_STEPS else N_STEPS + 1)
    assert res.t[0] == 0.0 and res.t[-1] == pytest.approx(duration)
    for name, v in res.signals.items():
        assert name == "internal_meas" or np.all(np.isfinite(v)), f"signal {name} has non-finite values"
    lim = system.torque_limits
    sat = np.asarray(res.attrs["saturation_time"])
    assert sat.shape == lim.shape and np.all(sat >= 0) and np.all(sat <= duration)
    # the applied torque is the command clipped at each joint's limit, never beyond it
    assert np.all(np.abs(res.tau) <= lim)
    np.testing.assert_array_equal(res.tau, np.clip(res.tau_cmd, -lim, lim))
    np.testing.assert_array_equal(res.saturated.astype(bool), np.abs(res.tau_cmd) > lim)
    if record_every == 1:  # every control period recorded: the flags add up to the saturated time
        ctrl_dt = res.attrs["control_dt"]
        assert np.abs(res.saturated.sum(axis=0) * ctrl_dt - sat).max() <= ctrl_dt + 1e-9
    # recording must not change the run: same final state and saturation time either way
    other = run(N_STEPS if record_every == 1 else 1)
    assert other.success, other.message
    np.testing.assert_array_equal(res.q[-1], other.q[-1])
    np.testing.assert_array_equal(res.qd[-1], other.qd[-1])
    np.testing.assert_array_equal(sat, other.attrs["saturation_time"])
    ops = {**_ops(system, controller), **_ops(system, "cstep", "crecord", mode=mode)}
    assert len(ops) == 3, ops  # <sys>_<law>, <sys>_<mode>_cstep, <sys>_<mode>_crecord
    benchmark.extra_info.update(ops, controller=controller, grasps=mode, n_steps=n_steps,
                                n_records=len(res.t), saturation_time_max=float(sat.max()))
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info["us_per_step"] = m / n_steps * 1e6


def test_run_setup_overhead(benchmark, system):
    """The pre-run path check each controlled run does in Python (512 samples of the desired path
    through the path kernel, one reach-kernel call), to subtract from test_controlled_run's per-step cost."""
    sc = coopdyn.load_scenario("mic_flexible_contact")
    mode, duration = system.mode(sc.get("grasps")), float(sc["duration"])
    q0, _ = system.initial_state()
    pp = coopdyn.tasks.plan_path(dict(sc["path"]), q0[-3:])
    ok = benchmark(coopdyn.control.check_path, system, mode, pp, duration, q0)
    assert ok is True
    n_samples = system.kernels(mode)["reach"].inputs[0][1] // 3
    benchmark.extra_info.update(grasps=mode, n_samples=n_samples, n_steps_equiv=N_STEPS)
    if (m := _median(benchmark)) is not None:
        benchmark.extra_info.update(us_per_call=m * 1e6, us_per_sample=m / n_samples * 1e6,
                                    us_per_step_equiv=m / N_STEPS * 1e6)


def test_first_use_compile(benchmark, system, monkeypatch, tmp_path_factory):
    """Compiling one mode's library (RRR: its C file plus the shared controller file, the
    manifest's `sources`) from scratch into an empty cache."""
    _skip_unless_benchmarking(benchmark)
    srcs = [system._shared["folder"] / f for f in system.manifest["modes"]["RRR"]["sources"]]
    dirs = []

    def setup():
        d = tmp_path_factory.mktemp("cache")
        monkeypatch.setenv("COOPDYN_CACHE_DIR", str(d))
        dirs.append(d)
        return (srcs,), {}

    lib_path = benchmark.pedantic(build.compile_source, setup=setup, rounds=1, iterations=1)
    assert lib_path.parent == dirs[-1] and lib_path.is_file()
    lib = ctypes.CDLL(str(lib_path))
    for suffix in ("rhs", "step", "simulate", "repeat_rhs", "law_run"):
        getattr(lib, f"{system._kname}_RRR_{suffix}")  # AttributeError if missing
    names = {f.name for f in srcs}
    ops = {k["name"]: k["n_instructions"] for k in system.manifest["kernels"] if k["file"] in names}
    benchmark.extra_info.update(sources=sorted(names), source_bytes=sum(f.stat().st_size for f in srcs),
                                n_instructions_total=sum(ops.values()), n_kernels=len(ops))


def test_generate(benchmark, system, tmp_path_factory):
    """`make generate`: python -m coopdyn_derive into a fresh folder."""
    _skip_unless_benchmarking(benchmark)
    outs = []

    def setup():
        outs.append(tmp_path_factory.mktemp("generated"))
        return (outs[-1],), {}

    def generate(out):
        return subprocess.run([sys.executable, "-m", "coopdyn_derive", "--out", str(out)], cwd=MAIN,
                              capture_output=True, text=True, timeout=600)

    r = benchmark.pedantic(generate, setup=setup, rounds=1, iterations=1)
    assert r.returncode == 0, r.stderr
    folder = outs[-1] / system._kname
    man = json.loads((folder / "manifest.json").read_text())
    # stamped with the hash the runtime recomputes from derive/ (not compared with generated/:
    # freshness is `make check-generated`'s job, and derive/ may be edited during a run)
    now = stamp.inputs_hash(man["system"], man["structure"], list(man["modes"]), MAIN / "derive",
                            stamp.tool_versions())
    assert man["inputs_hash"] == now
    assert sorted(man["modes"]) == sorted(system.manifest["modes"])
    kept = lambda d: {p.name for p in d.iterdir() if p.suffix in (".c", ".json")}  # noqa: E731
    assert kept(folder) == kept(system._shared["folder"])
    benchmark.extra_info.update(n_kernels=len(man["kernels"]),
                                n_instructions_total=sum(k["n_instructions"] for k in man["kernels"]))


@pytest.mark.parametrize("engine, members", [("simd", 256), ("scalar", 64)])
@pytest.mark.parametrize("threads", [1, 2])
def test_batch_rollout(benchmark, system, threads, engine, members):
    """Batch throughput: a batch of the 40 s MIC flexible scenario at 1 ms (Kp 30..3000),
    metrics only, controller, contact and saturation included; per trajectory-step cost, for the
    SIMD engine (lanes of structure-of-arrays kernels) and the one-member-per-thread engine."""
    _skip_unless_benchmarking(benchmark)
    kps = np.geomspace(30.0, 3000.0, members)
    b = benchmark.pedantic(coopdyn.rollout, args=("mic_flexible_contact",),
                           kwargs=dict(system=system, params={"Kp": kps}, threads=threads, engine=engine),
                           rounds=3, iterations=1)
    assert b.metrics["success"].all() and len(b) == members
    assert np.all(np.diff(b.metrics["contact_force_steady"].to_numpy()) > 0)  # stiffer, harder press
    med = _median(benchmark)
    if med is not None:
        benchmark.extra_info["us_per_trajectory_step"] = med / (members * (N_STEPS + 1)) * 1e6
        benchmark.extra_info["lanes"] = system.batch_loop("FFF")[1]


# Peak RSS from /proc/self/status VmHWM: this process's own high-water mark (ru_maxrss would start
# at the forking parent's size, since it survives execve).
PEAK_SCRIPT = """
import resource, sys, time, coopdyn
from coopdyn.sweep import run_sweep
def hwm():
    try:
        with open("/proc/self/status") as f:
            return next(int(l.split()[1]) for l in f if l.startswith("VmHWM:"))
    except (OSError, StopIteration):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
s = coopdyn.load_system(); s.batch_loop("FFF")
base = hwm()
t = time.perf_counter()
run_sweep(sys.argv[1], sys.argv[2], confirm=True, progress=False, threads=2)
print(base, hwm(), time.perf_counter() - t)
"""


@pytest.mark.parametrize("members", [1000, 10000, 100000])
def test_sweep_peak_memory(benchmark, members, tmp_path):
    """Peak resident memory of a metrics-only sweep (Latin hypercube over Kp, Kd) in a fresh
    process, against the same process before the sweep. Metrics-only memory does not depend on
    the duration (nothing is kept per sample), so the members run 0.5 s of the 40 s scenario."""
    _skip_unless_benchmarking(benchmark)
    coopdyn.load_system().batch_loop("FFF")  # compiled here, so the measured process only loads it
    sweep = tmp_path / "peak.toml"
    sweep.write_text(f'name = "peak"\nscenario = "mic_flexible_contact"\nset = {{duration = 0.5}}\n'
                     f'[lhs]\nn = {members}\nseed = 1\nKp = {{ low = 30.0, high = 3000.0, log = true }}\n'
                     f'Kd = {{ low = 60.0, high = 600.0 }}\n')
    out = {}

    def go():
        r = subprocess.run([sys.executable, "-c", PEAK_SCRIPT, str(sweep), str(tmp_path / f"out{len(out)}")],
                           capture_output=True, text=True, check=True)
        out["v"] = [float(v) for v in r.stdout.split()]
    benchmark.pedantic(go, rounds=1, iterations=1)
    base_kb, peak_kb, secs = out["v"]
    assert peak_kb >= base_kb > 0
    benchmark.extra_info.update(us_per_member_setup_and_run=secs / members * 1e6,
                                mb_peak_rss=peak_kb / 1024, mb_rss_before_sweep=base_kb / 1024)
