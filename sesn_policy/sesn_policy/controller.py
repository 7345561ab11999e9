"""The policy node's logic without ROS: inputs in SI units in, a (v, phi) command out.

``Controller`` assembles the observation of ``sesn.env`` (``sesn.observation``: scan, scan
difference, goal in the robot frame, last applied command, preference, pose history, tracked
people) from what arrives on /scan, /odom, /goal_pose, /preference and /people, and asks a
``sesn.agents.Policy`` for the action. Every setter validates its input first and raises
``ValueError`` (``PreferenceError`` for w, ``GoalError`` for goals) without touching the state,
so a rejected message never corrupts it.
Goals are checked by the one shared validator, ``sesn.goals.check_goal``, against the map when
the controller has one.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from sesn import env as sesn_env
from sesn.agents.waypoints import WaypointPlanner
from sesn.goals import check_goal, goal_in_map
from sesn.observation import HISTORY_LAGS, LIDAR_RANGE, N_BEAMS, V_MAX, make_observation
from sesn.preferences import DEFAULT_PREFERENCE, validate_preference

if TYPE_CHECKING:
    from sesn.world.scenario import Scenario

TELEPORT_DISTANCE = 3.0 * V_MAX * 0.1
"""A pose jump larger than this between two odometry messages means a new episode began."""


class PolicyLike(Protocol):
    def act(self, obs: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class Pose2D:
    """Planar pose and the velocity the robot last applied (from /odom)."""

    x: float
    y: float
    yaw: float
    v: float
    phi: float


def check_ranges(ranges: Sequence[float] | np.ndarray, max_range: float = LIDAR_RANGE
                 ) -> np.ndarray:
    """Ranges (N_BEAMS,) in metres clipped to the policy's ``max_range``, +inf read as "no
    return" (``max_range``); else ValueError."""
    r = np.asarray(ranges, dtype=np.float64).reshape(-1)
    if r.shape[0] != N_BEAMS:
        raise ValueError(f"scan has {r.shape[0]} beams, expected {N_BEAMS}")
    if np.isnan(r).any():
        raise ValueError(f"scan has {int(np.isnan(r).sum())} NaN ranges")
    if (r < 0.0).any():
        raise ValueError(f"scan has negative ranges (min {float(r.min()):.3g})")
    return np.minimum(r, max_range)


def check_pose(pose: Pose2D) -> Pose2D:
    values = (pose.x, pose.y, pose.yaw, pose.v, pose.phi)
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"odometry has a non-finite value: {values}")
    return pose


def check_people(people: Sequence[Sequence[float]] | np.ndarray) -> np.ndarray:
    """Tracked people (P, 5): x, y, vx, vy (map frame, m and m/s) and radius (m), P >= 0;
    else ValueError."""
    p = np.asarray(people, dtype=np.float64)
    if p.size == 0:
        return np.zeros((0, 5))
    if p.ndim != 2 or p.shape[1] != 5:
        raise ValueError(f"people must be rows of (x, y, vx, vy, radius), got shape {p.shape}")
    if not np.isfinite(p).all():
        raise ValueError(f"people have {int((~np.isfinite(p)).sum())} non-finite values")
    if (p[:, 4] < 0.0).any():
        raise ValueError(f"a person has a negative radius ({float(p[:, 4].min()):.3g} m)")
    return p


def past_positions(positions: Sequence[tuple[float, float]]) -> np.ndarray | None:
    """(len(HISTORY_LAGS), 2) positions HISTORY_LAGS steps before the last of ``positions``
    (one per step of this episode, the start first); before a lag has passed, the start."""
    if not positions:
        return None
    last = len(positions) - 1
    return np.array([positions[max(last - lag, 0)] for lag in HISTORY_LAGS], dtype=np.float64)


def build_observation(ranges: np.ndarray, prev_ranges: np.ndarray | None, pose: Pose2D,
                      goal: tuple[float, float], w: np.ndarray,
                      positions: Sequence[tuple[float, float]] = (),
                      max_range: float = LIDAR_RANGE,
                      people: np.ndarray | None = None) -> np.ndarray:
    """The OBS_DIM float32 observation of sesn.env from SI inputs (``make_observation`` of
    ``sesn.observation``, which holds the layout); ``positions`` are the robot's positions at
    every step of this episode up to and including ``pose`` (empty: the first step);
    ``max_range`` is the LiDAR range the policy was trained with; ``people`` (P, 5) as
    ``check_people`` returns them (None: no tracker, PEOPLE zero)."""
    return make_observation(ranges, prev_ranges, pose.x, pose.y, pose.yaw, pose.v, pose.phi,
                            goal, w, max_range=max_range, past_xy=past_positions(positions),
                            people=None if people is None else people[:, :4],
                            people_radius=0.0 if people is None else people[:, 4])


