"""hydroleg.Env against Gymnasium's Env contract: reset and step's tuples, the spaces, seeds that
make an episode repeat, termination by the fall rule and reset after it, truncation at the
scenario's end, and the tracking reward."""
import os

import numpy as np
import pytest

import hydroleg
from conftest import SIDE, SOURCE

IN_AIR = os.path.join(SOURCE, "scenarios", "in_air_walking.yaml")
REALISTIC_SIDE = os.path.join(SOURCE, "scenarios", "realistic", "side_to_side_switching.yaml")


def test_reset_and_step_follow_the_api_and_the_spaces():
    env = hydroleg.Env(SIDE, action="targets", control_period_s=0.01, duration=2.0)
    assert env.observation_space.shape == (61,) and env.action_space.shape == (14,)
    assert len(env.obs_names) == 61
    obs, info = env.reset(seed=3)
    assert isinstance(obs, np.ndarray) and obs.shape == (61,) and obs.dtype == np.float64
    assert env.observation_space.contains(obs) and info == {"t": 0.0, "tick": 0}
    target = obs[42:56]  # the motion's targets: following them keeps the robot up and on track
    obs2, reward, terminated, truncated, info = env.step(target)
    assert obs2.shape == (61,) and isinstance(reward, float)
    assert terminated is False and truncated is False
    assert info["t"] == pytest.approx(0.01)
    assert 0.99 < reward <= 1.0
    env.close()


def test_following_the_motion_runs_to_the_end_truncated_and_equals_the_built_in_run():
    """Targets held 1 tick (control_period_s = the tick) are eq. (5) on the motion: the same run."""
    env = hydroleg.Env(SIDE, action="targets", control_period_s=0.001, duration=1.8)
    obs, _ = env.reset()
    steps, truncated, rewards = 0, False, []
    while not truncated:
        obs, reward, terminated, truncated, info = env.step(obs[42:56])
        assert not terminated
        rewards.append(reward)
        steps += 1
    assert steps == 1800
    assert info["summary"]["duration_s"] == pytest.approx(1.8) and not info["summary"]["fell"]
    builtin = hydroleg.run(SIDE, duration=1.8)
    for name in hydroleg.joint_names():
        assert np.max(np.abs(env.run.trajectory[name + "_pos"] - builtin.trajectory[name + "_pos"])) <= 1e-9
    assert min(rewards[:-1]) > 0.99


def test_the_same_seed_and_actions_repeat_an_episode_and_another_seed_does_not():
    env = hydroleg.Env(REALISTIC_SIDE, action="valves", control_period_s=0.005, duration=1.7)

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(30):
            a = 0.02 * env.action_space.sample()  # small random valve commands
            obs, *_ = env.step(a)
            out.append(obs)
        return np.array(out)

    a, b, c = episode(11), episode(11), episode(12)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)  # the sensors' noise and the policy's draws differ
    env.close()


def test_a_fall_terminates_and_reset_starts_again():
    env = hydroleg.Env(SIDE, action="valves", control_period_s=0.01)
    obs, _ = env.reset(seed=0)
    u = env.action_space.high * np.where(np.arange(14) % 2 == 0, 1.0, -1.0)  # every valve wide open
    terminated, steps = False, 0
    while not terminated:
        obs, reward, terminated, truncated, info = env.step(u)
        assert not truncated
        steps += 1
        assert steps < 1000
    assert info["summary"]["fell"] and reward == 0.0
    with pytest.raises(RuntimeError, match="reset"):
        env.step(u)
    obs, info = env.reset()
    assert info["tick"] == 0
    obs, reward, terminated, truncated, _ = env.step(obs[42:56])
    assert not terminated and reward > 0.99
    env.close()


def test_reset_mid_episode_ends_that_run_and_bad_actions_are_refused():
    env = hydroleg.Env(IN_AIR, action="targets", control_period_s=0.01)
    obs, _ = env.reset()
    for _ in range(5):
        obs, *_ = env.step(obs[42:56])
    obs, info = env.reset()  # the first episode's run ends at its tick; a new one starts
    assert info["tick"] == 0
    with pytest.raises(ValueError, match="14 finite numbers"):
        env.step(np.zeros(13))
    with pytest.raises(ValueError, match="14 finite numbers"):
        env.step(np.full(14, np.nan))
    env.close()
    with pytest.raises(hydroleg.InputError, match="whole number"):
        hydroleg.Env(SIDE, control_period_s=0.0015)
    with pytest.raises(hydroleg.InputError, match="targets"):
        hydroleg.Env(SIDE, action="torques")
