# %% [markdown]
# # Python in the loop: the stepper and the Gymnasium environments
#
# `coopdyn.Stepper` advances one or many members by one control period per call, at about the
# cost of a MuJoCo `mj_step` from Python (docs/stepper.md). On top of it,
# `coopdyn.envs.CooperativeCarry` (a `gymnasium.Env`, `pip install coopdyn[gym]`) poses a bundled
# scenario as an episode. Nothing is trained here: a random policy shows what the reward and the
# termination look like; the law-driven one (`residual=True` with a zero residual) is the
# scenario's own controller, which equals `coopdyn.run_scenario` bit for bit.

# %%
import time

import matplotlib.pyplot as plt
import numpy as np

from coopdyn import envs

SCENARIO = "mic_flexible_contact"
DURATION = 2.0  # s per episode


REWARDS = {}


def rollout(env, policy, seed=0, name=None):
    """One episode: (return, steps, last info, us per step); the rewards are kept in REWARDS[name]."""
    obs, info = env.reset(seed=seed)
    total, steps, t0, rewards = 0.0, 0, time.perf_counter(), []
    while True:
        obs, r, terminated, truncated, info = env.step(policy(obs))
        total, steps = total + r, steps + 1
        rewards.append(r)
        if terminated or truncated:
            break
    REWARDS[name] = np.array(rewards)
    return total, steps, info, (time.perf_counter() - t0) / steps * 1e6


# %% [markdown]
# ## A random policy: torques within 20 % of the limits

# %%
env = envs.CooperativeCarry(SCENARIO, duration=DURATION)
rng = np.random.default_rng(0)
scale = 0.2 * env.action_space.high
total, steps, info, us = rollout(env, lambda obs: rng.uniform(-scale, scale), name="random torques")
print(f"random torques:   return {total:11.4e} over {steps} steps ({us:.1f} us/step), {info['status']}")

# %% [markdown]
# ## The scenario's own law (a zero residual on top of MIC)

# %%
law = envs.CooperativeCarry(SCENARIO, duration=DURATION, residual=True, system=env._p.system)
zero = np.zeros(law.action_space.shape)
total, steps, info, us = rollout(law, lambda obs: zero, name="built-in law")
print(f"built-in law:     return {total:11.4e} over {steps} steps ({us:.1f} us/step), {info['status']}, "
      f"final pose error {np.linalg.norm(law.sim.q[0, -3:-1] - law._p.pose_des[0, :2]):.2e} m")

# %% [markdown]
# ## 16 members of the vector environment from perturbed starts (one SIMD batch stepper)

# %%
venv = envs.CooperativeCarryVector(16, SCENARIO, duration=DURATION, residual=True, start_noise=0.005,
                                   system=env._p.system)
obs, _ = venv.reset(seed=1)
returns = np.zeros(venv.num_envs)
done = np.zeros(venv.num_envs, dtype=bool)
t0, steps = time.perf_counter(), 0
while not done.all():
    obs, r, term, trunc, _ = venv.step(np.zeros(venv.action_space.shape))
    returns += np.where(done, 0.0, r)
    done |= term | trunc
    steps += 1
us = (time.perf_counter() - t0) / steps * 1e6
print(f"law, 16 members from perturbed starts: returns {returns.min():.3e} .. {returns.max():.3e} "
      f"({us:.0f} us per vector step)")

# %% [markdown]
# ## Reward per step of the two single-environment episodes

# %%
fig, ax = plt.subplots(figsize=(7, 3.5))
for name, r in REWARDS.items():
    ax.plot(np.arange(len(r)) * law._p.t_ctrl, r, label=name)
ax.set_xlabel("t [s]"); ax.set_ylabel("reward per step"); ax.set_yscale("symlog", linthresh=1e-6)
ax.legend(); ax.grid(alpha=0.3)
plt.show()
