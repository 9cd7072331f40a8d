"""Batch rollouts: many closed-loop runs of one scenario, each member with its own run-time
parameters, on several threads (each member is one compiled run; ctypes releases the GIL, so the
members run in parallel).

    batch = coopdyn.rollout("mic_flexible_contact", params={"Kp": [30.0, 300.0, 3000.0]})
    batch.metrics            # pandas DataFrame: one row per member, its parameters and METRICS
    batch.signals            # with record="full" or an int k: one RunResult per member

Parameter names: controller gains (m_des, Kp, Kd, rho), internal-force settings (Kt, Kti), the
obstacle's stiffness and damping (wall_K, wall_D), and any plant parameter by its System name
(m_obj, I_obj, arm1.k, arm2.d, ...). Values are scalars or 1-D arrays; arrays of one length n make
n members, scalars and length-1 arrays broadcast.
"""
from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from .errors import CoopdynError, SimulationError, StateError
from .metrics import METRICS
from .scenario import load_scenario, run_scenario
from .system import load_system

GAIN_PARAMS = ("m_des", "Kp", "Kd", "rho")
INTERNAL_PARAMS = ("Kt", "Kti")
WALL_PARAMS = {"wall_K": "stiffness", "wall_D": "damping"}


@dataclass
class Batch:
    """Result of `rollout`: `metrics` (DataFrame, one row per member: parameters, METRICS,
    success, message), `signals` (list of RunResult or None per member, when recorded)."""
    metrics: object
    signals: list | None
    params: dict

    def __len__(self):
        return len(self.metrics)


def _members(params: dict) -> tuple[int, dict]:
    arrays = {}
    for k, v in params.items():
        a = np.asarray(v, dtype=float).reshape(-1)
        if a.size == 0 or not np.all(np.isfinite(a)):
            raise StateError(f"params['{k}']: expected finite numbers, got {v!r}")
        arrays[k] = a
    sizes = {a.size for a in arrays.values()} - {1}
    if len(sizes) > 1:
        raise StateError(f"params: arrays of different lengths {sorted(sizes)} cannot broadcast "
                         f"({', '.join(f'{k}: {a.size}' for k, a in arrays.items())})")
    n = sizes.pop() if sizes else 1
    return n, {k: np.broadcast_to(a, (n,)) for k, a in arrays.items()}


def rollout(scenario, *, params: dict | None = None, record="metrics", threads: int | None = None,
            system=None, overrides: dict | None = None) -> Batch:
    """Run `scenario` once per member of `params` (see the module docstring).

    record: "metrics" (no samples kept: memory per member does not grow with the duration; the
    metrics are accumulated in the compiled loop at every control period), "full" (every sample)
    or an int k (every k-th step, metrics over those samples).
    threads: worker threads (default: the CPU count). overrides: scenario fields fixed for every
    member (as run_scenario's keywords, e.g. controller="aoc"); a member's own parameters win
    inside the gains/internal/obstacle tables. A member that diverges, hits a singularity or
    leaves the workspace is marked failed with its reason; the others go on.
    """
    sc = load_scenario(scenario)
    system = system or load_system(sc["system"])
    n, cols = _members(dict(params or {}))
    plant_names = set(system.param_names)
    known = set(GAIN_PARAMS) | set(INTERNAL_PARAMS) | set(WALL_PARAMS) | plant_names
    unknown = [k for k in cols if k not in known]
    if unknown:
        raise StateError(f"params: unknown parameter(s) {unknown}; known: gains {', '.join(GAIN_PARAMS)}, "
                         f"internal {', '.join(INTERNAL_PARAMS)}, obstacle {', '.join(WALL_PARAMS)}, "
                         f"or a plant parameter ({', '.join(system.param_names[:4])}, ...)")
    if record == "metrics":
        every, keep = 1, False
    elif record == "full":
        every, keep = 1, True
    elif isinstance(record, int) and record >= 1:
        every, keep = record, True
    else:
        raise StateError(f"record: expected 'metrics', 'full' or an integer >= 1, got {record!r}")
    threads = threads or os.cpu_count() or 1
    if not (isinstance(threads, int) and threads >= 1):
        raise StateError(f"threads: expected an integer >= 1, got {threads!r}")

    fixed = dict(overrides or {})

    def member(i):
        over = {k: (dict(v) if isinstance(v, dict) else v) for k, v in fixed.items()}
        plant = {k: float(cols[k][i]) for k in cols if k in plant_names}
        gains = {k: float(cols[k][i]) for k in GAIN_PARAMS if k in cols}
        internal = {k: float(cols[k][i]) for k in INTERNAL_PARAMS if k in cols}
        wall = {WALL_PARAMS[k]: float(cols[k][i]) for k in WALL_PARAMS if k in cols}
        for key, vals in (("gains", gains), ("internal", internal), ("obstacle", wall)):
            if vals:
                over[key] = {**over.get(key, {}), **vals}
        s = system.with_params(plant) if plant else system
        try:
            r = run_scenario(scenario, system=s, record_every=every, raise_on_failure=True, store=keep, **over)
        except SimulationError as e:
            r = e.result
        except CoopdynError as e:
            return None, {"success": False, "message": str(e)}
        row = {k: r.metrics.get(k, float("nan")) for k in METRICS}  # accumulated in the compiled loop
        row.update(success=r.success, message=r.message)
        return (r if keep else None), row

    system.kernels(system.mode(fixed.get("grasps", sc.get("grasps"))))  # compile once, before the threads
    with ThreadPoolExecutor(max_workers=threads) as ex:
        out = list(ex.map(member, range(n)))
    import pandas as pd
    table = pd.DataFrame([{**{k: float(cols[k][i]) for k in cols}, **row} for i, (_, row) in enumerate(out)])
    return Batch(metrics=table, signals=[r for r, _ in out] if keep else None,
                 params={k: np.asarray(v).tolist() for k, v in cols.items()})
