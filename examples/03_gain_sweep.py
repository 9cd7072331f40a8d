# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # A gain sweep, its stability map and Pareto front
#
# `coopdyn.rollout` runs one scenario for many parameter sets at once: the members step together
# in the SIMD lanes of compiled batch kernels, and each one equals its single run bit for bit.
# Here: MIC on flexible grasps into the wall (`mic_flexible_contact`, 40 s each) over a grid of
# stiffness Kp and damping Kd.

# %%
import matplotlib.pyplot as plt
import numpy as np

import coopdyn
from coopdyn import plots
from coopdyn.sweep import read_sweep, run_sweep

kp, kd = np.meshgrid(np.geomspace(30.0, 3000.0, 6), np.geomspace(6.0, 600.0, 6))
batch = coopdyn.rollout("mic_flexible_contact", params={"Kp": kp.ravel(), "Kd": kd.ravel()}, threads=2)
df = batch.metrics
df[["Kp", "Kd", "ee_err_max", "contact_force_peak", "internal_err_max", "stable", "success"]].head()

# %% [markdown]
# The stability map classes every member: settled (completed and at rest at the end), not
# settled (still moving: an oscillation, a chattering saturation), failed (diverged, a
# singularity) or refused (its gains were refused before it ran).

# %%
print(dict(zip(*np.unique(plots.stability_class(df), return_counts=True))))
fig = plots.stability_maps({"MIC, flexible grasps, contact": df}, "Kp", "Kd")

# %% [markdown]
# Three objectives that pull against each other: end-effector tracking error, the contact force's
# peak and the internal-force error. The Pareto front is the set of members no other member beats
# in all three.

# %%
front = plots.pareto_front(df, ("ee_err_max", "contact_force_peak", "internal_err_max"))
print(f"{front.sum()} of {len(df)} members on the front")
fig = plots.sweep_pareto(df)
df.loc[front, ["Kp", "Kd", "ee_err_max", "contact_force_peak", "internal_err_max"]].sort_values("Kp")

# %% [markdown]
# The same study as a sweep file, run with `coopdyn sweep` from the shell or `run_sweep` here. It
# appends every finished member to `members.csv` (an interrupted sweep resumes where it stopped)
# and writes `members.parquet` when complete.

# %%
from pathlib import Path

Path("kp_kd.toml").write_text('''
name = "kp_kd"
scenario = "mic_flexible_contact"
[grid]
Kp = { low = 30.0, high = 3000.0, n = 6, log = true }
Kd = { low = 6.0, high = 600.0, n = 6, log = true }
''')
out = run_sweep("kp_kd.toml", "out/kp_kd", progress=False, threads=2)
table = read_sweep(out)
print(len(table), "members;", sorted(p.name for p in out.iterdir()))
fig = plots.sweep_heatmap(table, "Kp", "Kd", "ee_err_max")
