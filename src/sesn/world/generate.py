"""Seeded generators of the paper's maps and the shipped scenario files.

``generate(name)`` rebuilds one of the shipped scenarios from its seed; ``python -m
sesn.world.generate [--out DIR]`` rewrites all of them (src/sesn/scenarios/ by default). Every
generated map is certified with ``sesn.world.planning.path_exists`` (a grid path from start to
goal for the footprint inflated to its circumradius plus 5 cm); a layout that fails is thrown
away and the generator draws again from the same seeded stream.

* training: 40 x 60 m; obstacles and people get denser from the lower-left start corner to the
  upper-right corner (acceptance probability 0.15 + 0.85 t, t = (x/40 + y/60)/2); five obstacle
  kinds; 15 walking people, each with its own speed and route.
* simple: 25 x 40 m, 10 static obstacles, 5 people crossing the robot's way.
* difficult: 25 x 40 m, 20 static obstacles, 10 people (one of them oblivious to the robot).
* empty: a 10 x 10 m room with a goal 6.4 m away (smoke tests).

Placement keeps at least ``min_gap`` metres between obstacle surfaces (and from the walls) so
corridors stay open; people's route legs keep their radius plus 0.15 m from every obstacle.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from sesn.world.geometry import box_corners, boxes_overlap, pack_box, point_box_distance
from sesn.world.planning import path_exists
from sesn.world.scenario import (
    SCENARIO_DIR,
    SHIPPED,
    Obstacle,
    Person,
    Scenario,
    SpeedZone,
    scenario_from_dict,
)

SEEDS = {"empty": 0, "training": 1, "simple": 2, "difficult": 3}
"""Seed of each shipped scenario."""
KIND_WEIGHTS = {"shelving_unit": 0.3, "stacked_goods": 0.25, "machine": 0.15, "pillar": 0.15,
                "stationary_person": 0.15}
"""Relative frequency of the obstacle kinds."""
MAX_ATTEMPTS = 20
"""Layouts drawn per map before giving up."""


def _shape_of(kind: str, rng: np.random.Generator, x: float, y: float) -> Obstacle:
    """An obstacle of the given kind with a random size and orientation at (x, y)."""
    aligned = float(rng.choice([0.0, math.pi / 2]))
    if kind == "shelving_unit":
        return Obstacle(kind, "box", x, y, aligned, float(rng.uniform(3.0, 5.0)),
                        float(rng.uniform(0.8, 1.2)))
    if kind == "stacked_goods":
        side = float(rng.uniform(1.0, 1.6))
        return Obstacle(kind, "box", x, y, float(rng.uniform(0, math.pi / 2)), side,
                        side * float(rng.uniform(0.8, 1.0)))
    if kind == "machine":
        return Obstacle(kind, "box", x, y, aligned, float(rng.uniform(1.5, 2.5)),
                        float(rng.uniform(1.2, 2.0)))
    if kind == "pillar":
        return Obstacle(kind, "circle", x, y, radius=float(rng.uniform(0.25, 0.4)))
    return Obstacle(kind, "circle", x, y, radius=0.25)


def _as_box(o: Obstacle) -> tuple[float, float, float, float, float]:
    return (o.x, o.y, o.yaw, 0.5 * o.length, 0.5 * o.width)


def obstacle_gap(a: Obstacle, b: Obstacle) -> float:
    """Distance between the surfaces of two obstacles (0 when they touch or overlap)."""
    if a.shape == "circle" and b.shape == "circle":
        return max(0.0, math.hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius)
    if a.shape == "circle":
        a, b = b, a
    if b.shape == "circle":
        d = float(point_box_distance(b.x, b.y, pack_box(a.x, a.y, a.yaw, a.length, a.width)))
        return max(0.0, d - b.radius)
    if boxes_overlap(_as_box(a), _as_box(b)):
        return 0.0
    pa = pack_box(a.x, a.y, a.yaw, a.length, a.width)
    pb = pack_box(b.x, b.y, b.yaw, b.length, b.width)
    d1 = min(float(point_box_distance(px, py, pb)) for px, py in box_corners(*_as_box(a)))
    d2 = min(float(point_box_distance(px, py, pa)) for px, py in box_corners(*_as_box(b)))
    return min(d1, d2)


def _wall_gap(o: Obstacle, bounds: tuple[float, float, float, float]) -> float:
    """Smallest distance from the obstacle to the room walls (negative if it sticks out)."""
    x0, y0, x1, y1 = bounds
    if o.shape == "circle":
        r = o.radius
        return min(o.x - r - x0, x1 - o.x - r, o.y - r - y0, y1 - o.y - r)
    pts = box_corners(*_as_box(o))
    return float(min((pts[:, 0] - x0).min(), (x1 - pts[:, 0]).min(), (pts[:, 1] - y0).min(),
                     (y1 - pts[:, 1]).min()))


def place_obstacles(rng: np.random.Generator, bounds: tuple[float, float, float, float],
                    count: int, keepout: list[tuple[float, float, float]], min_gap: float,
                    density: Callable[[float, float], float] | None = None,
                    max_tries: int = 20000) -> list[Obstacle]:
    """Place ``count`` obstacles by rejection sampling; keepout discs are (x, y, radius)."""
    x0, y0, x1, y1 = bounds
    kinds = list(KIND_WEIGHTS)
    weights = np.array([KIND_WEIGHTS[k] for k in kinds])
    placed: list[Obstacle] = []
    tries = 0
    while len(placed) < count:
        tries += 1
        if tries > max_tries:
            raise RuntimeError(f"could not place {count} obstacles (placed {len(placed)})")
        x = float(rng.uniform(x0, x1))
        y = float(rng.uniform(y0, y1))
        if density is not None and rng.random() > density(x, y):
            continue
        kind = kinds[int(rng.choice(len(kinds), p=weights / weights.sum()))]
        o = _shape_of(kind, rng, x, y)
        if _wall_gap(o, bounds) < min_gap:
            continue
        if any(math.hypot(o.x - kx, o.y - ky) < kr + o.bounding_radius for kx, ky, kr in keepout):
            continue
        if any(obstacle_gap(o, p) < min_gap for p in placed):
            continue
        placed.append(o)
    return placed


def _leg_clear(scn: Scenario, a: tuple[float, float], b: tuple[float, float],
               clearance: float) -> bool:
    n = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.1) + 1)
    t = np.linspace(0.0, 1.0, n)
    xs = a[0] + t * (b[0] - a[0])
    ys = a[1] + t * (b[1] - a[1])
    return bool((scn.static_clearance(xs, ys) >= clearance).all())


def route_clear(scn: Scenario, route: list[tuple[float, float]], radius: float,
                loop: bool) -> bool:
    """True when every leg of the route keeps radius + 0.15 m from obstacles and walls."""
    legs = list(zip(route[:-1], route[1:], strict=True))
    if loop:
        legs.append((route[-1], route[0]))
    return all(_leg_clear(scn, a, b, radius + 0.15) for a, b in legs)


def crossing_people(rng: np.random.Generator, scn: Scenario, count: int,
                    oblivious: tuple[int, ...]) -> list[Person]:
    """People walking mostly across a 25 x 40 map (across the robot's start-goal direction)."""
    x0, y0, x1, y1 = scn.bounds
    people: list[Person] = []
    sx, sy = scn.start[:2]
    gx, gy = scn.goal
    bands = np.linspace(y0 + 6.0, y1 - 6.0, count)
    tries = 0
    while len(people) < count:
        tries += 1
        if tries > 5000:
            raise RuntimeError("could not route the people")
        k = len(people)
        yc = float(bands[k] + rng.uniform(-1.5, 1.5))
        radius = 0.25
        if k % 4 == 3:  # some walk along the map instead of across it
            xc = float(rng.uniform(x0 + 4, x1 - 4))
            route = [(xc, yc - rng.uniform(3, 6)),
                     (xc + rng.uniform(-2, 2), yc + rng.uniform(3, 6))]
        else:
            route = [(float(rng.uniform(x0 + 1, x0 + 5)), yc + float(rng.uniform(-2, 2))),
                     (float(rng.uniform(x0 + 9, x1 - 9)), yc + float(rng.uniform(-2, 2))),
                     (float(rng.uniform(x1 - 5, x1 - 1)), yc + float(rng.uniform(-2, 2)))]
        route = [(round(float(px), 4), round(float(py), 4)) for px, py in route]
        if any(not (x0 + 0.5 <= px <= x1 - 0.5 and y0 + 0.5 <= py <= y1 - 0.5)
               for px, py in route):
            continue
        if any(math.hypot(px - sx, py - sy) < 3.0 or math.hypot(px - gx, py - gy) < 3.0
               for px, py in route):
            continue
        if not route_clear(scn, route, radius, loop=False):
            continue
        behaviour = "oblivious" if k in oblivious else "reactive"
        people.append(Person(tuple(route), round(float(rng.uniform(0.4, 1.0)), 3), radius,
                             behaviour, False))
    return people


def paper_recipe_map(name: str, n_obstacles: int, n_people: int, oblivious: tuple[int, ...],
                     zones: tuple[SpeedZone, ...], description: str, seed: int | None = None,
                     mirrored: bool = False) -> Scenario:
    """A 25 x 40 m map of the paper's test-map recipe: start at the edge, facing along the hall,
    goal in the far corner; ``seed`` defaults to the shipped map's, ``mirrored`` swaps the
    start and goal corners left for right."""
    seed = SEEDS[name] if seed is None else seed
    rng = np.random.default_rng(seed)
    bounds = (0.0, 0.0, 25.0, 40.0)
    start = (22.0, 1.5, math.pi / 2) if mirrored else (3.0, 1.5, math.pi / 2)
    goal = (3.0, 38.5) if mirrored else (22.0, 38.5)
    for _ in range(MAX_ATTEMPTS):
        obstacles = place_obstacles(rng, bounds, n_obstacles,
                                    [(start[0], start[1], 2.5), (goal[0], goal[1], 2.5)], 1.5)
        scn = Scenario(name, bounds, start, goal, 1500, seed, tuple(obstacles), zones,
                       description=description)
        try:
            people = crossing_people(rng, scn, n_people, oblivious)
        except RuntimeError:
            continue
        scn = replace(scn, people=tuple(people))
        final = scenario_from_dict(scn.to_dict(), where=f"generated {name}")
        if path_exists(final, final.start, final.goal):
            return final
    raise RuntimeError(f"no navigable layout for {name} in {MAX_ATTEMPTS} attempts")


def generate_simple() -> Scenario:
    """The 25 x 40 m "simple" test map: 10 static obstacles, 5 walking people."""
    zone = SpeedZone("crossing", 0.5, ((8.0, 18.0), (17.0, 18.0), (17.0, 22.0), (8.0, 22.0)))
    return paper_recipe_map("simple", 10, 5, (), (zone,),
                            "Test map (Sec. 5.2): 25 x 40 m, 10 static obstacles, 5 walking "
                            "people.")


def generate_difficult() -> Scenario:
    """The 25 x 40 m "difficult" test map: 20 static obstacles, 10 walking people."""
    zones = (SpeedZone("crossing", 0.5, ((6.0, 12.0), (16.0, 12.0), (16.0, 16.0), (6.0, 16.0))),
             SpeedZone("assembly", 0.5, ((10.0, 26.0), (19.0, 26.0), (19.0, 30.0),
                                         (10.0, 30.0))))
    return paper_recipe_map("difficult", 20, 10, (4,), zones,
                            "Test map (Sec. 5.2): 25 x 40 m, 20 static obstacles (twice "
                            "'simple'), 10 walking people, one of them (mid-map) oblivious to "
                            "the robot.")


def generate_paper_style(name: str, seed: int) -> Scenario:
    """A world of the paper's test-map recipe with a seed of its own: 10-25 obstacles and 5-12
    people drawn from the seed, the corners mirrored at random, no speed zones. The validation
    suite's ``paper-style`` maps: they guard snapshot selection against a policy that fails
    from the paper maps' kind of start (at the edge, facing into the clutter) without ever
    evaluating the paper maps themselves."""
    rng = np.random.default_rng([seed, 7])
    n_obstacles = int(rng.integers(10, 26))
    n_people = int(rng.integers(5, 13))
    return paper_recipe_map(name, n_obstacles, n_people, (n_people // 2,), (),
                            f"Paper-style map: 25 x 40 m, {n_obstacles} static obstacles, "
                            f"{n_people} walking people (seed {seed}).", seed=seed,
                            mirrored=bool(rng.random() < 0.5))


def generate_training() -> Scenario:
    """The 40 x 60 m training map with density rising from the lower-left corner."""
    seed = SEEDS["training"]
    rng = np.random.default_rng(seed)
    bounds = (0.0, 0.0, 40.0, 60.0)
    start = (2.0, 2.0, math.pi / 4)
    goal = (38.0, 58.0)

    def density(x: float, y: float) -> float:
        return 0.15 + 0.85 * 0.5 * (x / 40.0 + y / 60.0)

    zones = (SpeedZone("loading", 0.5, ((24.0, 40.0), (34.0, 40.0), (34.0, 46.0), (24.0, 46.0))),
             SpeedZone("aisle", 0.6, ((12.0, 28.0), (20.0, 28.0), (20.0, 32.0), (12.0, 32.0))))
    for _ in range(MAX_ATTEMPTS):
        obstacles = place_obstacles(rng, bounds, 70, [(start[0], start[1], 3.0),
                                                      (goal[0], goal[1], 2.0)], 1.4, density)
        scn = Scenario("training", bounds, start, goal, 1500, seed, tuple(obstacles), zones,
                       description="Training map (Sec. 5.1): 40 x 60 m, obstacle and people "
                                   "density rising from the lower-left start corner to the "
                                   "upper-right corner, 15 walking people.")
        people: list[Person] = []
        tries = 0
        while len(people) < 15 and tries < 5000:
            tries += 1
            cx = float(rng.uniform(3, 37))
            cy = float(rng.uniform(3, 57))
            if rng.random() > density(cx, cy):
                continue
            n_wp = int(rng.integers(2, 5))
            route = [(round(float(np.clip(cx + rng.uniform(-6, 6), 1, 39)), 4),
                      round(float(np.clip(cy + rng.uniform(-6, 6), 1, 59)), 4))
                     for _ in range(n_wp)]
            loop = n_wp > 2 and bool(rng.random() < 0.5)
            if any(math.hypot(px - start[0], py - start[1]) < 4.0 for px, py in route):
                continue
            if not route_clear(scn, route, 0.25, loop):
                continue
            behaviour = "oblivious" if rng.random() < 0.2 else "reactive"
            people.append(Person(tuple(route), round(float(rng.uniform(0.3, 1.2)), 3), 0.25,
                                 behaviour, loop))
        if len(people) < 15:
            continue
        scn = replace(scn, people=tuple(people), goals=(goal,))
        final = scenario_from_dict(scn.to_dict(), where="generated training")
        if path_exists(final, final.start, final.goal):
            return final
    raise RuntimeError("no navigable training layout")


def generate_empty() -> Scenario:
    """A 10 x 10 m empty room with a near goal, for smoke tests and quick training checks."""
    scn = Scenario("empty", (0.0, 0.0, 10.0, 10.0), (2.0, 2.0, 0.0), (7.0, 6.0), 300,
                   SEEDS["empty"], description="Empty 10 x 10 m room, goal 6.4 m from the start.")
    return scenario_from_dict(scn.to_dict(), where="generated empty")


GENERATORS: dict[str, Callable[[], Scenario]] = {
    "empty": generate_empty, "training": generate_training, "simple": generate_simple,
    "difficult": generate_difficult,
}
"""Generator of each shipped scenario."""


def generate(name: str) -> Scenario:
    """Regenerate a shipped scenario by name."""
    if name not in GENERATORS:
        raise KeyError(f"no generator for {name!r}; known: {sorted(GENERATORS)}")
    return GENERATORS[name]()


def write_all(out_dir: Path = SCENARIO_DIR) -> list[Path]:
    """Regenerate every shipped scenario into out_dir; returns the files written."""
    out_dir.mkdir(parents=True, exist_ok=True)
    return [generate(name).save(out_dir / f"{name}.yaml") for name in SHIPPED]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Regenerate the shipped scenario files.")
    parser.add_argument("--out", type=Path, default=SCENARIO_DIR, help="output directory")
    args = parser.parse_args(argv)
    for path in write_all(args.out):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
