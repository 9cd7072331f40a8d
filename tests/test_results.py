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


def test_contact_pair_columns_are_named_by_wall_and_point(three_arm, tmp_path):
    """Two walls (a disabled one between them keeps its number) and three contact points: six
    pairs, each column named by its wall and point, the same after a .npz/.mat round trip and in
    a Parquet file."""
    ob = dict(coopdyn.load_scenario("mic_rigid_contact")["obstacle"])
    ob.pop("contact_point")
    floor = {"normal": [0.0, -1.0], "point": [0.0, 1.21], "stiffness": 1e5, "damping": 5e3}
    walls = [ob, dict(floor, enabled=False), floor]
    points = [[0.35, 0.04], [0.35, -0.04], [0.0, 0.3]]
    r = coopdyn.run_scenario("mic_rigid_contact", duration=0.02, system=three_arm, obstacle={"enabled": False},
                             obstacles=walls, contact_points=points)
    df = r.to_dataframe()
    pairs = [(w, p) for w in (1, 3) for p in (1, 2, 3)]  # wall-major, the disabled wall 2 left out
    for k, (w, p) in enumerate(pairs):
        for j, c in enumerate("xy"):
            assert np.array_equal(df[f"f_contact[wall{w},p{p}].{c}"].to_numpy(), r.f_contact[:, k, j])
            assert np.array_equal(df[f"contact_point[wall{w},p{p}].{c}"].to_numpy(), r.contact_point[:, k, j])
        assert np.array_equal(df[f"penetration[wall{w},p{p}]"].to_numpy(), r.penetration[:, k])
    # the checks above tell every pair apart: each wall its own depths, each point its own place
    assert len(np.unique(r.penetration[-1])) == 6 and len(np.unique(r.contact_point[-1], axis=0)) == 3
    contact_cols = [c for c in df.columns if c.split("[")[0] in ("f_contact", "contact_point", "penetration")]
    assert len(contact_cols) == 6 * 5 and not any("arm" in c for c in contact_cols)
    for suffix in (".npz", ".mat"):
        back = coopdyn.RunResult.load(r.save(tmp_path / f"r{suffix}")).to_dataframe()
        assert list(back.columns) == list(df.columns), suffix
        assert np.array_equal(back["f_contact[wall3,p2].y"].to_numpy(), df["f_contact[wall3,p2].y"].to_numpy())
    pytest.importorskip("pyarrow")
    import pandas as pd
    df.to_parquet(tmp_path / "r.parquet")
    pq = pd.read_parquet(tmp_path / "r.parquet")
    assert list(pq.columns) == list(df.columns)
    assert np.array_equal(pq["contact_point[wall1,p3].x"].to_numpy(), r.contact_point[:, 2, 0])
