"""Per-step measurements of driving style: footprint clearances to people and to obstacles.

``footprint_gaps`` gives, for every world, the distance between the robot's rectangular
footprint and (a) the nearest person's body, (b) the nearest static obstacle or wall, and (c) the
distance from the robot centre to the nearest person's body (what the comfort distance d_s is
measured against). All three are exact: a circle against the rectangle in the robot frame; two
convex polygons are closest at a vertex of one of them, so a box obstacle's gap is the smaller of
its corners' distances to the footprint and the footprint corners' distances to it; the room
walls are closest at a footprint corner. Overlap gives 0 (or a negative gap for a person).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from sesn.world.geometry import point_box_distance
from sesn.world.robot import FOOTPRINT_HALF

HX, HY = FOOTPRINT_HALF
"""Half extents of the footprint (along, across the heading), metres."""


@njit(cache=True, fastmath=False)
def _rect_point(lx: float, ly: float, hx: float, hy: float) -> float:
    qx = abs(lx) - hx
    qy = abs(ly) - hy
    qx = qx if qx > 0.0 else 0.0
    qy = qy if qy > 0.0 else 0.0
    return math.sqrt(qx * qx + qy * qy)


@njit(cache=True, fastmath=False)
def footprint_gaps(pose: np.ndarray, people_pos: np.ndarray, people_radius: np.ndarray,
                   room: np.ndarray, boxes: np.ndarray, circles: np.ndarray,
                   out_people: np.ndarray, out_static: np.ndarray,
                   out_centre_people: np.ndarray) -> None:
    """Fill out_people, out_static, out_centre_people (N,) for the worlds' poses (N, 3)."""
    n = pose.shape[0]
    for w in range(n):
        x, y, yaw = pose[w, 0], pose[w, 1], pose[w, 2]
        c, s = math.cos(yaw), math.sin(yaw)
        best_p = math.inf
        best_c = math.inf
        for j in range(people_pos.shape[1]):
            dx = people_pos[w, j, 0] - x
            dy = people_pos[w, j, 1] - y
            d = _rect_point(c * dx + s * dy, -s * dx + c * dy, HX, HY) - people_radius[j]
            best_p = min(best_p, d)
            best_c = min(best_c, math.sqrt(dx * dx + dy * dy) - people_radius[j])
        out_people[w] = best_p
        out_centre_people[w] = best_c
        best_s = math.inf
        for k in range(4):  # footprint corners: room walls and box obstacles
            sx = HX if k < 2 else -HX
            sy = HY if k % 2 == 0 else -HY
            px = x + c * sx - s * sy
            py = y + s * sx + c * sy
            d = min(px - room[0], room[2] - px, py - room[1], room[3] - py)
            best_s = min(best_s, d if d > 0.0 else 0.0)
            for b in range(boxes.shape[0]):
                best_s = min(best_s, point_box_distance(px, py, boxes[b]))
        for b in range(boxes.shape[0]):  # box corners against the footprint
            bx, by, bc, bs, bhx, bhy = (boxes[b, 0], boxes[b, 1], boxes[b, 2], boxes[b, 3],
                                        boxes[b, 4], boxes[b, 5])
            if math.hypot(bx - x, by - y) - boxes[b, 6] > best_s + HX + HY:
                continue
            for k in range(4):
                sx = bhx if k < 2 else -bhx
                sy = bhy if k % 2 == 0 else -bhy
                qx = bx + bc * sx - bs * sy - x
                qy = by + bs * sx + bc * sy - y
                best_s = min(best_s, _rect_point(c * qx + s * qy, -s * qx + c * qy, HX, HY))
        for j in range(circles.shape[0]):
            dx = circles[j, 0] - x
            dy = circles[j, 1] - y
            d = _rect_point(c * dx + s * dy, -s * dx + c * dy, HX, HY) - circles[j, 2]
            best_s = min(best_s, d if d > 0.0 else 0.0)
        out_static[w] = best_s
