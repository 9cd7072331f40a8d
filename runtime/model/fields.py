"""`Fields`: the checks of a system file's fields, every problem collected with the field named
(``arms[1].grasp.stiffness``), what was expected and what was found, then raised at once as one
`SpecError`. Shared by the model families' system-file readers."""
from __future__ import annotations

import math


class Fields:
    def __init__(self, source):
        self.source = source
        self.problems: list[str] = []

    def add(self, where, expected, found):
        self.problems.append(f"field '{where}': expected {expected}, found {found!r}")

    def table(self, d, where, known, required):
        if not isinstance(d, dict):
            self.add(where or "<top level>", "a table", d)
            return {}
        for k in d:
            if k not in known:
                self.problems.append(
                    f"field '{where + '.' if where else ''}{k}': unknown field (known: {', '.join(known)})")
        for k in required:
            if k not in d:
                self.problems.append(f"field '{where + '.' if where else ''}{k}': missing (required)")
        return d

    def number(self, d, key, where, *, positive=False, nonneg=False, default=None, required=True):
        full = f"{where}.{key}" if where else key
        if key not in d:
            if required and default is None:
                return None  # reported as missing by table()
            return default
        v = d[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.add(full, "a finite number", v)
            return None
        if positive and v <= 0:
            self.add(full, "a number > 0", v)
            return None
        if nonneg and v < 0:
            self.add(full, "a number >= 0", v)
            return None
        return float(v)

    def vector(self, d, key, where, n, *, positive=False, nonneg=False, default=None):
        full = f"{where}.{key}" if where else key
        if key not in d:
            return default
        v = d[key]
        if not isinstance(v, list) or len(v) != n or any(
                isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) for x in v):
            self.add(full, f"a list of {n} finite numbers", v)
            return None
        if positive and any(x <= 0 for x in v):
            self.add(full, f"{n} numbers > 0", v)
            return None
        if nonneg and any(x < 0 for x in v):
            self.add(full, f"{n} numbers >= 0", v)
            return None
        return tuple(float(x) for x in v)
