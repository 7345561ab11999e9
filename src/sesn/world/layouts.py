"""Procedural factory layouts: a seeded family of training, validation and test worlds.

``generate_layout(kind, seed, **params)`` builds one world of a layout kind; every parameter not
given is drawn from the kind's range with the seed. Kinds (``LAYOUT_KINDS``):

* ``open``: open floor with clutter from sparse to denser than the paper's difficult map;
* ``shelving``: parallel shelving rows with aisles of 1.4-2.5 m, the goal at the far end of an
  aisle, people walking along the aisles;
* ``doorways``: a hall divided by 1-3 interior walls with doorways of 1.0-1.6 m;
* ``gap``: one wall across the hall with a single gap of 1.0-1.6 m;
* ``pocket``: a U-shaped pocket of shelves opening towards the robot, the goal behind it, and
  dead-end corridors;
* ``long_haul``: a hall of 60-80 m with the goal at the far end;
* ``crowd``: an open hall with 12-25 walking people, reactive and oblivious.

Each world is mirrored and transposed at random, so no side or direction is special. Its default
start and goal are the kind's characteristic task (an aisle's far end, the room behind the last
wall); its step limit allows three times the certified shortest path at full speed (at least
1500 steps). Every world is certified: a grid path for the footprint (circumradius + 5 cm) joins
start and goal (``sesn.world.planning``), and people's routes keep their radius + 0.15 m from
obstacles. A layout that fails is drawn again from the same seeded stream.

An impossible request (a passage narrower than the footprint can pass, more people than the
free floor holds) raises ``LayoutError`` naming the parameter and its limit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from sesn.world.generate import place_obstacles, route_clear
from sesn.world.geodesic import Reachability
from sesn.world.planning import DEFAULT_INFLATION
from sesn.world.robot import DT, V_MAX
from sesn.world.scenario import WALL_KIND, Obstacle, Person, Scenario, SpeedZone, scenario_from_dict

LAYOUT_KINDS = ("open", "shelving", "doorways", "gap", "pocket", "long_haul", "crowd")
"""The layout kinds of the family."""
MIN_PASSAGE = 2.0 * DEFAULT_INFLATION + 0.1
"""Narrowest aisle, doorway or gap the certified footprint can pass on the 0.1 m grid, metres."""
FLOOR_PER_PERSON = 6.0
"""Free floor each walking person needs, m^2 (more people than free floor / this is refused)."""
MIN_STEP_LIMIT = 1500
"""Smallest step limit of a generated world (the paper's maps have 1500)."""
MAX_ATTEMPTS = 30
"""Layouts drawn per world before giving up."""
TASK_CLEARANCE = 0.6
"""Start and goal keep at least this distance from obstacles and walls, metres."""
WALL_T = 0.2
"""Thickness of interior walls, metres."""


class LayoutError(ValueError):
    """An impossible generator request; the message names the parameter and the limit."""


# ------------------------------------------------------------------ parameters and their ranges

RANGES: dict[str, dict[str, tuple[float, float]]] = {
    "open": {"width": (15, 30), "length": (20, 40), "density": (0.003, 0.03),
             "people": (0, 12)},
    "shelving": {"width": (16, 30), "length": (20, 36), "aisle": (1.4, 2.5),
                 "rack_depth": (0.8, 2.0), "people": (0, 8)},
    "doorways": {"width": (14, 25), "length": (24, 44), "walls": (1, 3), "door": (1.0, 1.6),
                 "density": (0.0, 0.01), "people": (0, 8)},
    "gap": {"width": (12, 25), "length": (16, 30), "gap": (1.0, 1.6), "density": (0.0, 0.01),
            "people": (0, 6)},
    "pocket": {"width": (15, 25), "length": (22, 34), "pocket_width": (2.0, 5.0),
               "pocket_depth": (3.0, 7.0), "dead_ends": (0, 2), "people": (0, 6)},
    "long_haul": {"width": (10, 20), "length": (60, 80), "density": (0.003, 0.012),
                  "people": (0, 10)},
    "crowd": {"width": (18, 25), "length": (25, 35), "density": (0.0, 0.006),
              "people": (12, 25)},
}
"""Range of every parameter of every kind (integers where both ends are)."""
INTEGER_PARAMS = ("people", "walls", "dead_ends")


def _draw(kind: str, rng: np.random.Generator, given: dict[str, Any]) -> dict[str, float]:
    ranges = RANGES[kind]
    unknown = sorted(set(given) - set(ranges))
    if unknown:
        raise LayoutError(f"layout {kind!r}: unknown parameter(s) {unknown}; "
                          f"known: {sorted(ranges)}")
    params: dict[str, float] = {}
    for name, (lo, hi) in ranges.items():  # always draw, so a given value keeps the stream
        if name in INTEGER_PARAMS:
            value: float = int(rng.integers(int(lo), int(hi) + 1))
        else:
            value = float(rng.uniform(lo, hi))
        if name in given:
            value = given[name]
            if isinstance(value, bool) or not isinstance(value, int | float) \
                    or not math.isfinite(value) or value < 0:
                raise LayoutError(f"layout {kind!r}: {name} must be a non-negative number, "
                                  f"got {value!r}")
        params[name] = value
    for name in ("aisle", "door", "gap", "pocket_width"):
        if name in params and params[name] < MIN_PASSAGE:
            raise LayoutError(f"layout {kind!r}: {name}={params[name]:g} m is narrower than the "
                              f"footprint can pass (limit {MIN_PASSAGE:.2f} m)")
    for name in ("width", "length"):
        if params[name] < 6.0:
            raise LayoutError(f"layout {kind!r}: {name}={params[name]:g} m is below the "
                              f"smallest hall (limit 6 m)")
    return params


# ------------------------------------------------------------------ building blocks


def _box(kind: str, x0: float, y0: float, x1: float, y1: float) -> Obstacle:
    """An axis-aligned box obstacle spanning [x0, x1] x [y0, y1]."""
    return Obstacle(kind, "box", 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0, x1 - x0, y1 - y0)


def _wall_x(y: float, x0: float, x1: float) -> Obstacle:
    """A wall along x at height y from x0 to x1."""
    return _box(WALL_KIND, x0, y - WALL_T / 2, x1, y + WALL_T / 2)


def _wall_with_openings(y: float, width: float, openings: list[tuple[float, float]]
                        ) -> list[Obstacle]:
    """Wall pieces across the hall at y, leaving the (x0, x1) openings free."""
    pieces, x = [], 0.0
    for a, b in sorted(openings):
        if a - x > 0.05:
            pieces.append(_wall_x(y, x, a))
        x = b
    if width - x > 0.05:
        pieces.append(_wall_x(y, x, width))
    return pieces


def _clutter(rng: np.random.Generator, bounds: tuple[float, float, float, float],
             density: float, keepout: list[tuple[float, float, float]],
             existing: list[Obstacle], min_gap: float = 1.2) -> list[Obstacle]:
    """Random factory obstacles at ``density`` per m^2 that keep min_gap from existing ones."""
    from sesn.world.generate import obstacle_gap

    x0, y0, x1, y1 = bounds
    count = int(round(density * (x1 - x0) * (y1 - y0)))
    placed: list[Obstacle] = []
    for _ in range(count):
        try:
            (o,) = place_obstacles(rng, bounds, 1, keepout, min_gap, max_tries=200)
        except RuntimeError:
            break
        if all(obstacle_gap(o, p) >= min_gap for p in existing + placed):
            placed.append(o)
    return placed


def _people(rng: np.random.Generator, scn: Scenario, count: int,
            route_maker: Callable[[np.random.Generator], list[tuple[float, float]]],
            oblivious_share: float = 0.2) -> list[Person]:
    """``count`` people on routes from route_maker whose legs are clear of obstacles."""
    x0, y0, x1, y1 = scn.bounds
    people: list[Person] = []
    for _ in range(400 * max(count, 1)):
        if len(people) == count:
            break
        route = [(round(float(np.clip(px, x0 + 0.6, x1 - 0.6)), 4),
                  round(float(np.clip(py, y0 + 0.6, y1 - 0.6)), 4)) for px, py in route_maker(rng)]
        if math.dist(route[0], route[-1]) < 1.0 and len(route) == 2:
            continue
        if not route_clear(scn, route, 0.25, loop=False):
            continue
        behaviour = "oblivious" if rng.random() < oblivious_share else "reactive"
        people.append(Person(tuple(route), round(float(rng.uniform(0.4, 1.2)), 3), 0.25,
                             behaviour, False))
    return people


def _crossing_routes(width: float, length: float) -> Callable[[np.random.Generator],
                                                              list[tuple[float, float]]]:
    """Routes across or along the hall, two or three waypoints."""

    def make(rng: np.random.Generator) -> list[tuple[float, float]]:
        if rng.random() < 0.6:  # across the hall
            y = rng.uniform(2.0, length - 2.0)
            return [(rng.uniform(0.5, 3.0), y + rng.uniform(-2, 2)),
                    (rng.uniform(0.3, 0.7) * width, y + rng.uniform(-2, 2)),
                    (width - rng.uniform(0.5, 3.0), y + rng.uniform(-2, 2))]
        x = rng.uniform(1.0, width - 1.0)
        y = rng.uniform(2.0, length - 8.0)
        return [(x, y), (x + rng.uniform(-2, 2), y + rng.uniform(4, 10))]

    return make


def _zone(rng: np.random.Generator, width: float, length: float) -> tuple[SpeedZone, ...]:
    """With probability 0.3 one speed zone of 4-8 m x 3-6 m somewhere in the hall."""
    if rng.random() >= 0.3:
        return ()
    w, h = rng.uniform(4, min(8, width - 1)), rng.uniform(3, min(6, length - 1))
    x, y = rng.uniform(0.5, width - w - 0.5), rng.uniform(0.5, length - h - 0.5)
    v = round(float(rng.uniform(0.4, 0.6)), 2)
    return (SpeedZone("slow", v, ((x, y), (x + w, y), (x + w, y + h), (x, y + h))),)


# ------------------------------------------------------------------ the kinds
# Each returns (obstacles, people route maker, start (x, y), goal (x, y), zones) in a hall of
# width x length with the task running from low y to high y (before the random transform).

Layout = tuple[list[Obstacle], Callable[..., Any], tuple[float, float], tuple[float, float],
               tuple[SpeedZone, ...]]


def _open(rng: np.random.Generator, p: dict[str, float]) -> Layout:
    w, length = p["width"], p["length"]
    start = (rng.uniform(1.5, w - 1.5), rng.uniform(1.5, 3.0))
    goal = (rng.uniform(1.5, w - 1.5), rng.uniform(length - 3.0, length - 1.5))
    obstacles = _clutter(rng, (0.0, 0.0, w, length), p["density"],
                         [(*start, 2.5), (*goal, 2.5)], [], min_gap=1.2)
    return obstacles, _crossing_routes(w, length), start, goal, _zone(rng, w, length)


def _shelving(rng: np.random.Generator, p: dict[str, float]) -> Layout:
    w, length, aisle, depth = p["width"], p["length"], p["aisle"], p["rack_depth"]
    bottom = rng.uniform(3.5, 5.0)          # open cross aisle where the robot starts
    top_open = bool(rng.random() < 0.5)     # aisles open at the far end, or closed by the wall
    y_end = length - (rng.uniform(2.0, 3.0) if top_open else 0.0)
    side = rng.uniform(1.5, 2.5)            # side aisle along the walls
    obstacles: list[Obstacle] = []
    aisles: list[float] = []                # x of aisle centres
    x = side
    while x + depth <= w - side:
        # one rack row from y = bottom to y_end, split into units with occasional cross gaps
        y = bottom
        while y < y_end - 0.5:
            unit = min(rng.uniform(3.0, 6.0), y_end - y)
            obstacles.append(_box("shelving_unit", x, y, x + depth, y + unit))
            y += unit
            if rng.random() < 0.25:
                y += rng.uniform(1.2, 2.0)  # a cross gap between units
        if x + depth + aisle + depth <= w - side:
            aisles.append(x + depth + aisle / 2)
        x += depth + aisle
    if not aisles:
        raise LayoutError(f"layout 'shelving': width={w:g} m holds no aisle of {aisle:g} m "
                          f"between racks of {depth:g} m")
    ax = aisles[int(rng.integers(len(aisles)))]
    goal_y = y_end - rng.uniform(0.8, 2.0) if not top_open else y_end - rng.uniform(1.0, 2.5)
    goal = (ax, goal_y)
    start = (rng.uniform(1.5, w - 1.5), rng.uniform(1.0, bottom - 1.0))

    def routes(r: np.random.Generator) -> list[tuple[float, float]]:
        if r.random() < 0.6:  # along an aisle
            x_a = aisles[int(r.integers(len(aisles)))] + r.uniform(-0.2, 0.2)
            y_a = r.uniform(bottom, y_end - 4.0)
            return [(x_a, y_a), (x_a, min(y_end - 0.5, y_a + r.uniform(3, 10)))]
        y_c = r.uniform(0.8, bottom - 0.8)  # across the cross aisle
        return [(r.uniform(0.5, 3.0), y_c), (w - r.uniform(0.5, 3.0), y_c)]

    return obstacles, routes, start, goal, _zone(rng, w, length)


def _doorways(rng: np.random.Generator, p: dict[str, float]) -> Layout:
    w, length, n_walls = p["width"], p["length"], int(p["walls"])
    if n_walls < 1:
        raise LayoutError("layout 'doorways': walls must be at least 1")
    room = length / (n_walls + 1)
    if room < 5.0:
        raise LayoutError(f"layout 'doorways': length={length:g} m leaves rooms of {room:.1f} m "
                          f"for walls={n_walls} (limit 5 m per room)")
    obstacles: list[Obstacle] = []
    wall_ys = []
    for k in range(1, n_walls + 1):
        y = k * room + rng.uniform(-0.15, 0.15) * room
        wall_ys.append(y)
        doors: list[tuple[float, float]] = []
        for j in range(int(rng.integers(1, 3))):
            door = p["door"] if j == 0 else rng.uniform(1.0, 1.6)
            a = rng.uniform(0.5, w - door - 0.5)
            if all(a > b1 + 1.0 or a + door < b0 - 1.0 for b0, b1 in doors):
                doors.append((a, a + door))
        obstacles += _wall_with_openings(y, w, doors)
    edges = [0.0, *wall_ys, length]
    for k in range(len(edges) - 1):  # light clutter inside each room
        obstacles += _clutter(rng, (0.0, edges[k] + 0.3, w, edges[k + 1] - 0.3), p["density"],
                              [], obstacles, min_gap=1.2)
    start = (rng.uniform(1.5, w - 1.5), rng.uniform(1.0, min(3.0, wall_ys[0] - 1.0)))
    goal = (rng.uniform(1.5, w - 1.5), rng.uniform(max(wall_ys[-1] + 1.0, length - 3.0),
                                                   length - 1.0))

    def routes(r: np.random.Generator) -> list[tuple[float, float]]:
        k = int(r.integers(len(edges) - 1))
        y = r.uniform(edges[k] + 1.0, edges[k + 1] - 1.0)
        return [(r.uniform(0.5, 3.0), y), (w - r.uniform(0.5, 3.0), y + r.uniform(-1, 1))]

    return obstacles, routes, start, goal, _zone(rng, w, length)


def _gap(rng: np.random.Generator, p: dict[str, float]) -> Layout:
    w, length, gap = p["width"], p["length"], p["gap"]
    y = length * rng.uniform(0.4, 0.6)
    a = rng.uniform(0.5, w - gap - 0.5)
    obstacles = _wall_with_openings(y, w, [(a, a + gap)])
    for lo, hi in ((0.0, y - 0.3), (y + 0.3, length)):
        obstacles += _clutter(rng, (0.0, lo, w, hi), p["density"], [], obstacles, 1.2)
    # start and goal away from the gap's line, so the straight path meets the wall
    far = [x for x in (rng.uniform(1.5, w - 1.5) for _ in range(20))
           if abs(x - (a + gap / 2)) > 2.0] or [1.5 if a > w / 2 else w - 1.5]
    start = (far[0], rng.uniform(1.0, min(3.0, y - 1.0)))
    goal = (far[-1], rng.uniform(max(y + 1.0, length - 3.0), length - 1.0))

    def routes(r: np.random.Generator) -> list[tuple[float, float]]:
        yy = r.uniform(1.0, y - 1.0) if r.random() < 0.5 else r.uniform(y + 1.0, length - 1.0)
        return [(r.uniform(0.5, 3.0), yy), (w - r.uniform(0.5, 3.0), yy + r.uniform(-1, 1))]

    return obstacles, routes, start, goal, _zone(rng, w, length)


def _pocket(rng: np.random.Generator, p: dict[str, float]) -> Layout:
    w, length = p["width"], p["length"]
    pw, pd = p["pocket_width"], p["pocket_depth"]
    depth = 1.0  # shelf depth of the pocket's sides
    if pw + 2 * depth + 3.0 > w:
        raise LayoutError(f"layout 'pocket': pocket_width={pw:g} m does not fit the hall width "
                          f"{w:g} m (limit {w - 2 * depth - 3.0:.1f} m)")
    cx = rng.uniform(pw / 2 + depth + 1.5, w - pw / 2 - depth - 1.5)
    y0 = length * rng.uniform(0.35, 0.5)     # mouth of the pocket (facing the start)
    y1 = y0 + pd                             # its closed end
    left, right = cx - pw / 2, cx + pw / 2
    obstacles = [_box("shelving_unit", left - depth, y0, left, y1 + depth),
                 _box("shelving_unit", right, y0, right + depth, y1 + depth),
                 _box("shelving_unit", left, y1, right, y1 + depth)]
    for _ in range(int(p["dead_ends"])):     # short dead-end corridors off the side walls
        side = rng.random() < 0.5
        cw = rng.uniform(1.4, 2.2)
        cy = rng.uniform(2.0, length - 4.0)
        reach = rng.uniform(3.0, 5.0)
        x_a, x_b = (0.0, reach) if side else (w - reach, w)
        for o in (_box("shelving_unit", x_a, cy, x_b, cy + 0.8),
                  _box("shelving_unit", x_a, cy + 0.8 + cw, x_b, cy + 1.6 + cw)):
            if not _touches_any(o, obstacles, 1.2):
                obstacles.append(o)
    start = (cx + rng.uniform(-pw / 3, pw / 3), rng.uniform(1.0, min(3.0, y0 - 2.0)))
    goal = (cx + rng.uniform(-pw / 3, pw / 3), min(length - 1.0, y1 + depth + rng.uniform(1.2,
                                                                                          3.0)))

    def routes(r: np.random.Generator) -> list[tuple[float, float]]:
        yy = r.uniform(1.0, y0 - 1.0) if r.random() < 0.5 else r.uniform(y1 + 2.2, length - 1.0)
        return [(r.uniform(0.5, 3.0), yy), (w - r.uniform(0.5, 3.0), yy)]

    return obstacles, routes, start, goal, ()


def _touches_any(o: Obstacle, others: list[Obstacle], gap: float) -> bool:
    from sesn.world.generate import obstacle_gap

    return any(obstacle_gap(o, q) < gap for q in others)


BUILDERS: dict[str, Callable[[np.random.Generator, dict[str, float]], Layout]] = {
    "open": _open, "shelving": _shelving, "doorways": _doorways, "gap": _gap,
    "pocket": _pocket, "long_haul": _open, "crowd": _open,  # open floors, other RANGES
}


# ------------------------------------------------------------------ transform and certification


def _transform(scn: Scenario, mirror_x: bool, mirror_y: bool, swap: bool) -> Scenario:
    """The scenario mirrored and/or transposed (obstacles, zones, people, start, goal)."""
    x0, y0, x1, y1 = scn.bounds

    def pt(x: float, y: float) -> tuple[float, float]:
        if mirror_x:
            x = x0 + x1 - x
        if mirror_y:
            y = y0 + y1 - y
        return (y, x) if swap else (x, y)

    def ang(a: float) -> float:
        if mirror_x:
            a = math.pi - a
        if mirror_y:
            a = -a
        if swap:
            a = math.pi / 2 - a
        return math.atan2(math.sin(a), math.cos(a))

    obstacles = tuple(replace(o, x=pt(o.x, o.y)[0], y=pt(o.x, o.y)[1],
                              yaw=ang(o.yaw) if o.shape == "box" else 0.0) for o in scn.obstacles)
    zones = tuple(SpeedZone(z.name, z.v_max, tuple(pt(*q) for q in z.polygon)) for z in scn.zones)
    people = tuple(replace(p, route=tuple(pt(*q) for q in p.route)) for p in scn.people)
    bounds = (y0, x0, y1, x1) if swap else scn.bounds
    sx, sy = pt(scn.start[0], scn.start[1])
    return replace(scn, bounds=bounds, obstacles=obstacles, zones=zones, people=people,
                   start=(sx, sy, ang(scn.start[2])), goal=pt(*scn.goal), goals=())


def generate_layout(kind: str, seed: int, name: str | None = None,
                    **params: Any) -> Scenario:
    """One certified world of ``kind`` from ``seed``; parameters not given are drawn."""
    if kind not in BUILDERS:
        raise LayoutError(f"unknown layout kind {kind!r}; known: {', '.join(LAYOUT_KINDS)}")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise LayoutError(f"seed must be a non-negative integer, got {seed!r}")
    rng = np.random.default_rng([int(seed), LAYOUT_KINDS.index(kind)])
    name = name or f"{kind}-{seed}"
    last_error = "no attempt"
    for _ in range(MAX_ATTEMPTS):
        p = _draw(kind, rng, params)
        obstacles, routes, start, goal, zones = BUILDERS[kind](rng, p)
        w, length = p["width"], p["length"]
        scn = Scenario(name, (0.0, 0.0, w, length), (start[0], start[1], math.pi / 2), goal,
                       MIN_STEP_LIMIT, int(seed), tuple(obstacles), zones,
                       description=_describe(kind, p))
        if not (scn.free_point(*start, clearance=TASK_CLEARANCE)
                and scn.free_point(*goal, clearance=TASK_CLEARANCE)):
            last_error = "start or goal too close to an obstacle"
            continue
        reach = Reachability(scn)
        if not reach.joined(scn.start, scn.goal):
            last_error = "start and goal not joined"
            continue
        free_area = float(reach.free.sum()) * reach.resolution ** 2
        n_people = int(p["people"])
        if n_people > free_area / FLOOR_PER_PERSON:
            raise LayoutError(f"layout {kind!r}: people={n_people} is more than the free floor "
                              f"holds (limit {int(free_area / FLOOR_PER_PERSON)} for "
                              f"{free_area:.0f} m^2)")
        people = _people(rng, scn, n_people, routes,
                         oblivious_share=0.3 if kind == "crowd" else 0.2)
        if len(people) < n_people:
            last_error = f"routed {len(people)} of {n_people} people"
            continue
        length_m = reach.path_length(scn.start, scn.goal)
        limit = max(MIN_STEP_LIMIT, int(math.ceil(3.0 * length_m / (V_MAX * DT))))
        scn = replace(scn, people=tuple(people), step_limit=limit)
        flips = rng.random(3) < 0.5
        scn = _transform(scn, bool(flips[0]), bool(flips[1]), bool(flips[2]))
        scn = replace(scn, start=(scn.start[0], scn.start[1],
                                  round(float(rng.uniform(-math.pi, math.pi)), 4)))
        return scenario_from_dict(scn.to_dict(), where=f"generated {name}")
    raise RuntimeError(f"layout {kind!r} seed {seed}: no certified world in {MAX_ATTEMPTS} "
                       f"attempts ({last_error})")


def _describe(kind: str, p: dict[str, float]) -> str:
    values = ", ".join(f"{k}={v:.2f}" if isinstance(v, float) else f"{k}={v}"
                       for k, v in p.items())
    return f"Procedural {kind} layout ({values})."


def random_task(reach: Reachability, rng: np.random.Generator, min_distance: float = 2.0,
                max_distance: float = math.inf, clearance: float = 0.6
                ) -> tuple[tuple[float, float, float], tuple[float, float]] | None:
    """A random start pose and a goal joined to it, min..max_distance apart (straight line).

    Start and goal keep ``clearance`` from obstacles; None when no pair is found in 50 draws.
    """
    pts = reach.points(clearance)
    if len(pts) < 2:
        return None
    for _ in range(50):
        s = pts[int(rng.integers(len(pts)))]
        region = reach.region(float(s[0]), float(s[1]))
        d = np.hypot(pts[:, 0] - s[0], pts[:, 1] - s[1])
        ok = (d >= min_distance) & (d <= max_distance)
        cand = np.flatnonzero(ok)
        if cand.size == 0:
            continue
        g = pts[int(cand[rng.integers(cand.size)])]
        if reach.region(float(g[0]), float(g[1])) != region:
            continue
        return ((float(s[0]), float(s[1]), float(rng.uniform(-math.pi, math.pi))),
                (float(g[0]), float(g[1])))
    return None


def detour_task(reach: Reachability, rng: np.random.Generator, min_distance: float = 2.0,
                max_distance: float = math.inf, ratio: float = 1.3, clearance: float = 0.6,
                tries: int = 3) -> tuple[tuple[float, float, float], tuple[float, float]] | None:
    """A random task whose certified shortest path is at least ``ratio`` times its straight
    line: a wall, shelf row or pocket side stands between start and goal, and the way round it
    (through a doorway, a gap, an aisle's end) is what the episode is about.

    The goal is drawn first; one shortest-path field to it (``Reachability.goal_distance``,
    kept for the reward of the episode) gives every start's detour. Start and goal are
    min..max_distance apart in a straight line and keep ``clearance``; None when ``tries``
    goals give no such start (open floors have few)."""
    rows, cols = reach.cells(clearance)
    if len(rows) < 2:
        return None
    pts = np.stack([reach.xs[cols], reach.ys[rows]], axis=1)
    labels = reach.labels[rows, cols]
    for _ in range(tries):
        g = pts[int(rng.integers(len(pts)))]
        d = np.hypot(pts[:, 0] - g[0], pts[:, 1] - g[1])
        ok = (d >= min_distance) & (d <= max_distance) & (labels == reach.region(g[0], g[1]))
        if not ok.any():
            continue
        geo = reach.goal_distance((float(g[0]), float(g[1]))).values[rows, cols]
        cand = np.flatnonzero(ok & (geo >= ratio * d))
        if cand.size == 0:
            continue
        s = pts[int(cand[rng.integers(cand.size)])]
        return ((float(s[0]), float(s[1]), float(rng.uniform(-math.pi, math.pi))),
                (float(g[0]), float(g[1])))
    return None
