"""``hydroleg.Env``: a scenario as an environment with Gymnasium's API (``reset``, ``step``,
``observation_space``, ``action_space``), without needing gymnasium (Debian does not package it).

An episode is one run of the scenario (``hydroleg.run``) with a controller that hands the
sensors' readings out every ``control_period_s`` and takes the next action back, holding it in
between (zero-order hold). The run goes on a thread of its own; the simulation itself is the C++
core with the GIL released, so an episode costs what a run costs plus the policy.

- **Observation** (61 numbers, names in ``obs_names``): the joint sensors' angles, rates and
  torques, the motion's targets (14 each, ``hydroleg.joint_names()``'s order), each leg's gain
  blend, and the sensed ZMP (valid 0/1, y, D). Readings only, never the simulator's truth.
- **Action** ``"targets"``: 14 joint angles [rad], which eq. (5) with the scheduler's blends
  (``hydroleg.controllers.Eq5``) tracks at every tick; ``"valves"``: the 14 valve commands [D/A
  units], clipped by the valves at ±u_max.
- **Reward** per step: 1 − 100 · mean((target − angle)²) over the joints, at the step's end, with
  the motion's targets: the robot alive and following the motion scores 1. The step where the run
  falls scores 0.
- **Termination**: the run's fall rule (docs/outputs.md: a tracking error past 0.3 rad, the pelvis
  dropped 0.15 m, a link on the ground) or a diverged integration; **truncation**: the scenario's
  duration (or ``duration``) reached.
- **Seeds**: ``reset(seed=s)`` sets the scenario's ``sensors.seed`` to s (its noise streams) and
  seeds ``action_space.sample()``; the same seed and actions give the same episode, bit for bit.
"""
from __future__ import annotations

import os
import queue
import threading
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from . import controllers as _controllers

__all__ = ["Env", "Box"]


