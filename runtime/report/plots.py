"""Figures of a controlled run, laid out like the seed paper's Figures 4-17 (2x2 panels each)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..loop.result import arm_joint_columns, current_coordinate_names
from ..study.classify import STABILITY_CLASSES, stability_class  # noqa: F401  (coopdyn.plots keeps the names)
from ..study.tune_plot import plot_tune  # noqa: F401


def _plt():
    # No backend is chosen here (a notebook keeps its inline one); the command line tool picks Agg.
    import matplotlib.pyplot as plt
    return plt


def _contact_window(r):
    on = np.flatnonzero(r.penetration > 0)
    return (r.t[on[0]], r.t[on[-1]]) if on.size else None


def figure_paths(r, ax=None):
    """(a) desired and real object path, (b) the same near the contact point, (c) orientation,
    (d) end-effector paths."""
    plt = _plt()
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5), constrained_layout=True)
    a = ax[0, 0]
    a.plot(r.pose_des[:, 0], r.pose_des[:, 1], "k--", label="desired")
    a.plot(r.pose[:, 0], r.pose[:, 1], "C0", label="real")
    a.set_xlabel("x [m]"); a.set_ylabel("y [m]"); a.set_title("(a) object path"); a.axis("equal"); a.legend()
    a = ax[0, 1]
    wall = r.attrs.get("wall_params")
    if wall:
        c = np.array([wall["cx"], wall["cy"]])
        ph = r.pose_des[:, 2]
        xd = r.pose_des[:, 0] + np.cos(ph) * c[0] - np.sin(ph) * c[1]
        a.plot(r.t, xd, "k--", label="contact point x (desired)")
    a.plot(r.t, r.contact_point[:, 0], "C0", label="contact point x (real)")
    if wall:
        a.axhline(wall["wx"], color="k", lw=0.8, label="wall")
    cw = _contact_window(r)
    if cw:
        a.axvspan(*cw, color="0.9", label="in contact")
    a.set_xlabel("t [s]"); a.set_ylabel("[m]"); a.set_title("(b) at the contact point"); a.legend(fontsize=8)
    a = ax[1, 0]
    a.plot(r.t, np.degrees(r.pose_des[:, 2]), "k--", label="desired")
    a.plot(r.t, np.degrees(r.pose[:, 2]), "C0", label="real")
    a.set_xlabel("t [s]"); a.set_ylabel("phi [deg]"); a.set_title("(c) object orientation"); a.legend()
    a = ax[1, 1]
    for i in range(r.ee_pos.shape[1]):
        a.plot(r.ee_pos_des[:, i, 0], r.ee_pos_des[:, i, 1], "k--", lw=0.8)
        a.plot(r.ee_pos[:, i, 0], r.ee_pos[:, i, 1], f"C{i}", label=f"end-effector {i + 1}")
    a.set_xlabel("x [m]"); a.set_ylabel("y [m]"); a.set_title("(d) end-effector paths (dashed: desired)")
    a.axis("equal"); a.legend(fontsize=8)
    return fig


def figure_errors(r):
    """(a) end-effector tracking errors, (b) their velocity errors."""
    plt = _plt()
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    err = r.ee_pos_des - r.ee_pos
    derr = np.gradient(err, r.t, axis=0)
    for i in range(err.shape[1]):
        ax[0].plot(r.t, 1000 * err[:, i, 0], f"C{i}", label=f"ee{i + 1} x")
        ax[0].plot(r.t, 1000 * err[:, i, 1], f"C{i}--", label=f"ee{i + 1} y")
        ax[1].plot(r.t, 1000 * derr[:, i, 0], f"C{i}", label=f"ee{i + 1} x")
        ax[1].plot(r.t, 1000 * derr[:, i, 1], f"C{i}--", label=f"ee{i + 1} y")
    ax[0].set_title("(a) end-effector tracking errors [mm]"); ax[1].set_title("(b) velocity errors [mm/s]")
    for a in ax:
        a.set_xlabel("t [s]"); a.legend(fontsize=7, ncol=3); a.grid(alpha=0.3)
    return fig


def figure_forces(r):
    """(a) contact force, (b-d) force of each end-effector on the object."""
    plt = _plt()
    n = r.f_grasp.shape[1]
    fig, ax = plt.subplots(2, 2, figsize=(11, 8), constrained_layout=True)
    a = ax.flat[0]
    a.plot(r.t, r.f_contact[:, 0], label="fx"); a.plot(r.t, r.f_contact[:, 1], label="fy")
    a.set_title("(a) contact force on the object [N]"); a.legend()
    for i in range(min(n, 3)):
        a = ax.flat[i + 1]
        a.plot(r.t, r.f_grasp[:, i, 0], label="fx"); a.plot(r.t, r.f_grasp[:, i, 1], label="fy")
        if "grasp_wrenches" in r.signals:
            a.plot(r.t, r.signals["grasp_wrenches"][:, i, 2], "--", label="m [N m]")
        a.set_title(f"({'bcd'[i]}) force of end-effector {i + 1} on the object [N]"); a.legend()
    for a in ax.flat:
        a.set_xlabel("t [s]"); a.grid(alpha=0.3)
    return fig


def figure_internal(r):
    """(a) internal forces and their errors, (b-d) torques of each arm against the limits."""
    plt = _plt()
    n = r.f_grasp.shape[1]
    links = r.attrs.get("links", [])
    r_welds = r.attrs.get("welds") or []
    fig, ax = plt.subplots(2, 2, figsize=(11, 8), constrained_layout=True)
    a = ax.flat[0]
    for j in range(r.internal.shape[1]):
        lab = (f"t{links[j][0]}{links[j][1]}" if j < len(links)
               else f"m{r_welds[j - len(links)]} [N m]" if j - len(links) < len(r_welds) else f"t{j}")
        a.plot(r.t, r.internal[:, j] - r.internal_des[:, j], f"C{j}", label=f"{lab} error")
        a.plot(r.t, r.internal[:, j], f"C{j}:", lw=0.8, label=f"{lab}")
    a.set_title("(a) internal forces (dotted) and their errors [N; weld moments N m]"); a.legend(fontsize=7, ncol=2)
    lim = np.asarray(r.attrs.get("torque_limits", []))
    cols = arm_joint_columns(r.attrs.get("coordinate_names"), n)
    names = current_coordinate_names(r.attrs.get("coordinate_names"))
    for i in range(min(n, 3)):
        a = ax.flat[i + 1]
        for c, j in enumerate(cols[i]):
            a.plot(r.t, r.tau[:, j], label="tau" + names[j][len("theta"):] if names else f"tau_{i + 1}{c + 1}")
        if lim.size:
            a.axhline(lim[cols[i][0]], color="r", lw=0.6); a.axhline(-lim[cols[i][0]], color="r", lw=0.6)
        a.set_title(f"({'bcd'[i]}) torques of arm {i + 1} [N m] (red: limits)"); a.legend(fontsize=8)
    for a in ax.flat:
        a.set_xlabel("t [s]"); a.grid(alpha=0.3)
    return fig


FIGURES = {"paths": figure_paths, "errors": figure_errors, "forces": figure_forces, "internal": figure_internal}


def save_figures(r, outdir, prefix=None) -> list[Path]:
    """Write the four figures of a run as PNG into outdir; returns their paths."""
    plt = _plt()
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    prefix = prefix or r.attrs.get("scenario", "run")
    paths = []
    for name, fn in FIGURES.items():
        fig = fn(r)
        title = f"{r.attrs.get('scenario', '')}: {r.attrs.get('description', '')}"
        if not r.success:
            title += f" [stopped: {r.message}]"
        fig.suptitle(title, fontsize=10)
        p = outdir / f"{prefix}_{name}.png"
        fig.savefig(p, dpi=90)
        plt.close(fig)
        paths.append(p)
    return paths


def animate(r, system, path, fps=15, speed=4.0):
    """GIF of the arms carrying the object along the path (and into the wall)."""
    plt = _plt()
    from matplotlib.animation import FuncAnimation, PillowWriter
    P = system.param_dict()
    n = system.n_arms
    step = max(1, int(round(speed / fps / (r.t[1] - r.t[0]))))
    idx = np.arange(0, len(r.t), step)
    fig, a = plt.subplots(figsize=(6, 6))
    allx = np.r_[[P[f"arm{i + 1}.base_x"] for i in range(n)], r.ee_pos[:, :, 0].ravel()]
    ally = np.r_[[P[f"arm{i + 1}.base_y"] for i in range(n)], r.ee_pos[:, :, 1].ravel()]
    a.set_xlim(allx.min() - 0.4, allx.max() + 0.4); a.set_ylim(ally.min() - 0.4, ally.max() + 0.4)
    a.set_aspect("equal"); a.grid(alpha=0.3)
    wall = r.attrs.get("wall_params")
    if wall:
        a.axvline(wall["wx"], color="k", lw=3, alpha=0.6)
    a.plot(r.pose_des[:, 0], r.pose_des[:, 1], "k--", lw=0.7)
    lines = [a.plot([], [], "o-", lw=4, color=f"C{i}")[0] for i in range(n)]
    body = a.plot([], [], "k-", lw=2)[0]
    txt = a.text(0.02, 0.96, "", transform=a.transAxes)
    g = np.array([[P[f"arm{i + 1}.grasp_x"], P[f"arm{i + 1}.grasp_y"]] for i in range(n)])

    off = list(system.joint_offsets)
    nl = [a.n_links for a in system.spec.arms]

    def draw(k):
        q = r.q[k]
        for i in range(n):
            pts = [np.array([P[f"arm{i + 1}.base_x"], P[f"arm{i + 1}.base_y"]])]
            ang = 0.0
            for j in range(nl[i] - 1):  # every joint, then the recorded tip
                ang += q[off[i] + j]
                pts.append(pts[-1] + P[f"arm{i + 1}.l{j + 1}"] * np.array([np.cos(ang), np.sin(ang)]))
            pts.append(r.ee_pos[k, i])
            pts = np.array(pts)
            lines[i].set_data(pts[:, 0], pts[:, 1])
        x, y, phi = r.pose[k]
        R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
        pts = np.r_[g, g[:1]] @ R.T + [x, y]
        body.set_data(pts[:, 0], pts[:, 1])
        txt.set_text(f"t = {r.t[k]:5.1f} s   |F_contact| = {np.linalg.norm(r.f_contact[k]):6.1f} N")
        return lines + [body, txt]

    anim = FuncAnimation(fig, draw, frames=idx, blit=True)
    anim.save(path, writer=PillowWriter(fps=fps))
    plt.close(fig)
    return Path(path)


# ---------------------------------------------------------------------------------------------
# Sweep figures (a members table: one row per member, parameters and metrics)

def sweep_lines(df, param, metrics, by=None, path=None):
    """Each metric against one parameter (log axis if the parameter spans > 10x), one line per
    value of `by`."""
    plt = _plt()
    fig, ax = plt.subplots(1, len(metrics), figsize=(4.5 * len(metrics), 3.8), constrained_layout=True)
    ax = np.atleast_1d(ax)
    groups = [(None, df)] if by is None else list(df.groupby(by))
    for a, m in zip(ax, metrics):
        for key, g in groups:
            g = g[g["success"]].groupby(param)[m].mean()
            a.plot(g.index, g.values, "o-", label=None if key is None else f"{by} = {key:g}")
        if df[param].max() > 10 * max(df[param].min(), 1e-300):
            a.set_xscale("log")
        a.set_xlabel(param); a.set_title(m); a.grid(alpha=0.3)
        if by is not None:
            a.legend(fontsize=7)
    if path:
        fig.savefig(path, dpi=90); plt.close(fig)
    return fig


def sweep_heatmap(df, x, y, metric, path=None):
    """A metric over two parameters (mean over the other ones); failed members drawn as X."""
    plt = _plt()
    ok = df[df["success"]]
    piv = ok.pivot_table(index=y, columns=x, values=metric, aggfunc="mean")
    fig, a = plt.subplots(figsize=(5.5, 4.5), constrained_layout=True)
    im = a.imshow(piv.values, origin="lower", aspect="auto", cmap="viridis")
    a.set_xticks(range(len(piv.columns)), [f"{v:.3g}" for v in piv.columns])
    a.set_yticks(range(len(piv.index)), [f"{v:.3g}" for v in piv.index])
    bad = df[~df["success"]]
    for _, r in bad.iterrows():
        if r[x] in list(piv.columns) and r[y] in list(piv.index):
            a.plot(list(piv.columns).index(r[x]), list(piv.index).index(r[y]), "rx", ms=12)
    a.set_xlabel(x); a.set_ylabel(y); a.set_title(metric)
    fig.colorbar(im, ax=a)
    if path:
        fig.savefig(path, dpi=90); plt.close(fig)
    return fig


def pareto_front(df, objectives):
    """Members not dominated in `objectives` (all minimised): a boolean mask."""
    v = df[list(objectives)].to_numpy()
    ok = df["success"].to_numpy()
    keep = np.zeros(len(df), dtype=bool)
    for i in range(len(df)):
        if not ok[i]:
            continue
        dom = ok & np.all(v <= v[i], axis=1) & np.any(v < v[i], axis=1)
        keep[i] = not dom.any()
    return keep


def sweep_pareto(df, objectives=("ee_err_max", "contact_force_peak", "internal_err_max"), path=None):
    """Pairwise scatter of three objectives, the Pareto front highlighted."""
    plt = _plt()
    front = pareto_front(df, objectives)
    pairs = [(0, 1), (0, 2), (1, 2)]
    fig, ax = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
    for a, (i, j) in zip(ax, pairs):
        xi, yj = objectives[i], objectives[j]
        a.scatter(df.loc[df["success"], xi], df.loc[df["success"], yj], s=12, c="0.6", label="members")
        a.scatter(df.loc[front, xi], df.loc[front, yj], s=22, c="C3", label="Pareto front")
        a.set_xlabel(xi); a.set_ylabel(yj); a.grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    if path:
        fig.savefig(path, dpi=90); plt.close(fig)
    return fig


def stability_maps(tables, x, y, path=None, fixed=None, ncols=3):
    """Stability maps: one panel per table ({title: members DataFrame}), each member of the x-y
    grid coloured by stability_class. fixed: {param: value} selects a slice of larger grids
    (e.g. {"m_des": 10.0}). Axes are logarithmic where a parameter spans more than 10x."""
    plt = _plt()
    from matplotlib.patches import Patch
    colors = dict(STABILITY_CLASSES)
    n = len(tables)
    ncols = min(ncols, n)
    nrows = -(-n // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.6 * nrows), constrained_layout=True,
                             squeeze=False)
    for a, (title, df) in zip(axes.ravel(), tables.items()):
        for k, v in (fixed or {}).items():
            if k in df:
                df = df[np.isclose(df[k], v)]
        cls = stability_class(df)
        for name, c in STABILITY_CLASSES:
            sel = cls == name
            if sel.any():
                a.scatter(df.loc[sel, x], df.loc[sel, y], s=90, marker="s", c=c, edgecolors="k", linewidths=0.3)
        for ax_set, p in ((a.set_xscale, x), (a.set_yscale, y)):
            vals = df[p].to_numpy(dtype=float)
            if len(vals) and vals.min() > 0 and vals.max() > 10 * vals.min():
                ax_set("log")
        a.set_xlabel(x); a.set_ylabel(y); a.set_title(title, fontsize=10); a.grid(alpha=0.2)
    for a in axes.ravel()[n:]:
        a.axis("off")
    fig.legend(handles=[Patch(color=c, label=nm) for nm, c in STABILITY_CLASSES], loc="outside lower center",
               ncols=len(STABILITY_CLASSES), fontsize=9)
    if path:
        fig.savefig(path, dpi=90); plt.close(fig)
    return fig


