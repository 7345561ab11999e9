"""A way out of a stall: when the policy has held the robot (nearly) still for a while, a short
pursuit of its goal input, still through the safety filter.

Why: on fresh shelving worlds of the validation stream, most lost episodes end with the robot
at rest 0.6-3 m from its goal or waypoint until the time runs out (docs/learning.md, What was
tried 29): in a narrow dead-end aisle, with shelves 0.7 m away on both sides, the learned
policy commands v = 0 and turns back and forth, although the way ahead is free. Nav2 answers
the same failure of its controllers with recovery behaviours; this is the one the
waypoint planner needs.

A row counts as stalled once the speed it applied (the observation's VEL block) has stayed
below ``stall_slow`` for ``stall_patience`` steps in a row. For the next ``stall_steps`` steps
its action is replaced by a pursuit of the goal the observation holds (after the planner, the
waypoint): turn on the spot while the goal lies more than ``TURN_FIRST`` off the heading,
else drive at ``stall_speed`` and steer towards it. The safety filter checks these actions
like any other (``Policy.act`` applies the recovery before it), so a stall in front of a
person or a wall brakes as before. A drive that has not got the robot moving after
``BLOCKED_AFTER`` steps (the filter refused it: a wall or a door jamb just ahead, the goal
beyond) turns on the spot instead for the rest of the pursuit, towards the goal's side, as
Nav2's spin behaviour does: the robot cannot reverse, and a policy that meets the same scan
again sends the same command again. The settings are part of ``WaypointConfig`` (the planner
and its recovery run together; ``stall_patience: 0`` switches the recovery off).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from sesn.agents.waypoints import WaypointConfig
from sesn.observation import GOAL_ANGLE_INDEX, OBS_DIM, V_INDEX
from sesn.world.robot import PHI_MAX, V_MAX

TURN_FIRST = 0.6
"""Heading error (rad) above which the pursuit turns on the spot before driving."""
TURN_GAIN = 1.5
"""Steering rate per radian of heading error while driving, rad/s per rad."""
TURN_RATE = 0.6 * PHI_MAX
"""Turn rate on the spot, rad/s."""
BLOCKED_AFTER = 3
"""Pursuit steps of driving at rest after which the pursuit turns on the spot instead."""


class StallRecovery:
    """Per-row stall counters of a batch of robots; see the module docstring."""

    def __init__(self, config: WaypointConfig) -> None:
        if config.stall_patience < 1:
            raise ValueError("StallRecovery needs waypoints.stall_patience >= 1")
        self.config = config
        self._slow = np.zeros(0, dtype=np.int64)
        """Steps in a row each robot has applied a speed below ``stall_slow``."""
        self._left = np.zeros(0, dtype=np.int64)
        """Pursuit steps left (0: the policy drives)."""
        self._blocked = np.zeros(0, dtype=np.int64)
        """Pursuit steps in a row that drove and left the robot at rest."""
        self._spin = np.zeros(0)
        """The turn direction (+-1) of a pursuit that turns on the spot, kept to its end (0:
        none yet): a goal nearly ahead flips side with every step of the turn."""
        self.steps = 0
        """Robot-steps driven by the pursuit so far."""

    def reset(self, rows: Iterable[int] | None = None) -> None:
        """Forget the counters of ``rows`` (their episodes ended), or of every row."""
        if rows is None:
            self._slow = np.zeros(0, dtype=np.int64)
            self._left = np.zeros(0, dtype=np.int64)
            self._blocked = np.zeros(0, dtype=np.int64)
            self._spin = np.zeros(0)
            return
        for i in rows:
            if 0 <= i < len(self._slow):
                self._slow[i] = 0
                self._left[i] = 0
                self._blocked[i] = 0
                self._spin[i] = 0.0

    def apply(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """``actions`` (N, 2) in [-1, 1]^2 for the observations ``obs`` (N, OBS_DIM), with
        the stalled rows' actions replaced by the pursuit (a new array)."""
        obs = np.asarray(obs, dtype=np.float32).reshape(-1, OBS_DIM)
        out = np.array(actions, dtype=np.float32, copy=True).reshape(-1, 2)
        if len(out) != len(obs):
            raise ValueError(f"{len(obs)} observations but {len(out)} actions")
        if len(self._slow) != len(obs):  # a new batch layout: start counting afresh
            self._slow = np.zeros(len(obs), dtype=np.int64)
            self._left = np.zeros(len(obs), dtype=np.int64)
            self._blocked = np.zeros(len(obs), dtype=np.int64)
            self._spin = np.zeros(len(obs))
        c = self.config
        slow = obs[:, V_INDEX] * V_MAX < c.stall_slow
        # only the policy's own steps count (a pursuit that turns on the spot is slow too)
        self._slow = np.where(slow & (self._left == 0), self._slow + 1, 0)
        start = (self._slow >= c.stall_patience) & (self._left == 0)
        self._left[start] = c.stall_steps
        self._slow[start] = 0
        self._blocked[start] = 0
        self._spin[start] = 0.0
        for i in np.flatnonzero(self._left > 0):
            error = float(obs[i, GOAL_ANGLE_INDEX]) * math.pi
            if abs(error) > TURN_FIRST or self._blocked[i] >= BLOCKED_AFTER:
                if self._spin[i] == 0.0:
                    self._spin[i] = math.copysign(1.0, error)
                v, phi = 0.0, self._spin[i] * TURN_RATE
            else:
                v, phi = c.stall_speed, min(max(TURN_GAIN * error, -PHI_MAX), PHI_MAX)
                # this drive's outcome shows in the next observation's speed
                self._blocked[i] = self._blocked[i] + 1 if slow[i] else 0
            out[i] = (2.0 * v / V_MAX - 1.0, phi / PHI_MAX)
            self._left[i] -= 1
            self.steps += 1
        return out
