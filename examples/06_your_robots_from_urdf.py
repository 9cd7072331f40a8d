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
# # Your robots from URDF
#
# A spatial system file names, per arm, a URDF file and the link the object is held by; coopdyn
# reads the chains, derives the closed chain in CasADi, generates C kernels, compiles them on first
# use and simulates. Here, from nothing: two UR5s (the URDF bundled with coopdyn) hold a 1.5 kg bar
# by point grasps. The file format, the frames and what is checked are in the guide page
# [Your robots from URDF](../urdf.md). Generating needs the generator: `pip install 'coopdyn[derive]'`
# (`make setup` installs it).

# %%
import math
import shutil
import tempfile
import time
from importlib import resources
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import coopdyn
from coopdyn.cli import main as coopdyn_cli
from coopdyn.model.spatial.kinematics import tip_jacobian, tip_pose
from coopdyn.model.spatial.urdf import read_chain

folder = Path(tempfile.mkdtemp(prefix="two_ur5_bar."))
urdf = resources.files("coopdyn.systems") / "urdf" / "ur5_robot.urdf"
shutil.copyfile(urdf, folder / "ur5_robot.urdf")   # the system file names it relative to its folder
chain = read_chain(folder / "ur5_robot.urdf", "base_link", "tool0")
print(chain.n, "joints:", [j.name for j in chain.joints])

# %% [markdown]
# ## The scene
#
# The bar (0.06 x 0.5 x 0.04 m, its long side along y) lies with its centre of mass at
# (0, 0, 0.24) m. The bases stand on the floor at y = -0.6 m and y = +0.6 m, each turned (yaw
# +-90 deg) so that its x axis points at the bar. Each arm holds the top face 0.18 m from the
# centre, towards its base. A point grasp fixes only where `tool0` is, so the initial joints
# are chosen here by inverse kinematics: the `tool0` origin on the grasp point and its z axis
# pointing down (5 independent equations for 6 joints), by damped least squares on the runtime's own
# kinematics (`coopdyn.model.spatial.kinematics`), from a rough elbow-up guess.

# %%
centre = np.array([0.0, 0.0, 0.24])
mass, size = 1.5, np.array([0.06, 0.5, 0.04])                       # kg, m
inertia = mass / 12 * np.diag([size[1]**2 + size[2]**2, size[0]**2 + size[2]**2, size[0]**2 + size[1]**2])
arms = [{"name": "left", "base": [0.0, -0.6, 0.0], "yaw_deg": 90.0, "point": [0.0, -0.18, 0.02]},
        {"name": "right", "base": [0.0, 0.6, 0.0], "yaw_deg": -90.0, "point": [0.0, 0.18, 0.02]}]


def solve_joints(target, base, yaw, guess, tol=1e-13):
    """Damped least squares: tool0 at `target` [m], its z axis along -z."""
    q = np.array(guess, dtype=float)
    for _ in range(200):
        p, R = tip_pose(chain, q, base, (0.0, 0.0, yaw))
        J = tip_jacobian(chain, q, base, (0.0, 0.0, yaw))
        z = R[:, 2]
        Sz = np.array([[0.0, -z[2], z[1]], [z[2], 0.0, -z[0]], [-z[1], z[0], 0.0]])
        A = np.vstack([J[:3], -Sz @ J[3:]])                           # d(z axis)/dt = omega x z
        e = np.r_[target - p, np.array([0.0, 0.0, -1.0]) - z]
        if np.abs(e).max() < tol:
            return q
        q += A.T @ np.linalg.solve(A @ A.T + 1e-9 * np.eye(6), e)
    raise RuntimeError(f"inverse kinematics did not converge: error {np.abs(e).max():.3g}")


guess = np.radians([0.0, -90.0, 110.0, -110.0, -90.0, 0.0])
for a in arms:
    a["q0"] = solve_joints(centre + np.array(a["point"]), a["base"], math.radians(a["yaw_deg"]), guess)
    print(a["name"], np.degrees(a["q0"]).round(3))

