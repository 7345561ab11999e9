"""Walking people: a social-force model (Helbing and Molnar 1995) with hard obstacle constraints.

Each person i accelerates towards its current waypoint at its preferred speed and is pushed
away from other people, from static obstacles and walls and (``reactive`` people only) from the
robot:

    dv_i/dt = (v0_i e_i - v_i) / tau                                     (driving term)
            + sum_j A_p exp((r_i + r_j - d_ij) / B_p) n_ij w(phi_ij)      (people)
            + sum_k A_o exp((r_i - d_ik) / B_o) n_ik                      (obstacles, walls)
            + A_r exp((r_i + R_robot - d_ir) / B_r) n_ir w(phi_ir)        (robot, reactive only)

with n the unit vector from the other body to person i, w(phi) = lam + (1 - lam)(1 + cos phi)/2
the anisotropy (people react more to what is in front of them) and a small sideways component
``side`` of the people and robot terms that makes both parties pass on their right, which breaks
head-on deadlocks. The speed is capped at ``speed_cap`` times the preferred speed.

Hard constraint: after the explicit Euler step, a person that would overlap a static obstacle or
wall is pushed out along the contact normal; if it still overlaps something it stays where it
was (its old position was free), so no person ever walks through a wall or a shelf. People do
not hard-block each other or the robot (their forces keep them apart); the robot detects
contact with a person as a collision.

Waypoints: a person switches to its next waypoint within ``waypoint_tolerance`` of the current
one; a ``loop`` route wraps around, any other route is walked back and forth.
Everything is deterministic: the update is a fixed sequence of float operations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit

from sesn.world.geometry import box_closest_point
from sesn.world.scenario import Person


@dataclass(frozen=True)
class SocialForceParams:
    """Parameters of the social-force model (SI units)."""

    tau: float = 0.5
    """Relaxation time of the driving term, s."""
    a_people: float = 2.0
    """Strength of person-person repulsion, m/s^2."""
    b_people: float = 0.3
    """Range of person-person repulsion, m."""
    a_obstacle: float = 4.0
    """Strength of obstacle and wall repulsion, m/s^2."""
    b_obstacle: float = 0.15
    """Range of obstacle and wall repulsion, m."""
    a_robot: float = 3.0
    """Strength of the robot's repulsion on reactive people, m/s^2."""
    b_robot: float = 0.4
    """Range of the robot's repulsion, m."""
    robot_radius: float = 0.32
    """Radius the people give the robot (its footprint circumradius), m."""
    anisotropy: float = 0.4
    """lam: weight of interactions behind a person relative to those in front (0..1)."""
    side: float = 0.3
    """Sideways (pass-on-the-right) share of people and robot repulsion."""
    cutoff: float = 3.0
    """Interactions with people and the robot farther than this are ignored, m."""
    obstacle_cutoff: float = 1.0
    """Obstacles and walls farther than this exert no force, m (exp(-5) of the contact value
    with the defaults)."""
    speed_cap: float = 1.3
    """Largest speed as a multiple of the preferred speed."""
    waypoint_tolerance: float = 0.4
    """Distance at which a waypoint counts as reached, m."""

    def __post_init__(self) -> None:
        for name in ("tau", "b_people", "b_obstacle", "b_robot", "cutoff", "speed_cap",
                     "waypoint_tolerance", "obstacle_cutoff"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"SocialForceParams.{name} must be positive, got {value!r}")
        for name in ("a_people", "a_obstacle", "a_robot", "robot_radius", "side"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"SocialForceParams.{name} must not be negative, got {value!r}")
        if not 0.0 <= self.anisotropy <= 1.0:
            raise ValueError(f"SocialForceParams.anisotropy must be in [0, 1], got "
                             f"{self.anisotropy!r}")

    def as_array(self) -> np.ndarray:
        """The parameters packed for the compiled kernel (order of the fields)."""
        return np.array([self.tau, self.a_people, self.b_people, self.a_obstacle,
                         self.b_obstacle, self.a_robot, self.b_robot, self.robot_radius,
                         self.anisotropy, self.side, self.cutoff, self.speed_cap,
                         self.waypoint_tolerance, self.obstacle_cutoff], dtype=np.float64)


