"""Scenario files: the shipped maps, their generators, and clear errors for bad files."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from sesn.world.generate import generate, obstacle_gap
from sesn.world.planning import path_exists
from sesn.world.scenario import (
    OBSTACLE_KINDS,
    SHIPPED,
    WALL_KIND,
    Obstacle,
    ScenarioError,
    load_scenario,
    scenario_path,
)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_file_equals_a_fresh_generation(name: str) -> None:
    shipped = yaml.safe_load(scenario_path(name).read_text())
    assert generate(name).to_dict() == shipped


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_maps_have_a_free_path(name: str) -> None:
    scn = load_scenario(name)
    assert path_exists(scn, scn.start, scn.goal)
    assert scn.free_point(*scn.start[:2]) and scn.free_point(*scn.goal)


def test_paper_map_contents() -> None:
    simple, difficult, training = (load_scenario(n) for n in ("simple", "difficult", "training"))
    for scn, n_obs, n_people in ((simple, 10, 5), (difficult, 20, 10)):
        assert scn.bounds == (0.0, 0.0, 25.0, 40.0)
        assert len(scn.obstacles) == n_obs and len(scn.people) == n_people
        assert scn.start[1] < 3.0 and scn.goal[1] > 37.0  # the two short ends
        assert 40.0 < math.dist(scn.start[:2], scn.goal) < 45.0
    assert training.bounds == (0.0, 0.0, 40.0, 60.0)
    assert len(training.people) == 15
    assert {o.kind for o in training.obstacles} == set(OBSTACLE_KINDS)
    assert len({p.speed for p in training.people}) == 15  # each its own speed
    assert len({p.route for p in training.people}) == 15  # ... and route
    # density grows towards the upper-right: more obstacle centres in the far half
    t = np.array([(o.x / 40 + o.y / 60) / 2 for o in training.obstacles])
    assert (t > 0.5).sum() > 1.5 * (t <= 0.5).sum()
    # corridors stay open: obstacles keep the generator's gap
    obs = difficult.obstacles
    assert min(obstacle_gap(a, b) for i, a in enumerate(obs) for b in obs[i + 1:]) >= 1.5 - 1e-3


def test_path_check_detects_a_blocked_map(tmp_path: Path) -> None:
    data = yaml.safe_load(scenario_path("empty").read_text())
    data["walls"] = [{"start": [5.0, 0.0], "end": [5.0, 10.0], "thickness": 0.2}]
    path = tmp_path / "blocked.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ScenarioError, match=r"robot\.goal: .* not reachable"):
        load_scenario(path)  # the loader runs the same search
    empty = load_scenario("empty")
    wall = Obstacle(WALL_KIND, "box", 5.0, 5.0, math.pi / 2, 10.0, 0.2)
    assert not path_exists(replace(empty, obstacles=(wall,)), empty.start, empty.goal)
    data["walls"][0]["end"] = [5.0, 8.5]  # a 1.5 m gap at the top
    path.write_text(yaml.safe_dump(data))
    assert path_exists(load_scenario(path), empty.start, empty.goal)


def _write(tmp_path: Path, mutate) -> Path:  # type: ignore[no-untyped-def]
    data = yaml.safe_load(scenario_path("simple").read_text())
    mutate(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


BAD_FILES = [
    ("unknown kind", lambda d: d["obstacles"][0].update(kind="forklift"),
     r"obstacles\[0\]\.kind: unknown value 'forklift'"),
    ("negative radius", lambda d: d["people"][1].update(radius=-0.2),
     r"people\[1\]\.radius: must be positive"),
    ("start inside obstacle", lambda d: d["robot"].update(
        start=[d["obstacles"][2]["position"][0], d["obstacles"][2]["position"][1], 0.0]),
     r"robot\.start: .* obstacle 2"),
    ("goal outside map", lambda d: d["robot"].update(goal=[30.0, 45.0]),
     r"robot\.goal: \[30\.0, 45\.0\] is outside the map bounds"),
    ("bad bounds", lambda d: d.update(bounds=[0, 0, -5, 40]), r"bounds: need xmin < xmax"),
    ("unknown key", lambda d: d.update(pedestrians=[]), r"top level: unknown key\(s\)"),
    ("box without size", lambda d: d["obstacles"].append(
        {"kind": "machine", "shape": "box", "position": [12.0, 20.0]}),
     r"obstacles\[10\]\.size: a box needs size"),
    ("bad shape", lambda d: d["obstacles"][0].update(shape="triangle"),
     r"obstacles\[0\]\.shape: unknown value 'triangle'"),
    ("zero speed limit", lambda d: d["speed_zones"][0].update(v_max=0),
     r"speed_zones\[0\]\.v_max: must be positive"),
    ("route into a wall", lambda d: d["people"][0]["route"].append([0.1, 20.0]),
     r"people\[0\]\.route\[3\]: .* outside the map bounds"),
    ("text for a number", lambda d: d["robot"].update(step_limit="long"),
     r"robot\.step_limit: must be a positive integer"),
    ("unknown behaviour", lambda d: d["people"][0].update(behaviour="dancing"),
     r"people\[0\]\.behaviour: unknown value"),
]


@pytest.mark.parametrize(("label", "mutate", "message"), BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_files_give_clear_errors(tmp_path: Path, label: str, mutate, message: str) -> None:  # type: ignore[no-untyped-def]
    path = _write(tmp_path, mutate)
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(path)
    assert str(path) in str(err.value)  # names the file


def test_not_yaml_and_missing_file(tmp_path: Path) -> None:
    bad = tmp_path / "broken.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(ScenarioError, match="not valid YAML"):
        load_scenario(bad)
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "nope.yaml")
    with pytest.raises(ScenarioError, match="no such scenario"):
        load_scenario("medium")


def test_round_trip_and_queries(tmp_path: Path) -> None:
    scn = load_scenario("difficult")
    again = load_scenario(scn.save(tmp_path / "copy.yaml"))
    assert again == scn
    o = next(o for o in scn.obstacles if o.shape == "circle")
    assert not scn.free_point(o.x, o.y, 0.0 + 1e-6)
    assert scn.free_point(o.x + o.radius + 0.5, o.y, 0.4) == bool(
        scn.static_clearance(o.x + o.radius + 0.5, o.y) >= 0.4)
    assert not scn.free_point(-1.0, 5.0, 0.0)
    zone = scn.zones[0]
    cx = sum(p[0] for p in zone.polygon) / len(zone.polygon)
    cy = sum(p[1] for p in zone.polygon) / len(zone.polygon)
    assert scn.speed_limit_at(cx, cy, 1.0) == zone.v_max


def _write_empty(tmp_path: Path, **top) -> Path:  # type: ignore[no-untyped-def]
    """The empty 10 x 10 m room (start (2, 2), goal (7, 6)) with top-level keys replaced."""
    data = yaml.safe_load(scenario_path("empty").read_text())
    data.update(top)
    path = tmp_path / "room.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


BLOCKERS = [  # each across the line y = 5 near x = 5, > 1 m from (3, 5) and (7, 5)
    ("box", {"obstacles": [{"kind": "machine", "shape": "box", "position": [5.0, 5.0],
                            "yaw": 0.0, "size": [1.0, 1.0]}]},
     r"obstacle 0 \(machine at \[5, 5\]\)"),
    ("circle", {"obstacles": [{"kind": "pillar", "shape": "circle", "position": [5.0, 5.5],
                               "radius": 0.6}]},
     r"obstacle 0 \(pillar at \[5, 5\.5\]\)"),
    ("wall", {"walls": [{"start": [5.0, 4.0], "end": [5.0, 6.0], "thickness": 0.2}]},
     r"obstacle 0 \(wall at \[5, 5\]\)"),
]


@pytest.mark.parametrize(("label", "layout", "hit"), BLOCKERS, ids=[b[0] for b in BLOCKERS])
def test_route_leg_through_an_obstacle_is_rejected(tmp_path: Path, label: str, layout,  # type: ignore[no-untyped-def]
                                                   hit: str) -> None:
    person = {"route": [[3.0, 5.0], [7.0, 5.0]], "speed": 0.8}  # both waypoints clear
    path = _write_empty(tmp_path, people=[person], **layout)
    with pytest.raises(ScenarioError, match=r"people\[0\]\.route\[0\]->route\[1\]: .*" + hit
                       + r" at \[\d") as err:
        load_scenario(path)
    assert str(path) in str(err.value)
    person["route"] = [[3.0, 5.0], [3.0, 8.0], [7.0, 8.0]]  # around it: loads
    assert len(load_scenario(_write_empty(tmp_path, people=[person], **layout)).people) == 1


def test_loop_route_closing_leg_is_checked(tmp_path: Path) -> None:
    box = [{"kind": "machine", "shape": "box", "position": [5.0, 5.0], "size": [1.0, 1.0]}]
    # legs (3, 3)->(3, 7)->(7, 7) pass 1.5 m from the box; the closing (7, 7)->(3, 3) crosses it
    person = {"route": [[3.0, 3.0], [3.0, 7.0], [7.0, 7.0]], "speed": 0.8, "loop": True}
    with pytest.raises(ScenarioError, match=r"people\[0\]\.route\[2\]->route\[0\]: .*obstacle 0"):
        load_scenario(_write_empty(tmp_path, obstacles=box, people=[person]))
    person["loop"] = False
    scn = load_scenario(_write_empty(tmp_path, obstacles=box, people=[person]))
    assert scn.people[0].route == ((3.0, 3.0), (3.0, 7.0), (7.0, 7.0)) and not scn.people[0].loop


def _pen(x0: float, y0: float, x1: float, y1: float) -> list[dict[str, list[float]]]:
    """Four walls around the rectangle [x0, x1] x [y0, y1]."""
    corners = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    return [{"start": a, "end": b} for a, b in zip(corners, corners[1:] + corners[:1],
                                                   strict=True)]


def test_goal_walled_off_is_rejected(tmp_path: Path) -> None:
    path = _write_empty(tmp_path, walls=_pen(6.0, 5.0, 8.0, 7.0))  # around the goal (7, 6)
    with pytest.raises(ScenarioError, match=r"robot\.goal: \[7\.0, 6\.0\] is not reachable from "
                                            r"the start .* footprint .* 0\.37 m") as err:
        load_scenario(path)
    assert str(path) in str(err.value)
    # a goal set: the default goal is fine, the second one is penned in
    robot = {"start": [2.0, 2.0, 0.0], "goal": [7.0, 6.0], "goals": [[7.0, 6.0], [4.0, 8.0]],
             "step_limit": 300}
    with pytest.raises(ScenarioError, match=r"robot\.goals\[1\]: \[4\.0, 8\.0\] is not reachable"):
        load_scenario(_write_empty(tmp_path, robot=robot, walls=_pen(3.0, 7.0, 5.0, 9.0)))
    # a 1 m doorway in the pen's left wall (0.74 m needed): reachable, loads
    walls = _pen(6.0, 5.0, 8.0, 7.0)
    walls[3] = {"start": [6.0, 7.0], "end": [6.0, 6.5]}
    walls.append({"start": [6.0, 5.5], "end": [6.0, 5.0]})
    scn = load_scenario(_write_empty(tmp_path, walls=walls))
    assert scn.goal == (7.0, 6.0) and len(scn.obstacles) == 5
