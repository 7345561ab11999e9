"""The paper's vector reward r = [r_s, r_e, r_m] (Sec. 4.3, eqs. 13-19) and its scalarisation.

Every term is a pure function of arrays (it works on scalars and on batches alike) and cites its
equation. The thresholds are the fields of ``RewardParams``; the penalty magnitudes are the
paper's constants below. There is no terminal reward here: the paper gives none (a learner that
adds one does so on top, using the episode outcome that the environment reports).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, vectorize

from sesn.world.lidar import BEAM_ANGLES
from sesn.world.robot import CIRCUMRADIUS, DT, FOOTPRINT_HALF, PHI_MAX, V_MAX

R_COLLISION = -10.0
"""r_c when the nearest LiDAR range is within d_c (eq. 14); also the scale of the comfort term."""
R_SPEED_LIMIT = -10.0
"""r_vl when the speed exceeds the local limit (eq. 15)."""
R_LIVING = -1.0
"""r_p, the living cost of every step (Sec. 4.3)."""
R_SLOW = -5.0
"""r_ve when v <= v_min (eq. 17)."""
R_JERK = -2.0
"""r_mv and r_mphi when the change of v or phi exceeds its threshold (eqs. 18-19)."""

ArrayLike = np.ndarray | float
COMFORT_SOURCES = ("nearest", "people")
"""What the comfort term of r_c may measure (``RewardParams.comfort``)."""
PROGRESS_MEASURES = ("straight", "geodesic")
"""The distance to the goal that r_g differences (``RewardParams.progress``)."""
PROXIMITY_MEASURES = ("centre", "footprint")
"""The distance l of r_c's collision and comfort terms (``RewardParams.proximity``)."""


