"""A safety filter between the policy and the wheels: the action kept, or the nearest safe one.

Why: the learned policies' collisions are the most of their failures (docs/learning.md, What
was tried 24: a collision ends 13-22 % of the validation episodes, in the crowds every
failure), and a factory vehicle carries a protective field anyway. A filter that only caps the
speed turned the collisions into timeouts (Not done, measured once); this one steers.

Each step, for each robot, the filter rolls out ``candidates`` constant commands (v, phi)
from the current pose with the unicycle model: the policy's own command, a grid of
``speeds`` x ``turns`` commands, and every speed of the grid at the policy's turn rate. A
command is *safe* when along its rollout

* the robot centre stays ``clearance`` metres (default: the footprint's circumradius + 5 cm,
  so the robot can always turn on the spot) from every LiDAR return, over ``horizon`` steps
  (``shape="box"``: the footprint rectangle stays ``box_margin`` from them);
* and the centre stays ``people_clearance`` metres (``shape="box"``: the footprint
  ``box_people_margin``) from the body of every tracked person (the observation's PEOPLE
  block) walking on at its velocity, over ``people_horizon`` steps (2 s:
  a person who walks into a stopped robot is a collision too, so the filter also moves out
  of their way). Returns within ``person_radius`` + 0.15 m of a tracked person are left to
  that prediction.

Where the robot is already closer than a clearance (a person stepped up to it), the limit is
what it has now: from the static returns exactly (no command may close in at all), from
people and for a turn on the spot less 2 and 0.5 cm; moving away is always allowed. The
robot cannot reverse, so with ``shape="box"`` a turn on the spot keeps only
``escape_margin`` from the returns, and a command that would leave it where it could neither
turn nor drive on ranks after every command that breaches no hard clearance. The policy's
command passes unchanged when it is safe. Otherwise the safe command nearest to it (squared
differences of v / V_MAX and phi / PHI_MAX) is sent; when no candidate is safe, the one whose
first breach comes last. Stopping is always possible within one 0.1 s step (the robot has no
acceleration limits), so a static return never comes closer than the clearance.

Style: the filter also carries the part of w's driving style that the policies did not learn
(docs/learning.md, What was tried 27). Scaled by ``style_excess`` (how far a weight lies above
the default preference's: 0 there and below, 1 at a corner), a safety-heavy w keeps people a
soft ``style_people_margin`` further away (a breach of it ranks after every hard breach, by
how deep it goes; and there a command that takes the robot so near a wall that it could no
longer turn on the spot ranks as one: ``style_depth_cost``, ``turn_room``), and a
smoothness-heavy w first, in the open, steers partly straight at the goal (``style_pursuit``;
near the smoothness corner along a pure-pursuit arc, ``style_arc_from``),
then drops small turn commands (``style_deadband``) and blends the policy's command with the
last applied one (``style_smoothing``); near the efficiency corner the speed command is
blended towards full speed (``style_speed``), and near the safety and smoothness corners,
where w's efficiency weight is 0, it is held to a slow floor (``style_floor``). The styled
command is only a proposal: when the filter would have to change it, it filters the policy's
own command instead (style never weakens an avoiding turn; What was tried 33). Below that,
up to the default w, a steering margin from people grows with w's safety weight
(``style_people_base``): kept only where the robot can keep it by turning at its speed, so it
never stops or slows the robot (What was tried 35).

It reads the observation only (the scan, in metres via the policy's LiDAR range, PREF, VEL
and PEOPLE), so the env, the evaluation and the ROS policy node filter alike (``Policy.act``),
and a run with ``run.shield`` trains through it (the replay buffer holds the actions that were
executed). Compiled with numba: about 0.01 ms per robot and step, a third of the actor's
forward pass (``sesn bench shield``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np
from numba import njit

from sesn.observation import (
    GOAL_ANGLE_INDEX,
    GOAL_DIST_INDEX,
    GOAL_DIST_SCALE,
    PEOPLE_FEATURES,
    PEOPLE_SLOTS,
    PEOPLE_SPEED_SCALE,
    PEOPLE_START,
    PHI_INDEX,
    PREF_START,
    SCAN_START,
    V_INDEX,
)
from sesn.preferences import DEFAULT_PREFERENCE
from sesn.world.lidar import BEAM_ANGLES, N_BEAMS
from sesn.world.robot import CIRCUMRADIUS, DT, FOOTPRINT_HALF, PHI_MAX, V_MAX

SHAPES = ("circle", "box")
"""``ShieldConfig.shape``: what keeps the clearance from the LiDAR returns."""


@dataclass(frozen=True)
class ShieldConfig:
    """The filter's settings (see the module docstring)."""

    clearance: float = round(CIRCUMRADIUS + 0.05, 3)
    """Metres from the robot centre to any LiDAR return that a command must keep."""
    people_clearance: float = round(CIRCUMRADIUS + 0.05, 3)
    """Metres from the robot centre to a tracked person's body (centre less person_radius):
    the hard clearance with ``circle``, and what the style margins count from with either
    shape."""
    person_radius: float = 0.3
    """Body radius assumed for a tracked person, m."""
    shape: str = "circle"
    """What keeps the clearance from the LiDAR returns and the people: ``circle`` (the robot
    centre, ``clearance`` and ``people_clearance``) or ``box`` (the footprint rectangle,
    ``box_margin`` and ``box_people_margin`` from its edge: up to 17 cm closer beside the
    robot than the circle, so narrower doorways pass and people may walk past closer, but
    turning on the spot may then be refused)."""
    box_margin: float = 0.05
    """``box``: metres from the footprint's edge to any LiDAR return."""
    box_people_margin: float = 0.05
    """``box``: metres from the footprint's edge to a tracked person's body that a command
    must keep, in place of ``people_clearance`` from the centre (the style margins still
    count from the centre). Why: the circle kept a person passing beside the robot 0.17 m
    further than the footprint needs, so in an aisle a person walking by pushed the robot
    into the shelf (docs/learning.md, What was tried 36)."""
    horizon: int = 5
    """Steps (of DT) over which the static returns are checked."""
    people_horizon: int = 20
    """Steps over which the tracked people are checked, walking on at their velocity."""
    speeds: int = 11
    """Speeds of the candidate grid, 0 to V_MAX."""
    turns: int = 11
    """Turn rates of the candidate grid, -PHI_MAX to PHI_MAX."""
    style_people_margin: float = 1.4
    """Style: metres added to ``people_clearance`` at w's safety weight 1, as a soft margin
    (see ``style_excess``; it rises from ``style_people_base`` at the default w), so a
    safety-heavy w keeps further from people (0: off). 1.0
    until What was tried 30 (docs/learning.md), which chose 1.4 on fresh validation-stream
    crowds."""
    style_smoothing: float = 0.5
    """Style: before the safety check the policy's command is blended with the last applied
    one (VEL), ``(1 - b) a + b a_last``, ``b`` = this x ``style_excess`` of w's smoothness
    weight; < 1 (0: off). Both values were chosen on the validation suite (docs/learning.md,
    What was tried 27)."""
    style_people_base: float = 0.6
    """Style: metres added to ``people_clearance`` in proportion to w's safety weight, from 0
    at 0 to this at the default's (0.55) (``style_base``); above the default the margin goes
    on rising, linearly in ``style_excess``, to ``style_people_margin`` at the corner, and may
    brake. Up to the default w it is a steering margin: it counts
    only in the open (no wall or shelf within the reach of the static check, 0.92 m from the
    centre with the defaults), for a policy command that is itself safe, and where some
    command free of every hard breach keeps it at no less than the policy's speed less
    ``STEER_SLACK`` (a slower command then counts as breaching it); otherwise it is ignored.
    So it turns the robot away from a person but never stops or slows it for one, and leaves
    the aisles alone (0: off). Why: with every style neutral at the default and below, the
    clearance to people did not move with w over half of the simplex (What was tried 34); a
    margin that could also brake cost the aisles 12 SR points at the default w (What was
    tried 35, which chose 0.6)."""
    style_deadband: float = 0.3
    """Style: before the blend, with ``d`` = this x ``style_excess`` of w's smoothness weight
    (a fraction of PHI_MAX), turn commands smaller than ``d`` become straight driving, those
    from ``d`` to ``2 d`` ramp from 0 to ``2 d``, larger ones pass; < 1 (0: off). Why: the
    blend halves the step-to-step wobble, but most of a path's heading change is the weaving
    of small corrections over seconds (docs/learning.md, What was tried 30). The shape and
    0.3 were chosen on the paper's training map, three seeds (What was tried 33; 0.2 taken
    off every turn before)."""

    style_pursuit: float = 1.0
    """Style: before the deadband, the turn command ``p`` is blended towards a heading
    controller on the goal input, ``(1 - b) p + b clip(angle / style_pursuit_time)``, ``b`` =
    this x ``style_excess`` of w's smoothness weight; only where no static return (LiDAR
    returns on a tracked person left out) lies within ``style_pursuit_open`` m of the centre
    (0: off). Why: at a smoothness-heavy w the policy's own turns were larger than at an
    efficiency-heavy one (0.40 against 0.29 rad/m in the crowds), which the deadband and the
    blend with the last command could not take out; steering straight at the goal (behind the
    waypoint planner, the next waypoint) in the open cut the crowds' AC by a fifth at the
    same SR (docs/learning.md, What was tried 43, chosen on the validation suite)."""
    style_pursuit_time: float = 1.0
    """Style: seconds in which the heading controller of ``style_pursuit`` would turn the
    robot to face the goal (its turn rate is the goal's bearing over this, clipped to
    PHI_MAX); > 0."""
    style_pursuit_open: float = 0.7
    """Style: metres from the centre within which a static return switches ``style_pursuit``
    off, so near walls and shelves the policy's own turns steer."""
    style_arc_from: float = 0.8
    """Style: the ``style_excess`` of w's smoothness weight above which the heading controller
    of ``style_pursuit`` turns, linearly up to the corner, into a pure-pursuit arc: turn rate
    ``v 2 sin(bearing) / L`` (``L``, the goal input's distance, held to ``ARC_LOOKAHEAD``;
    capped at the controller's; a full turn for a goal behind), and there the deadband acts on
    the policy's turn before the blend, not on the blended one. In [0, 1]; 1: off. Why: the
    controller's turn rate does not depend on the speed, so its heading change per metre grows
    as the robot slows, and at the corner, where the policy drives slowest, the AC rose above
    that of [0, 0.25, 0.75] on both smoothness edges; the arc's heading change per metre is
    its curvature whatever the speed. Below 0.8 (a smoothness weight of 0.82) it is left out:
    applied from 0 it cost crowds at [0.1, 0.1, 0.8] AC and collisions (docs/learning.md,
    What was tried 44 and 46)."""
    style_arc_speed: float = 0.2
    """Style: m/s below which the arc of ``style_arc_from`` gives way, linearly down to a
    standstill, to the heading controller. Why: at rest an arc has no turn, and a policy
    that waited to face the goal before driving on stood still until the time ran out (What
    was tried 46); > 0."""

    style_speed: float = 0.5
    """Style: near the efficiency corner the proposal's speed command is blended towards full
    speed, share this x ``clip((e - style_speed_from) / (1 - style_speed_from), 0, 1)`` with
    ``e`` the ``style_excess`` of w's efficiency weight; in [0, 1] (0: off). Like the
    smoothing, only a proposal: where the check would have to change it, the policy's own
    command is checked instead. Why: at w = [0, 1, 0] the trained seeds drove slower than at
    [0, 0.75, 0.25], the actor's own driving where w's smoothness weight is 0 (What was tried
    44); more training draws on the simplex's edges made the smoothness corner crawl (45);
    from the default w up the same blend cost the efficiency-heavy crowd AC (43); so it acts
    only above an efficiency weight of 0.87 (What was tried 46)."""
    style_speed_from: float = 0.8
    """See ``style_speed``: the efficiency ``style_excess`` it starts from; in [0, 1), and
    below it the filter is as without it."""
    style_floor: float = 0.2
    """Style: m/s below which the proposal's speed command does not go near the safety and
    smoothness corners: this x ``clip((e - style_floor_from) / (1 - style_floor_from), 0, 1)``
    with ``e`` the larger ``style_excess`` of w's safety and smoothness weights; in [0, V_MAX]
    (0: off). Like the smoothing, only a proposal: where the check would have to change it,
    the policy's own command is checked instead, so the robot still stops for people and
    walls. Why: at those corners w's efficiency weight is 0 and the actor crawled: in the
    validation aisles [1, 0, 0] timed out still driving, 5-12 m short of the goal (What was
    tried 47), and both corners reached far fewer goals there than their neighbours; the
    floor lifted both, and at [1, 0, 0] it also cut the time with a person within the
    comfort distance (figures and the value, chosen on the validation suite: docs/learning.md,
    What was tried 49)."""
    style_floor_from: float = 0.8
    """See ``style_floor``: the ``style_excess`` it starts from; in [0, 1)."""

    style_depth_cost: float = 200.0
    """Style: rank per metre by which a command's rollout comes closer to a person than the
    style margin asks; the command whose breach goes least deep wins (5 cm weigh as one step
    of lateness did when the breach that came latest won). Why depth and not lateness: a late
    but deep breach (driving on towards where a person walks) outranked an early shallow
    one, and at the safety corner a 1.4 m margin in a crowd was breached nearly always, so
    the robot kept less comfort distance than with 1.0 m (docs/learning.md, What was tried
    37). Up to the default w it changes nothing: there a command that keeps the steering
    margin always exists when the margin counts."""
    turn_room: float = 0.05
    """Style, above the default w (where the margin brakes): metres beyond ``clearance`` (at
    which the robot can still turn on the spot) that a command's rollout should keep from
    every static return; breaching it ranks like a breach of the people margin,
    ``turn_room_weight`` times as heavy per metre. Why: with the box shape, a robot escaping
    a person behind it drove up to a wall until it could neither drive nor turn and, unable
    to reverse, stood there until the time ran out (What was tried 37). 0: off."""
    turn_room_weight: float = 5.0
    """See ``turn_room``."""
    escape_margin: float = 0.02
    """``shape="box"``, at every w: the margin (m) from the static returns that a turn on the
    spot (a command slower than ``ESCAPE_SPEED``) keeps instead of ``box_margin``; and a
    command whose rollout ends with the centre within ``CIRCUMRADIUS + escape_margin +
    ESCAPE_SLACK`` of a static return, where the robot could no longer turn on the spot at
    that margin, and with the way straight on blocked within ``ESCAPE_AHEAD``, ranks after
    every command that breaches no hard clearance
    (``DEAD_END_COST``; where the robot is already that close, only coming closer counts).
    Why: the robot cannot reverse; beside a wall ahead with its centre 0.30-0.35 m from it,
    it could neither drive on nor turn, and stood there until the time ran out in 8 of the
    10 timeouts on fresh doorway worlds at the default w (docs/learning.md, What was tried
    40). 0: off (as before)."""

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"shield.shape must be one of {', '.join(SHAPES)}, got "
                             f"{self.shape!r}")
        for name in ("clearance", "people_clearance", "person_radius", "box_margin",
                     "box_people_margin",
                     "style_people_margin", "style_people_base", "style_smoothing",
                     "style_deadband", "style_pursuit", "style_pursuit_open",
                     "style_arc_from", "style_speed", "style_speed_from", "style_floor",
                     "style_floor_from", "style_depth_cost",
                     "turn_room", "turn_room_weight", "escape_margin"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and not isinstance(value, bool)
                    and math.isfinite(value) and value >= 0.0):
                raise ValueError(f"shield.{name} must be a finite number >= 0, got {value!r}")
        if self.style_deadband >= 1.0:
            raise ValueError("shield.style_deadband must be < 1 (at 1 a smoothness-only w "
                             f"could never turn), got {self.style_deadband!r}")
        if self.style_smoothing >= 1.0:
            raise ValueError("shield.style_smoothing must be < 1 (at 1 a smoothness-only w "
                             f"would never change the command), got {self.style_smoothing!r}")
        if self.style_pursuit > 1.0:
            raise ValueError("shield.style_pursuit must be <= 1 (a share of the turn "
                             f"command), got {self.style_pursuit!r}")
        if self.style_speed > 1.0:
            raise ValueError("shield.style_speed must be <= 1 (a share of the speed "
                             f"command), got {self.style_speed!r}")
        if self.style_speed_from >= 1.0:
            raise ValueError("shield.style_speed_from must be < 1 (a style_excess), got "
                             f"{self.style_speed_from!r}")
        if self.style_floor > V_MAX:
            raise ValueError(f"shield.style_floor must be <= V_MAX ({V_MAX} m/s), got "
                             f"{self.style_floor!r}")
        if self.style_floor_from >= 1.0:
            raise ValueError("shield.style_floor_from must be < 1 (a style_excess), got "
                             f"{self.style_floor_from!r}")
        if self.style_arc_from > 1.0:
            raise ValueError("shield.style_arc_from must be <= 1 (a style_excess; 1 is off), "
                             f"got {self.style_arc_from!r}")
        for name in ("style_pursuit_time", "style_arc_speed"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and not isinstance(value, bool)
                    and math.isfinite(value) and value > 0.0):
                raise ValueError(f"shield.{name} must be a finite number > 0, got {value!r}")
        for name, low in (("horizon", 1), ("people_horizon", 0), ("speeds", 2), ("turns", 3)):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool) or value < low:
                raise ValueError(f"shield.{name} must be an integer >= {low}, got {value!r}")

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Any, where: str) -> ShieldConfig:
        """From a checkpoint's ``shield`` entry; ValueError naming ``where`` if malformed."""
        if not isinstance(data, dict):
            raise ValueError(f"{where}: shield must be a mapping, got {type(data).__name__}")
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"{where}: unknown shield setting(s) {sorted(unknown)}")
        try:
            return cls(**data)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{where}: {exc}") from exc


