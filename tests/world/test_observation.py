"""The one observation contract (``sesn.observation``): the env, the compiled writer, the
policy node's numpy builder and the networks agree on it."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from sesn_policy.controller import (
    Controller,
    Pose2D,
    build_observation,
    check_people,
    check_ranges,
)

from sesn import env as sesn_env
from sesn import observation as ob
from sesn.agents import networks
from sesn.env import FactoryNavEnv, VectorFactoryNav
from sesn.world.robot import DT
from sesn.world.sim import WorldOptions


def _node_observation(env: FactoryNavEnv, prev_ranges: np.ndarray | None,
                      goal: np.ndarray, w: np.ndarray,
                      positions: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """What the policy node builds from the env's true state (as /scan and /odom carry it);
    ``positions`` (this episode's so far) gets the current one appended."""
    world = env.world
    ranges = check_ranges(world.scans[0])
    x, y, yaw = (float(c) for c in world.pose[0])
    v, phi = (float(c) for c in world.cmd[0])
    positions.append((x, y))
    people = np.column_stack([world.people_pos[0], world.people_vel[0], world.crowd.radius])
    obs = build_observation(ranges, prev_ranges, Pose2D(x=x, y=y, yaw=yaw, v=v, phi=phi),
                            (float(goal[0]), float(goal[1])), w, positions,
                            people=check_people(people))
    return obs, ranges


def test_policy_node_observation_equals_the_env_observation() -> None:
    env = FactoryNavEnv("difficult")
    env.action_space.seed(3)
    space = ob.observation_space()
    rng = np.random.default_rng(3)
    steps = 0
    for episode in range(3):
        options = None
        if episode > 0:  # a random goal anywhere: every goal angle, distances beyond the clip
            x0, y0, x1, y1 = env.scenario.bounds
            options = {"goal": (rng.uniform(x0, x1), rng.uniform(y0, y1))}
        obs, info = env.reset(seed=episode, options=options)
        goal = np.asarray(options["goal"] if options else env.scenario.goal)
        w = info["preference"]
        positions: list[tuple[float, float]] = []
        node, prev = _node_observation(env, None, goal, w, positions)
        np.testing.assert_allclose(node, obs, rtol=0, atol=1e-6)
        seen = 0
        assert space.contains(obs) and space.contains(node)
        for _ in range(200):  # past the longest HISTORY lag (180 steps)
            obs, _, term, trunc, _ = env.step(env.action_space.sample())
            node, prev = _node_observation(env, prev, goal, w, positions)
            assert node.dtype == np.float32 and node.shape == (ob.OBS_DIM,)
            np.testing.assert_allclose(node, obs, rtol=0, atol=1e-6)
            assert space.contains(obs), "an env observation is outside observation_space()"
            steps += 1
            moved = np.abs(obs[ob.HISTORY]).max() > 0.0
            seen += int(obs[ob.PEOPLE_START] > 0.0)
            if term or trunc:
                break
    assert steps >= 200 and moved
    assert seen > 0, "nobody was ever seen: PEOPLE was not compared"


def test_make_observation_batches_like_rows_and_validates_shapes() -> None:
    rng = np.random.default_rng(0)
    b = 6
    ranges = rng.uniform(0.1, ob.LIDAR_RANGE, (b, ob.N_BEAMS))
    prev = rng.uniform(0.1, ob.LIDAR_RANGE, (b, ob.N_BEAMS))
    x, y, yaw = rng.uniform(0, 20, b), rng.uniform(0, 20, b), rng.uniform(-4, 4, b)
    v, phi = rng.uniform(0, ob.V_MAX, b), rng.uniform(-ob.PHI_MAX, ob.PHI_MAX, b)
    goal = rng.uniform(0, 60, (b, 2))
    w = rng.dirichlet(np.ones(3), b)
    batch = ob.make_observation(ranges, prev, x, y, yaw, v, phi, goal, w)
    assert batch.shape == (b, ob.OBS_DIM) and batch.dtype == np.float32
    for i in range(b):
        row = ob.make_observation(ranges[i], prev[i], x[i], y[i], yaw[i], v[i], phi[i],
                                  goal[i], w[i])
        np.testing.assert_array_equal(row, batch[i])
    np.testing.assert_allclose(batch[:, ob.PREF], w.astype(np.float32))
    assert (batch[:, ob.GOAL_DIST_INDEX] <= 1.0).all()
    first = ob.make_observation(ranges[0], None, 1.0, 1.0, 0.0, 0.0, 0.0, (2.0, 1.0), w[0])
    np.testing.assert_array_equal(first[ob.SCAN_DIFF], 0.0)
    np.testing.assert_allclose(first[ob.GOAL], [1.0 / ob.GOAL_DIST_SCALE, 0.0], atol=1e-7)
    with pytest.raises(ValueError, match="ranges"):
        ob.make_observation(ranges[0, :10], None, 0, 0, 0, 0, 0, (1, 1), w[0])
    with pytest.raises(ValueError, match="goal"):
        ob.make_observation(ranges[0], None, 0, 0, 0, 0, 0, (1, 1, 1), w[0])


def test_vector_env_rows_and_another_lidar_range_follow_the_contract() -> None:
    """The batched compiled writers (observe_row, people_rows), with scans normalised by a
    non-default range."""
    opts = WorldOptions(lidar_range=5.0)
    venv = VectorFactoryNav(3, "difficult", seed=1, world_options=opts)
    goals = np.array([[5.0, 30.0], [20.0, 5.0], [12.0, 20.0]])
    for i, g in enumerate(goals):
        venv.set_task(i, goal=tuple(g))
    obs, _ = venv.reset(seed=1)
    rng = np.random.default_rng(1)
    prev = None
    track: list[np.ndarray] = []
    for _ in range(25):
        world = venv.world
        track.append(world.pose[:, :2].copy())
        past = np.stack([track[max(len(track) - 1 - lag, 0)] for lag in ob.HISTORY_LAGS], 1)
        people = np.concatenate([world.people_pos, world.people_vel], axis=-1)
        expect = ob.make_observation(world.scans, prev, world.pose[:, 0], world.pose[:, 1],
                                     world.pose[:, 2], world.cmd[:, 0], world.cmd[:, 1],
                                     goals, venv.preferences, max_range=opts.lidar_range,
                                     past_xy=past, people=people,
                                     people_radius=world.crowd.radius)
        np.testing.assert_allclose(obs, expect, rtol=0, atol=1e-6)
        assert all(ob.observation_space().contains(o) for o in obs)
        prev = world.scans.copy()
        obs, _, term, trunc, _ = venv.step(rng.uniform(-1, 1, (3, 2)))
        assert not (term.any() or trunc.any())


def test_the_env_sees_the_people_of_a_crowd_as_people_features_does() -> None:
    """The compiled PEOPLE writer against the numpy rules, among 22 walking people."""
    from sesn.world.suites import load_suite

    crowd = next(m.scenario for m in load_suite("validation") if m.group == "crowd")
    venv = VectorFactoryNav(3, crowd, seed=2, world_options=WorldOptions(lidar_range=10.0))
    obs, _ = venv.reset(seed=2)
    seen = np.zeros(ob.PEOPLE_SLOTS, dtype=int)
    for _ in range(60):  # turning on the spot: the people walk past, nobody is hit
        world = venv.world
        people = np.concatenate([world.people_pos, world.people_vel], axis=-1)
        expect = ob.people_features(people, world.crowd.radius, world.pose[:, 0],
                                    world.pose[:, 1], world.pose[:, 2], world.scans, 10.0)
        np.testing.assert_allclose(obs[:, ob.PEOPLE], expect, rtol=0, atol=1e-6)
        seen += (obs[:, ob.PEOPLE_START::ob.PEOPLE_FEATURES] > 0).sum(axis=0)
        obs, _, term, trunc, _ = venv.step(np.tile([-1.0, 0.5], (3, 1)))
        assert not (term.any() or trunc.any())
    assert (seen > 0).all(), f"slots never filled: {seen}"


def test_env_and_networks_take_the_layout_from_the_contract() -> None:
    for name in ("OBS_DIM", "SCAN", "SCAN_DIFF", "GOAL", "VEL", "GOAL_VEL", "PREF", "HISTORY",
                 "PEOPLE", "GOAL_DIST_SCALE", "observation_space"):
        assert getattr(sesn_env, name) is getattr(ob, name), name
    for name in ("OBS_DIM", "N_BEAMS", "SCAN", "SCAN_DIFF", "GOAL_VEL", "PREF", "HISTORY",
                 "PEOPLE"):
        assert getattr(networks, name) is getattr(ob, name), name
    assert (ob.OBS_DIM, ob.PRE_PEOPLE_OBS_DIM, ob.LEGACY_OBS_DIM, ob.N_BEAMS) == (388, 373, 367,
                                                                                 180)
    parts = [ob.SCAN, ob.SCAN_DIFF, ob.GOAL, ob.VEL, ob.PREF, ob.HISTORY, ob.PEOPLE]  # in order
    assert parts[0].start == 0 and parts[-1].stop == ob.OBS_DIM
    assert all(a.stop == b.start for a, b in zip(parts, parts[1:], strict=False))
    assert slice(ob.GOAL.start, ob.VEL.stop) == ob.GOAL_VEL
    space = ob.observation_space()
    assert space.shape == (ob.OBS_DIM,) and space.dtype == np.float32
    actor = networks.Actor(networks.NetworkConfig())
    with torch.no_grad():
        a = actor(torch.zeros(4, ob.OBS_DIM))
    assert a.shape == (4, networks.ACTION_DIM)


def test_history_is_where_the_robot_was_in_its_own_frame() -> None:
    lags = np.asarray(ob.HISTORY_LAGS, dtype=np.float64)
    reach = lags * DT * ob.V_MAX
    # heading +y at (0, 0); it was half the reachable distance behind, then to its right
    past = np.stack([np.zeros_like(lags), -0.5 * reach], 1)
    f = ob.history_features(past, 0.0, 0.0, np.pi / 2)
    np.testing.assert_allclose(f.reshape(-1, 2), np.tile([-0.5, 0.0], (len(lags), 1)), atol=1e-12)
    past = np.stack([0.25 * reach, np.zeros_like(lags)], 1)
    f = ob.history_features(past, 0.0, 0.0, np.pi / 2)
    np.testing.assert_allclose(f.reshape(-1, 2), np.tile([0.0, -0.25], (len(lags), 1)), atol=1e-12)
    far = ob.history_features(np.full((len(lags), 2), 1e3), 0.0, 0.0, 0.0)
    assert far.max() == 1.0  # clipped into the observation bounds
    with pytest.raises(ValueError, match="past positions"):
        ob.history_features(np.zeros((2, 2)), 0.0, 0.0, 0.0)
    # None is the first step of an episode: no movement yet
    row = ob.make_observation(np.full(ob.N_BEAMS, 1.0), None, 1.0, 2.0, 0.3, 0.0, 0.0,
                              (5.0, 5.0), np.array([0.5, 0.4, 0.1]))
    np.testing.assert_array_equal(row[ob.HISTORY], 0.0)


class _Recorder:
    """Stands in for the policy: keeps what the controller built, drives straight."""

    def __init__(self) -> None:
        self.seen: list[np.ndarray] = []

    def act(self, obs: np.ndarray) -> np.ndarray:
        self.seen.append(obs.copy())
        return np.array([0.0, 0.3])


def test_the_controller_keeps_the_pose_history_of_the_env() -> None:
    """Controller.command, step after step, builds the env's HISTORY; a jump (a new episode)
    forgets it."""
    env = FactoryNavEnv("empty")  # nothing to hit: 190 slow steps stay one episode
    rec = _Recorder()
    obs, info = env.reset(seed=4)
    ctl = Controller(rec, info["preference"])
    ctl.set_goal(env.scenario.goal)
    rng = np.random.default_rng(4)
    for _ in range(190):
        world = env.world
        pose = Pose2D(*(float(c) for c in world.pose[0]), *(float(c) for c in world.cmd[0]))
        ctl.command(world.scans[0], pose)
        np.testing.assert_allclose(rec.seen[-1], obs, rtol=0, atol=1e-6)
        obs, _, term, trunc, _ = env.step(rng.uniform([-1.0, -1.0], [-0.4, 1.0]))
        assert not (term or trunc)
    assert np.abs(rec.seen[-1][ob.HISTORY]).min() > 0.0
    x, y, yaw = (float(c) for c in env.world.pose[0])
    ctl.command(env.world.scans[0], Pose2D(x + 5.0, y, yaw, 0.0, 0.0))
    np.testing.assert_array_equal(rec.seen[-1][ob.HISTORY], 0.0)


class _LongRangeRecorder:
    """A policy trained on a 10 m LiDAR that records what it is given (and stands still)."""

    lidar_range = 10.0

    def __init__(self) -> None:
        self.seen: list[np.ndarray] = []

    def act(self, obs: np.ndarray) -> np.ndarray:
        self.seen.append(np.array(obs, copy=True))
        return np.array([-1.0, 0.0])


def test_a_longer_lidar_policy_sees_through_the_node_what_the_env_gives_it() -> None:
    """The sim's LaserScan of a 10 m world, read by the policy node's conversion and controller
    for a 10 m policy, is the env's observation; beams without a return (published at
    range_max) read as the policy's range."""
    from builtin_interfaces.msg import Time
    from sesn_policy.conversions import people_rows, scan_ranges
    from sesn_sim.conversions import people_msg, scan_msg

    opts = WorldOptions(lidar_range=10.0)
    env = FactoryNavEnv("difficult", world_options=opts)
    obs, info = env.reset(seed=4, options={"goal": (12.0, 20.0)})
    rec = _LongRangeRecorder()
    ctl = Controller(rec, info["preference"])
    assert ctl.max_range == 10.0
    ctl.set_goal((12.0, 20.0))
    rng = np.random.default_rng(4)
    far = 0
    for _ in range(40):
        world = env.world
        msg = scan_msg(world.scans[0], Time(), opts.lidar_range)
        assert msg.range_max == 10.0
        x, y, yaw = (float(c) for c in world.pose[0])
        v, phi = (float(c) for c in world.cmd[0])
        state = np.column_stack([world.people_pos[0], world.people_vel[0], world.crowd.radius])
        ctl.set_people(people_rows(people_msg(state, Time())))
        ctl.command(scan_ranges(msg), Pose2D(x=x, y=y, yaw=yaw, v=v, phi=phi))
        np.testing.assert_allclose(rec.seen[-1], obs, rtol=0, atol=1e-6)
        far += int((world.scans[0] > ob.LIDAR_RANGE).sum())
        obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 2))
        assert not (term or trunc)
    assert far > 0, "the 10 m LiDAR never saw beyond 3.5 m: the test shows nothing"


