"""ctypes bindings of CasADi-generated kernels, checked against the manifest when bound."""
from __future__ import annotations

import ctypes
import functools
import threading

import numpy as np

from ..core.errors import KernelError, StateError

_vp = ctypes.c_void_p
_KFUN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(_vp), ctypes.POINTER(_vp), _vp, _vp, ctypes.c_int)


class Kernel:
    """One generated function: `outputs = kernel(*inputs)`.

    Inputs are array-likes of the sizes the manifest states (flattened; matrices row-major);
    outputs are new float64 arrays. Work buffers are per thread, so a Kernel can be shared.
    """

    def __init__(self, lib: ctypes.CDLL, entry: dict):
        self.name = entry["name"]
        self.doc = entry["doc"]
        self.inputs = [(a["name"], a["size"]) for a in entry["inputs"]]
        self.outputs = [(a["name"], a["size"]) for a in entry["outputs"]]
        self.n_instructions = entry["n_instructions"]
        try:
            self._f = ctypes.cast(getattr(lib, self.name), _KFUN)
            n_in = getattr(lib, self.name + "_n_in")
            n_out = getattr(lib, self.name + "_n_out")
        except AttributeError:
            raise KernelError(f"kernel {self.name} is missing from its library: the generated C does not match "
                              f"its manifest. Run `make generate`.") from None
        n_in.restype = n_out.restype = ctypes.c_longlong
        if n_in() != len(self.inputs) or n_out() != len(self.outputs):
            raise KernelError(f"kernel {self.name} has {n_in()} inputs/{n_out()} outputs, manifest says "
                              f"{len(self.inputs)}/{len(self.outputs)}. Run `make generate`.")
        w = entry["work"]
        self._sz = (w["arg"], w["res"], w["iw"], w["w"])
        self._tls = threading.local()

    def _work(self):
        t = self._tls
        if not hasattr(t, "arg"):
            t.arg = (_vp * max(self._sz[0], 1))()
            t.res = (_vp * max(self._sz[1], 1))()
            t.iw = np.zeros(max(self._sz[2], 1), dtype=np.int64)
            t.w = np.zeros(max(self._sz[3], 1))
            t.iw_p, t.w_p = t.iw.ctypes.data, t.w.ctypes.data
        return t

    def fixed(self) -> "Fixed":
        """This thread's preallocated call of the kernel (see `Fixed`): the fast path."""
        t = self._tls
        fx = getattr(t, "fixed", None)
        if fx is None:
            fx = t.fixed = Fixed(self)
        return fx

    def __call__(self, *args):
        if len(args) != len(self.inputs):
            raise TypeError(f"{self.name} takes {len(self.inputs)} inputs "
                            f"({', '.join(n for n, _ in self.inputs)}), got {len(args)}")
        t = self._work()
        keep = []
        for i, ((nm, size), a) in enumerate(zip(self.inputs, args)):
            arr = np.ascontiguousarray(a, dtype=np.float64).reshape(-1)
            if arr.size != size:
                raise StateError(f"{self.name}: argument '{nm}' must have {size} values, got {arr.size} "
                                 f"(shape {np.shape(a)})")
            keep.append(arr)
            t.arg[i] = arr.ctypes.data
        outs = [np.empty(size) for _, size in self.outputs]
        for i, o in enumerate(outs):
            t.res[i] = o.ctypes.data
        status = self._f(t.arg, t.res, t.iw_p, t.w_p, 0)
        if status != 0:
            raise KernelError(f"kernel {self.name} returned status {status}")
        return outs


class Fixed:
    """A kernel bound once to preallocated float64 buffers: write the inputs into `ins[i]`
    (flat, the manifest's sizes), `call()`, read `outs[i]` (overwritten by the next call).
    One ctypes call with constant pointers, no conversion or allocation: about 1 us plus the
    kernel's own arithmetic. Not shared between threads (Kernel.fixed() gives one per thread)."""

    __slots__ = ("ins", "outs", "call", "_keep")

    def __init__(self, k: Kernel):
        self.ins = [np.zeros(size) for _, size in k.inputs]
        self.outs = [np.zeros(size) for _, size in k.outputs]
        arg = (_vp * max(k._sz[0], len(self.ins), 1))(*[a.ctypes.data for a in self.ins])
        res = (_vp * max(k._sz[1], len(self.outs), 1))(*[a.ctypes.data for a in self.outs])
        iw = np.zeros(max(k._sz[2], 1), dtype=np.int64)
        w = np.zeros(max(k._sz[3], 1))
        f = ctypes.cast(k._f, ctypes.CFUNCTYPE(ctypes.c_int, _vp, _vp, _vp, _vp, ctypes.c_int))
        self._keep = (arg, res, iw, w, f)
        self.call = functools.partial(f, ctypes.addressof(arg), ctypes.addressof(res), iw.ctypes.data,
                                      w.ctypes.data, 0)


def bind(lib: ctypes.CDLL, entries: list[dict]) -> dict[str, Kernel]:
    return {e["name"]: Kernel(lib, e) for e in entries}
