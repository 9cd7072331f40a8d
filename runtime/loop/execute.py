"""The middle stages of a controlled run: the plan bound to the compiled loop of its grasp mode
(`run_loop`) and executed in one call (`execute`), which hands the loop's buffers to
`coopdyn.loop.record.finish`."""
from __future__ import annotations

import numpy as np

from ..model.loops import Loop
from .plan import RunPlan, record_rows
from .record import finish
from .result import RunResult

def execute(plan: RunPlan, *, store: bool = True, raise_on_failure: bool = True, metrics: bool = True,
            sens=None) -> RunResult:
    """Run a RunPlan with the scalar compiled loop (metrics=False: no metrics, see run; sens: the
    forward sensitivities' cd_sens_t structure of coopdyn.sensitivity, or None)."""
    system, law = plan.system, plan.law
    nrec_row = sum(sz for _, sz in law.record_layout(system))
    n_rec = record_rows(plan) if store else 1
    rec = np.zeros((n_rec, nrec_row))
    rec_t = np.zeros(n_rec)
    sat_time = np.zeros(system.nj)
    y_final = np.zeros_like(plan.y0)
    info = np.zeros(4, dtype=np.int64)
    metrics_out = np.full(len(system.manifest["metric_names"]), np.nan)
    f = run_loop(system, plan.mode)
    f({"law.nlp": len(law.params), "rows": n_rec, "nrec": nrec_row, "ntask": plan.pp.size},
      law=law.c_law(), y0=plan.y0, qref0=plan.qref, p=system.params, lp=plan.lp, sched=plan.sched, task_data=plan.pp,
      wp=plan.wp, w_ext=plan.w, tau_max=system.torque_limits, dt=plan.dt, n_steps=plan.n_steps, n_sub=plan.n_sub,
      every=plan.record_every, sing_tol=plan.sing_tol, measure_forces=plan.measure,
      rec_t=rec_t, rec=rec if store else None, sat_time=sat_time, y_final=y_final, info=info, mpar=plan.mpar,
      metrics=metrics_out if metrics else None, sens=sens)
    return finish(plan, rec_t if store else None, rec if store else None, info, sat_time,
                  metrics_out if metrics else None, y_final, raise_on_failure=raise_on_failure)


def run_loop(system, mode: str) -> Loop:
    """The bound scalar control loop of a mode (`coopdyn.loops.Loop`), cached on the system."""
    loops = system._shared.setdefault("run_loops", {})
    if mode not in loops:
        loops[mode] = Loop(system.kernels(mode)["_lib"], system.manifest["modes"][mode]["run"])
    return loops[mode]
