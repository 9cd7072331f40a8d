"""Coordinate names past 9 arms or links: theta_<arm><joint> while every number has one digit
(every bundled system, unchanged), theta_<arm>_<joint> otherwise; every reader of names takes
both spellings. Checked on a system with a 10-link arm (generated here)."""
import json
import tomllib
from importlib import resources

import numpy as np
import pytest

import coopdyn
from coopdyn.result import SimulationResult, arm_joint_columns, current_coordinate_names
from coopdyn.spec import coordinate_names, joint_indices, spec_from_dict

BUNDLED_NAMES = {  # the names every bundled system had before, frozen here
    "three_arm": ["theta_11", "theta_12", "theta_21", "theta_22", "theta_31", "theta_32"],
    "two_arm_bar": ["theta_11", "theta_12", "theta_21", "theta_22"],
    "two_arm_weld": ["theta_11", "theta_12", "theta_13", "theta_21", "theta_22", "theta_23"],
    "three_arm_3r": [f"theta_{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)],
    "four_arm": [f"theta_{i}{j}" for i in (1, 2, 3, 4) for j in (1, 2)],
}


def _old(links):
    """The spelling every system had before: digits run together."""
    return [f"theta_{i + 1}{j + 1}" for i, n in enumerate(links) for j in range(n)] + ["x", "y", "phi"]


def test_bundled_systems_keep_their_names(bundled):
    for name, joints in BUNDLED_NAMES.items():
        s = bundled(name)
        assert list(s.coordinate_names) == joints + ["x", "y", "phi"], name
        assert coordinate_names([a.n_links for a in s.spec.arms]) == joints + ["x", "y", "phi"]


@pytest.mark.parametrize("links", [[10, 2], [2, 12, 3], [2] * 10, [3] * 11 + [11], [9] * 9])
def test_names_read_one_way_in_both_spellings(links):
    names = coordinate_names(links)
    joints = [(i, j) for i, n in enumerate(links) for j in range(n)]
    wide = len(links) > 9 or max(links) > 9
    assert names[-3:] == ["x", "y", "phi"] and len(set(names)) == len(names)
    assert names[:-3] == ([f"theta_{i + 1}_{j + 1}" for i, j in joints] if wide else _old(links)[:-3])
    assert joint_indices(names) == joints
    assert joint_indices(_old(links)) == joints  # the old spelling, by its order in the list
    assert list(current_coordinate_names(_old(links))) == names
    assert arm_joint_columns(_old(links), len(links)) == arm_joint_columns(names, len(links))
    assert [len(c) for c in arm_joint_columns(names, len(links))] == links


def test_the_old_spelling_is_ambiguous_out_of_order_and_unreadable_names_are_named():
    # theta_111: arm 1's joint 11 after theta_110, arm 11's joint 1 after theta_102
    assert joint_indices([f"theta_1{j}" for j in range(1, 12)])[-1] == (0, 10)
    ten = [f"theta_{i}{j}" for i in range(1, 11) for j in (1, 2)]
    assert joint_indices(ten + ["theta_111"])[-1] == (10, 0)
    with pytest.raises(coopdyn.StateError, match=r"expected theta_1_3 \(theta_13\) or theta_2_1 \(theta_21\) after "
                                                 r"'theta_12', got 'theta_14'"):
        joint_indices(["theta_11", "theta_12", "theta_14"])
    with pytest.raises(coopdyn.StateError, match="got 'q7'"):
        arm_joint_columns(["theta_11", "q7", "x", "y", "phi"], 1)
    with pytest.raises(coopdyn.StateError, match="arm 2, but the result has 1 arms"):
        arm_joint_columns(["theta_11", "theta_12", "theta_21", "x", "y", "phi"], 1)
    assert current_coordinate_names(["a", "b"]) == ("a", "b")  # not a coordinate list: kept


@pytest.fixture(scope="module")
def ten_link(tmp_path_factory):
    """two_arm_bar with its arm 1 made of 10 links of 0.15 m (an arc onto the same grasp point)."""
    pytest.importorskip("casadi")
    from coopdyn_derive.emit import generate
    d = tomllib.loads((resources.files("coopdyn") / "systems" / "two_arm_bar.toml").read_text())
    d["name"] = "ten_link"
    d["arms"][0].update(link_lengths=[0.15] * 10, link_masses=[1.0] * 10, link_inertias=[0.01] * 10,
                        com=[[0.075, 0.0]] * 10, torque_limits=[80.0] * 10,
                        initial_joints_deg=[146.87] + [-16.35] * 9)
    spec = spec_from_dict(json.loads(json.dumps(d)), source="ten_link.toml")
    out = tmp_path_factory.mktemp("generated")
    generate(spec, out)
    return coopdyn.System(spec, generated=out)


def test_a_ten_link_arm_names_every_joint_with_an_underscore(ten_link):
    names = list(ten_link.coordinate_names)
    assert names == [f"theta_1_{j}" for j in range(1, 11)] + ["theta_2_1", "theta_2_2", "x", "y", "phi"]
    assert ten_link.manifest["coordinate_names"] == names
    assert "theta_110" not in names and len(set(names)) == len(names)


@pytest.mark.slow
def test_ten_link_results_frames_metrics_and_files_use_the_names(ten_link, tmp_path):
    """A simulation and a controlled run of the 10-link system: the frames' columns are the new names
    (joint 10 of arm 1 is column 9), a result written with the old spelling reads the same, and the
    per-arm metrics take arm 1's ten joints."""
    sim = coopdyn.simulate(ten_link, 0.05, grasps="RF", wrench=(2.0, 1.0, 0.0), record_every=5)
    df = sim.to_dataframe()
    assert np.array_equal(df["q[theta_1_10]"].to_numpy(), sim.q[:, 9])
    assert np.array_equal(df["tau[theta_2_1]"].to_numpy(), sim.tau[:, 10])
    assert not any("theta_110" in c for c in df.columns)
    for suffix in (".npz", ".mat"):
        back = SimulationResult.load(sim.save(tmp_path / f"sim{suffix}"))
        assert list(back.to_dataframe().columns) == list(df.columns), suffix
    old = SimulationResult.load(sim.save(tmp_path / "old.npz"))
    old.attrs["coordinate_names"] = _old([10, 2])  # as written before the names were told apart
    assert list(old.to_dataframe().columns) == list(df.columns)
    old.plot(tmp_path / "old.png")

    r = coopdyn.run(ten_link, "mic", duration=0.05, grasps="RF", path={"L": 0.0, "A": 0.0}, obstacle=None,
                    gains={"Kp_null": 5.0, "Kd_null": 1.0})
    rdf = r.to_dataframe()
    assert np.array_equal(rdf["tau[theta_1_10]"].to_numpy(), r.tau[:, 9])
    assert r.metrics["torque_peak_arm1"] == pytest.approx(np.abs(r.tau[:, :10]).max())
    assert r.metrics["torque_peak_arm2"] == pytest.approx(np.abs(r.tau[:, 10:]).max())
    r.attrs["coordinate_names"] = _old([10, 2])
    m = coopdyn.metrics.run_metrics(r)
    assert m["torque_peak_arm1"] == pytest.approx(np.abs(r.tau[:, :10]).max())
