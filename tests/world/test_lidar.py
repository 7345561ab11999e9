"""LiDAR: hand-computed ranges, compiled kernel against the numpy reference, noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.world.geometry import pack_box
from sesn.world.lidar import (
    BEAM_ANGLES,
    LIDAR_RANGE,
    N_BEAMS,
    apply_noise,
    scan,
    scan_batch,
    scan_reference,
)
from sesn.world.scenario import load_scenario

BIG_ROOM = np.array([-50.0, -50.0, 50.0, 50.0])
NO_BOXES = np.zeros((0, 7))
NO_CIRCLES = np.zeros((0, 3))
AHEAD = N_BEAMS // 2  # beam at angle 0
LEFT = N_BEAMS * 3 // 4  # beam at +pi/2


def test_beam_layout() -> None:
    assert BEAM_ANGLES.shape == (N_BEAMS,)
    assert BEAM_ANGLES[0] == pytest.approx(-math.pi)
    assert BEAM_ANGLES[AHEAD] == pytest.approx(0.0, abs=1e-12)
    assert BEAM_ANGLES[1] - BEAM_ANGLES[0] == pytest.approx(math.radians(2.0))


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_box_face_at_known_distance(fn) -> None:  # type: ignore[no-untyped-def]
    # a 1 x 2 m box centred 3 m ahead: its near face is at x = 2.5
    boxes = pack_box(3.0, 0.0, 0.0, 1.0, 2.0)[None]
    r = fn((0.0, 0.0, 0.0), BIG_ROOM, boxes, NO_CIRCLES)
    assert r[AHEAD] == pytest.approx(2.5, abs=1e-9)
    # beam at +2 degrees hits the same face at 2.5 / cos(2 deg)
    assert r[AHEAD + 1] == pytest.approx(2.5 / math.cos(math.radians(2.0)), abs=1e-9)
    # nothing behind the robot: max range
    assert r[0] == LIDAR_RANGE


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_rotated_robot_and_rotated_box(fn) -> None:  # type: ignore[no-untyped-def]
    # robot at (1, 1) facing +y; a box rotated by 90 deg (so 2 m along x, 1 m along y) centred
    # at (1, 3): its lower face is at y = 2.5, i.e. 1.5 m ahead of the robot
    boxes = pack_box(1.0, 3.0, math.pi / 2, 1.0, 2.0)[None]
    r = fn((1.0, 1.0, math.pi / 2), BIG_ROOM, boxes, NO_CIRCLES)
    assert r[AHEAD] == pytest.approx(1.5, abs=1e-9)


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_tangent_ray_to_circle(fn) -> None:  # type: ignore[no-untyped-def]
    # circle of radius 1 centred at (2, 1): the ray along +x just touches it at (2, 0)
    circles = np.array([[2.0, 1.0, 1.0]])
    r = fn((0.0, 0.0, 0.0), BIG_ROOM, NO_BOXES, circles)
    assert r[AHEAD] == pytest.approx(2.0, abs=1e-6)
    # the beam 2 degrees to the right misses it
    assert r[AHEAD - 1] == LIDAR_RANGE


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_circle_straight_on_and_out_of_range(fn) -> None:  # type: ignore[no-untyped-def]
    circles = np.array([[0.0, 2.0, 0.5], [-10.0, 0.0, 1.0]])  # the second is 9 m away
    r = fn((0.0, 0.0, 0.0), BIG_ROOM, NO_BOXES, circles)
    assert r[LEFT] == pytest.approx(1.5, abs=1e-9)
    assert r[0] == LIDAR_RANGE  # beam at -pi towards the far circle: beyond 3.5 m


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_room_walls(fn) -> None:  # type: ignore[no-untyped-def]
    room = np.array([0.0, 0.0, 4.0, 2.0])
    r = fn((1.0, 1.0, 0.0), room, NO_BOXES, NO_CIRCLES)
    assert r[AHEAD] == pytest.approx(3.0)
    assert r[LEFT] == pytest.approx(1.0)
    assert r[0] == pytest.approx(1.0)  # behind: the wall at x = 0


@pytest.mark.parametrize("fn", [scan, scan_reference])
def test_people_are_seen(fn) -> None:  # type: ignore[no-untyped-def]
    r = fn((0.0, 0.0, 0.0), BIG_ROOM, NO_BOXES, NO_CIRCLES, np.array([[1.0, 0.0]]),
           np.array([0.25]))
    assert r[AHEAD] == pytest.approx(0.75)


@pytest.mark.parametrize("name", ["difficult", "training"])
def test_kernel_matches_reference_on_random_poses(name: str) -> None:
    scn = load_scenario(name)
    rng = np.random.default_rng(7)
    room, boxes, circles = scn.room_array(), scn.boxes_array(), scn.circles_array()
    checked = 0
    while checked < 300:
        x = rng.uniform(*scn.bounds[0::2])
        y = rng.uniform(*scn.bounds[1::2])
        if scn.static_clearance(x, y) <= 0.05:
            continue
        people = rng.uniform(scn.bounds[:2], scn.bounds[2:], size=(6, 2))
        pr = np.full(6, 0.25)
        if np.any(np.hypot(*(people - [x, y]).T) < 0.3):
            continue
        pose = (x, y, rng.uniform(-math.pi, math.pi))
        fast = scan(pose, room, boxes, circles, people, pr)
        ref = scan_reference(pose, room, boxes, circles, people, pr)
        np.testing.assert_allclose(fast, ref, atol=1e-7)
        checked += 1


def test_batch_equals_single_scans() -> None:
    scn = load_scenario("simple")
    poses = np.array([[3.0, 1.5, 1.0], [12.0, 20.0, -2.0], [22.0, 38.0, 0.3]])
    people = np.random.default_rng(1).uniform([0, 0], [25, 40], size=(3, 5, 2))
    pr = np.full(5, 0.25)
    batch = scan_batch(poses, scn.room_array(), scn.boxes_array(), scn.circles_array(),
                       people, pr, LIDAR_RANGE)
    for w in range(3):
        single = scan(poses[w], scn.room_array(), scn.boxes_array(), scn.circles_array(),
                      people[w], pr)
        np.testing.assert_array_equal(batch[w], single)


def test_noise_and_dropout() -> None:
    rng = np.random.default_rng(0)
    ranges = np.full((200, N_BEAMS), 2.0)
    noisy = apply_noise(ranges, rng, 0.05, 0.0)
    assert abs(float(noisy.std()) - 0.05) < 0.005
    assert abs(float(noisy.mean()) - 2.0) < 0.005
    dropped = apply_noise(ranges, rng, 0.0, 0.1)
    share = float((dropped == LIDAR_RANGE).mean())
    assert 0.08 < share < 0.12
    assert np.all((dropped == 2.0) | (dropped == LIDAR_RANGE))
    clipped = apply_noise(np.full(1000, 3.49), rng, 0.5, 0.0)
    assert clipped.max() <= LIDAR_RANGE and clipped.min() >= 0.0
