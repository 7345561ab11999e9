"""Waypoints from a map the robot builds itself: the way out of dead ends for a map-free policy.

Why: the learned policies have no memory beyond the current scan, and the aisles are where
they fail (docs/learning.md, What was tried 25: 31 % in the test suite's shelving layouts,
most of the rest timeouts): the goal lies behind a shelf row, the straight line leads into
the row or down a closed aisle, and the policy, seeing the goal just past the shelf, stays
there. A pose history in the observation did not help (What was tried 9).

Each robot keeps an evidence grid built only from its own LiDAR scans and odometry (no prior
map): the cell a return falls in gains ``hit`` evidence, the cells a beam passes through lose
``miss`` (so the trail of a walking person clears once the robot sees through it), and
returns on a tracked person (the observation's PEOPLE block) are not entered. Every
``replan_every`` steps an A* search on that grid finds the cheapest path to the goal that the
robot has not yet seen to be blocked: unknown cells count as free (the free-space assumption
of navigation in unknown terrain, as in D* Lite), cells within ``inflate`` of an obstacle
are closed (except right around the robot, which may stand closer to a wall, and the goal)
and cells within ``soft`` pay a surcharge that keeps the path in
the middle of an aisle. While the straight line to the goal crosses no mapped obstacle the
policy gets the goal itself (or, beyond ``reach``, the point ``reach`` metres towards it);
otherwise it is handed the furthest point of that path within
``lookahead`` metres that it sees in a straight line, as its goal: the GOAL block of its
observation is rewritten, nothing else. Once the robot has looked into a closed aisle, the
path leads out of it and round the row.

The policy itself is unchanged (trained with the true goal); only its goal input moves.
Where the policy holds the robot still on the way, the stall recovery of
``sesn.agents.recovery`` (settings ``stall_*`` here, applied by ``Policy.act``) pursues the
waypoint for a moment. The
grid covers the box around the start and the goal with ``margin`` metres on each side; where
the robot is outside it, or no path is found, the true goal is passed through.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np
from numba import njit

from sesn.agents.shield import SHIELD_CHOICES
from sesn.observation import (
    GOAL_ANGLE_INDEX,
    GOAL_DIST_INDEX,
    PEOPLE_FEATURES,
    PEOPLE_SLOTS,
    PEOPLE_START,
    SCAN_START,
    goal_features,
)
from sesn.world.lidar import BEAM_ANGLES, N_BEAMS
from sesn.world.robot import V_MAX

WAYPOINTS_CHOICES = tuple(SHIELD_CHOICES)
"""``--waypoints`` and the policy node's parameter: ``load_policy``'s ``waypoints`` through
``sesn.agents.shield.shield_choice`` (auto: as the policy file says)."""


def add_waypoints_argument(parser: Any) -> None:
    """``--waypoints auto|on|off`` on an argparse parser."""
    parser.add_argument("--waypoints", choices=WAYPOINTS_CHOICES, default="auto",
                        help="the waypoint planner (sesn.agents.waypoints: a map of the "
                             "robot's own scans, the policy aimed along its A* path): auto = "
                             "as the policy file says (default), on = always, off = never")


@dataclass(frozen=True)
class WaypointConfig:
    """The planner's settings (see the module docstring)."""

    cell: float = 0.2
    """Grid resolution, m."""
    margin: float = 8.0
    """The grid reaches this far beyond the box around start and goal, m."""
    lookahead: float = 3.0
    """Path length from the robot to the waypoint handed to the policy, m."""
    sight: bool = True
    """Pass the goal through while the straight line to it keeps ``inflate`` from every
    mapped obstacle (so on open floor the policy drives as without the planner), and else
    hand the furthest path point within ``lookahead`` in such a line of sight (so the
    waypoint never lies behind a corner)."""
    replan_every: int = 10
    """Steps between two searches (the waypoint follows the last path in between)."""
    inflate: float = 0.25
    """Paths keep their cell centres this far from obstacle cells (the footprint's half
    width, 0.2 m, plus a little), m; except within ``near`` of the start and the goal."""
    near: float = 0.6
    """Around the robot and the goal only the obstacle cells themselves are closed, m."""
    soft: float = 0.8
    """Cells closer than this to an obstacle pay up to ``soft_cost`` extra per metre, m."""
    soft_cost: float = 2.0
    """Extra cost factor at ``inflate`` from an obstacle, falling linearly to 0 at ``soft``."""
    hit: int = 3
    """Evidence a return adds to its cell."""
    miss: int = 1
    """Evidence a beam passing through a cell removes."""
    occupied: int = 3
    """Evidence from which a cell is an obstacle."""
    top: int = 9
    """Evidence ceiling (a wall seen for a while takes top / miss passes to clear)."""
    reach: float = 20.0
    """Where the goal is in sight but farther than this, the point this far towards it is
    handed instead (0: no limit), m: policies trained on rooms of 10-30 m stop short of a
    goal 50 m down a long haul."""
    fill: float = 0.0
    """Cells between neighbouring returns at most this far apart are entered too (0: off),
    m; keep it below the narrowest opening the robot must find (1.0 m in the family)."""
    person_radius: float = 0.5
    """Returns within this of a tracked person's centre are not entered, m."""
    hysteresis: float = 0.0
    """A search keeps the last path while it stays clear of every mapped obstacle unless the
    new one is shorter by more than this fraction of the old one's remaining length (0:
    always the new one): without it a robot between two routes of about equal length can
    turn back and forth between them as each turn shows it a little more."""
    unknown_cost: float = 0.0
    """Extra cost factor of a cell no scan has told anything of: above 0 the search prefers
    floor it has seen free to an unseen shortcut (0: the plain free-space assumption)."""
    wall_extend: float = 20.0
    """Walls are straight: a mapped straight run of wall cells (obstacles now, or cells
    whose evidence once reached ``top``) along a grid row or column, at least ``wall_min``
    long, is assumed to go on through the cells no scan has told anything of, up to this far
    beyond each end (0: off), m. The search plans round these assumed stretches, and
    ignores them only where no path exists otherwise; a stretch ends at the first cell a
    beam has seen free, so an opening, once seen, is used."""
    wall_min: float = 2.0
    """The shortest mapped run that ``wall_extend`` takes for a wall, m."""
    wall_hole: float = 0.6
    """A wall's mapped run may have holes up to this wide (cells seen free there by beams
    grazing its face at a shallow angle); with ``wall_extend`` on they are closed, m. Why:
    a path was planned through such a hole in a shelf row's face and the robot drove back
    and forth along the aisle (docs/learning.md, What was tried 31). A 1.0 m opening, the
    narrowest of the layout family, shows at least 4 free cells of 0.2 m, so it stays open."""
    stall_patience: int = 30
    """The stall recovery (``sesn.agents.recovery``, applied by ``Policy.act``): steps in a
    row below ``stall_slow`` after which the robot pursues its waypoint for ``stall_steps``
    steps (0: no recovery)."""
    stall_slow: float = 0.05
    """Applied speed below which a step counts towards a stall, m/s."""
    stall_steps: int = 20
    """Steps of one pursuit."""
    stall_speed: float = 0.5
    """The pursuit's speed once it faces the waypoint, m/s."""

    def __post_init__(self) -> None:
        for name in ("cell", "lookahead", "inflate", "near", "soft", "person_radius"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
                raise ValueError(f"waypoints.{name} must be a finite number > 0, got {value!r}")
        for name in ("margin", "soft_cost", "reach", "fill", "unknown_cost", "hysteresis",
                     "wall_extend", "wall_min", "wall_hole"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0.0):
                raise ValueError(f"waypoints.{name} must be a finite number >= 0, got "
                                 f"{value!r}")
        for name in ("replan_every", "hit", "miss", "occupied", "top", "stall_steps"):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                raise ValueError(f"waypoints.{name} must be an integer >= 1, got {value!r}")
        if (not isinstance(self.stall_patience, int) or isinstance(self.stall_patience, bool)
                or self.stall_patience < 0):
            raise ValueError(f"waypoints.stall_patience must be an integer >= 0, got "
                             f"{self.stall_patience!r}")
        for name in ("stall_slow", "stall_speed"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value)
                    and 0.0 < value <= V_MAX):
                raise ValueError(f"waypoints.{name} must be a speed in (0, {V_MAX}] m/s, got "
                                 f"{value!r}")
        if not isinstance(self.sight, bool):
            raise ValueError(f"waypoints.sight must be true or false, got {self.sight!r}")
        if self.occupied > self.top:
            raise ValueError(f"waypoints.occupied ({self.occupied}) must be <= waypoints.top "
                             f"({self.top})")
        if self.soft < self.inflate:
            raise ValueError(f"waypoints.soft ({self.soft}) must be >= waypoints.inflate "
                             f"({self.inflate})")

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Any, where: str) -> WaypointConfig:
        """From a mapping (a checkpoint's or a config's entry); ValueError naming ``where``."""
        if not isinstance(data, dict):
            raise ValueError(f"{where}: waypoints must be a mapping, got {type(data).__name__}")
        unknown = set(data) - {f.name for f in fields(cls)}
        if unknown:
            raise ValueError(f"{where}: unknown waypoints setting(s) {sorted(unknown)}")
        try:
            return cls(**data)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{where}: {exc}") from exc