_COS = np.cos(BEAM_ANGLES)
_SIN = np.sin(BEAM_ANGLES)
_DEFAULT_W = np.asarray(DEFAULT_PREFERENCE, dtype=np.float64)


ESCAPE_SPEED = 0.02
"""m/s: commands up to this speed turn on the spot (``escape_margin``)."""
ESCAPE_SLACK = 0.01
"""m: how much further than a turn on the spot at ``escape_margin`` needs a command's rollout
should end from every static return (``escape_margin``)."""
ESCAPE_AHEAD = 0.3
"""m: an end pose counts as a dead end only where the way straight on is blocked within this
much (beside a wall, with the way ahead free, the robot drives on)."""
DEAD_END_COST = 900.0
"""Rank of a command that ends where the robot could not turn on the spot: after any
command that breaches no hard clearance (style breaches cost 100 and more), before any that
does (1000 and more)."""

PERSON_SHADOW = 0.15
"""m beyond ``person_radius`` within which a LiDAR return counts as a tracked person's (left to
the people's prediction, not to the static check)."""

ARC_LOOKAHEAD = (0.3, 3.0)
"""m: the range the goal input's distance is held to as the look-ahead of the arc of
``style_arc_from`` (3 m: how far ahead the waypoint planner places its waypoints)."""

