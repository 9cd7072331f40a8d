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

# The preamble of every file of lane kernels (the system's batch file, the laws', the sensitivities').
# (The C text names this file by its 0.2.0 path, derive/simd.py: the generated C stays byte for byte.)
BATCH_PREAMBLE = (
    "/* Lane (SIMD) versions of the kernels, printed by derive/simd.py from the same CasADi functions as\n"
    " * the scalar file; compiled with the host's vector instructions (coopdyn.build.SIMD_FLAGS). */\n"
    "#define CD_VECTOR\n#include <math.h>\n" + MATH_HEADER
    + "#define casadi_real double\n#define casadi_int long long int\n"
    "#ifndef CASADI_SYMBOL_EXPORT\n#if defined(__GNUC__)\n"
    "#define CASADI_SYMBOL_EXPORT __attribute__((visibility(\"default\")))\n#else\n"
    "#define CASADI_SYMBOL_EXPORT\n#endif\n#endif\n\n")

_BIN = {ca.OP_ADD: "+", ca.OP_SUB: "-", ca.OP_MUL: "*", ca.OP_DIV: "/"}
_CMP = {ca.OP_LT: "<", ca.OP_LE: "<=", ca.OP_EQ: "==", ca.OP_NE: "!="}
_UNARY = {ca.OP_SIN: "cd_vsin", ca.OP_COS: "cd_vcos", ca.OP_SQRT: "cd_vsqrt", ca.OP_FABS: "cd_vfabs",
          ca.OP_FLOOR: "cd_vfloor"}
_BINFN = {ca.OP_FMAX: "cd_vfmax", ca.OP_FMIN: "cd_vfmin", ca.OP_ATAN2: "cd_vatan2"}
# the scalar helpers CasADi's C calls (patch_scalar: sin, cos, fmax, fmin are coopdyn's)
_SUNARY = {ca.OP_SIN: "cd_sin", ca.OP_COS: "cd_cos", ca.OP_SQRT: "sqrt", ca.OP_FABS: "fabs", ca.OP_FLOOR: "floor"}
_SBINFN = {ca.OP_FMAX: "cd_fmax", ca.OP_FMIN: "cd_fmin", ca.OP_ATAN2: "atan2"}


def patch_scalar(code: str) -> str:
    """CasADi's C with the coopdyn math helpers inserted after <math.h> and used for sin, cos,
    fmax, fmin (the other operations are IEEE-exact or libm in both versions)."""
    body = re.sub(r"\bsin\(", "cd_sin(", code)
    body = re.sub(r"\bcos\(", "cd_cos(", body)
    for fn in ("fmax", "fmin"):
        old = f"return {fn}(x, y);"
        if f"casadi_real casadi_{fn}(" in body and body.count(old) != 1:  # the lanes would use cd_v{fn}
            raise RuntimeError(f"unexpected CasADi output: casadi_{fn} does not 'return {fn}(x, y);' once "
                               f"(derive/codegen/simd.py must learn the new form)")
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


def _sconst(v: float) -> str:
    if math.isnan(v):
        return "NAN"
    if math.isinf(v):
        return "INFINITY" if v > 0 else "-INFINITY"
    return repr(float(v))


def vector_prototype(cname: str, static: bool = True) -> str:
    return f"{'static ' if static else ''}void {cname}(const cdv* const* arg, cdv* const* res)"


