"""`python -m coopdyn_derive [SYSTEM.toml ...] [--out DIR] [--check]`.

Without system files it regenerates every system bundled with coopdyn. With --check it generates
into a temporary folder and fails if anything differs from what is in DIR (CI's freshness check).
"""
from __future__ import annotations

import argparse
import filecmp
import sys
import tempfile
import time
from pathlib import Path

from coopdyn.core.errors import CoopdynError
from coopdyn.model.spec import load_spec

from .emit import generate

ROOT = Path(__file__).resolve().parent.parent
BUNDLED = sorted((ROOT / "runtime" / "systems").glob("*.toml"))
INIT = '"""Generated C kernels and manifests (written by `make generate`; do not edit)."""\n'


def _diff(a: Path, b: Path) -> list[str]:
    out = []
    def files(root):
        return {p.relative_to(root).as_posix() for p in root.rglob("*")
                if p.is_file() and "__pycache__" not in p.parts}
    names = files(a) | files(b)
    for nm in sorted(names):
        pa, pb = a / nm, b / nm
        if not pa.exists() or not pb.exists() or not filecmp.cmp(pa, pb, shallow=False):
            out.append(nm)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m coopdyn_derive", description=__doc__)
    ap.add_argument("systems", nargs="*", type=Path, help="system files (default: the bundled ones)")
    ap.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder (default generated/)")
    ap.add_argument("--check", action="store_true", help="fail if the output folder is not fresh")
    args = ap.parse_args(argv)
    files = args.systems or BUNDLED
    try:
        specs = [load_spec(f) for f in files]
    except CoopdynError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.out == ROOT / "generated" and not (ROOT / "pyproject.toml").is_file():
        print(f"error: {ROOT} is not a coopdyn checkout; pass --out DIR (or use `coopdyn generate`)",
              file=sys.stderr)
        return 2
    if args.check:
        with tempfile.TemporaryDirectory(prefix="coopdyn-gen-") as tmp:
            return _generate_and_check(specs, Path(tmp), args.out, whole_tree=not args.systems)
    _generate(specs, args.out)
    return 0


def _generate(specs, target: Path):
    target.mkdir(parents=True, exist_ok=True)
    (target / "__init__.py").write_text(INIT)
    for spec in specs:
        t0 = time.perf_counter()
        if spec.structure().get("family", "planar") == "spatial":
            from .spatial.emit import generate as generate_spatial
            d = generate_spatial(spec, target)
        else:
            d = generate(spec, target)
        print(f"generated {d.name}/ ({len(list(d.iterdir()))} files) in {time.perf_counter() - t0:.1f} s")


def _generate_and_check(specs, target: Path, committed: Path, whole_tree: bool) -> int:
    _generate(specs, target)
    if whole_tree:  # every file of the committed tree, orphans included
        stale = _diff(target, committed)
    else:
        stale = [f"{spec.name}/{x}" for spec in specs for x in _diff(target / spec.name, committed / spec.name)]
    if stale:
        print(f"error: {committed} is stale: {len(stale)} file(s) differ from a fresh generation: "
              + ", ".join(stale) + ". Run `make generate` and commit generated/.", file=sys.stderr)
        return 1
    print(f"{committed} is fresh")
    return 0


if __name__ == "__main__":
    sys.exit(main())