# %% [markdown]
# ## The system file
#
# Units: m, kg, degrees in the `_deg` fields. Torque limits (the URDF's `<limit effort>`) and joint
# damping (the URDF's `<dynamics damping>`, none on this UR5: 0) come from the URDF when the file
# does not give them. The independent joints (those the state keeps under a rigid grasp) are left
# to the reader, which picks the best-conditioned choice at the initial state.

# %%
def arm_table(a):
    joints = ", ".join(f"{x:.12f}" for x in np.degrees(a["q0"]))
    return f'''
[[arms]]
name = "{a["name"]}"
urdf = "ur5_robot.urdf"
base_link = "base_link"
tip_link = "tool0"
base = {a["base"]}
base_rpy_deg = [0.0, 0.0, {a["yaw_deg"]}]
initial_joints_deg = [{joints}]
grasp = {{ point = {a["point"]}, type = "rigid", stiffness = 2e4, damping = 40.0 }}
'''


text = f'''name = "two_ur5_bar"
description = "Two UR5s holding a 1.5 kg bar by point grasps"
gravity = [0.0, 0.0, -9.81]

[object]
mass = {mass}
inertia = {[[float(x) for x in row] for row in inertia]}

[initial]
position = {centre.tolist()}
assembly_tolerance = 1e-6
''' + "".join(arm_table(a) for a in arms)
system_file = folder / "two_ur5_bar.toml"
system_file.write_text(text)
spec = coopdyn.load_spec(system_file)           # every problem of the file at once, or a SpatialSpec
print([(a.name, [j + 1 for j in a.independent_joints]) for a in spec.arms], spec.n_joints, "joints")

# %% [markdown]
# ## Generate, compile, load
#
# `coopdyn generate two_ur5_bar.toml --out gen` (here through the command line tool's `main`)
# derives the kernels of every grasp mode (RR, RF, FR, FF) into `gen/two_ur5_bar/`; `load_system`
# finds them with `generated=`, and a grasp mode compiles on first use (cached by its hash).
# Two UR5s with point grasps are the quickest spatial system to generate: on a 2-core machine
# about 13 s for the four modes, then 19 s to compile RR; the whole notebook runs in under 40 s
# from an empty cache.

# %%
t0 = time.perf_counter()
assert coopdyn_cli(["generate", str(system_file), "--out", str(folder / "gen")]) == 0
t_gen = time.perf_counter() - t0
system = coopdyn.load_system(system_file, generated=folder / "gen")
t0 = time.perf_counter()
system.build(["RR"])
t_build = time.perf_counter() - t0
print(system)
print(f"generated in {t_gen:.1f} s, mode RR compiled in {t_build:.1f} s (0 when cached)")
print(system.coordinate_names)

# %% [markdown]
# ## Checks
#
# The initial state closes the rigid grasps by Newton's method (to 1e-12 m). Without gravity,
# joint damping and torques the energy of a run must stay constant, and at the start it must be
# the kinetic energy 1/2 qd^T M qd of the unconstrained mass matrix (a kernel of its own); the
# grasps' residual shows how well the integrator keeps them closed. `simulate` with `kp=0, kd=0`
# is torque-free (the compiled joint-PD loop with zero gains); the initial twist (v, omega) sets
# the bar moving and the state recovery gives the arms' matching joint rates.

# %%
q0, qd0 = system.initial_state()
phi, A, _ = system.constraints(q0)             # tip minus grasp point, 3 rows per point grasp
print("grasp gaps at the initial state [m]:", np.linalg.norm(phi.reshape(2, 3), axis=1))
free = system.with_params(gravity_z=0.0)
start = free.consistent_state(q0[-7:], twist=(0.1, 0.05, 0.05, 0.5, 0.3, 0.2))
M, _ = free.mass_matrix(*start)
r_free = coopdyn.simulate(free, duration=2.0, dt=1e-3, initial=start, kp=0.0, kd=0.0)
drift = np.abs(r_free.energy - r_free.energy[0]).max()
print(f"energy {r_free.energy[0]:.9f} J (1/2 qd M qd = {0.5 * start[1] @ M @ start[1]:.9f} J), largest "
      f"change over 2 s {drift:.1e} J; largest grasp residual {r_free.constraint_residual.max():.1e} m")