_COS = np.cos(BEAM_ANGLES)
_SIN = np.sin(BEAM_ANGLES)
_SQRT2 = math.sqrt(2.0)


@njit(cache=True)
def _integrate(ev: np.ndarray, peak: np.ndarray, stamp: np.ndarray, seen: np.ndarray,
               scan_id: int, ox: float, oy: float, cell: float, x: float, y: float,
               yaw: float, ranges: np.ndarray, max_range: float, people: np.ndarray,
               n_people: int, person_r: float, hit: int, miss: int, top: int,
               cos_b: np.ndarray, sin_b: np.ndarray,
               inner: float, fill: float) -> None:
    """Enter one scan (metres, robot-frame beams) taken at (x, y, yaw) into the grid ``ev``
    (``inner``: half the width, in cells, of the central square a beam must cross to clear
    a cell; ``seen`` marks every cell a return fell in or a beam cleared; ``peak`` keeps the
    most evidence each cell has held: evidence only rises where a return is entered).

    The returns go in first and mark their cells in ``stamp`` with ``scan_id``; a beam then
    clears only cells that no return of the same scan fell in, so beams grazing a wall that
    the scan sees do not erase it."""
    h, w = ev.shape
    cy, sy = math.cos(yaw), math.sin(yaw)
    nb = len(ranges)
    hxs = np.empty(nb)
    hys = np.empty(nb)
    solid = np.zeros(nb, dtype=np.bool_)  # beams whose return is entered: a hit, no person
    for b in range(nb):
        r = ranges[b]
        if r >= max_range - 1e-3:
            continue
        c = cos_b[b] * cy - sin_b[b] * sy
        s = sin_b[b] * cy + cos_b[b] * sy
        hx = x + c * r
        hy = y + s * r
        hxs[b] = hx
        hys[b] = hy
        on_person = False
        for p in range(n_people):
            if (hx - people[p, 0]) ** 2 + (hy - people[p, 1]) ** 2 < person_r * person_r:
                on_person = True
        solid[b] = not on_person
        j = int(math.floor((hx - ox) / cell))
        i = int(math.floor((hy - oy) / cell))
        if 0 <= i < h and 0 <= j < w:
            stamp[i, j] = scan_id  # a person's cell is not cleared by this scan either
            seen[i, j] = True
            if not on_person:
                ev[i, j] = min(ev[i, j] + hit, top)
                peak[i, j] = max(peak[i, j], ev[i, j])
    # Neighbouring returns closer together than ``fill`` lie on one surface (every opening of
    # the family is wider, 1.0 m at least): the cells between them are entered too, so a
    # wall seen at a shallow angle, whose returns are a metre apart, has no holes that a
    # path would be planned through.
    if fill > 0.0:
        for b in range(nb):
            a = (b + 1) % nb
            if not (solid[b] and solid[a]):
                continue
            gap = math.hypot(hxs[a] - hxs[b], hys[a] - hys[b])
            if gap <= cell or gap > fill:
                continue
            n = int(gap / (0.5 * cell)) + 1
            for k in range(1, n):
                t = k / n
                j = int(math.floor((hxs[b] + t * (hxs[a] - hxs[b]) - ox) / cell))
                i = int(math.floor((hys[b] + t * (hys[a] - hys[b]) - oy) / cell))
                if 0 <= i < h and 0 <= j < w and stamp[i, j] != scan_id:
                    stamp[i, j] = scan_id
                    ev[i, j] = min(ev[i, j] + hit, top)
                    peak[i, j] = max(peak[i, j], ev[i, j])
    # A beam clears a cell only where it passes through the cell's inner part: beams that
    # skim along a wall at a shallow angle cross the free sliver of the cells holding the
    # wall's face, and would erase the wall the robot drives along.
    step = 0.4 * cell
    for b in range(nb):
        r = ranges[b]
        c = cos_b[b] * cy - sin_b[b] * sy
        s = sin_b[b] * cy + cos_b[b] * sy
        free_to = r - cell if r < max_range - 1e-3 else r
        last = -1
        t = 0.0
        while t < free_to:
            fx = (x + c * t - ox) / cell
            fy = (y + s * t - oy) / cell
            j = int(math.floor(fx))
            i = int(math.floor(fy))
            if (0 <= i < h and 0 <= j < w and abs(fx - j - 0.5) < inner
                    and abs(fy - i - 0.5) < inner):
                k = i * w + j
                if k != last and stamp[i, j] != scan_id:
                    ev[i, j] = max(ev[i, j] - miss, 0)
                    seen[i, j] = True
                last = k
            t += step


