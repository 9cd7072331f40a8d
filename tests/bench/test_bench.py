"""Benchmarks (pytest-benchmark): compiled RHS cost, Python call overhead, compiled RK4 loop,
first-use compile and code generation. `make bench` runs them with timing; under plain `pytest`
(--benchmark-disable) each benchmarked call runs once, and the compile/generate ones are skipped.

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
    return {f"n_instructions[{k['name']}]": k["n_instructions"] for k in system.manifest["kernels"]
            if k["name"] in want}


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


def test_first_use_compile(benchmark, system, monkeypatch, tmp_path_factory):
    """Compiling one mode's C file (RRR) from scratch into an empty cache."""
    _skip_unless_benchmarking(benchmark)
    src = system._shared["folder"] / system.manifest["modes"]["RRR"]["file"]
    dirs = []

    def setup():
        d = tmp_path_factory.mktemp("cache")
        monkeypatch.setenv("COOPDYN_CACHE_DIR", str(d))
        dirs.append(d)
        return (src,), {}

    lib_path = benchmark.pedantic(build.compile_source, setup=setup, rounds=1, iterations=1)
    assert lib_path.parent == dirs[-1] and lib_path.is_file()
    lib = ctypes.CDLL(str(lib_path))
    for suffix in ("rhs", "step", "simulate", "repeat_rhs"):
        getattr(lib, f"{system._kname}_RRR_{suffix}")  # AttributeError if missing
    ops = {k["name"]: k["n_instructions"] for k in system.manifest["kernels"] if k["file"] == src.name}
    benchmark.extra_info.update(source=src.name, source_bytes=src.stat().st_size,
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