def test_readings_at_or_beyond_range_max_are_no_return() -> None:
    from sensor_msgs.msg import LaserScan
    from sesn_policy.conversions import scan_ranges

    msg = LaserScan()
    msg.range_max = 3.5
    msg.ranges = [1.0, 3.5, 7.0, float("inf")] + [2.0] * (ob.N_BEAMS - 4)
    r = scan_ranges(msg)
    assert r[0] == 1.0 and np.isinf(r[1:4]).all()
    np.testing.assert_array_equal(check_ranges(r, 10.0)[:4], [1.0, 10.0, 10.0, 10.0])
    np.testing.assert_array_equal(check_ranges(r)[:4], [1.0, 3.5, 3.5, 3.5])
    msg.range_max = 0.0  # a sensor that does not say: the readings as they are
    assert scan_ranges(msg)[2] == 7.0


def test_people_features_see_the_nearest_unhidden_people_in_the_robot_frame() -> None:
    open_scan = np.full(ob.N_BEAMS, 10.0)
    # robot at the origin heading +y; people ahead (2 m), right (3 m, walking -x), behind-left
    people = np.array([[3.0, 0.0, -1.0, 0.0], [0.0, 2.0, 0.0, 0.0], [20.0, 0.0, 0.0, 0.0],
                       [-1.0, -1.0, 0.5, 0.5]])
    f = ob.people_features(people, 0.3, 0.0, 0.0, np.pi / 2, open_scan, 10.0).reshape(3, 5)
    # nearest first: behind-left (1.41 m), ahead, right; the one 20 m away is out of range
    np.testing.assert_allclose(f[0], [1.0, -0.1, 0.1, 0.25, -0.25], atol=1e-12)
    np.testing.assert_allclose(f[1], [1.0, 0.2, 0.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(f[2], [1.0, 0.0, -0.3, 0.0, 0.5], atol=1e-12)
    # heading +x, the beam towards (3, 0) (beam 90, straight ahead) stops at 1 m: hidden
    hidden = open_scan.copy()
    hidden[90] = 1.0
    f = ob.people_features(people, 0.3, 0.0, 0.0, 0.0, hidden, 10.0).reshape(3, 5)
    assert f[:, 0].tolist() == [1.0, 1.0, 0.0] and not f[2].any()
    np.testing.assert_allclose(f[1], [1.0, 0.0, 0.2, 0.0, 0.0], atol=1e-12)
    # the scan's return on the person itself (its near side) still counts as seen
    hidden[90] = 3.0 - 0.3
    assert ob.people_features(people, 0.3, 0.0, 0.0, 0.0, hidden, 10.0)[10] == 1.0
    # nobody, a batch, and the bad shapes
    assert not ob.people_features(np.zeros((0, 4)), 0.3, 0.0, 0.0, 0.0, open_scan).any()
    batch = ob.people_features(np.stack([people, people]), 0.3, np.zeros(2), np.zeros(2),
                               np.array([np.pi / 2, 0.0]), np.stack([open_scan, hidden]), 10.0)
    assert batch.shape == (2, ob.PEOPLE_SLOTS * ob.PEOPLE_FEATURES)
    np.testing.assert_array_equal(
        batch[0], ob.people_features(people, 0.3, 0.0, 0.0, np.pi / 2, open_scan, 10.0))
    with pytest.raises(ValueError, match="people"):
        ob.people_features(np.zeros((2, 3)), 0.3, 0.0, 0.0, 0.0, open_scan)
    row = ob.make_observation(open_scan, None, 0.0, 0.0, np.pi / 2, 0.0, 0.0, (5.0, 5.0),
                              np.array([0.5, 0.4, 0.1]), 10.0, people=people,
                              people_radius=0.3)
    assert ob.observation_space().contains(row) and row[ob.PEOPLE_START] == 1.0


def test_only_networks_built_with_people_read_the_people() -> None:
    torch.manual_seed(0)
    obs = torch.zeros(2, ob.OBS_DIM)
    other = obs.clone()
    other[:, ob.PEOPLE] = torch.linspace(-1.0, 1.0, ob.PEOPLE.stop - ob.PEOPLE.start)
    with torch.no_grad():
        plain = networks.Actor(networks.NetworkConfig())
        assert torch.equal(plain(obs), plain(other))
        reading = networks.Actor(networks.NetworkConfig(use_people=True))
        assert not torch.equal(reading(obs), reading(other))