@njit(cache=True)
def _straight_walls(ev: np.ndarray, peak: np.ndarray, seen: np.ndarray, occupied: int,
                    solid: int, min_cells: int, max_cells: int, gap: int) -> np.ndarray:
    """``ev`` with the assumed continuations of the straight walls entered as obstacles
    (``WaypointConfig.wall_extend``): along every grid row and column, a run of wall cells
    at least ``min_cells`` long (holes of up to ``gap`` cells allowed, as in a face seen at
    a shallow angle) is extended through unseen cells, up to ``max_cells`` beyond each end,
    and its holes are closed (beams grazing the face, not doors: a path planned through one
    turns into the wall). A wall cell is an obstacle now (``ev`` >= ``occupied``) or one
    whose evidence once reached ``solid`` (``peak``): beams grazing a shelf row's face from
    inside the aisle wear its far cells down faster than its sparse returns build them up,
    and a face that comes and goes made the path flip between the aisle's two ends."""
    h, w = ev.shape
    out = ev.copy()
    for axis in range(2):
        lines = h if axis == 0 else w
        length = w if axis == 0 else h
        for a in range(lines):
            k = 0
            while k < length:
                i, j = (a, k) if axis == 0 else (k, a)
                if ev[i, j] < occupied and peak[i, j] < solid:
                    k += 1
                    continue
                first = k
                last = k
                m = k + 1
                while m < length and m - last <= gap + 1:
                    i, j = (a, m) if axis == 0 else (m, a)
                    if ev[i, j] >= occupied or peak[i, j] >= solid:
                        last = m
                    m += 1
                k = last + 1
                if last - first + 1 < min_cells:
                    continue
                for m in range(first + 1, last):
                    i, j = (a, m) if axis == 0 else (m, a)
                    out[i, j] = max(out[i, j], occupied)
                for direction in (-1, 1):
                    m = first - 1 if direction < 0 else last + 1
                    steps = 0
                    while 0 <= m < length and steps < max_cells:
                        i, j = (a, m) if axis == 0 else (m, a)
                        if seen[i, j]:
                            break
                        out[i, j] = occupied
                        m += direction
                        steps += 1
    return out