@dataclass(frozen=True)
class Crowd:
    """The static description of a scenario's people, packed for the compiled kernel."""

    route_points: np.ndarray
    """All waypoints (W, 2), route after route."""
    route_offsets: np.ndarray
    """Start index of each person's route in route_points, plus the end (P + 1,), int64."""
    loop: np.ndarray
    """(P,) bool: route is a closed loop (else back and forth)."""
    speed: np.ndarray
    """(P,) preferred speeds, m/s."""
    radius: np.ndarray
    """(P,) body radii, m."""
    reactive: np.ndarray
    """(P,) bool: the person avoids the robot."""

    @property
    def size(self) -> int:
        """Number of people."""
        return int(self.speed.shape[0])


@njit(cache=True, fastmath=False)
def _obstacle_push(px: float, py: float, room: np.ndarray, boxes: np.ndarray,
                   circles: np.ndarray, cutoff: float) -> tuple[float, float, float]:
    """Nearest obstacle surface to (px, py): (distance, normal x, normal y).

    The normal points from the surface to the point (zero when the point is inside a box).
    """
    best = math.inf
    nx = 0.0
    ny = 0.0
    # room walls
    d = px - room[0]
    if d < best:
        best, nx, ny = d, 1.0, 0.0
    d = room[2] - px
    if d < best:
        best, nx, ny = d, -1.0, 0.0
    d = py - room[1]
    if d < best:
        best, nx, ny = d, 0.0, 1.0
    d = room[3] - py
    if d < best:
        best, nx, ny = d, 0.0, -1.0
    for k in range(boxes.shape[0]):
        b = boxes[k]
        if math.hypot(px - b[0], py - b[1]) - b[6] > min(best, cutoff):
            continue
        qx, qy, d = box_closest_point(px, py, b)
        if d < best:
            if d > 1e-12:
                best, nx, ny = d, (px - qx) / d, (py - qy) / d
            else:
                best, nx, ny = 0.0, 0.0, 0.0
    for k in range(circles.shape[0]):
        dc = math.hypot(px - circles[k, 0], py - circles[k, 1])
        d = dc - circles[k, 2]
        if d < best:
            if dc > 1e-12:
                best, nx, ny = d, (px - circles[k, 0]) / dc, (py - circles[k, 1]) / dc
            else:
                best, nx, ny = d, 1.0, 0.0
    return best, nx, ny


@njit(cache=True, fastmath=False)
def _obstacle_force(px: float, py: float, r: float, room: np.ndarray, boxes: np.ndarray,
                    circles: np.ndarray, a: float, b: float,
                    cutoff: float) -> tuple[float, float, float]:
    """Sum of exponential repulsions of obstacles and walls within the cutoff, and a lower
    bound of the distance to the nearest surface (exact when it is below the cutoff)."""
    fx = 0.0
    fy = 0.0
    nearest = cutoff
    for d, nx, ny in ((px - room[0], 1.0, 0.0), (room[2] - px, -1.0, 0.0),
                      (py - room[1], 0.0, 1.0), (room[3] - py, 0.0, -1.0)):
        if d < cutoff:
            nearest = min(nearest, d)
            m = a * math.exp((r - d) / b)
            fx += m * nx
            fy += m * ny
    for k in range(boxes.shape[0]):
        bx = boxes[k]
        dx = px - bx[0]
        dy = py - bx[1]
        reach = cutoff + bx[6]
        if dx * dx + dy * dy > reach * reach:
            continue
        qx, qy, d = box_closest_point(px, py, bx)
        if d < cutoff:
            nearest = min(nearest, d)
            if d > 1e-12:
                m = a * math.exp((r - d) / b)
                fx += m * (px - qx) / d
                fy += m * (py - qy) / d
    for k in range(circles.shape[0]):
        dx = px - circles[k, 0]
        dy = py - circles[k, 1]
        reach = cutoff + circles[k, 2]
        d2 = dx * dx + dy * dy
        if d2 > reach * reach:
            continue
        dc = math.sqrt(d2)
        d = dc - circles[k, 2]
        if d < cutoff:
            nearest = min(nearest, max(d, 0.0))
            if dc > 1e-12:
                m = a * math.exp((r - d) / b)
                fx += m * dx / dc
                fy += m * dy / dc
    return fx, fy, nearest


