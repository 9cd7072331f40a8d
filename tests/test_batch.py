"""Batch rollouts: members equal single runs bit for bit, parameters broadcast, a failing member
does not stop the others."""
import numpy as np
import pytest

import coopdyn


def test_batch_members_equal_single_runs_bit_for_bit(three_arm):
    kps = [30.0, 300.0, 3000.0]
    b = coopdyn.rollout("mic_flexible", system=three_arm, params={"Kp": kps, "arm1.k": 200.0},
                        record=10, threads=2)
    assert len(b) == 3 and b.metrics["success"].all()
    for i, kp in enumerate(kps):
        one = coopdyn.run_scenario("mic_flexible", system=three_arm.with_params({"arm1.k": 200.0}),
                                   gains={"Kp": kp}, record_every=10)
        for name, v in one.signals.items():
            assert np.array_equal(b.signals[i].signals[name], v), (i, name)
        assert b.metrics.loc[i, "Kp"] == kp and b.metrics.loc[i, "arm1.k"] == 200.0
    # metrics-only (nothing stored) gives the same table as recorded runs at full rate
    m = coopdyn.rollout("mic_flexible", system=three_arm, params={"Kp": kps, "arm1.k": 200.0}, threads=1)
    assert m.signals is None
    full = coopdyn.rollout("mic_flexible", system=three_arm, params={"Kp": kps, "arm1.k": 200.0}, record="full")
    cols = [c for c in m.metrics.columns if c != "message"]
    assert m.metrics[cols].equals(full.metrics[cols])
    assert len(full.signals[0]) == 40001


@pytest.mark.parametrize("scenario", ["mic_rigid_contact", "mic_flexible_contact", "aoc_flexible_contact"])
def test_compiled_metrics_equal_the_numpy_definition(three_arm, scenario):
    """The loop's streaming accumulators against coopdyn.metrics.run_metrics on the recorded run."""
    from coopdyn.metrics import describe, metric_names, run_metrics
    r = coopdyn.run_scenario(scenario, system=three_arm)
    ref = run_metrics(r)
    names = metric_names(three_arm.n_arms)
    assert set(r.metrics) == set(names) == set(ref)
    assert list(three_arm.manifest["metric_names"]) == names[:-1]  # compiled order, then "stable"
    assert all(describe(k) for k in names)
    for k in names:
        a, b = r.metrics[k], ref[k]
        assert (np.isnan(a) and np.isnan(b)) or a == pytest.approx(b, rel=1e-10, abs=1e-13), (k, a, b)
    lean = coopdyn.run_scenario(scenario, system=three_arm, store=False)
    assert len(lean) == 0 and lean.metrics == r.metrics


def test_failing_member_is_marked_and_the_others_go_on(three_arm):
    b = coopdyn.rollout("mic_flexible", system=three_arm, params={"arm1.k": [120.0, 1e9, 150.0]},
                        record="metrics")
    ok = b.metrics["success"].tolist()
    assert ok == [True, False, True]
    assert "stopped at t =" in b.metrics.loc[1, "message"]
    assert 0 < b.metrics.loc[1, "stopped_at"] < 10.0 and np.isnan(b.metrics.loc[[0, 2], "stopped_at"]).all()
    assert f"t = {b.metrics.loc[1, 'stopped_at']:.6g} s" in b.metrics.loc[1, "message"]


def test_bad_batch_parameters():
    with pytest.raises(coopdyn.StateError, match="unknown parameter"):
        coopdyn.rollout("mic_flexible", params={"Kq": [1.0]})
    with pytest.raises(coopdyn.StateError, match="cannot broadcast"):
        coopdyn.rollout("mic_flexible", params={"Kp": [1.0, 2.0], "Kd": [1.0, 2.0, 3.0]})
    with pytest.raises(coopdyn.StateError, match="record"):
        coopdyn.rollout("mic_flexible", params={"Kp": 1.0}, record="some")


