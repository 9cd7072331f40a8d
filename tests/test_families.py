"""Which model family reads a system file (`coopdyn.model.spec.family_of`), and a spatial system file
of ones own going from `coopdyn generate` to a loaded `SpatialSystem`."""
from __future__ import annotations

import json
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn.core.errors import KernelError, SpecError
from coopdyn.model.spec import family_of

ROOT = Path(__file__).resolve().parent.parent
SPATIAL = ROOT / "tests" / "data" / "spatial" / "two_ur5_bar.toml"


SPATIAL_BUNDLED = {"two_panda_box", "three_ur5_plate"}


def test_each_bundled_system_is_read_by_its_family_and_the_spatial_file_is_spatial():
    names = set(coopdyn.bundled_systems())
    assert SPATIAL_BUNDLED <= names
    for name, path in coopdyn.bundled_systems().items():
        fam = "spatial" if name in SPATIAL_BUNDLED else "planar"
        assert family_of(tomllib.loads(path.read_text())) == fam, name
        assert type(coopdyn.load_spec(path)).__name__ == ("SpatialSpec" if fam == "spatial" else "SystemSpec")
    spec = coopdyn.load_spec(SPATIAL)
    assert type(spec).__name__ == "SpatialSpec" and spec.structure()["family"] == "spatial"


def test_a_file_mixing_the_families_goes_to_the_spatial_reader_which_refuses_it():
    data = tomllib.loads(SPATIAL.read_text())
    data["arms"][1] = {"base": [0.0, 0.0], "link_lengths": [0.3, 0.3], "link_masses": [1.0, 1.0],
                       "link_inertias": [0.01, 0.01], "initial_joints_deg": [0.0, 0.0],
                       "grasp": {"point": [0.0, 0.0]}}
    assert family_of(data) == "spatial"
    with pytest.raises(SpecError, match="arms\\[1\\]"):
        coopdyn.model.spec.spec_from_dict(data, source=str(SPATIAL))


def test_a_planar_file_with_a_3_entry_gravity_stays_planar_and_is_refused_there():
    data = tomllib.loads(coopdyn.bundled_systems()["three_arm"].read_text())
    data["gravity"] = [0.0, -9.81, 0.0]
    assert family_of(data) == "planar"
    with pytest.raises(SpecError, match="gravity"):
        coopdyn.model.spec.spec_from_dict(data)


def test_a_spatial_system_of_ones_own_is_generated_by_the_command_line_and_then_loads(tmp_path):
    with pytest.raises(KernelError, match="coopdyn generate"):
        coopdyn.load_system(SPATIAL)  # not generated yet: the message says how
    out = tmp_path / "gen"
    r = subprocess.run([sys.executable, "-m", "coopdyn.report.cli", "generate", str(SPATIAL), "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    man = json.loads((out / "two_ur5_bar" / "manifest.json").read_text())
    assert man["family"] == "spatial" and sorted(man["modes"]) == ["FF", "FR", "RF", "RR"]
    s = coopdyn.load_system(SPATIAL, generated=out)
    assert type(s).__name__ == "SpatialSystem" and s.nq == 19 and s.nv == 18
    q, qd = s.initial_state()
    assert abs(s.constraints(q)[0][:6]).max() < 1e-12   # the rigid (left) weld closed by Newton's method
    assert np.all(np.isfinite(s.forward_dynamics(q, qd)))
