"""Sweep files: member generation, incremental resumable output, refusal of bad or foreign input."""
import csv

import numpy as np
import pytest

import coopdyn
from coopdyn.sweep import MAX_MEMBERS, load_sweep, read_sweep, run_sweep

GRID = '''name = "t"
scenario = "mic_flexible"
[grid]
Kp = { low = 30.0, high = 3000.0, n = 3, log = true }
m_des = [10.0, 100.0]
'''


def _write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_members_of_grid_list_and_lhs(tmp_path):
    d = load_sweep(_write(tmp_path, GRID))
    assert d["n_members"] == 6
    assert sorted(set(d["members"]["Kp"])) == pytest.approx([30.0, 300.0, 3000.0])
    lhs = load_sweep(_write(tmp_path, 'name="l"\nscenario="mic_flexible"\n[lhs]\nn=10\nseed=3\n'
                                      'Kp={low=30.0, high=3000.0, log=true}\nKd={low=60.0, high=600.0}\n'))
    kp = np.log(lhs["members"]["Kp"])
    bins = np.floor((kp - np.log(30)) / (np.log(3000) - np.log(30)) * 10).astype(int)
    assert sorted(bins) == list(range(10))  # one sample per stratum: a Latin hypercube
    assert lhs["members"]["Kd"].min() >= 60 and lhs["members"]["Kd"].max() <= 600


def test_sweep_resumes_and_a_complete_sweep_does_nothing(tmp_path):
    spec = _write(tmp_path, GRID)
    full = read_sweep(run_sweep(spec, tmp_path / "full", progress=False))
    assert len(full) == 6 and full["success"].all()
    out = tmp_path / "cut"
    run_sweep(spec, out, progress=False)
    rows = list(csv.reader((out / "members.csv").open()))
    with (out / "members.csv").open("w", newline="") as f:   # "interrupted" after 2 members
        csv.writer(f).writerows(rows[:3])
    run_sweep(spec, out, progress=False)
    resumed = read_sweep(out)
    assert resumed.drop(columns="message").equals(full.drop(columns="message"))
    mtime = (out / "members.csv").stat().st_mtime_ns
    run_sweep(spec, out, progress=False)
    assert (out / "members.csv").stat().st_mtime_ns == mtime
    assert (out / "members.parquet").is_file()


def test_foreign_or_corrupt_results_are_refused(tmp_path):
    out = tmp_path / "o"
    run_sweep(_write(tmp_path, GRID), out, progress=False)
    other = _write(tmp_path, GRID.replace("n = 3", "n = 2"), "other.toml")
    with pytest.raises(coopdyn.CoopdynError, match="holds another sweep"):
        run_sweep(other, out, progress=False)
    (out / "members.csv").write_text("garbage\n")
    with pytest.raises(coopdyn.CoopdynError, match="does not have this sweep's columns"):
        run_sweep(_write(tmp_path, GRID), out, progress=False)
    (out / "sweep.json").write_text("{not json")
    with pytest.raises(coopdyn.CoopdynError, match="corrupt"):
        run_sweep(_write(tmp_path, GRID), out, progress=False)


@pytest.mark.parametrize("table, msg", [
    ("[grid]\nKp = { low = 300.0, high = 30.0, n = 3 }", "low > high"),
    ("[grid]\nKp = { low = 0.0, high = 30.0, n = 3, log = true }", "log range must be > 0"),
    ("[grid]\nKq = [1.0, 2.0]", "cannot be swept"),
    ("[grid]\ngrasps = [1.0]", "cannot be swept"),
    ("[list]\nKp = [1.0, 2.0]\nKd = [1.0]", "different lengths"),
    ("", "exactly one of"),
])
def test_bad_sweeps_are_refused_before_any_member_runs(tmp_path, table, msg):
    with pytest.raises(coopdyn.SpecError, match=msg):
        load_sweep(_write(tmp_path, 'name="b"\nscenario="mic_flexible"\n' + table + "\n"))


def test_large_grid_needs_confirmation(tmp_path):
    n = int(np.ceil(np.sqrt(MAX_MEMBERS + 1)))
    p = _write(tmp_path, f'name="big"\nscenario="mic_flexible"\n[grid]\nKp={{low=30.0, high=3000.0, n={n}}}\n'
                         f'Kd={{low=60.0, high=600.0, n={n}}}\n')
    with pytest.raises(coopdyn.CoopdynError, match="--yes"):
        run_sweep(p, tmp_path / "o", progress=False)