@njit(cache=True)
def _clearance(ev: np.ndarray, occupied: int, cell: float, cap: float) -> np.ndarray:
    """Distance (m, at most ``cap``) from each cell to the nearest obstacle cell: a two-pass
    chamfer transform (steps 1 and sqrt 2)."""
    h, w = ev.shape
    d = np.full((h, w), cap)
    diag = _SQRT2 * cell
    for i in range(h):
        for j in range(w):
            if ev[i, j] >= occupied:
                d[i, j] = 0.0
                continue
            v = d[i, j]
            if i > 0:
                v = min(v, d[i - 1, j] + cell)
                if j > 0:
                    v = min(v, d[i - 1, j - 1] + diag)
                if j < w - 1:
                    v = min(v, d[i - 1, j + 1] + diag)
            if j > 0:
                v = min(v, d[i, j - 1] + cell)
            d[i, j] = v
    for i in range(h - 1, -1, -1):
        for j in range(w - 1, -1, -1):
            v = d[i, j]
            if i < h - 1:
                v = min(v, d[i + 1, j] + cell)
                if j > 0:
                    v = min(v, d[i + 1, j - 1] + diag)
                if j < w - 1:
                    v = min(v, d[i + 1, j + 1] + diag)
            if j < w - 1:
                v = min(v, d[i, j + 1] + cell)
            d[i, j] = v
    return d