@dataclass(frozen=True)
class RewardParams:
    """Thresholds of the vector reward; SI units."""

    d_c: float = 0.35
    """Collision distance (m): r_c = -10 when l_min <= d_c. Just above the footprint's
    circumradius (0.32 m), so every contact reached by a beam gets the full penalty."""
    d_s: float = 1.0
    """Comfort distance (m): the quadratic penalty applies for d_c < l_min <= d_s."""
    v_min: float = 0.1
    """Slow-speed threshold (m/s): r_ve = -5 when v <= v_min."""
    v_c: float = 0.2
    """Largest |v(t) - v(t-1)| (m/s per step) without the smoothness penalty."""
    phi_c: float = 0.4
    """Largest |phi(t) - phi(t-1)| (rad/s per step) without the smoothness penalty."""
    gamma_g: float = 2.0 / DT
    """gamma of eq. 16 (1/m), tied to the step length: full speed straight at the goal earns
    gamma_g * V_MAX * DT = +2 per step against the living cost of -1."""
    comfort: str = "nearest"
    """What the comfort part of r_c (d_c < l <= d_s) measures: ``nearest``, the nearest LiDAR
    return (the paper: a wall costs what a person costs), or ``people``, the distance from the
    robot centre to the nearest person's body; then anything else (walls, shelves) costs comfort
    only within the shorter ``d_w``."""
    d_w: float = 0.0
    """With comfort ``people``: comfort distance (m) of the nearest LiDAR return of any kind,
    the quadratic term of eq. 14 between d_c and d_w (0 or <= d_c: none); the larger of the two
    penalties applies."""
    progress: str = "straight"
    """The distance d of r_g (eq. 16): ``straight``, the straight line to the goal (the paper),
    or ``geodesic``, the shortest footprint-feasible path on the static map
    (``sesn.world.geodesic.GoalDistance``), so that a detour round a wall towards its doorway
    is progress, not a loss. Training signal only: the policy never sees the map."""
    proximity: str = "centre"
    """The distance l of r_c (eq. 14): ``centre``, the nearest LiDAR range from the robot
    centre (the paper), or ``footprint``, the nearest LiDAR return's distance to the footprint
    rectangle plus the circumradius (``footprint_range``). Both equal the range for a return at
    the corners; ``footprint`` is up to 0.12 m larger for returns beside the robot, so that a
    robot centred in a 1.2 m doorway is not charged the collision-level r_c (see
    docs/learning.md, What was tried 11)."""
    smooth_cost: float = 0.0
    """k of a continuous part of r_m (0: none, the paper): r_m also gets
    -k (|dv| / v_c + |dphi| / phi_c + |phi| / PHI_MAX) every step, so that a smoothness-heavy w
    has a reason to change speed and turn rate less and to turn less, below eqs. 18-19's
    thresholds too (the paper's r_m is 0 for any motion under them)."""

    people_speed_cost: float = 0.0
    """k of a speed cost near people in r_s (0: none, the paper; needs ``comfort: people``): r_s
    also gets -k (v / V_MAX)^2 f every step, f = clip((d_p - c) / (d_p - d_c), 0, 1) and c the
    distance to the nearest person's body. Quadratic in v, so that the cost per metre driven
    grows with the speed: per metre a w pays 10 (k w_s f v + w_e / v) (this term and the
    living cost), least at v* = sqrt(w_e / (k w_s f)), so a safety-heavy w slows down near
    people and routes away from them while an efficiency-heavy w keeps full speed."""
    d_p: float = 2.0
    """Distance (m) from a person's body within which ``people_speed_cost`` applies."""

    def __post_init__(self) -> None:
        if not 0.0 < self.d_c < self.d_s:
            raise ValueError(f"RewardParams: need 0 < d_c < d_s, got d_c={self.d_c}, "
                             f"d_s={self.d_s}")
        if self.d_c < CIRCUMRADIUS:
            raise ValueError(f"RewardParams: d_c={self.d_c} is below the footprint circumradius "
                             f"{CIRCUMRADIUS:.3f} m, so a contact could go without r_c = -10")
        if self.d_w < 0.0 or self.d_w > self.d_s:
            raise ValueError(f"RewardParams: need 0 <= d_w <= d_s, got d_w={self.d_w}")
        if self.comfort not in COMFORT_SOURCES:
            raise ValueError(f"RewardParams: comfort must be one of {COMFORT_SOURCES}, "
                             f"got {self.comfort!r}")
        if self.progress not in PROGRESS_MEASURES:
            raise ValueError(f"RewardParams: progress must be one of {PROGRESS_MEASURES}, "
                             f"got {self.progress!r}")
        if self.proximity not in PROXIMITY_MEASURES:
            raise ValueError(f"RewardParams: proximity must be one of {PROXIMITY_MEASURES}, "
                             f"got {self.proximity!r}")
        if self.people_speed_cost > 0.0 and self.comfort != "people":
            raise ValueError("RewardParams: people_speed_cost > 0 needs comfort: people (it "
                             "measures the distance to people)")
        if self.d_p <= self.d_c:
            raise ValueError(f"RewardParams: need d_p > d_c, got d_p={self.d_p}")
        for name in ("v_min", "v_c", "phi_c", "gamma_g", "smooth_cost", "people_speed_cost"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"RewardParams: {name} must not be negative")
        if self.smooth_cost > 0.0 and min(self.v_c, self.phi_c) <= 0.0:
            raise ValueError("RewardParams: smooth_cost > 0 needs v_c > 0 and phi_c > 0 (its "
                             "terms are scaled by them)")


# Each term is a numba ufunc: it takes scalars or arrays (broadcast like numpy) from Python and
# scalars from compiled code, so the batched env kernel uses exactly these definitions.
_F3 = ["float64(float64, float64, float64)"]


@vectorize(_F3, cache=True)
def collision_reward(l_min: float, d_c: float, d_s: float) -> float:
    """r_c of eq. 14: -10 within d_c, -10((d_s - l)/(d_s - d_c))^2 up to d_s, else 0."""
    if l_min <= d_c:
        return R_COLLISION
    if l_min <= d_s:
        return R_COLLISION * ((d_s - l_min) / (d_s - d_c)) ** 2
    return 0.0


@vectorize(["float64(float64, float64, float64, float64, float64)"], cache=True)
def proximity_reward(l_min: float, comfort: float, d_c: float, d_s: float, d_w: float) -> float:
    """r_c with a separate comfort distance: -10 when l_min <= d_c, else eq. 14's quadratic
    term of ``comfort`` (the distance the comfort term measures; comfort = l_min is eq. 14),
    or, if worse, the same term of l_min with comfort distance d_w (when d_w > d_c)."""
    if l_min <= d_c:
        return R_COLLISION
    r = collision_reward(comfort, d_c, d_s)
    if d_w > d_c:
        r = min(r, collision_reward(l_min, d_c, d_w))
    return r


