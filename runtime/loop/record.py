"""The last stage of a controlled run: what the compiled loop wrote (record rows, status, metrics)
turned into one `RunResult` with named signals (`finish`); a run that stopped early says when,
where and why, and keeps what it computed so far."""
from __future__ import annotations

import numpy as np

from ..core.errors import SimulationError
from ..model.loops import STATUS
from .metrics import stability
from .plan import RunPlan
from .result import RunResult

def metrics_of(system, metrics, success: bool) -> dict:
    """{name: value} of the compiled loop's metric vector (manifest metric_names) plus `stable`."""
    out = dict(zip(system.manifest["metric_names"], np.asarray(metrics, dtype=float).tolist()))
    out["stable"] = stability(out, success)
    return out


def finish(plan: RunPlan, rec_t, rec, info, sat_time, metrics, y_final, *,
           raise_on_failure: bool = True) -> RunResult:
    """The RunResult of a finished compiled run: rec_t (R,) and rec (R, NREC) as the loop wrote
    them (None when nothing was stored; the signals are views into them, so give each run its
    own), info (4,), sat_time (n_joints,), metrics (NMET,) or None, y_final (2 nz,)."""
    system, n = plan.system, plan.system.n_arms
    layout = plan.law.record_layout(system)
    r, status, arm, k = (int(v) for v in info)
    if rec is None:
        r, rec, rec_t = 0, np.zeros((0, sum(sz for _, sz in layout))), np.zeros(0)
    sig = {"t": rec_t[:r]}
    off = 0
    lay = system.layout
    fs = lay.force_size  # the end-effector positions, grasp forces and contact vectors have the plane's or space's size
    welds = system.nw != fs * n
    shapes = {"ee_pos": (n, fs), "ee_pos_des": (n, fs), "f_grasp": (n, fs)}
    if system.n_pairs is not None:  # contact pairs: one force, point and depth per pair
        c = system.n_pairs
        shapes.update({"f_contact": (c, fs), "contact_point": (c, fs), "penetration": (c,)})
    for nm, sz in layout:
        block = rec[:r, off:off + sz]  # views: no second copy of the record
        off += sz
        if nm == "f_grasp" and welds:  # stacked wrenches: a force per point grasp, a wrench per weld
            sig["grasp_wrenches"] = system.wrench_rows(block)
            sig[nm] = sig["grasp_wrenches"][:, :, :fs]
            continue
        sig[nm] = block.reshape((r,) + shapes[nm]) if nm in shapes else (block[:, 0] if sz == 1 else block)
    sig["pose"] = sig["q"][:, -lay.pose_size:]
    sat_time = np.array(sat_time, dtype=float)
    res = RunResult(sig, attrs={**plan.attrs, "saturation_time": sat_time.tolist(),
                                "signal_shapes": {nm: list(v.shape[1:]) for nm, v in sig.items()}})
    res.signals["saturation_time"] = sat_time
    res.signals["y_final"] = np.array(y_final, dtype=float)
    if metrics is not None:
        res.metrics.update(metrics_of(system, metrics, status == 0))
    if status:
        where = f" (arm {arm + 1})" if arm >= 0 else ""
        if arm >= 0 and status in (2, 3):
            dep = ", ".join(system.coordinate_names[system.joint_offsets[arm] + j]
                            for j in system.spec.arms[arm].dependent_joints)
            where = f" (arm {arm + 1}, recovered joints {dep})"
        res.success = False
        res.message = (f"stopped at t = {k * plan.dt:.6g} s (step {k}){where}: {STATUS[status]}; {r} samples kept")
        res.attrs["stopped_at"] = k * plan.dt
        if raise_on_failure:
            raise SimulationError(res.message, res)
    return res
