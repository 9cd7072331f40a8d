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


def _inert_warnings(call):
    """(the InertParameterWarnings `call` gives, every one recorded, and its result)."""
    import warnings
    from coopdyn.errors import InertParameterWarning
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        out = call()
    return [str(w.message) for w in got if issubclass(w.category, InertParameterWarning)], out


def test_varying_what_the_grasp_mode_cannot_use_warns_once(three_arm, tmp_path):
    """arm2.k, arm2.d are the spring and damper of arm 2's flexible grasp: with rigid grasps (RRR)
    the model has none, so every value gives the same run; one warning names them and the mode.
    Parameters that act (the law's gains, the plant's masses, a flexible arm's spring) say nothing."""
    short = {"duration": 0.2}
    msgs, b = _inert_warnings(lambda: coopdyn.rollout("mic_rigid_contact", system=three_arm, overrides=short,
                                                      params={"arm2.k": [60.0, 600.0, 6000.0], "arm2.d": 5.0}))
    assert len(msgs) == 1 and all(s in msgs[0] for s in ("arm2.k", "arm2.d", "grasp mode RRR")), msgs
    metrics = b.metrics.drop(columns=["arm2.k", "arm2.d"])
    assert all(metrics.iloc[i].equals(metrics.iloc[0]) for i in (1, 2))  # what it says: the same run three times
    msgs, _ = _inert_warnings(lambda: coopdyn.rollout("mic_rigid_contact", system=three_arm, overrides=short,
                                                      params={"Kp": [300.0, 3000.0], "m_obj": 4.0, "arm2.l1": 1.01}))
    assert msgs == []
    # one flexible grasp (FRR): arm 1's spring acts, arm 3's does not
    msgs, b = _inert_warnings(lambda: coopdyn.rollout("mic_one_flexible_contact", system=three_arm, overrides=short,
                                                      params={"arm1.k": [60.0, 600.0]}))
    assert msgs == [] and b.metrics["ee_err_max"][0] != b.metrics["ee_err_max"][1]
    msgs, _ = _inert_warnings(lambda: coopdyn.rollout("mic_one_flexible_contact", system=three_arm, overrides=short,
                                                      params={"arm1.k": [60.0, 600.0], "arm3.d": 1.0}))
    assert len(msgs) == 1 and "arm3.d" in msgs[0] and "arm1.k" not in msgs[0] and "FRR" in msgs[0]
    # a sweep of three one-member chunks, and the members of a sensitivity batch: still once
    (tmp_path / "s.toml").write_text('name = "inert"\nscenario = "mic_rigid_contact"\nchunk = 1\n'
                                     'set = { duration = 0.2 }\n[list]\n"arm1.k" = [100.0, 200.0, 300.0]\n')
    msgs, out = _inert_warnings(lambda: coopdyn.sweep.run_sweep(tmp_path / "s.toml", tmp_path / "out", progress=False))
    assert len(coopdyn.sweep.read_sweep(out)) == 3 and len(msgs) == 1 and "arm1.k" in msgs[0]
    msgs, _ = _inert_warnings(lambda: coopdyn.sensitivity_batch(
        "mic_rigid_contact", ["Kp"], {"pose_err_sq": 1.0}, members=[{"arm3.k": 100.0}, {"arm3.k": 200.0}],
        overrides={**short, "obstacle": {"enabled": False}}))
    assert len(msgs) == 1 and "arm3.k" in msgs[0]
    # and a tuning's simulations (three starts)
    msgs, res = _inert_warnings(lambda: coopdyn.tune(
        "mic_rigid_contact", params={"Kp": (300.0, 3000.0), "arm2.k": (50.0, 500.0)},
        objective={"pose_err_sq": 1.0, "torque_sq": 1e-6}, max_iter=3, starts=3, seed=1, progress=False,
        overrides={"duration": 0.5, "path": {"L": 0.05, "A": 0.0, "T": 0.4}, "obstacle": {"enabled": False}}))
    assert res.n_simulations > 3 and len(msgs) == 1 and "arm2.k" in msgs[0]