STEER_SLACK = 0.1
"""m/s: how much slower than the policy's command a command may be and still count as keeping
the steering margin (``style_people_base``)."""


def style_base(w: np.ndarray) -> np.ndarray:
    """w's safety weight (...,) as a fraction of the default preference's, held at 1 above
    it: the share of ``style_people_base`` that w keeps from people."""
    ws = np.clip(np.asarray(w, dtype=np.float64)[..., 0], 0.0, 1.0)
    return np.minimum(ws / _DEFAULT_W[0], 1.0)


def style_excess(w: np.ndarray) -> np.ndarray:
    """How far each weight of w (..., 3) lies above the default preference's, as a fraction
    of the way to 1: 0 at the default and below it, 1 at a corner. The braking margin's rise
    above ``style_people_base`` and the smoothness settings scale with it, so they do not act
    at the default w, where the runs are trained and selected (the steering margin does)."""
    above = np.clip(np.asarray(w, dtype=np.float64), 0.0, 1.0) - _DEFAULT_W
    # the default w arrives as float32 in the observation: 0.55 reads 1.2e-8 above itself
    return np.where(above > 1e-5, np.clip(above / (1.0 - _DEFAULT_W), 0.0, 1.0), 0.0)


def corner_share(excess: np.ndarray, start: float) -> np.ndarray:
    """A corner style's share per row: 0 up to ``start`` (a ``style_excess``), rising linearly
    to 1 at the corner; 0 everywhere for a ``start`` of 1 or more (``style_arc_from``,
    ``style_speed_from``)."""
    if start >= 1.0:
        return np.zeros_like(excess)
    return np.clip((excess - start) / (1.0 - start), 0.0, 1.0)