@njit(cache=True)
def _heap_push(keys: np.ndarray, items: np.ndarray, size: int, key: float, item: int) -> int:
    k = size
    keys[k] = key
    items[k] = item
    while k > 0:
        parent = (k - 1) // 2
        if keys[parent] <= keys[k]:
            break
        keys[parent], keys[k] = keys[k], keys[parent]
        items[parent], items[k] = items[k], items[parent]
        k = parent
    return size + 1


@njit(cache=True)
def _heap_pop(keys: np.ndarray, items: np.ndarray, size: int) -> int:
    """Removes the smallest entry (left at index ``size - 1``); returns the new size."""
    size -= 1
    keys[0], keys[size] = keys[size], keys[0]
    items[0], items[size] = items[size], items[0]
    k = 0
    while True:
        left = 2 * k + 1
        if left >= size:
            break
        m = left
        if left + 1 < size and keys[left + 1] < keys[left]:
            m = left + 1
        if keys[k] <= keys[m]:
            break
        keys[m], keys[k] = keys[k], keys[m]
        items[m], items[k] = items[k], items[m]
        k = m
    return size


@njit(cache=True)
def _astar(clear: np.ndarray, cell: float, start: int, goal: int, inflate: float,
           near: float, soft: float, soft_cost: float, seen: np.ndarray,
           unknown_cost: float) -> np.ndarray:
    """Cell indices of the cheapest 8-connected path start -> goal (empty when none).

    Cells within ``inflate`` of an obstacle are closed, except within ``near`` of the start
    and the goal (a robot beside a wall must get out; a goal may lie near one); obstacle
    cells themselves are closed everywhere."""
    h, w = clear.shape
    n = h * w
    g = np.full(n, np.inf)
    parent = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    cap = 8 * n + 1
    keys = np.empty(cap)
    items = np.empty(cap, dtype=np.int64)
    gi, gj = goal // w, goal % w
    si, sj = start // w, start % w
    near_cells = (near / cell) ** 2
    g[start] = 0.0
    size = _heap_push(keys, items, 0, 0.0, start)
    di = (-1, -1, -1, 0, 0, 1, 1, 1)
    dj = (-1, 0, 1, -1, 1, -1, 0, 1)
    found = False
    while size > 0:
        size = _heap_pop(keys, items, size)
        u = items[size]
        if closed[u]:
            continue
        if u == goal:
            found = True
            break
        closed[u] = True
        ui, uj = u // w, u % w
        for k in range(8):
            vi, vj = ui + di[k], uj + dj[k]
            if vi < 0 or vi >= h or vj < 0 or vj >= w:
                continue
            v = vi * w + vj
            if closed[v]:
                continue
            c = clear[vi, vj]
            if c <= 0.0:
                continue  # an obstacle cell itself
            if c < inflate:
                if (min((vi - si) ** 2 + (vj - sj) ** 2, (vi - gi) ** 2 + (vj - gj) ** 2)
                        > near_cells):
                    continue
                factor = 1.0 + soft_cost
            elif c < soft:
                factor = 1.0 + soft_cost * (soft - c) / (soft - inflate)
            else:
                factor = 1.0
            if not seen[vi, vj]:
                factor += unknown_cost
            length = cell * (_SQRT2 if di[k] != 0 and dj[k] != 0 else 1.0)
            cand = g[u] + length * factor
            if cand < g[v] and size < cap:
                g[v] = cand
                parent[v] = u
                ai, aj = abs(vi - gi), abs(vj - gj)
                hcost = cell * (max(ai, aj) + (_SQRT2 - 1.0) * min(ai, aj))
                size = _heap_push(keys, items, size, cand + hcost, v)
    if not found:
        return np.empty(0, dtype=np.int64)
    count = 1
    u = goal
    while u != start:
        u = parent[u]
        count += 1
    path = np.empty(count, dtype=np.int64)
    u = goal
    for k in range(count - 1, -1, -1):
        path[k] = u
        u = parent[u]
    return path


