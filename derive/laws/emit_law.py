"""Emit one control law for one system: its kernel as C (scalar) and over SIMD lanes, each in
a small file of its own, and the law's manifest entry. The compiled loops of the system's mode
libraries call the kernel through a pointer (templates/run_common.c: cd_law_t), so a law never
recompiles the plant.

    <sys>_law_<id>.c         the kernel <sys>_law_<id> (CasADi's C, coopdyn math helpers)
    <sys>_law_<id>_batch.c   the lane kernel <sys>_law_<id>_v (derive/codegen/simd.py), compiled with SIMD_FLAGS
"""
from __future__ import annotations

import hashlib
import tempfile
from pathlib import Path

import casadi as ca

from coopdyn._version import __version__

from . import law as L
from ..codegen import simd


def _codegen(fn: ca.Function, c_name: str) -> str:
    cg = ca.CodeGenerator(c_name, {"with_header": False, "casadi_real": "double", "casadi_int": "long long int"})
    cg.add(fn)
    with tempfile.TemporaryDirectory() as d:
        cg.generate(d + "/")
        return simd.patch_scalar((Path(d) / c_name).read_text())


def law_id(law: L.LawFile, builtin: bool) -> str:
    """C-safe identifier of a law: its name for a built-in; name + source hash for a user's law."""
    return law.name if builtin else f"{law.name}_{law.source_hash[:10]}"


def generate_law(law: L.LawFile, sys_name: str, structure, links, out: Path, stamp: str,
                 builtin: bool = False, batch_preamble: str = "") -> dict:
    """Write the law's two C files into `out` and return its manifest entry (dict)."""
    lid = law_id(law, builtin)
    kname = f"{sys_name}_law_{lid}"
    fn, layout = L.law_function(kname, law, structure, links)
    out = Path(out)
    cfile, bfile = f"{kname}.c", f"{kname}_batch.c"
    what = f"Control law '{law.name}' ({law.path.name}, sha256 {law.source_hash[:16]}) for system '{sys_name}'."
    (out / cfile).write_text(stamp_text(stamp, what) + _codegen(fn, cfile))
    (out / bfile).write_text(stamp_text(stamp, what + " SIMD lanes.") + batch_preamble
                             + simd.vector_kernel(fn, f"{kname}_v", static=False)
                             + f"\nCASADI_SYMBOL_EXPORT int {kname}_lanes(void) {{ return CD_LANES; }}\n")
    ins = [{"name": fn.name_in(i), "size": int(fn.nnz_in(i))} for i in range(fn.n_in())]
    outs = [{"name": fn.name_out(i), "size": int(fn.nnz_out(i))} for i in range(fn.n_out())]
    kernel = {"name": kname, "file": cfile, "inputs": ins, "outputs": outs,
              "doc": f"Law '{law.name}': {', '.join(L.LAW_INPUTS)} -> {', '.join(L.LAW_OUTPUTS)} (docs/laws.md).",
              "n_instructions": int(fn.n_instructions()), "n_nodes": int(fn.n_nodes()),
              "work": {"arg": int(fn.sz_arg()), "res": int(fn.sz_res()), "iw": int(fn.sz_iw()), "w": int(fn.sz_w())}}
    return {"name": law.name, "id": lid, "builtin": builtin, "source": law.path.name,
            "source_hash": law.source_hash, "params": list(law.params), "defaults": dict(law.params),
            "states": layout["states"], "signals": layout["signals"], "sizes": layout["sizes"],
            "uses_f_meas": layout["uses_f_meas"],
            "file": cfile, "batch_file": bfile, "kernel": kernel, "lane_kernel": f"{kname}_v",
            "lanes": f"{kname}_lanes"}


def stamp_text(h: str, what: str) -> str:
    return (f"/* coopdyn {__version__} generated file: DO NOT EDIT. {what}\n"
            f" * inputs hash {h}; regenerated from derive/ and the law file. */\n")


def law_hash(law: L.LawFile, system_inputs_hash: str) -> str:
    """Content key of a user law's generated files: the law's source and the system's inputs hash
    (structure, derive/ sources, tool versions)."""
    return hashlib.sha256((law.source_hash + system_inputs_hash).encode()).hexdigest()[:16]