@njit(cache=True, fastmath=False)
def _overlaps_static(px: float, py: float, r: float, room: np.ndarray, boxes: np.ndarray,
                     circles: np.ndarray) -> bool:
    """True when a disc of radius r at (px, py) overlaps a wall or static obstacle."""
    if px - r < room[0] or px + r > room[2] or py - r < room[1] or py + r > room[3]:
        return True
    for k in range(boxes.shape[0]):
        b = boxes[k]
        if math.hypot(px - b[0], py - b[1]) - b[6] >= r:
            continue
        if box_closest_point(px, py, b)[2] < r:
            return True
    for k in range(circles.shape[0]):
        if math.hypot(px - circles[k, 0], py - circles[k, 1]) < circles[k, 2] + r:
            return True
    return False


@njit(cache=True, fastmath=False)
def step_people(
    pos: np.ndarray,
    vel: np.ndarray,
    wp: np.ndarray,
    wdir: np.ndarray,
    route_points: np.ndarray,
    route_offsets: np.ndarray,
    loop: np.ndarray,
    speed: np.ndarray,
    radius: np.ndarray,
    reactive: np.ndarray,
    robot_x: float,
    robot_y: float,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    params: np.ndarray,
    dt: float,
) -> None:
    """Advance one world's people by dt in place (pos, vel (P, 2); wp, wdir (P,) int64)."""
    tau = params[0]
    a_p = params[1]
    b_p = params[2]
    a_o = params[3]
    b_o = params[4]
    a_r = params[5]
    b_r = params[6]
    r_robot = params[7]
    lam = params[8]
    side = params[9]
    cutoff = params[10]
    cap = params[11]
    tol = params[12]
    ocut = params[13]
    n = pos.shape[0]
    acc = np.zeros((n, 2))
    clear = np.empty(n)
    cut2 = cutoff * cutoff
    for i in range(n):
        px = pos[i, 0]
        py = pos[i, 1]
        start = route_offsets[i]
        count = route_offsets[i + 1] - start
        tx = route_points[start + wp[i], 0]
        ty = route_points[start + wp[i], 1]
        dist = math.hypot(tx - px, ty - py)
        if dist < tol:
            if loop[i]:
                wp[i] = (wp[i] + 1) % count
            else:
                if wp[i] + wdir[i] < 0 or wp[i] + wdir[i] >= count:
                    wdir[i] = -wdir[i]
                wp[i] = wp[i] + wdir[i]
            tx = route_points[start + wp[i], 0]
            ty = route_points[start + wp[i], 1]
            dist = math.hypot(tx - px, ty - py)
        ex = (tx - px) / dist if dist > 1e-9 else 0.0
        ey = (ty - py) / dist if dist > 1e-9 else 0.0
        fx = (speed[i] * ex - vel[i, 0]) / tau
        fy = (speed[i] * ey - vel[i, 1]) / tau
        for j in range(n):
            if j == i:
                continue
            dx = px - pos[j, 0]
            dy = py - pos[j, 1]
            d2 = dx * dx + dy * dy
            if d2 > cut2 or d2 < 1e-18:
                continue
            d = math.sqrt(d2)
            nx = dx / d
            ny = dy / d
            w = lam + (1.0 - lam) * 0.5 * (1.0 - (nx * ex + ny * ey))
            m = a_p * math.exp((radius[i] + radius[j] - d) / b_p) * w
            # sideways: to the person's right of its walking direction (ey, -ex)
            fx += m * (nx + side * ey)
            fy += m * (ny - side * ex)
        if reactive[i]:
            dx = px - robot_x
            dy = py - robot_y
            d = math.hypot(dx, dy)
            if cutoff > d > 1e-9:
                nx = dx / d
                ny = dy / d
                w = lam + (1.0 - lam) * 0.5 * (1.0 - (nx * ex + ny * ey))
                m = a_r * math.exp((radius[i] + r_robot - d) / b_r) * w
                fx += m * (nx + side * ey)
                fy += m * (ny - side * ex)
        ox, oy, clear[i] = _obstacle_force(px, py, radius[i], room, boxes, circles, a_o, b_o,
                                           ocut)
        acc[i, 0] = fx + ox
        acc[i, 1] = fy + oy
    for i in range(n):
        vx = vel[i, 0] + acc[i, 0] * dt
        vy = vel[i, 1] + acc[i, 1] * dt
        s = math.hypot(vx, vy)
        vmax = cap * speed[i]
        if s > vmax:
            vx *= vmax / s
            vy *= vmax / s
        nxp = pos[i, 0] + vx * dt
        nyp = pos[i, 1] + vy * dt
        r = radius[i]
        # the step moves the person by |v| dt, so it cannot reach an obstacle that is farther
        if clear[i] - math.hypot(vx, vy) * dt <= r and _overlaps_static(nxp, nyp, r, room,
                                                                         boxes, circles):
            d, nx, ny = _obstacle_push(nxp, nyp, room, boxes, circles, cutoff)
            if d < r and (nx != 0.0 or ny != 0.0):
                push = r - d + 1e-4
                nxp += nx * push
                nyp += ny * push
                vn = vx * nx + vy * ny
                if vn < 0.0:  # remove the velocity component into the obstacle
                    vx -= vn * nx
                    vy -= vn * ny
            if _overlaps_static(nxp, nyp, r, room, boxes, circles):
                nxp = pos[i, 0]
                nyp = pos[i, 1]
                vx = 0.0
                vy = 0.0
        pos[i, 0] = nxp
        pos[i, 1] = nyp
        vel[i, 0] = vx
        vel[i, 1] = vy