@njit(cache=True)
def _visible(clear: np.ndarray, ox: float, oy: float, cell: float, x0: float, y0: float,
             x1: float, y1: float, inflate: float, near: float) -> bool:
    """Whether the segment (x0, y0) -> (x1, y1) keeps ``inflate`` from every obstacle cell
    of the map; over its first ``near`` metres (the robot may stand closer) it need only
    miss the obstacle cells themselves (a waypoint seen across a door jamb's corner beside
    the robot had it drive at the jamb and stand there)."""
    h, w = clear.shape
    length = math.hypot(x1 - x0, y1 - y0)
    n = int(length / (0.5 * cell)) + 1
    for k in range(n + 1):
        t = k / n
        need = 1e-9 if t * length < near else inflate
        j = int(math.floor((x0 + t * (x1 - x0) - ox) / cell))
        i = int(math.floor((y0 + t * (y1 - y0) - oy) / cell))
        if 0 <= i < h and 0 <= j < w and clear[i, j] < need:
            return False
    return True


class _Map:
    """One robot's evidence grid, goal and last path."""

    def __init__(self, config: WaypointConfig, pose: np.ndarray, goal: np.ndarray) -> None:
        m = config.margin
        lo = np.minimum(pose[:2], goal) - m
        hi = np.maximum(pose[:2], goal) + m
        self.origin = lo
        shape = np.maximum(np.ceil((hi - lo) / config.cell).astype(np.int64), 1)
        self.ev = np.zeros((int(shape[1]), int(shape[0])), dtype=np.int64)
        self.stamp = np.zeros(self.ev.shape, dtype=np.int64)
        self.seen = np.zeros(self.ev.shape, dtype=np.bool_)
        """Cells some scan has told something of (a return or a beam through them)."""
        self.peak = np.zeros(self.ev.shape, dtype=np.int64)
        """The most evidence each cell has held (``_straight_walls``)."""
        self.scans = 0
        self.goal = np.array(goal, dtype=np.float64)
        self.path = np.empty((0, 2))
        self.clear = np.zeros((1, 1))
        """Distance to the nearest obstacle cell at the last search (``_clearance``)."""
        self.along = 0
        """Index of the path point nearest the robot at the last step."""
        self.age = 0
        """Steps since the last search."""
        self.last_xy = np.array(pose[:2], dtype=np.float64)

    def cell_of(self, xy: np.ndarray, cell: float) -> int:
        """Flat index of the cell holding ``xy``, or -1 outside the grid."""
        h, w = self.ev.shape
        j = int(math.floor((xy[0] - self.origin[0]) / cell))
        i = int(math.floor((xy[1] - self.origin[1]) / cell))
        if 0 <= i < h and 0 <= j < w:
            return i * w + j
        return -1


