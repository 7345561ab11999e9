"""Scenarios as data: the YAML format, its validation, and the ``Scenario`` object.

A scenario file (see docs/world.md for the full format)::

    name: difficult
    seed: 2
    bounds: [0, 0, 25, 40]            # xmin, ymin, xmax, ymax in metres; the room walls
    robot: {start: [3, 1.5, 1.5708], goal: [22, 38.5], goals: [[22, 38.5]], step_limit: 1500}
    walls:       [{start: [x, y], end: [x, y], thickness: 0.2}]
    obstacles:   [{kind: shelving_unit, shape: box, position: [x, y], yaw: 0.0, size: [4, 1]},
                  {kind: pillar, shape: circle, position: [x, y], radius: 0.3}]
    speed_zones: [{name: crossing, v_max: 0.5, box: [x0, y0, x1, y1]}]  # or polygon: [[x, y]..]
    people:      [{route: [[x, y], ...], speed: 0.8, radius: 0.25, behaviour: reactive,
                   loop: false}]

``load_scenario`` validates everything and raises ``ScenarioError`` naming the file, the field
and what is wrong; besides the fields themselves it checks that every leg of a person's route
keeps the person's radius clear of the static obstacles and the room walls, and that every goal
is reachable from the start for the robot footprint (``sesn.world.planning.path_exists``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sesn.world.geometry import BOX_COLS, pack_box
from sesn.world.robot import CIRCUMRADIUS

OBSTACLE_KINDS = ("shelving_unit", "stacked_goods", "stationary_person", "pillar", "machine")
"""The five kinds of static obstacle of the paper's factory maps."""
WALL_KIND = "wall"
"""Kind given to interior walls (declared under ``walls:``)."""
SHAPES = ("box", "circle")
"""Obstacle shapes: an oriented box or a circle."""
BEHAVIOURS = ("reactive", "oblivious")
"""Walking-person behaviours: ``reactive`` people also avoid the robot, ``oblivious`` ones not."""
SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
"""Where the shipped scenario files live (package data)."""
SHIPPED = ("empty", "training", "simple", "difficult")
"""Names that ``load_scenario`` resolves to shipped files."""
ROUTE_SAMPLE_STEP = 0.05
"""Spacing (m) of the points at which each leg of a person's route is checked for clearance;
clearance is 1-Lipschitz along a leg, so between samples it dips by at most half of this."""


class ScenarioError(ValueError):
    """A scenario file or object that is malformed; the message names file, field and problem."""


@dataclass(frozen=True)
class Obstacle:
    """A static obstacle: an oriented box or a circle."""

    kind: str
    """One of OBSTACLE_KINDS, or WALL_KIND for interior walls."""
    shape: str
    """``box`` or ``circle``."""
    x: float
    """Centre x, metres."""
    y: float
    """Centre y, metres."""
    yaw: float = 0.0
    """Box orientation in radians (ignored for circles)."""
    length: float = 0.0
    """Box extent along its yaw direction, metres (0 for circles)."""
    width: float = 0.0
    """Box extent across its yaw direction, metres (0 for circles)."""
    radius: float = 0.0
    """Circle radius, metres (0 for boxes)."""

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest circle about the centre that contains the obstacle."""
        if self.shape == "circle":
            return self.radius
        return 0.5 * math.hypot(self.length, self.width)


@dataclass(frozen=True)
class SpeedZone:
    """A region where the robot's speed limit v_max is lower than its own top speed (r_vl)."""

    name: str
    """Label for plots and logs."""
    v_max: float
    """Speed limit inside the zone, m/s."""
    polygon: tuple[tuple[float, float], ...]
    """Vertices of the zone, in order (a box is stored as its four corners)."""


@dataclass(frozen=True)
class Person:
    """A walking person that follows a route of waypoints at its own speed."""

    route: tuple[tuple[float, float], ...]
    """Waypoints (at least two), metres."""
    speed: float
    """Preferred walking speed, m/s."""
    radius: float = 0.25
    """Body radius, metres."""
    behaviour: str = "reactive"
    """One of BEHAVIOURS."""
    loop: bool = False
    """True: walk the route as a closed loop; False: walk it back and forth."""


