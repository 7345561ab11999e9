"""Episode metrics and their aggregate over episodes (Sec. 5.2): SR, CR, TR, AT, AP, AC, and
the driving-style figures (STYLE_KEYS: clearances to people and obstacles, comfort time, speed,
speed-zone violations, jerk).

Average curvature (AC) of a path, in rad/m:

    AC = sum_t |wrap(psi_t - psi_{t-1})| / sum_t ||p_t - p_{t-1}||

the total absolute heading change divided by the path length, i.e. the length-weighted mean
of |kappa| along the path (for a unicycle kappa = phi / v). It needs no division by small step
lengths, so stops do not blow it up; turning on the spot adds heading change without length.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from sesn.outcome import Outcome

STYLE_KEYS = ("clearance_people", "clearance_obstacles", "comfort_time", "speed",
              "zone_violations", "jerk")
"""Driving-style figures of an episode (``EpisodeMetrics``) and of a table row (``aggregate``:
mean over the episodes where it is finite, and ``<key>_std``)."""
OUTCOMES = (Outcome.RUNNING, Outcome.SUCCESS, Outcome.COLLISION, Outcome.TIMEOUT)
"""Outcomes an env episode can have (ABORTED only comes from the ROS graph)."""


@dataclass
class EpisodeMetrics:
    """What one finished episode measured."""

    outcome: str
    """``success``, ``collision`` or ``timeout``."""
    steps: int
    """Number of env steps taken."""
    time: float
    """Simulated duration, s (steps * DT)."""
    path_length: float
    """Distance travelled by the robot centre, m."""
    avg_curvature: float
    """Average curvature, rad/m (formula in the module docstring)."""
    vector_return: np.ndarray
    """Undiscounted sum of the vector rewards [r_s, r_e, r_m], shape (3,)."""
    goal: tuple[float, float]
    """The episode's goal (x, y)."""
    preference: np.ndarray
    """The preference w in force, shape (3,)."""
    scenario: str
    """Scenario name."""
    seed: int | None = None
    """Seed that reproduces the episode with FactoryNavEnv.reset(seed=...), if known."""
    trajectory: np.ndarray | None = field(default=None, repr=False)
    """Robot positions (steps + 1, 2), start included, if recorded."""
    clearance_people: float = math.nan
    """Smallest distance between the footprint and any person's body over the episode, m
    (inf: nobody in the world; NaN: not measured)."""
    clearance_obstacles: float = math.nan
    """Smallest distance between the footprint and any static obstacle or wall, m."""
    comfort_time: float = math.nan
    """Fraction of steps with a person's body within the comfort distance d_s of the robot
    centre."""
    speed: float = math.nan
    """Mean linear speed over the steps, m/s."""
    zone_violations: float = math.nan
    """Fraction of steps faster than the speed limit of the zone the robot is in."""
    jerk: float = math.nan
    """Mean of |v(t) - v(t-1)| + |phi(t) - phi(t-1)| per step."""

    def as_dict(self) -> dict[str, object]:
        """Plain-data form (lists, no trajectory) for JSON logs."""
        return {"outcome": self.outcome, "steps": self.steps, "time": self.time,
                "path_length": self.path_length, "avg_curvature": self.avg_curvature,
                "vector_return": [float(x) for x in self.vector_return],
                "goal": [float(x) for x in self.goal],
                "preference": [float(x) for x in self.preference],
                "scenario": self.scenario, "seed": self.seed,
                **{k: float(getattr(self, k)) for k in STYLE_KEYS}}


def path_length(xy: np.ndarray) -> float:
    """Length of a polyline (K, 2), metres."""
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def heading_change(yaw: np.ndarray) -> float:
    """Total absolute heading change sum |wrap(psi_t - psi_{t-1})| of a yaw sequence, rad."""
    d = np.diff(np.asarray(yaw, dtype=np.float64))
    return float(np.abs((d + np.pi) % (2 * np.pi) - np.pi).sum())


def average_curvature(xy: np.ndarray, yaw: np.ndarray) -> float:
    """AC = total |heading change| / path length, rad/m (0 for a path of zero length)."""
    length = path_length(xy)
    return heading_change(yaw) / length if length > 0.0 else 0.0


def aggregate(episodes: Sequence[EpisodeMetrics]) -> dict[str, float]:
    """SR, CR, TR (fractions) and AT, AP, AC (means over successes) with std devs, plus n.

    Means and standard deviations (population, ddof = 0) of time (s), path length (m) and
    average curvature (rad/m) are over successful episodes only; NaN when there are none.
    The style figures (STYLE_KEYS) are means and standard deviations over all episodes where
    the figure is finite (a world without people has no people clearance).
    """
    n = len(episodes)
    if n == 0:
        raise ValueError("aggregate() needs at least one episode")
    outcomes = [e.outcome for e in episodes]
    bad = sorted({o for o in outcomes if o not in OUTCOMES[1:]})
    if bad:
        raise ValueError(f"aggregate(): episodes with unfinished or unknown outcome {bad}")
    ok = [e for e in episodes if e.outcome == "success"]

    def stat(values: list[float]) -> tuple[float, float]:
        if not values:
            return float("nan"), float("nan")
        arr = np.asarray(values, dtype=np.float64)
        return float(arr.mean()), float(arr.std())

    at, at_std = stat([e.time for e in ok])
    ap, ap_std = stat([e.path_length for e in ok])
    ac, ac_std = stat([e.avg_curvature for e in ok])
    style: dict[str, float] = {}
    for key in STYLE_KEYS:  # episode records from other sources may not measure them
        values = [float(getattr(e, key, math.nan)) for e in episodes]
        mean, std = stat([v for v in values if math.isfinite(v)])
        style[key], style[f"{key}_std"] = mean, std
    return {
        **style,
        "n": float(n),
        "sr": outcomes.count("success") / n,
        "cr": outcomes.count("collision") / n,
        "tr": outcomes.count("timeout") / n,
        "at": at, "at_std": at_std,
        "ap": ap, "ap_std": ap_std,
        "ac": ac, "ac_std": ac_std,
    }
