"""Controllers written in Python for ``hydroleg.run(scenario, controller=...)`` (docs/python.md).

:class:`Eq5` is the paper's eq. (5) with the scheduler's blends, exactly as the built-in ``eq5``
computes it (src/control/eq5_controller.cpp), in numpy: a start for a controller of one's own,
and what ``hydroleg.Env`` turns joint targets into valve commands with.
"""
from __future__ import annotations

from typing import Any, Mapping, Optional

import numpy as np

__all__ = ["Eq5"]


class Eq5:
    """u = k1 (θd − θ) − k2 θ̇ − k3 τ + k4 θd, each gain blended between the middle row and the low
    (blend < 0) or high (blend > 0) row by the leg's blend. ``targets``, if set (14 angles), is
    used in place of the motion's (``hydroleg.Env``'s joint-target actions)."""

    def __init__(self) -> None:
        self.gains: Optional[np.ndarray] = None
        self.targets: Optional[np.ndarray] = None
        self._left = np.arange(14) < 7

    def start(self, info: Mapping[str, Any]) -> None:
        self.gains = np.array(info["gains"], dtype=np.float64)  # (14, low/middle/high, k1..k4)

    def step(self, t: float, r: Any) -> np.ndarray:
        s = np.clip(np.where(self._left, r.blend[0], r.blend[1]), -1.0, 1.0)
        middle = self.gains[:, 1]
        other = np.where((s >= 0)[:, None], self.gains[:, 2], self.gains[:, 0])
        k = middle + np.abs(s)[:, None] * (other - middle)
        target = r.target if self.targets is None else self.targets
        return k[:, 0] * (target - r.angle) - k[:, 1] * r.rate - k[:, 2] * r.torque + k[:, 3] * target