@dataclass(frozen=True)
class Scenario:
    """A complete world description: room, static obstacles, speed zones, people and the task."""

    name: str
    """Scenario name (the file stem for shipped ones)."""
    bounds: tuple[float, float, float, float]
    """Room (xmin, ymin, xmax, ymax), metres; its boundary is a wall."""
    start: tuple[float, float, float]
    """Robot start pose (x, y, yaw)."""
    goal: tuple[float, float]
    """Default goal (x, y)."""
    step_limit: int
    """Steps after which an episode is truncated (timeout)."""
    seed: int
    """Seed of the generator that made the map, and the default seed of the env."""
    obstacles: tuple[Obstacle, ...] = ()
    """Static obstacles, interior walls included (kind ``wall``)."""
    zones: tuple[SpeedZone, ...] = ()
    """Speed-limit zones."""
    people: tuple[Person, ...] = ()
    """Walking people."""
    goals: tuple[tuple[float, float], ...] = ()
    """Goal set (the default goal first); empty means just ``goal``."""
    description: str = ""
    """Free text."""
    source: str | None = field(default=None, compare=False)
    """File this scenario was loaded from, if any."""

    # -- packed arrays for the compiled kernels --------------------------------------------------
    def room_array(self) -> np.ndarray:
        """The room as a float64 array [xmin, ymin, xmax, ymax]."""
        return np.array(self.bounds, dtype=np.float64)

    def boxes_array(self) -> np.ndarray:
        """Packed rows (B, BOX_COLS) of all box obstacles and walls (see sesn.world.geometry)."""
        rows = [pack_box(o.x, o.y, o.yaw, o.length, o.width)
                for o in self.obstacles if o.shape == "box"]
        return np.array(rows, dtype=np.float64).reshape(-1, BOX_COLS)

    def circles_array(self) -> np.ndarray:
        """Rows (C, 3) [x, y, radius] of all circle obstacles."""
        rows = [(o.x, o.y, o.radius) for o in self.obstacles if o.shape == "circle"]
        return np.array(rows, dtype=np.float64).reshape(-1, 3)

    def goal_set(self) -> tuple[tuple[float, float], ...]:
        """The goal set, never empty."""
        return self.goals if self.goals else (self.goal,)

    # -- queries ----------------------------------------------------------------------------------
    def static_clearance(self, x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """Distance from each point to the nearest static obstacle or room wall (0 inside one).

        Points outside the room get a negative clearance (minus their distance to it).
        """
        px = np.asarray(x, dtype=np.float64)
        py = np.asarray(y, dtype=np.float64)
        x0, y0, x1, y1 = self.bounds
        d = np.minimum(np.minimum(px - x0, x1 - px), np.minimum(py - y0, y1 - py))
        for o in self.obstacles:
            if o.shape == "circle":
                dist = np.hypot(px - o.x, py - o.y) - o.radius
            else:
                c, s = math.cos(o.yaw), math.sin(o.yaw)
                lx = np.abs(c * (px - o.x) + s * (py - o.y)) - 0.5 * o.length
                ly = np.abs(-s * (px - o.x) + c * (py - o.y)) - 0.5 * o.width
                dist = np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0))
            d = np.minimum(d, np.maximum(dist, 0.0))
        return d

    def free_point(self, x: float, y: float, clearance: float = CIRCUMRADIUS) -> bool:
        """True when (x, y) is inside the room and at least ``clearance`` from every obstacle."""
        return bool(self.static_clearance(x, y) >= clearance)

    def speed_limit_at(self, x: float, y: float, default: float) -> float:
        """The speed limit at (x, y): the lowest v_max of the zones containing it, else default."""
        from matplotlib.path import Path as MplPath

        limit = default
        for z in self.zones:
            if MplPath(np.array(z.polygon)).contains_point((x, y)):
                limit = min(limit, z.v_max)
        return limit

    # -- serialisation ----------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The scenario as plain data in the YAML format (floats rounded to 4 decimals)."""

        def r(v: float) -> float:
            return round(float(v), 4)

        obstacles: list[dict[str, Any]] = []
        walls: list[dict[str, Any]] = []
        for o in self.obstacles:
            if o.kind == WALL_KIND:
                c, s = math.cos(o.yaw), math.sin(o.yaw)
                hx = 0.5 * o.length
                walls.append({"start": [r(o.x - c * hx), r(o.y - s * hx)],
                              "end": [r(o.x + c * hx), r(o.y + s * hx)], "thickness": r(o.width)})
            elif o.shape == "box":
                obstacles.append({"kind": o.kind, "shape": "box", "position": [r(o.x), r(o.y)],
                                  "yaw": r(o.yaw), "size": [r(o.length), r(o.width)]})
            else:
                obstacles.append({"kind": o.kind, "shape": "circle",
                                  "position": [r(o.x), r(o.y)], "radius": r(o.radius)})
        robot: dict[str, Any] = {"start": [r(v) for v in self.start],
                                 "goal": [r(v) for v in self.goal], "step_limit": self.step_limit}
        if self.goals:
            robot["goals"] = [[r(v) for v in g] for g in self.goals]
        return {
            "name": self.name,
            "description": self.description,
            "seed": self.seed,
            "bounds": [r(v) for v in self.bounds],
            "robot": robot,
            "walls": walls,
            "obstacles": obstacles,
            "speed_zones": [{"name": z.name, "v_max": r(z.v_max),
                             "polygon": [[r(a), r(b)] for a, b in z.polygon]} for z in self.zones],
            "people": [{"route": [[r(a), r(b)] for a, b in p.route], "speed": r(p.speed),
                        "radius": r(p.radius), "behaviour": p.behaviour, "loop": p.loop}
                       for p in self.people],
        }

    def save(self, path: str | Path) -> Path:
        """Write the scenario as YAML to ``path`` and return it."""
        path = Path(path)
        path.write_text(yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None))
        return path


