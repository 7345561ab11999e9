"""2-D LiDAR: 180 beams over 360 degrees, 3.5 m range, a compiled kernel and a numpy reference.

Beam i points at angle ``-pi + i * 2 pi / N_BEAMS`` in the robot frame (counter-clockwise,
0 = straight ahead). A range is the distance from the robot centre to the first box, circle,
person or room wall along the beam, capped at ``LIDAR_RANGE``.

The compiled kernel (``scan_into``) culls by angle: for each obstacle it computes the angular
window that the obstacle's bounding circle covers as seen from the sensor and tests only the
beams inside that window; obstacles farther than the range plus their bounding radius are
skipped outright. The numpy reference (``scan_reference``) tests every beam against every
primitive, with boxes and walls as line segments, so it is an independent check.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from sesn.world.geometry import BOX_COLS, ray_box, ray_circle, ray_room

N_BEAMS = 180
"""Number of beams of one scan."""
LIDAR_RANGE = 3.5
"""Maximum range in metres; beams that hit nothing read this value."""
BEAM_STEP = 2.0 * math.pi / N_BEAMS
"""Angular spacing between neighbouring beams (2 degrees)."""
BEAM_ANGLES = -math.pi + BEAM_STEP * np.arange(N_BEAMS)
"""Beam angles in the robot frame, radians."""
_COS = np.cos(BEAM_ANGLES)
_SIN = np.sin(BEAM_ANGLES)


@njit(cache=True, fastmath=False)
def _window(x: float, y: float, yaw: float, cx: float, cy: float, rb: float,
            max_range: float) -> tuple[int, int]:
    """Beam index window [lo, hi] (may wrap, hi - lo < N) that a bounding circle can touch."""
    dx = cx - x
    dy = cy - y
    d2 = dx * dx + dy * dy
    reach = max_range + rb
    if d2 > reach * reach:  # beyond the range: no trigonometry needed
        return 0, -1
    d = math.sqrt(d2)
    if d <= rb:
        return 0, N_BEAMS - 1
    half = math.asin(rb / d)
    centre = math.atan2(dy, dx) - yaw + math.pi
    lo = int(math.ceil((centre - half) / BEAM_STEP - 1e-9))
    hi = int(math.floor((centre + half) / BEAM_STEP + 1e-9))
    if hi - lo >= N_BEAMS:
        return 0, N_BEAMS - 1
    return lo, hi


@njit(cache=True, fastmath=False)
def scan_into(
    out: np.ndarray,
    x: float,
    y: float,
    yaw: float,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    people_xy: np.ndarray,
    people_r: np.ndarray,
    max_range: float,
) -> None:
    """Write one scan from pose (x, y, yaw) into ``out`` (N_BEAMS,) (compiled, angle-culled)."""
    cy_ = math.cos(yaw)
    sy_ = math.sin(yaw)
    dxs = np.empty(N_BEAMS)
    dys = np.empty(N_BEAMS)
    for i in range(N_BEAMS):
        dxs[i] = cy_ * _COS[i] - sy_ * _SIN[i]
        dys[i] = sy_ * _COS[i] + cy_ * _SIN[i]
        t = ray_room(x, y, dxs[i], dys[i], room)
        out[i] = t if t < max_range else max_range
    for k in range(boxes.shape[0]):
        b = boxes[k]
        lo, hi = _window(x, y, yaw, b[0], b[1], b[6], max_range)
        for j in range(lo, hi + 1):
            i = j % N_BEAMS
            t = ray_box(x, y, dxs[i], dys[i], b)
            if t < out[i]:
                out[i] = t
    for k in range(circles.shape[0]):
        lo, hi = _window(x, y, yaw, circles[k, 0], circles[k, 1], circles[k, 2], max_range)
        for j in range(lo, hi + 1):
            i = j % N_BEAMS
            t = ray_circle(x, y, dxs[i], dys[i], circles[k, 0], circles[k, 1], circles[k, 2])
            if t < out[i]:
                out[i] = t
    for k in range(people_xy.shape[0]):
        px = people_xy[k, 0]
        py = people_xy[k, 1]
        lo, hi = _window(x, y, yaw, px, py, people_r[k], max_range)
        for j in range(lo, hi + 1):
            i = j % N_BEAMS
            t = ray_circle(x, y, dxs[i], dys[i], px, py, people_r[k])
            if t < out[i]:
                out[i] = t


@njit(cache=True, fastmath=False)
def scan_batch(
    poses: np.ndarray,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    people_xy: np.ndarray,
    people_r: np.ndarray,
    max_range: float,
) -> np.ndarray:
    """Scans (N, N_BEAMS) for N poses (N, 3) in N worlds that share static obstacles.

    ``people_xy`` is (N, P, 2): each world has its own people; ``people_r`` is (P,).
    """
    n = poses.shape[0]
    out = np.empty((n, N_BEAMS))
    for w in range(n):
        scan_into(out[w], poses[w, 0], poses[w, 1], poses[w, 2], room, boxes, circles,
                  people_xy[w], people_r, max_range)
    return out


@njit(cache=True, parallel=True, fastmath=False)
def scan_batch_parallel(
    poses: np.ndarray,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    people_xy: np.ndarray,
    people_r: np.ndarray,
    max_range: float,
) -> np.ndarray:
    """``scan_batch`` with the worlds spread over numba threads (prange)."""
    n = poses.shape[0]
    out = np.empty((n, N_BEAMS))
    for w in prange(n):
        scan_into(out[w], poses[w, 0], poses[w, 1], poses[w, 2], room, boxes, circles,
                  people_xy[w], people_r, max_range)
    return out


def scan(
    pose: tuple[float, float, float] | np.ndarray,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    people_xy: np.ndarray | None = None,
    people_r: np.ndarray | None = None,
    max_range: float = LIDAR_RANGE,
) -> np.ndarray:
    """One scan (N_BEAMS,) from the compiled kernel, for a single world."""
    out = np.empty(N_BEAMS)
    pxy = np.zeros((0, 2)) if people_xy is None else np.ascontiguousarray(people_xy, np.float64)
    pr = np.zeros(0) if people_r is None else np.ascontiguousarray(people_r, np.float64)
    scan_into(out, float(pose[0]), float(pose[1]), float(pose[2]),
              np.asarray(room, np.float64), _boxes(boxes), _circles(circles), pxy, pr, max_range)
    return out


def _boxes(boxes: np.ndarray) -> np.ndarray:
    arr = np.ascontiguousarray(boxes, dtype=np.float64)
    return arr.reshape(0, BOX_COLS) if arr.size == 0 else arr


def _circles(circles: np.ndarray) -> np.ndarray:
    arr = np.ascontiguousarray(circles, dtype=np.float64)
    return arr.reshape(0, 3) if arr.size == 0 else arr


# ----------------------------------------------------------------------------------------------
# numpy reference: brute force, boxes and walls as segments.


def _box_segments(boxes: np.ndarray) -> np.ndarray:
    """(4 * B, 4) segments [x0, y0, x1, y1] of the edges of packed boxes."""
    segs = []
    for b in np.asarray(boxes, np.float64).reshape(-1, BOX_COLS):
        cx, cy, c, s, hx, hy = b[:6]
        local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
        pts = local @ np.array([[c, s], [-s, c]]) + np.array([cx, cy])
        for i in range(4):
            segs.append([*pts[i], *pts[(i + 1) % 4]])
    return np.array(segs, dtype=np.float64).reshape(-1, 4)


def _room_segments(room: np.ndarray) -> np.ndarray:
    x0, y0, x1, y1 = (float(v) for v in room)
    return np.array([[x0, y0, x1, y0], [x1, y0, x1, y1], [x1, y1, x0, y1], [x0, y1, x0, y0]])


def scan_reference(
    pose: tuple[float, float, float] | np.ndarray,
    room: np.ndarray,
    boxes: np.ndarray,
    circles: np.ndarray,
    people_xy: np.ndarray | None = None,
    people_r: np.ndarray | None = None,
    max_range: float = LIDAR_RANGE,
) -> np.ndarray:
    """One scan by brute force in numpy (every beam against every segment and circle).

    Valid for a sensor outside every obstacle (the compiled kernel reads 0 inside one).
    """
    x, y, yaw = (float(v) for v in pose)
    ang = yaw + BEAM_ANGLES
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)  # (N, 2)
    ranges = np.full(N_BEAMS, float(max_range))
    segs = np.concatenate([_room_segments(room), _box_segments(boxes)])
    p = segs[:, :2]
    e = segs[:, 2:] - p  # (S, 2)
    q = p - np.array([x, y])  # (S, 2)
    # solve o + t d = p + u e  ->  t = cross(q, e) / cross(d, e), u = cross(q, d) / cross(d, e)
    denom = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]  # (N, S)
    cross_qe = q[:, 0] * e[:, 1] - q[:, 1] * e[:, 0]
    cross_qd = q[None, :, 0] * d[:, None, 1] - q[None, :, 1] * d[:, None, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = cross_qe[None, :] / denom
        u = cross_qd / denom
    ok = (np.abs(denom) > 1e-12) & (t >= 0) & (u >= -1e-12) & (u <= 1 + 1e-12)
    t = np.where(ok, t, np.inf)
    ranges = np.minimum(ranges, t.min(axis=1))
    circ = [np.asarray(circles, np.float64).reshape(-1, 3)]
    if people_xy is not None and people_r is not None and len(people_r):
        circ.append(np.column_stack([np.asarray(people_xy).reshape(-1, 2), people_r]))
    allc = np.concatenate(circ)
    if len(allc):
        f = np.array([x, y]) - allc[:, :2]  # (C, 2)
        b = d @ f.T  # (N, C)
        c = (f**2).sum(axis=1) - allc[:, 2] ** 2
        disc = b**2 - c[None, :]
        with np.errstate(invalid="ignore"):
            tc = -b - np.sqrt(np.where(disc >= -1e-9, np.maximum(disc, 0.0), np.nan))
        tc = np.where((disc >= -1e-9) & (tc >= 0), tc, np.inf)
        ranges = np.minimum(ranges, tc.min(axis=1))
    return ranges


def apply_noise(
    ranges: np.ndarray,
    rng: np.random.Generator,
    noise_std: float,
    dropout: float,
    max_range: float = LIDAR_RANGE,
) -> np.ndarray:
    """Add Gaussian range noise (std in m) and drop beams (probability) to max range; clipped."""
    out = ranges
    if noise_std > 0.0:
        out = out + rng.normal(0.0, noise_std, size=out.shape)
    if dropout > 0.0:
        out = np.where(rng.random(out.shape) < dropout, max_range, out)
    return np.clip(out, 0.0, max_range)
