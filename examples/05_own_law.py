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
# # Your own control law
#
# A control law is a Python file ([Writing your own control law](../laws.md)): it declares its
# parameters, states and extra signals and defines `control(c)`, which builds the joint torques
# from `c`, the controller's view of the measured system, with CasADi. coopdyn turns it into C,
# compiles it and runs it in the same compiled closed loop as the built-in laws. Here we write
# one from nothing, run it once and in a batch over one of its gains, and compare it with MIC
# (Multiple Impedance Control, the paper's law) on the same scenario: three flexible grasps, a
# short S path, 4 s of simulated time.

# %%
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import coopdyn

# %% [markdown]
# ## The law
#
# An object-level PID: the wrench `F` that the object needs (feedforward of the desired
# acceleration, gravity, a PID on the pose error) is shared among the grasps by the grasp map's
# pseudo-inverse (plus the desired internal forces), and each arm applies its share through
# `J^T`, with its own bias torques (Coriolis, gravity, joint damping) cancelled. The integral of
# the pose error is a state (anti-windup: held while a joint saturates), the commanded wrench an
# extra recorded signal. `control(c)` runs once, when the law is generated, on symbols: it
# builds an expression graph, not a number.

# %%
Path("object_pid.py").write_text('''
import casadi as ca

PARAMS = {"Kp": 1000.0, "Kd": 400.0, "Ki": 200.0}   # N/m, N s/m, N/(m s); per rad for the rotation
STATES = {"integral": {"size": 3, "anti_windup": True}}
SIGNALS = {"wrench_cmd": {"size": 3, "unit": "N, N m", "description": "commanded object wrench"}}


def control(c):
    e = c.pose_des - c.pose
    integral = c.states["integral"] + e * c.dt
    F = (c.M_o @ c.accel_des + c.b_o - c.F_c
         + c.p["Kp"] * e + c.p["Kd"] * (c.twist_des - c.twist) + c.p["Ki"] * integral)
    f = c.grasp_map_pinv @ F + c.E @ c.t_des
    tau = c.jacobian_transpose_times(f) + ca.vertcat(*c.C)
    return {"tau": tau, "states": {"integral": integral}, "signals": {"wrench_cmd": F}}
''')

system = coopdyn.load_system("three_arm")
law = coopdyn.load_law("object_pid.py", system)   # generated and compiled on first use, then cached
print(law)
print("states:", law.states, " signals:", [s[:2] for s in law.signals])

# %% [markdown]
# ## The scenario
#
# A scenario file names the law (relative to the file), the grasps, the path and the duration.
# The law's parameters keep their defaults unless the file's `[params]` or a run's `params=` set
# them.

# %%
Path("own_law.toml").write_text('''
name = "own_law"
system = "three_arm"
grasps = "FFF"
controller = "object_pid.py"
duration = 4.0
record_every = 10

[path]
L = 0.2
A = 0.05
T = 3.0

[internal]
mode = "open"
''')

# %% [markdown]
# ## One run, and MIC on the same scenario
#
# `controller="mic"` replaces the law and keeps everything else; MIC runs at the paper's gains
# (m_des = 10 kg, Kp = 3000 N/m, Kd = 600 N s/m).

# %%
own = coopdyn.run_scenario("own_law.toml", system=system)
mic = coopdyn.run_scenario("own_law.toml", system=system, controller="mic")
print(own.success, own.attrs["law_params"], own.wrench_cmd.shape)

fig, ax = plt.subplots(1, 2, figsize=(11, 3.6))
for r, name in ((own, "object PID"), (mic, "MIC")):
    ax[0].plot(r.t, 1e3 * np.linalg.norm((r.pose_des - r.pose)[:, :2], axis=1), label=name)
    ax[1].plot(r.t, np.abs(r.tau).max(axis=1), label=name)
ax[0].set(xlabel="t [s]", ylabel="position error [mm]", title="object position error")
ax[1].set(xlabel="t [s]", ylabel="N m", title="largest joint torque")
for a in ax:
    a.legend()
fig.tight_layout()

# %%
COLUMNS = ["pos_err_max", "pos_err_rms", "phi_err_max", "ee_err_max", "internal_err_max", "torque_peak",
           "saturation_time_max"]
pd.DataFrame({"object PID": own.metrics, "MIC": mic.metrics}).loc[COLUMNS].T

# %% [markdown]
# ## A batch over a gain
#
# `coopdyn.rollout` runs the scenario once per member, the members side by side in the SIMD
# lanes of the compiled batch loop; the law's parameters are batch names like any gain. Each
# member equals its single run bit for bit.

# %%
kp = np.array([250.0, 500.0, 1000.0, 2000.0, 4000.0, 8000.0, 16000.0])
batch = coopdyn.rollout("own_law.toml", params={"Kp": kp}, system=system, record=10)
single = coopdyn.run_scenario("own_law.toml", system=system, params={"Kp": kp[2]})
print("member 2 equals its single run:", all(np.array_equal(v, batch.signals[2].signals[k], equal_nan=True)
                                              for k, v in single.signals.items()))
mic_batch = coopdyn.rollout("own_law.toml", params={"Kp": kp}, system=system, overrides={"controller": "mic"})

fig, ax = plt.subplots(1, 2, figsize=(11, 3.6))
for df, name in ((batch.metrics, "object PID"), (mic_batch.metrics, "MIC")):
    ax[0].loglog(df["Kp"], 1e3 * df["pos_err_max"], "o-", label=name)
    ax[1].semilogx(df["Kp"], df["torque_peak"], "o-", label=name)
ax[0].set(xlabel="Kp [N/m]", ylabel="mm", title="largest position error")
ax[1].set(xlabel="Kp [N/m]", ylabel="N m", title="peak joint torque")
for a in ax:
    a.legend()
fig.tight_layout()

# %%
table = pd.concat({"object PID": batch.metrics.set_index("Kp")[COLUMNS],
                   "MIC": mic_batch.metrics.set_index("Kp")[COLUMNS]})
table

# %% [markdown]
# The object PID only pushes on the object: the arms' own inertia is not compensated, so it lags
# the path, and the stiffer its gain the smaller the lag, until the sampled loop gives out (at the
# stiffest gain it chatters in the torque limits). MIC feeds the desired motion forward through
# the model of the whole closed chain: its position error is an order of magnitude smaller and
# hardly depends on its stiffness, and its internal forces stay far closer to the desired ones.
# The PID's orientation error is the smaller one: it takes the same gains per radian as per metre,
# far stiffer in rotation than MIC's Kp rho^2.
#
# Next: a law file can define helper functions or import modules of its own beside it (editing
# them regenerates the law), and it can publish its own targets (`pose_des`, `t_des`) so that the
# recorded errors and the metrics measure what it tracks; see
# [Writing your own control law](../laws.md) and the hybrid position/force law in
# `examples/laws/`.
