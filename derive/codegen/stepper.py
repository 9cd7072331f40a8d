"""Emit the stepper (coopdyn.Stepper) of one grasp mode: templates/stepper.h (the context struct),
templates/stepper.c (members one at a time, appended to <sys>_<mode>.c) and
templates/stepper_batch.c (SIMD lanes, appended to <sys>_<mode>_batch.c).

Every size comes from the mode's own kernels (state, cstep, outputs, crecord), never from the
number of arms, so the stepper follows whatever the kernels take: NY minimal-state values, NR
reference angles, NQ coordinates, NS elbow sines, NT torques, NP plant and NWP wall parameters.
The remaining @...@ placeholders (@PRE@, @WORK_*@) are those of emit.generate's loops.
"""
from __future__ import annotations

from pathlib import Path

TEMPLATES = Path(__file__).resolve().parent / "templates"


def _by_suffix(kernels, suffix):
    for k in kernels:
        if k.name.endswith("_" + suffix):
            return k.fn
    raise KeyError(f"the stepper needs the mode kernel *_{suffix}")


def sizes(kernels) -> dict[str, int]:
    """The stepper's sizes, read off the mode's kernels."""
    state, cstep = _by_suffix(kernels, "state"), _by_suffix(kernels, "cstep")
    outputs, crecord = _by_suffix(kernels, "outputs"), _by_suffix(kernels, "crecord")
    nnz_in = lambda f, nm: int(f.nnz_in(f.index_in(nm)))  # noqa: E731
    nnz_out = lambda f, nm: int(f.nnz_out(f.index_out(nm)))  # noqa: E731
    return {"NY": nnz_in(cstep, "y"), "NR": nnz_in(state, "qref"), "NQ": nnz_out(state, "q"),
            "NS": nnz_out(state, "s2"), "NT": nnz_in(cstep, "tau"), "NP": nnz_in(cstep, "p"),
            "NWP": nnz_in(cstep, "wall"), "NOUT": sum(int(outputs.nnz_out(i)) for i in range(outputs.n_out())),
            "NROW": nnz_out(crecord, "row")}


def _fill(text: str, kernels) -> str:
    sz = sizes(kernels)
    outputs = _by_suffix(kernels, "outputs")
    ptrs, off = [], 0
    for i in range(outputs.n_out()):
        ptrs.append(f"out[{i}] = row + {off};")
        off += int(outputs.nnz_out(i))
    text = text.replace("@ST_OUTPTRS@", " ".join(ptrs))
    for key, val in sz.items():
        text = text.replace(f"@ST_{key}@", str(val))
    return text


def scalar(kernels) -> str:
    """C of the one-member-at-a-time stepper, for the mode file."""
    return _fill((TEMPLATES / "stepper.h").read_text() + (TEMPLATES / "stepper.c").read_text(), kernels)


def lanes(kernels) -> str:
    """C of the SIMD stepper, for the mode's batch file (after its lane kernels and run_common)."""
    return _fill((TEMPLATES / "stepper.h").read_text() + (TEMPLATES / "stepper_batch.c").read_text(), kernels)


def law_sample(kernels, template: str) -> str:
    """C of the lane control sample of any law (templates/stepper_law_batch.c), after `lanes`."""
    return _fill(template, kernels)
