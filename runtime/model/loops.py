"""The compiled loops' entry points, bound once from their description in the manifest (name, C
type and size of every argument: derive/emit.py `loop_args`) and called by argument name, so a
call with a missing, misnamed, wrongly typed or too small argument is refused before C sees it.
"""
from __future__ import annotations

import ctypes

import numpy as np

from ..core.errors import KernelError, StateError

NULLABLE = ("rec_t", "rec", "metrics", "sens")  # the loops write nothing there when given NULL
_CTYPES = {"f64": ctypes.c_double, "i64": ctypes.c_longlong, "f64*": ctypes.c_void_p, "i64*": ctypes.c_void_p,
           "law": ctypes.c_void_p, "sens": ctypes.c_void_p}
_DTYPES = {"f64*": np.float64, "i64*": np.int64}
SINGULAR_SIN = 1e-3  # the loops' default singularity tolerance (status 2): |sin| of a recovered elbow
# What a loop's nonzero status means (the run stops; the stepper adds its own 5).
STATUS = {1: "the state became NaN or Inf (the integration diverged)",
          2: "a rigid arm reached the singularity of its recovered joints (|sine of the elbow| below "
             "sing_tol, or the step diverged with the sub-chain nearly stretched or folded)",
          3: "a rigid grasp point left the reach of its arm"}


class Loop:
    """One compiled loop (``<system>_<mode>_law_run`` or ``_law_batch``) with its arguments'
    types set once (ctypes argtypes) from the manifest.

    Parameters
    ----------
    lib : ctypes.CDLL
        The mode's library.
    desc : dict
        The manifest's ``{"symbol": name, "args": [[name, type, size], ...]}``.
    """

    def __init__(self, lib, desc: dict):
        self.symbol = desc["symbol"]
        self.args = [tuple(a) for a in desc["args"]]
        try:
            self._f = getattr(lib, self.symbol)
        except AttributeError:
            raise KernelError(f"loop {self.symbol} is missing from its library: the generated C does not match "
                              f"its manifest. Run `make generate`.") from None
        bad = [t for _, t, _ in self.args if t not in _CTYPES]
        if bad:
            raise KernelError(f"loop {self.symbol}: unknown argument types {bad} in the manifest (this coopdyn "
                              f"knows {', '.join(_CTYPES)}): regenerate the kernels")
        self._f.argtypes = [_CTYPES[t] for _, t, _ in self.args]
        self._f.restype = ctypes.c_int
        self.names = [n for n, _, _ in self.args]

    def __call__(self, sizes: dict, members: int = 1, **kw) -> int:
        """Call the loop with every argument by name.

        Parameters
        ----------
        sizes : dict
            Values of the size names the manifest uses (``law.nlp``, ``rows``, ``nrec``).
        members : int
            Members of a batch: every array holds this many times its per-member size.
        **kw
            One value per argument: numpy arrays (C-contiguous, float64 or int64 as declared;
            None for the record and metrics outputs, which the loops then skip), numbers, or
            the law (a `coopdyn.law.CLaw`), the sensitivities (a `coopdyn.sensitivity` cd_sens_t
            structure, or None).

        Returns
        -------
        int
            The loop's return value (status of a run, failed members of a batch).

        Raises
        ------
        StateError
            An argument is missing or unknown, or an array has the wrong type or too few values.
        """
        missing = [n for n in self.names if n not in kw]
        extra = [n for n in kw if n not in self.names]
        if missing or extra:
            raise StateError(f"{self.symbol}: missing arguments {missing}, unknown {extra} (takes {', '.join(self.names)})")
        vals = []
        for name, typ, size in self.args:
            v = kw[name]
            if typ == "law" or (typ == "sens" and v is not None):
                vals.append(ctypes.addressof(v))
            elif typ == "sens":
                vals.append(None)
            elif typ in ("f64", "i64"):
                vals.append(v)
            elif v is None:
                if name not in NULLABLE:
                    raise StateError(f"{self.symbol}: argument '{name}' is required (got None)")
                vals.append(None)
            else:
                if not isinstance(v, np.ndarray) or v.dtype != _DTYPES[typ] or not v.flags.c_contiguous:
                    raise StateError(f"{self.symbol}: argument '{name}' must be a C-contiguous {np.dtype(_DTYPES[typ])} "
                                     f"array, got {type(v).__name__} {getattr(v, 'dtype', '')}")
                need = members * _size(size, sizes)
                if v.size < need:
                    raise StateError(f"{self.symbol}: argument '{name}' needs {need} values, got {v.size}")
                vals.append(v.ctypes.data)
        return self._f(*vals)


def _size(size, sizes: dict) -> int:
    if isinstance(size, int):
        return size
    out = 1
    for part in str(size).split("*"):
        out *= int(part) if part.isdigit() else int(sizes[part])
    return out