class Box:
    """A box of real numbers, as gymnasium.spaces.Box: ``low``, ``high``, ``shape``, ``dtype``,
    ``sample()`` (uniform, or normal where a bound is infinite), ``contains(x)``, ``seed(s)``."""

    def __init__(self, low, high, shape: Tuple[int, ...], dtype=np.float64, seed: Optional[int] = None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> None:
        self.np_random = np.random.default_rng(seed)

    def sample(self) -> np.ndarray:
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        u = self.np_random.uniform(np.where(finite, self.low, 0.0), np.where(finite, self.high, 1.0))
        return np.where(finite, u, self.np_random.standard_normal(self.shape)).astype(self.dtype)

    def contains(self, x) -> bool:
        a = np.asarray(x)
        return a.shape == self.shape and bool(np.all(a >= self.low) and np.all(a <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class _Cancel(Exception):
    """Raised in the run's controller to end an episode that reset() or close() leaves."""


class _Bridge:
    """The run's controller: every `every` ticks it hands the readings out and waits for an action."""

    def __init__(self, every: int, mode: str, to_env: "queue.Queue", to_run: "queue.Queue"):
        self.every, self.mode, self.to_env, self.to_run = every, mode, to_env, to_run
        self.eq5 = _controllers.Eq5()
        self.action = np.zeros(14)

    def start(self, info) -> None:
        self.eq5.start(info)

    def step(self, t, r):
        if r.tick % self.every == 0:
            obs = np.concatenate([r.angle, r.rate, r.torque, r.target, r.blend,
                                  [1.0 if r.zmp_valid else 0.0, r.zmp_y, r.zmp_D]])
            self.to_env.put(("obs", t, obs))
            msg = self.to_run.get()
            if msg is None:
                raise _Cancel()
            self.action = msg
        if self.mode == "valves":
            return self.action
        self.eq5.targets = self.action
        return self.eq5.step(t, r)


class Env:
    """A scenario as a Gymnasium-style environment (the module's docstring says what an episode,
    its observation, action, reward and termination are).

    ``scenario``: a path or a :class:`hydroleg.Scenario`; ``action``: ``"targets"`` or
    ``"valves"``; ``control_period_s``: the policy's period, a whole number of control ticks;
    ``duration``: the episode's simulated seconds (settle included; default the scenario's)."""

    metadata: Dict[str, Any] = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario: Union[str, os.PathLike, Any], action: str = "targets",
                 control_period_s: float = 0.01, duration: Optional[float] = None):
        from . import _input_error, load_scenario, joint_names, model, Scenario  # the package, once loaded
        if action not in ("targets", "valves"):
            raise _input_error(f"Env: action must be 'targets' or 'valves', not {action!r}")
        self._load, self._scenario_arg = load_scenario, scenario
        self._path = None if isinstance(scenario, Scenario) else os.fspath(scenario)
        base = scenario if isinstance(scenario, Scenario) else load_scenario(self._path)
        tick = 1.0 / base.controller_rate_hz
        every = round(control_period_s / tick)
        if every < 1 or abs(every * tick - control_period_s) > 1e-9:
            raise _input_error(f"Env: control_period_s {control_period_s} is not a whole number of {tick} s ticks")
        self.action_mode, self.every, self.duration, self.tick_s = action, every, duration, tick
        names = joint_names()
        self.obs_names: List[str] = ([n + "_angle" for n in names] + [n + "_rate" for n in names] +
                                     [n + "_torque" for n in names] + [n + "_target" for n in names] +
                                     ["l_blend", "r_blend", "zmp_valid", "zmp_y", "zmp_D"])
        inf = np.inf
        low = np.r_[np.full(42, -inf), np.full(14, -np.pi), -1, -1, 0, -inf, 0]
        high = np.r_[np.full(42, inf), np.full(14, np.pi), 1, 1, 1, inf, inf]
        self.observation_space = Box(low, high, (61,))
        if action == "targets":
            self.action_space = Box(-np.pi, np.pi, (14,))
        else:
            u = np.array([model()["joints"][n]["actuator"]["u_max"] for n in names])
            self.action_space = Box(-u, u, (14,))
        self._thread: Optional[threading.Thread] = None
        self._seed: Optional[int] = None
        self._last_obs = np.zeros(61)
        self.run = None  #: the last finished episode's hydroleg.Run

    # -- the episode's thread ---------------------------------------------------------------
    def _scenario(self):
        overrides = {"sensors.seed": self._seed} if self._seed is not None else {}
        if self._path is not None:
            return self._load(self._path, overrides)
        if overrides:
            raise ValueError("Env: reset(seed=...) needs the scenario as a path (its sensors.seed is set on loading)")
        return self._scenario_arg

    def _start(self) -> None:
        from . import run
        self._to_env: "queue.Queue" = queue.Queue()
        self._to_run: "queue.Queue" = queue.Queue()
        bridge = _Bridge(self.every, self.action_mode, self._to_env, self._to_run)
        scenario = self._scenario()

        def episode():
            try:
                result = run(scenario, duration=self.duration, controller=bridge)
                self._to_env.put(("end", result, None))
            except _Cancel as e:
                self._to_env.put(("end", getattr(e, "run", None), None))
            except BaseException as e:  # noqa: B902 - handed to the caller's thread
                self._to_env.put(("end", getattr(e, "run", None), e))

        self._thread = threading.Thread(target=episode, name="hydroleg.Env episode", daemon=True)
        self._thread.start()

    def _stop(self) -> None:
        if self._thread is None:
            return
        while self._thread.is_alive():
            self._to_run.put(None)  # a waiting controller raises _Cancel; the run ends at its tick
            try:
                msg = self._to_env.get(timeout=0.1)
            except queue.Empty:
                continue
            if msg[0] == "end":
                break
        self._thread.join()
        self._thread = None

    # -- Gymnasium's API --------------------------------------------------------------------
    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None):
        """A new episode from the scenario's start: ``(obs, info)``."""
        self._stop()
        if seed is not None:
            self._seed = int(seed)
            self.action_space.seed(self._seed)
            self.observation_space.seed(self._seed)
        self._start()
        kind, t, obs = self._to_env.get()
        if kind != "obs":  # the run ended before its first tick
            self._thread.join()
            self._thread = None
            if obs is not None:
                raise obs
            raise RuntimeError("Env.reset: the run ended before its first tick")
        self._last_obs, self._t = obs, t
        return obs.copy(), {"t": t, "tick": 0}

    def step(self, action):
        """``(obs, reward, terminated, truncated, info)`` after holding ``action`` for one period."""
        if self._thread is None:
            raise RuntimeError("Env.step before reset() (or after the episode ended: reset() again)")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (14,) or not np.all(np.isfinite(a)):
            raise ValueError(f"Env.step: the action must be 14 finite numbers, not shape {a.shape}")
        self._to_run.put(a.copy())
        kind, second, third = self._to_env.get()
        if kind == "obs":
            obs = third
            self._last_obs, self._t = obs, second
            err = obs[42:56] - obs[0:14]
            reward = 1.0 - 100.0 * float(np.mean(err * err))
            return obs.copy(), reward, False, False, {"t": second}
        # the run ended: a fall, a divergence, its duration, or an error of its own
        self._thread.join()
        self._thread = None
        result, error = second, third
        if error is not None and result is None:
            raise error
        self.run = result
        s = result.summary
        terminated = bool(s.get("fell") or s.get("diverged"))
        info = {"t": s.get("duration_s"), "summary": s}
        if error is not None:  # an interrupt (SIGINT): the caller's to handle
            raise error
        return self._last_obs.copy(), 0.0 if terminated else 1.0, terminated, not terminated, info

    def close(self) -> None:
        """Ends an episode in progress (its run stops at that tick)."""
        self._stop()

    def __enter__(self) -> "Env":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
