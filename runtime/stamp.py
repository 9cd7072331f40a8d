"""The inputs hash that stamps generated code: spec structure, derive/ sources, tool versions.

Shared by `coopdyn_derive` (which writes it) and the runtime (which, in a checkout, recomputes it
to refuse stale kernels). Reads package versions from metadata, so it imports neither SymPy nor
CasADi.
"""
from __future__ import annotations

import hashlib
import json
from importlib import metadata
from pathlib import Path

MANIFEST_VERSION = 1
TOOLS = ("casadi", "sympy")


def tool_versions() -> dict:
    out = {}
    for t in TOOLS:
        try:
            out[t] = metadata.version(t)
        except metadata.PackageNotFoundError:
            out[t] = None
    return out


def derive_sources_digest(derive_dir: Path) -> list[tuple[str, str]]:
    files = sorted(p for p in Path(derive_dir).rglob("*") if p.is_file() and p.suffix in (".py", ".c", ".h")
                   and "__pycache__" not in p.parts)
    return [(p.relative_to(derive_dir).as_posix(), hashlib.sha256(p.read_bytes()).hexdigest()) for p in files]


# Runtime modules the generator imports (parameter layout, structure, this hash).
RUNTIME_INPUTS = ("spec.py", "stamp.py")


def inputs_hash(name: str, structure: dict, modes: list[str], derive_dir: Path, versions: dict) -> str:
    here = Path(__file__).resolve().parent
    runtime = [(f, hashlib.sha256((here / f).read_bytes()).hexdigest()) for f in RUNTIME_INPUTS]
    h = hashlib.sha256(json.dumps({
        "manifest_version": MANIFEST_VERSION, "name": name, "structure": structure, "modes": sorted(modes),
        "derive": derive_sources_digest(derive_dir), "runtime": runtime, "tools": versions,
    }, sort_keys=True).encode())
    return h.hexdigest()[:16]


def modes_for(n_arms: int, own_mode: str, can_rigid=None) -> list[str]:
    """Grasp-mode variants generated: every rigid/flexible combination for up to 4 arms; beyond
    that the file's own mode plus all-rigid and all-flexible (2^n variants would build slowly).
    can_rigid: per arm, False where a rigid grasp would over-constrain the arm (those arms are
    flexible in every mode)."""
    import itertools
    ok = list(can_rigid) if can_rigid is not None else [True] * n_arms
    fix = lambda m: "".join(c if ok[i] else "F" for i, c in enumerate(m))  # noqa: E731
    if n_arms <= 4:
        return sorted({fix("".join(m)) for m in itertools.product("RF", repeat=n_arms)},
                      key=lambda m: [ "RF".index(c) for c in m])
    return sorted({fix(own_mode), fix("R" * n_arms), "F" * n_arms})
