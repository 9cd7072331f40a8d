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

from coopdyn.errors import CoopdynError
from coopdyn.spec import load_spec

from .emit import generate

ROOT = Path(__file__).resolve().parent.parent
BUNDLED = sorted((ROOT / "runtime" / "systems").glob("*.toml"))
INIT = '"""Generated C kernels and manifests (written by `make generate`; do not edit)."""\n'


def _diff(a: Path, b: Path) -> list[str]:
    out = []
    names = {p.relative_to(a).as_posix() for p in a.rglob("*") if p.is_file()} | \
            {p.relative_to(b).as_posix() for p in b.rglob("*") if p.is_file()}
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
    target = Path(tempfile.mkdtemp(prefix="coopdyn-gen-")) if args.check else args.out
    target.mkdir(parents=True, exist_ok=True)
    (target / "__init__.py").write_text(INIT)
    for spec in specs:
        t0 = time.perf_counter()
        d = generate(spec, target)
        print(f"generated {d.name}/ ({len(list(d.iterdir()))} files) in {time.perf_counter() - t0:.1f} s")
    if args.check:
        stale = []
        for spec in specs:
            stale += [f"{spec.name}/{x}" for x in _diff(target / spec.name, args.out / spec.name)]
        if stale:
            print(f"error: {args.out} is stale: {len(stale)} file(s) differ from a fresh generation: "
                  + ", ".join(stale) + ". Run `make generate` and commit generated/.", file=sys.stderr)
            return 1
        print(f"{args.out} is fresh")
    return 0


if __name__ == "__main__":
    sys.exit(main())
