"""Sweep files and `coopdyn sweep SWEEP.toml`: a scenario plus the parameters to vary, run as
batches, written incrementally and resumable.

    name = "kp_study"
    scenario = "mic_flexible_contact"      # bundled name or a path relative to this file
    [grid]                                 # cartesian product ...
    Kp = { low = 30.0, high = 3000.0, n = 5, log = true }
    m_des = [10.0, 100.0]
    # set = { controller = "aoc", grasps = "RRR" }   # fixed scenario overrides for every member
    # [list]                               # ... or zipped lists of equal length ...
    # [lhs]                                # ... or a Latin hypercube: n, seed and ranges
    # n = 64
    # seed = 1
    # Kp = { low = 30.0, high = 3000.0, log = true }
    # [series]                             # optional: decimated time series of every member
    # every = 100                          # keep every 100th step
    # signals = ["pose", "pose_des", "f_contact", "internal"]   # default: every signal

Output folder: members.csv (one row per finished member, appended as they finish), sweep.json
(the definition and its hash), members.parquet once complete, and with [series]
series/member_<i>.npz (t and the chosen signals, time first; coopdyn.sweep.read_series) written
before the member's row. Rerun: finished members are not
recomputed; a complete sweep does nothing; a folder written by another sweep is refused.
"""
from __future__ import annotations

import csv
import hashlib
import json
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

from .batch import GAIN_PARAMS, INTERNAL_PARAMS, WALL_PARAMS, inert_warning_once, parameter_names, rollout
from ..loop.law import load_law, sources_hash
from ..core.errors import CoopdynError, SpecError
from ..loop.metrics import metric_names
from ..loop.scenario import load_scenario, scenario_args
from ..model.system import load_system

MAX_MEMBERS = 10_000  # larger sweeps need confirm=True (--yes)
TOP = ("name", "description", "scenario", "set", "grid", "list", "lhs", "chunk", "threads", "series")


def _range(spec, where, problems, n_default=None):
    if isinstance(spec, list):
        vals = np.asarray(spec, dtype=float) if all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                    for v in spec) else None
        if vals is None or vals.size == 0:
            problems.append(f"field '{where}': expected a non-empty list of numbers, found {spec!r}")
        return vals
    if not isinstance(spec, dict):
        problems.append(f"field '{where}': expected a list of values or a table {{low, high, n, log}}, found {spec!r}")
        return None
    unknown = [k for k in spec if k not in ("low", "high", "n", "log")]
    if unknown:
        problems.append(f"field '{where}': unknown keys {unknown} (known: low, high, n, log)")
    lo, hi, log = spec.get("low"), spec.get("high"), bool(spec.get("log", False))
    n = spec.get("n", n_default)
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (lo, hi)):
        problems.append(f"field '{where}': low and high must be numbers, found {lo!r}, {hi!r}")
        return None
    if lo > hi:
        problems.append(f"field '{where}': low > high ({lo} > {hi})")
        return None
    if log and lo <= 0:
        problems.append(f"field '{where}': a log range must be > 0, found low = {lo}")
        return None
    if n_default is None and not (isinstance(n, int) and n >= 1):
        problems.append(f"field '{where}.n': expected an integer >= 1, found {n!r}")
        return None
    return (lo, hi, log) if n_default == 0 else (np.geomspace(lo, hi, n) if log else np.linspace(lo, hi, n))


def bundled_sweeps() -> dict:
    from importlib import resources
    d = resources.files("coopdyn") / "sweeps"
    return {Path(str(p)).stem: Path(str(p)) for p in d.iterdir() if str(p).endswith(".toml")}


