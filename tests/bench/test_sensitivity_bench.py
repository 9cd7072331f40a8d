"""Benchmarks of forward sensitivities: the paper's flexible contact scenario
(mic_flexible_contact, 40 s at 1 kHz, metrics only) with p = 1, 2, 4, 8 and 16 parameters,
against the plain run timed in the same test, in interleaved rounds (median of ROUNDS each):

- as a user calls them: `coopdyn.sensitivity(...)` against `coopdyn.run_scenario(...)`, each from
  the scenario's name (loading and planning included);
- the bare compiled loops: the planned sensitivity run against the planned plain run.

The ratios (extra_info ratio_user, ratio_bare) are the cost of the gradient in plain runs; the
target is at most 1 + p/2, and 1.5 for p = 1, as a user calls them. Assertions check results only,
never timings."""
import time

import numpy as np
import pytest

import coopdyn
from coopdyn.control import execute
from coopdyn.sensitivity import _run, _setup

SCENARIO = "mic_flexible_contact"
# gains and tension gains, then plant and wall parameters (the bench's p picks the first p)
NAMES = ["Kp", "Kd", "m_des", "Kt", "Kti", "arm1.k", "m_obj", "wall_K", "arm2.k", "arm3.k", "arm1.d", "arm2.d",
         "arm3.d", "I_obj", "wall_D", "arm1.m1"]
OBJ = {"pose_err_sq": 1.0, "internal_err_sq": 1e-2, "torque_sq": 1e-6}
ROUNDS = 5


def _seconds(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


@pytest.mark.parametrize("p", [1, 2, 4, 8, 16])
def test_sensitivity_run_cost(benchmark, p):
    """mic_flexible_contact with p parameters: the sensitivity run and the plain run, as a user
    calls them and bare, and their ratios."""
    names = NAMES[:p]
    setup = _setup(SCENARIO, names, None, None, None)
    plan = setup[0]
    _run(*setup, OBJ, 0.0, np.inf, False)  # generated and compiled here, not in the timing
    user = {"plain": lambda: coopdyn.run_scenario(SCENARIO, store=False),
            "sens": lambda: coopdyn.sensitivity(SCENARIO, names, OBJ)}
    bare = {"plain": lambda: execute(plan, store=False, raise_on_failure=False),
            "sens": lambda: _run(*setup, OBJ, 0.0, np.inf, False)}
    s = benchmark(user["sens"])
    assert s.success and s.gradient.shape == (p,) and np.all(np.isfinite(s.gradient))
    plain = coopdyn.run_scenario(SCENARIO, store=False).metrics  # the sensitivity run's are the plain run's
    assert all(s.metrics[k] == v or (v != v and s.metrics[k] != s.metrics[k]) for k, v in plain.items())
    if not benchmark.enabled:
        return
    times = {(w, k): [] for w in ("user", "bare") for k in ("plain", "sens")}
    for _ in range(ROUNDS):  # interleaved: the machine's load affects both alike
        for (w, k), ts in times.items():
            ts.append(_seconds((user if w == "user" else bare)[k]))
    med = {key: float(np.median(ts)) for key, ts in times.items()}
    benchmark.extra_info.update(
        p=p, lanes=s.attrs["lanes"], kinds=s.attrs["kinds"], target_ratio=1 + p / 2,
        us_per_plain_user=1e6 * med["user", "plain"], us_per_sensitivity_user=1e6 * med["user", "sens"],
        us_per_plain_bare=1e6 * med["bare", "plain"], us_per_sensitivity_bare=1e6 * med["bare", "sens"],
        ratio_user=med["user", "sens"] / med["user", "plain"], ratio_bare=med["bare", "sens"] / med["bare", "plain"])