# ------------------------------------------------------------------------------------------------
# Loading and validation.


class _Checker:
    """Field readers that raise ScenarioError naming the file and the field."""

    def __init__(self, where: str) -> None:
        self.where = where

    def fail(self, fieldname: str, what: str) -> ScenarioError:
        return ScenarioError(f"{self.where}: {fieldname}: {what}")

    def mapping(self, value: Any, fieldname: str, allowed: Sequence[str],
                required: Sequence[str] = ()) -> Mapping[str, Any]:
        if not isinstance(value, Mapping):
            raise self.fail(fieldname, f"must be a mapping, got {type(value).__name__}")
        unknown = sorted(set(value) - set(allowed))
        if unknown:
            raise self.fail(fieldname, f"unknown key(s) {unknown}; allowed: {sorted(allowed)}")
        missing = [k for k in required if k not in value]
        if missing:
            raise self.fail(fieldname, f"missing required key(s) {missing}")
        return value

    def number(self, value: Any, fieldname: str, positive: bool = False,
               non_negative: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(fieldname, f"must be a number, got {value!r}")
        x = float(value)
        if not math.isfinite(x):
            raise self.fail(fieldname, f"must be finite, got {value!r}")
        if positive and x <= 0.0:
            raise self.fail(fieldname, f"must be positive, got {value!r}")
        if non_negative and x < 0.0:
            raise self.fail(fieldname, f"must not be negative, got {value!r}")
        return x

    def vector(self, value: Any, fieldname: str, n: int) -> tuple[float, ...]:
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != n:
            raise self.fail(fieldname, f"must be a list of {n} numbers, got {value!r}")
        return tuple(self.number(v, f"{fieldname}[{i}]") for i, v in enumerate(value))

    def points(self, value: Any, fieldname: str, min_len: int) -> tuple[tuple[float, float], ...]:
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) < min_len:
            raise self.fail(fieldname, f"must be a list of at least {min_len} [x, y] points, "
                                       f"got {value!r}")
        pts = []
        for i, v in enumerate(value):
            x, y = self.vector(v, f"{fieldname}[{i}]", 2)
            pts.append((x, y))
        return tuple(pts)

    def choice(self, value: Any, fieldname: str, options: Sequence[str]) -> str:
        if value not in options:
            raise self.fail(fieldname, f"unknown value {value!r}; expected one of {list(options)}")
        return str(value)


