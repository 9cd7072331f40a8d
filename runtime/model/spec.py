"""System files, for every model family: read the TOML, choose the family, and have it validate and
freeze the file into its spec (the planar family's `coopdyn.model.planar.spec.SystemSpec`).

The spec is the one object that crosses from `derive/` (which generates kernels for its
*structure*) to the runtime (which feeds its *parameters* to the kernels).
"""
from __future__ import annotations

import tomllib
from pathlib import Path

from ..core.errors import SpecError
from .planar import spec as planar_spec

# The model families whose system files coopdyn reads.
FAMILIES = ("planar", "spatial")


def family_of(data: dict) -> str:
    """The model family of a system file's table: spatial when an arm names a ``urdf`` (its
    reader refuses a file that mixes them) or ``gravity`` has three entries, else planar."""
    arms = data.get("arms") if isinstance(data, dict) else None
    if isinstance(arms, list) and any(isinstance(a, dict) and "urdf" in a for a in arms):
        return "spatial"
    g = data.get("gravity") if isinstance(data, dict) else None
    if isinstance(g, list) and len(g) == 3 and not any(isinstance(a, dict) and "link_lengths" in a for a in arms or ()):
        return "spatial"
    return "planar"


def family_spec_module(family: str = "planar"):
    """The spec module of a family: its `spec_from_dict`, parameter layout and names (the
    spatial reader, with its URDF parser, is imported when a spatial file is first read)."""
    if family == "planar":
        return planar_spec
    if family == "spatial":
        from .spatial import spec as spatial_spec
        return spatial_spec
    raise ValueError(f"no model family {family!r} (known: {', '.join(FAMILIES)})")


def load_spec(path):
    """Read and validate a TOML system file.

    Parameters
    ----------
    path : str or Path
        The system file.

    Returns
    -------
    SystemSpec
        The family's validated, immutable spec.

    Raises
    ------
    SpecError
        The file is missing, not TOML, or invalid: every problem is listed with its field.
    """
    path = Path(path)
    if not path.is_file():
        raise SpecError(path, [f"file not found (looked for {path})"])
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SpecError(path, [f"not valid TOML: {e}"]) from None
    return spec_from_dict(data, source=str(path))




def spec_from_dict(data: dict, source: str = "<dict>"):
    """Validate a system file's table (as `load_spec` reads it) into its family's spec.

    Parameters
    ----------
    data : dict
        The parsed TOML.
    source : str
        Where it came from, for the error messages.

    Returns
    -------
    SystemSpec

    Raises
    ------
    SpecError
        Every problem, with its field.
    """
    return family_spec_module(family_of(data)).spec_from_dict(data, source=source)
