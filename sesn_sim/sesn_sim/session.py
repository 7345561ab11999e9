"""The sim node's logic without ROS: one ``sesn.env.FactoryNavEnv`` run as a stream of episodes.

``SimSession`` owns the environment, the episode seeds (drawn from one generator seeded by the
``seed`` parameter, so a seeded run is repeatable), the goal in force and the driven path. The
node converts messages and calls ``reset``, ``step``, ``set_goal``; every check happens before
any state changes, so a rejected request leaves the session as it was.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sesn.env import FactoryNavEnv, command_to_action
from sesn.goals import check_goal
from sesn.metrics import EpisodeMetrics
from sesn.preferences import DEFAULT_PREFERENCE, validate_preference
from sesn.world.lidar import LIDAR_RANGE
from sesn.world.robot import PHI_MAX, V_MAX
from sesn.world.scenario import Scenario, load_scenario
from sesn.world.sim import WorldOptions

PATH_KEEP = 2000
"""Poses of the current episode kept for the path marker."""


@dataclass(frozen=True)
class StepResult:
    """What one world step produced."""

    outcome: str
    """"running", "success", "collision" or "timeout"."""
    metrics: EpisodeMetrics | None
    """The finished episode's metrics (None while running)."""
    clipped: bool
    """Whether the command was outside the robot's limits and was clipped."""


def clip_to_limits(v: float, phi: float) -> tuple[float, float, bool]:
    """(v, phi) clipped to v in [0, V_MAX], |phi| <= PHI_MAX, and whether clipping happened."""
    cv, cphi = min(max(v, 0.0), V_MAX), min(max(phi, -PHI_MAX), PHI_MAX)
    return cv, cphi, (cv, cphi) != (v, phi)


class SimSession:
    """Episodes of one scenario; see the module docstring."""

    def __init__(self, scenario: str | Scenario = "difficult", seed: int = 0,
                 preference: Sequence[float] = DEFAULT_PREFERENCE,
                 lidar_range: float = LIDAR_RANGE) -> None:
        self.scenario = load_scenario(scenario)
        self.preference = validate_preference(preference)
        self.lidar_range = float(lidar_range)
        """The simulated LiDAR's maximum range, metres (a ValueError when not positive)."""
        self.env = FactoryNavEnv(self.scenario, preference=self.preference,
                                 world_options=WorldOptions(lidar_range=self.lidar_range))
        self.rng = np.random.default_rng(seed)
        self.goal: tuple[float, float] = tuple(self.scenario.goal)  # type: ignore[assignment]
        self.episode = -1
        self.seed: int | None = None
        self.obs = np.zeros(self.env.observation_space.shape, dtype=np.float32)
        self.path: list[tuple[float, float]] = []
        self.running = False

    # -- checks (no state change) ----------------------------------------------------------------
    def check_goal(self, goal: Sequence[float], scenario: Scenario | None = None
                   ) -> tuple[float, float]:
        """``sesn.goals.check_goal`` on this session's map (or ``scenario``): GoalError, a
        ValueError, naming the problem."""
        return check_goal(goal, scenario or self.scenario)

    # -- state changes ---------------------------------------------------------------------------
    def reset(self, scenario: str | None = None, seed: int | None = None,
              start: Sequence[float] | None = None, goal: Sequence[float] | None = None,
              replace: bool = False) -> None:
        """Start the next episode (all inputs are checked before anything changes).

        ``replace``: the current episode never started (no step): reuse its index.
        """
        scen = load_scenario(scenario) if scenario else self.scenario
        new_goal = self.check_goal(goal if goal is not None else scen.goal, scen)
        if start is not None:
            s = [float(x) for x in start]
            if len(s) != 3 or not all(math.isfinite(x) for x in s) or not scen.free_point(
                    s[0], s[1]):
                raise ValueError(f"start {s} is outside the map or too close to an obstacle")
        episode_seed = int(self.rng.integers(2**31)) if seed is None or seed < 0 else int(seed)
        options = {"scenario": scen, "goal": new_goal, "preference": self.preference,
                   "start": None if start is None else tuple(start)}
        self.obs, _ = self.env.reset(seed=episode_seed, options=options)
        self.scenario = scen
        self.goal = new_goal
        self.seed = episode_seed
        self.episode += 0 if replace and self.episode >= 0 else 1
        self.path = [self.position]
        self.running = True

    def set_goal(self, goal: Sequence[float]) -> tuple[float, float]:
        """Change the goal of the running episode, robot and people stay where they are."""
        g = self.check_goal(goal)
        self.env.set_goal(g)
        self.goal = g
        return g

    def set_preference(self, w: Sequence[float]) -> None:
        """The preference reported with the episode (the policy node is the one that uses it)."""
        self.preference = validate_preference(w)

    def step(self, v: float, phi: float) -> StepResult:
        """One world step with the command (v, phi) [m/s, rad/s], clipped to the limits."""
        if not (math.isfinite(v) and math.isfinite(phi)):
            raise ValueError(f"command (v={v}, phi={phi}) is not finite")
        if not self.running:
            raise RuntimeError("no episode is running")
        cv, cphi, clipped = clip_to_limits(float(v), float(phi))
        self.obs, _, terminated, truncated, info = self.env.step(command_to_action(cv, cphi))
        self.path.append(self.position)
        if len(self.path) > PATH_KEEP:
            del self.path[: len(self.path) - PATH_KEEP]
        metrics = info.get("episode")
        if terminated or truncated:
            self.running = False
            if metrics is not None:
                metrics.preference = self.preference.copy()
        return StepResult(info["outcome"], metrics, clipped)

    def current_metrics(self, outcome: str = "aborted") -> EpisodeMetrics:
        """Metrics of the running episode so far, labelled ``outcome`` (no state change)."""
        m = self.env.episode_so_far(outcome)
        m.preference = self.preference.copy()
        return m

    # -- views -----------------------------------------------------------------------------------
    @property
    def pose(self) -> tuple[float, float, float]:
        x, y, yaw = self.env.world.pose[0]
        return float(x), float(y), float(yaw)

    @property
    def position(self) -> tuple[float, float]:
        x, y, _ = self.pose
        return x, y

    @property
    def command(self) -> tuple[float, float]:
        """The last applied (clipped) command (v, phi)."""
        v, phi = self.env.world.cmd[0]
        return float(v), float(phi)

    @property
    def ranges(self) -> np.ndarray:
        """The observed LiDAR ranges (m) of the current step."""
        from sesn.env import SCAN

        return self.obs[SCAN].astype(np.float64) * self.lidar_range

    @property
    def people_state(self) -> np.ndarray:
        """(P, 5): x, y, vx, vy, radius of every walking person (what /people carries)."""
        w = self.env.world
        return np.column_stack([w.people_pos[0], w.people_vel[0], w.crowd.radius])

    @property
    def people(self) -> list[tuple[float, float, float]]:
        """(x, y, radius) of every walking person."""
        pos = self.env.world.people_pos[0]
        return [(float(pos[i, 0]), float(pos[i, 1]), p.radius)
                for i, p in enumerate(self.scenario.people)]