def pack_crowd(people: Sequence[Person]) -> Crowd:
    """Pack a scenario's ``Person`` tuple into arrays for the kernel."""
    pts: list[tuple[float, float]] = []
    offsets = [0]
    for p in people:
        pts.extend(p.route)
        offsets.append(len(pts))
    return Crowd(
        route_points=np.array(pts, dtype=np.float64).reshape(-1, 2),
        route_offsets=np.array(offsets, dtype=np.int64),
        loop=np.array([p.loop for p in people], dtype=np.bool_),
        speed=np.array([p.speed for p in people], dtype=np.float64),
        radius=np.array([p.radius for p in people], dtype=np.float64),
        reactive=np.array([p.behaviour == "reactive" for p in people], dtype=np.bool_),
    )


class RouteTable:
    """A route unrolled for lookups by arc length (a back-and-forth route goes out and back)."""

    def __init__(self, route: Sequence[tuple[float, float]] | np.ndarray, loop: bool) -> None:
        pts = np.asarray(route, dtype=np.float64)
        n = len(pts)
        self.loop = loop
        self.n = n
        self.idx = list(range(n)) + ([0] if loop else list(range(n - 2, -1, -1)))
        self.seq = pts[self.idx]
        self.seg = np.hypot(*(self.seq[1:] - self.seq[:-1]).T)
        self.cum = np.cumsum(self.seg)
        self.total = float(self.cum[-1])

    def at(self, u: float) -> tuple[float, float, int, int]:
        """Position at fraction u of the (unrolled) length, next waypoint, direction (+1/-1)."""
        s = (u % 1.0) * self.total
        k = min(int(np.searchsorted(self.cum, s, side="right")), len(self.seg) - 1)
        s0 = float(self.cum[k - 1]) if k > 0 else 0.0
        f = 0.0 if self.seg[k] <= 0 else (s - s0) / float(self.seg[k])
        x = float(self.seq[k, 0] + f * (self.seq[k + 1, 0] - self.seq[k, 0]))
        y = float(self.seq[k, 1] + f * (self.seq[k + 1, 1] - self.seq[k, 1]))
        direction = 1 if self.loop or k < self.n - 1 else -1
        return x, y, int(self.idx[k + 1]), direction


def route_point_at(route: np.ndarray, loop: bool, u: float) -> tuple[float, float, int, int]:
    """Position at fraction u in [0, 1) of a route's length, the next waypoint and direction.

    A back-and-forth route is unrolled (out and back) so u covers both directions.
    Returns (x, y, next waypoint index, direction +1/-1).
    """
    return RouteTable(route, loop).at(u)
