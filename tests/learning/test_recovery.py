"""The stall recovery (sesn.agents.recovery): a policy that holds the robot still is helped
on by a short pursuit of its goal input, which the safety filter still checks."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
import yaml

from sesn.agents.networks import Actor, NetworkConfig
from sesn.agents.policy import Policy
from sesn.agents.recovery import BLOCKED_AFTER, TURN_FIRST, StallRecovery
from sesn.agents.shield import ShieldConfig
from sesn.agents.waypoints import WaypointConfig
from sesn.env import action_to_command
from sesn.evaluation import Task, run_tasks
from sesn.metrics import aggregate
from sesn.observation import make_observation
from sesn.world.lidar import N_BEAMS
from sesn.world.scenario import load_scenario
from sesn.world.sim import WorldOptions

W = np.array((0.55, 0.35, 0.1))
WO = WorldOptions(lidar_range=10.0)


def observation(v: float, goal: tuple[float, float], ranges: float | np.ndarray = 10.0
                ) -> np.ndarray:
    """One observation of a robot at the origin facing +x, last applied speed ``v``."""
    scan = np.broadcast_to(np.asarray(ranges, dtype=np.float64), (N_BEAMS,)).copy()
    return make_observation(scan, None, 0.0, 0.0, 0.0, v, 0.0, goal, W, max_range=10.0)


def still_actor() -> Actor:
    """An actor that always commands v = 0 and no turn (tanh of a -8 bias, outputs 0)."""
    actor = Actor(NetworkConfig(hidden=(16,), scan_features=4))
    with torch.no_grad():
        for p in actor.parameters():
            p.zero_()
        actor.trunk.head.bias[..., 0] = -8.0
    return actor


POLICY_ACTION = np.array([[-1.0, 0.0]], dtype=np.float32)


def test_a_stall_starts_the_pursuit_after_the_patience_and_ends_after_its_steps():
    cfg = WaypointConfig(stall_patience=3, stall_steps=2, stall_speed=0.5)
    rec = StallRecovery(cfg)
    ahead = observation(0.0, (4.0, 0.0))[None]
    outs = [rec.apply(ahead, POLICY_ACTION) for _ in range(6)]
    # steps 1-2 count, step 3 reaches the patience: two pursuit steps, then the policy again
    for k in (0, 1, 4):
        np.testing.assert_array_equal(outs[k], POLICY_ACTION)
    for k in (2, 3):
        v, phi = action_to_command(outs[k][0])
        assert v == pytest.approx(0.5) and phi == pytest.approx(0.0, abs=1e-6)
    assert rec.steps == 2


def test_the_pursuit_turns_on_the_spot_towards_a_goal_behind():
    rec = StallRecovery(WaypointConfig(stall_patience=1))
    left_behind = observation(0.0, (-1.0, 1.0))[None]  # 135 degrees to the left
    v, phi = action_to_command(rec.apply(left_behind, POLICY_ACTION)[0])
    assert v == pytest.approx(0.0) and phi > 0.0
    rec = StallRecovery(WaypointConfig(stall_patience=1))
    right_ahead = observation(0.0, (4.0, -4.0 * math.tan(0.5 * TURN_FIRST)))[None]
    v, phi = action_to_command(rec.apply(right_ahead, POLICY_ACTION)[0])
    assert v > 0.0 and phi < 0.0


def test_a_pursuit_drive_that_leaves_the_robot_at_rest_turns_on_the_spot_instead():
    """Goal 0.1 rad to the right, straight ahead as far as the pursuit goes: while the robot
    stays at rest (the filter refused the drive: a wall just ahead), the pursuit drives for
    ``BLOCKED_AFTER`` steps and then turns on the spot towards the goal's side; where the
    drive gets the robot moving it goes on driving."""
    cfg = WaypointConfig(stall_patience=1, stall_steps=8)
    goal = (4.0, -4.0 * math.tan(0.1))
    rec = StallRecovery(cfg)
    at_rest = observation(0.0, goal)[None]
    commands = [action_to_command(rec.apply(at_rest, POLICY_ACTION)[0]) for _ in range(8)]
    for v, _ in commands[:BLOCKED_AFTER]:
        assert v == pytest.approx(cfg.stall_speed)
    for v, phi in commands[BLOCKED_AFTER:]:
        assert v == pytest.approx(0.0) and phi < 0.0
    rec = StallRecovery(cfg)
    rec.apply(at_rest, POLICY_ACTION)
    moving = observation(0.4, goal)[None]
    for _ in range(7):
        v, _ = action_to_command(rec.apply(moving, POLICY_ACTION)[0])
        assert v == pytest.approx(cfg.stall_speed)


def test_a_moving_robot_is_never_taken_over_and_a_reset_forgets_the_count():
    rec = StallRecovery(WaypointConfig(stall_patience=2))
    moving = observation(0.3, (4.0, 0.0))[None]
    for _ in range(10):
        np.testing.assert_array_equal(rec.apply(moving, POLICY_ACTION), POLICY_ACTION)
    still = observation(0.0, (4.0, 0.0))[None]
    rec.apply(still, POLICY_ACTION)
    rec.reset([0])
    np.testing.assert_array_equal(rec.apply(still, POLICY_ACTION), POLICY_ACTION)
    assert not np.array_equal(rec.apply(still, POLICY_ACTION), POLICY_ACTION)
    with pytest.raises(ValueError, match="1 observations but 2 actions"):
        rec.apply(still, np.zeros((2, 2), np.float32))


def test_the_safety_filter_still_checks_the_pursuit():
    """A wall 0.35 m ahead all round, goal straight ahead: the pursuit alone drives into it,
    through the filter the robot does not move forward."""
    cfg = WaypointConfig(stall_patience=1)
    near_wall = observation(0.0, (4.0, 0.0), ranges=0.35)
    bare = Policy(still_actor(), "sesn", lidar_range=10.0, waypoints=cfg)
    v, _ = action_to_command(bare.act(near_wall))
    assert v == pytest.approx(cfg.stall_speed)
    shielded = Policy(still_actor(), "sesn", lidar_range=10.0, waypoints=cfg,
                      shield=ShieldConfig())
    v, _ = action_to_command(shielded.act(near_wall))
    assert v < 0.05


def test_the_recovery_comes_with_the_waypoints_and_goes_with_stall_patience_0():
    assert Policy(still_actor(), "sesn").recovery is None
    policy = Policy(still_actor(), "sesn", waypoints=WaypointConfig())
    assert policy.recovery is not None
    policy.waypoints = WaypointConfig(stall_patience=0)
    assert policy.recovery is None


def open_room(tmp_path) -> str:
    data = {
        "name": "open-room", "description": "an empty room", "seed": 0,
        "bounds": [0.0, 0.0, 10.0, 6.0],
        "robot": {"start": [2.0, 3.0, 0.0], "goal": [7.0, 3.0], "step_limit": 300},
        "walls": [], "obstacles": [], "speed_zones": [], "people": [],
    }
    path = tmp_path / "room.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_a_policy_that_stands_still_reaches_the_goal_with_the_recovery_in_a_real_env(
        tmp_path):
    """run_tasks with the evaluation's planner: without the recovery every episode times
    out; with it every one arrives (through the box filter), and run_tasks restarts the
    counters of each finished episode's row."""
    scenario = load_scenario(open_room(tmp_path))
    tasks = [Task(preference=tuple(W)) for _ in range(4)]
    results = {}
    for patience in (0, 30):
        cfg = WaypointConfig(stall_patience=patience)
        policy = Policy(still_actor(), "sesn", lidar_range=10.0, waypoints=cfg,
                        shield=ShieldConfig())
        eps = run_tasks(policy.act, tasks, scenario, num_envs=2, seed=1, world_options=WO,
                        waypoints=policy.waypoints)
        results[patience] = aggregate(eps)
    assert results[0]["sr"] == 0.0
    assert results[30]["sr"] == 1.0


