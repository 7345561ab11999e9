"""The fused compiled step over a batch of worlds: kinematics, people, LiDAR, clearance, zones.

This is orchestration only; the algorithms live in robot, pedestrians, lidar, collision and
geometry. One call advances every world of the batch, so Python pays one dispatch per batch
step instead of one per world and per component. ``parallel`` variants spread worlds over the
CPU cores with numba's ``prange``; ``serial`` variants are for small batches and timing.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from sesn.world.collision import centre_clearance
from sesn.world.geometry import point_in_polygon
from sesn.world.lidar import scan_into
from sesn.world.pedestrians import step_people


@njit(cache=True, fastmath=False)
def zone_limit(x: float, y: float, verts: np.ndarray, offsets: np.ndarray, vmax: np.ndarray,
               default: float) -> float:
    """Speed limit at (x, y): the lowest v_max of the zones containing the point, else default."""
    limit = default
    for z in range(vmax.shape[0]):
        if vmax[z] < limit and point_in_polygon(x, y, verts, offsets[z], offsets[z + 1]):
            limit = vmax[z]
    return limit


@njit(cache=True, fastmath=False)
def _sense(w: int, pose: np.ndarray, ppos: np.ndarray, prad: np.ndarray, room: np.ndarray,
           boxes: np.ndarray, circles: np.ndarray, zverts: np.ndarray, zoff: np.ndarray,
           zvmax: np.ndarray, vdefault: float, max_range: float, scans: np.ndarray,
           clear: np.ndarray, vlim: np.ndarray) -> None:
    x = pose[w, 0]
    y = pose[w, 1]
    scan_into(scans[w], x, y, pose[w, 2], room, boxes, circles, ppos[w], prad, max_range)
    clear[w] = centre_clearance(x, y, room, boxes, circles, ppos[w], prad)
    vlim[w] = zone_limit(x, y, zverts, zoff, zvmax, vdefault)


@njit(cache=True, fastmath=False)
def _advance(w: int, pose: np.ndarray, cmd: np.ndarray, ppos: np.ndarray, pvel: np.ndarray,
             pwp: np.ndarray, pdir: np.ndarray, rpts: np.ndarray, roff: np.ndarray,
             rloop: np.ndarray, pspeed: np.ndarray, prad: np.ndarray, preact: np.ndarray,
             room: np.ndarray, boxes: np.ndarray, circles: np.ndarray, sfp: np.ndarray,
             dt: float) -> None:
    v = cmd[w, 0]
    phi = cmd[w, 1]
    mid = pose[w, 2] + 0.5 * phi * dt
    pose[w, 0] += v * dt * math.cos(mid)
    pose[w, 1] += v * dt * math.sin(mid)
    yaw = pose[w, 2] + phi * dt
    pose[w, 2] = (yaw + math.pi) % (2.0 * math.pi) - math.pi
    if ppos.shape[1] > 0:
        step_people(ppos[w], pvel[w], pwp[w], pdir[w], rpts, roff, rloop, pspeed, prad, preact,
                    pose[w, 0], pose[w, 1], room, boxes, circles, sfp, dt)


@njit(cache=True, parallel=True, fastmath=False)
def step_parallel(pose, cmd, ppos, pvel, pwp, pdir, rpts, roff, rloop, pspeed, prad,
                  preact, room, boxes, circles, sfp, dt, zverts, zoff, zvmax, vdefault,
                  max_range, scans, clear, vlim):
    """Advance and sense every world (prange over worlds)."""
    for w in prange(pose.shape[0]):
        _advance(w, pose, cmd, ppos, pvel, pwp, pdir, rpts, roff, rloop, pspeed, prad, preact,
                 room, boxes, circles, sfp, dt)
        _sense(w, pose, ppos, prad, room, boxes, circles, zverts, zoff, zvmax, vdefault,
               max_range, scans, clear, vlim)


@njit(cache=True, fastmath=False)
def step_serial(pose, cmd, ppos, pvel, pwp, pdir, rpts, roff, rloop, pspeed, prad,
                preact, room, boxes, circles, sfp, dt, zverts, zoff, zvmax, vdefault,
                max_range, scans, clear, vlim):
    """Advance and sense every world, one after the other."""
    for w in range(pose.shape[0]):
        _advance(w, pose, cmd, ppos, pvel, pwp, pdir, rpts, roff, rloop, pspeed, prad, preact,
                 room, boxes, circles, sfp, dt)
        _sense(w, pose, ppos, prad, room, boxes, circles, zverts, zoff, zvmax, vdefault,
               max_range, scans, clear, vlim)


@njit(cache=True, fastmath=False)
def sense_some(idx, pose, ppos, prad, room, boxes, circles, zverts, zoff, zvmax,
               vdefault, max_range, scans, clear, vlim):
    """Sense (scan, clearance, speed limit) the worlds listed in idx without moving them."""
    for k in range(idx.shape[0]):
        _sense(idx[k], pose, ppos, prad, room, boxes, circles, zverts, zoff, zvmax, vdefault,
               max_range, scans, clear, vlim)


@njit(cache=True, fastmath=False)
def people_only(pose, ppos, pvel, pwp, pdir, rpts, roff, rloop, pspeed, prad, preact,
                room, boxes, circles, sfp, dt):
    """Advance only the people of every world (for the benchmark's time shares)."""
    for w in range(pose.shape[0]):
        step_people(ppos[w], pvel[w], pwp[w], pdir[w], rpts, roff, rloop, pspeed, prad, preact,
                    pose[w, 0], pose[w, 1], room, boxes, circles, sfp, dt)
