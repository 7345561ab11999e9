"""A scripted reference driver (not learned): grid planner + pursuit + LiDAR braking.

It certifies that a map is navigable in closed loop with moving people and measures what a
simple, non-learned controller achieves (``sesn bench sim --expert-episodes N`` prints its SR).
It uses privileged map knowledge for planning (the static obstacles) but only the LiDAR scan for
people, like the learned policy.

Planner: Dijkstra over an 8-connected grid (``resolution``) from the goal; cells closer than
``inflation`` to a static obstacle are blocked. Every cell stores its lowest-cost neighbour,
so following pointers from the robot's cell gives the planned path. Controller: aim at the
point ``lookahead`` cells ahead on that path, turn rate 2 x heading error, speed reduced with
the heading error, by the local speed limit and by the nearest LiDAR return in a +-40 degree
front sector (stop below ``stop_distance``).

``GeodesicTeacher`` uses the same controller on the geodesic goal field: the training teacher
whose actions the learner may imitate (``run.teacher_weight``) and that may drive a share of the
training episodes (``run.teacher_share``).
"""

from __future__ import annotations

import argparse
import heapq
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sesn.env import command_to_action
from sesn.metrics import EpisodeMetrics
from sesn.observation import LIDAR_RANGE, N_BEAMS, SCAN
from sesn.world.geodesic import GoalDistance, Reachability
from sesn.world.robot import CIRCUMRADIUS, PHI_MAX, V_MAX
from sesn.world.scenario import Scenario

_NEIGHBOURS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


