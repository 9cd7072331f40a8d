"""Control laws at run time: `load_law` finds a law's generated kernels (a built-in law of the
system's manifest, or a user's law file generated, compiled and cached by the content hash of the
file and of the local modules it imports, `sources_hash`) and binds them for the compiled loops
(docs/laws.md).

A law is generated per system structure. Running an already generated law needs no SymPy or
CasADi; generating one needs ``pip install coopdyn[derive]``.
"""
from __future__ import annotations

import ctypes
import hashlib
import json
import math
import numbers
import threading
from pathlib import Path

import numpy as np

from ..model import build
from ..core.errors import KernelError, LawError, StateError
from ..model.kernels import Kernel
from .law_sources import local_modules, sources_hash  # noqa: F401  (local_modules: coopdyn.law keeps the name)

BUILTIN = ("mic", "aoc", "oic")
_lock = threading.Lock()


class CLaw(ctypes.Structure):
    """cd_law_t of templates/run_common.c: what the compiled loops call."""
    _fields_ = [("f", ctypes.c_void_p), ("f_v", ctypes.c_void_p), ("nx", ctypes.c_longlong),
                ("nsig", ctypes.c_longlong), ("nlp", ctypes.c_longlong), ("sz_arg", ctypes.c_longlong),
                ("sz_res", ctypes.c_longlong), ("sz_iw", ctypes.c_longlong), ("sz_w", ctypes.c_longlong),
                ("anti_windup", ctypes.POINTER(ctypes.c_longlong))]


class Law:
    """A control law generated for one system structure, bound for the compiled loops.

    Attributes
    ----------
    name : str
        The law's name (its file's stem; "mic", "aoc", "oic" for the built-ins).
    params : tuple of str
        Its run-time parameters, in kernel order; `defaults` holds their default values.
    states : list of (str, int, bool)
        Controller states: name, size, anti-windup (held while a joint saturates).
    signals : list of (str, int, str, str)
        Extra recorded signals: name, size, unit, description.
    builtin : bool
        One of the laws generated with the system (its manifest's ``laws``).
    """

    def __init__(self, entry: dict, folder: Path, system_hash: str, path: Path | None = None):
        self.entry, self.folder = entry, Path(folder)
        self.name, self.id, self.builtin = entry["name"], entry["id"], bool(entry["builtin"])
        self.params = tuple(entry["params"])
        self.defaults = dict(entry["defaults"])
        self.states = [tuple(s) for s in entry["states"]]
        self.signals = [tuple(s) for s in entry["signals"]]
        self.nx = sum(s[1] for s in self.states)
        self.nsig = sum(s[1] for s in self.signals)
        self.uses_f_meas = bool(entry.get("uses_f_meas", True))
        self.structure_hash = system_hash
        self.path = path
        self._aw = np.array([int(aw) for _, sz, aw in self.states for _ in range(sz)] or [0], dtype=np.int64)
        self._c = {}
        self._kernel = None

    def __repr__(self):
        return f"<coopdyn.Law {self.name!r}: params {', '.join(self.params)}>"

    def record_layout(self, system) -> list[tuple[str, int]]:
        """(name, size) of a controlled run's record row with this law: the system's layout,
        then the law's signals."""
        return [(nm, sz) for nm, sz in system.manifest["record_layout"]] + [(nm, sz) for nm, sz, *_ in self.signals]

    @property
    def kernel(self) -> Kernel:
        """The law's scalar kernel as a callable `Kernel` (inputs derive/laws/law.py LAW_INPUTS)."""
        if self._kernel is None:
            lib = build.load_library(self.folder / self.entry["file"])
            self._kernel = Kernel(lib, self.entry["kernel"])
        return self._kernel

    def c_law(self, batch: bool = False, lanes: int | None = None) -> CLaw:
        """The cd_law_t the loops take: scalar kernel, or (batch) the lane kernel of the law's
        SIMD library, whose lane count must equal `lanes` (the mode library's)."""
        key = "batch" if batch else "scalar"
        with _lock:
            if key not in self._c:
                k = self.kernel
                c = CLaw()
                c.f = ctypes.cast(k._f, ctypes.c_void_p).value
                c.nx, c.nsig, c.nlp = self.nx, self.nsig, len(self.params)
                c.sz_arg, c.sz_res, c.sz_iw, c.sz_w = k._sz
                c.anti_windup = self._aw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong))
                keep = [k]
                if batch:
                    lib = build.load_library(self.folder / self.entry["batch_file"], build.SIMD_FLAGS)
                    f_v = getattr(lib, self.entry["lane_kernel"])
                    got = int(getattr(lib, self.entry["lanes"])())
                    if lanes is not None and got != lanes:
                        raise KernelError(f"law {self.name}: its SIMD library has {got} lanes, the plant's {lanes}: "
                                          f"both must be compiled with the same COOPDYN_SIMD_FLAGS")
                    c.f_v = ctypes.cast(f_v, ctypes.c_void_p).value
                    keep.append(lib)
                self._c[key] = (c, keep)
            return self._c[key][0]

    def param_vector(self, values: dict | None, where: str = "params") -> np.ndarray:
        """The law's parameter vector (kernel order): defaults, overridden by `values` by name.

        Raises
        ------
        StateError
            A name the law does not declare, or a value that is not a finite number.
        """
        vals = dict(self.defaults)
        for k, v in dict(values or {}).items():
            if k not in vals:
                raise StateError(f"{where}.{k}: law '{self.name}' has no parameter '{k}' "
                                 f"(its parameters: {', '.join(self.params) or 'none'})")
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                raise StateError(f"{where}.{k}: expected a finite number, got {v!r}")
            vals[k] = float(v)
        return np.array([vals[k] for k in self.params], dtype=float)


