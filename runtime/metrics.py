"""Summary metrics of a controlled run (names and units in METRICS)."""
from __future__ import annotations

import numpy as np

METRICS = {
    "pos_err_max": "m, max |object position error|",
    "pos_err_rms": "m, RMS object position error",
    "phi_err_max": "deg, max |object orientation error|",
    "y_err_steady": "m, mean object y error (desired - real) over the last 2 s",
    "phi_err_steady": "deg, mean object orientation error over the last 2 s",
    "ee_err_max": "m, max end-effector tracking error |p_des - p| over arms",
    "ee_err_rms": "m, RMS end-effector tracking error",
    "contact_force_peak": "N, peak |wall force|",
    "contact_force_steady": "N, mean |wall force| over the last 2 s",
    "contact_start": "s, first time in contact (NaN if never)",
    "err_max_inflection": "m, max object position error within 2 s of the path's inflection point",
    "internal_err_max": "N, max |internal force error| after the first 2 s",
    "internal_err_max_post_impact": "N, the same without the first 0.1 s of contact (the impact's one-sample spikes)",
    "internal_err_rms": "N, RMS internal force error after the first 2 s",
    "internal_err_peak_time": "s, when the internal force error peaks (after 2 s)",
    "grasp_force_peak": "N, peak |grasp force| over arms",
    "torque_peak": "N m, peak |applied torque|",
    "saturation_time_max": "s, longest time any joint spent saturated",
    "constraint_residual_max": "m, max rigid-grasp residual",
}


def run_metrics(r, settle: float = 2.0, tail: float = 2.0) -> dict:
    """METRICS of a RunResult (a dict of floats)."""
    t = r.t
    e = r.pose_des - r.pose
    pe = np.linalg.norm(e[:, :2], axis=1)
    ee = np.linalg.norm(r.ee_pos_des - r.ee_pos, axis=2)
    fc = np.linalg.norm(r.f_contact, axis=1)
    late = t >= t[-1] - tail
    after = t >= settle
    ie = np.abs(r.internal - r.internal_des)[after]
    on = np.flatnonzero(r.penetration > 0)
    ie_max = ie.max(axis=1) if ie.size else np.zeros(1)
    if on.size:
        quiet = after & ~((t >= t[on[0]]) & (t < t[on[0]] + 0.1))
    else:
        quiet = after
    ieq = np.abs(r.internal - r.internal_des)[quiet]
    pp = r.attrs.get("path_params") or {}
    t_infl = pp.get("t0", 0.0) + 0.5 * pp.get("T", 0.0)
    near = np.abs(t - t_infl) <= 2.0
    return {
        "internal_err_max_post_impact": float(ieq.max()) if ieq.size else 0.0,
        "err_max_inflection": float(pe[near].max()) if near.any() else float("nan"),
        "pos_err_max": float(pe.max()), "pos_err_rms": float(np.sqrt(np.mean(pe ** 2))),
        "phi_err_max": float(np.degrees(np.abs(e[:, 2]).max())),
        "y_err_steady": float(e[late, 1].mean()), "phi_err_steady": float(np.degrees(e[late, 2].mean())),
        "ee_err_max": float(ee.max()), "ee_err_rms": float(np.sqrt(np.mean(ee ** 2))),
        "contact_force_peak": float(fc.max()), "contact_force_steady": float(fc[late].mean()),
        "contact_start": float(t[on[0]]) if on.size else float("nan"),
        "internal_err_max": float(ie_max.max()), "internal_err_rms": float(np.sqrt(np.mean(ie ** 2))) if ie.size else 0.0,
        "internal_err_peak_time": float(t[after][int(ie_max.argmax())]) if ie.size else float("nan"),
        "grasp_force_peak": float(np.linalg.norm(r.f_grasp, axis=2).max()),
        "torque_peak": float(np.abs(r.tau).max()),
        "saturation_time_max": float(np.max(r.attrs.get("saturation_time", [0.0]))),
        "constraint_residual_max": float(r.constraint_residual.max()),
    }
