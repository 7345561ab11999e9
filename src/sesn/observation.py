"""The observation contract: layout, normalisation, bounds and the one numpy builder.

Every producer and reader of the flat observation takes it from here: ``sesn.env`` (which
re-exports these names) and its compiled writer ``sesn.world.stepper.observe_row``, the
networks (``sesn.agents.networks``), the replay buffer's preference relabelling, the scripted
expert, and the ROS policy node and graph trainer (``sesn_policy.controller.build_observation``,
which calls ``make_observation``). ROS-free and torch-free.

Observation (float32, ``OBS_DIM`` = 2 N_BEAMS + 28 = 388):

=========  =========  ==================================================================
slice      range      meaning
=========  =========  ==================================================================
SCAN       [0, 1]     LiDAR ranges / LIDAR_RANGE (180 beams, beam i at -pi + i 2pi/180)
SCAN_DIFF  [-1, 1]    (ranges_t - ranges_{t-1}) / LIDAR_RANGE, zeros on the first step
GOAL       [0,1]x     [min(d, GOAL_DIST_SCALE) / GOAL_DIST_SCALE, angle / pi], goal in the
           [-1,1]     robot frame (angle 0 = straight ahead, positive = to the left)
VEL        [0,1]x     [v / V_MAX, phi / PHI_MAX] of the last applied command
           [-1,1]
PREF       [0, 1]     w = [safety, efficiency, smoothness]
HISTORY    [-1, 1]    where the robot was HISTORY_LAGS = (20, 60, 180) steps (2, 6, 18 s)
                      ago, in the robot frame: (forward, left) / (lag DT V_MAX) per lag
                      (zeros at the start; before a lag has passed, the episode's start)
PEOPLE     [-1, 1]    the PEOPLE_SLOTS = 3 nearest people the LiDAR sees, nearest first,
                      PEOPLE_FEATURES = 5 each: [seen (0/1), forward / max_range,
                      left / max_range, v_forward / PEOPLE_SPEED_SCALE, v_left / ...],
                      robot frame, ground velocity; zeros for an empty slot
=========  =========  ==================================================================

HISTORY is the robot's only memory (odometry the node has anyway): it tells a dead end or a
loop it has just driven from a new corridor. It was appended after PREF so that every older
offset kept its place: networks built without ``use_history`` read observations of
``LEGACY_OBS_DIM`` = 367 (policies trained before it existed) and ignore the block.

PEOPLE is what a people tracker gives (the simulator publishes it on /people, from the true
positions): the scan alone does not tell a person from a shelf end, so a policy cannot keep
the distance from people that its teacher keeps. A person counts as seen when its centre is
within ``max_range`` and the scan's beam towards it reaches to within
PEOPLE_OCCLUSION_TOLERANCE of its near side (so one behind a shelf is not seen). The policy
node calls ``people_features`` on the scan of the observation; the env writes the same block
with its compiled twin, ``sesn.world.stepper.people_rows``. Appended after
HISTORY for the same reason: networks without ``use_people`` read ``PRE_PEOPLE_OBS_DIM`` =
373 entries (every policy trained before it) and ignore it.

``GOAL_VEL`` is GOAL and VEL together (the networks read them as one block). The offsets are
plain ints (``SCAN_DIFF_START``, ``GOAL_DIST_INDEX``, ...) so that compiled code can use them:
``observe_row`` reads them as compile-time constants. Numba's on-disk cache only watches the
file of the compiled function, so after changing the layout here delete the stale cache
(``find src -name '*.nbi' -delete``); ``observe_row`` raises instead of writing out of bounds
when it meets arrays whose sizes differ from the layout it was compiled with.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from sesn.world.lidar import LIDAR_RANGE, N_BEAMS
from sesn.world.robot import DT, PHI_MAX, V_MAX

__all__ = [
    "GOAL",
    "GOAL_ANGLE_INDEX",
    "GOAL_DIST_INDEX",
    "GOAL_DIST_SCALE",
    "GOAL_START",
    "GOAL_VEL",
    "HISTORY",
    "HISTORY_LAGS",
    "HISTORY_START",
    "LEGACY_OBS_DIM",
    "PEOPLE",
    "PEOPLE_FEATURES",
    "PEOPLE_OCCLUSION_TOLERANCE",
    "PEOPLE_SLOTS",
    "PEOPLE_SPEED_SCALE",
    "PEOPLE_START",
    "LIDAR_RANGE",
    "N_BEAMS",
    "OBS_DIM",
    "PHI_INDEX",
    "PHI_MAX",
    "PREF",
    "PREF_START",
    "PRE_PEOPLE_OBS_DIM",
    "SCAN",
    "SCAN_DIFF",
    "SCAN_DIFF_START",
    "SCAN_START",
    "VEL",
    "VEL_START",
    "V_INDEX",
    "V_MAX",
    "goal_features",
    "history_features",
    "make_observation",
    "people_features",
    "observation_space",
]

GOAL_DIST_SCALE = 40.0
"""Goal distances are clipped to this and divided by it in the observation, metres."""

SCAN_START = 0
"""First index of SCAN."""
SCAN_DIFF_START = SCAN_START + N_BEAMS
"""First index of SCAN_DIFF."""
GOAL_START = SCAN_DIFF_START + N_BEAMS
"""First index of GOAL."""
GOAL_DIST_INDEX = GOAL_START
"""Index of the normalised goal distance."""
GOAL_ANGLE_INDEX = GOAL_START + 1
"""Index of the normalised goal angle."""
VEL_START = GOAL_START + 2
"""First index of VEL."""
V_INDEX = VEL_START
"""Index of v / V_MAX."""
PHI_INDEX = VEL_START + 1
"""Index of phi / PHI_MAX."""
PREF_START = VEL_START + 2
"""First index of PREF."""
HISTORY_LAGS = (20, 60, 180)
"""Steps back of each HISTORY entry (at DT = 0.1 s: 2, 6 and 18 s)."""
HISTORY_START = PREF_START + 3
"""First index of HISTORY."""
LEGACY_OBS_DIM = HISTORY_START
"""Observation length before HISTORY existed (367): what older policy files read."""
PEOPLE_START = HISTORY_START + 2 * len(HISTORY_LAGS)
"""First index of PEOPLE."""
PRE_PEOPLE_OBS_DIM = PEOPLE_START
"""Observation length before PEOPLE existed (373): what policies without it read."""
PEOPLE_SLOTS = 3
"""People in PEOPLE (the nearest seen ones)."""
PEOPLE_FEATURES = 5
"""Entries per person: seen, forward, left, v_forward, v_left."""
PEOPLE_SPEED_SCALE = 2.0
"""People's velocities are divided by this (m/s) and clipped to [-1, 1]."""
PEOPLE_OCCLUSION_TOLERANCE = 0.25
"""A person is seen when the beam towards its centre reaches at least its near side less this
(m): the scan is discretised and noisy."""
OBS_DIM = PEOPLE_START + PEOPLE_SLOTS * PEOPLE_FEATURES
"""Length of the observation vector (388)."""

