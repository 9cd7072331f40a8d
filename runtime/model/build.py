"""Find generated kernels, compile them with the system C compiler into a content-keyed cache,
and load them.

The cache file name carries a hash of the C source, the compiler and the flags
(`lib<stem>_<hash>.so`), so an old library is never served for new code: changed code gets a new
file name. Set COOPDYN_CACHE_DIR to move the cache, CC to choose the compiler.

Every cache entry (object file or library) has a record beside it, ``<entry>.sha256``, holding
its size and SHA-256. The record is written (atomically) just before the entry is renamed into
place, so whoever sees an entry also sees its record. An entry is used only when it matches its
record; a truncated or overwritten entry is rebuilt with one `CacheWarning` saying so, an entry
without a record (from an older coopdyn) is rebuilt silently. A rebuild replaces the entry
atomically, never deletes it first, so a process still using it keeps a whole file. Temporary files that interrupted compiles left behind (``*.tmp.o``, ``*.tmp.so``) are removed
once they are older than any compile can run.
"""
from __future__ import annotations

import ctypes
import hashlib
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from importlib import resources
from pathlib import Path

from . import stamp
from .._version import __version__
from ..core.errors import KernelError

# -ffp-contract=off: no fused multiply-adds, so a SIMD lane rounds exactly as the scalar code does.
CFLAGS = ("-O2", "-fPIC", "-std=c99", "-D_DEFAULT_SOURCE", "-fno-fast-math", "-ffp-contract=off")
# The batch (SIMD) files use the host's vector instructions; errno is not needed for sqrt there.
# COOPDYN_SIMD_FLAGS replaces "-march=native" (e.g. "-mavx2" for a cache shared by several CPUs).
SIMD_FLAGS = CFLAGS + ("-fno-math-errno",) + tuple(os.environ.get("COOPDYN_SIMD_FLAGS", "-march=native").split())
TMP_MAX_AGE = 1800  # s: older temporary files are leftovers (a compile or link times out after 600 s)
_lock = threading.Lock()
_swept: set[str] = set()


class CacheWarning(UserWarning):
    """A compile-cache entry did not match its record and was rebuilt."""
_loaded: dict[str, ctypes.CDLL] = {}
_cc_ident: dict[str, str] = {}


def cache_dir() -> Path:
    d = os.environ.get("COOPDYN_CACHE_DIR")
    if d:
        return Path(d)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "coopdyn"



def write_folder(folder: Path, marker: str, write) -> None:
    """Create the cache folder `folder` atomically: `write(tmp)` fills a temporary sibling, which
    then replaces `folder` in one rename (a concurrent process sees no folder or the whole one).
    If another process made it first (its `marker` file exists), theirs is kept: it is the same.

    Parameters
    ----------
    folder : Path
        The folder to create.
    marker : str
        The file that is written last in it and tells a complete folder.
    write : callable
        ``write(tmp: Path)`` writes every file, `marker` included.
    """
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=folder.name + ".", suffix=".tmp", dir=folder.parent))
    try:
        write(tmp)
        try:
            os.replace(tmp, folder)
        except OSError:
            if not (folder / marker).is_file():
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

def generated_roots(extra=None) -> list[Path]:
    """Folders searched for generated/<system>/manifest.json, in order."""
    roots = []
    if extra:
        roots.append(Path(extra))
    env = os.environ.get("COOPDYN_GENERATED")
    if env:
        roots += [Path(p) for p in env.split(os.pathsep) if p]
    roots.append(Path(str(resources.files("coopdyn.generated"))))
    roots.append(cache_dir() / "generated")
    return roots


def find_manifest(structure_hash: str, name: str, extra=None, n_pairs=None) -> tuple[Path, dict]:
    """The generated folder for a structure: one generated for a system of this name first,
    else any with the same structure; n_pairs: the contact-pair variant (None: the single legacy
    wall). Raises KernelError saying how to generate it."""
    candidates, other = [], []
    for root in generated_roots(extra):
        if not root.is_dir():
            continue
        for m in sorted(root.glob("*/manifest.json")):
            try:
                man = json.loads(m.read_text())
            except (OSError, json.JSONDecodeError):
                continue
            if man.get("structure_hash") == structure_hash and man.get("n_pairs") == n_pairs:
                if man.get("coopdyn_version") != __version__:
                    other.append((m.parent, man))
                    continue
                own = name if n_pairs is None else f"{name}_contacts{n_pairs}"
                candidates.append((man.get("system") != own, m.parent, man))
    if not candidates and other:
        folder, man = other[0]
        raise KernelError(
            f"the generated kernels for system '{name}' in {folder} were generated by coopdyn "
            f"{man.get('coopdyn_version') or '0.1'}, and this is coopdyn {__version__}: generated code belongs to the "
            f"release that wrote it. Regenerate them with `coopdyn generate {man.get('system_file', 'SYSTEM.toml')} "
            f"--out {folder.parent}` (needs `pip install coopdyn[derive]`), "
            "or in a checkout run `make generate`.")
    if not candidates:
        raise KernelError(
            f"no generated kernels for system '{name}' (structure {structure_hash}); searched "
            + ", ".join(str(r) for r in generated_roots(extra))
            + ". Generate them with `coopdyn generate SYSTEM.toml` (needs `pip install coopdyn[derive]`), "
              "or in a checkout add the file to runtime/systems/ and run `make generate`.")
    candidates.sort(key=lambda c: c[0])
    _, folder, man = candidates[0]
    _check_fresh(folder, man)
    return folder, man