def test_bundled_sweeps_load():
    from coopdyn.sweep import bundled_sweeps
    names = bundled_sweeps()
    assert {"gain_study_rigid", "gain_study_flexible", "gain_study_one_flexible", "rcc_stiffness"} <= set(names)
    for n in names:
        d = load_sweep(n)
        assert d["n_members"] > 0
        assert d["name"] == n, f"bundled sweep file {n}.toml calls itself {d['name']!r}"


def test_pareto_front_on_a_known_table():
    import pandas as pd
    from coopdyn.plots import pareto_front
    df = pd.DataFrame({"a": [1, 2, 3, 1, 2], "b": [3, 2, 1, 3, 3], "success": [True, True, True, True, False]})
    # (1,3), (2,2), (3,1) are mutually non-dominated; the duplicate (1,3) too; the failed one never counts
    assert pareto_front(df, ("a", "b")).tolist() == [True, True, True, True, False]
    df.loc[4, "success"] = True
    df.loc[4, ["a", "b"]] = [0, 0]  # now dominates everything
    assert pareto_front(df, ("a", "b")).tolist() == [False, False, False, False, True]


def test_sweep_on_a_dask_cluster_equals_the_local_run(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    spec = _write(tmp_path, GRID)
    local = read_sweep(run_sweep(spec, tmp_path / "local", progress=False))
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        remote = read_sweep(run_sweep(spec, tmp_path / "dask", progress=False, scheduler=cluster.scheduler_address))
    assert remote.drop(columns="message").equals(local.drop(columns="message"))
    # resuming the Dask-written folder locally finds nothing to do
    run_sweep(spec, tmp_path / "dask", progress=False)
    assert len(read_sweep(tmp_path / "dask")) == 6


def test_sweep_set_fixes_scenario_fields_for_every_member(tmp_path, three_arm):
    spec = _write(tmp_path, GRID.replace('scenario = "mic_flexible"', 'scenario = "mic_flexible"\nset = { controller = "aoc" }'))
    df = read_sweep(run_sweep(spec, tmp_path / "aoc", progress=False))
    direct = coopdyn.rollout("mic_flexible", system=three_arm, overrides={"controller": "aoc"},
                             params={"Kp": df["Kp"].to_numpy(), "m_des": df["m_des"].to_numpy()})
    assert np.allclose(df["ee_err_max"], direct.metrics["ee_err_max"], rtol=1e-15)
    mic = read_sweep(run_sweep(_write(tmp_path, GRID, "mic.toml"), tmp_path / "mic", progress=False))
    assert not np.allclose(df["internal_err_max"], mic["internal_err_max"])  # the override took effect
    with pytest.raises(coopdyn.SpecError, match="field 'set'"):
        load_sweep(_write(tmp_path, GRID.replace('scenario = "mic_flexible"', 'scenario = "mic_flexible"\nset = { base = "x" }'), "bad.toml"))


def test_sweep_writes_decimated_series_beside_the_table(tmp_path, three_arm):
    """[series] keeps every k-th step of the chosen signals per member, equal to the single run's
    record at that rate; the metrics in the table are the full-rate ones (as without series)."""
    from coopdyn.sweep import read_series
    text = GRID.replace('scenario = "mic_flexible"', 'scenario = "mic_flexible"\nset = { duration = 2.0 }') + \
        '[series]\nevery = 250\nsignals = ["pose", "f_grasp"]\n'
    out = run_sweep(_write(tmp_path, text), tmp_path / "o", progress=False)
    table = read_sweep(out)
    s = read_series(out, 4)
    assert sorted(s) == ["f_grasp", "pose", "t"] and s["t"].tolist() == [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]
    one = coopdyn.run_scenario("mic_flexible", system=three_arm, duration=2.0, record_every=250,
                               gains={"Kp": table.loc[4, "Kp"], "m_des": table.loc[4, "m_des"]})
    assert np.array_equal(s["pose"], one.pose) and np.array_equal(s["f_grasp"], one.f_grasp)
    plain = read_sweep(run_sweep(_write(tmp_path, text.split("[series]")[0], "plain.toml"), tmp_path / "p",
                                 progress=False))
    cols = [c for c in table.columns if c not in ("message",)]
    assert table[cols].equals(plain[cols])
    with pytest.raises(coopdyn.SpecError, match="series.signals"):
        load_sweep(_write(tmp_path, text.replace('"f_grasp"', '"f_grip"'), "bad.toml"))
    with pytest.raises(coopdyn.CoopdynError, match="no series"):
        read_series(tmp_path / "p", 0)