def _expr(fn: ca.Function, k: int, op: int, x: list, vec: bool) -> str:
    """The C expression of instruction k (operation op on the operand expressions x): over lanes
    (vec, the cd_v* helpers) or scalar, each as CasADi's scalar C computes it."""
    one = "cd_splat({})" if vec else "{}"
    if op == ca.OP_CONST:
        return _const(fn.instruction_constant(k)) if vec else _sconst(fn.instruction_constant(k))
    if op == ca.OP_ASSIGN:
        return x[0]
    if op in _BIN:
        return f"{x[0]} {_BIN[op]} {x[1]}"
    if op == ca.OP_SQ:
        return f"{x[0]} * {x[0]}"
    if op == ca.OP_TWICE:
        return f"{one.format('2.0')} * {x[0]}"
    if op == ca.OP_NEG:
        return f"-{x[0]}"
    if op == ca.OP_INV:
        return f"{one.format('1.0')} / {x[0]}"
    if op in _UNARY:
        return f"{_UNARY[op] if vec else _SUNARY[op]}({x[0]})"
    if op in _BINFN:
        return f"{_BINFN[op] if vec else _SBINFN[op]}({x[0]}, {x[1]})"
    if vec:
        if op in _CMP:
            return f"cd_b2d({x[0]} {_CMP[op]} {x[1]})"
        if op == ca.OP_NOT:
            return f"cd_b2d({x[0]} == cd_splat(0.0))"
        if op == ca.OP_AND:
            return f"cd_b2d(({x[0]} != cd_splat(0.0)) & ({x[1]} != cd_splat(0.0)))"
        if op == ca.OP_OR:
            return f"cd_b2d(({x[0]} != cd_splat(0.0)) | ({x[1]} != cd_splat(0.0)))"
        if op == ca.OP_IF_ELSE_ZERO:
            return f"cd_vif0({x[0]}, {x[1]})"
    else:  # C's truth values as CasADi prints them: (x < y), (!x), (x && y), (x ? y : 0)
        if op in _CMP:
            return f"({x[0]} {_CMP[op]} {x[1]} ? 1.0 : 0.0)"
        if op == ca.OP_NOT:
            return f"({x[0]} == 0.0 ? 1.0 : 0.0)"
        if op == ca.OP_AND:
            return f"({x[0]} != 0.0 && {x[1]} != 0.0 ? 1.0 : 0.0)"
        if op == ca.OP_OR:
            return f"({x[0]} != 0.0 || {x[1]} != 0.0 ? 1.0 : 0.0)"
        if op == ca.OP_IF_ELSE_ZERO:
            return f"({x[0]} != 0.0 ? {x[1]} : 0.0)"
    raise NotImplementedError(f"{fn.name()}: CasADi operation {op} has no {'SIMD' if vec else 'scalar'} printer "
                              f"(derive/codegen/simd.py); add one matching CasADi's scalar C")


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
        else:
            s = f"a{o[0]} = {_expr(fn, k, op, [f'a{j}' for j in i], True)};"
        lines.append("  " + s)
    lines.append("}")
    return "\n".join(lines) + "\n"


def tangent_prototype(cname: str, members: bool, static: bool = True) -> str:
    nt = "cdv" if members else "casadi_real"
    return (f"{'static ' if static else ''}void {cname}(const {nt}* const* narg, const cdv* const* targ, "
            f"{nt}* const* nres, cdv* const* tres)")