def _check_fresh(folder: Path, man: dict):
    """In a checkout (derive/ beside pyproject.toml), refuse kernels older than derive/."""
    if os.environ.get("COOPDYN_SKIP_STALE_CHECK"):
        return
    try:
        import importlib.util
        sp = importlib.util.find_spec("coopdyn_derive")
    except (ImportError, ValueError):
        sp = None
    if sp is None or not sp.origin:
        return
    derive_dir = Path(sp.origin).parent
    if not (derive_dir.parent / "pyproject.toml").is_file():
        return
    versions = stamp.tool_versions()
    if None in versions.values():
        return
    now = stamp.inputs_hash(man["system"], man["structure"], list(man["modes"]), derive_dir, versions)
    if now != man["inputs_hash"]:
        checkout_gen = (derive_dir.parent / "generated").resolve()
        if checkout_gen in Path(folder).resolve().parents:
            fix = "Run `make generate` (and commit generated/)"
        else:
            fix = (f"Regenerate them: `coopdyn generate {man.get('system_file', 'SYSTEM.toml')} "
                   f"--out {Path(folder).parent}`")
        raise KernelError(
            f"generated kernels in {folder} are stale: their inputs hash is {man['inputs_hash']}, but "
            f"derive/, the runtime's spec layout and the tool versions now give {now}. {fix}, "
            f"or set COOPDYN_SKIP_STALE_CHECK=1 to use them anyway.")


def _compiler() -> str:
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        raise KernelError(f"no C compiler: '{cc}' is not on PATH. coopdyn compiles its generated kernels "
                          f"on first use; install one (e.g. `apt-get install gcc`) or set CC.")
    return cc


def _cc_id(cc: str) -> str:
    if cc not in _cc_ident:
        try:
            out = subprocess.run([cc, "--version"], capture_output=True, text=True, timeout=30).stdout
        except (OSError, subprocess.SubprocessError) as e:
            raise KernelError(f"the C compiler '{cc}' does not run: {e}") from None
        _cc_ident[cc] = out.splitlines()[0] if out else cc
    return _cc_ident[cc]


def _native_id(cc: str) -> str:
    """What -march=native means on this machine (the compiler's predefined ISA macros), so a
    cache shared by machines with different CPUs never serves one's vector code to the other."""
    key = "native:" + cc
    if key not in _cc_ident:
        try:
            out = subprocess.run([cc, "-march=native", "-dM", "-E", "-x", "c", os.devnull],
                                 capture_output=True, text=True, timeout=30).stdout
        except (OSError, subprocess.SubprocessError):
            out = ""
        _cc_ident[key] = hashlib.sha256(out.encode()).hexdigest()
    return _cc_ident[key]


def _key(data: bytes, flags=CFLAGS) -> str:
    cc = _compiler()
    native = _native_id(cc) if any(f.startswith(("-march=native", "-mcpu=native")) for f in flags) else ""
    return hashlib.sha256(data + _cc_id(cc).encode() + " ".join(flags).encode() + native.encode()
                          + sys.platform.encode() + platform.machine().encode()).hexdigest()[:16]


def _sources(source) -> list[Path]:
    return [Path(s) for s in source] if isinstance(source, (list, tuple)) else [Path(source)]


def library_path(source, flags=CFLAGS) -> Path:
    """Cache path of the library built from one C file or a list of them (content-keyed)."""
    srcs = _sources(source)
    key = _key(b"".join(hashlib.sha256(s.read_bytes()).digest() for s in srcs), flags)
    return cache_dir() / f"lib{srcs[0].stem}_{key}.so"


def _run(cmd, what):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        raise KernelError(f"{what} took over 600 s: {' '.join(cmd)}") from None
    if r.returncode != 0:
        raise KernelError(f"{what} failed (exit {r.returncode}):\n  {' '.join(cmd)}\n{r.stderr[-4000:]}")


def _digest(path: Path) -> tuple[int, str]:
    data = Path(path).read_bytes()
    return len(data), hashlib.sha256(data).hexdigest()