assert drift < 1e-9 and r_free.constraint_residual.max() < 1e-9

# %% [markdown]
# ## Torque-free and PD-held under gravity
#
# The torques that hold the chain at rest: the accelerations are affine in the torques,
# qdd = a + B tau, so B's columns come from one `forward_dynamics` call per joint and the holding
# torques solve B tau = -a. B has rank 11, not 12: the bar can turn about the line through the two
# point grasps, and no joint torque reaches that motion (its centre of mass hangs 2 cm below the
# line, so gravity does not either); of the solutions, least squares takes the one of least norm
# (the 12th direction squeezes the bar: it changes the tension only).
#
# Then both runs start from the bar moving (0.1 m/s along x, 0.2 rad/s about z). Torque-free, the
# arms fold under gravity and take the bar down with them, until one arm's dependent joints lose
# rank: the run stops there and says so (`raise_on_failure=False` keeps what was computed). The
# joint PD holds the initial joints on top of the holding torques (`tau_bias`), its gains set per
# joint from the mass matrix's diagonal for a 20 rad/s critically damped joint (a UR5's wrist_3
# weighs 0.017 kg m^2, where the default 40 N m s/rad would be unstable at this step).

# %%
a = system.forward_dynamics(q0, qd0)
B = np.column_stack([system.forward_dynamics(q0, qd0, tau=e) - a for e in np.eye(system.nj)])
tau_hold = -np.linalg.lstsq(B, a, rcond=None)[0]
print("rank of B:", np.linalg.matrix_rank(B), "; holding torques [N m]:", tau_hold[:6].round(2),
      "; |qdd| with them:", f"{np.abs(system.forward_dynamics(q0, qd0, tau=tau_hold)).max():.1e}")
inertia_j = np.diag(system.mass_matrix(q0)[0])[:system.nj]
kp, kd = inertia_j * 20.0**2, 2.0 * inertia_j * 20.0

moving = system.consistent_state(q0[-7:], twist=(0.1, 0.0, 0.0, 0.0, 0.0, 0.2))
r_fall = coopdyn.simulate(system, duration=2.0, dt=1e-3, initial=moving, kp=0.0, kd=0.0, tau_bias=0.0,
                          raise_on_failure=False)
print(r_fall.message)
r_hold = coopdyn.simulate(system, duration=2.0, dt=1e-3, initial=moving, kp=kp, kd=kd, tau_bias=tau_hold)
print("PD-held: the bar's centre ends %.2f mm from its start; tension %.2f N"
      % (1e3 * np.linalg.norm(r_hold.q[-1, -7:-4] - q0[-7:-4]), r_hold.internal[-1, 0]))

fig, ax = plt.subplots(1, 3, figsize=(13, 3.6), constrained_layout=True)
for r, label in ((r_fall, "torque-free"), (r_hold, "joint PD")):
    ax[0].plot(r.t, r.q[:, -5] - q0[-5], label=label)
    ax[1].plot(r.t, r.internal[:, 0], label=label)
ax[2].plot(r_hold.t, r_hold.tau[:, :6], lw=1)
ax[0].set(xlabel="t [s]", ylabel="bar centre z - z0 [m]"); ax[0].legend()
ax[1].set(xlabel="t [s]", ylabel="tension t_0_1 [N]"); ax[1].legend()
ax[2].set(xlabel="t [s]", ylabel="left arm torques, joint PD [N m]")
ax[2].legend([j.name for j in chain.joints], fontsize=7)
plt.show()

# %%
shutil.rmtree(folder)   # the compiled kernels stay in the user cache (coopdyn.build.cache_dir())
