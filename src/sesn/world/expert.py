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


def pursue(pose: np.ndarray, target: np.ndarray, ranges: np.ndarray, speed_limit: np.ndarray,
           stop_distance: float = 0.55, slow_distance: float = 1.5) -> np.ndarray:
    """Actions (N, 2) in [-1, 1] that steer N robots (poses (N, 3)) at target points (N, 2):
    turn rate 2 x heading error, speed reduced with the heading error, by the local speed
    limit (N,) and by the nearest LiDAR return in metres (ranges (N, N_BEAMS)) ahead."""
    err = np.arctan2(target[:, 1] - pose[:, 1], target[:, 0] - pose[:, 0]) - pose[:, 2]
    err = (err + math.pi) % (2 * math.pi) - math.pi
    phi = np.clip(2.0 * err, -PHI_MAX, PHI_MAX)
    front = ranges[:, FRONT_BEAMS].min(axis=1)
    brake = np.clip((front - stop_distance) / (slow_distance - stop_distance), 0.0, 1.0)
    v = V_MAX * np.clip(1.0 - np.abs(err) / 1.2, 0.0, 1.0) * brake
    v = np.minimum(v, 0.95 * speed_limit)
    return command_to_action(v, phi)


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


class GeodesicTeacher:
    """The training teacher (``run.teacher_*``): privileged, map-aware actions for any world.

    It reads the field of shortest path lengths to the world's goal
    (``sesn.world.geodesic.GoalDistance``, the one geodesic progress already uses) and picks,
    among ``angles`` points ``radius`` metres around the robot, the one with the lowest path
    length plus ``clear_cost`` per metre of static clearance short of ``keep_clear`` (so it
    steers through the middle of a door, not along its post); then ``pursue`` drives at it.
    People are seen only through the LiDAR braking, like the ExpertDriver. The learned policy
    never sees the map: the teacher only labels the states the learner visits."""

    def __init__(self, radius: float = 1.0, angles: int = 24, keep_clear: float = 0.7,
                 clear_cost: float = 3.0) -> None:
        self.radius = radius
        theta = np.linspace(-math.pi, math.pi, angles, endpoint=False)
        self.offsets = radius * np.stack([np.cos(theta), np.sin(theta)], axis=1)
        self.keep_clear = keep_clear
        self.clear_cost = clear_cost

    def target(self, reach: Reachability, field: GoalDistance, x: float, y: float,
               goal: np.ndarray) -> np.ndarray:
        """The point (2,) to steer at from (x, y): the goal itself once within ``radius``."""
        if math.hypot(goal[0] - x, goal[1] - y) < self.radius:
            return np.asarray(goal, dtype=np.float64)
        px, py = x + self.offsets[:, 0], y + self.offsets[:, 1]
        short = np.maximum(self.keep_clear - reach.clearance_at(px, py), 0.0)
        score = field.at(px, py) + self.clear_cost * short
        k = int(np.argmin(score))
        return np.array([px[k], py[k]])

    def act(self, reach: list[Reachability], fields: list[GoalDistance], goals: np.ndarray,
            pose: np.ndarray, ranges: np.ndarray, speed_limit: np.ndarray) -> np.ndarray:
        """Actions (N, 2) for N worlds: their Reachability and goal field, goals (N, 2), poses
        (N, 3), LiDAR ranges in metres (N, N_BEAMS) and local speed limits (N,)."""
        target = np.stack([self.target(r, f, pose[i, 0], pose[i, 1], goals[i])
                           for i, (r, f) in enumerate(zip(reach, fields, strict=True))])
        return pursue(pose, target, ranges, speed_limit)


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
    args = parser.parse_args(argv)
    res = teacher_suite(args.suite, args.episodes, args.lidar_range)
    print(f"GeodesicTeacher on suite {args.suite!r}, {args.episodes} episodes per map")
    print("| group | SR | CR | AT (s) | path ratio |")
    print("|---|---|---|---|---|")
    for row in [*res["groups"], res["mean"]]:
        print(f"| {row['group']} | {row['sr']:.0%} | {row['cr']:.0%} | {row['at']:.1f} | "
              f"{row['path_ratio']:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
