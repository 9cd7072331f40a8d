"""C printers of our own for CasADi SX functions.

`patch_scalar` rewrites CasADi's generated C to call the coopdyn math helpers
(templates/cd_math.h) instead of libm's sin, cos, fmax and fmin. `vector_kernel` prints the
same function, instruction by instruction in CasADi's order, over the vector type `cdv` (one lane
per batch member). Same operations in the same order on the same helpers: a lane equals the
scalar kernel bit for bit, which tests/test_simd.py checks on every kernel.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import casadi as ca

MATH_HEADER = (Path(__file__).resolve().parent / "templates" / "cd_math.h").read_text()

_BIN = {ca.OP_ADD: "+", ca.OP_SUB: "-", ca.OP_MUL: "*", ca.OP_DIV: "/"}
_CMP = {ca.OP_LT: "<", ca.OP_LE: "<=", ca.OP_EQ: "==", ca.OP_NE: "!="}
_UNARY = {ca.OP_SIN: "cd_vsin", ca.OP_COS: "cd_vcos", ca.OP_SQRT: "cd_vsqrt", ca.OP_FABS: "cd_vfabs",
          ca.OP_FLOOR: "cd_vfloor"}
_BINFN = {ca.OP_FMAX: "cd_vfmax", ca.OP_FMIN: "cd_vfmin", ca.OP_ATAN2: "cd_vatan2"}


def patch_scalar(code: str) -> str:
    """CasADi's C with the coopdyn math helpers inserted after <math.h> and used for sin, cos,
    fmax, fmin (the other operations are IEEE-exact or libm in both versions)."""
    body = re.sub(r"\bsin\(", "cd_sin(", code)
    body = re.sub(r"\bcos\(", "cd_cos(", body)
    for fn in ("fmax", "fmin"):
        old = f"return {fn}(x, y);"
        if f"casadi_real casadi_{fn}(" in body and body.count(old) != 1:  # the lanes would use cd_v{fn}
            raise RuntimeError(f"unexpected CasADi output: casadi_{fn} does not 'return {fn}(x, y);' once "
                               f"(derive/simd.py must learn the new form)")
        body = body.replace(old, f"return cd_{fn}(x, y);")
    head, sep, tail = body.partition("#include <math.h>\n")
    if not sep:
        raise RuntimeError("unexpected CasADi output: no '#include <math.h>'")
    return head + sep + MATH_HEADER + tail


def _const(v: float) -> str:
    if math.isnan(v):
        return "cd_splat(NAN)"
    if math.isinf(v):
        return "cd_splat(INFINITY)" if v > 0 else "cd_splat(-INFINITY)"
    return f"cd_splat({float(v)!r})"


def vector_prototype(cname: str, static: bool = True) -> str:
    return f"{'static ' if static else ''}void {cname}(const cdv* const* arg, cdv* const* res)"


def vector_kernel(fn: ca.Function, cname: str, static: bool = True) -> str:
    """`[static] void cname(const cdv* const* arg, cdv* const* res)`: fn over CD_LANES members.
    arg[i] points at fn's input i as nnz vectors (entry j of every lane is arg[i][j]); every
    argument must be given (CasADi's NULL-means-zero is not supported here)."""
    if not fn.is_a("SXFunction"):
        raise TypeError(f"{fn.name()}: only SX functions can be printed for SIMD lanes")
    n_w = max(int(fn.sz_w()), 1)
    lines = [vector_prototype(cname, static), "{"]
    for k in range(0, n_w, 16):
        lines.append("  cdv " + ", ".join(f"a{i}" for i in range(k, min(n_w, k + 16))) + ";")
    for k in range(fn.n_instructions()):
        op, o, i = fn.instruction_id(k), fn.instruction_output(k), fn.instruction_input(k)
        if op == ca.OP_INPUT:
            s = f"a{o[0]} = arg[{i[0]}][{i[1]}];"
        elif op == ca.OP_OUTPUT:
            s = f"res[{o[0]}][{o[1]}] = a{i[0]};"
        elif op == ca.OP_CONST:
            s = f"a{o[0]} = {_const(fn.instruction_constant(k))};"
        elif op == ca.OP_ASSIGN:
            s = f"a{o[0]} = a{i[0]};"
        elif op in _BIN:
            s = f"a{o[0]} = a{i[0]} {_BIN[op]} a{i[1]};"
        elif op == ca.OP_SQ:
            s = f"a{o[0]} = a{i[0]} * a{i[0]};"
        elif op == ca.OP_TWICE:
            s = f"a{o[0]} = cd_splat(2.0) * a{i[0]};"
        elif op == ca.OP_NEG:
            s = f"a{o[0]} = -a{i[0]};"
        elif op == ca.OP_INV:
            s = f"a{o[0]} = cd_splat(1.0) / a{i[0]};"
        elif op in _UNARY:
            s = f"a{o[0]} = {_UNARY[op]}(a{i[0]});"
        elif op in _BINFN:
            s = f"a{o[0]} = {_BINFN[op]}(a{i[0]}, a{i[1]});"
        elif op in _CMP:
            s = f"a{o[0]} = cd_b2d(a{i[0]} {_CMP[op]} a{i[1]});"
        elif op == ca.OP_NOT:
            s = f"a{o[0]} = cd_b2d(a{i[0]} == cd_splat(0.0));"
        elif op == ca.OP_AND:
            s = f"a{o[0]} = cd_b2d((a{i[0]} != cd_splat(0.0)) & (a{i[1]} != cd_splat(0.0)));"
        elif op == ca.OP_OR:
            s = f"a{o[0]} = cd_b2d((a{i[0]} != cd_splat(0.0)) | (a{i[1]} != cd_splat(0.0)));"
        elif op == ca.OP_IF_ELSE_ZERO:
            s = f"a{o[0]} = cd_vif0(a{i[0]}, a{i[1]});"
        else:
            raise NotImplementedError(f"{fn.name()}: CasADi operation {op} has no SIMD printer "
                                      f"(derive/simd.py); add one matching CasADi's scalar C")
        lines.append("  " + s)
    lines.append("}")
    return "\n".join(lines) + "\n"
