"""Walking people: they follow their routes, avoid the robot, and never enter obstacles."""

from __future__ import annotations

import numpy as np

from sesn.world.pedestrians import route_point_at
from sesn.world.scenario import Obstacle, Person, Scenario, load_scenario
from sesn.world.sim import BatchWorld


def _run(scn: Scenario, steps: int, n: int = 2, seed: int = 0) -> tuple[BatchWorld, np.ndarray]:
    world = BatchWorld(scn, n)
    rngs = [np.random.default_rng(seed + i) for i in range(n)]
    world.reset_worlds(list(range(n)), rngs, [scn.start] * n)
    traj = np.empty((steps, n, len(scn.people), 2))
    for t in range(steps):
        world.step(np.zeros(n), np.zeros(n))  # the robot stands still at the start
        traj[t] = world.people_pos
    return world, traj


def test_people_never_enter_walls_or_obstacles() -> None:
    scn = load_scenario("difficult")
    world, traj = _run(scn, 600)
    radii = np.array([p.radius for p in scn.people])
    clearance = scn.static_clearance(traj[..., 0], traj[..., 1])  # (T, N, P)
    assert np.all(clearance >= radii - 1e-6)
    # and they do walk: each person covers ground
    moved = np.hypot(*np.diff(traj, axis=0).transpose(3, 0, 1, 2)).sum(axis=0)
    assert np.all(moved > 10.0)


def test_people_are_deterministic_and_seeded() -> None:
    scn = load_scenario("simple")
    _, a = _run(scn, 100, seed=3)
    _, b = _run(scn, 100, seed=3)
    _, c = _run(scn, 100, seed=4)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_a_person_walks_around_a_pillar_on_its_route() -> None:
    pillar = Obstacle("pillar", "circle", 5.0, 5.0, radius=0.4)
    person = Person(((1.0, 5.05), (9.0, 5.05)), 1.0, 0.25)
    scn = Scenario("pillar", (0.0, 0.0, 10.0, 10.0), (1.0, 1.0, 0.0), (9.0, 1.0), 100, 0,
                   (pillar,), people=(person,))
    world = BatchWorld(scn, 1)
    world.reset_worlds([0], [np.random.default_rng(0)], [scn.start])
    world.people_pos[0, 0] = (1.0, 5.05)
    world.people_wp[0, 0] = 1
    reached = False
    for _ in range(300):
        world.step(np.zeros(1), np.zeros(1))
        x, y = world.people_pos[0, 0]
        assert np.hypot(x - 5.0, y - 5.0) >= 0.65 - 1e-6
        reached |= x > 8.5
    assert reached


def test_reactive_people_keep_away_from_the_robot_more_than_oblivious_ones() -> None:
    def min_gap(behaviour: str) -> float:
        person = Person(((5.0, 9.0), (5.0, 1.0)), 0.8, 0.25, behaviour)
        scn = Scenario("meet", (0.0, 0.0, 10.0, 10.0), (5.0, 5.0, 0.0), (9.0, 9.0), 100, 0,
                       people=(person,))
        world = BatchWorld(scn, 1)
        world.reset_worlds([0], [np.random.default_rng(0)], [scn.start])
        world.people_pos[0, 0] = (5.0, 9.0)
        world.people_wp[0, 0] = 1
        gaps = []
        for _ in range(150):
            world.step(np.zeros(1), np.zeros(1))
            gaps.append(np.hypot(*(world.people_pos[0, 0] - world.pose[0, :2])))
        return float(min(gaps))

    assert min_gap("reactive") > 0.5
    assert min_gap("oblivious") < 0.35  # walks into the robot's footprint circle


def test_route_point_at() -> None:
    route = np.array([[0.0, 0.0], [4.0, 0.0]])
    assert route_point_at(route, False, 0.25) == (2.0, 0.0, 1, 1)
    assert route_point_at(route, False, 0.75) == (2.0, 0.0, 0, -1)  # on the way back


def test_parallel_kernel_equals_serial() -> None:
    from sesn.world.sim import WorldOptions

    scn = load_scenario("difficult")
    worlds = [BatchWorld(scn, 3, WorldOptions(parallel=p)) for p in (False, True)]
    rng = np.random.default_rng(0)
    v = rng.uniform(0, 1, size=(50, 3))
    phi = rng.uniform(-1, 1, size=(50, 3))
    for w in worlds:
        w.reset_worlds([0, 1, 2], [np.random.default_rng(i) for i in range(3)],
                       [scn.start, (12.0, 20.0, 0.0), (20.0, 30.0, 2.0)])
        for t in range(50):
            w.step(v[t], phi[t])
    a, b = worlds
    np.testing.assert_array_equal(a.pose, b.pose)
    np.testing.assert_array_equal(a.people_pos, b.people_pos)
    np.testing.assert_array_equal(a.scans, b.scans)
    np.testing.assert_array_equal(a.collided, b.collided)


def test_parameter_validation() -> None:
    import pytest

    from sesn.world.pedestrians import SocialForceParams
    from sesn.world.sim import WorldOptions

    with pytest.raises(ValueError, match="tau must be positive"):
        SocialForceParams(tau=0.0)
    with pytest.raises(ValueError, match="anisotropy"):
        SocialForceParams(anisotropy=1.5)
    with pytest.raises(ValueError, match="lidar_range"):
        WorldOptions(lidar_range=-1.0)
