"""Checks of user input shared by the run-time modules: each raises StateError naming the field
(``where.key``), what was expected and what was found."""
from __future__ import annotations

import math
import numbers

import numpy as np

from .errors import StateError


def num(d, key, where, default=None, positive=False, nonneg=False) -> float:
    """d[key] as a finite float (default if absent; required if default is None)."""
    v = d.get(key, default)
    if v is None:
        raise StateError(f"{where}.{key}: missing (required)")
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real) or not math.isfinite(v):
        raise StateError(f"{where}.{key}: expected a finite number, got {v!r}")
    if positive and v <= 0:
        raise StateError(f"{where}.{key}: expected a number > 0, got {v!r}")
    if nonneg and v < 0:
        raise StateError(f"{where}.{key}: expected a number >= 0, got {v!r}")
    return float(v)


def unknown(d, known, where):
    """Refuse keys of d not in known, listing the known ones."""
    bad = [k for k in d if k not in known]
    if bad:
        raise StateError(f"{where}: unknown {'key' if len(bad) == 1 else 'keys'} {bad} (known: {', '.join(known)})")


def floats(v, where) -> np.ndarray:
    """v as a contiguous 1-D float array of finite numbers."""
    try:
        a = np.asarray(v, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise StateError(f"{where}: expected numbers, got {v!r}") from None
    if not np.all(np.isfinite(a)):
        raise StateError(f"{where}: expected finite numbers, got {v!r}")
    return np.ascontiguousarray(a)