def tangent_kernel(fn: ca.Function, cname: str, tangent_inputs, tangent_outputs, members: bool = False,
                   static: bool = True) -> str:
    """fn (nominal values and their directional derivatives, e.g. from ``ca.jtimes``) printed so
    that what does not depend on the seeds is computed once for all directions.

    Every instruction is nominal (it depends on no input in `tangent_inputs`) or a tangent one.
    Directions in lanes (``members=False``, a single run): nominal values are scalars
    (``casadi_real``), tangent values are ``cdv``, direction l in lane l. Members in lanes
    (``members=True``, a batch): nominal values are ``cdv`` (member l in lane l), and the tangent
    part runs once per direction, ``CD_ND`` of them. Either way each value is computed with
    the operations of CasADi's scalar C (as `vector_kernel`), so a nominal output equals the
    function's scalar kernel bit for bit, and a direction's tangent is the same in both layouts
    and at any lane count.

    Parameters
    ----------
    fn : casadi.Function
        An SX function.
    cname : str
        The C name.
    tangent_inputs, tangent_outputs : set of int
        Indices of fn's inputs that are seeds and of its outputs that are tangents.
    members : bool
        The layout (above).
    static : bool
        Print the function ``static``.

    Returns
    -------
    str
        ``void cname(const NT* const* narg, const cdv* const* targ, NT* const* nres, cdv* const* tres)``
        with NT the nominal type: narg[i] / nres[i] for fn's nominal inputs / outputs i (nnz
        values each), targ[i] / tres[i] for the tangent ones; with members, entry j of direction
        d is targ[i][j * CD_ND + d]. The other pointers are not read.

    Raises
    ------
    ValueError
        A nominal output depends on a seed.
    """
    if not fn.is_a("SXFunction"):
        raise TypeError(f"{fn.name()}: only SX functions can be printed for SIMD lanes")
    tin, tout = set(tangent_inputs), set(tangent_outputs)
    nt = "cdv" if members else "casadi_real"
    # Every value gets its own variable (n<k> nominal, t<k> tangent, k the instruction), so the
    # nominal part can run first and the tangent part after it: with members, once per direction
    # (a loop whose body is one direction's code, not CD_ND copies of it).
    var, nominal, tangent = {}, [], []  # var: work slot -> (is_tangent, the variable holding it now)

    def as_t(entry):
        is_t, v = entry
        return v if is_t or members else f"cd_splat({v})"
    for k in range(fn.n_instructions()):
        op, o, i = fn.instruction_id(k), fn.instruction_output(k), fn.instruction_input(k)
        if op == ca.OP_INPUT:
            if i[0] in tin:
                tangent.append(f"cdv t{k} = targ[{i[0]}][{f'{i[1]} * CD_ND + d' if members else i[1]}];")
                var[o[0]] = (True, f"t{k}")
            else:
                nominal.append(f"{nt} n{k} = narg[{i[0]}][{i[1]}];")
                var[o[0]] = (False, f"n{k}")
        elif op == ca.OP_OUTPUT:
            if o[0] in tout:
                tangent.append(f"tres[{o[0]}][{f'{o[1]} * CD_ND + d' if members else o[1]}] = {as_t(var[i[0]])};")
            elif var[i[0]][0]:
                raise ValueError(f"{fn.name()}: output {fn.name_out(o[0])} is nominal but depends on a seed")
            else:
                nominal.append(f"nres[{o[0]}][{o[1]}] = {var[i[0]][1]};")
        elif any(var[j][0] for j in i):
            tangent.append(f"cdv t{k} = {_expr(fn, k, op, [as_t(var[j]) for j in i], True)};")
            var[o[0]] = (True, f"t{k}")
        else:
            nominal.append(f"{nt} n{k} = {_expr(fn, k, op, [var[j][1] for j in i], members)};")
            var[o[0]] = (False, f"n{k}")
    lines = [tangent_prototype(cname, members, static), "{"] + ["  " + x for x in nominal]
    if members:
        lines += ["  int d;", "  for (d = 0; d < CD_ND; ++d) {"] + ["    " + x for x in tangent] + ["  }"]
    else:
        lines += ["  " + x for x in tangent]
    return "\n".join(lines + ["}"]) + "\n"


def split_counts(fn: ca.Function, tangent_inputs) -> tuple[int, int]:
    """(nominal, tangent): fn's operations that `tangent_kernel` prints once and per direction
    (inputs, outputs and constants not counted)."""
    tin, kind, counts = set(tangent_inputs), {}, [0, 0]
    for k in range(fn.n_instructions()):
        op, o, i = fn.instruction_id(k), fn.instruction_output(k), fn.instruction_input(k)
        if op == ca.OP_INPUT:
            kind[o[0]] = i[0] in tin
        elif op not in (ca.OP_OUTPUT, ca.OP_CONST):
            t = any(kind[j] for j in i)
            kind[o[0]] = t
            counts[t] += 1
        elif op == ca.OP_CONST:
            kind[o[0]] = False
    return counts[0], counts[1]