def test_run_tasks_tells_a_driver_with_reset_rows_of_each_new_episode(tmp_path):
    scenario = load_scenario(open_room(tmp_path))

    class Counting:
        def __init__(self) -> None:
            self.calls: list[object] = []

        def reset_rows(self, rows=None) -> None:
            self.calls.append(None if rows is None else list(rows))

        def act(self, obs: np.ndarray) -> np.ndarray:
            return np.tile(np.array([0.6, 0.0], np.float32), (len(obs), 1))

    driver = Counting()
    run_tasks(driver.act, [Task(preference=tuple(W)) for _ in range(3)], scenario,
              num_envs=2, seed=0, world_options=WO)
    assert driver.calls[0] is None
    ended = [r for rows in driver.calls[1:] for r in rows]
    # row 0 ran two of the three tasks; row 1 drove on (an automatic reset) after its one
    assert ended.count(0) >= 2 and ended.count(1) >= 1 and set(ended) == {0, 1}


@pytest.mark.parametrize("field, value", [("stall_patience", -1), ("stall_patience", 1.5),
                                          ("stall_steps", 0), ("stall_speed", 0.0),
                                          ("stall_slow", 2.0)])
def test_bad_recovery_settings_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"waypoints.{field}"):
        WaypointConfig(**{field: value})

