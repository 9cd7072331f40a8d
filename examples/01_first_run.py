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
# # First run: the paper's scenario and its plots
#
# The bundled system is the seed paper's: three planar 2-link arms carry one object (with the
# corrections of the [errata](../errata.md)). The scenario `mic_flexible_contact` drives the
# object with Multiple Impedance Control along an S-shaped path into a wall, with flexible
# (spring-damper) grasps: 40 s of simulated time at 1 ms steps.

# %%
import matplotlib.pyplot as plt
import numpy as np

import coopdyn
from coopdyn import plots
from coopdyn.metrics import describe, run_metrics

system = coopdyn.load_system()          # the bundled "three_arm" system
system.coordinate_names

# %% [markdown]
# `run_scenario` runs the whole closed loop (controller, torque saturation, wall contact, plant)
# in compiled C. The result holds every signal time first; `record_every=10` keeps every 10th
# step (the metrics are still accumulated at every control period).

# %%
r = coopdyn.run_scenario("mic_flexible_contact", system=system, record_every=10)
print(r.success, r.message, len(r), "samples")
print("pose", r.pose.shape, " f_grasp", r.f_grasp.shape, " internal", r.internal.shape)

# %% [markdown]
# The metrics, with their units:

# %%
m = run_metrics(r)
for k in ("pos_err_max", "phi_err_steady", "contact_force_peak", "internal_err_max_post_impact", "torque_peak"):
    print(f"{k:30s} {m[k]:10.4g}  {describe(k)}")

# %% [markdown]
# The figures are laid out like the paper's (2 x 2 panels each): paths, tracking errors,
# forces and internal forces. They show inline; nothing in `coopdyn.plots` changes the
# matplotlib backend.

# %%
fig = plots.figure_paths(r)

# %%
fig = plots.figure_forces(r)

# %%
fig = plots.figure_internal(r)

# %% [markdown]
# Every signal is also one `to_dataframe()` away, with a time index and one column per
# component:

# %%
df = r.to_dataframe()
df[["pose.x", "pose.y", "f_grasp[arm2].y", "internal[1-2]", "f_contact.x"]].iloc[::400]

# %% [markdown]
# Contact starts when the object's contact point reaches the wall; the force then settles at the
# value the impedance asks for:

# %%
t_contact = m["contact_start"]
ax = df["f_contact.x"].plot(figsize=(7, 3), ylabel="wall force x [N]")
ax.axvline(t_contact, color="k", lw=0.8, ls="--")
plt.show()
