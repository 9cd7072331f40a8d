"""Packaging glue: the generated systems are data folders (generated/<system>/), one package each,
listed here because their names come from the bundled system files (pyproject.toml has the rest)."""
from pathlib import Path

from setuptools import setup

HERE = Path(__file__).resolve().parent
GENERATED = sorted(p.name for p in (HERE / "generated").iterdir() if (p / "manifest.json").is_file())
PACKAGES = ["coopdyn", "coopdyn.systems", "coopdyn.scenarios", "coopdyn.sweeps", "coopdyn.tunes", "coopdyn.generated",
            "coopdyn_derive", "coopdyn_derive.templates"] + [f"coopdyn.generated.{g}" for g in GENERATED]

setup(packages=PACKAGES, package_data={f"coopdyn.generated.{g}": ["*.c", "*.h", "*.json"] for g in GENERATED})
