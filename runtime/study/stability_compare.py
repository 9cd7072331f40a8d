"""The linearised stability map against the simulated one (docs/stability.md).

The reproduction's stability maps (`make reproduce`, section "Stability maps") class every member
of a gain-study sweep by how its 40 s run ends: *settled*, *not settled*, *failed* or *refused*
(`coopdyn.plots.stability_class`). `compare_stability` runs the same members again, takes each
cell's equilibrium from the state its own simulated run settled in, linearises the sampled closed
loop there (`coopdyn.linearize`'s one-period map) and classes the cell by the spectral radius:

    df = coopdyn.compare_stability("aoc", "flexible", m_des=(10.0,))
    df[["Kp", "Kd", "sim_class", "rho", "lin_class", "agree"]]
    df["agree"].mean()                  # the share of cells classed alike

Why the equilibrium comes from the simulation: the runs end pressing the object into the wall,
whose penalty force has a kink where the penetration is zero; at low Kp the equilibrium lies
within micrometres of it (penetration about Kp 8.4 cm / K), and Newton's method started from
another cell's fixed point jumps across the kink and finds nothing. The simulated final state is
on the contact branch by construction, and its fixed-point residual is small wherever the run
settled.
"""
from __future__ import annotations

import time

import numpy as np

from . import linear as LZ
from ..loop import tasks
from .batch import rollout
from ..loop.plan import plan_run
from ..core.errors import StateError
from .classify import stability_class
from ..loop.scenario import scenario_args
from .sweep import load_sweep

LAWS = ("mic", "aoc", "oic")
GRASPS = ("rigid", "one_flexible", "flexible")
LIN_CLASSES = (("stable", "#4c9f70"), ("unstable", "#d1495b"), ("no equilibrium", "#9e9e9e"))
SIM_UNSTABLE = ("not settled", "failed")


def sweep_name(law: str, grasps: str = "flexible") -> str:
    """The bundled gain-study sweep of a built-in law and grasp set (``gain_study_aoc_flexible``).

    Parameters
    ----------
    law : {"mic", "aoc", "oic"}
    grasps : {"rigid", "one_flexible", "flexible"}

    Returns
    -------
    str
        The sweep's name (`coopdyn.sweep.bundled_sweeps`).

    Raises
    ------
    StateError
        An unknown law or grasp set.
    """
    if law not in LAWS:
        raise StateError(f"compare_stability: law must be one of {', '.join(LAWS)}, got {law!r}")
    if grasps not in GRASPS:
        raise StateError(f"compare_stability: grasps must be one of {', '.join(GRASPS)}, got {grasps!r}")
    return f"gain_study_{grasps}" if law == "mic" else f"gain_study_{law}_{grasps}"


def _members(d, m_des, grid):
    """{Kp, Kd, m_des: (N,) arrays}: the sweep's members at the given m_des, or the grid's product."""
    if grid is not None:
        axes = {k: np.asarray(grid[k], dtype=float).reshape(-1) for k in ("Kp", "Kd", "m_des")}
        mesh = np.meshgrid(*axes.values(), indexing="ij")
        return {k: m.reshape(-1) for k, m in zip(axes, mesh)}
    mem = {k: np.asarray(v, dtype=float) for k, v in d["members"].items()}
    if set(mem) != {"Kp", "Kd", "m_des"}:
        raise StateError(f"compare_stability: sweep '{d['name']}' varies {sorted(mem)}, not Kp, Kd and m_des")
    sel = np.zeros(mem["Kp"].size, dtype=bool)
    for m in np.atleast_1d(m_des):
        sel |= np.isclose(mem["m_des"], float(m), rtol=1e-6)
    if not sel.any():
        want = [float(v) for v in np.atleast_1d(m_des)]
        raise StateError(f"compare_stability: sweep '{d['name']}' has no members at m_des = {want} "
                         f"(its m_des: {sorted(set(mem['m_des'].tolist()))})")
    return {k: v[sel] for k, v in mem.items()}


def _depth(y, wp):
    """Penetration behind the wall [m] of the object pose y[0:3] (> 0 in contact; wall parameters
    (nx, ny, wx, wy, cx, cy, K, D) of the single wall)."""
    x, yy, phi = y[0], y[1], y[2]
    c, s = np.cos(phi), np.sin(phi)
    px, py = x + c * wp[4] - s * wp[5], yy + s * wp[4] + c * wp[5]
    return float(-(wp[0] * (px - wp[2]) + wp[1] * (py - wp[3])))