SCAN = slice(SCAN_START, SCAN_DIFF_START)
SCAN_DIFF = slice(SCAN_DIFF_START, GOAL_START)
GOAL = slice(GOAL_START, VEL_START)
VEL = slice(VEL_START, PREF_START)
GOAL_VEL = slice(GOAL_START, PREF_START)
PREF = slice(PREF_START, HISTORY_START)
HISTORY = slice(HISTORY_START, PEOPLE_START)
PEOPLE = slice(PEOPLE_START, OBS_DIM)


def observation_space() -> gym.spaces.Box:
    """The Box of one observation (bounds as in the module docstring)."""
    low = np.zeros(OBS_DIM, dtype=np.float32)
    high = np.ones(OBS_DIM, dtype=np.float32)
    low[SCAN_DIFF] = -1.0
    low[GOAL_ANGLE_INDEX] = -1.0
    low[PHI_INDEX] = -1.0
    low[HISTORY] = -1.0
    low[PEOPLE] = -1.0
    low[PEOPLE_START::PEOPLE_FEATURES] = 0.0  # the seen flags
    return gym.spaces.Box(low, high, dtype=np.float32)


def people_features(people: np.ndarray, radius: np.ndarray | float, x: np.ndarray | float,
                    y: np.ndarray | float, yaw: np.ndarray | float, ranges: np.ndarray,
                    max_range: float = LIDAR_RANGE) -> np.ndarray:
    """PEOPLE (..., PEOPLE_SLOTS PEOPLE_FEATURES) of a robot at (x, y, yaw) (map frame) among
    people (..., P, 4): x, y, vx, vy in the map frame, with radii ``radius`` (..., P) or one
    for all (m), given its scan ``ranges`` (..., N_BEAMS) in metres (beam i at -pi + i 2pi /
    N_BEAMS). Rules in the module docstring; P may be 0."""
    p = np.asarray(people, dtype=np.float64)
    if p.ndim < 2 or p.shape[-1] != 4:
        raise ValueError(f"people must have shape (..., P, 4) (x, y, vx, vy), got {p.shape}")
    r = np.asarray(ranges, dtype=np.float64)
    if r.ndim == 0 or r.shape[-1] != N_BEAMS:
        raise ValueError(f"ranges must have shape (..., {N_BEAMS}), got {r.shape}")
    x, y, yaw = (np.asarray(a, dtype=np.float64) for a in (x, y, yaw))
    batch = np.broadcast_shapes(p.shape[:-2], r.shape[:-1], x.shape, y.shape, yaw.shape)
    out = np.zeros((*batch, PEOPLE_SLOTS, PEOPLE_FEATURES), dtype=np.float64)
    n_people = p.shape[-2]
    if n_people:
        p = np.broadcast_to(p, (*batch, n_people, 4))
        rad = np.broadcast_to(np.asarray(radius, dtype=np.float64), (*batch, n_people))
        c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
        dx, dy = p[..., 0] - x[..., None], p[..., 1] - y[..., None]
        fwd, left = c * dx + s * dy, c * dy - s * dx
        dist = np.hypot(fwd, left)
        beam = np.rint((np.arctan2(left, fwd) + math.pi) * N_BEAMS / (2 * math.pi))
        beam = beam.astype(np.int64) % N_BEAMS
        reach = np.take_along_axis(np.broadcast_to(r, (*batch, N_BEAMS)), beam, axis=-1)
        seen = (dist <= max_range) & (reach >= dist - rad - PEOPLE_OCCLUSION_TOLERANCE)
        seen &= np.isfinite(p).all(axis=-1)
        order = np.argsort(np.where(seen, dist, np.inf), axis=-1, kind="stable")
        order = order[..., :PEOPLE_SLOTS]
        k = order.shape[-1]

        def pick(a: np.ndarray) -> np.ndarray:
            return np.take_along_axis(a, order, axis=-1)

        vf = c * p[..., 2] + s * p[..., 3]
        vl = c * p[..., 3] - s * p[..., 2]
        feats = np.stack([np.ones_like(dist), fwd / max_range, left / max_range,
                          np.clip(vf / PEOPLE_SPEED_SCALE, -1.0, 1.0),
                          np.clip(vl / PEOPLE_SPEED_SCALE, -1.0, 1.0)], axis=-1)
        chosen = np.stack([pick(feats[..., j]) for j in range(PEOPLE_FEATURES)], axis=-1)
        out[..., :k, :] = np.where(pick(seen)[..., None], chosen, 0.0)
    return out.reshape(*batch, PEOPLE_SLOTS * PEOPLE_FEATURES)


