"""What a law file is made of: the local modules it imports (`local_modules`) and the hash of
them all (`sources_hash`), which keys its generated kernels. Read by the runtime (`law`) and by
the law compiler (``coopdyn_derive.laws``); imports nothing of coopdyn.
"""
from __future__ import annotations

import ast
import hashlib
import sys
from pathlib import Path

# Top-level names never resolved in a law's folder: the standard library and coopdyn itself.
NOT_LOCAL = frozenset(sys.stdlib_module_names) | frozenset(sys.builtin_module_names) | {"coopdyn", "coopdyn_derive"}


def local_modules(path) -> dict[str, Path]:
    """The modules a law file imports from its own folder, transitively.

    A module is local when its import resolves to a file under the law's folder, as it does when
    that folder is first on ``sys.path`` (``python my_law.py``): ``name.py``, a package's
    ``name/__init__.py``, and the imported submodules of such a package. The standard library and
    coopdyn are never local; anything else found on ``sys.path`` (site-packages) is not under the
    folder. The import statements are read, not run: a module imported by a computed name
    (``importlib.import_module(s)``) is not seen.

    Parameters
    ----------
    path : str or Path
        The law file.

    Returns
    -------
    dict of str to Path
        Module name (dotted) to its resolved file, sorted by name; empty when the law imports no
        local module.
    """
    path = Path(path).resolve()
    root, found, seen = path.parent, {}, set()
    todo = [(path, "")]  # (file, its package: the base of its relative imports)
    while todo:
        f, pkg = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        try:
            tree = ast.parse(f.read_bytes(), str(f))
        except (SyntaxError, ValueError):
            continue  # running the law file reports it, with the line
        for dotted in _imported_names(tree, pkg):
            for name, file in _resolve_local(root, dotted):
                if name not in found:
                    found[name] = file
                    todo.append((file, name if file.name == "__init__.py" else name.rpartition(".")[0]))
    return dict(sorted(found.items()))


def _imported_names(tree, pkg: str):
    """Every dotted module name an import statement of `tree` may load (a `from m import x` may
    load the submodule m.x); relative imports resolved against the package `pkg`."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = pkg.split(".") if pkg else []
                if node.level > len(parts):
                    continue  # beyond the top-level package (an ImportError when run)
                mod = ".".join(parts[:len(parts) - node.level + 1] + ([node.module] if node.module else []))
            else:
                mod = node.module
            yield mod
            yield from (f"{mod}.{a.name}" for a in node.names if a.name != "*")


def _resolve_local(root: Path, dotted: str):
    """(name, file) of each prefix of `dotted` that imports from a file under `root`, in Python's
    order of precedence: a regular package, a module, a namespace package (a folder)."""
    parts = dotted.split(".")
    if parts[0] in NOT_LOCAL:
        return
    d = root
    for i, part in enumerate(parts):
        name = ".".join(parts[:i + 1])
        if (d / part / "__init__.py").is_file():
            yield name, d / part / "__init__.py"
            d = d / part
        elif (d / f"{part}.py").is_file():
            yield name, d / f"{part}.py"
            return
        elif (d / part).is_dir():
            d = d / part
        else:
            return


def sources_hash(path) -> str:
    """SHA-256 (hex) of a law's sources: the law file and its `local_modules`.

    The file's bytes alone when it imports no local module (its hash as before such modules were
    covered); else followed by each module's path relative to the law's folder and the SHA-256 of
    its bytes, in module-name order. Editing, adding or removing a local module changes it.

    Parameters
    ----------
    path : str or Path
        The law file.

    Returns
    -------
    str
        64 hex digits.
    """
    path = Path(path).resolve()
    h = hashlib.sha256(path.read_bytes())
    for f in local_modules(path).values():
        h.update(b"\0" + f.relative_to(path.parent).as_posix().encode() + b"\0" + hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()