@njit(cache=True)
def _gap(x: float, y: float, c: float, s: float, qx: float, qy: float, box: bool, hx: float,
         hy: float) -> float:
    """Distance from the robot at (x, y) heading (cos, sin) = (c, s) to the point (qx, qy):
    from its centre, or (box) from its footprint rectangle (0 inside)."""
    dx = qx - x
    dy = qy - y
    if not box:
        return math.sqrt(dx * dx + dy * dy)
    ex = max(abs(c * dx + s * dy) - hx, 0.0)
    ey = max(abs(-s * dx + c * dy) - hy, 0.0)
    return math.sqrt(ex * ex + ey * ey)


@njit(cache=True)
def _filter(obs: np.ndarray, v0: np.ndarray, p0: np.ndarray, lidar_range: float,
            clearance: float, people_margin: float, people_clearance: float,
            style_extra: np.ndarray,
            steer_only: np.ndarray, steer_slack: float, depth_cost: float, room: float,
            room_weight: float, escape_margin: float, escape_speed: float, turn_free: float,
            escape_ahead: float, dead_cost: float,
            person_radius: float, horizon: int, people_horizon: int, box: bool, hx: float,
            hy: float, speeds: np.ndarray, turns: np.ndarray, cos_b: np.ndarray,
            sin_b: np.ndarray, dt: float, v_max: float, phi_max: float,
            out_v: np.ndarray, out_p: np.ndarray, changed: np.ndarray) -> None:
    n = obs.shape[0]
    n_grid = speeds.shape[0] * turns.shape[0]
    n_cand = 1 + n_grid + speeds.shape[0]
    steps = max(horizon, people_horizon)
    # only returns this close can be reached within the horizon
    reach = v_max * dt * horizon + clearance + 0.05 + (math.hypot(hx, hy) if box else 0.0)
    px = np.empty(N_BEAMS)
    py = np.empty(N_BEAMS)
    ppos = np.empty((PEOPLE_SLOTS, 2))
    pvel = np.empty((PEOPLE_SLOTS, 2))
    firsts = np.empty(n_cand, dtype=np.int64)
    firsts_style = np.empty(n_cand, dtype=np.int64)
    style_cost = np.empty(n_cand)
    cand_v = np.empty(n_cand)
    cand_p = np.empty(n_cand)
    dead = np.zeros(n_cand, dtype=np.bool_)
    for i in range(n):
        n_people = 0
        now_people = np.inf  # from the centre: what the style margins count from
        now_people_hard = np.inf  # from the footprint (box) or the centre
        for s in range(PEOPLE_SLOTS):
            base = PEOPLE_START + s * PEOPLE_FEATURES
            if obs[i, base] > 0.5:
                ppos[n_people, 0] = obs[i, base + 1] * lidar_range
                ppos[n_people, 1] = obs[i, base + 2] * lidar_range
                pvel[n_people, 0] = obs[i, base + 3] * PEOPLE_SPEED_SCALE
                pvel[n_people, 1] = obs[i, base + 4] * PEOPLE_SPEED_SCALE
                d = math.hypot(ppos[n_people, 0], ppos[n_people, 1]) - person_radius
                now_people = min(now_people, d)
                d = _gap(0.0, 0.0, 1.0, 0.0, ppos[n_people, 0], ppos[n_people, 1], box,
                         hx, hy) - person_radius
                now_people_hard = min(now_people_hard, d)
                n_people += 1
        n_pts = 0
        now = np.inf
        now_centre = np.inf
        for b in range(N_BEAMS):
            r = obs[i, SCAN_START + b] * lidar_range
            if r >= 0.999 * lidar_range or r > reach:
                continue
            x = r * cos_b[b]
            y = r * sin_b[b]
            on_person = False
            for k in range(n_people):
                if math.hypot(x - ppos[k, 0], y - ppos[k, 1]) < person_radius + PERSON_SHADOW:
                    on_person = True
            if on_person:
                continue
            px[n_pts] = x
            py[n_pts] = y
            n_pts += 1
            now = min(now, _gap(0.0, 0.0, 1.0, 0.0, x, y, box, hx, hy))
            now_centre = min(now_centre, r)
        # already inside the clearance: no command may close in at all (a slack of 1 cm per
        # horizon let a slow creep reach a shelf, step by step; What was tried 47)
        limit = min(clearance, now)
        # a turn on the spot may come closer (box): the robot's only way out, as it cannot
        # reverse; no command should end where it could not turn at that margin
        escape = box and escape_margin > 0.0
        limit_spot = min(escape_margin, now - 0.005) if escape else limit
        limit_dead = min(turn_free, now_centre - 0.005) if escape else -1.0
        limit_people = min(people_margin, now_people_hard - 0.02)
        # the style margin (a safety-heavy w) is soft: breaching it ranks after any breach
        # of the hard clearances, so keeping it never drives the robot into something
        limit_style = min(people_clearance + style_extra[i], now_people - 0.02)
        own_clean = False
        for k in range(n_cand):
            if k == 0:
                v, p = v0[i], p0[i]
            elif k <= n_grid:
                v = speeds[(k - 1) // turns.shape[0]]
                p = turns[(k - 1) % turns.shape[0]]
            else:
                v, p = speeds[k - 1 - n_grid], p0[i]
            x = 0.0
            y = 0.0
            th = 0.0
            first = steps
            first_style = steps
            depth = 0.0  # deepest breach of the style margin, m
            room_short = 0.0  # deepest intrusion into the turn room (braking rows only), m
            want_room = not steer_only[i]
            lim = limit_spot if v <= escape_speed else limit
            end_centre = np.inf
            blocked = False  # the way straight on from the end pose
            for s in range(steps):
                mid = th + 0.5 * p * dt
                x += v * dt * math.cos(mid)
                y += v * dt * math.sin(mid)
                th += p * dt
                c_th = math.cos(th)  # once per step, not per return and person
                s_th = math.sin(th)
                hit = False
                if s < horizon:
                    at_end = escape and s == horizon - 1
                    for j in range(n_pts):
                        if _gap(x, y, c_th, s_th, px[j], py[j], box, hx, hy) < lim:
                            hit = True
                            break
                        if not (want_room or at_end):
                            continue
                        centre = math.hypot(px[j] - x, py[j] - y)
                        if want_room:
                            room_short = max(room_short, room - centre)
                        if at_end:
                            end_centre = min(end_centre, centre)
                            ahead = c_th * (px[j] - x) + s_th * (py[j] - y)
                            side = -s_th * (px[j] - x) + c_th * (py[j] - y)
                            if (0.0 < ahead < hx + clearance + escape_ahead
                                    and abs(side) < hy + clearance):
                                blocked = True
                if not hit and s < people_horizon:
                    t = (s + 1) * dt
                    for j in range(n_people):
                        qx = ppos[j, 0] + pvel[j, 0] * t
                        qy = ppos[j, 1] + pvel[j, 1] * t
                        body = _gap(x, y, c_th, s_th, qx, qy, box, hx, hy) - person_radius
                        if body < limit_people:
                            hit = True
                            break
                        d = math.hypot(x - qx, y - qy) - person_radius
                        if d < limit_style:
                            depth = max(depth, limit_style - d)
                            if first_style == steps:
                                first_style = s
                if hit:
                    first = s
                    break
            firsts[k] = first
            firsts_style[k] = first_style
            style_cost[k] = (100.0 + depth_cost * (depth + room_weight * room_short)
                             if depth > 0.0 or room_short > 0.0 else 0.0)
            cand_v[k] = v
            cand_p[k] = p
            dead[k] = blocked and end_centre < limit_dead
            if k == 0 and first == steps and first_style == steps and not dead[k]:
                own_clean = True
                break
        if own_clean:
            out_v[i] = v0[i]
            out_p[i] = p0[i]
            changed[i] = False
            continue
        # a steering margin counts only in the open (no static return within reach), for a
        # command that is itself safe, and where a command at about its speed keeps the
        # margin; slower commands then breach it
        use_style = not steer_only[i]
        if steer_only[i] and n_pts == 0 and firsts[0] == steps and style_extra[i] > 0.0:
            for k in range(n_cand):
                if (firsts[k] == steps and firsts_style[k] == steps
                        and cand_v[k] >= v0[i] - steer_slack):
                    use_style = True
                    break
        best_k = 0
        best_cost = np.inf
        best_v = v0[i]
        best_p = p0[i]
        for k in range(n_cand):
            v, p = cand_v[k], cand_p[k]
            cost = ((v - v0[i]) / v_max) ** 2 + ((p - p0[i]) / phi_max) ** 2
            if firsts[k] < steps:
                cost += 1000.0 + 10.0 * (steps - firsts[k])
                if cost < best_cost:
                    best_cost, best_k, best_v, best_p = cost, k, v, p
                continue
            if dead[k]:
                cost += dead_cost
            if use_style and style_cost[k] > 0.0:
                cost += style_cost[k]
            elif use_style and steer_only[i] and v < v0[i] - steer_slack:
                cost += 100.0
            if cost < best_cost:
                best_cost, best_k, best_v, best_p = cost, k, v, p
        out_v[i] = best_v
        out_p[i] = best_p
        changed[i] = best_k != 0


class Shield:
    """``filter(obs, actions)``: the actions (N, 2) in [-1, 1] made safe for observations
    (N, OBS_DIM) whose scans were normalised by ``lidar_range`` metres."""

    def __init__(self, config: ShieldConfig, lidar_range: float) -> None:
        self.config = config
        self.lidar_range = float(lidar_range)
        self._speeds = np.linspace(0.0, V_MAX, config.speeds)
        self._turns = np.linspace(-PHI_MAX, PHI_MAX, config.turns)
        self.steps = 0
        """Robot-steps filtered so far."""
        self.changed = 0
        """Of those, the ones whose sent action is the filter's replacement (a smoothed
        command dropped for the policy's own safe one does not count)."""

    def filter(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        x = np.asarray(obs, dtype=np.float64)
        obs2 = np.ascontiguousarray(x.reshape(-1, x.shape[-1]))
        a = np.clip(np.asarray(actions, dtype=np.float64).reshape(-1, 2), -1.0, 1.0)
        c = self.config
        excess = style_excess(obs2[:, PREF_START:PREF_START + 3])
        w = obs2[:, PREF_START:PREF_START + 3]
        # up to the default the steering margin grows from 0; above it the (braking) margin
        # goes on from there to style_people_margin at the corner: one rising line in w_s
        base = c.style_people_base * style_base(w)
        extra = base + np.maximum(c.style_people_margin - base, 0.0) * excess[:, 0]
        steer = excess[:, 0] <= 0.0  # up to the default w the margin steers, never brakes
        smoothed = self._floored(self._hastened(self._smoothed(obs2, a, excess[:, 2]),
                                                excess[:, 1]), excess)
        out, changed = self._check(obs2, smoothed, extra, steer)
        # A smoothed command the filter had to change is dropped for the policy's own: the
        # replacement closest to the smoothed one keeps its straight heading and slows down
        # instead of turning away (training map, smoothness-only w: SR 65 % against 95 %
        # without the deadband; What was tried 33).
        redo = np.flatnonzero(changed & np.any(smoothed != a, axis=1))
        if len(redo):
            out[redo], changed[redo] = self._check(obs2[redo], a[redo], extra[redo],
                                                   steer[redo])
        self.steps += len(obs2)
        self.changed += int(changed.sum())
        return out.astype(np.float32).reshape(np.shape(actions))

    def _smoothed(self, obs2: np.ndarray, a: np.ndarray, excess: np.ndarray) -> np.ndarray:
        """The actions a (N, 2) with the smoothness style of w's ``excess`` (N,): the turn
        blended towards the heading controller in the open (near the corner, the arc), the
        turn deadband, then the blend with the last applied command (VEL)."""
        c = self.config
        a = a.copy()
        arc = corner_share(excess, c.style_arc_from)
        early = arc > 0.0  # near the corner the deadband acts on the policy's own turn
        if c.style_deadband > 0.0:
            self._deadband(a, excess, early)
        if c.style_pursuit > 0.0:
            b = c.style_pursuit * excess
            rows = np.flatnonzero(b > 0.0)
            if len(rows):
                open_ = _nearest_static(obs2[rows], self.lidar_range,
                                        float(c.person_radius)) > c.style_pursuit_open
                rows, share = rows[open_], b[rows[open_]]
                a[rows, 1] = (1.0 - share) * a[rows, 1] + share * self._aim(
                    obs2[rows], a[rows], arc[rows])
        if c.style_deadband > 0.0:
            self._deadband(a, excess, ~early)
        if c.style_smoothing > 0.0:
            b = (c.style_smoothing * excess)[:, None]
            last = np.stack([2.0 * obs2[:, V_INDEX] - 1.0, obs2[:, PHI_INDEX]], axis=-1)
            a = (1.0 - b) * a + b * np.clip(last, -1.0, 1.0)
        return a

    def _hastened(self, a: np.ndarray, excess: np.ndarray) -> np.ndarray:
        """The proposals a (N, 2) with the speed style of w's efficiency ``excess`` (N,)
        (``style_speed``)."""
        share = self.config.style_speed * corner_share(excess, self.config.style_speed_from)
        if not np.any(share > 0.0):
            return a
        out = a.copy()
        out[:, 0] = (1.0 - share) * a[:, 0] + share
        return out

    def _floored(self, a: np.ndarray, excess: np.ndarray) -> np.ndarray:
        """The proposals a (N, 2) with the speed floor of w's ``excess`` (N, 3): the larger of
        its safety and smoothness entries (``style_floor``)."""
        c = self.config
        share = corner_share(np.maximum(excess[:, 0], excess[:, 2]), c.style_floor_from)
        if c.style_floor <= 0.0 or not np.any(share > 0.0):
            return a
        out = a.copy()
        out[:, 0] = np.maximum(a[:, 0], 2.0 * c.style_floor * share / V_MAX - 1.0)
        return out

    def _deadband(self, a: np.ndarray, excess: np.ndarray, rows: np.ndarray) -> None:
        """In place, on the turn commands of ``rows`` (a mask): below d straight on, d..2d
        ramps from 0 to 2d, above 2d unchanged (taking d off every turn slowed the corrections
        that need a full turn: What was tried 33)."""
        d = self.config.style_deadband * excess[rows]
        m = np.abs(a[rows, 1])
        a[rows, 1] = np.sign(a[rows, 1]) * np.where(m < d, 0.0,
                                                    np.where(m < 2.0 * d, 2.0 * (m - d), m))

    def _aim(self, obs2: np.ndarray, a: np.ndarray, arc: np.ndarray) -> np.ndarray:
        """The heading controller's turn command (in [-1, 1]) towards the goal input, for the
        rows of obs2 and their proposals a; ``arc``: the arc's share of it."""
        c = self.config
        bearing = obs2[:, GOAL_ANGLE_INDEX] * math.pi
        rate = np.abs(bearing) / c.style_pursuit_time
        steer = np.clip(np.sign(bearing) * rate / PHI_MAX, -1.0, 1.0)
        v = (a[:, 0] + 1.0) * 0.5 * V_MAX
        share = arc * np.clip(v / c.style_arc_speed, 0.0, 1.0)
        if not np.any(share > 0.0):
            return steer
        lookahead = np.clip(obs2[:, GOAL_DIST_INDEX] * GOAL_DIST_SCALE, *ARC_LOOKAHEAD)
        arc_rate = np.where(np.abs(bearing) > 0.5 * math.pi, PHI_MAX,
                            np.minimum(v * 2.0 * np.abs(np.sin(bearing)) / lookahead, rate))
        along = np.clip(np.sign(bearing) * arc_rate / PHI_MAX, -1.0, 1.0)
        return (1.0 - share) * steer + share * along

    def _check(self, obs2: np.ndarray, a: np.ndarray, extra: np.ndarray,
               steer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The safe actions for a (N, 2) and which rows the filter replaced; ``extra``: the
        style margin from people per row (m), ``steer``: the rows where it only steers."""
        c = self.config
        v0 = np.ascontiguousarray((a[:, 0] + 1.0) * 0.5 * V_MAX)
        p0 = np.ascontiguousarray(a[:, 1] * PHI_MAX)
        n = len(obs2)
        out_v, out_p = np.empty(n), np.empty(n)
        changed = np.zeros(n, dtype=np.bool_)
        box = c.shape == "box"
        _filter(np.ascontiguousarray(obs2), v0, p0, self.lidar_range,
                float(c.box_margin if box else c.clearance),
                float(c.box_people_margin if box else c.people_clearance),
                float(c.people_clearance),
                np.ascontiguousarray(extra, dtype=np.float64),
                np.ascontiguousarray(steer, dtype=np.bool_), STEER_SLACK,
                float(c.style_depth_cost),
                float(c.clearance) + c.turn_room if c.turn_room > 0.0 else 0.0,
                float(c.turn_room_weight), float(c.escape_margin), ESCAPE_SPEED,
                CIRCUMRADIUS + c.escape_margin + ESCAPE_SLACK, ESCAPE_AHEAD, DEAD_END_COST,
                float(c.person_radius), int(c.horizon), int(c.people_horizon), box,
                FOOTPRINT_HALF[0], FOOTPRINT_HALF[1], self._speeds, self._turns, _COS, _SIN,
                DT, V_MAX, PHI_MAX, out_v, out_p, changed)
        out = np.stack([2.0 * out_v / V_MAX - 1.0, out_p / PHI_MAX], axis=-1)
        return np.where(changed[:, None], out, a), changed


def _nearest_static(obs2: np.ndarray, lidar_range: float, person_radius: float) -> np.ndarray:
    """Per row of obs2, the distance (m) from the centre to the nearest LiDAR return that is
    not on a tracked person (within ``person_radius`` + ``PERSON_SHADOW`` of one, as the
    filter leaves those to the people's prediction); inf where there is none."""
    r = obs2[:, SCAN_START:SCAN_START + N_BEAMS] * lidar_range
    x, y = r * _COS, r * _SIN
    keep = r < 0.999 * lidar_range
    for s in range(PEOPLE_SLOTS):
        base = PEOPLE_START + s * PEOPLE_FEATURES
        on = obs2[:, base] > 0.5
        px, py = obs2[:, base + 1:base + 2] * lidar_range, obs2[:, base + 2:base + 3] * lidar_range
        keep &= ~(on[:, None] & (np.hypot(x - px, y - py) < person_radius + PERSON_SHADOW))
    return np.where(keep, r, np.inf).min(axis=1)


SHIELD_CHOICES = {"auto": None, "on": True, "off": False}
"""``--shield`` of the evaluation commands: ``load_policy``'s ``shield`` argument."""


def add_shield_argument(parser: Any) -> None:
    """``--shield auto|on|off`` on an argparse parser (read back with ``shield_choice``)."""
    parser.add_argument("--shield", choices=sorted(SHIELD_CHOICES), default="auto",
                        help="the safety filter (sesn.agents.shield): auto = as the policy "
                             "file was trained (default), on = always, off = never")


def shield_choice(text: str) -> bool | None:
    """``load_policy``'s ``shield`` for a ``--shield`` value."""
    return SHIELD_CHOICES[text]
