"""One vocabulary for both result types, the older names as aliases, and to_dataframe()."""
import numpy as np
import pytest

import coopdyn
from coopdyn.result import ALIASES, SimulationResult


@pytest.fixture(scope="module")
def sim(three_arm):
    q0, _ = three_arm.initial_state()
    init = three_arm.consistent_state(q0[-3:], (0.05, 0.0, 0.1))
    return coopdyn.simulate(three_arm, duration=0.02, dt=1e-3, initial=init)


@pytest.fixture(scope="module")
def run(three_arm):
    return coopdyn.run_scenario("mic_flexible_contact", system=three_arm, duration=0.02)


def test_one_name_per_quantity_and_the_old_names_are_aliases(sim, run):
    assert set(ALIASES.values()) <= set(coopdyn.SIGNALS) & set(coopdyn.RUN_SIGNALS)
    for old, new in ALIASES.items():
        assert getattr(sim, old) is getattr(sim, new)
        assert getattr(run, old) is getattr(run, new)
        assert sim.signal(old) is sim.signal(new)
        assert run.signal(old) is run.signal(new)
    assert sim.f_grasp.shape == (len(sim), 3, 2) and run.f_grasp.shape == (len(run), 3, 2)
    assert sim.internal.shape == (len(sim), 3) and run.internal.shape == (len(run), 3)


def test_unknown_signal_names_say_what_exists(sim, run):
    with pytest.raises(coopdyn.CoopdynError, match="no signal 'grasp'.*f_grasp"):
        sim.signal("grasp")
    with pytest.raises(coopdyn.StateError, match="no signal 'grasp'.*f_grasp"):
        run.signal("grasp")


def test_files_with_the_old_names_still_load(sim, tmp_path):
    d = sim.to_dict()
    d["grasp_forces"], d["internal_forces"] = d.pop("f_grasp"), d.pop("internal")
    np.savez(tmp_path / "old.npz", **d)
    back = SimulationResult.load(tmp_path / "old.npz")
    assert np.array_equal(back.f_grasp, sim.f_grasp) and np.array_equal(back.internal, sim.internal)
    new = SimulationResult.load(sim.save(tmp_path / "new.npz"))
    assert np.array_equal(new.f_grasp, sim.f_grasp)


def test_simulation_dataframe_has_a_time_index_and_named_components(sim):
    df = sim.to_dataframe()
    assert df.index.name == "t" and np.array_equal(df.index.to_numpy(), sim.t)
    assert np.array_equal(df["f_grasp[arm2].y"].to_numpy(), sim.f_grasp[:, 1, 1])
    assert np.array_equal(df["q[phi]"].to_numpy(), sim.q[:, -1])
    assert np.array_equal(df["q[theta_11]"].to_numpy(), sim.q[:, 0])
    assert np.array_equal(df["internal[2-3]"].to_numpy(), sim.internal[:, 2])
    assert np.array_equal(df["grasp_gap[arm3]"].to_numpy(), sim.grasp_gap[:, 2])
    assert np.array_equal(df["energy"].to_numpy(), sim.energy)
    n_cols = sum(int(np.prod(getattr(sim, k).shape[1:])) for k in coopdyn.SIGNALS if k != "t")
    assert df.shape == (len(sim), n_cols)


def test_run_dataframe_has_a_time_index_and_named_components(run):
    df = run.to_dataframe()
    assert df.index.name == "t" and np.array_equal(df.index.to_numpy(), run.t)
    assert np.array_equal(df["f_grasp[arm2].y"].to_numpy(), run.f_grasp[:, 1, 1])
    assert np.array_equal(df["pose.phi"].to_numpy(), run.pose[:, 2])
    assert np.array_equal(df["ee_pos_des[arm1].x"].to_numpy(), run.ee_pos_des[:, 0, 0])
    assert np.array_equal(df["tau[theta_32]"].to_numpy(), run.tau[:, 5])
    assert np.array_equal(df["internal_des[1-3]"].to_numpy(), run.internal_des[:, 1])
    assert np.array_equal(df["f_contact.x"].to_numpy(), run.f_contact[:, 0])
    assert "saturation_time" not in " ".join(df.columns)  # per run, not per sample
    assert df.columns.is_unique