class WaypointPlanner:
    """``steer(obs, poses, goals)``: the observations with their GOAL block aimed at each
    robot's waypoint; see the module docstring. One map per robot (``n`` of them), started
    afresh by ``reset(i)`` (and whenever robot i's goal changes or its pose jumps)."""

    def __init__(self, n: int, config: WaypointConfig, lidar_range: float) -> None:
        self.config = config
        self.lidar_range = float(lidar_range)
        self.maps: list[_Map | None] = [None] * n
        self.searches = 0
        """A* searches run so far."""
        self.steered = 0
        """Robot-steps whose goal was replaced by a waypoint."""

    def reset(self, i: int) -> None:
        """Forget robot i's map (its episode ended)."""
        self.maps[i] = None

    def waypoint(self, i: int) -> np.ndarray | None:
        """Robot i's current waypoint (map frame), or None where its goal is passed through."""
        mp = self.maps[i]
        if mp is None or len(mp.path) == 0:
            return None
        return self._ahead(mp)

    def steer(self, obs: np.ndarray, poses: np.ndarray, goals: np.ndarray,
              restarted: Sequence[int] = ()) -> np.ndarray:
        """Observations (N, OBS_DIM) -> a copy with GOAL aimed at the waypoints; ``poses``
        (N, 3) the robots' odometry (x, y, yaw), ``goals`` (N, 2) their goals (map frame);
        the robots in ``restarted`` began a new episode (their maps are forgotten first)."""
        for i in restarted:
            self.reset(i)
        x = np.array(obs, dtype=np.float32, copy=True)
        batch = x.reshape(-1, x.shape[-1])
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        goals = np.asarray(goals, dtype=np.float64).reshape(-1, 2)
        if not (len(batch) == len(poses) == len(goals) == len(self.maps)):
            raise ValueError(f"steer needs {len(self.maps)} observations, poses and goals, got "
                             f"{len(batch)}, {len(poses)}, {len(goals)}")
        c = self.config
        for i in range(len(batch)):
            pose, goal = poses[i], goals[i]
            mp = self.maps[i]
            if (mp is None or abs(mp.goal[0] - goal[0]) > 1e-6 or abs(mp.goal[1] - goal[1]) > 1e-6
                    or math.hypot(pose[0] - mp.last_xy[0], pose[1] - mp.last_xy[1]) > 1.0):
                mp = self.maps[i] = _Map(c, pose, goal)
                mp.age = c.replan_every  # search on the first step
            mp.last_xy = pose[:2].copy()
            self._enter_scan(mp, batch[i], pose)
            if mp.age >= c.replan_every:
                self._search(mp, pose)
            mp.age += 1
            if len(mp.path) == 0:
                continue
            target = self._ahead(mp, pose)
            if target is None:
                continue
            d, angle = goal_features(pose[0], pose[1], pose[2], target)
            batch[i, GOAL_DIST_INDEX] = d
            batch[i, GOAL_ANGLE_INDEX] = angle
            self.steered += 1
        return x

    def _enter_scan(self, mp: _Map, row: np.ndarray, pose: np.ndarray) -> None:
        c = self.config
        ranges = np.ascontiguousarray(row[SCAN_START:SCAN_START + N_BEAMS],
                                      dtype=np.float64) * self.lidar_range
        people = np.zeros((PEOPLE_SLOTS, 2))
        n_people = 0
        cy, sy = math.cos(pose[2]), math.sin(pose[2])
        for k in range(PEOPLE_SLOTS):
            base = PEOPLE_START + k * PEOPLE_FEATURES
            if row[base] < 0.5:
                continue
            fwd = float(row[base + 1]) * self.lidar_range
            left = float(row[base + 2]) * self.lidar_range
            people[n_people] = (pose[0] + cy * fwd - sy * left, pose[1] + sy * fwd + cy * left)
            n_people += 1
        mp.scans += 1
        _integrate(mp.ev, mp.peak, mp.stamp, mp.seen, mp.scans, float(mp.origin[0]),
                   float(mp.origin[1]), c.cell,
                   float(pose[0]), float(pose[1]), float(pose[2]), ranges, self.lidar_range,
                   people, n_people, c.person_radius, c.hit, c.miss, c.top, _COS, _SIN, 0.3,
                   c.fill)

    def _search(self, mp: _Map, pose: np.ndarray) -> None:
        c = self.config
        mp.age = 0
        start = mp.cell_of(pose[:2], c.cell)
        goal = mp.cell_of(mp.goal, c.cell)
        if start < 0 or goal < 0:
            mp.path = np.empty((0, 2))
            return
        # with the assumed walls first; the plain map where they leave no way
        grids = [mp.ev]
        if c.wall_extend > 0.0:
            grids.insert(0, _straight_walls(mp.ev, mp.peak, mp.seen, c.occupied,
                                            c.top,
                                            max(int(round(c.wall_min / c.cell)), 1),
                                            int(round(c.wall_extend / c.cell)),
                                            int(c.wall_hole / c.cell + 1e-9)))
        for grid in grids:
            clear = mp.clear = _clearance(grid, c.occupied, c.cell, c.soft + c.cell)
            cells = _astar(clear, c.cell, start, goal, c.inflate, c.near, c.soft,
                           c.soft_cost, mp.seen, c.unknown_cost)
            self.searches += 1
            if len(cells) > 0:
                break
        if len(cells) == 0:
            mp.path = np.empty((0, 2))
            return
        w = mp.ev.shape[1]
        pts = np.stack([mp.origin[0] + (cells % w + 0.5) * c.cell,
                        mp.origin[1] + (cells // w + 0.5) * c.cell], axis=-1)
        pts[0] = pose[:2]
        pts[-1] = mp.goal
        if c.hysteresis > 0.0 and len(mp.path) > 1 and self._still_clear(mp, pose):
            rest = mp.path[mp.along:]
            old = float(np.sum(np.hypot(*np.diff(rest, axis=0).T)))
            old += float(math.hypot(rest[0, 0] - pose[0], rest[0, 1] - pose[1]))
            new = float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))
            if new >= (1.0 - c.hysteresis) * old:
                return  # the last path stays
        mp.path = pts
        mp.along = 0

    def _still_clear(self, mp: _Map, pose: np.ndarray) -> bool:
        """The last path, from the point nearest the robot on, keeps ``inflate`` from every
        obstacle cell of the map now (except near the robot and the goal)."""
        c = self.config
        rest = mp.path[mp.along:]
        h, w = mp.clear.shape
        j = np.floor((rest[:, 0] - mp.origin[0]) / c.cell).astype(np.int64)
        i = np.floor((rest[:, 1] - mp.origin[1]) / c.cell).astype(np.int64)
        if np.any((i < 0) | (i >= h) | (j < 0) | (j >= w)):
            return False
        near = np.minimum(np.hypot(rest[:, 0] - pose[0], rest[:, 1] - pose[1]),
                          np.hypot(rest[:, 0] - mp.goal[0], rest[:, 1] - mp.goal[1])) <= c.near
        return bool(np.all(near | (mp.clear[i, j] >= c.inflate)))

    def _ahead(self, mp: _Map, pose: np.ndarray | None = None) -> np.ndarray | None:
        """The path point ``lookahead`` beyond the one nearest the robot, or (``sight``) the
        furthest point up to there that the robot sees in a straight line; None when that is
        the goal, or (``sight``) when the goal itself is in sight (the true goal is then passed
        through)."""
        c = self.config
        track = pose is not None
        x, y = (float(pose[0]), float(pose[1])) if pose is not None else (0.0, 0.0)
        mp.along, end = _ahead_index(mp.path, mp.along, track, x, y, c.lookahead,
                                     c.sight and track, mp.clear, float(mp.origin[0]),
                                     float(mp.origin[1]), c.cell, c.inflate, c.near)
        if end >= 0:
            return mp.path[end]
        if pose is None or c.reach <= 0.0:
            return None
        d = math.hypot(mp.goal[0] - x, mp.goal[1] - y)
        if d <= c.reach:
            return None
        return np.array([x + (mp.goal[0] - x) * c.reach / d, y + (mp.goal[1] - y) * c.reach / d])


@njit(cache=True)
def _ahead_index(path: np.ndarray, along: int, track: bool, x: float, y: float,
                 lookahead: float, sight: bool, clear: np.ndarray, ox: float, oy: float,
                 cell: float, inflate: float, near: float) -> tuple[int, int]:
    """(the path index nearest the robot, the waypoint's index or -1 for the goal itself):
    ``WaypointPlanner._ahead``'s arithmetic."""
    n = len(path)
    if track:
        # the nearest path point, searched a little ahead of the last one (monotone)
        best, best_d = along, np.inf
        for k in range(along, min(n, along + 40)):
            d = (path[k, 0] - x) ** 2 + (path[k, 1] - y) ** 2
            if d < best_d:
                best, best_d = k, d
        along = best
    if along >= n - 1:
        return along, -1
    if sight and _visible(clear, ox, oy, cell, x, y, path[n - 1, 0], path[n - 1, 1], inflate,
                          near):
        return along, -1  # nothing mapped in the way: the policy drives to the goal itself
    run = 0.0
    end = n - 1
    for k in range(along + 1, n):
        run += math.hypot(path[k, 0] - path[k - 1, 0], path[k, 1] - path[k - 1, 1])
        if run >= lookahead:
            end = k
            break
    if sight:
        while end > along + 1 and not _visible(clear, ox, oy, cell, x, y, path[end, 0],
                                               path[end, 1], inflate, near):
            end -= 1
    return along, (-1 if end == n - 1 else end)