@vectorize(["float64(float64, float64)"], cache=True)
def speed_limit_reward(v: float, v_max: float) -> float:
    """r_vl of eq. 15: -10 when v > v_max (the limit where the robot is), else 0."""
    return R_SPEED_LIMIT if v > v_max else 0.0


@vectorize(["float64(float64)"], cache=True)
def living_reward(v: float) -> float:
    """r_p of Sec. 4.3: -1 every step (shaped like v)."""
    return R_LIVING


@vectorize(_F3, cache=True)
def goal_progress_reward(d_prev: float, d: float, gamma_g: float) -> float:
    """r_g of eq. 16: gamma (d(t-1) - d(t)), positive when the goal came closer."""
    return gamma_g * (d_prev - d)


@vectorize(["float64(float64, float64)"], cache=True)
def slow_reward(v: float, v_min: float) -> float:
    """r_ve of eq. 17: -5 when v <= v_min, else 0."""
    return R_SLOW if v <= v_min else 0.0


@vectorize(_F3, cache=True)
def linear_smoothness_reward(v: float, v_prev: float, v_c: float) -> float:
    """r_mv of eq. 18: -2 when |v(t) - v(t-1)| > v_c, else 0."""
    return R_JERK if abs(v - v_prev) > v_c else 0.0


@vectorize(_F3, cache=True)
def angular_smoothness_reward(phi: float, phi_prev: float, phi_c: float) -> float:
    """r_mphi of eq. 19: -2 when |phi(t) - phi(t-1)| > phi_c, else 0."""
    return R_JERK if abs(phi - phi_prev) > phi_c else 0.0


@vectorize(["float64(float64, float64, float64, float64, float64, float64, float64)"],
           cache=True)
def continuous_smoothness_reward(v: float, v_prev: float, phi: float, phi_prev: float,
                                 v_c: float, phi_c: float, k: float) -> float:
    """The continuous part of r_m (``RewardParams.smooth_cost`` = k; a departure):
    -k (|dv| / v_c + |dphi| / phi_c + |phi| / PHI_MAX)."""
    if k == 0.0:
        return 0.0
    return -k * (abs(v - v_prev) / v_c + abs(phi - phi_prev) / phi_c + abs(phi) / PHI_MAX)


@vectorize(["float64(float64, float64, float64, float64, float64)"], cache=True)
def people_speed_reward(v: float, people: float, d_c: float, d_p: float, k: float) -> float:
    """The speed cost near people of r_s (``RewardParams.people_speed_cost`` = k; a
    departure): -k (v / V_MAX)^2 clip((d_p - people) / (d_p - d_c), 0, 1)."""
    if k == 0.0 or people >= d_p:
        return 0.0
    f = min((d_p - people) / (d_p - d_c), 1.0)
    return -k * (v / V_MAX) ** 2 * f


@njit(cache=True)
def vector_reward_scalar(l_min: float, comfort: float, v: float, phi: float, v_prev: float,
                         phi_prev: float, d_prev: float, d: float, v_limit: float, d_c: float,
                         d_s: float, v_min: float, v_c: float, phi_c: float,
                         gamma_g: float, d_w: float, smooth_cost: float,
                         people_speed_cost: float,
                         d_p: float) -> tuple[float, float, float]:
    """(r_s, r_e, r_m) of eq. 13 for one step, from the terms of eqs. 14-19 (compiled);
    ``comfort`` is the distance the comfort term measures (l_min itself in the paper)."""
    r_s = (proximity_reward(l_min, comfort, d_c, d_s, d_w) + speed_limit_reward(v, v_limit)
           + people_speed_reward(v, comfort, d_c, d_p, people_speed_cost))
    r_e = living_reward(v) + goal_progress_reward(d_prev, d, gamma_g) + slow_reward(v, v_min)
    r_m = (linear_smoothness_reward(v, v_prev, v_c)
           + angular_smoothness_reward(phi, phi_prev, phi_c)
           + continuous_smoothness_reward(v, v_prev, phi, phi_prev, v_c, phi_c, smooth_cost))
    return r_s, r_e, r_m