def _record_path(entry: Path) -> Path:
    return entry.with_name(entry.name + ".sha256")


def _verified(entry: Path) -> bool:
    """True if the cache entry exists and matches its size and hash record.

    A damaged entry (it does not match its record) gets one CacheWarning; an entry without a
    record (written by an older coopdyn, or by a compile interrupted between record and entry)
    is rebuilt silently. Nothing is deleted here: the rebuild atomically replaces the entry, so
    another process that is using it keeps a whole file."""
    if not entry.is_file():
        return False
    try:
        size_s, sha = _record_path(entry).read_text().split()
        want = (int(size_s), sha)
    except (OSError, ValueError):
        return False
    try:
        have = _digest(entry)
    except OSError:
        have = None
    if have == want:
        return True
    why = "cannot be read" if have is None else (
        f"is {have[0]} bytes, its record says {want[0]}" if have[0] != want[0] else "does not match its recorded hash")
    warnings.warn(f"coopdyn compile cache: {entry} {why} (damaged); rebuilding it", CacheWarning, stacklevel=3)
    return False


def _install(tmp: str, entry: Path):
    """Record tmp's size and hash beside entry, then rename tmp to entry (both atomic)."""
    size, sha = _digest(Path(tmp))
    fd, rtmp = tempfile.mkstemp(prefix=entry.name + ".", suffix=".tmp.rec", dir=entry.parent)
    with os.fdopen(fd, "w") as f:
        f.write(f"{size} {sha}\n")
    os.replace(rtmp, _record_path(entry))
    os.replace(tmp, entry)  # atomic: a concurrent process sees no file or the whole file


def sweep_leftovers(folder: Path | None = None, max_age: float = TMP_MAX_AGE) -> list[Path]:
    """Remove the temporary files (``*.tmp.o``, ``*.tmp.so``, ``*.tmp.rec``) that interrupted
    compiles left in the cache, if older than `max_age` seconds (younger ones may belong to a
    compile still running in another process). Returns the files removed."""
    folder = Path(folder or cache_dir())
    removed = []
    if not folder.is_dir():
        return removed
    now = time.time()
    for pat in ("*.tmp.o", "*.tmp.so", "*.tmp.rec"):
        for f in folder.glob(pat):
            try:
                if now - f.stat().st_mtime > max_age:
                    f.unlink()
                    removed.append(f)
            except OSError:
                pass
    return removed


def _sweep_once(folder: Path):
    if str(folder) not in _swept:
        _swept.add(str(folder))
        sweep_leftovers(folder)


def _object(source: Path, flags=CFLAGS) -> Path:
    """Compile one C file to an object file in the cache (shared by every library that uses it)."""
    obj = cache_dir() / f"{source.stem}_{_key(source.read_bytes(), flags)}.o"
    if _verified(obj):
        return obj
    obj.parent.mkdir(parents=True, exist_ok=True)
    _sweep_once(obj.parent)
    fd, tmp = tempfile.mkstemp(prefix=obj.stem + ".", suffix=".tmp.o", dir=obj.parent)
    os.close(fd)
    try:
        _run([_compiler(), *flags, "-c", "-o", tmp,
              str(source)], f"compiling {source}")
        _install(tmp, obj)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return obj


def compile_source(source, flags=CFLAGS) -> Path:
    """Compile one generated C file, or several into one library, into the cache (if not there
    yet, or if the cached library does not match its record); return the library path.
    flags: CFLAGS, or SIMD_FLAGS for the batch files."""
    lib = library_path(source, flags)
    if _verified(lib):
        return lib
    objs = [_object(s, flags) for s in _sources(source)]
    fd, tmp = tempfile.mkstemp(prefix=lib.stem + ".", suffix=".tmp.so", dir=lib.parent)
    os.close(fd)
    try:
        _run([_compiler(), "-shared", "-o", tmp, *map(str, objs), "-lm"], f"linking {lib.name}")
        _install(tmp, lib)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return lib


def load_library(source, flags=CFLAGS) -> ctypes.CDLL:
    """Compile (if needed) and load one generated C file or several as one library (ctypes)."""
    with _lock:
        key = str(library_path(source, flags))
        if key in _loaded:
            return _loaded[key]
        lib_path = compile_source(source, flags)
        if key not in _loaded:
            try:
                _loaded[key] = ctypes.CDLL(key)
            except OSError:
                lib_path.unlink(missing_ok=True)  # a truncated or foreign file in the cache: rebuild once
                lib_path = compile_source(source, flags)
                try:
                    _loaded[key] = ctypes.CDLL(str(lib_path))
                except OSError as e:
                    raise KernelError(f"cannot load {lib_path} (compiled from {_sources(source)}): {e}") from None
        return _loaded[key]