class Controller:
    """State of the policy node: policy, preference, goal and the previous scan."""

    def __init__(self, policy: PolicyLike | None,
                 preference: Sequence[float] = DEFAULT_PREFERENCE,
                 scenario: Scenario | None = None) -> None:
        self.policy = policy
        self.preference = validate_preference(preference)
        self.scenario = scenario
        """The map goals are checked against; None: finiteness only."""
        self.goal: tuple[float, float] | None = None
        self.prev_ranges: np.ndarray | None = None
        self.last_pose: Pose2D | None = None
        self.positions: deque[tuple[float, float]] = deque(maxlen=max(HISTORY_LAGS) + 1)
        """The robot's position at each step of this episode (HISTORY), the latest last."""
        self.people: np.ndarray | None = None
        """The latest tracked people (P, 5) (``check_people``); None: none tracked."""
        self.planner: WaypointPlanner | None = None
        """The waypoint planner of a policy that has one (``Policy.waypoints``): its map of
        this episode's scans, made afresh when the goal changes or a new episode begins."""

    @property
    def uses_people(self) -> bool:
        """Whether the policy's networks read PEOPLE (False without a policy)."""
        return bool(getattr(self.policy, "uses_people", False))

    def set_people(self, people: Sequence[Sequence[float]] | np.ndarray | None) -> None:
        """Validate and set the tracked people (None: forget them, PEOPLE zero)."""
        self.people = None if people is None else check_people(people)

    def set_preference(self, w: Sequence[float]) -> bool:
        """Validate and set w; True when it differs from the one in force."""
        new = validate_preference(w)
        changed = not np.allclose(new, self.preference, atol=1e-6)
        self.preference = new
        return changed

    def set_goal(self, goal: Sequence[float], frame_id: str = "map",
                 pose: Pose2D | None = None) -> bool:
        """Validate and set the goal given in ``frame_id``; True when it differs from the one
        in force. Robot frames (base_link) are placed with ``pose``, the latest odometry."""
        gx, gy = check_goal(goal)
        robot = (pose.x, pose.y, pose.yaw) if pose is not None else None
        new = check_goal(goal_in_map(frame_id, gx, gy, robot), self.scenario)
        changed = self.goal is None or math.dist(new, self.goal) > 1e-6
        self.goal = new
        return changed

    @property
    def max_range(self) -> float:
        """The LiDAR range of the policy's observations (the paper's 3.5 m without a policy or
        for policies that do not say)."""
        return float(getattr(self.policy, "lidar_range", LIDAR_RANGE))

    def new_episode(self) -> None:
        """Forget the previous scan and the pose history: the next scan difference and
        HISTORY are zero (as after env.reset)."""
        self.prev_ranges = None
        self.positions.clear()
        if self.planner is not None:
            self.planner.reset(0)
        reset_rows = getattr(self.policy, "reset_rows", None)
        if callable(reset_rows):
            reset_rows()

    def command(self, ranges: Sequence[float] | np.ndarray, pose: Pose2D) -> tuple[float, float]:
        """(v, phi) for this step; (0, 0) without a goal or a policy. Raises on bad input."""
        r = check_ranges(ranges, self.max_range)
        check_pose(pose)
        if self.last_pose is not None and math.dist(
            (pose.x, pose.y), (self.last_pose.x, self.last_pose.y)
        ) > TELEPORT_DISTANCE:
            self.new_episode()
        prev = self.prev_ranges
        self.prev_ranges = r
        self.last_pose = pose
        self.positions.append((pose.x, pose.y))
        if self.goal is None or self.policy is None:
            return 0.0, 0.0
        obs = build_observation(r, prev, pose, self.goal, self.preference, self.positions,
                                self.max_range, self.people)
        obs = self._aim_at_waypoint(obs, pose)
        action = np.asarray(self.policy.act(obs), dtype=np.float64).reshape(-1)
        v, phi = sesn_env.action_to_command(np.clip(action, -1.0, 1.0))
        return float(v), float(phi)

    def _aim_at_waypoint(self, obs: np.ndarray, pose: Pose2D) -> np.ndarray:
        """``obs`` with its goal replaced by the waypoint, for a policy with waypoints (the
        evaluation's ``sesn.agents.waypoints``, fed by /odom); else ``obs`` as it is."""
        cfg = getattr(self.policy, "waypoints", None)
        if cfg is None or self.goal is None:
            self.planner = None
            return obs
        if (self.planner is None or self.planner.config != cfg
                or self.planner.lidar_range != self.max_range):
            self.planner = WaypointPlanner(1, cfg, self.max_range)
        return self.planner.steer(obs[None], np.array([[pose.x, pose.y, pose.yaw]]),
                                  np.array([self.goal]))[0]

    def clear_goal(self) -> None:
        """Hold no goal: every command is (0, 0) until the next goal (a cancelled navigation)."""
        self.goal = None
