"""A scripted policy on hydroleg.Env: the motion's own joint targets, with the ankles' pitch
offset by a slow lean that the policy adds itself, tracked by eq. (5) at every tick. It stands
to the end (truncated), and the return says how closely the joints followed the motion. Run from
the source tree:

    PYTHONPATH=build/python /usr/bin/python3 python/examples/env_scripted_policy.py
"""
import numpy as np

import hydroleg

names = hydroleg.joint_names()
ankles = [names.index("l_ankle_pitch"), names.index("r_ankle_pitch")]
with hydroleg.Env("scenarios/side_to_side_switching.yaml", action="targets", control_period_s=0.01) as env:
    obs, info = env.reset(seed=0)
    total, truncated, terminated = 0.0, False, False
    while not (terminated or truncated):
        target = obs[42:56].copy()          # the motion's targets (observation layout: env.obs_names)
        t = info["t"]
        target[ankles] += 0.01 * np.sin(2 * np.pi * 0.2 * t)  # ±0.01 rad of lean, 0.2 Hz
        obs, reward, terminated, truncated, info = env.step(target)
        total += reward
    s = info["summary"]
    print(f"{'fell' if s['fell'] else 'stood'} to t = {s['duration_s']:.2f} s, return {total:.1f}, "
          f"worst tracking error {s['worst_max_abs_error_rad']:.4f} rad")
