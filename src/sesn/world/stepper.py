"""Compiled per-step episode bookkeeping for ``sesn.env``: reward, accumulators, outcome, obs.

One call after the world step does, for every world: the vector reward (``sesn.reward``'s
terms, eqs. 13-19), the episode accumulators (vector return, path length, heading change,
trajectory), the outcome (collision first, then arrival, then the step limit) and the
observation row (layout and offsets from ``sesn.observation``). Orchestration only: the
formulas live in ``sesn.reward`` and ``sesn.metrics``; Python would spend more time dispatching
the dozens of small numpy operations than the work takes.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from sesn.observation import (
    GOAL_ANGLE_INDEX,
    GOAL_DIST_INDEX,
    HISTORY_START,
    N_BEAMS,
    OBS_DIM,
    PEOPLE_FEATURES,
    PEOPLE_OCCLUSION_TOLERANCE,
    PEOPLE_SLOTS,
    PEOPLE_SPEED_SCALE,
    PHI_INDEX,
    PREF_START,
    SCAN_DIFF_START,
    SCAN_START,
    V_INDEX,
)
from sesn.outcome import Outcome
from sesn.reward import footprint_range, vector_reward_scalar

RUNNING = 0
"""Status code: the episode goes on."""
SUCCESS = 1
"""Status code: the goal was reached (terminated)."""
COLLISION = 2
"""Status code: the footprint touched something (terminated)."""
TIMEOUT = 3
"""Status code: the step limit was reached (truncated)."""
STATUS_NAMES = tuple(o.value for o in (Outcome.RUNNING, Outcome.SUCCESS, Outcome.COLLISION,
                                         Outcome.TIMEOUT))
"""Outcome name of each kernel status code (the kernels work on small ints)."""


@njit(cache=True, fastmath=False)
def observe_row(out: np.ndarray, w: int, obs_scan: np.ndarray, prev_scan: np.ndarray,
                pose: np.ndarray, goal: np.ndarray, cmd: np.ndarray, pref: np.ndarray,
                max_range: float, goal_scale: float, v_max: float, phi_max: float) -> None:
    """Write world w's observation into out[w] (prev_scan = obs_scan gives a zero SCAN_DIFF).

    The offsets are ``sesn.observation``'s, compile-time constants here (see its docstring on
    the numba cache); arrays of another size raise instead of being written out of bounds."""
    if out.shape[1] != OBS_DIM or obs_scan.shape[1] != N_BEAMS or prev_scan.shape[1] != N_BEAMS:
        raise ValueError("observe_row: array sizes differ from the sesn.observation layout it "
                         "was compiled with (a stale numba cache? delete src/**/*.nbi)")
    inv = 1.0 / max_range
    for i in range(N_BEAMS):
        out[w, SCAN_START + i] = obs_scan[w, i] * inv
        out[w, SCAN_DIFF_START + i] = (obs_scan[w, i] - prev_scan[w, i]) * inv
    dx = goal[w, 0] - pose[w, 0]
    dy = goal[w, 1] - pose[w, 1]
    ang = (math.atan2(dy, dx) - pose[w, 2] + math.pi) % (2.0 * math.pi) - math.pi
    d = math.hypot(dx, dy)
    out[w, GOAL_DIST_INDEX] = min(d, goal_scale) / goal_scale
    out[w, GOAL_ANGLE_INDEX] = min(max(ang / math.pi, -1.0), 1.0)
    out[w, V_INDEX] = cmd[w, 0] / v_max
    out[w, PHI_INDEX] = cmd[w, 1] / phi_max
    for k in range(HISTORY_START - PREF_START):
        out[w, PREF_START + k] = pref[w, k]
    for k in range(HISTORY_START, OBS_DIM):  # HISTORY and PEOPLE: written by the env
        out[w, k] = 0.0


@njit(cache=True, fastmath=False)
def people_rows(out: np.ndarray, idx: np.ndarray, pose: np.ndarray, people_pos: np.ndarray,
                people_vel: np.ndarray, radius: np.ndarray, scans: np.ndarray,
                max_range: float) -> None:
    """PEOPLE of worlds ``idx`` into out[k] (len(idx), PEOPLE_SLOTS PEOPLE_FEATURES): the
    compiled twin of ``sesn.observation.people_features`` (same rules, same arithmetic, ties
    to the lower index as its stable sort), which as numpy costs more than the world step."""
    n_people = people_pos.shape[1]
    width = PEOPLE_SLOTS * PEOPLE_FEATURES
    if out.shape[1] != width or scans.shape[1] != N_BEAMS:
        raise ValueError("people_rows: array sizes differ from the sesn.observation layout it "
                         "was compiled with (a stale numba cache? delete src/**/*.nbi)")
    dist = np.empty(n_people)
    fwd = np.empty(n_people)
    left = np.empty(n_people)
    for k in range(len(idx)):
        w = idx[k]
        for j in range(width):
            out[k, j] = 0.0
        c, s = math.cos(pose[w, 2]), math.sin(pose[w, 2])
        for i in range(n_people):
            dx = people_pos[w, i, 0] - pose[w, 0]
            dy = people_pos[w, i, 1] - pose[w, 1]
            fwd[i] = c * dx + s * dy
            left[i] = c * dy - s * dx
            d = math.hypot(fwd[i], left[i])
            dist[i] = math.inf
            if d <= max_range:
                beam = int(np.rint((math.atan2(left[i], fwd[i]) + math.pi) * N_BEAMS
                                   / (2 * math.pi))) % N_BEAMS
                if scans[w, beam] >= d - radius[i] - PEOPLE_OCCLUSION_TOLERANCE:
                    dist[i] = d
        for slot in range(PEOPLE_SLOTS):
            best, nearest = -1, math.inf
            for i in range(n_people):
                if dist[i] < nearest:
                    best, nearest = i, dist[i]
            if best < 0:
                break
            dist[best] = math.inf
            vx, vy = people_vel[w, best, 0], people_vel[w, best, 1]
            o = slot * PEOPLE_FEATURES
            out[k, o] = 1.0
            out[k, o + 1] = fwd[best] / max_range
            out[k, o + 2] = left[best] / max_range
            out[k, o + 3] = min(max((c * vx + s * vy) / PEOPLE_SPEED_SCALE, -1.0), 1.0)
            out[k, o + 4] = min(max((c * vy - s * vx) / PEOPLE_SPEED_SCALE, -1.0), 1.0)


@njit(cache=True, fastmath=False)
def post_step(true_scans, obs_scans, prev_scans, pose, prev_pose, cmd, prev_cmd,
              goal, pref, dist, speed_limit, collided, steps, path, turn, vret, traj, rp,
              goal_radius, step_limit, max_range, goal_scale, v_max, phi_max, obs_out, r_out,
              status_out, comfort, progress_dist):
    """Reward, accumulators, status and observation of every world after a world step.

    ``comfort[w]`` is the distance the comfort term of r_c measures in world w; NaN means the
    nearest true range l_min (the paper's eq. 14); with ``rp[7]`` set, r_c's l is
    ``footprint_range`` of the true scan instead. ``step_limit[w]`` is world w's episode length.
    ``progress_dist[w]`` is the distance to the
    goal that r_g differences (``dist`` keeps the previous one); NaN means the straight line.
    Arrival is always the straight distance within ``goal_radius``."""
    n = pose.shape[0]
    nb = true_scans.shape[1]
    last = traj.shape[1] - 1
    for w in range(n):
        if rp[7] > 0.5:
            l_min = footprint_range(true_scans[w])
        else:
            l_min = true_scans[w, 0]
            for i in range(1, nb):
                if true_scans[w, i] < l_min:
                    l_min = true_scans[w, i]
        d = math.hypot(goal[w, 0] - pose[w, 0], goal[w, 1] - pose[w, 1])
        c = l_min if math.isnan(comfort[w]) else comfort[w]
        d_r = d if math.isnan(progress_dist[w]) else progress_dist[w]
        r_s, r_e, r_m = vector_reward_scalar(
            l_min, c, cmd[w, 0], cmd[w, 1], prev_cmd[w, 0], prev_cmd[w, 1], dist[w], d_r,
            speed_limit[w], rp[0], rp[1], rp[2], rp[3], rp[4], rp[5], rp[6], rp[8],
            rp[9], rp[10])
        r_out[w, 0] = r_s
        r_out[w, 1] = r_e
        r_out[w, 2] = r_m
        vret[w, 0] += r_s
        vret[w, 1] += r_e
        vret[w, 2] += r_m
        dist[w] = d_r
        steps[w] += 1
        path[w] += math.hypot(pose[w, 0] - prev_pose[w, 0], pose[w, 1] - prev_pose[w, 1])
        dyaw = (pose[w, 2] - prev_pose[w, 2] + math.pi) % (2.0 * math.pi) - math.pi
        turn[w] += abs(dyaw)
        k = min(steps[w], last)
        traj[w, k, 0] = pose[w, 0]
        traj[w, k, 1] = pose[w, 1]
        if collided[w]:
            status_out[w] = COLLISION
        elif d <= goal_radius:
            status_out[w] = SUCCESS
        elif steps[w] >= step_limit[w]:
            status_out[w] = TIMEOUT
        else:
            status_out[w] = RUNNING
        observe_row(obs_out, w, obs_scans, prev_scans, pose, goal, cmd, pref, max_range,
                    goal_scale, v_max, phi_max)