def _rho(A, held=()):
    """Spectral radius over the states that are neither inert nor held (`coopdyn.linear._live`)."""
    keep = LZ._live(A, held)
    return float(np.abs(np.linalg.eigvals(A[np.ix_(keep, keep)])).max())


def _with_law_states(period, x, a):
    """x with the law's states (not recorded by the runs) solved from the torque rows of the map:
    the held torques u must be what the law commands from (y, s, u). The law's commanded torques
    are affine in its states (the tension integral), so one least-squares step is exact."""
    ny, nx = period.ny, period.nx
    if nx == 0:
        return x
    fx, A = period(x, **a)
    rows = slice(ny + nx, None)
    ds = np.linalg.lstsq(A[rows, ny:ny + nx], -(fx[rows] - x[rows]), rcond=None)[0]
    x = x.copy()
    x[ny:ny + nx] += ds
    return x


def _newton(period, x, a, n, tol):
    """Newton's method on Phi(x) = x from x: at most n steps, until the residual is below tol
    max(1, max abs(x)). Returns (x, residual, steps, A at x)."""
    steps = 0
    fx, A = period(x, **a)
    res = float(np.abs(fx - x).max())
    while steps < n and np.isfinite(res) and np.all(np.isfinite(A)) and res > tol * max(1.0, np.abs(x).max()):
        x = x - np.linalg.lstsq(A - np.eye(len(x)), fx - x, rcond=None)[0]
        steps += 1
        fx, A = period(x, **a)
        res = float(np.abs(fx - x).max())
    return x, res, steps, A