def test_stability_flag_separates_a_limit_cycle_from_a_settled_run(three_arm):
    """AOC with flexible grasps, Kp 3000 and Kd 6 (damping ratio 0.02 on a 120 N/m spring chain)
    keeps moving at metres per second in saturation: not settled. MIC at the same gains settles.
    A member refused before running has no flag (NaN); one that diverges has 0."""
    from coopdyn.plots import stability_class, stability_maps
    b = coopdyn.rollout("mic_flexible_contact", system=three_arm, params={"Kp": 3000.0, "Kd": 6.0},
                        overrides={"controller": "aoc"})
    m = coopdyn.rollout("mic_flexible_contact", system=three_arm, params={"Kp": 3000.0, "Kd": 6.0})
    assert b.metrics.loc[0, "success"] and b.metrics.loc[0, "stable"] == 0.0
    assert b.metrics.loc[0, "vel_err_steady_max"] > 0.5
    assert m.metrics.loc[0, "stable"] == 1.0 and m.metrics.loc[0, "vel_err_steady_max"] < 1e-3
    bad = coopdyn.rollout("mic_flexible", system=three_arm, params={"arm1.k": [1e9, 150.0]})
    refused = coopdyn.rollout("mic_internal_closed", system=three_arm, params={"Kt": [0.5, 1.2]},
                              overrides={"grasps": "RRR", "duration": 0.2})
    assert bad.metrics["stable"].tolist() == [0.0, 1.0]
    assert np.isnan(refused.metrics.loc[1, "stable"]) and "unstable" in refused.metrics.loc[1, "message"]
    import pandas as pd
    table = pd.concat([b.metrics, m.metrics, bad.metrics, refused.metrics], ignore_index=True)
    assert stability_class(table).tolist() == ["not settled", "settled", "failed", "settled", "settled", "refused"]
    fig = stability_maps({"all": table.assign(Kp=np.arange(6.0) + 1, Kd=1.0)}, "Kp", "Kd")
    assert len(fig.axes[0].collections) == 4  # one scatter per class present


def test_metrics_do_not_depend_on_what_is_recorded(three_arm):
    """Metrics accumulate at every control period whatever record_every is: recording every 10th
    step, every step or nothing gives the same numbers bit for bit; with a 2 ms controller on a
    1 ms plant they equal the NumPy definition on a record of every control period."""
    from coopdyn.metrics import run_metrics
    kw = dict(system=three_arm, duration=6.0)
    a = coopdyn.run_scenario("mic_flexible_contact", record_every=1, **kw)
    b = coopdyn.run_scenario("mic_flexible_contact", record_every=10, **kw)
    c = coopdyn.run_scenario("mic_flexible_contact", store=False, **kw)
    assert len(b) == 601 and len(a) == 6001
    same = lambda x, y: x.keys() == y.keys() and all(  # noqa: E731
        np.array_equal(x[k], y[k], equal_nan=True) for k in x)
    assert same(a.metrics, b.metrics) and same(a.metrics, c.metrics)
    d = coopdyn.run_scenario("mic_flexible_contact", control_dt=2e-3, record_every=2, **kw)
    e = coopdyn.run_scenario("mic_flexible_contact", control_dt=2e-3, record_every=5, **kw)
    assert same(d.metrics, e.metrics) and not same(a.metrics, d.metrics)
    ref = run_metrics(d)
    for k, v in d.metrics.items():
        assert (np.isnan(v) and np.isnan(ref[k])) or v == pytest.approx(ref[k], rel=1e-10, abs=1e-13), k
    batch = coopdyn.rollout("mic_flexible_contact", system=three_arm, params={"Kp": [3000.0, 300.0]},
                            record=10, overrides={"duration": 6.0, "control_dt": 2e-3})
    assert same(batch.metrics.loc[0, list(d.metrics)].to_dict(), d.metrics)


def test_every_metric_is_documented():
    from pathlib import Path
    import re
    from coopdyn.metrics import metric_names
    doc = (Path(__file__).resolve().parent.parent / "docs" / "batch.md").read_text()
    for name in metric_names(4):
        assert f"`{re.sub(r'arm[0-9]+$', 'arm<i>', name)}`" in doc, name


def test_runs_without_metrics_are_the_same_runs(three_arm):
    """metrics=False only skips the accumulators: the trajectory is bit for bit the same."""
    a = coopdyn.run_scenario("mic_rigid_contact", system=three_arm, record_every=500, duration=5.0)
    b = coopdyn.run_scenario("mic_rigid_contact", system=three_arm, record_every=500, duration=5.0, metrics=False)
    assert b.metrics == {} and len(a.metrics) > 20
    for name, v in a.signals.items():
        assert np.array_equal(v, b.signals[name]), name
