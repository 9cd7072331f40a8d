"""How a member of a batch or sweep ended, as a class: settled, not settled, failed or refused
(`stability_class`), with the colour each is drawn in (`STABILITY_CLASSES`)."""
from __future__ import annotations

import numpy as np

STABILITY_CLASSES = (("settled", "#4c9f70"), ("not settled", "#f2c14e"), ("failed", "#d1495b"),
                     ("refused", "#9e9e9e"))


def stability_class(df):
    """Per member (array of str): "settled" (completed, stable = 1), "not settled" (completed but
    still moving at the end: an oscillation, a chattering saturation), "failed" (diverged, hit a
    singularity or left the workspace) or "refused" (its parameters were refused before running)."""
    ok = df["success"].astype(bool).to_numpy()
    stable = df["stable"].to_numpy(dtype=float) if "stable" in df else np.full(len(df), np.nan)
    ran = df["message"].astype(str).str.startswith("stopped at").to_numpy() | ok
    return np.where(ok & (stable == 1), "settled", np.where(ok, "not settled", np.where(ran, "failed", "refused")))