def load_sweep(path) -> dict:
    """Read and validate a sweep file.

    Parameters
    ----------
    path : str or path
        A sweep ``.toml`` or the name of a bundled sweep (`bundled_sweeps`).

    Returns
    -------
    dict
        The definition (``name``, ``scenario``, ...) with ``n_members`` and its member table
        (a dict of equal-length arrays, one per varied parameter).

    Raises
    ------
    SpecError
        The file is invalid; every problem is listed with its field.
    """
    path = Path(path)
    if not path.suffix and str(path) in bundled_sweeps():
        path = bundled_sweeps()[str(path)]
    if not path.is_file():
        raise SpecError(path, [f"sweep file not found (looked for {path})"], "sweep file")
    try:
        d = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SpecError(path, [f"not valid TOML: {e}"], "sweep file") from None
    problems = [f"field '{k}': unknown field (known: {', '.join(TOP)})" for k in d if k not in TOP]
    kinds = [k for k in ("grid", "list", "lhs") if k in d]
    if len(kinds) != 1:
        problems.append(f"exactly one of [grid], [list], [lhs] is needed, found {kinds or 'none'}")
    for k in ("name", "scenario"):
        if not isinstance(d.get(k), str):
            problems.append(f"field '{k}': expected a string, found {d.get(k)!r}")
    if "set" in d and not isinstance(d["set"], dict):
        problems.append(f"field 'set': expected a table of scenario fields, found {d['set']!r}")
    scen = d.get("scenario")
    if isinstance(scen, str) and scen.endswith(".toml") and not Path(scen).is_absolute():
        scen = str(path.parent / scen)
    series = d.get("series")
    series_unknown = []
    known = []
    if series is not None:
        from ..loop.result import RUN_FINALS, RUN_SIGNALS
        if not isinstance(series, dict) or [k for k in series if k not in ("every", "signals")]:
            problems.append(f"field 'series': expected a table {{every, signals}}, found {series!r}")
        else:
            # by default every signal a run records (grasp_wrenches only exists with weld grasps:
            # checked against the scenario's system below)
            ev = series.get("every")
            sigs = series.get("signals", [k for k in RUN_SIGNALS if k != "grasp_wrenches"])
            if not (isinstance(ev, int) and not isinstance(ev, bool) and ev >= 1):
                problems.append(f"field 'series.every': expected an integer >= 1 (steps), found {ev!r}")
            known = list(RUN_SIGNALS) + list(RUN_FINALS)
            if not (isinstance(sigs, list) and sigs and all(isinstance(x, str) for x in sigs)):
                problems.append(f"field 'series.signals': expected a list of signal names, found {sigs!r}")
            else:  # names not recorded by every run may be the law's own SIGNALS (checked below)
                series_unknown = [x for x in sigs if x not in known]
                d["series"] = {"every": ev, "signals": sorted(set(sigs) | {"t"})}
    members = {}
    if len(kinds) == 1:
        kind, table = kinds[0], d[kinds[0]]
        if kind == "grid":
            axes = {k: _range(v, f"grid.{k}", problems) for k, v in table.items()}
            if axes and all(v is not None for v in axes.values()):
                mesh = np.meshgrid(*axes.values(), indexing="ij")
                members = {k: m.reshape(-1) for k, m in zip(axes, mesh)}
        elif kind == "list":
            cols = {k: _range(v, f"list.{k}", problems) for k, v in table.items()}
            if all(v is not None for v in cols.values()):
                sizes = {v.size for v in cols.values()}
                if len(sizes) > 1:
                    problems.append(f"field 'list': lists of different lengths {sorted(sizes)}")
                else:
                    members = cols
        else:
            n, seed = table.get("n"), table.get("seed", 0)
            if not (isinstance(n, int) and n >= 1):
                problems.append(f"field 'lhs.n': expected an integer >= 1, found {n!r}")
            ranges = {k: _range(v, f"lhs.{k}", problems, n_default=0) for k, v in table.items() if k not in ("n", "seed")}
            if isinstance(n, int) and n >= 1 and all(v is not None for v in ranges.values()):
                rng = np.random.default_rng(seed)
                for k, (lo, hi, log) in ranges.items():
                    u = (rng.permutation(n) + rng.uniform(size=n)) / n
                    members[k] = np.exp(np.log(lo) + u * (np.log(hi) - np.log(lo))) if log else lo + u * (hi - lo)
    allowed = set(GAIN_PARAMS) | set(INTERNAL_PARAMS) | set(WALL_PARAMS)
    ctrl = (d.get("set") or {}).get("controller") if isinstance(d.get("set"), dict) else None
    if isinstance(ctrl, str) and ctrl.endswith(".py") and not Path(ctrl).is_absolute():
        d["set"]["controller"] = str(path.parent / ctrl)  # a law file, relative to the sweep file
    if isinstance(scen, str) and not problems:
        try:
            sc = load_scenario(scen)
            if d.get("set"):
                from ..loop.scenario import TOP as SCENARIO_FIELDS
                bad_set = [k for k in d["set"] if k not in SCENARIO_FIELDS or k in ("name", "base", "system")]
                if bad_set:
                    problems.append(f"field 'set': {bad_set} are not scenario fields that a sweep may fix")
            sys_ = load_system(sc["system"])
            law = load_law((d.get("set") or {}).get("controller", sc["controller"]), sys_)
            bad_sig = [x for x in series_unknown if x not in {nm for nm, *_ in law.signals}]
            if bad_sig:
                problems.append(f"field 'series.signals': unknown {bad_sig} (known: {', '.join(known)}, and law "
                                f"'{law.name}''s signals {', '.join(nm for nm, *_ in law.signals) or '(none)'})")
            if not law.builtin:
                allowed |= set(law.params)
            n_int = sys_.layout.n_internal  # virtual-link tensions, then one internal moment per weld
            allowed |= set(sys_.param_names) | {f"t_des{j + 1}" for j in range(n_int)}
            welds = sys_.nw != sys_.layout.force_size * sys_.n_arms
            if isinstance(d.get("series"), dict) and "grasp_wrenches" in d["series"].get("signals", ()) and not welds:
                problems.append(f"field 'series.signals': 'grasp_wrenches' is recorded only for systems with weld "
                                f"grasps; '{sys_.name}' has none (its f_grasp holds every grasp force)")
            if not any(a.n_links > (3 if a.grasp.kind == "weld" else 2) for a in sys_.spec.arms):
                extra = [k for k in members if k in ("Kp_null", "Kd_null")]
                if extra:
                    problems.append(f"parameters {extra}: null-space gains of redundant arms; '{sys_.name}' has none")
        except CoopdynError as e:
            problems.append(f"field 'scenario': {e}")
    bad = [k for k in members if k not in allowed]
    if bad:
        problems.append(f"parameters {bad} cannot be swept: not a gain, internal-force gain, wall_K/wall_D or "
                        f"plant parameter (structure, e.g. grasps or the number of arms, needs regeneration "
                        f"and another scenario)")
    if problems:
        raise SpecError(path, problems, "sweep file")
    d["scenario"] = scen
    d["members"] = members
    d["n_members"] = int(next(iter(members.values())).size) if members else 0
    return d