def history_features(past_xy: np.ndarray, x: np.ndarray | float, y: np.ndarray | float,
                     yaw: np.ndarray | float) -> np.ndarray:
    """HISTORY (..., 2 len(HISTORY_LAGS)) from the positions ``past_xy`` (..., len(LAGS), 2)
    the robot had HISTORY_LAGS steps ago (map frame) and its pose now."""
    p = np.asarray(past_xy, dtype=np.float64)
    if p.ndim < 2 or p.shape[-2:] != (len(HISTORY_LAGS), 2):
        raise ValueError(f"past positions must have shape (..., {len(HISTORY_LAGS)}, 2), "
                         f"got {p.shape}")
    x, y, yaw = (np.asarray(a, dtype=np.float64)[..., None] for a in (x, y, yaw))
    dx, dy = p[..., 0] - x, p[..., 1] - y
    c, s = np.cos(yaw), np.sin(yaw)
    scale = 1.0 / (np.asarray(HISTORY_LAGS, dtype=np.float64) * DT * V_MAX)
    fwd = np.clip((c * dx + s * dy) * scale, -1.0, 1.0)
    left = np.clip((c * dy - s * dx) * scale, -1.0, 1.0)
    return np.stack([fwd, left], axis=-1).reshape(*fwd.shape[:-1], 2 * len(HISTORY_LAGS))