def compare_stability(law: str = "mic", grasps: str = "flexible", *, m_des=(10.0,), grid: dict | None = None,
                      system=None, newton: int = 8, tol: float = 1e-9, threads: int | None = None,
                      tail: float = 2.0, anti_windup: bool = True):
    """Class each cell of a gain study by simulation and by the linearised one-period map.

    Runs the members of the bundled sweep ``gain_study_<law>_<grasps>`` (MIC's:
    ``gain_study_<grasps>``) at the given m_des, exactly as `make reproduce` runs them (same
    scenario, overrides and gains; the SIMD batch engine, so the same numbers), and classes each by
    `coopdyn.plots.stability_class`. Then, per cell, it finds the held end pose's equilibrium of
    the sampled closed loop (the map of `coopdyn.linearize`, the desired pose being the path's end
    pose) and classes the cell by the spectral radius rho of its Jacobian there.

    The equilibrium of a cell is searched by Newton's method (at most `newton` steps, with the
    map's Jacobian) from, in order, until one converges:

    1. the cell's own simulated final state: the plant state y at the end of the run and, as the
       held torques u, those its law commands there (the record's last row; at rest they are the
       torques applied over the last period); the law's states, which runs do not record, solved
       from the map's torque rows (the commanded torques are affine in the tension integral, so
       the held torques determine it);
    2. the equilibria found for other cells with the same Kp, nearest first in log distance over
       (Kd, m_des): at rest the damping does not act, so a row of equal Kp shares one equilibrium
       (the tables show it to about 1e-8); this serves the runs that did not settle;
    3. the equilibria found for any other cell, nearest first in log distance over (Kp, Kd,
       m_des).

    A start's result is accepted only if its residual is at most ``tol max(1, max abs(x))`` and it
    lies on the same side of the wall as the start (the penetration keeps its sign: no step
    through the contact's kink). A cell where no start converges is classed "no equilibrium".
    Where a run settled, its final state is within the residual ``residual_sim`` of a fixed point
    and Newton moves it little (column ``moved``: nanometres where the slowest mode decays in a
    second, millimetres where it takes tens of seconds and the run has not finished settling).

    Parameters
    ----------
    law : {"mic", "aoc", "oic"}
        The built-in law.
    grasps : {"rigid", "one_flexible", "flexible"}
        The grasp set of the gain study (its sweep file fixes the scenario).
    m_des : sequence of float
        Target masses [kg] of the sweep's grid to take (10, 31.6 or 100); ignored with `grid`.
    grid : dict, optional
        ``{"Kp": (a,), "Kd": (b,), "m_des": (c,)}`` [N/m, N s/m, kg]: run this Cartesian product
        instead of the sweep's members (same scenario and overrides), e.g. a small grid in tests.
    system : System, optional
        A loaded system to reuse.
    newton : int
        At most this many Newton steps from each start.
    tol : float
        Newton stops, and a point is accepted, when max abs(Phi(x) - x) <= tol max(1, max abs(x)).
    threads : int, optional
        Threads of the batch engine (default the CPU count).
    tail : float
        The final window [s] in which the runs' lowest penetration and oscillation amplitude are
        measured (the `stable` metric's window is 2 s).
    anti_windup : bool
        Hold the law's anti-windup states (the tension integral) while a torque is at its limit,
        as the compiled loop and `coopdyn.linearize` do (the map's input anti_windup = 1); their
        eigenvalues 1 are then left out of the spectrum. False: the map always advances them (its
        fixed points then need zero tension error, which a saturated run need not reach).

    Returns
    -------
    pandas.DataFrame
        One row per cell (N rows, Kp slowest, as the sweep orders them), with columns

        - ``Kp`` [N/m], ``Kd`` [N s/m], ``m_des`` [kg];
        - ``sim_class``: the simulated class (settled, not settled, failed, refused), ``message``;
        - ``rho``: spectral radius of the Jacobian at the equilibrium (per control period,
          dimensionless; NaN without one), ``lin_class``: stable (rho < 1), unstable or
          no equilibrium;
        - ``agree``: settled and stable, or (not settled or failed) and unstable;
        - ``time_constant`` [s]: T / abs(ln rho), T the control period: the e-folding time of the
          slowest mode (decay if stable, growth if unstable);
        - ``residual_sim``: max abs(Phi(x) - x) at the simulated final state (law states solved;
          NaN if the run did not complete), ``rho_sim``: the spectral radius there, unpolished;
        - ``residual``: the same at the equilibrium used, ``newton_steps``, ``start`` ("own",
          "same Kp" or "other cell": where Newton started), ``moved`` [m, rad]: max abs of the
          equilibrium's coordinates minus the run's final ones (NaN unless ``start == "own"``);
        - ``penetration`` [m]: depth behind the wall at the equilibrium (> 0 in contact; it is
          the linearisation's validity radius for motion into free space),
          ``min_penetration_tail`` [m]: the run's lowest depth in its last `tail` seconds
          (<= 0: it left the wall), ``amplitude_tail`` [m]: the largest distance of the object's
          centre from its final position in that window;
        - ``saturated``: a torque is at its limit at the equilibrium; ``aw_drift``: the rate
          [state units/s] at which the map of `coopdyn.linearize` would advance the anti-windup
          states there, max over them (for the built-in laws the largest tension error [N] the
          frozen integral leaves; 0 where nothing saturates).

        ``df.attrs`` holds ``law``, ``grasps``, ``sweep``, ``scenario``, ``overrides`` (the sweep's
        scenario and fixed fields), ``held_pose`` (x, y [m], phi [rad]), ``control_dt`` [s], ``hold_window``
        [s] (how long the run holds the end pose after the path ends), ``commanded_depth`` [m]
        (the desired pose's depth behind the wall), ``wall_stiffness`` [N/m], ``equilibria``
        (N lists of n floats: each cell's x*, NaN without one), ``state_names`` (n) and
        ``seconds`` (time taken).

    Raises
    ------
    StateError
        An unknown law or grasp set, no sweep members at `m_des`, or a scenario whose path has
        not ended when the run does (its end state is then no equilibrium of the held pose).
    KernelError
        The one-period map is not generated yet and coopdyn_derive is not installed.
    """
    import pandas as pd
    t_start = time.perf_counter()
    name = sweep_name(law, grasps)
    d = load_sweep(name)
    scenario, fixed = d["scenario"], dict(d.get("set") or {})
    members = _members(d, m_des, grid)
    # the held end pose: the desired pose when the runs end, which must be at rest by then
    system, kw_run = scenario_args(scenario, system=system, **fixed)
    duration = float(kw_run["duration"])
    data = tasks.plan_path(kw_run.get("path") or {}, system.initial_state()[0][-system.layout.pose_size:])
    pose_end, vel_end, acc_end = (v[0] for v in tasks.evaluate(data, [duration]))
    if np.abs(vel_end).max() > 1e-12 or np.abs(acc_end).max() > 1e-12:
        raise StateError(f"compare_stability: the path of '{scenario}' is still moving at the end of the run "
                         f"(t = {duration:g} s): the final state is no equilibrium of a held pose")
    hold = duration - min(duration, tasks.duration_hint(data))
    s, kw, ini = LZ._held(scenario, pose_end, system, fixed, 1.0)
    cache = {}
    plan0 = plan_run(s, initial=ini, _cache=cache, **{k: v for k, v in kw.items() if k != "params"})
    period = LZ._Period(plan0.system, plan0)
    aw = LZ.held_states(plan0.law, period.ny, np.r_[np.zeros(period.ny + period.nx), s.torque_limits],
                        s.torque_limits)  # the law's anti-windup states (those held when saturated)
    T = plan0.dt * plan0.n_sub
    ny, nx = period.ny, period.nx

    # the simulated runs, keeping the last `tail` seconds of every member
    every = max(1, int(round(T / plan0.dt)) * max(1, int(round(0.01 / T))))
    b = rollout(scenario, params=members, overrides=fixed, record=every, system=system, threads=threads)
    sim_class = stability_class(b.metrics)
    n = len(b)

    def held(fx):  # the anti-windup states the loop holds at a point whose next torques are fx's
        return LZ.held_states(plan0.law, ny, fx, s.torque_limits) if anti_windup else ()

    final = [None] * n  # (x with law states solved, residual, rho) of each completed run
    rows = []
    inputs = []
    for i in range(n):
        p = {k: float(members[k][i]) for k in ("Kp", "Kd", "m_des")}
        plan = plan_run(s, initial=ini, params=p, _cache=cache, **{k: v for k, v in kw.items() if k != "params"})
        inputs.append(dict(LZ._inputs(plan), anti_windup=float(anti_windup)))
    for i in range(n):
        r = b.signals[i]
        row = {k: float(members[k][i]) for k in ("Kp", "Kd", "m_des")}
        row.update(sim_class=str(sim_class[i]), message=str(b.metrics["message"].iloc[i]),
                   residual_sim=np.nan, rho_sim=np.nan, min_penetration_tail=np.nan, amplitude_tail=np.nan)
        if r is not None and len(r):
            late = r.t >= r.t[-1] - tail
            row["min_penetration_tail"] = float(np.min(r.penetration[late]))
            row["amplitude_tail"] = float(np.linalg.norm(r.pose[late, :2] - r.pose[-1, :2], axis=1).max())
        if r is not None and r.success:
            x = np.r_[r.signals["y_final"], np.zeros(nx), r.tau[-1]]
            x = _with_law_states(period, x, inputs[i])
            fx, A = period(x, **inputs[i])
            final[i] = x
            row["residual_sim"] = float(np.abs(fx - x).max())
            row["rho_sim"] = _rho(A, held(fx)) if np.all(np.isfinite(A)) else np.nan
        rows.append(row)

    logs = np.log(np.c_[members["Kp"], members["Kd"], members["m_des"]])
    found = [None] * n  # (start, x*, residual, steps, A)

    def solve(i, label, x0):
        x, res, steps, A = _newton(period, x0.copy(), inputs[i], newton, 1e-2 * tol)
        if (np.isfinite(res) and res <= tol * max(1.0, np.abs(x).max()) and np.all(np.isfinite(A))
                and np.sign(_depth(x, plan0.wp)) == np.sign(_depth(x0, plan0.wp))):
            found[i] = (label, x, res, steps, A)
        return found[i] is not None

    for i in range(n):  # 1. from the cell's own final state
        if final[i] is not None:
            solve(i, "own", final[i])
    grew = True
    while grew:  # 2. from the equilibria found, nearest first (same Kp first), until no more are found
        grew = False
        for i in range(n):
            if found[i] is not None:
                continue
            have = [j for j in range(n) if found[j] is not None]
            same = sorted((j for j in have if np.isclose(members["Kp"][j], members["Kp"][i])),
                          key=lambda j: float(np.abs(logs[j, 1:] - logs[i, 1:]).sum()))
            other = sorted((j for j in have if j not in same), key=lambda j: float(np.abs(logs[j] - logs[i]).sum()))
            for label, js in (("same Kp", same[:3]), ("other cell", other[:3])):
                if any(solve(i, label, found[j][1]) for j in js):
                    grew = True
                    break
    for i in range(n):
        row = rows[i]
        if found[i] is None:
            row.update(rho=np.nan, lin_class="no equilibrium", residual=np.nan, newton_steps=np.nan, start="",
                       moved=np.nan, penetration=np.nan, saturated=False, time_constant=np.nan, aw_drift=np.nan)
        else:
            label, x, res, steps, A = found[i]
            fx, _ = period(x, **inputs[i])
            rho = _rho(A, held(fx))
            u = x[ny + nx:]
            plain, _ = period(x, **dict(inputs[i], anti_windup=0.0))  # the anti-windup states advancing
            row["aw_drift"] = float(np.abs(plain[aw] - x[aw]).max() / T) if aw else 0.0
            moved = float(np.abs(x[:ny // 2] - final[i][:ny // 2]).max()) if label == "own" else np.nan
            row.update(rho=rho, lin_class="stable" if rho < 1.0 else "unstable", residual=res, newton_steps=steps,
                       start=label, moved=moved,
                       penetration=_depth(x, plan0.wp),
                       saturated=bool(np.any(np.abs(u) >= s.torque_limits * (1 - 1e-12))),
                       time_constant=float(T / abs(np.log(rho))) if rho != 1.0 else np.inf)
        row["agree"] = bool((row["sim_class"] == "settled" and row["lin_class"] == "stable")
                            or (row["sim_class"] in SIM_UNSTABLE and row["lin_class"] == "unstable"))
    equilibria = [(f[1] if f is not None else np.full(period.n, np.nan)).tolist() for f in found]
    cols = ["Kp", "Kd", "m_des", "sim_class", "rho", "lin_class", "agree", "time_constant", "residual_sim", "rho_sim",
            "residual", "newton_steps", "start", "moved", "penetration", "min_penetration_tail", "amplitude_tail",
            "saturated", "aw_drift", "message"]
    df = pd.DataFrame(rows)[cols]
    df.attrs.update(law=law, grasps=grasps, sweep=name, control_dt=T, hold_window=hold, equilibria=equilibria,
                    commanded_depth=_depth(pose_end, plan0.wp), wall_stiffness=float(plan0.wp[6]),
                    scenario=str(scenario), overrides=fixed, held_pose=[float(v) for v in pose_end],
                    state_names=_names(plan0, period), seconds=time.perf_counter() - t_start)
    return df


def _names(plan, period):
    return ([f"y[{i}]" for i in range(period.ny)] + [f"{nm}[{j}]" for nm, sz, _ in plan.law.states for j in range(sz)]
            + [f"u[{c}]" for c in plan.system.coordinate_names[:plan.system.nj]])


SLOW_FACTOR = 10.0  # a mode is "slow" if it grows or decays by less than this while the run holds the end pose


def reasons(df) -> "object":
    """Why each disagreeing cell of a `compare_stability` table disagrees, as far as its numbers
    tell.

    The categories, tried in this order:

    - ``"no equilibrium"``: Newton's method found no fixed point from any start;
    - ``"saturated"``: a torque is at its limit at the equilibrium. The map is not
      differentiable there (A holds the saturated torques constant), and the loop freezes the
      anti-windup states, so the resting states are not isolated: the frozen tension integral
      remembers when the joints saturated, and the equilibrium found (the run's own, or another
      cell's) is one of a family. A run can also end in a small oscillation in and out of the
      limits that the settled criterion (object velocity error under 0.01 m/s, angular under
      1 deg/s) accepts;
    - ``"slow"``: the slowest mode grows or decays by less than a factor `SLOW_FACTOR` (10)
      while the run holds the end pose (``df.attrs["hold_window"]`` seconds): ``time_constant >
      hold_window / ln 10``; a run of that length cannot tell growth from decay (`recheck` runs
      such cells longer);
    - ``"left the wall"``: linearly stable, but the run left the wall in its last seconds: a
      bouncing oscillation through the contact's kink, which the linearisation on the contact
      branch cannot see;
    - ``"not decayed"``: linearly stable and in contact, but the run still moves at its end;
    - ``"unexplained"``: none of these.

    Parameters
    ----------
    df : pandas.DataFrame
        A table of `compare_stability` (N rows).

    Returns
    -------
    pandas.Series of str, (N,)
        The category of each row, ``""`` where the cell agrees.
    """
    import pandas as pd
    slow = float(df.attrs.get("hold_window", np.inf)) / np.log(SLOW_FACTOR)
    out = []
    for _, r in df.iterrows():
        if r["agree"]:
            out.append("")
        elif r["lin_class"] == "no equilibrium":
            out.append("no equilibrium")
        elif r["saturated"]:
            out.append("saturated")
        elif r["time_constant"] > slow:
            out.append("slow")
        elif r["lin_class"] == "stable" and r["min_penetration_tail"] <= 0:
            out.append("left the wall")
        elif r["lin_class"] == "stable":
            out.append("not decayed")
        else:
            out.append("unexplained")
    return pd.Series(out, index=df.index, dtype=object)


def recheck(df, rows=None, *, extra: float = 60.0, system=None, threads: int | None = None, window: float = 2.0,
            bound: float = 0.01):
    """Run cells of a `compare_stability` table again, holding the end pose `extra` seconds
    longer, and measure how the distance from the equilibrium grows or decays.

    The distance is the largest abs of the coordinates z (object pose and joint angles) minus the
    equilibrium's; its envelope is its maximum over consecutive windows of `window` seconds from
    the end of the original run on. The measured time constant is 1 / slope of ln(envelope)
    against time (least squares) over the windows where the envelope is below `bound` (the
    oscillation still small, so linear): positive for growth, negative for decay, to set against
    the linear map's ``time_constant`` (a small oscillation follows its slowest mode once the
    faster ones have died out).

    Parameters
    ----------
    df : pandas.DataFrame
        A table of `compare_stability` (its ``attrs`` name the sweep and hold the equilibria).
    rows : sequence of int, optional
        Row labels of `df` to run; default the disagreeing rows with an equilibrium.
    extra : float
        Seconds added to the run [s].
    system : System, optional
        A loaded system to reuse.
    threads : int, optional
        Threads of the batch engine.
    window : float
        Length of the envelope's windows [s].
    bound : float
        Envelopes at or above this [m, rad] are left out of the fit.

    Returns
    -------
    pandas.DataFrame
        One row per cell run (index: its row label in `df`): ``Kp``, ``Kd``, ``m_des``,
        ``lin_class``, ``time_constant`` [s] (the linear map's), ``sim_class`` (the original
        run's), ``sim_class_long`` (the longer run's), ``d1``, ``d2`` [m, rad] (the envelope in the
        first and the last window), ``n_fit`` (windows in the fit), ``measured_time_constant`` [s]
        (signed: > 0 growth; NaN with fewer than 3 windows).

    Raises
    ------
    StateError
        `df` is not a table of `compare_stability`.
    """
    import pandas as pd
    if "equilibria" not in df.attrs or "sweep" not in df.attrs:
        raise StateError("recheck: expected a table of compare_stability (its attrs hold the sweep and equilibria)")
    if rows is None:
        rows = [i for i in df.index if not df.at[i, "agree"] and df.at[i, "lin_class"] != "no equilibrium"]
    rows = list(rows)
    cols = ["Kp", "Kd", "m_des", "lin_class", "time_constant", "sim_class", "sim_class_long", "d1", "d2", "n_fit",
            "measured_time_constant"]
    if not rows:
        return pd.DataFrame(columns=cols)
    d = load_sweep(df.attrs["sweep"])
    fixed = dict(d.get("set") or {})
    system, kw = scenario_args(d["scenario"], system=system, **fixed)
    duration = float(kw["duration"])
    mode = system.mode(kw.get("grasps"))
    idx = system.z_indices(mode)
    params = {k: df.loc[rows, k].to_numpy(dtype=float) for k in ("Kp", "Kd", "m_des")}
    every = max(1, int(round(0.01 / kw["dt"])))
    b = rollout(d["scenario"], params=params, overrides={**fixed, "duration": duration + extra}, record=every,
                system=system, threads=threads)
    long_class = stability_class(b.metrics)
    out = []
    for k, i in enumerate(rows):
        r = b.signals[k]
        z_star = np.asarray(df.attrs["equilibria"][df.index.get_loc(i)][:len(idx)])
        d1 = d2 = tc = np.nan
        n_fit = 0
        if r is not None and len(r):
            dist = np.abs(r.q[:, idx] - z_star).max(axis=1)
            edges = np.arange(duration - window, r.t[-1] - 1e-9, window)
            sel = [(r.t > e) & (r.t <= e + window + 1e-9) for e in edges]
            env = np.array([dist[w].max() if w.any() else np.nan for w in sel])
            mid = edges + 0.5 * window
            if env.size:
                d1, d2 = float(env[0]), float(env[-1]) if r.success else np.nan
            fit = np.isfinite(env) & (env > 0) & (env < bound)
            n_fit = int(fit.sum())
            if n_fit >= 3:
                slope = np.polyfit(mid[fit], np.log(env[fit]), 1)[0]
                tc = float(1.0 / slope) if slope != 0 else np.inf
        out.append({"Kp": params["Kp"][k], "Kd": params["Kd"][k], "m_des": params["m_des"][k],
                    "lin_class": df.at[i, "lin_class"], "time_constant": df.at[i, "time_constant"],
                    "sim_class": df.at[i, "sim_class"], "sim_class_long": str(long_class[k]), "d1": d1, "d2": d2,
                    "n_fit": n_fit, "measured_time_constant": tc})
    return pd.DataFrame(out, index=rows)[cols]


def comparison_figure(tables: dict, path=None):
    """Side-by-side maps: per table ({title: compare_stability table}) the simulated classes (left)
    and the linear classes (right) over Kp x Kd, cells where they disagree outlined in black; the
    linear panel is annotated with (rho - 1) x 1e4.

    Parameters
    ----------
    tables : dict of str to pandas.DataFrame
        Tables of `compare_stability`, each at one m_des.
    path : path, optional
        Write the figure there (PNG) and close it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    from .classify import STABILITY_CLASSES
    sim_c, lin_c = dict(STABILITY_CLASSES), dict(LIN_CLASSES)
    n = len(tables)
    fig, axes = plt.subplots(n, 2, figsize=(9.6, 3.7 * n), constrained_layout=True, squeeze=False)
    for (a_sim, a_lin), (title, df) in zip(axes, tables.items()):
        kps, kds = sorted(df["Kp"].unique()), sorted(df["Kd"].unique())
        ix = [kps.index(v) for v in df["Kp"]]
        iy = [kds.index(v) for v in df["Kd"]]
        edge = np.where(df["agree"], "0.5", "k")
        lw = np.where(df["agree"], 0.3, 2.2)
        a_sim.scatter(ix, iy, s=260, marker="s", c=[sim_c[c] for c in df["sim_class"]], edgecolors=edge, linewidths=lw)
        a_lin.scatter(ix, iy, s=260, marker="s", c=[lin_c[c] for c in df["lin_class"]], edgecolors=edge, linewidths=lw)
        for x, y, rho in zip(ix, iy, df["rho"]):
            if np.isfinite(rho):
                a_lin.text(x, y, f"{(rho - 1) * 1e4:.1f}", ha="center", va="center", fontsize=5.5)
        for a, what in ((a_sim, "simulated"), (a_lin, "linearised, (rho - 1) x 1e4")):
            a.set_xticks(range(len(kps)), [f"{v:.3g}" for v in kps], fontsize=7)
            a.set_yticks(range(len(kds)), [f"{v:.3g}" for v in kds], fontsize=7)
            a.set_xlim(-0.6, len(kps) - 0.4)
            a.set_ylim(-0.6, len(kds) - 0.4)
            a.set_xlabel("Kp [N/m]")
            a.set_ylabel("Kd [N s/m]")
            a.set_title(f"{title}: {what}", fontsize=9)
    handles = ([Patch(color=c, label=f"sim: {nm}") for nm, c in STABILITY_CLASSES[:3]]
               + [Patch(color=c, label=f"linear: {nm}") for nm, c in LIN_CLASSES]
               + [Patch(facecolor="w", edgecolor="k", linewidth=2, label="classes differ")])
    fig.legend(handles=handles, loc="outside lower center", ncols=4, fontsize=8)
    if path:
        fig.savefig(path, dpi=90)
        plt.close(fig)
    return fig
