"""`Kernel`: one generated C function, its CasADi function and its docs; `finish` builds the
CasADi function of a kernel from its expressions (dense outputs, common subexpressions shared)."""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca


@dataclass(frozen=True)
class Kernel:
    name: str            # C symbol, prefixed with the system (and mode) name
    fn: ca.Function
    doc: str


def finish(name, ins, outs, in_names, out_names):
    outs = [ca.densify(o) for o in outs]
    try:
        outs = ca.cse(outs)
    except AttributeError:  # CasADi < 3.6 has no cse(); the SX graph is still shared
        pass
    return ca.Function(name, ins, outs, in_names, out_names)