def load_law(law, system) -> Law:
    """The control law `law` generated for `system`: compile it (first use) and bind it.

    Parameters
    ----------
    law : str, path or Law
        A built-in name ("mic", "aoc", "oic"), a law file (``my_law.py``, see docs/laws.md), or a
        Law already loaded for this system structure.
    system : System
        The system the law runs on (laws are generated per system structure).

    Returns
    -------
    Law
        Its parameters, states and signals, and the bound kernels.

    Raises
    ------
    LawError
        The file is not a valid law (the message names the file, and the line where it can).
    KernelError
        The law needs generating but ``coopdyn_derive`` (``pip install coopdyn[derive]``) is not
        installed, or its C fails to compile.
    StateError
        The system has no built-in laws (an arm cannot hold its grasp rigidly).

    Examples
    --------
    >>> import coopdyn
    >>> law = coopdyn.load_law("mic", coopdyn.load_system())
    >>> law.params[:3], law.states[0][:2]
    (('m_des', 'Kp', 'Kd'), ('t_int', 3))
    """
    if isinstance(law, Law):
        if law.structure_hash != system.spec.structure_hash():
            raise StateError(f"controller: law '{law.name}' was generated for another system structure; "
                             f"load it for '{system.name}' with coopdyn.load_law(path, system)")
        return law
    if hasattr(system, "require_control"):
        system.require_control("a control law (coopdyn.run, rollout, sweeps, sensitivity, tune, linearize)")
    if not system.manifest["controllers"]:
        raise StateError(f"controller: system '{system.name}' has arms that cannot hold their grasps rigidly "
                         f"(fewer joints than grasp equations), so it has no compiled control loop; "
                         f"simulate it with coopdyn.simulate (joint PD or a torques callback)")
    cache = system._shared.setdefault("laws", {})
    if isinstance(law, str) and law in system.manifest["laws"]:
        if law not in cache:
            cache[law] = Law(system.manifest["laws"][law], system._shared["folder"], system.spec.structure_hash())
        return cache[law]
    p = Path(law)
    if not p.is_file():
        if p.suffix != ".py" and str(law).isidentifier():
            raise LawError(f"controller: no built-in law '{law}' (built-in: {', '.join(system.manifest['laws'])}) "
                           f"and no law file '{law}'")
        raise LawError(f"{p}: law file not found")
    p = p.resolve()
    key = hashlib.sha256((sources_hash(p) + system.inputs_hash).encode()).hexdigest()[:16]
    if key in cache:
        return cache[key]
    folder = build.cache_dir() / "laws" / f"{system.name}_{_stem(p)}_{key}"
    entry_file = folder / "law.json"
    if not entry_file.is_file():
        _generate(p, system, folder)
    entry = json.loads(entry_file.read_text())
    cache[key] = Law(entry, folder, system.spec.structure_hash(), path=p)
    return cache[key]


def _stem(p: Path) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in p.stem)[:40]


def _generate(path: Path, system, folder: Path):
    try:
        from coopdyn_derive import emit
        from coopdyn_derive.laws import emit_law
        from coopdyn_derive.laws import law as L
    except ImportError as e:
        raise KernelError(f"{path}: generating a control law needs the generator: pip install 'coopdyn[derive]' "
                          f"({e})") from None
    lf = L.load_law_file(path)
    structure = system.spec.structure()["arms"]

    def write(tmp):
        entry = emit_law.generate_law(lf, system.spec.name, structure, system.spec.links, tmp, system.inputs_hash,
                                      builtin=False, batch_preamble=emit.BATCH_PREAMBLE)
        (tmp / "law.json").write_text(json.dumps(entry, indent=1, sort_keys=True) + "\n")
    build.write_folder(folder, "law.json", write)
