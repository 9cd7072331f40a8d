"""Which model family reads a system file (`coopdyn.model.spec.family_of`), and what a family that
can be read but not yet simulated says (the spatial family, while its model is being built)."""
from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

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


def test_a_spatial_system_is_read_but_not_simulated_yet_and_says_so():
    with pytest.raises(KernelError, match="reads and checks its file"):
        coopdyn.load_system(SPATIAL)
    r = subprocess.run([sys.executable, "-m", "coopdyn_derive", str(SPATIAL), "--out", "unused"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "cannot generate their kernels yet" in r.stderr