def _hash(d: dict) -> str:
    sc = load_scenario(d["scenario"])
    body = {"scenario": d["scenario"], "set": d.get("set"), "series": d.get("series"),
            "members": {k: np.asarray(v).tolist() for k, v in d["members"].items()},
            "scenario_text": Path(sc["_source"]).read_text(),
            "kernels": load_system(sc["system"]).inputs_hash,  # new code never resumes old results
            "law": _law_source(sc, d)}
    return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()[:16]


def _law_source(sc: dict, d: dict) -> str:
    """The sweep's law: a built-in's name, or the hash of a law file and the local modules it
    imports (coopdyn.law.sources_hash: an edited law or helper never resumes results of the old one)."""
    ctrl = (d.get("set") or {}).get("controller", sc["controller"])
    p = Path(str(ctrl))
    return sources_hash(p) if p.suffix == ".py" and p.is_file() else str(ctrl)


def _chunk_rows(scenario, params, threads, fixed=None, series=None, system=None):
    """Run one chunk of members (a Dask task or a local call); returns the metrics rows and, with
    series = {every, signals}, each member's decimated signals (None for one refused)."""
    b = rollout(scenario, params=params, threads=threads, overrides=fixed, system=system,
                record=series["every"] if series else "metrics")
    rows = b.metrics.to_dict("records")
    if not series:
        return rows, None
    ser = [None if r is None else {k: np.asarray(r.signals[k]) for k in series["signals"]} for r in b.signals]
    return rows, ser


