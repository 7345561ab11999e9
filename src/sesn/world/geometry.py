"""2-D geometry primitives, compiled with numba: rays and distances against boxes and circles.

Packed layouts used by every compiled kernel:

* a box row is ``[cx, cy, cos(yaw), sin(yaw), hx, hy, bounding_radius]`` (``BOX_COLS`` = 7),
  an oriented rectangle with half extents hx, hy;
* a circle row is ``[cx, cy, radius]``;
* the room is ``[xmin, ymin, xmax, ymax]``: the robot and people live inside it.

Functions return ``math.inf`` for "no hit". All of them are pure.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

BOX_COLS = 7
"""Number of columns of a packed box row."""
_PARALLEL_EPS = 1e-12


def pack_box(cx: float, cy: float, yaw: float, length: float, width: float) -> np.ndarray:
    """Packed box row of an oriented rectangle of full size length x width centred at (cx, cy)."""
    hx, hy = 0.5 * length, 0.5 * width
    return np.array(
        [cx, cy, math.cos(yaw), math.sin(yaw), hx, hy, math.hypot(hx, hy)], dtype=np.float64
    )


@njit(cache=True, fastmath=False)
def ray_box(ox: float, oy: float, dx: float, dy: float, box: np.ndarray) -> float:
    """Distance along the unit ray o + t d to an oriented box (slab test); 0 inside."""
    rx = ox - box[0]
    ry = oy - box[1]
    c = box[2]
    s = box[3]
    lx = c * rx + s * ry
    ly = -s * rx + c * ry
    ldx = c * dx + s * dy
    ldy = -s * dx + c * dy
    tmin = -math.inf
    tmax = math.inf
    hx = box[4]
    hy = box[5]
    if abs(ldx) < _PARALLEL_EPS:
        if abs(lx) > hx:
            return math.inf
    else:
        t1 = (-hx - lx) / ldx
        t2 = (hx - lx) / ldx
        if t1 > t2:
            t1, t2 = t2, t1
        tmin = max(tmin, t1)
        tmax = min(tmax, t2)
    if abs(ldy) < _PARALLEL_EPS:
        if abs(ly) > hy:
            return math.inf
    else:
        t1 = (-hy - ly) / ldy
        t2 = (hy - ly) / ldy
        if t1 > t2:
            t1, t2 = t2, t1
        tmin = max(tmin, t1)
        tmax = min(tmax, t2)
    if tmin > tmax or tmax < 0.0:
        return math.inf
    return tmin if tmin > 0.0 else 0.0


@njit(cache=True, fastmath=False)
def ray_circle(ox: float, oy: float, dx: float, dy: float, cx: float, cy: float, r: float) -> float:
    """Distance along the unit ray to a circle; a tangent ray hits; 0 when the origin is inside."""
    fx = ox - cx
    fy = oy - cy
    c = fx * fx + fy * fy - r * r
    if c <= 0.0:
        return 0.0
    b = fx * dx + fy * dy
    if b > 0.0:
        return math.inf
    disc = b * b - c
    if disc < -1e-9:
        return math.inf
    t = -b - math.sqrt(max(disc, 0.0))
    return t if t >= 0.0 else math.inf


@njit(cache=True, fastmath=False)
def ray_room(ox: float, oy: float, dx: float, dy: float, room: np.ndarray) -> float:
    """Distance along the unit ray from inside the room to its boundary (0 when outside)."""
    if ox <= room[0] or ox >= room[2] or oy <= room[1] or oy >= room[3]:
        return 0.0
    t = math.inf
    if dx > _PARALLEL_EPS:
        t = min(t, (room[2] - ox) / dx)
    elif dx < -_PARALLEL_EPS:
        t = min(t, (room[0] - ox) / dx)
    if dy > _PARALLEL_EPS:
        t = min(t, (room[3] - oy) / dy)
    elif dy < -_PARALLEL_EPS:
        t = min(t, (room[1] - oy) / dy)
    return t


@njit(cache=True, fastmath=False)
def box_closest_point(px: float, py: float, box: np.ndarray) -> tuple[float, float, float]:
    """Closest point (qx, qy) of an oriented box to (px, py) and the distance (0 inside)."""
    rx = px - box[0]
    ry = py - box[1]
    c = box[2]
    s = box[3]
    lx = c * rx + s * ry
    ly = -s * rx + c * ry
    qx = min(max(lx, -box[4]), box[4])
    qy = min(max(ly, -box[5]), box[5])
    wx = box[0] + c * qx - s * qy
    wy = box[1] + s * qx + c * qy
    return wx, wy, math.hypot(lx - qx, ly - qy)


@njit(cache=True, fastmath=False)
def point_box_distance(px: float, py: float, box: np.ndarray) -> float:
    """Euclidean distance from a point to an oriented box (0 inside)."""
    rx = px - box[0]
    ry = py - box[1]
    lx = abs(box[2] * rx + box[3] * ry) - box[4]
    ly = abs(-box[3] * rx + box[2] * ry) - box[5]
    lx = lx if lx > 0.0 else 0.0
    ly = ly if ly > 0.0 else 0.0
    return math.sqrt(lx * lx + ly * ly)


@njit(cache=True, fastmath=False)
def point_room_distance(px: float, py: float, room: np.ndarray) -> float:
    """Distance from a point inside the room to the nearest wall (0 on or beyond a wall)."""
    d = min(px - room[0], room[2] - px, py - room[1], room[3] - py)
    return d if d > 0.0 else 0.0


@njit(cache=True, fastmath=False)
def point_in_polygon(px: float, py: float, verts: np.ndarray, start: int, stop: int) -> bool:
    """Even-odd test of (px, py) against the polygon verts[start:stop] (rows x, y)."""
    inside = False
    j = stop - 1
    for i in range(start, stop):
        xi = verts[i, 0]
        yi = verts[i, 1]
        xj = verts[j, 0]
        yj = verts[j, 1]
        if (yi > py) != (yj > py):
            xcross = xi + (py - yi) * (xj - xi) / (yj - yi)
            if px < xcross:
                inside = not inside
        j = i
    return inside


# ----------------------------------------------------------------------------------------------
# Analytic (uncompiled) overlap tests: the reference the FCL tests compare against, and what the
# map generator uses for placement.


def box_corners(cx: float, cy: float, yaw: float, hx: float, hy: float) -> np.ndarray:
    """The four corners (4, 2) of an oriented rectangle, counter-clockwise."""
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([cx, cy])


def boxes_overlap(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    """Separating-axis test of two oriented rectangles given as (cx, cy, yaw, hx, hy)."""
    ca = box_corners(*a)
    cb = box_corners(*b)
    for yaw in (a[2], b[2]):
        for axis in (np.array([math.cos(yaw), math.sin(yaw)]),
                     np.array([-math.sin(yaw), math.cos(yaw)])):
            pa = ca @ axis
            pb = cb @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def box_circle_overlap(box: tuple[float, ...], cx: float, cy: float, r: float) -> bool:
    """True when an oriented rectangle (cx, cy, yaw, hx, hy) and a disc intersect."""
    bx, by, yaw, hx, hy = box
    return float(point_box_distance(cx, cy, pack_box(bx, by, yaw, 2 * hx, 2 * hy))) <= r