def vector_reward(
    l_min: ArrayLike,
    v: ArrayLike,
    phi: ArrayLike,
    v_prev: ArrayLike,
    phi_prev: ArrayLike,
    d_prev: ArrayLike,
    d: ArrayLike,
    v_limit: ArrayLike,
    params: RewardParams,
    comfort: ArrayLike | None = None,
) -> np.ndarray:
    """r = [r_s, r_e, r_m] of eq. 13, shape (..., 3) float64.

    r_s = r_c + r_vl (eqs. 14-15; plus ``people_speed_reward`` when
    ``params.people_speed_cost`` > 0), r_e = r_p + r_g + r_ve (eqs. 16-17), r_m = r_mv + r_mphi
    (eqs. 18-19; plus ``continuous_smoothness_reward`` when ``params.smooth_cost`` > 0).
    ``comfort``: the distance r_c's comfort term measures (default l_min, eq. 14).
    """
    v = np.asarray(v, dtype=np.float64)
    c = l_min if comfort is None else comfort
    d_w = params.d_w if params.comfort == "people" else 0.0
    r_s = (proximity_reward(l_min, c, params.d_c, params.d_s, d_w)
           + speed_limit_reward(v, v_limit)
           + people_speed_reward(v, c, params.d_c, params.d_p, params.people_speed_cost))
    r_e = (living_reward(v) + goal_progress_reward(d_prev, d, params.gamma_g)
           + slow_reward(v, params.v_min))
    r_m = (linear_smoothness_reward(v, v_prev, params.v_c)
           + angular_smoothness_reward(phi, phi_prev, params.phi_c)
           + continuous_smoothness_reward(v, v_prev, phi, phi_prev, params.v_c, params.phi_c,
                                          params.smooth_cost))
    return np.stack(np.broadcast_arrays(r_s, r_e, r_m), axis=-1).astype(np.float64)


_BEAM_COS = np.cos(BEAM_ANGLES)
_BEAM_SIN = np.sin(BEAM_ANGLES)
_HALF_L, _HALF_W = FOOTPRINT_HALF


@njit(cache=True)
def footprint_range(ranges: np.ndarray) -> float:
    """l of ``proximity: footprint``: the smallest distance from a LiDAR return (beam i at
    ``BEAM_ANGLES[i]`` in the robot frame, measured from the centre) to the footprint rectangle,
    plus the circumradius, so that d_c and d_s keep their meaning for a return at a corner."""
    best = np.inf
    for i in range(ranges.shape[0]):
        r = ranges[i]
        dx = max(abs(r * _BEAM_COS[i]) - _HALF_L, 0.0)
        dy = max(abs(r * _BEAM_SIN[i]) - _HALF_W, 0.0)
        g = math.hypot(dx, dy)
        if g < best:
            best = g
    return best + CIRCUMRADIUS


def proximity_range(ranges: np.ndarray, params: RewardParams) -> float:
    """The l of r_c for one scan (true ranges from the centre), as ``params.proximity`` says."""
    r = np.ascontiguousarray(ranges, dtype=np.float64).reshape(-1)
    if params.proximity == "footprint":
        return float(footprint_range(r))
    return float(r.min())


def params_array(params: RewardParams) -> np.ndarray:
    """[d_c, d_s, v_min, v_c, phi_c, gamma_g, d_w, footprint, smooth_cost, people_speed_cost,
    d_p] for the compiled env kernel (d_w is 0 unless comfort is ``people``; footprint is 1 for
    ``proximity: footprint``, else 0)."""
    d_w = params.d_w if params.comfort == "people" else 0.0
    return np.array([params.d_c, params.d_s, params.v_min, params.v_c, params.phi_c,
                     params.gamma_g, d_w, float(params.proximity == "footprint"),
                     params.smooth_cost, params.people_speed_cost, params.d_p],
                    dtype=np.float64)


def scalarise(w: np.ndarray, r: np.ndarray) -> np.ndarray:
    """f_w(r) = w . r of eq. 20; batched over leading axes of w and r (last axis = 3)."""
    return np.sum(np.asarray(w) * np.asarray(r), axis=-1)