def read_series(out, member: int) -> dict:
    """The decimated time series of one member of a sweep run with ``[series]``.

    Parameters
    ----------
    out : path
        The sweep's output folder.
    member : int
        The member's number (the ``member`` column of the table).

    Returns
    -------
    dict of str to ndarray
        ``t`` (T,) [s] and the chosen signals, time first (as in `RunResult`).
    """
    p = Path(out) / "series" / f"member_{int(member):06d}.npz"
    if not p.is_file():
        raise CoopdynError(f"{p}: no series for member {member} (the sweep has no [series], or the member "
                           f"was refused before running or has not run yet)")
    with np.load(p) as z:
        return {k: z[k] for k in z.files}


def run_sweep(path, out=None, *, confirm=False, threads=None, progress=True, scheduler=None) -> Path:
    """Run (or resume) a sweep file: a scenario and the parameters to vary, in batches.

    Parameters
    ----------
    path : str or path
        A sweep ``.toml`` (see the module docstring) or the name of a bundled sweep
        (`bundled_sweeps`).
    out : path, optional
        Output folder (default ``out/sweeps/<name>``). A folder written by another sweep is
        refused.
    confirm : bool
        Needed for sweeps of more than ``MAX_MEMBERS`` members.
    threads : int, optional
        Worker threads (default: the CPU count).
    progress : bool
        Print progress to stderr.
    scheduler : str, optional
        Address of a running Dask scheduler (``"tcp://HOST:PORT"``); chunks of members then run as
        Dask tasks on its workers, and the rows are written here as they arrive. Without it the
        local threads are used and Dask is not needed.

    Returns
    -------
    pathlib.Path
        The output folder: ``members.csv`` (one row per finished member, appended as they
        finish), ``sweep.json``, ``members.parquet`` once complete, ``series/`` with ``[series]``.
        Rerun, finished members are not recomputed; a complete sweep does nothing.

    Raises
    ------
    SpecError
        The sweep file is invalid (every problem with its field).
    CoopdynError
        Too many members without `confirm`, or the output folder belongs to another sweep.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from coopdyn.sweep import run_sweep, read_sweep
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "kp.toml").write_text(
    ...     'name = "kp"\\nscenario = "mic_flexible_contact"\\nset = {duration = 0.5}\\n'
    ...     '[grid]\\nKp = { low = 30.0, high = 3000.0, n = 3, log = true }\\n')
    >>> out = run_sweep(d / "kp.toml", d / "out", progress=False)
    >>> table = read_sweep(out)
    >>> len(table), sorted(p.name for p in out.iterdir())
    (3, ['members.csv', 'members.parquet', 'sweep.json'])
    """
    d = load_sweep(path)
    n = d["n_members"]
    if n > MAX_MEMBERS and not confirm:
        raise CoopdynError(f"{path}: {n} members is more than {MAX_MEMBERS}; pass --yes (confirm=True) to run them")
    out = Path(out or Path("out") / "sweeps" / d["name"])
    out.mkdir(parents=True, exist_ok=True)
    meta_p, csv_p = out / "sweep.json", out / "members.csv"
    h = _hash(d)
    names = list(d["members"])
    system = load_system(load_scenario(d["scenario"])["system"])
    columns = metric_names(system.n_arms)
    header = ["member", *names, *columns, "stopped_at", "success", "message"]
    done = set()
    if meta_p.exists():
        try:
            meta = json.loads(meta_p.read_text())
        except json.JSONDecodeError:
            raise CoopdynError(f"{meta_p} is not a sweep record (corrupt JSON); move the folder away or choose another --out") from None
        if meta.get("hash") != h:
            raise CoopdynError(f"{out} holds another sweep (hash {meta.get('hash')}, this one {h}): refusing to mix "
                               f"them; choose another --out or remove the folder")
        if csv_p.exists():
            with csv_p.open(newline="") as f:
                rows = list(csv.reader(f))
            if not rows or rows[0] != header:
                raise CoopdynError(f"{csv_p} does not have this sweep's columns: refusing to append to it")
            try:
                done = {int(r[0]) for r in rows[1:] if len(r) == len(header)}
            except ValueError:
                raise CoopdynError(f"{csv_p} is corrupt (a member index is not an integer)") from None
    else:
        meta_p.write_text(json.dumps({"name": d["name"], "scenario": d["scenario"], "hash": h, "n_members": n,
                                      "parameters": names}, indent=1))
    todo = [i for i in range(n) if i not in done]
    if not todo:
        print(f"{d['name']}: all {n} members done ({csv_p})", file=sys.stderr)
        _parquet(csv_p)
        return out
    fixed = d.get("set") or None
    inert = set()  # an inert parameter is said once, here, for every chunk (on Dask workers too)
    with inert_warning_once(inert):
        sc_system, kw = scenario_args(d["scenario"], system=system, **dict(fixed or {}))
        parameter_names(sc_system, load_law(kw["controller"], sc_system), kw, names)
    new_file = not csv_p.exists()
    chunk = int(d.get("chunk", 64))
    t0 = time.perf_counter()
    chunks = [todo[c0:c0 + chunk] for c0 in range(0, len(todo), chunk)]
    params_of = lambda idx: {k: d["members"][k][idx].tolist() for k in names}  # noqa: E731
    th = threads or d.get("threads")
    series = d.get("series")
    if scheduler:
        try:
            from dask.distributed import Client, as_completed
        except ImportError:
            raise CoopdynError("--scheduler needs Dask: pip install 'dask[distributed]'") from None
        try:
            client = Client(scheduler, timeout=30)
        except (OSError, TimeoutError) as e:
            raise CoopdynError(f"cannot reach the Dask scheduler at {scheduler}: {e}") from None
        futures = {client.submit(_chunk_rows, d["scenario"], params_of(idx), th, fixed, series, pure=False): idx
                   for idx in chunks}
        results = ((futures[fu], *fu.result()) for fu in as_completed(futures))
    else:
        results = ((idx, *_chunk_rows(d["scenario"], params_of(idx), th, fixed, series, system)) for idx in chunks)
    if series:
        (out / "series").mkdir(exist_ok=True)
    written = 0
    try:
        with inert_warning_once(inert), csv_p.open("a", newline="") as f:
            w = csv.writer(f)
            if new_file:
                w.writerow(header)
            for idx, rows, ser in results:
                for j, (i, row) in enumerate(zip(idx, rows)):
                    if ser and ser[j] is not None:
                        tmp = out / "series" / f".member_{i:06d}.tmp.npz"
                        np.savez_compressed(tmp, **ser[j])
                        tmp.replace(out / "series" / f"member_{i:06d}.npz")
                    w.writerow([i, *[repr(float(d["members"][k][i])) for k in names],
                                *[repr(float(row[k])) for k in columns + ["stopped_at"]], bool(row["success"]),
                                row["message"]])
                f.flush()
                written += len(idx)
                if progress:
                    el = time.perf_counter() - t0
                    eta = el / written * (len(todo) - written)
                    print(f"\r{d['name']}: {len(done) + written}/{n} members, {el:.0f} s elapsed, ETA {eta:.0f} s",
                          end="", file=sys.stderr, flush=True)
    finally:
        if scheduler:
            client.close()
    if progress:
        print(file=sys.stderr)
    _parquet(csv_p)
    return out


def _parquet(csv_p: Path):
    import pandas as pd
    df = pd.read_csv(csv_p).sort_values("member")
    try:
        df.to_parquet(csv_p.with_suffix(".parquet"), index=False)
    except ImportError:  # pyarrow missing: the CSV is the result
        pass
    return df


def read_sweep(out) -> "object":
    """The members table of a sweep folder.

    Parameters
    ----------
    out : path
        The sweep's output folder (`run_sweep`'s return value).

    Returns
    -------
    pandas.DataFrame
        One row per finished member, sorted by ``member``: its parameters, the metrics, ``stable``,
        ``stopped_at`` [s], ``success`` and ``message``.
    """
    import pandas as pd
    return pd.read_csv(Path(out) / "members.csv").sort_values("member").reset_index(drop=True)

