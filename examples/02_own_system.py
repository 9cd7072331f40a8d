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
# # Your own system file, from scratch
#
# A system file describes the arms, the object and the grasps in TOML. From it coopdyn derives
# the closed-chain model symbolically (SymPy, CasADi), generates C kernels, compiles them on
# first use and simulates. Structure (number of arms, virtual links) is compiled in; every number
# is a run-time parameter. This needs the generator: `pip install 'coopdyn[derive]'`
# (`make setup` installs it).
#
# Here: two identical 2-link arms, side by side, carry a 0.6 m plate.

# %%
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import coopdyn
from coopdyn.cli import main as coopdyn_cli

Path("plate.toml").write_text('''
name = "two_arm_plate"
description = "Two identical 2-link arms carrying a 0.6 m plate"
gravity = [0.0, 0.0]           # horizontal plane, m/s^2

[object]
mass = 1.5                     # kg
inertia = 0.05                 # kg m^2 about its centre of mass

[initial]
phi_deg = 0.0
position = [0.6, 1.1]          # the plate's centre [m]; the arms are assembled onto it
assembly_tolerance = 0.05

[[arms]]
name = "left"
base = [0.0, 0.0]
link_lengths = [0.8, 0.8]
link_masses = [5.0, 3.0]
link_inertias = [0.3, 0.15]
torque_limits = [60.0, 40.0]
initial_joints_deg = [119.3, -89.1]     # elbow right; assembly makes it exact
grasp = { point = [-0.3, 0.0], type = "rigid" }

[[arms]]
name = "right"
base = [1.2, 0.0]
link_lengths = [0.8, 0.8]
link_masses = [5.0, 3.0]
link_inertias = [0.3, 0.15]
torque_limits = [60.0, 40.0]
initial_joints_deg = [60.7, 89.1]
grasp = { point = [0.3, 0.0], type = "flexible", stiffness = 200.0, damping = 20.0 }
''')

# %% [markdown]
# An invalid file is reported at once, every problem naming its field:

# %%
try:
    coopdyn.load_spec("plate.toml")
    print("plate.toml is valid")
except coopdyn.SpecError as e:
    print(e)

# %% [markdown]
# Generate the kernels into a folder (`coopdyn generate plate.toml --out gen` from the shell
# does the same), then load the system with that folder:

# %%
assert coopdyn_cli(["generate", "plate.toml", "--out", "gen"]) == 0
system = coopdyn.load_system("plate.toml", generated="gen")
print(system.name, system.n_arms, "arms, grasps", system.mode(), "links", system.links)
print(system.coordinate_names)

# %% [markdown]
# The model API works on any state that satisfies the rigid grasps: `initial_state` assembles the
# file's configuration exactly, and `dynamics` gives accelerations, grasp forces and tensions.

# %%
q0, qd0 = system.initial_state()
d = system.dynamics(q0, qd0, tau=np.zeros(4), wrench=(0.0, -5.0, 0.0))
print("grasp forces [N]\n", d.f, "\ntension [N]", d.t)

# %% [markdown]
# Drive it with MIC along a short S path (no obstacle), the controller at 1 ms:

# %%
r = coopdyn.run(system, "mic", duration=6.0, dt=1e-3,
                gains={"m_des": 5.0, "Kp": 400.0, "Kd": 90.0},
                path={"L": 0.2, "A": 0.05, "t0": 0.5, "T": 4.0},
                obstacle={"enabled": False})
print(r.success, r.message)
df = r.to_dataframe()
fig, ax = plt.subplots(1, 2, figsize=(11, 3.5), constrained_layout=True)
ax[0].plot(df["pose_des.x"], df["pose_des.y"], "k--", label="desired")
ax[0].plot(df["pose.x"], df["pose.y"], label="real")
ax[0].set_xlabel("x [m]"); ax[0].set_ylabel("y [m]"); ax[0].legend(); ax[0].axis("equal")
df[["f_grasp[arm1].x", "f_grasp[arm2].x", "internal[1-2]"]].plot(ax=ax[1], xlabel="t [s]", ylabel="N")
plt.show()

# %% [markdown]
# Parameters are run-time inputs: a heavier plate needs no regeneration and no recompilation.

# %%
heavy = system.with_params({"m_obj": 3.0})
r2 = coopdyn.run(heavy, "mic", duration=6.0, gains={"m_des": 5.0, "Kp": 400.0, "Kd": 90.0},
                 path={"L": 0.2, "A": 0.05, "t0": 0.5, "T": 4.0})
print("max position error: %.3g m (1.5 kg), %.3g m (3 kg)"
      % (np.abs(r.pose_des - r.pose)[:, :2].max(), np.abs(r2.pose_des - r2.pose)[:, :2].max()))
