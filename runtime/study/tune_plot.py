"""The figure of a tuning (`plot_tune`, also ``coopdyn.plots.plot_tune``): the history, and the
tuned run against the starting run."""
from __future__ import annotations

import numpy as np


def _plt():
    import matplotlib.pyplot as plt
    return plt


def _objective_pose_error(r):
    """|(ex, ey, rho ephi)| [m] per sample: the pose error as pose_err_sq weighs it (rho as the
    law's, else the object's radius of gyration, as coopdyn.metrics.run_metrics)."""
    e = r.pose_des - r.pose
    rho = (r.attrs.get("law_params") or {}).get("rho", 0.0)
    P = r.attrs.get("params", {})
    rho2 = rho * rho if rho > 0 else P.get("I_obj", 0.0) / P.get("m_obj", 1.0)
    return np.sqrt(e[:, 0] ** 2 + e[:, 1] ** 2 + rho2 * e[:, 2] ** 2)


def plot_tune(result, path=None, rerun=True, system=None, runs=None):
    """The history of a tuning and the tuned run against the starting run.

    Panels: (a) the objective of every simulation against its number (log scale), one colour per
    start, the accepted iterates joined, runs outside the constraints hollow, failed runs marked x
    (and the scenario's own run, if it lay outside the bounds, as a grey diamond); (b) each parameter's iterates
    within its bounds (0 = low, 1 = high; on a log scale with ``log``); with `rerun`, (c) the pose
    error ``|(ex, ey, rho ephi)|`` [mm] (as ``pose_err_sq`` weighs it) and (d) the largest joint
    torque ``max_j |tau_j|`` [N m] against time, the starting run dashed and the tuned one solid,
    the cost window shaded and a ``torque_peak`` bound drawn.

    Parameters
    ----------
    result : TuneResult
        What `coopdyn.tune` returned.
    path : path, optional
        Write the figure here and close it.
    rerun : bool
        Run the scenario at ``result.start`` and ``result.best`` (`coopdyn.tune.run_with_values`,
        two ordinary runs) for panels (c) and (d); False draws (a) and (b) only.
    system : System, optional
        The system the tuning ran on, if not the scenario's.
    runs : (RunResult, RunResult), optional
        The starting and the tuned run, if already at hand (no re-running).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _plt()
    h = result.history
    names = list(result.bounds)
    with_runs = bool(rerun) or runs is not None
    fig, ax = plt.subplots(2 if with_runs else 1, 2, figsize=(12, 8 if with_runs else 4), constrained_layout=True,
                           squeeze=False)
    a = ax[0, 0]
    positive = bool((h.loc[h["success"], "objective"] > 0).all())
    own = h[(h["iteration"] < 0) & h["success"]]  # the scenario's own run, outside the bounds
    if len(own):
        a.plot(own["evaluation"], own["objective"], "D", color="0.5", ms=5, label="scenario's run (outside the bounds)")
    for s, g in h[h["iteration"] >= 0].groupby("start"):
        ok, it = g[g["success"] & g["feasible"]], g[g["iterate"] & g["success"]]
        off = g[g["success"] & ~g["feasible"]]
        a.plot(ok["evaluation"], ok["objective"], ".", color=f"C{s % 10}", ms=4, alpha=0.5)
        a.plot(off["evaluation"], off["objective"], "o", mfc="none", color=f"C{s % 10}", ms=4, alpha=0.5,
               label="outside the constraints" if len(off) and s == h["start"].min() else None)
        a.plot(it["evaluation"], it["objective"], "o-", color=f"C{s % 10}", ms=4, label=f"start {s}")
        bad = g[~g["success"]]
        if len(bad):
            top = h.loc[h["success"], "objective"].max() if h["success"].any() else 1.0
            a.plot(bad["evaluation"], np.full(len(bad), top), "x", color="C3", ms=7,
                   label="failed runs" if s == h["start"].min() else None)
    if np.isfinite(result.objective):
        a.axhline(result.objective, color="k", lw=0.6, ls=":", label=f"best {result.objective:.4g}")
    if positive and h["success"].any():
        a.set_yscale("log")
    a.set_xlabel("simulation"); a.set_ylabel("objective")
    a.set_title("(a) objective of every simulation (joined: iterates)"); a.legend(fontsize=7); a.grid(alpha=0.3)
    a = ax[0, 1]
    it = h[h["iterate"] & h["success"]]
    for j, k in enumerate(names):
        lo, hi = result.bounds[k]
        v = it[k].to_numpy(dtype=float)
        u = (np.log(v) - np.log(lo)) / (np.log(hi) - np.log(lo)) if result.log else (v - lo) / (hi - lo)
        for s, g in it.groupby("start"):
            sel = (it["start"] == s).to_numpy()
            a.plot(g["evaluation"], u[sel], "o-", color=f"C{j % 10}", ms=3, lw=1,
                   label=f"{k} [{lo:g}, {hi:g}]" if s == it["start"].min() else None)
    a.set_ylim(-0.05, 1.05)
    a.set_xlabel("simulation"); a.set_ylabel("position in the bounds" + (" (log)" if result.log else ""))
    a.set_title("(b) parameters at the iterates"); a.legend(fontsize=7); a.grid(alpha=0.3)
    if with_runs:
        if runs is None:
            from .batch import run_with_values
            runs = tuple(run_with_values(result.scenario, v, result.overrides, system)
                         for v in (result.start, result.best))
        r0, r1 = runs
        for a in ax[1]:
            if result.window:
                a.axvspan(*result.window, color="0.92", label="cost window")
        for r, style, lab in ((r0, "--", "start"), (r1, "-", "tuned")):
            if len(r) < 1:
                continue
            tag = lab if r.success else f"{lab} (stopped: {r.message})"
            ax[1, 0].plot(r.t, 1000 * _objective_pose_error(r), style, color="C0" if lab == "start" else "C1",
                          label=tag)
            ax[1, 1].plot(r.t, np.abs(r.tau).max(axis=1), style, color="C0" if lab == "start" else "C1",
                          label=f"{lab} (peak {np.abs(r.tau).max():.4g} N m)")
        if "torque_peak" in result.constraints:
            ax[1, 1].axhline(result.constraints["torque_peak"], color="r", lw=0.8, ls=":", label="torque_peak bound")
        ax[1, 0].set_ylabel("[mm]"); ax[1, 0].set_title("(c) pose error |(ex, ey, rho ephi)|")
        ax[1, 1].set_ylabel("[N m]"); ax[1, 1].set_title("(d) largest joint torque max_j |tau_j|")
        for a in ax[1]:
            a.set_xlabel("t [s]"); a.legend(fontsize=7); a.grid(alpha=0.3)
    fmt = ", ".join(f"{k} {result.start[k]:.4g} -> {result.best[k]:.4g}" for k in names)
    fig.suptitle(f"{result.scenario}: {result.method}, objective {result.start_objective:.4g} -> "
                 f"{result.objective:.4g} in {result.n_simulations} simulations\n{fmt}", fontsize=10)
    if path:
        fig.savefig(path, dpi=90); plt.close(fig)
    return fig