class GridPlanner:
    """Cost-to-go field and descent pointers towards one goal on a scenario's static map."""

    def __init__(self, scenario: Scenario, goal: tuple[float, float], resolution: float = 0.2,
                 inflation: float = CIRCUMRADIUS + 0.2) -> None:
        self.res = resolution
        x0, y0, x1, y1 = scenario.bounds
        self.origin = (x0, y0)
        self.xs = np.arange(x0 + resolution / 2, x1, resolution)
        self.ys = np.arange(y0 + resolution / 2, y1, resolution)
        gx, gy = np.meshgrid(self.xs, self.ys)
        clearance = scenario.static_clearance(gx, gy)
        free = clearance >= inflation
        ny, nx = free.shape
        # a small extra cost near obstacles keeps the path off the inflation border
        penalty = np.clip(1.0 - (clearance - inflation) / 1.0, 0.0, 1.0)
        cost = np.full((ny, nx), np.inf)
        gi, gj = self.cell(goal[0], goal[1])
        cost[gi, gj] = 0.0
        heap = [(0.0, gi, gj)]
        while heap:
            c, i, j = heapq.heappop(heap)
            if c > cost[i, j]:
                continue
            for di, dj in _NEIGHBOURS:
                a, b = i + di, j + dj
                if 0 <= a < ny and 0 <= b < nx and free[a, b]:
                    nc = c + math.hypot(di, dj) * (1.0 + 2.0 * penalty[a, b])
                    if nc < cost[a, b]:
                        cost[a, b] = nc
                        heapq.heappush(heap, (nc, a, b))
        self.cost = cost
        nxt = np.arange(ny * nx).reshape(ny, nx)
        best = cost.copy()
        padded = np.pad(cost, 1, constant_values=np.inf)
        for di, dj in _NEIGHBOURS:
            shifted = padded[1 + di:1 + di + ny, 1 + dj:1 + dj + nx]
            better = shifted < best
            best = np.where(better, shifted, best)
            target = (np.arange(ny)[:, None] + di) * nx + (np.arange(nx)[None, :] + dj)
            nxt = np.where(better, target, nxt)
        self.next = nxt.ravel()
        self.reachable = np.isfinite(cost)

    def cell(self, x: float | np.ndarray, y: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Grid indices (row, column) of points, clipped to the grid."""
        j = np.clip(((np.asarray(x) - self.origin[0]) / self.res).astype(int), 0, len(self.xs) - 1)
        i = np.clip(((np.asarray(y) - self.origin[1]) / self.res).astype(int), 0, len(self.ys) - 1)
        return i, j

    def lookahead(self, x: np.ndarray, y: np.ndarray, steps: int) -> np.ndarray:
        """Points (N, 2) ``steps`` cells ahead along the planned path from each (x, y)."""
        i, j = self.cell(x, y)
        flat = i * len(self.xs) + j
        for _ in range(steps):
            flat = self.next[flat]
        return np.column_stack([self.xs[flat % len(self.xs)], self.ys[flat // len(self.xs)]])


FRONT_BEAMS = np.flatnonzero(np.abs(np.arange(N_BEAMS) - N_BEAMS // 2) <= 20)
"""Beams of the +-40 degree front sector that the pursuit brakes on."""


def pursue_command(pose: np.ndarray, target: np.ndarray, ranges: np.ndarray,
                   speed_limit: np.ndarray, stop_distance: float = 0.55,
                   slow_distance: float = 1.5,
                   turn_gain: np.ndarray | float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """Commands (v, phi), each (N,), that steer N robots (poses (N, 3)) at target points
    (N, 2): turn rate ``turn_gain`` x heading error, speed reduced with the heading error, by
    the local speed limit (N,) and by the nearest LiDAR return in metres (ranges
    (N, N_BEAMS)) ahead."""
    err = np.arctan2(target[:, 1] - pose[:, 1], target[:, 0] - pose[:, 0]) - pose[:, 2]
    err = (err + math.pi) % (2 * math.pi) - math.pi
    phi = np.clip(turn_gain * err, -PHI_MAX, PHI_MAX)
    front = ranges[:, FRONT_BEAMS].min(axis=1)
    brake = np.clip((front - stop_distance) / (slow_distance - stop_distance), 0.0, 1.0)
    v = V_MAX * np.clip(1.0 - np.abs(err) / 1.2, 0.0, 1.0) * brake
    v = np.minimum(v, 0.95 * speed_limit)
    return v, phi


def pursue(pose: np.ndarray, target: np.ndarray, ranges: np.ndarray, speed_limit: np.ndarray,
           stop_distance: float = 0.55, slow_distance: float = 1.5) -> np.ndarray:
    """``pursue_command`` as actions (N, 2) in [-1, 1]."""
    return command_to_action(*pursue_command(pose, target, ranges, speed_limit, stop_distance,
                                             slow_distance))


class ExpertDriver:
    """Actions for N robots from their poses, observations and local speed limits."""

    def __init__(self, planner: GridPlanner, goal: tuple[float, float], lookahead: int = 8,
                 stop_distance: float = 0.55, slow_distance: float = 1.5) -> None:
        self.planner = planner
        self.goal = np.asarray(goal, dtype=np.float64)
        self.lookahead = lookahead
        self.stop = stop_distance
        self.slow = slow_distance

    def act(self, pose: np.ndarray, obs: np.ndarray, speed_limit: np.ndarray) -> np.ndarray:
        """Actions (N, 2) in [-1, 1] for poses (N, 3), observations (N, D), limits (N,)."""
        target = self.planner.lookahead(pose[:, 0], pose[:, 1], self.lookahead)
        near = np.hypot(*(self.goal - pose[:, :2]).T) < self.lookahead * self.planner.res
        target[near] = self.goal
        return pursue(pose, target, obs[:, SCAN] * LIDAR_RANGE, speed_limit, self.stop,
                      self.slow)


def _segment_distance(px: np.ndarray, py: np.ndarray, people: np.ndarray,
                      horizon: float) -> np.ndarray:
    """Distances (A, P) from points (A,) to each person's next ``horizon`` seconds of walk,
    the segment from their position on along their velocity (people (P, 4): x, y, vx, vy)."""
    x0, y0 = people[:, 0], people[:, 1]
    dx, dy = people[:, 2] * horizon, people[:, 3] * horizon
    rx, ry = px[:, None] - x0[None, :], py[:, None] - y0[None, :]
    length2 = np.maximum(dx * dx + dy * dy, 1e-9)
    t = np.clip((rx * dx + ry * dy) / length2, 0.0, 1.0)
    return np.hypot(rx - t * dx, ry - t * dy)


def _along(ends: tuple[float, float], weight: np.ndarray) -> np.ndarray:
    """ends[0] at weight 0 to ends[1] at weight 1, linearly."""
    return ends[0] + (ends[1] - ends[0]) * weight


@dataclass(frozen=True)
class TeacherStyle:
    """How each world's preference w = (safety, efficiency, smoothness) shapes the teacher's
    driving (``run.teacher_style``). Each setting moves linearly with one weight, from its
    value at weight 0 to its value at weight 1, so the teacher's driving style is a function
    of w just as the learner's should be (see ``GeodesicTeacher``)."""

    people_clearance: tuple[float, float] = (0.6, 2.2)
    """Distance (m, centre to centre) the teacher keeps from people, by safety."""
    people_cost: float = 6.0
    """Cost per metre that a point to steer at falls short of ``people_clearance`` from a
    person's next ``lookahead`` seconds of walk."""
    lookahead: float = 1.5
    """Seconds of each person's walk (at their current velocity) the teacher keeps clear of."""
    speed: tuple[float, float] = (0.55, 1.05)
    """Top speed as a fraction of V_MAX (capped at 1), by efficiency plus smoothness, i.e. by
    1 - safety: smooth driving is a steady cruise, not a slow one (r_m costs changes of speed,
    not speed), and stop-and-go at low speed turns more per metre."""
    turn_gain: tuple[float, float] = (2.0, 0.6)
    """Turn rate (rad/s) per radian of heading error, by smoothness."""
    speed_up: tuple[float, float] = (0.15, 0.03)
    """Largest rise of the speed command per step (m/s; braking is never limited), by
    smoothness."""
    turn_change: tuple[float, float] = (0.6, 0.1)
    """Largest change of the turn-rate command per step (rad/s), by smoothness."""

    def settings(self, pref: np.ndarray) -> dict[str, np.ndarray]:
        """Each setting (N,) for preferences (N, 3)."""
        s, e, m = (np.asarray(pref, dtype=np.float64)[:, k] for k in range(3))
        return {"clearance": _along(self.people_clearance, s),
                "speed": np.minimum(_along(self.speed, e + m), 1.0) * V_MAX,
                "gain": _along(self.turn_gain, m), "speed_up": _along(self.speed_up, m),
                "turn_change": _along(self.turn_change, m)}


def _nearest_ahead(pose: np.ndarray, people: np.ndarray) -> float:
    """Distance from the robot (pose (3,)) to the nearest person within 60 degrees of its
    heading (inf when none)."""
    if not len(people):
        return math.inf
    rel = people[:, :2] - pose[:2]
    dist = np.hypot(rel[:, 0], rel[:, 1])
    ahead = rel[:, 0] * math.cos(pose[2]) + rel[:, 1] * math.sin(pose[2]) > 0.5 * dist
    return float(dist[ahead].min()) if ahead.any() else math.inf


class GeodesicTeacher:
    """The training teacher (``run.teacher_*``): privileged, map-aware actions for any world.

    It reads the field of shortest path lengths to the world's goal
    (``sesn.world.geodesic.GoalDistance``, the one geodesic progress already uses) and picks,
    among ``angles`` points ``radius`` metres around the robot, the one with the lowest path
    length plus ``clear_cost`` per metre of static clearance short of ``keep_clear`` (so it
    steers through the middle of a door, not along its post); then ``pursue`` drives at it.
    Without a ``style``, people are seen only through the LiDAR braking, like the
    ExpertDriver, and w changes nothing. With one (``TeacherStyle``), each world's w sets how
    far it keeps from people (in the choice of the point and in its speed near them), its top
    speed, and how sharply it turns and speeds up. The learned policy never sees the map or
    the people's positions: the teacher only labels the states the learner visits."""

    def __init__(self, radius: float = 1.0, angles: int = 24, keep_clear: float = 0.7,
                 clear_cost: float = 3.0, style: TeacherStyle | None = None) -> None:
        self.radius = radius
        theta = np.linspace(-math.pi, math.pi, angles, endpoint=False)
        self.offsets = radius * np.stack([np.cos(theta), np.sin(theta)], axis=1)
        self.keep_clear = keep_clear
        self.clear_cost = clear_cost
        self.style = style

    def target(self, reach: Reachability, field: GoalDistance, x: float, y: float,
               goal: np.ndarray, people: np.ndarray | None = None,
               clearance: float = 0.0) -> np.ndarray:
        """The point (2,) to steer at from (x, y): the goal itself once within ``radius``.
        With ``people`` (P, 4: x, y, vx, vy), points closer than ``clearance`` to where one
        walks next cost more."""
        if math.hypot(goal[0] - x, goal[1] - y) < self.radius:
            return np.asarray(goal, dtype=np.float64)
        px, py = x + self.offsets[:, 0], y + self.offsets[:, 1]
        short = np.maximum(self.keep_clear - reach.clearance_at(px, py), 0.0)
        score = field.at(px, py) + self.clear_cost * short
        if people is not None and len(people) and self.style is not None:
            d = _segment_distance(px, py, people, self.style.lookahead)
            score += self.style.people_cost * np.maximum(clearance - d.min(axis=1), 0.0)
        k = int(np.argmin(score))
        return np.array([px[k], py[k]])

    def act(self, reach: list[Reachability], fields: list[GoalDistance], goals: np.ndarray,
            pose: np.ndarray, ranges: np.ndarray, speed_limit: np.ndarray,
            people: list[np.ndarray] | None = None, pref: np.ndarray | None = None,
            command: np.ndarray | None = None) -> np.ndarray:
        """Actions (N, 2) for N worlds: their Reachability and goal field, goals (N, 2), poses
        (N, 3), LiDAR ranges in metres (N, N_BEAMS) and local speed limits (N,). A styled
        teacher also needs each world's people (P_i, 4: x, y, vx, vy), preference (N, 3) and
        current command (v, phi) (N, 2)."""
        if self.style is None:
            target = np.stack([self.target(r, f, pose[i, 0], pose[i, 1], goals[i])
                               for i, (r, f) in enumerate(zip(reach, fields, strict=True))])
            return pursue(pose, target, ranges, speed_limit)
        if people is None or pref is None or command is None:
            raise ValueError("a styled GeodesicTeacher needs people, pref and command")
        st = self.style.settings(pref)
        target = np.stack([self.target(r, f, pose[i, 0], pose[i, 1], goals[i], people[i],
                                       float(st["clearance"][i]))
                           for i, (r, f) in enumerate(zip(reach, fields, strict=True))])
        v, phi = pursue_command(pose, target, ranges, speed_limit, turn_gain=st["gain"])
        # slower towards people ahead, the more so the more w weighs safety (one behind or
        # beside is left by driving on)
        near = np.array([_nearest_ahead(pose[i], p) for i, p in enumerate(people)])
        v = np.minimum(v, V_MAX * np.clip((near - 0.5) / st["clearance"], 0.25, 1.0))
        v = np.minimum(v, st["speed"])
        v = np.minimum(v, command[:, 0] + st["speed_up"])
        phi = np.clip(phi, command[:, 1] - st["turn_change"], command[:, 1] + st["turn_change"])
        return command_to_action(v, phi)


def expert_rollouts(scenario: Scenario | str, episodes: int, num_envs: int = 16,
                    seed: int = 0) -> list[EpisodeMetrics]:
    """Run the expert for ``episodes`` episodes in a VectorFactoryNav; returns EpisodeMetrics."""
    from sesn.env import VectorFactoryNav

    venv = VectorFactoryNav(num_envs, scenario, seed=seed, record_trajectory=False)
    scn = venv.scenario
    driver = ExpertDriver(GridPlanner(scn, scn.goal), scn.goal)
    obs, _ = venv.reset()
    done: list[EpisodeMetrics] = []
    while len(done) < episodes:
        acts = driver.act(venv.world.pose, obs, venv.world.speed_limit)
        obs, _, _, _, info = venv.step(acts)
        done.extend(e for e in info["episodes"] if e is not None)
    return done[:episodes]


def teacher_suite(suite: str, episodes: int, lidar_range: float = 10.0,
                  teacher: GeodesicTeacher | None = None) -> dict[str, Any]:
    """``sesn.evaluation.suite_rows`` of the GeodesicTeacher on a suite (default w)."""
    from sesn.evaluation import suite_rows
    from sesn.preferences import DEFAULT_PREFERENCE
    from sesn.world.sim import WorldOptions
    from sesn.world.suites import load_suite

    driver = teacher or GeodesicTeacher()

    def act(obs: np.ndarray, venv: Any) -> np.ndarray:
        return venv.teacher_actions(driver)

    return suite_rows(act, load_suite(suite),
                      episodes, DEFAULT_PREFERENCE, seed=2024,
                      world_options=WorldOptions(lidar_range=lidar_range), privileged=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Score the training teacher (GeodesicTeacher, it reads the map) on a suite.")
    parser.add_argument("--suite", default="validation")
    parser.add_argument("--episodes", type=int, default=10, help="episodes per map")
    parser.add_argument("--lidar-range", type=float, default=10.0,
                        help="metres; the LiDAR it brakes on (factory-range: 10)")
    parser.add_argument("--style", action="store_true",
                        help="the styled teacher (TeacherStyle, run.teacher_style)")
    args = parser.parse_args(argv)
    teacher = GeodesicTeacher(style=TeacherStyle() if args.style else None)
    res = teacher_suite(args.suite, args.episodes, args.lidar_range, teacher)
    print(f"GeodesicTeacher{' (styled)' if args.style else ''} on suite {args.suite!r}, "
          f"{args.episodes} episodes per map, default w")
    print("| group | SR | CR | AT (s) | path ratio |")
    print("|---|---|---|---|---|")
    for row in [*res["groups"], res["mean"]]:
        print(f"| {row['group']} | {row['sr']:.0%} | {row['cr']:.0%} | {row['at']:.1f} | "
              f"{row['path_ratio']:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
