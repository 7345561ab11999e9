"""Robot-footprint collisions with python-fcl, gated by a cheap conservative distance check.

Every world has an FCL broad-phase manager (``DynamicAABBTreeCollisionManager``) holding the
static obstacles, the room walls (four thick boxes just outside the bounds) and one cylinder per
walking person. The robot footprint is an FCL box (FOOTPRINT_LENGTH x FOOTPRINT_WIDTH), all
shapes extruded 1 m in z so the 3-D test is the 2-D one.

The gate: the footprint lies inside the circle of radius CIRCUMRADIUS about the robot centre,
so when the centre's distance to every obstacle surface is larger than CIRCUMRADIUS no contact
is possible. The compiled ``centre_clearance`` computes that distance exactly; only worlds that
fail it pay for the FCL query, and the people's FCL objects are moved to their current
positions right before that query (lazily), not every step.
"""

from __future__ import annotations

import math

import fcl
import numpy as np
from numba import njit

from sesn.world.geometry import point_box_distance, point_room_distance
from sesn.world.robot import FOOTPRINT_LENGTH, FOOTPRINT_WIDTH
from sesn.world.scenario import Scenario

EXTRUSION = 1.0
"""Height given to every 2-D shape in FCL, metres."""
WALL_THICKNESS = 1.0
"""Thickness of the FCL boxes that stand for the room walls (outside the bounds), metres."""


@njit(cache=True, fastmath=False)
def centre_clearance(x: float, y: float, room: np.ndarray, boxes: np.ndarray,
                     circles: np.ndarray, people_xy: np.ndarray, people_r: np.ndarray) -> float:
    """Exact distance from the point (x, y) to the nearest obstacle, wall or person surface."""
    best = point_room_distance(x, y, room)
    for k in range(boxes.shape[0]):
        b = boxes[k]
        if math.hypot(x - b[0], y - b[1]) - b[6] >= best:
            continue
        d = point_box_distance(x, y, b)
        if d < best:
            best = d
    for k in range(circles.shape[0]):
        d = math.hypot(x - circles[k, 0], y - circles[k, 1]) - circles[k, 2]
        if d < best:
            best = d
    for k in range(people_xy.shape[0]):
        d = math.hypot(x - people_xy[k, 0], y - people_xy[k, 1]) - people_r[k]
        if d < best:
            best = d
    return best if best > 0.0 else 0.0


def _transform(x: float, y: float, yaw: float) -> fcl.Transform:
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return fcl.Transform(rot, np.array([x, y, 0.0]))


class FootprintCollider:
    """One world's FCL scene: static obstacles, walls and people against the robot footprint."""

    def __init__(self, scenario: Scenario,
                 footprint: tuple[float, float] = (FOOTPRINT_LENGTH, FOOTPRINT_WIDTH)) -> None:
        self._static: list[fcl.CollisionObject] = []
        for o in scenario.obstacles:
            if o.shape == "box":
                geom = fcl.Box(o.length, o.width, EXTRUSION)
                self._static.append(fcl.CollisionObject(geom, _transform(o.x, o.y, o.yaw)))
            else:
                geom = fcl.Cylinder(o.radius, EXTRUSION)
                self._static.append(fcl.CollisionObject(geom, _transform(o.x, o.y, 0.0)))
        x0, y0, x1, y1 = scenario.bounds
        w, h, t = x1 - x0, y1 - y0, WALL_THICKNESS
        for cx, cy, lx, ly in ((0.5 * (x0 + x1), y0 - t / 2, w + 2 * t, t),
                               (0.5 * (x0 + x1), y1 + t / 2, w + 2 * t, t),
                               (x0 - t / 2, 0.5 * (y0 + y1), t, h + 2 * t),
                               (x1 + t / 2, 0.5 * (y0 + y1), t, h + 2 * t)):
            self._static.append(fcl.CollisionObject(fcl.Box(lx, ly, EXTRUSION),
                                                    _transform(cx, cy, 0.0)))
        self._people = [fcl.CollisionObject(fcl.Cylinder(p.radius, EXTRUSION),
                                            _transform(*p.route[0], 0.0))
                        for p in scenario.people]
        self.manager = fcl.DynamicAABBTreeCollisionManager()
        self.manager.registerObjects(self._static + self._people)
        self.manager.setup()
        self.robot = fcl.CollisionObject(fcl.Box(footprint[0], footprint[1], EXTRUSION),
                                         _transform(0.0, 0.0, 0.0))
        self.queries = 0
        """Number of exact FCL queries made so far (for the benchmark)."""

    def set_people(self, people_xy: np.ndarray) -> None:
        """Move the people's FCL objects to ``people_xy`` (P, 2) and refit the broad phase."""
        for obj, (x, y) in zip(self._people, people_xy, strict=True):
            obj.setTranslation(np.array([float(x), float(y), 0.0]))
        if self._people:
            self.manager.update()

    def collides(self, x: float, y: float, yaw: float,
                 people_xy: np.ndarray | None = None) -> bool:
        """True when the footprint at (x, y, yaw) touches anything (people moved first if given)."""
        if people_xy is not None:
            self.set_people(people_xy)
        self.robot.setTransform(_transform(x, y, yaw))
        self.queries += 1
        data = fcl.CollisionData(request=fcl.CollisionRequest())
        self.manager.collide(self.robot, data, fcl.defaultCollisionCallback)
        return bool(data.result.is_collision)
