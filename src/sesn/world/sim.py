"""``BatchWorld``: N copies of one scenario stepped together (robot, people, LiDAR, collisions).

State lives in arrays with a leading world axis; one compiled call (``sesn.world.kernels``)
advances all worlds; FCL runs only for worlds whose robot centre is within the footprint's
circumradius of something (see ``sesn.world.collision``). No rewards, observations or episode
logic here: that is ``sesn.env``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sesn.world import kernels
from sesn.world.collision import FootprintCollider
from sesn.world.lidar import LIDAR_RANGE, N_BEAMS
from sesn.world.pedestrians import RouteTable, SocialForceParams, pack_crowd
from sesn.world.robot import CIRCUMRADIUS, DT, V_MAX, clip_command
from sesn.world.scenario import Scenario

PEOPLE_START_CLEARANCE = 2.0
"""People start at least this far from the robot's start position, metres."""


@dataclass(frozen=True)
class WorldOptions:
    """Options of the simulated world that are not part of a scenario file."""

    social_force: SocialForceParams = SocialForceParams()
    """Parameters of the pedestrian model."""
    lidar_range: float = LIDAR_RANGE
    """LiDAR maximum range, metres."""
    randomise_people: bool = True
    """Start each person at a random point of its route at every reset (else at its first
    waypoint)."""
    fcl_gate: bool = True
    """Skip the exact FCL query when the centre clearance exceeds the circumradius."""
    parallel: bool = False
    """Spread worlds over numba threads (prange). Off by default: on a shared 2-core machine
    a busy core stalls every parallel step (measured 30x slower under load, see docs/world.md);
    turn it on for large batches on idle cores."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lidar_range) and self.lidar_range > 0.0):
            raise ValueError(f"WorldOptions.lidar_range must be a positive number of metres, "
                             f"got {self.lidar_range!r}")


class BatchWorld:
    """N worlds of one scenario; ``step`` moves them all and fills ``scans``, ``collided``, ..."""

    def __init__(self, scenario: Scenario, num_worlds: int,
                 options: WorldOptions | None = None) -> None:
        if num_worlds < 1:
            raise ValueError(f"num_worlds must be at least 1, got {num_worlds}")
        self.scenario = scenario
        self.n = num_worlds
        self.options = options or WorldOptions()
        self.room = scenario.room_array()
        self.boxes = scenario.boxes_array()
        self.circles = scenario.circles_array()
        self.crowd = pack_crowd(scenario.people)
        self.sf_params = self.options.social_force.as_array()
        verts: list[tuple[float, float]] = []
        offsets = [0]
        for z in scenario.zones:
            verts.extend(z.polygon)
            offsets.append(len(verts))
        self.zone_verts = np.array(verts, dtype=np.float64).reshape(-1, 2)
        self.zone_offsets = np.array(offsets, dtype=np.int64)
        self.zone_vmax = np.array([z.v_max for z in scenario.zones], dtype=np.float64)
        p = self.crowd.size
        n = num_worlds
        self.pose = np.zeros((n, 3))
        """Robot poses (N, 3) x, y, yaw."""
        self.cmd = np.zeros((n, 2))
        """Last applied command (N, 2) v, phi."""
        self.people_pos = np.zeros((n, p, 2))
        """People positions (N, P, 2)."""
        self.people_vel = np.zeros((n, p, 2))
        """People velocities (N, P, 2)."""
        self.people_wp = np.zeros((n, p), dtype=np.int64)
        """Index of each person's current waypoint (N, P)."""
        self.people_dir = np.ones((n, p), dtype=np.int64)
        """Walking direction along back-and-forth routes (N, P), +1 or -1."""
        self.scans = np.full((n, N_BEAMS), self.options.lidar_range)
        """Noise-free ranges (N, N_BEAMS) at the current poses."""
        self.clearance = np.zeros(n)
        """Distance (N,) from each robot centre to the nearest surface."""
        self.speed_limit = np.full(n, V_MAX)
        """Speed limit (N,) where each robot is (zones, else V_MAX)."""
        self.collided = np.zeros(n, dtype=np.bool_)
        """Whether each footprint touches an obstacle, wall or person (FCL)."""
        self.colliders = [FootprintCollider(scenario) for _ in range(n)]
        self._routes = [RouteTable(p.route, p.loop) for p in scenario.people]
        self._parallel = self.options.parallel

    # -- resets -----------------------------------------------------------------------------------
    def reset_worlds(self, idx: np.ndarray | list[int], rngs: list[np.random.Generator],
                     starts: list[tuple[float, float, float]]) -> None:
        """Reset the worlds in idx: robot to its start, people to (random) route positions."""
        idx = np.asarray(idx, dtype=np.int64)
        for k, w in enumerate(idx):
            self.pose[w] = starts[k]
            self.cmd[w] = 0.0
            self._place_people(int(w), rngs[k])
        self._sense(idx)

    def _place_people(self, w: int, rng: np.random.Generator) -> None:
        sx, sy = self.pose[w, 0], self.pose[w, 1]
        placed: list[tuple[float, float, float]] = []
        for i, person in enumerate(self.scenario.people):
            table = self._routes[i]
            x, y, nxt, direction = table.at(0.0)
            for _ in range(50):
                u = rng.random() if self.options.randomise_people else 0.0
                x, y, nxt, direction = table.at(u)
                far = math.hypot(x - sx, y - sy) >= PEOPLE_START_CLEARANCE
                apart = all(math.hypot(x - a, y - b) >= person.radius + r + 0.1
                            for a, b, r in placed)
                if (far and apart) or not self.options.randomise_people:
                    break
            placed.append((x, y, person.radius))
            tx, ty = person.route[nxt]
            d = math.hypot(tx - x, ty - y)
            self.people_pos[w, i] = (x, y)
            self.people_vel[w, i] = ((tx - x) / d * person.speed, (ty - y) / d * person.speed) \
                if d > 1e-9 else (0.0, 0.0)
            self.people_wp[w, i] = nxt
            self.people_dir[w, i] = direction

    # -- stepping ---------------------------------------------------------------------------------
    def step(self, v: np.ndarray, phi: np.ndarray) -> None:
        """Apply commands (clipped to the robot limits) to all worlds for one DT."""
        cv, cphi = clip_command(np.asarray(v, np.float64), np.asarray(phi, np.float64))
        self.cmd[:, 0] = cv
        self.cmd[:, 1] = cphi
        fn = kernels.step_parallel if self._parallel else kernels.step_serial
        c = self.crowd
        fn(self.pose, self.cmd, self.people_pos, self.people_vel, self.people_wp,
           self.people_dir, c.route_points, c.route_offsets, c.loop, c.speed, c.radius,
           c.reactive, self.room, self.boxes, self.circles, self.sf_params, DT,
           self.zone_verts, self.zone_offsets, self.zone_vmax, V_MAX, self.options.lidar_range,
           self.scans, self.clearance, self.speed_limit)
        self._check_collisions(np.arange(self.n))

    def _sense(self, idx: np.ndarray) -> None:
        kernels.sense_some(idx, self.pose, self.people_pos, self.crowd.radius, self.room,
                           self.boxes, self.circles, self.zone_verts, self.zone_offsets,
                           self.zone_vmax, V_MAX, self.options.lidar_range, self.scans,
                           self.clearance, self.speed_limit)
        self._check_collisions(idx)

    def _check_collisions(self, idx: np.ndarray) -> None:
        self.collided[idx] = False
        if self.options.fcl_gate:
            idx = idx[self.clearance[idx] <= CIRCUMRADIUS + 1e-9]
        for w in idx:
            x, y, yaw = self.pose[w]
            self.collided[w] = self.colliders[w].collides(x, y, yaw, self.people_pos[w])

    @property
    def fcl_queries(self) -> int:
        """Total number of exact FCL queries made by all worlds."""
        return sum(c.queries for c in self.colliders)
