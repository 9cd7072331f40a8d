"""A random and a law-driven rollout of the Gymnasium environment coopdyn.envs.CooperativeCarry
(needs `pip install coopdyn[gym]`), and the same law on 16 members of the vector environment.

    python examples/carry_rollouts.py [--duration 2.0] [--scenario mic_flexible_contact]

Nothing is trained: the random policy shows what the reward and the termination look like, the
law-driven one (residual=True, zero residual) is the scenario's own controller, which equals
`coopdyn.run_scenario` bit for bit.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from coopdyn import envs


def rollout(env, policy, seed=0):
    obs, info = env.reset(seed=seed)
    total, steps, t0 = 0.0, 0, time.perf_counter()
    while True:
        obs, r, terminated, truncated, info = env.step(policy(obs))
        total, steps = total + r, steps + 1
        if terminated or truncated:
            break
    return total, steps, info, (time.perf_counter() - t0) / steps * 1e6


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="mic_flexible_contact")
    ap.add_argument("--duration", type=float, default=2.0, help="episode length, s")
    args = ap.parse_args(argv)

    env = envs.CooperativeCarry(args.scenario, duration=args.duration)
    rng = np.random.default_rng(0)
    scale = 0.2 * env.action_space.high  # random torques within 20 % of the limits
    total, steps, info, us = rollout(env, lambda obs: rng.uniform(-scale, scale))
    print(f"random torques:   return {total:11.4e} over {steps} steps ({us:.1f} us/step), {info['status']}")

    law = envs.CooperativeCarry(args.scenario, duration=args.duration, residual=True, system=env._p.system)
    zero = np.zeros(law.action_space.shape)
    total, steps, info, us = rollout(law, lambda obs: zero)
    print(f"built-in law:     return {total:11.4e} over {steps} steps ({us:.1f} us/step), {info['status']}, "
          f"final pose error {np.linalg.norm(law.sim.q[0, -3:-1] - law._p.pose_des[0, :2]):.2e} m")

    venv = envs.CooperativeCarryVector(16, args.scenario, duration=args.duration, residual=True,
                                       start_noise=0.005, system=env._p.system)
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


if __name__ == "__main__":
    main()
