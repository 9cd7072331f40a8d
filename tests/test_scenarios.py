"""Bundled scenarios: they load, their task design does what their comments claim, the paper's
qualitative physics holds, and bad scenario input is refused before anything runs."""
import re

import numpy as np
import pytest

import coopdyn
from coopdyn.control import path_params
from coopdyn.metrics import run_metrics


def test_every_bundled_scenario_loads_and_names_a_paper_experiment():
    names = set(coopdyn.bundled_scenarios())
    for required in ("mic_rigid_contact", "mic_flexible_contact", "aoc_flexible", "aoc_flexible_contact",
                     "oic_flexible", "mic_internal_open", "mic_internal_closed"):
        assert required in names
    for g in ("rigid", "one_flexible", "flexible"):
        for tag in ("kp30", "mdes100", "kd60"):
            assert f"gain_{tag}_{g}" in names
    for n in names:
        sc = coopdyn.load_scenario(n)
        assert sc["controller"] in ("mic", "aoc", "oic") and sc["duration"] > 0


def test_task_design_contact_at_25_s_and_8_cm_press(three_arm):
    """The obstacle comment's claims, recomputed from the path kernel: the desired contact point
    reaches the wall at t = 25 s and ends 7-9 cm behind it."""
    sc = coopdyn.load_scenario("mic_rigid_contact")
    q0, _ = three_arm.initial_state()
    pp = path_params(three_arm, q0, sc["path"])
    path = three_arm.kernels("RRR")["path"]
    c = np.asarray(sc["obstacle"]["contact_point"])
    wall_x = sc["obstacle"]["point"][0]

    def contact_x(t):
        x, y, phi = path([t], pp)[0]
        return x + np.cos(phi) * c[0] - np.sin(phi) * c[1]

    assert contact_x(25.0) == pytest.approx(wall_x, abs=1e-3)
    assert contact_x(24.5) < wall_x < contact_x(25.5)
    assert 0.07 < contact_x(sc["path"]["t0"] + sc["path"]["T"]) - wall_x < 0.09


@pytest.fixture(scope="module")
def rigid_runs(three_arm):
    return {kp: coopdyn.run_scenario("mic_rigid_contact", system=three_arm, gains={"Kp": kp}, record_every=10)
            for kp in (3000.0, 30.0)}


def test_rigid_mic_contact_physics(rigid_runs):
    r = rigid_runs[3000.0]
    m = run_metrics(r)
    assert m["contact_start"] == pytest.approx(25.0, abs=0.3)
    # steady contact: the wall force balances the grasp forces' resultant (object at rest)
    late = r.t > 38
    from coopdyn import load_system
    s = load_system()
    G = np.stack([s.grasp_map(phi)[0] for phi in r.pose[late, 2]])
    res = np.einsum("tij,tj->ti", G, r.f_grasp[late].reshape(late.sum(), -1))
    assert np.allclose(res[:, :2], -r.f_contact[late], atol=0.5)
    # torques never exceed the limits
    assert np.all(np.abs(r.tau) <= np.asarray(r.attrs["torque_limits"]) + 1e-12)
    assert m["constraint_residual_max"] < 1e-9


def test_lower_kp_gives_lower_contact_and_grasp_forces(rigid_runs):
    hi, lo = run_metrics(rigid_runs[3000.0]), run_metrics(rigid_runs[30.0])
    assert lo["contact_force_steady"] < 0.1 * hi["contact_force_steady"]
    assert lo["grasp_force_peak"] < hi["grasp_force_peak"]
    assert lo["phi_err_max"] > hi["phi_err_max"]  # softer: larger tracking error


def test_result_round_trip(three_arm, tmp_path):
    r = coopdyn.run_scenario("mic_flexible", system=three_arm, duration=1.0)
    for suffix in (".npz", ".mat"):
        b = coopdyn.RunResult.load(r.save(tmp_path / f"r{suffix}"))
        for k, v in r.signals.items():
            assert np.allclose(np.asarray(b.signals[k]).reshape(np.shape(v)), v), (suffix, k)
        assert b.attrs["scenario"] == "mic_flexible" and b.attrs["inputs_hash"] == three_arm.inputs_hash