_TOP_KEYS = ("name", "description", "seed", "bounds", "robot", "walls", "obstacles",
             "speed_zones", "people")


def scenario_from_dict(data: Any, where: str = "<scenario>") -> Scenario:
    """Build and validate a Scenario from plain data; ``where`` names the source in errors."""
    ck = _Checker(where)
    top = ck.mapping(data, "top level", _TOP_KEYS, required=("name", "bounds", "robot"))
    name = top["name"]
    if not isinstance(name, str) or not name:
        raise ck.fail("name", f"must be a non-empty string, got {name!r}")
    seed = top.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ck.fail("seed", f"must be a non-negative integer, got {seed!r}")
    x0, y0, x1, y1 = ck.vector(top["bounds"], "bounds", 4)
    if not (x1 > x0 and y1 > y0):
        raise ck.fail("bounds", f"need xmin < xmax and ymin < ymax, got {[x0, y0, x1, y1]}")
    bounds = (x0, y0, x1, y1)

    def inside(p: Sequence[float], margin: float = 0.0) -> bool:
        return x0 + margin <= p[0] <= x1 - margin and y0 + margin <= p[1] <= y1 - margin

    obstacles: list[Obstacle] = []
    for i, w in enumerate(top.get("walls") or []):
        f = f"walls[{i}]"
        ck.mapping(w, f, ("start", "end", "thickness"), required=("start", "end"))
        a = ck.vector(w["start"], f"{f}.start", 2)
        b = ck.vector(w["end"], f"{f}.end", 2)
        t = ck.number(w.get("thickness", 0.2), f"{f}.thickness", positive=True)
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        if length <= 0.0:
            raise ck.fail(f, "start and end are the same point")
        obstacles.append(Obstacle(WALL_KIND, "box", 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                                  math.atan2(b[1] - a[1], b[0] - a[0]), length, t))
    for i, o in enumerate(top.get("obstacles") or []):
        f = f"obstacles[{i}]"
        ck.mapping(o, f, ("kind", "shape", "position", "yaw", "size", "radius"),
                   required=("kind", "shape", "position"))
        kind = ck.choice(o["kind"], f"{f}.kind", OBSTACLE_KINDS)
        shape = ck.choice(o["shape"], f"{f}.shape", SHAPES)
        px, py = ck.vector(o["position"], f"{f}.position", 2)
        if not inside((px, py)):
            raise ck.fail(f"{f}.position", f"{[px, py]} is outside the map bounds {list(bounds)}")
        if shape == "box":
            if "radius" in o:
                raise ck.fail(f"{f}.radius", "a box has a size, not a radius")
            if "size" not in o:
                raise ck.fail(f"{f}.size", "a box needs size: [length, width]")
            length, width = ck.vector(o["size"], f"{f}.size", 2)
            if length <= 0 or width <= 0:
                raise ck.fail(f"{f}.size", f"must be positive, got {[length, width]}")
            yaw = ck.number(o.get("yaw", 0.0), f"{f}.yaw")
            obstacles.append(Obstacle(kind, "box", px, py, yaw, length, width))
        else:
            if "size" in o or "yaw" in o:
                raise ck.fail(f, "a circle has a radius, not a size or yaw")
            if "radius" not in o:
                raise ck.fail(f"{f}.radius", "a circle needs a radius")
            radius = ck.number(o["radius"], f"{f}.radius", positive=True)
            obstacles.append(Obstacle(kind, "circle", px, py, radius=radius))

    zones: list[SpeedZone] = []
    for i, z in enumerate(top.get("speed_zones") or []):
        f = f"speed_zones[{i}]"
        ck.mapping(z, f, ("name", "v_max", "box", "polygon"), required=("v_max",))
        v_max = ck.number(z["v_max"], f"{f}.v_max", positive=True)
        if ("box" in z) == ("polygon" in z):
            raise ck.fail(f, "give exactly one of box: [x0, y0, x1, y1] or polygon: [[x, y], ...]")
        if "box" in z:
            bx0, by0, bx1, by1 = ck.vector(z["box"], f"{f}.box", 4)
            if not (bx1 > bx0 and by1 > by0):
                raise ck.fail(f"{f}.box", "need x0 < x1 and y0 < y1")
            poly: tuple[tuple[float, float], ...] = ((bx0, by0), (bx1, by0), (bx1, by1), (bx0, by1))
        else:
            poly = ck.points(z["polygon"], f"{f}.polygon", 3)
        zones.append(SpeedZone(str(z.get("name", f"zone{i}")), v_max, poly))

    base = Scenario(name, bounds, (0.0, 0.0, 0.0), (0.0, 0.0), 1, seed, tuple(obstacles))

    def obstacle_near(p: Sequence[float], clearance: float) -> str | None:
        """'obstacle J (KIND at [X, Y])' for the first obstacle closer than clearance to p."""
        for j, o in enumerate(obstacles):
            single = Scenario(name, (-math.inf, -math.inf, math.inf, math.inf),
                              (0.0, 0.0, 0.0), (0.0, 0.0), 1, seed, (o,))
            if float(single.static_clearance(p[0], p[1])) < clearance:
                return f"obstacle {j} ({o.kind} at [{o.x:g}, {o.y:g}])"
        return None

    def clear_of_obstacles(p: Sequence[float], clearance: float, fieldname: str) -> None:
        hit = obstacle_near(p, clearance)
        if hit is not None:
            raise ck.fail(fieldname, f"{list(p)} is inside or within {clearance:.2f} m of {hit}")

    def leg_clear(a: Sequence[float], b: Sequence[float], clearance: float,
                  fieldname: str) -> None:
        """The leg a->b, sampled every ROUTE_SAMPLE_STEP (ends included), keeps ``clearance``
        from every static obstacle and inside the room."""
        n = max(2, math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / ROUTE_SAMPLE_STEP) + 1)
        t = np.linspace(0.0, 1.0, n)
        xs = (1.0 - t) * a[0] + t * b[0]  # exact at both ends
        ys = (1.0 - t) * a[1] + t * b[1]
        bad = np.flatnonzero(base.static_clearance(xs, ys) < clearance - 1e-9)
        if bad.size == 0:
            return
        q = (float(xs[bad[0]]), float(ys[bad[0]]))
        hit = obstacle_near(q, clearance - 1e-9)
        what = hit if hit is not None else f"the room wall (map bounds {list(bounds)})"
        raise ck.fail(fieldname, f"the leg {list(a)} -> {list(b)} passes within "
                                 f"{clearance:.2f} m (person radius) of {what} at "
                                 f"[{q[0]:.3f}, {q[1]:.3f}]")

    people: list[Person] = []
    for i, p in enumerate(top.get("people") or []):
        f = f"people[{i}]"
        ck.mapping(p, f, ("route", "speed", "radius", "behaviour", "loop"),
                   required=("route", "speed"))
        route = ck.points(p["route"], f"{f}.route", 2)
        speed = ck.number(p["speed"], f"{f}.speed", positive=True)
        radius = ck.number(p.get("radius", 0.25), f"{f}.radius", positive=True)
        behaviour = ck.choice(p.get("behaviour", "reactive"), f"{f}.behaviour", BEHAVIOURS)
        loop = p.get("loop", False)
        if not isinstance(loop, bool):
            raise ck.fail(f"{f}.loop", f"must be true or false, got {loop!r}")
        for k, q in enumerate(route):
            if not inside(q, radius):
                raise ck.fail(f"{f}.route[{k}]", f"{list(q)} is outside the map bounds "
                                                 f"{list(bounds)} (person radius {radius:g})")
            clear_of_obstacles(q, radius, f"{f}.route[{k}]")
        legs = [(k, k + 1) for k in range(len(route) - 1)]
        if loop and len(route) > 2:
            legs.append((len(route) - 1, 0))
        for k, k1 in legs:
            leg_clear(route[k], route[k1], radius, f"{f}.route[{k}]->route[{k1}]")
        people.append(Person(route, speed, radius, behaviour, loop))

    robot = ck.mapping(top["robot"], "robot", ("start", "goal", "goals", "step_limit"),
                       required=("start", "goal"))
    start = ck.vector(robot["start"], "robot.start", 3)
    if not inside(start, CIRCUMRADIUS):
        raise ck.fail("robot.start", f"{list(start)} is outside the map bounds {list(bounds)} "
                                     f"(footprint radius {CIRCUMRADIUS:.2f} m)")
    clear_of_obstacles(start, CIRCUMRADIUS, "robot.start")
    goal = ck.vector(robot["goal"], "robot.goal", 2)
    goals: list[tuple[float, float]] = []
    raw_goals = robot.get("goals")
    if raw_goals is not None:
        goals = list(ck.points(raw_goals, "robot.goals", 1))
    for fname, g in [("robot.goal", goal)] + [(f"robot.goals[{k}]", q) for k, q in
                                              enumerate(goals)]:
        if not inside(g, CIRCUMRADIUS):
            raise ck.fail(fname, f"{list(g)} is outside the map bounds {list(bounds)}")
        clear_of_obstacles(g, CIRCUMRADIUS, fname)
    step_limit = robot.get("step_limit", 1500)
    if isinstance(step_limit, bool) or not isinstance(step_limit, int) or step_limit <= 0:
        raise ck.fail("robot.step_limit", f"must be a positive integer, got {step_limit!r}")
    description = top.get("description", "")
    if not isinstance(description, str):
        raise ck.fail("description", "must be a string")
    # Last, as the dearest check. Lazy import: sesn.world.planning imports this module.
    from sesn.world.planning import DEFAULT_INFLATION, path_exists

    reachable: dict[tuple[float, ...], bool] = {}
    for fname, g in [("robot.goal", goal)] + [(f"robot.goals[{k}]", q) for k, q in
                                              enumerate(goals)]:
        if g not in reachable:  # the default goal is usually goals[0]: search once
            reachable[g] = path_exists(base, start, g)
        if not reachable[g]:
            raise ck.fail(fname, f"{list(g)} is not reachable from the start {list(start[:2])} "
                                 f"for the robot footprint (grid search with obstacles and "
                                 f"walls inflated by {DEFAULT_INFLATION:.2f} m: circumradius "
                                 f"{CIRCUMRADIUS:.2f} m + 5 cm)")
    return Scenario(name, base.bounds, (start[0], start[1], start[2]), (goal[0], goal[1]),
                    step_limit, seed, tuple(obstacles), tuple(zones), tuple(people),
                    tuple(goals), description)


def scenario_path(name: str) -> Path:
    """The shipped file of a scenario name."""
    return SCENARIO_DIR / f"{name}.yaml"


def load_scenario(name_or_path: str | Path | Scenario) -> Scenario:
    """A Scenario from a shipped name (training, simple, difficult, empty) or a YAML path."""
    if isinstance(name_or_path, Scenario):
        return name_or_path
    text = str(name_or_path)
    if isinstance(name_or_path, str) and name_or_path in SHIPPED:
        path = scenario_path(name_or_path)
    else:
        path = Path(name_or_path)
        if not path.exists():
            raise ScenarioError(f"{text}: no such scenario file, and not a shipped name "
                                f"(one of {list(SHIPPED)})")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ScenarioError(f"{path}: not valid YAML: {exc}") from exc
    scenario = scenario_from_dict(data, where=str(path))
    return Scenario(**{**scenario.__dict__, "source": str(path)})
