"""Benchmarks of forward sensitivities (docs/sensitivity.md): a sensitivity run of the paper's flexible
contact scenario (mic_flexible_contact, 40 s at 1 kHz, metrics only) with p = 1, 3 and 8
parameters, against the plain run timed in the same test (median of 5): the ratio is the cost of
the gradient in plain runs (the target: at most 1 + p/2). Assertions check results only,
never timings."""
import time

import numpy as np
import pytest

import coopdyn
from coopdyn.sensitivity import _run, _setup

NAMES = ["Kp", "Kd", "m_des", "Kt", "Kti", "arm1.k", "m_obj", "wall_K"]
OBJ = {"pose_err_sq": 1.0, "internal_err_sq": 1e-2, "torque_sq": 1e-6}


@pytest.mark.parametrize("p", [1, 3, 8])
def test_sensitivity_run_cost(benchmark, p):
    """mic_flexible_contact with p parameters: s per run, and the ratio to the plain run."""
    setup = _setup("mic_flexible_contact", NAMES[:p], None, None, None)
    plan = setup[0]
    _run(*setup, OBJ, 0.0, np.inf, False)  # generated and compiled here, not in the timing
    s = benchmark(_run, *setup, OBJ, 0.0, np.inf, False)
    assert s.success and s.gradient.shape == (p,) and np.all(np.isfinite(s.gradient))
    plain = []
    for _ in range(5):
        t0 = time.perf_counter()
        coopdyn.control.execute(plan, store=False, raise_on_failure=False)
        plain.append(time.perf_counter() - t0)
    benchmark.extra_info.update(p=p, lanes=s.attrs["lanes"], plain_median_s=float(np.median(plain)),
                                target_ratio=1 + p / 2)
    if benchmark.enabled:
        benchmark.extra_info["ratio_to_plain"] = benchmark.stats.stats.median / float(np.median(plain))
