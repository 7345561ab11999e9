"""FCL footprint collisions against the analytic 2-D tests, and the conservative gate."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.world.collision import FootprintCollider, centre_clearance
from sesn.world.geometry import box_circle_overlap, boxes_overlap
from sesn.world.robot import CIRCUMRADIUS, FOOTPRINT_HALF
from sesn.world.scenario import Obstacle, Person, Scenario, load_scenario

HX, HY = FOOTPRINT_HALF


def _analytic(scn: Scenario, x: float, y: float, yaw: float, hx: float, hy: float,
              people_xy: np.ndarray) -> bool:
    robot = (x, y, yaw, hx, hy)
    x0, y0, x1, y1 = scn.bounds
    for o in scn.obstacles:
        if o.shape == "box":
            if boxes_overlap(robot, (o.x, o.y, o.yaw, o.length / 2, o.width / 2)):
                return True
        elif box_circle_overlap(robot, o.x, o.y, o.radius):
            return True
    for (px, py), p in zip(people_xy, scn.people, strict=True):
        if box_circle_overlap(robot, px, py, p.radius):
            return True
    c, s = math.cos(yaw), math.sin(yaw)
    ex = abs(c) * hx + abs(s) * hy
    ey = abs(s) * hx + abs(c) * hy
    return x - ex < x0 or x + ex > x1 or y - ey < y0 or y + ey > y1


def _small_scene() -> Scenario:
    obstacles = (
        Obstacle("shelving_unit", "box", 3.0, 3.0, 0.3, 3.0, 1.0),
        Obstacle("machine", "box", 6.0, 6.0, 0.0, 1.5, 1.5),
        Obstacle("pillar", "circle", 6.0, 2.5, radius=0.4),
        Obstacle("stationary_person", "circle", 2.5, 6.5, radius=0.25),
    )
    people = (Person(((4.5, 4.5), (8.0, 8.0)), 1.0, 0.25),)
    return Scenario("small", (0.0, 0.0, 9.0, 9.0), (1.0, 1.0, 0.0), (8.0, 8.0), 100, 0,
                    obstacles, people=people)


def test_fcl_agrees_with_analytic_on_random_poses() -> None:
    scn = _small_scene()
    collider = FootprintCollider(scn)
    rng = np.random.default_rng(3)
    people = np.array([[4.5, 4.5]])
    collider.set_people(people)
    hits = misses = 0
    for _ in range(3000):
        x, y = rng.uniform(-0.2, 9.2, size=2)
        yaw = rng.uniform(-math.pi, math.pi)
        inner = _analytic(scn, x, y, yaw, HX - 2e-3, HY - 2e-3, people)
        outer = _analytic(scn, x, y, yaw, HX + 2e-3, HY + 2e-3, people)
        if inner != outer:  # within 2 mm of contact: numerically ambiguous, skip
            continue
        assert collider.collides(x, y, yaw) == inner, (x, y, yaw)
        hits += inner
        misses += not inner
    assert hits > 300 and misses > 300  # both cases were exercised


def test_people_move_in_fcl() -> None:
    scn = _small_scene()
    collider = FootprintCollider(scn)
    assert collider.collides(4.5, 4.5, 0.0, np.array([[4.5, 4.5]]))
    assert not collider.collides(4.5, 4.5, 0.0, np.array([[8.0, 8.0]]))
    # standing 0.2 + 0.25 - 0.01 m from a person at the robot's side: contact
    assert collider.collides(4.5, 4.5, 0.0, np.array([[4.5, 4.5 + HY + 0.24]]))
    assert not collider.collides(4.5, 4.5, 0.0, np.array([[4.5, 4.5 + HY + 0.26]]))


def test_gate_is_conservative_on_the_difficult_map() -> None:
    """Every pose that FCL finds in collision has centre clearance <= the circumradius."""
    scn = load_scenario("difficult")
    collider = FootprintCollider(scn)
    rng = np.random.default_rng(5)
    people = rng.uniform([1, 1], [24, 39], size=(len(scn.people), 2))
    collider.set_people(people)
    pr = np.array([p.radius for p in scn.people])
    room, boxes, circles = scn.room_array(), scn.boxes_array(), scn.circles_array()
    collisions = 0
    for _ in range(4000):
        x, y = rng.uniform([0, 0], [25, 40])
        yaw = rng.uniform(-math.pi, math.pi)
        clear = centre_clearance(x, y, room, boxes, circles, people, pr)
        if collider.collides(x, y, yaw):
            collisions += 1
            assert clear <= CIRCUMRADIUS + 1e-9
    assert collisions > 100


def test_centre_clearance_matches_static_clearance() -> None:
    scn = load_scenario("simple")
    rng = np.random.default_rng(2)
    empty = np.zeros((0, 2))
    for _ in range(200):
        x, y = rng.uniform([0, 0], [25, 40])
        got = centre_clearance(x, y, scn.room_array(), scn.boxes_array(), scn.circles_array(),
                               empty, np.zeros(0))
        assert got == pytest.approx(float(scn.static_clearance(x, y)), abs=1e-9)
