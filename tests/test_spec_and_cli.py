"""Bad input: every system-file problem reported at once, naming file and field; the command
line never shows a traceback for a user error."""
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn.spec import spec_from_dict

ROOT = Path(__file__).resolve().parent.parent
THREE = ROOT / "runtime" / "systems" / "three_arm.toml"


def base():
    return tomllib.loads(THREE.read_text())


def problems(data):
    with pytest.raises(coopdyn.SpecError) as ei:
        spec_from_dict(data, source="bad.toml")
    assert str(ei.value).startswith("bad.toml:")
    return ei.value.problems


def test_bundled_files_are_valid_and_assemble_as_notes_say():
    s = coopdyn.load_spec(THREE)
    assert s.n_arms == 3 and s.grasps == ("rigid",) * 3
    from coopdyn.geometry import assemble
    pose, q = assemble(s)
    assert np.allclose(pose[:2], [0.2586, 0.9487], atol=1e-3)  # docs/errata.md erratum 1
    assert np.allclose(np.degrees(q), [155, -125, 69.1, 108.6, 254.8, -31.4], atol=0.05)


def test_many_problems_reported_together():
    d = base()
    d["object"]["mass"] = -3.0
    d["arms"][0]["link_lengths"] = [1.0, 0.0]
    d["arms"][1]["link_masses"] = "heavy"
    del d["arms"][2]["base"]
    d["arms"][2]["colour"] = "red"
    d["arms"][1]["grasp"]["type"] = "glued"
    ps = problems(d)
    text = "\n".join(ps)
    assert "field 'object.mass': expected a number > 0, found -3.0" in text
    assert "field 'arms[0].link_lengths': expected 2 numbers > 0" in text
    assert "field 'arms[1].link_masses': expected a list of 2 finite numbers, found 'heavy'" in text
    assert "field 'arms[2].base': missing" in text
    assert "field 'arms[2].colour': unknown field" in text
    assert "field 'arms[1].grasp.type': expected 'rigid' or 'flexible'" in text
    assert len(ps) >= 6


def test_erratum_1_sign_is_caught_as_a_non_closing_configuration():
    d = base()
    d["arms"][0]["initial_joints_deg"] = [155.0, 125.0]
    (p,) = problems(d)
    assert "arms[0].initial_joints_deg" in p and "does not close" in p
    assert re.search(r"arm 1 is 1\.\d+ m from", p)


def test_collinear_grasp_points_make_W_singular():
    d = base()
    d["arms"][2]["grasp"]["point"] = [0.1, 0.0]  # on the line through g1 and g2
    d["arms"][2]["initial_joints_deg"] = [254.8, -31.4]
    (p,) = problems(d)
    assert "singular" in p and "collinear" in p


def test_unreachable_grasp_point():
    d = base()
    d["initial"]["position"] = [0.25864, 0.9485]
    d["arms"][2]["base"] = [1.23, 4.8]  # 2 m further away than it can reach
    ps = problems(d)
    assert any("arms[2]" in p and ("cannot reach" in p or "does not close" in p) for p in ps)


def test_flexible_grasp_needs_stiffness_and_damping():
    d = base()
    d["arms"][0]["grasp"] = {"point": [-0.3, 0.0], "type": "flexible"}
    ps = problems(d)
    assert any("arms[0].grasp.stiffness': missing" in p for p in ps)
    assert any("arms[0].grasp.damping': missing" in p for p in ps)


def test_four_arms_need_named_links():
    d = base()
    d["arms"].append(dict(d["arms"][2]))
    ps = problems(d)
    assert any("internal_forces.links" in p and "5 links" in p for p in ps)


def test_missing_file_and_bad_toml(tmp_path):
    with pytest.raises(coopdyn.SpecError, match="file not found"):
        coopdyn.load_spec(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [unclosed")
    with pytest.raises(coopdyn.SpecError, match="not valid TOML"):
        coopdyn.load_spec(bad)


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "coopdyn.cli", *args], capture_output=True, text=True, cwd=cwd)


def test_cli_simulate_writes_result_and_figure(tmp_path, three_arm):
    r = _cli("simulate", "--duration", "0.5", "--twist", "0.05", "0", "0.1", "--out", "r.mat",
             "--figure", "r.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "r.mat").is_file() and (tmp_path / "r.png").stat().st_size > 10000
    res = coopdyn.SimulationResult.load(tmp_path / "r.mat")
    assert len(res) == 501 and res.constraint_residual.max() < 1e-9


def test_cli_user_errors_have_no_traceback(tmp_path):
    bad = tmp_path / "bad.toml"
    d = THREE.read_text().replace("mass = 3.0", "mass = -3.0")
    bad.write_text(d)
    for args in (["simulate", "--system", str(bad)], ["simulate", "--system", "no_such_system"],
                 ["simulate", "--duration", "-1"], ["simulate", "--grasps", "RXR"]):
        r = _cli(*args, cwd=tmp_path)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr and r.stderr.startswith("error:"), r.stderr


def test_cli_simulation_failure_keeps_partial_result(tmp_path):
    r = _cli("simulate", "--duration", "20", "--kp", "0", "--kd", "0", "--wrench", "-30", "-30", "0",
             "--out", "partial.npz", cwd=tmp_path)
    assert r.returncode == 3 and "Traceback" not in r.stderr and "arm 3" in r.stderr
    res = coopdyn.SimulationResult.load(tmp_path / "partial.npz")
    assert not res.success and len(res) > 100


def test_non_finite_com_and_starting_at_a_singularity_are_refused():
    d = base()
    d["arms"][1]["com"] = [[0.5, float("nan")], [0.5, 0.0]]
    assert any("arms[1].com" in p for p in problems(d))
    d = base()  # arm 3's base moved so that it holds its grasp point stretched out straight
    x, y, phi = 0.25864, 0.94854, np.radians(5.0)
    s3 = np.array([x - 0.2 * np.sin(phi), y + 0.2 * np.cos(phi)])
    d["initial"]["position"] = [x, y]
    d["arms"][2]["base"] = [float(s3[0]), float(s3[1] + 2.0)]
    d["arms"][2]["initial_joints_deg"] = [-90.0, 0.0]
    ps = problems(d)
    assert any("arms[2].initial_joints_deg" in p and "singularity" in p for p in ps), ps


def test_cli_scenario_prints_a_metrics_table_then_the_files_written(tmp_path, three_arm):
    r = _cli("simulate", "mic_flexible_contact", "--duration", "0.5", "--out", "o", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    head = next(i for i, ln in enumerate(lines) if ln.split() == ["metric", "value", "unit"])
    rows = {ln.split()[0]: ln.split()[1:] for ln in lines[head + 2:] if ln.startswith("  ") and not ln.startswith("   ")}
    assert rows["pos_err_max"][1] == "m" and rows["torque_peak"][1:] == ["N", "m"] and rows["stable"][1] == "-"
    files = lines.index("files written:")
    assert files > head
    written = [ln.split() for ln in lines[files + 1:]]
    assert written[0] == ["result", str(Path("o") / "mic_flexible_contact.npz")]
    assert all(kind == "figure" and (tmp_path / p).is_file() for kind, p in written[1:]) and len(written) > 1


def test_importing_plots_chooses_no_matplotlib_backend():
    """A notebook's backend (here stood in for by svg) survives coopdyn's plotting modules."""
    code = ("import matplotlib; matplotlib.use('svg'); import coopdyn.plots, coopdyn.result; "
            "coopdyn.plots._plt().figure(); print(matplotlib.get_backend())")
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["svg"]