def goal_features(x: np.ndarray | float, y: np.ndarray | float, yaw: np.ndarray | float,
                  goal: np.ndarray | tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """GOAL's two entries (normalised distance, normalised angle) of a point ``goal`` (..., 2)
    in the map frame, seen from the pose (x, y, yaw); float64, broadcast like the inputs."""
    g = np.asarray(goal, dtype=np.float64)
    dx = g[..., 0] - np.asarray(x, dtype=np.float64)
    dy = g[..., 1] - np.asarray(y, dtype=np.float64)
    angle = np.mod(np.arctan2(dy, dx) - yaw + np.pi, 2.0 * np.pi) - np.pi
    return (np.minimum(np.hypot(dx, dy), GOAL_DIST_SCALE) / GOAL_DIST_SCALE,
            np.clip(angle / np.pi, -1.0, 1.0))


def make_observation(ranges: np.ndarray, prev_ranges: np.ndarray | None,
                     x: np.ndarray | float, y: np.ndarray | float, yaw: np.ndarray | float,
                     v: np.ndarray | float, phi: np.ndarray | float,
                     goal: np.ndarray | tuple[float, float], w: np.ndarray,
                     max_range: float = LIDAR_RANGE,
                     past_xy: np.ndarray | None = None, people: np.ndarray | None = None,
                     people_radius: np.ndarray | float = 0.0) -> np.ndarray:
    """Observation(s) from SI inputs; the numpy twin of ``stepper.observe_row``.

    Args: ``ranges`` (..., N_BEAMS) metres (already capped at ``max_range``; callers validate
    them), ``prev_ranges`` the previous scan, same shape, or None (SCAN_DIFF zero: the first
    step), the robot's pose ``x, y`` (m), ``yaw`` (rad) and last applied command ``v`` (m/s),
    ``phi`` (rad/s), ``goal`` (..., 2) in the map frame, the preference ``w`` (..., 3), and
    ``max_range`` the LiDAR range the scan is normalised by (the env's
    ``WorldOptions.lidar_range``), and ``past_xy`` (..., len(HISTORY_LAGS), 2) the positions
    HISTORY_LAGS steps ago (None: the first step, HISTORY zero), and ``people`` (..., P, 4)
    the tracked people (x, y, vx, vy, map frame) with radii ``people_radius`` (None: nobody
    tracked, PEOPLE zero; see ``people_features``).

    Vectorised: the leading dimensions of every input broadcast together, so one row
    (ranges (N_BEAMS,), scalars) gives (OBS_DIM,) and a batch of B gives (B, OBS_DIM).
    Returns float32. The arithmetic is the compiled writer's, in float64 before the cast.
    """
    r = np.asarray(ranges, dtype=np.float64)
    if r.ndim == 0 or r.shape[-1] != N_BEAMS:
        raise ValueError(f"ranges must have shape (..., {N_BEAMS}), got {r.shape}")
    prev = None if prev_ranges is None else np.asarray(prev_ranges, dtype=np.float64)
    if prev is not None and (prev.ndim == 0 or prev.shape[-1] != N_BEAMS):
        raise ValueError(f"prev_ranges must have shape (..., {N_BEAMS}), got {prev.shape}")
    g = np.asarray(goal, dtype=np.float64)
    if g.ndim == 0 or g.shape[-1] != 2:
        raise ValueError(f"goal must have shape (..., 2), got {g.shape}")
    pw = np.asarray(w, dtype=np.float64)
    if pw.ndim == 0 or pw.shape[-1] != 3:
        raise ValueError(f"w must have shape (..., 3), got {pw.shape}")
    x, y, yaw, v, phi = (np.asarray(a, dtype=np.float64) for a in (x, y, yaw, v, phi))
    batch = np.broadcast_shapes(r.shape[:-1], g.shape[:-1], pw.shape[:-1], x.shape, y.shape,
                                yaw.shape, v.shape, phi.shape,
                                () if prev is None else prev.shape[:-1],
                                () if past_xy is None else np.shape(past_xy)[:-2],
                                () if people is None else np.shape(people)[:-2])
    obs = np.zeros((*batch, OBS_DIM), dtype=np.float32)
    inv = 1.0 / max_range
    obs[..., SCAN] = r * inv
    if prev is not None:
        obs[..., SCAN_DIFF] = (r - prev) * inv
    obs[..., GOAL_DIST_INDEX], obs[..., GOAL_ANGLE_INDEX] = goal_features(x, y, yaw, g)
    obs[..., V_INDEX] = v / V_MAX
    obs[..., PHI_INDEX] = phi / PHI_MAX
    obs[..., PREF] = pw
    if past_xy is not None:
        obs[..., HISTORY] = history_features(past_xy, x, y, yaw)
    if people is not None:
        obs[..., PEOPLE] = people_features(people, people_radius, x, y, yaw, r, max_range)
    return obs
