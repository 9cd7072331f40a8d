"""The `coopdyn` command. User errors print a message and exit 2, never a traceback."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from .._version import __version__
from ..core.errors import CoopdynError, SimulationError


def metrics_table(m: dict) -> str:
    """Metrics as a table of name, value and unit (units from coopdyn.metrics.describe)."""
    from ..loop.metrics import DERIVED, describe, metric_names
    n_arms = sum(1 for k in m if k.startswith("torque_peak_arm"))
    order = [k for k in metric_names(n_arms) if k in m] + [k for k in m if k not in metric_names(n_arms)]
    rows = []
    for k in order:
        try:
            unit = "-" if k in DERIVED else describe(k).split(",")[0]
        except KeyError:
            unit = ""
        rows.append((k, f"{m[k]:.4g}", unit))
    w = max([len("metric")] + [len(r[0]) for r in rows])
    wv = max([len("value")] + [len(r[1]) for r in rows])
    lines = [f"  {'metric':{w}s}  {'value':>{wv}s}  unit", f"  {'-' * w}  {'-' * wv}  ----"]
    lines += [f"  {k:{w}s}  {v:>{wv}s}  {u}" for k, v, u in rows]
    return "\n".join(lines)


def _cmd_scenario(a):
    from ..loop.metrics import run_metrics
    from .plots import save_figures
    from ..loop.scenario import run_scenario
    out = Path(a.out if a.out != "run.npz" else f"out/{Path(a.scenario).stem}")
    if out.suffix:
        raise CoopdynError(f"argument '--out': with a scenario, expected a folder for the result and figures, got '{a.out}'")
    ignored = [f"--{k}" for k in ("system", "twist", "kp", "kd", "figure") if getattr(a, k) is not None]
    if tuple(a.wrench) != (0.0, 0.0, 0.0):
        ignored.append("--wrench")
    if ignored:
        raise CoopdynError(f"{', '.join(ignored)}: options of the joint-PD simulation, not of a scenario; "
                           f"set them in a scenario file (or drop SCENARIO)")
    over = {k: v for k, v in (("duration", a.duration), ("dt", a.dt), ("grasps", a.grasps)) if v is not None}
    t0 = time.perf_counter()
    failed = None
    try:
        res = run_scenario(a.scenario, record_every=a.every, raise_on_failure=True, **over)
    except SimulationError as e:
        failed, res = e, e.result
    wall = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    try:
        path = res.save(out / f"{res.attrs['scenario']}.npz")
    except OSError as e:
        raise CoopdynError(f"cannot write into '{out}': {e}") from None
    print(f"{res.attrs['scenario']}: {len(res)} samples, {res.t[-1] if len(res) else 0:.3f} s simulated in {wall:.3f} s")
    written = [("result", path)]
    if len(res) > 1:
        print(metrics_table(run_metrics(res)))
        if not a.no_figures:
            written += [("figure", p) for p in save_figures(res, out)]
    print("files written:")
    for what, p in written:
        print(f"  {what:6s} {p}")
    if failed:
        print(f"error: {failed}", file=sys.stderr)
        return 3
    return 0


def _cmd_simulate(a):
    if a.scenario:
        return _cmd_scenario(a)
    from ..loop.simulate import simulate
    from ..model.system import load_system
    out_path = Path(a.out)
    if out_path.suffix not in (".npz", ".mat", ""):
        raise CoopdynError(f"argument '--out': expected a .npz or .mat file name, got '{a.out}'")
    if a.figure and Path(a.figure).suffix.lower() not in (".png", ".pdf", ".svg"):
        raise CoopdynError(f"argument '--figure': expected a .png, .pdf or .svg file name, got '{a.figure}'")
    system = load_system(a.system, generated=a.generated)
    initial = None
    if a.twist is not None:
        q0, _ = system.initial_state()
        initial = system.consistent_state(q0[-system.layout.pose_size:], a.twist)
    t0 = time.perf_counter()
    failed = None
    try:
        res = simulate(system, 10.0 if a.duration is None else a.duration, 1e-3 if a.dt is None else a.dt,
                       grasps=a.grasps, initial=initial, wrench=a.wrench,
                       kp=400.0 if a.kp is None else a.kp, kd=40.0 if a.kd is None else a.kd,
                       record_every=a.every or 1)
    except SimulationError as e:
        failed, res = e, e.result
    wall = time.perf_counter() - t0
    try:
        out = res.save(a.out)
    except OSError as e:
        raise CoopdynError(f"cannot write the result file '{a.out}': {e}") from None
    span = f"{res.t[-1]:.3f} s" if len(res) else "no time (stopped at the first step)"
    print(f"{system.name} grasps {res.attrs['grasps']}: {len(res)} samples over {span} "
          f"simulated in {wall:.3f} s -> {out}")
    if len(res):
        print(f"  max constraint residual {res.constraint_residual.max():.2e} m, "
              f"energy {res.energy[0]:.6g} -> {res.energy[-1]:.6g} J, "
              f"peak |grasp force| {np.abs(res.f_grasp).max():.4g} N")
    if a.figure and len(res) > 1:
        try:
            res.plot(a.figure)
        except OSError as e:
            raise CoopdynError(f"cannot write the figure '{a.figure}': {e}") from None
        print(f"  figure -> {a.figure}")
    if failed:
        print(f"error: {failed}", file=sys.stderr)
        return 3
    return 0


def _cmd_info(a):
    from ..model.system import load_system
    s = load_system(a.system, generated=a.generated)
    man = s.manifest
    info = {"system": s.name, "source": s.spec.source, "arms": s.n_arms, "grasps": s.mode(),
            "coordinates": list(s.coordinate_names), "internal_force_links": [[i + 1, j + 1] for i, j in s.links],
            "kernels_folder": str(s._shared["folder"]), "inputs_hash": s.inputs_hash,
            "modes_generated": sorted(man["modes"]),
            "kernel_instructions": {k["name"]: k["n_instructions"] for k in man["kernels"]}}
    if a.json:
        print(json.dumps(info, indent=1))
    else:
        for k, v in info.items():
            if k == "kernel_instructions":
                print("kernel instructions:")
                for nm, c in v.items():
                    print(f"  {nm:32s} {c}")
            else:
                print(f"{k}: {v}")
    return 0


def _cmd_build(a):
    from ..model.system import load_system
    t0 = time.perf_counter()
    s = load_system(a.system, generated=a.generated)
    s.build("all" if a.all else [s.mode()], batch=a.batch)
    print(f"built kernels of {s.name} in {time.perf_counter() - t0:.1f} s")
    return 0


def _cmd_generate(a):
    try:
        from coopdyn_derive.__main__ import main as derive_main
        import casadi  # noqa: F401  (fail early with the install hint)
        import sympy  # noqa: F401
    except ImportError as e:
        raise CoopdynError(f"`coopdyn generate` needs the generator: pip install 'coopdyn[derive]' ({e})") from None
    from ..model.build import cache_dir
    out = a.out or cache_dir() / "generated"
    return derive_main([str(f) for f in a.systems] + ["--out", str(out)])


def _cmd_sweep(a):
    from ..study.sweep import read_sweep, run_sweep
    out = run_sweep(a.sweep, a.out, confirm=a.yes, threads=a.threads, scheduler=a.scheduler)
    df = read_sweep(out)
    print(f"{out}: {len(df)} members ({int((~df['success']).sum())} failed) -> {out / 'members.csv'}")
    return 0


def _cmd_tune(a):
    from ..study.tune import TUNE_ARGS, load_tune, tune
    spec = load_tune(a.tune)
    out = Path(a.out or Path("out") / "tune" / spec["name"])
    if out.suffix:
        raise CoopdynError(f"argument '--out': expected a folder for the history, best parameters and figure, "
                           f"got '{a.out}'")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise CoopdynError(f"cannot create '{out}': {e}") from None
    res = tune(**{k: spec[k] for k in TUNE_ARGS if k in spec}, progress=not a.quiet)
    written = []
    try:
        written.append(("history", res.to_csv(out / "history.csv")))
        written.append(("best", res.to_toml(out / "best.toml")))
        if not a.no_plot:
            res.plot(out / "tune.png")
            written.append(("figure", out / "tune.png"))
    except OSError as e:
        raise CoopdynError(f"cannot write into '{out}': {e}") from None
    n = len(res.starts)
    print(f"{spec['name']}: {res.method} on {spec['scenario']}, {n} start{'s' if n != 1 else ''}, "
          f"{res.n_simulations} simulations in {res.seconds:.1f} s")
    print(f"  objective {res.start_objective:.6g} (start) -> {res.objective:.6g} (best)")
    w = max(len("parameter"), *(len(k) for k in res.best))
    print(f"  {'parameter':{w}s}  {'start':>10s}  {'best':>10s}  bounds")
    for k in res.best:
        lo, hi = res.bounds[k]
        print(f"  {k:{w}s}  {res.start[k]:10.4g}  {res.best[k]:10.4g}  [{lo:g}, {hi:g}]")
    for k, ub in res.constraints.items():
        print(f"  constraint {k} = {res.terms.get(k, float('nan')):.6g} (bound {ub:g})")
    print(f"  optimiser: {res.message}")
    print("files written:")
    for what, p in written:
        print(f"  {what:7s} {p}")
    if not np.isfinite(res.objective):
        print("error: no run of the tuning succeeded", file=sys.stderr)
        return 3
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="coopdyn", description="Cooperative manipulation dynamics.")
    ap.add_argument("--version", action="version", version=f"coopdyn {__version__}")
    sub = ap.add_subparsers(dest="cmd", required=True)

    def common(p):
        p.add_argument("--system", default=None,
                       help="system file (.toml) or bundled system name (default three_arm)")
        p.add_argument("--generated", default=None, type=Path, help="extra folder of generated kernels")

    p = sub.add_parser("simulate", help="run a scenario (controller, path, obstacle) or simulate a system "
                                        "under the built-in joint PD; write results and figures")
    p.add_argument("scenario", nargs="?", default=None,
                   help="a bundled scenario name (e.g. mic_flexible_contact) or a scenario .toml; results and "
                        "figures go to --out (default out/<scenario>/)")
    p.add_argument("--no-figures", action="store_true", help="with a scenario: skip the figures")
    common(p)
    p.add_argument("--duration", type=float, default=None, help="s (default 10, or the scenario's)")
    p.add_argument("--dt", type=float, default=None, help="RK4 step, s (default 1e-3, or the scenario's)")
    p.add_argument("--grasps", default=None, help="e.g. RFR (R rigid, F flexible); default the file's")
    p.add_argument("--twist", type=float, nargs=3, default=None, metavar=("VX", "VY", "OMEGA"),
                   help="initial object twist (m/s, m/s, rad/s); default at rest")
    p.add_argument("--wrench", type=float, nargs=3, default=(0.0, 0.0, 0.0), metavar=("FX", "FY", "MZ"),
                   help="constant external wrench on the object (N, N, N m)")
    p.add_argument("--kp", type=float, default=None, help="joint PD stiffness, N m/rad (default 400)")
    p.add_argument("--kd", type=float, default=None, help="joint PD damping, N m s/rad (default 40)")
    p.add_argument("--every", type=int, default=None, help="record every k-th step (default 1, or the scenario's)")
    p.add_argument("--out", default="run.npz", help="result file, .npz or .mat (default run.npz)")
    p.add_argument("--figure", default=None, help="write an overview figure (PNG) here")
    p.set_defaults(fn=_cmd_simulate)

    p = sub.add_parser("sweep", help="run (or resume) a parameter sweep of a scenario; write members.csv/.parquet")
    p.add_argument("sweep", help="a sweep .toml or a bundled sweep name")
    p.add_argument("--out", type=Path, default=None, help="output folder (default out/sweeps/NAME)")
    p.add_argument("--yes", action="store_true", help="run sweeps larger than 10000 members")
    p.add_argument("--threads", type=int, default=None, help="worker threads (default: CPU count)")
    p.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                   help="run chunks of members on an existing Dask cluster (needs dask[distributed])")
    p.set_defaults(fn=_cmd_sweep)

    p = sub.add_parser("tune", help="tune a scenario's parameters by gradient-based optimisation on the "
                                    "sensitivities; write history.csv, best.toml and tune.png")
    p.add_argument("tune", help="a tune .toml (scenario, [params] bounds, [objective], [constraints], method; "
                                "docs/tuning.md)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default out/tune/NAME)")
    p.add_argument("--no-plot", action="store_true", help="skip the figure (and its two runs)")
    p.add_argument("--quiet", action="store_true", help="no progress line per simulation")
    p.set_defaults(fn=_cmd_tune)

    p = sub.add_parser("info", help="show a system's coordinates, kernels and their operation counts")
    common(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(fn=_cmd_info)

    p = sub.add_parser("build", help="compile a system's kernels now (otherwise done on first use)")
    common(p)
    p.add_argument("--all", action="store_true", help="every grasp mode, not only the file's")
    p.add_argument("--batch", action="store_true", help="also the SIMD batch loops (coopdyn.rollout, sweeps)")
    p.set_defaults(fn=_cmd_build)

    p = sub.add_parser("generate", help="generate kernels for your own system files (needs coopdyn[derive])")
    p.add_argument("systems", nargs="+", type=Path)
    p.add_argument("--out", type=Path, default=None, help="folder (default the user cache, searched by load_system)")
    p.set_defaults(fn=_cmd_generate)

    if argv is None:  # run as the command line tool (not called from Python): figures go to files
        import matplotlib
        matplotlib.use("Agg")
    a = ap.parse_args(argv)
    try:
        return a.fn(a)
    except CoopdynError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `coopdyn info | head`
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
