"""The inputs hash that stamps generated code: what shapes the generated C, and nothing else.

Shared by `coopdyn_derive` (which writes it) and the runtime (which, in a checkout, recomputes it
to refuse stale kernels). Reads package versions from metadata, so it imports neither SymPy nor
CasADi.

The hash covers:

- the system's structure (arms with their links, grasp kinds and independent joints, virtual
  links) and the grasp modes generated;
- the generator's Python sources (``derive/**/*.py`` except the command line ``__main__.py`` and
  the folders of the *other* model families, `FAMILY_DIRS`: a planar system's kernels do not go
  stale when the spatial family's generator changes) as tokens, without comments, blank lines
  and docstrings, so editing those marks nothing stale;
- the C templates (``derive/codegen/templates/*.c``, ``*.h``) byte for byte (their text is copied into
  the generated files);
- the built-in law files (``coopdyn/laws/*.py``, as tokens): the built-in laws' kernels come from them;
- the run-time parameter layout from ``coopdyn.spec`` (:data:`SPEC_LAYOUT`: ``ARM_PARAMS``,
  ``GLOBAL_PARAMS``, ``GRASP_TYPES`` and the parameter names of this system), not the whole file;
- coopdyn's own version (``coopdyn.__version__``): generated code belongs to one release;
- the versions of SymPy and CasADi, and :data:`MANIFEST_VERSION` / :data:`HASH_SCHEME`.
"""
from __future__ import annotations

import hashlib
import io
import json
import tokenize
from importlib import metadata
from pathlib import Path

from .._version import __version__

MANIFEST_VERSION = 1
HASH_SCHEME = 5  # bump when what the hash covers changes
TOOLS = ("casadi", "sympy")
# Names in coopdyn.spec that fix the layout of the kernels' parameter vectors.
SPEC_LAYOUT = ("ARM_PARAMS", "GLOBAL_PARAMS", "GRASP_TYPES", "GRASP_KINDS", "WELD_PARAMS", "N_CONSTRAINTS")
# derive/ files that do not shape the generated code.
DERIVE_EXCLUDED = ("__main__.py",)
# derive/ folders that belong to one model family: a system's hash covers its own family's only.
FAMILY_DIRS = ("planar", "spatial")
LAWS_DIR = Path(__file__).resolve().parent.parent / "laws"


def tool_versions() -> dict:
    """Installed versions of the generator's tools (None where not installed)."""
    out = {}
    for t in TOOLS:
        try:
            out[t] = metadata.version(t)
        except metadata.PackageNotFoundError:
            out[t] = None
    return out


def python_tokens(source: str) -> str:
    """The token stream of Python source without comments, blank lines and docstrings (a string
    that forms a statement on its own), one token per line: what the code does, not its notes."""
    out = []
    prev = tokenize.NEWLINE
    dropped = False
    toks = _merge_fstrings(list(tokenize.generate_tokens(io.StringIO(source).readline)), source)
    for i, tok in enumerate(toks):
        if tok.type in (tokenize.COMMENT, tokenize.NL, tokenize.ENCODING):
            continue
        if dropped and tok.type == tokenize.NEWLINE:
            dropped = False
            continue  # the end of a dropped docstring's line
        dropped = False
        if tok.type == tokenize.STRING and prev in (tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT):
            nxt = next((t for t in toks[i + 1:] if t.type not in (tokenize.COMMENT, tokenize.NL)), None)
            if nxt is None or nxt.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
                dropped = True
                continue  # a docstring (or another bare string statement)
        out.append("NEWLINE" if tok.type == tokenize.NEWLINE else f"{tokenize.tok_name[tok.type]} {tok.string}")
        prev = tok.type
    return "\n".join(out)


def _merge_fstrings(toks, source):
    """Python >= 3.12 splits an f-string into FSTRING_START ... FSTRING_END tokens; fold each back
    into one STRING token of its source text, as Python 3.11 has it, so the hash is the same."""
    start_t = getattr(tokenize, "FSTRING_START", None)
    if start_t is None:
        return toks
    end_t = tokenize.FSTRING_END
    lines = source.splitlines(keepends=True)
    offsets = [0]
    for ln in lines:
        offsets.append(offsets[-1] + len(ln))
    pos = lambda rc: offsets[rc[0] - 1] + rc[1]  # noqa: E731
    out, i = [], 0
    while i < len(toks):
        tok = toks[i]
        if tok.type != start_t:
            out.append(tok)
            i += 1
            continue
        depth, j = 0, i
        while True:
            depth += toks[j].type == start_t
            depth -= toks[j].type == end_t
            if depth == 0:
                break
            j += 1
        text = source[pos(tok.start):pos(toks[j].end)]
        out.append(tokenize.TokenInfo(tokenize.STRING, text, tok.start, toks[j].end, tok.line))
        i = j + 1
    return out


def derive_sources_digest(derive_dir: Path, family: str | None = None) -> list[tuple[str, str]]:
    """(relative path, sha256) of every generator source that shapes the generated code of a
    system of `family` (None: every source, as for the law files' folder)."""
    derive_dir = Path(derive_dir)
    others = tuple(f for f in FAMILY_DIRS if f != family) if family else ()
    files = sorted(p for p in derive_dir.rglob("*") if p.is_file() and p.suffix in (".py", ".c", ".h")
                   and "__pycache__" not in p.parts and p.relative_to(derive_dir).as_posix() not in DERIVE_EXCLUDED
                   and p.relative_to(derive_dir).parts[0] not in others)
    out = []
    for p in files:
        data = p.read_bytes()
        if p.suffix == ".py":
            data = python_tokens(data.decode("utf-8")).encode()
        out.append((p.relative_to(derive_dir).as_posix(), hashlib.sha256(data).hexdigest()))
    return out


def family_of_structure(structure) -> str:
    """The model family of a structure (``SystemSpec.structure()``): its ``family`` entry, else planar."""
    return structure.get("family", "planar") if isinstance(structure, dict) else "planar"


def spec_layout(structure) -> dict:
    """The run-time parameter layout the kernels are generated for (from coopdyn.spec);
    structure: SystemSpec.structure() (or, for 2-link point-grasp arms, their number)."""
    from .spec import family_spec_module
    spec = family_spec_module(family_of_structure(structure))
    out = {}
    for name in SPEC_LAYOUT:
        if hasattr(spec, name):
            v = getattr(spec, name)
            out[name] = dict(v) if isinstance(v, dict) else list(v)
    arms = structure.get("arms", structure["n_arms"]) if isinstance(structure, dict) else structure
    out["param_names"] = list(spec.param_names(arms))
    return out


def inputs_hash(name: str, structure: dict, modes: list[str], derive_dir: Path, versions: dict) -> str:
    """16 hex digits over everything that shapes the generated code of one system (module docstring)."""
    h = hashlib.sha256(json.dumps({
        "manifest_version": MANIFEST_VERSION, "hash_scheme": HASH_SCHEME, "coopdyn": __version__, "name": name, "structure": structure,
        "modes": sorted(modes), "derive": derive_sources_digest(derive_dir, family_of_structure(structure)),
        "laws": derive_sources_digest(LAWS_DIR),
        "spec_layout": spec_layout(structure), "tools": versions,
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
