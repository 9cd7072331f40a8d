"""Summary metrics of a controlled run (names and units in METRICS)."""
from __future__ import annotations

import numpy as np

from . import signals as _signals
from .result import arm_joint_columns

# In the compiled loop's output order (the manifest's metric_names): declared in coopdyn.signals.
METRICS = {m.name: f"{m.unit}, {m.description}" for m in _signals.METRICS}
PER_ARM = {m.name: f"{m.unit}, {m.description}" for m in _signals.PER_ARM}
# A run is `stable` (1.0) if it completed and settled: over its last 2 s the object's velocity error
# stays below STABLE_VEL and its angular velocity error below STABLE_OMEGA; 0.0 if it failed or kept
# moving (an oscillation, a chattering saturation); NaN if it was refused before running.
STABLE_VEL, STABLE_OMEGA = 0.01, 1.0  # m/s, deg/s
DERIVED = {"stable": f"1 completed and settled (|v error| < {STABLE_VEL} m/s, |omega error| < {STABLE_OMEGA} "
                     f"deg/s over the last 2 s), 0 failed or not settled, NaN refused"}


def metric_names(n_arms: int) -> list:
    """Every metric column of a system with `n_arms` arms.

    Parameters
    ----------
    n_arms : int
        Number of arms.

    Returns
    -------
    list of str
        The compiled metrics in their output order (the manifest's ``metric_names``), the per-arm
        ones (``torque_peak_arm1``, ...), then the derived ones (``stable``).

    Examples
    --------
    >>> from coopdyn.metrics import metric_names, describe
    >>> names = metric_names(3)
    >>> names[:2], names[-1], describe("contact_force_peak")
    (['pos_err_max', 'pos_err_rms'], 'stable', 'N, peak |wall force| (the resultant over contact pairs)')
    """
    per = [k.format(i=i + 1) for k in PER_ARM for i in range(n_arms)]
    return list(METRICS) + per + list(DERIVED)


def describe(name: str) -> str:
    """Unit and meaning of a metric column, e.g. ``"N, peak |wall force|"``.

    Raises
    ------
    KeyError
        `name` is not a metric (see `metric_names`).
    """
    if name in METRICS:
        return METRICS[name]
    if name in DERIVED:
        return DERIVED[name]
    for k, v in PER_ARM.items():
        stem = k.split("{")[0]
        if name.startswith(stem) and name[len(stem):].isdigit():
            return v.replace("arm i", f"arm {name[len(stem):]}")
    raise KeyError(name)


def stability(metrics: dict, success: bool) -> float:
    """The `stable` flag (DERIVED) from a run's compiled metrics and outcome."""
    if not success:
        return 0.0
    return float(metrics.get("vel_err_steady_max", np.inf) < STABLE_VEL
                 and metrics.get("omega_err_steady_max", np.inf) < STABLE_OMEGA)


def run_metrics(r, settle: float = 2.0, tail: float = 2.0) -> dict:
    """Every metric of a `RunResult`, computed in NumPy from its recorded signals.

    The compiled loop accumulates the same metrics (``result.metrics``); the two agree to 1e-10 on
    a record of every control period. This is their definition.

    Parameters
    ----------
    r : RunResult
        A controlled run with its signals recorded.
    settle : float
        Seconds excluded at the start from the internal-force errors [s].
    tail : float
        Length of the final window of the steady-state metrics [s].

    Returns
    -------
    dict of str to float
        One value per name of `metric_names` (units: `describe`).
    """
    t = r.t
    e = r.pose_des - r.pose
    dv = r.vel_des - r.qd[:, -r.vel_des.shape[1]:]  # the object's twist: the last entries of qd
    n = r.ee_pos.shape[1]
    sat = list(r.attrs.get("saturation_time", [0.0] * r.tau.shape[1]))
    cols = arm_joint_columns(r.attrs.get("coordinate_names"), n)  # each arm's joints
    pe = np.linalg.norm(e[:, :2], axis=1)
    ee = np.linalg.norm(r.ee_pos_des - r.ee_pos, axis=2)
    f_c = r.f_contact.sum(axis=1) if r.f_contact.ndim == 3 else r.f_contact  # the resultant over pairs
    fc = np.linalg.norm(f_c, axis=1)
    late = t >= t[-1] - tail
    after = t >= settle
    ie = np.abs(r.internal - r.internal_des)[after]
    pen = r.penetration.max(axis=1) if r.penetration.ndim == 2 else r.penetration
    on = np.flatnonzero(pen > 0)
    ie_max = ie.max(axis=1) if ie.size else np.zeros(1)
    if on.size:
        quiet = after & ~((t >= t[on[0]]) & (t < t[on[0]] + 0.1))
    else:
        quiet = after
    ieq = np.abs(r.internal - r.internal_des)[quiet]
    pp = r.attrs.get("path_params") or {}
    t_infl = pp.get("t0", 0.0) + 0.5 * pp.get("T", 0.0)
    # integral costs: the control samples before the end (a record of every control period)
    tc = float(r.attrs.get("control_dt", 0.0))
    k = t < float(r.attrs.get("duration", t[-1])) - 1e-12 * max(1.0, float(t[-1]))
    P = r.attrs.get("params", {})
    rho = (r.attrs.get("law_params") or {}).get("rho", 0.0)
    rho2 = rho * rho if rho > 0 else P.get("I_obj", 0.0) / P.get("m_obj", 1.0)
    costs = {"pose_err_sq": float(np.sum(e[k, 0] ** 2 + e[k, 1] ** 2 + rho2 * e[k, 2] ** 2) * tc),
             "ee_err_sq": float(np.sum((r.ee_pos_des - r.ee_pos)[k] ** 2) * tc),
             "internal_err_sq": float(np.sum((r.internal - r.internal_des)[k] ** 2) * tc),
             "torque_sq": float(np.sum(r.tau[k] ** 2) * tc),
             "contact_force_sq": float(np.sum(fc[k] ** 2) * tc)}
    near = np.abs(t - t_infl) <= 2.0
    return {
        "internal_err_max_post_impact": float(ieq.max()) if ieq.size else 0.0,
        "err_max_inflection": float(pe[near].max()) if near.any() else float("nan"),
        "pos_err_max": float(pe.max()), "pos_err_rms": float(np.sqrt(np.mean(pe ** 2))),
        "phi_err_max": float(np.degrees(np.abs(e[:, 2]).max())),
        "phi_err_rms": float(np.degrees(np.sqrt(np.mean(e[:, 2] ** 2)))),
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
        "vel_err_steady_max": float(np.linalg.norm(dv[late, :2], axis=1).max()),
        "omega_err_steady_max": float(np.degrees(np.abs(dv[late, 2]).max())),
        "energy_max": float(r.energy.max()), "energy_final": float(r.energy[-1]), **costs,
        **{f"torque_peak_arm{i + 1}": float(np.abs(r.tau[:, cols[i]]).max()) for i in range(n)},
        **{f"saturation_time_arm{i + 1}": float(max(sat[j] for j in cols[i])) for i in range(n)},
        "stable": stability({"vel_err_steady_max": float(np.linalg.norm(dv[late, :2], axis=1).max()),
                             "omega_err_steady_max": float(np.degrees(np.abs(dv[late, 2]).max()))}, r.success),
    }