def test_bad_scenarios_are_refused_before_running(tmp_path, three_arm):
    def write(text):
        p = tmp_path / "s.toml"
        p.write_text(text)
        return p
    with pytest.raises(coopdyn.SpecError, match="controller.*expected one of mic, aoc, oic"):
        coopdyn.load_scenario(write('name="x"\nsystem="three_arm"\ncontroller="pid"\nduration=1.0\n'))
    with pytest.raises(coopdyn.SpecError, match=r"gains\.Kq': unknown field"):
        coopdyn.load_scenario(write('name="x"\nsystem="three_arm"\ncontroller="mic"\nduration=1.0\n[gains]\nKq=1.0\n'))
    with pytest.raises(coopdyn.SpecError, match=r"gains\.Kp': expected a number >= 0"):
        coopdyn.load_scenario(write('name="x"\nsystem="three_arm"\ncontroller="mic"\nduration=1.0\n[gains]\nKp=-1.0\n'))
    with pytest.raises(coopdyn.SpecError, match="field 'system'"):
        coopdyn.load_scenario(write('name="x"\nsystem="missing.toml"\ncontroller="mic"\nduration=1.0\n'))
    with pytest.raises(coopdyn.StateError, match=r"path: at t = [0-9.]+ s .* arm \d"):
        coopdyn.run_scenario("mic_flexible", system=three_arm, grasps="FFF", path={"L": 3.0})
    with pytest.raises(coopdyn.StateError, match="unknown override"):
        coopdyn.run_scenario("mic_flexible", system=three_arm, gain={"Kp": 1.0})


def test_errors_planning_a_scenario_files_run_name_the_file(tmp_path, three_arm):
    """A scenario file that parses but describes a run that cannot be planned (a wall without a
    contact point, a path out of reach): the error names the file first, as its parsing errors
    do, wherever the run is planned (a single run, the members of a rollout)."""
    p = tmp_path / "walls.toml"
    p.write_text('name = "walls"\nbase = "mic_rigid_contact"\n[obstacle]\nenabled = false\n[[obstacles]]\n'
                 'normal = [-1.0, 0.0]\npoint = [1.2, 0.0]\nstiffness = 1.0e5\ndamping = 5.0e3\n')
    named = "^" + re.escape(f"{p}: obstacles[0]: no contact point")
    with pytest.raises(coopdyn.StateError, match=named):
        coopdyn.run_scenario(p, system=three_arm, duration=0.1)
    b = coopdyn.rollout(p, system=three_arm, params={"Kp": [100.0, 200.0]}, overrides={"duration": 0.1})
    assert all(re.match(named, m) for m in b.metrics["message"])
    p.write_text('name = "far"\nbase = "mic_flexible"\n[path]\nL = 3.0\n')
    with pytest.raises(coopdyn.StateError, match="^" + re.escape(f"{p}: path: at t = ")):
        coopdyn.run_scenario(p, system=three_arm)
    # a run that is not a scenario file's names no file
    with pytest.raises(coopdyn.StateError, match=r"^path: at t = "):
        coopdyn.run(three_arm, "mic", path={"L": 3.0})


def test_diverging_run_stops_and_keeps_its_partial_result(three_arm):
    """A grasp spring far too stiff for the 1 ms step: RK4 blows up; the run stops, says when,
    and keeps what it computed."""
    stiff = three_arm.with_params({"arm1.k": 1e9})
    with pytest.raises(coopdyn.SimulationError, match=r"stopped at t = [0-9.]+ s") as ei:
        coopdyn.run_scenario("mic_flexible", system=stiff, grasps="FRR", duration=5.0,
                             internal={"Kt": 0.5, "Kti": 20.0})
    part = ei.value.result
    assert not part.success and 0 < len(part) < 5001
    assert np.all(np.isfinite(part.q))


def test_a_reference_that_names_nothing_reports_the_file_and_the_field(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('name = "x"\nbase = "no_such_base"\n')
    with pytest.raises(coopdyn.SpecError, match=r"s\.toml.*\n.*field 'base': 'no_such_base': no such scenario"):
        coopdyn.load_scenario(p)
    p.write_text('name = "x"\nbase = "mic_flexible"\nsystem = "no_such_system"\n')
    with pytest.raises(coopdyn.SpecError, match=r"s\.toml.*\n.*field 'system': 'no_such_system': no such system"):
        coopdyn.load_scenario(p)


def test_run_accepts_a_disabled_obstacle_as_scenario_files_do(three_arm):
    kw = dict(duration=0.05, path={"L": 0.0, "A": 0.0}, record_every=10)
    off = coopdyn.run(three_arm, "mic", obstacle={"enabled": False, "point": [0.0, 0.0], "contact_point": [0.0, 0.0],
                                                  "stiffness": 1e5, "damping": 5e3}, **kw)
    none = coopdyn.run(three_arm, "mic", obstacle=None, **kw)
    assert off.attrs["wall_params"] is None
    assert np.array_equal(off.q, none.q)
    with pytest.raises(coopdyn.StateError, match="obstacle.enabled: expected True or False"):
        coopdyn.run(three_arm, "mic", obstacle={"enabled": "no"}, **kw)
