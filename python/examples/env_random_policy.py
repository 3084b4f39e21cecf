"""A random policy on hydroleg.Env: small random valve commands on top of nothing, until the robot
falls (the fall rule ends the episode) or the scenario's time is up. Run from the source tree:

    PYTHONPATH=build/python /usr/bin/python3 python/examples/env_random_policy.py
"""
import numpy as np

import hydroleg

env = hydroleg.Env("scenarios/side_to_side_switching.yaml", action="valves", control_period_s=0.01)
for episode, seed in enumerate((1, 2, 3)):
    obs, info = env.reset(seed=seed)
    total, steps, terminated, truncated = 0.0, 0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(0.05 * env.action_space.sample())
        total, steps = total + reward, steps + 1
    s = info["summary"]
    print(f"episode {episode} (seed {seed}): {steps} steps, return {total:.1f}, "
          f"{'fell: ' + s['fall_reason'] if s['fell'] else 'stood'} at t = {s['duration_s']:.2f} s")
env.close()
