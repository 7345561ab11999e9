"""The sim and policy nodes in one in-process executor, exchanging real messages in lockstep."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from nodes_helpers import policy_checkpoint, policy_node, sim_node, untrained_checkpoint
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import LaserScan

from sesn_msgs.msg import EpisodeOutcome, People, Person, Preference
from sesn_msgs.srv import ResetEpisode, SetGoal

LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                     reliability=ReliabilityPolicy.RELIABLE)


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    return policy_checkpoint(tmp_path_factory.mktemp("ckpt"))


def goal_pose(x: float, y: float) -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id = "map"
    msg.pose.position.x, msg.pose.position.y = x, y
    msg.pose.orientation.w = 1.0
    return msg


class Probe:
    """A test node that records /odom, /cmd_vel and /episode and can publish goals and w."""

    def __init__(self, graph, name: str = "probe") -> None:
        self.node = graph.node(name)
        self.graph = graph
        self.odom: list[Odometry] = []
        self.cmds: list[Twist] = []
        self.episodes: list[EpisodeOutcome] = []
        self.node.create_subscription(Odometry, "/odom", self.odom.append, 100)
        self.node.create_subscription(Twist, "/cmd_vel", self.cmds.append, 100)
        self.node.create_subscription(EpisodeOutcome, "/episode", self.episodes.append, 100)
        self.goal_pub = self.node.create_publisher(PoseStamped, "/goal_pose", 10)
        self.pref_pub = self.node.create_publisher(Preference, "/preference", LATCHED)

    def wait_connected(self, subscribers: int = 2) -> None:
        assert self.graph.spin_until(lambda: self.goal_pub.get_subscription_count() >= subscribers)

    def send_goal(self, x: float, y: float) -> None:
        self.goal_pub.publish(goal_pose(x, y))


def odom_track(msgs: list[Odometry]) -> list[tuple[int, float, float, float]]:
    """(stamp, x, y, qz) per stamp: a holding sim re-sends its /odom, as often as time allows."""
    track: dict[int, tuple[int, float, float, float]] = {}
    for m in msgs:
        stamp = m.header.stamp.sec * 10**9 + m.header.stamp.nanosec
        track.setdefault(stamp, (stamp, m.pose.pose.position.x, m.pose.pose.position.y,
                                 m.pose.pose.orientation.z))
    return list(track.values())


def test_robot_reaches_a_near_goal_in_lockstep(ros_graph, checkpoint):
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", seed=1))
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint))
    probe = Probe(ros_graph)
    probe.wait_connected()
    probe.send_goal(4.0, 2.0)  # 2 m straight ahead of the start (2, 2, yaw 0)

    assert ros_graph.spin_until(lambda: len(probe.episodes) >= 1, timeout=30)
    outcome = probe.episodes[0]
    assert outcome.status == EpisodeOutcome.SUCCESS
    assert (outcome.goal.x, outcome.goal.y) == (4.0, 2.0)
    assert outcome.scenario == "empty" and outcome.steps == sim.steps_total
    assert outcome.path_length == pytest.approx(2.0, abs=0.6)
    last = probe.odom[-1].pose.pose.position
    assert math.hypot(last.x - 4.0, last.y - 2.0) < 0.6
    # one command per observation: the policy acted once per world step
    assert policy.steps >= sim.steps_total


def test_a_longer_lidar_runs_end_to_end_and_a_shorter_sensor_is_named(ros_graph, tmp_path,
                                                                       capfd):
    """A policy trained on a 10 m LiDAR with a sim of 10 m: the scans carry range_max 10 and
    returns beyond 3.5 m, the policy reads them with its range and drives; against a 3.5 m sim
    it drives too and says once that the sensor is shorter."""
    from sesn.agents.checkpoint import load_checkpoint, save_checkpoint
    from sesn.agents.policy import trained_lidar_range

    data = load_checkpoint(untrained_checkpoint(tmp_path / "untrained.pt"))
    data["normalisation"] = {**data["normalisation"], "lidar_range": 10.0}
    long_policy = tmp_path / "long.pt"
    header = ("format", "format_version", "sesn_version")
    save_checkpoint(long_policy, {k: v for k, v in data.items() if k not in header})
    assert trained_lidar_range(long_policy) == 10.0
    for sim_range in (10.0, 3.5):
        sim = ros_graph.add(sim_node(ros_graph.context, scenario="simple", seed=3,
                                     markers_every=0, lidar_range=sim_range))
        policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=long_policy))
        probe = Probe(ros_graph, f"probe_{int(sim_range)}")
        scans: list[LaserScan] = []
        probe.node.create_subscription(LaserScan, "/scan", scans.append, 100)
        probe.wait_connected()
        probe.send_goal(20.0, 35.0)
        assert ros_graph.spin_until(lambda c=probe.cmds: len(c) >= 30, timeout=30)
        assert policy.controller.max_range == 10.0
        assert {m.range_max for m in scans} == {sim_range}
        top = max(max(m.ranges) for m in scans)
        assert top == pytest.approx(sim_range) and (sim_range == 3.5 or
                                                    any(3.5 < r < 10.0 for m in scans
                                                        for r in m.ranges))
        assert any(c.linear.x > 0.0 for c in probe.cmds)
        err = capfd.readouterr().err
        assert err.count("shorter than the 10 m LiDAR") == (1 if sim_range == 3.5 else 0), err
        for node in (sim, policy, probe.node):
            ros_graph.executor.remove_node(node)
            if node in ros_graph.nodes:
                ros_graph.nodes.remove(node)
            node.destroy_node()


def run_seeded(graph, checkpoint, steps: int, switch_at: int | None = None,
               name: str = "run") -> Probe:
    sim = graph.add(sim_node(graph.context, scenario="simple", seed=7, markers_every=0))
    policy = graph.add(policy_node(graph.context, checkpoint=checkpoint))
    probe = Probe(graph, name)
    probe.wait_connected()
    probe.pref_pub.publish(Preference(safety=0.25, efficiency=0.625, smoothness=0.125))
    assert graph.spin_until(lambda: policy.controller.preference[1] == 0.625)
    switched = False

    def switch() -> bool:
        nonlocal switched
        if switch_at is not None and not switched and len(probe.cmds) >= switch_at:
            switched = True
            probe.pref_pub.publish(Preference(safety=0.75, efficiency=0.125, smoothness=0.125))
        return sim.steps_total >= steps or bool(probe.episodes)

    probe.send_goal(20.0, 35.0)
    assert graph.spin_until(switch, timeout=40)
    for node in (sim, policy):
        graph.executor.remove_node(node)
        graph.nodes.remove(node)
        node.destroy_node()
    return probe


def test_two_seeded_runs_give_identical_odometry(ros_graph, checkpoint):
    a = odom_track(run_seeded(ros_graph, checkpoint, 120, name="run_a").odom)
    b = odom_track(run_seeded(ros_graph, checkpoint, 120, name="run_b").odom)
    n = min(len(a), len(b))
    assert n >= 100
    assert a[:n] == b[:n]
    assert len({(x, y) for _, x, y, _ in a}) > 50  # the robot moved


def test_new_preference_changes_commands_from_the_next_step(ros_graph, checkpoint):
    base = [(c.linear.x, c.angular.z) for c in run_seeded(ros_graph, checkpoint, 80,
                                                          name="base").cmds]
    changed = [(c.linear.x, c.angular.z) for c in run_seeded(ros_graph, checkpoint, 80,
                                                             switch_at=40, name="sw").cmds]
    n = min(len(base), len(changed))
    first_diff = next(i for i in range(n) if base[i] != changed[i])
    assert first_diff in (40, 41)  # the command after the one that triggered the switch
    assert all(base[i] != changed[i] for i in range(first_diff, min(first_diff + 10, n)))


# -- bad input ------------------------------------------------------------------------------------
def scan(ranges, stamp_sec: int = 1) -> LaserScan:
    msg = LaserScan()
    msg.header.stamp.sec = stamp_sec
    msg.ranges = [float(r) for r in ranges]
    return msg


def odom(x: float, y: float, stamp_sec: int = 1) -> Odometry:
    msg = Odometry()
    msg.header.stamp.sec = stamp_sec
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.w = 1.0
    return msg


def test_policy_rejects_bad_messages_and_keeps_its_state(ros_graph, checkpoint, capfd):
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint,
                                       scenario="empty", use_sim_time=False,
                                       stale_timeout=0.0))
    probe = Probe(ros_graph)
    scan_pub = probe.node.create_publisher(LaserScan, "/scan", 10)
    odom_pub = probe.node.create_publisher(Odometry, "/odom", 10)
    assert ros_graph.spin_until(lambda: scan_pub.get_subscription_count() == 1
                                and probe.pref_pub.get_subscription_count() == 1)
    probe.send_goal(5.0, 5.0)
    scan_pub.publish(scan(np.full(180, 2.0)))
    odom_pub.publish(odom(2.0, 2.0))
    assert ros_graph.spin_until(lambda: len(probe.cmds) == 1)
    ctrl = policy.controller
    before = (ctrl.preference.copy(), ctrl.goal, ctrl.prev_ranges.copy(), policy.steps)

    bad_scans = [np.r_[np.full(179, 2.0), np.nan], np.full(90, 2.0), np.r_[np.full(179, 2.0), -1]]
    for k, ranges in enumerate(bad_scans, start=2):
        scan_pub.publish(scan(ranges, k))
        odom_pub.publish(odom(2.0, 2.0, k))
    odom_pub.publish(odom(math.nan, 2.0, 9))
    scan_pub.publish(scan(np.full(180, 2.0), 9))
    for bad in ((-0.2, 1.0, 0.2), (0.5, 0.5, 0.5)):  # depth 1: one at a time
        probe.pref_pub.publish(Preference(safety=bad[0], efficiency=bad[1], smoothness=bad[2]))
        ros_graph.spin_until(lambda: False, timeout=0.3)
    probe.send_goal(50.0, 5.0)  # outside the 10 x 10 m room
    probe.send_goal(math.nan, 1.0)
    ros_graph.spin_until(lambda: False, timeout=1.0)

    after = (ctrl.preference, ctrl.goal, ctrl.prev_ranges, policy.steps)
    np.testing.assert_array_equal(after[0], before[0])
    assert after[1] == before[1] == (5.0, 5.0)
    np.testing.assert_array_equal(after[2], before[2])
    assert after[3] == before[3] and len(probe.cmds) == 1  # no command from bad input
    err = capfd.readouterr().err
    assert "scan has 90 beams, expected 180" in err
    assert "NaN" in err and "negative ranges" in err and "non-finite" in err
    assert "rejected /preference" in err and "safety is negative" in err
    assert "sum to 1" in err
    assert "outside the map" in err and "rejected /goal_pose" in err

    # the node still works: a good pair gives a command
    scan_pub.publish(scan(np.full(180, 2.0), 20))
    odom_pub.publish(odom(2.0, 2.0, 20))
    assert ros_graph.spin_until(lambda: len(probe.cmds) == 2)


def people(rows, stamp_sec: int = 1, frame: str = "odom") -> People:
    msg = People()
    msg.header.stamp.sec = stamp_sec
    msg.header.frame_id = frame
    for x, y, vx, vy, radius in rows:
        p = Person(radius=float(radius))
        p.position.x, p.position.y, p.velocity.x, p.velocity.y = x, y, vx, vy
        msg.people.append(p)
    return msg


def test_policy_drives_on_the_people_it_is_given_and_rejects_bad_ones(ros_graph, tmp_path,
                                                                      capfd):
    """A policy that reads PEOPLE gets /people of the scan's stamp; the same scan and pose
    without fresh people give another command; bad /people are logged and dropped."""
    ckpt = untrained_checkpoint(tmp_path / "people.pt", use_people=True)
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=ckpt, scenario="empty",
                                       use_sim_time=False, stale_timeout=0.0))
    probe = Probe(ros_graph)
    scan_pub = probe.node.create_publisher(LaserScan, "/scan", 10)
    odom_pub = probe.node.create_publisher(Odometry, "/odom", 10)
    people_pub = probe.node.create_publisher(People, "/people", 10)
    assert ros_graph.spin_until(lambda: people_pub.get_subscription_count() == 1
                                and scan_pub.get_subscription_count() == 1)
    probe.send_goal(5.0, 5.0)
    ctrl = policy.controller
    assert ctrl.uses_people
    ahead = [[3.0, 2.0, -0.5, 0.0, 0.3]]  # 1 m ahead of the robot at (2, 2), walking at it

    def step(stamp: int, rows=None) -> None:
        if rows is not None:
            people_pub.publish(people(rows, stamp))
            assert ros_graph.spin_until(lambda: policy.people_stamp == stamp * 10**9)
        n = len(probe.cmds)
        scan_pub.publish(scan(np.full(180, 4.0), stamp))
        odom_pub.publish(odom(2.0, 2.0, stamp))
        assert ros_graph.spin_until(lambda: len(probe.cmds) == n + 1)

    step(1, ahead)
    np.testing.assert_array_equal(ctrl.people, ahead)
    for bad in (people([[math.nan, 2.0, 0.0, 0.0, 0.3]], 2),
                people([[3.0, 2.0, 0.0, 0.0, -1.0]], 2), people(ahead, 2, frame="base_link")):
        people_pub.publish(bad)
        ros_graph.spin_until(lambda: False, timeout=0.3)
    np.testing.assert_array_equal(ctrl.people, ahead)  # kept
    step(5)  # the people of stamp 1 are 4 s older than this scan: nobody tracked
    assert ctrl.people is None
    step(6, ahead)
    first, stale, fresh = ((c.linear.x, c.angular.z) for c in probe.cmds)
    assert fresh == first and stale != first  # the command follows PEOPLE alone
    err = capfd.readouterr().err
    assert err.count("rejected /people") == 3
    assert "non-finite" in err and "negative radius" in err and "frame 'base_link'" in err
    assert "no /people within people_max_age" in err


def test_people_that_come_with_the_scan_are_used_for_it(ros_graph, tmp_path):
    """/people, /odom and /scan of one stamp waiting together: the command uses those people
    (it acted on the previous step's before: seeded demo runs then differed)."""
    ckpt = untrained_checkpoint(tmp_path / "people.pt", use_people=True)
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=ckpt, scenario="empty",
                                       use_sim_time=False, stale_timeout=0.0))
    probe = Probe(ros_graph)
    scan_pub = probe.node.create_publisher(LaserScan, "/scan", 10)
    odom_pub = probe.node.create_publisher(Odometry, "/odom", 10)
    people_pub = probe.node.create_publisher(People, "/people", 10)
    assert ros_graph.spin_until(lambda: people_pub.get_subscription_count() == 1
                                and scan_pub.get_subscription_count() == 1)
    probe.send_goal(5.0, 5.0)
    ahead = [[3.0, 2.0, -0.5, 0.0, 0.3]]
    for stamp in (1, 5):  # 4 s apart: people a step old would be too old to use
        people_pub.publish(people(ahead, stamp))
        if stamp == 1:  # the reference command: these people surely in before the pair
            assert ros_graph.spin_until(lambda: policy.people_stamp == 10**9)
        odom_pub.publish(odom(2.0, 2.0, stamp))
        scan_pub.publish(scan(np.full(180, 4.0), stamp))
        time.sleep(0.3)  # all three are in the node's queues before it spins
        n = len(probe.cmds)
        assert ros_graph.spin_until(lambda n=n: len(probe.cmds) == n + 1)
    first, second = ((c.linear.x, c.angular.z) for c in probe.cmds)
    assert second == first
    assert policy.people_stamp == 5 * 10**9


def test_a_new_goal_gives_the_sensors_stale_timeout_again(ros_graph, checkpoint):
    """A sim that waits for a goal sends no scans; the watchdog must not send a zero command
    (which a lockstep sim would take as the answer to its next scan) right as a new goal
    comes, and still stops the robot if no scan follows it."""
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint,
                                       use_sim_time=False, stale_timeout=0.5))
    probe = Probe(ros_graph)
    scan_pub = probe.node.create_publisher(LaserScan, "/scan", 10)
    odom_pub = probe.node.create_publisher(Odometry, "/odom", 10)
    assert ros_graph.spin_until(lambda: scan_pub.get_subscription_count() == 1
                                and probe.goal_pub.get_subscription_count() == 1)
    probe.send_goal(8.0, 2.0)
    ros_graph.spin_until(lambda: policy.controller.goal is not None)
    scan_pub.publish(scan(np.full(180, 3.0), 1))
    odom_pub.publish(odom(2.0, 2.0, 1))
    assert ros_graph.spin_until(lambda: len(probe.cmds) == 1)
    assert ros_graph.spin_until(lambda: policy.stale, timeout=3.0)  # the sim waits
    probe.send_goal(6.0, 4.0)
    assert ros_graph.spin_until(lambda: policy.controller.goal == (6.0, 4.0))
    ros_graph.spin_until(lambda: False, timeout=0.05)  # zeros sent before the goal came in
    zeros = len(probe.cmds)
    ros_graph.spin_until(lambda: False, timeout=0.3)
    assert len(probe.cmds) == zeros  # no zero command inside stale_timeout of the goal
    assert ros_graph.spin_until(lambda: len(probe.cmds) > zeros, timeout=3.0)
    assert all(c.linear.x == 0.0 and c.angular.z == 0.0 for c in probe.cmds[zeros:])


def test_policy_rejects_missing_or_corrupt_checkpoint_and_bad_parameters(
        ros_graph, checkpoint, tmp_path):
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint))
    actor = policy.controller.policy
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(b"not a checkpoint at all")
    for path in (tmp_path / "missing.pt", corrupt):
        result = policy.set_parameters([Parameter("checkpoint", value=str(path))])[0]
        assert not result.successful and str(path) in result.reason
        assert policy.controller.policy is actor
    assert policy.get_parameter("checkpoint").value == str(checkpoint)
    for name, value in (("preference", [0.9, 0.9, 0.9]), ("stale_timeout", -1.0),
                        ("torch_threads", 0), ("shield", "sometimes")):
        assert not policy.set_parameters([Parameter(name, value=value)])[0].successful
    assert policy.set_parameters([Parameter("preference", value=[0.5, 0.25, 0.25])])[0].successful
    np.testing.assert_allclose(policy.controller.preference, [0.5, 0.25, 0.25])


def test_the_shield_parameter_puts_the_safety_filter_in_and_takes_it_out(ros_graph, tmp_path):
    """The untrained checkpoint was trained without the filter: on (at start) puts it in, off
    and auto (as trained) take it out, on puts it back (the same actor weights, reloaded)."""
    checkpoint = untrained_checkpoint(tmp_path / "untrained.pt")
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint, shield="on"))
    assert policy.controller.policy.shield is not None
    for value, on in (("off", False), ("on", True), ("auto", False)):
        assert policy.set_parameters([Parameter("shield", value=value)])[0].successful
        assert (policy.controller.policy.shield is not None) == on, value


def full_ahead_checkpoint(path):
    """A policy file whose actor always commands full speed straight ahead."""
    import torch

    from sesn.agents.checkpoint import load_checkpoint, save_checkpoint

    data = load_checkpoint(untrained_checkpoint(path.with_name("untrained.pt")))
    actor = data["agent"]["actor"]
    actor["trunk.head.weight"] = torch.zeros_like(actor["trunk.head.weight"])
    actor["trunk.head.bias"] = torch.tensor([[[20.0, 0.0]]])  # tanh -> (1, 0): v max, no turn
    header = ("format", "format_version", "sesn_version")
    save_checkpoint(path, {k: v for k, v in data.items() if k not in header})
    return path


@pytest.mark.parametrize("shield", ["off", "on"])
def test_with_the_shield_on_a_robot_driven_at_a_wall_stops_short_of_it(ros_graph, tmp_path,
                                                                       shield):
    """A policy that always drives full ahead, from the empty room's start (2, 2) facing the
    east wall at x = 10, goal in the north-west corner: without the filter the episode ends
    in a collision; with it the robot stops 0.37 m (the clearance) from the wall and waits out
    the step limit, the filter having replaced the commands on /cmd_vel."""
    policy_file = full_ahead_checkpoint(tmp_path / "ahead.pt")
    ros_graph.add(sim_node(ros_graph.context, scenario="empty", seed=1, markers_every=0))
    ros_graph.add(policy_node(ros_graph.context, checkpoint=policy_file, shield=shield))
    probe = Probe(ros_graph, f"probe_{shield}")
    probe.wait_connected()
    probe.send_goal(2.0, 9.0)
    assert ros_graph.spin_until(lambda: len(probe.episodes) >= 1, timeout=60)
    outcome = probe.episodes[0]
    if shield == "off":
        assert outcome.status == EpisodeOutcome.COLLISION
        return
    assert outcome.status == EpisodeOutcome.TIMEOUT
    xs = [m.pose.pose.position.x for m in probe.odom]
    assert 10.0 - 0.37 - 0.12 <= max(xs) <= 10.0 - 0.37
    assert min(c.linear.x for c in probe.cmds) == 0.0  # the filter held it


def test_the_waypoints_parameter_aims_the_policy_round_a_wall_across_the_way(ros_graph, tmp_path):
    """The sim runs a room with a wall across the way from the start (2, 5) to the goal
    (12, 5), 2.5 m ahead (within the untrained policy's 3.5 m LiDAR). With ``waypoints`` on,
    the goal the actor reads is the planner's waypoint at most 3.3 m off, beside the wall (the
    planner's map is made of /scan and /odom); back on auto (the file records no planner),
    the actor reads the goal itself, about 10 m ahead."""
    checkpoint = untrained_checkpoint(tmp_path / "untrained.pt")
    import yaml

    from sesn.observation import GOAL_DIST_INDEX, GOAL_DIST_SCALE

    room = {"name": "wall-across", "description": "a wall between start and goal", "seed": 0,
            "bounds": [0.0, 0.0, 14.0, 10.0],
            "robot": {"start": [2.0, 5.0, 0.0], "goal": [12.0, 5.0], "step_limit": 2000},
            "walls": [{"start": [4.5, 2.5], "end": [4.5, 7.5], "thickness": 0.2}],
            "obstacles": [], "speed_zones": [], "people": []}
    path = tmp_path / "wall.yaml"
    path.write_text(yaml.safe_dump(room))
    ros_graph.add(sim_node(ros_graph.context, scenario=str(path), seed=1, markers_every=0))
    node = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint, waypoints="on"))
    seen: list[np.ndarray] = []

    def record_inputs() -> None:  # what the real actor is given, step by step
        policy = node.controller.policy
        act = policy.act
        policy.act = lambda obs: (seen.append(np.array(obs)), act(obs))[1]

    record_inputs()
    assert node.controller.policy.waypoints is not None
    probe = Probe(ros_graph, "probe_waypoints")
    probe.wait_connected()
    probe.send_goal(12.0, 5.0)
    assert ros_graph.spin_until(lambda: len(seen) >= 5, timeout=30)
    assert all(o[GOAL_DIST_INDEX] * GOAL_DIST_SCALE <= 3.3 for o in seen)
    waypoint = node.controller.planner.waypoint(0)
    assert waypoint is not None and abs(waypoint[1] - 5.0) > 1.0

    assert not node.set_parameters([Parameter("waypoints", value="sometimes")])[0].successful
    assert node.set_parameters([Parameter("waypoints", value="auto")])[0].successful
    assert node.controller.policy.waypoints is None
    record_inputs()
    count = len(seen)
    assert ros_graph.spin_until(lambda: len(seen) >= count + 3, timeout=30)
    assert all(o[GOAL_DIST_INDEX] * GOAL_DIST_SCALE > 6.0 for o in seen[count:])
    assert node.controller.planner is None


def test_policy_starts_without_a_readable_checkpoint_and_stands_still(ros_graph, tmp_path):
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=tmp_path / "none.pt"))
    assert policy.controller.policy is None
    policy.controller.set_goal((5.0, 5.0))
    assert policy.controller.command(np.full(180, 2.0), _pose()) == (0.0, 0.0)


def _pose():
    from sesn_policy.controller import Pose2D

    return Pose2D(2.0, 2.0, 0.0, 0.0, 0.0)


def test_sim_rejects_bad_commands_goals_and_resets(ros_graph, capfd):
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", wait_for_goal=False))
    probe = Probe(ros_graph)
    cmd_pub = probe.node.create_publisher(Twist, "/cmd_vel", 10)
    reset = probe.node.create_client(ResetEpisode, "/reset_episode")
    set_goal = probe.node.create_client(SetGoal, "/set_goal")
    assert ros_graph.spin_until(lambda: cmd_pub.get_subscription_count() == 2  # sim, probe
                                and reset.service_is_ready() and set_goal.service_is_ready())

    def command(v: float, phi: float) -> None:
        msg = Twist()
        msg.linear.x, msg.angular.z = v, phi
        cmd_pub.publish(msg)

    command(0.5, 0.0)
    assert ros_graph.spin_until(lambda: sim.steps_total == 1)
    pose, tick = sim.session.pose, sim.tick
    command(math.nan, 0.0)
    command(0.5, math.inf)
    ros_graph.spin_until(lambda: False, timeout=0.5)
    assert (sim.steps_total, sim.session.pose, sim.tick) == (1, pose, tick)

    command(5.0, -3.0)  # beyond the limits: clipped to (1, -1)
    assert ros_graph.spin_until(lambda: sim.steps_total == 2)
    assert sim.session.command == (1.0, -1.0)

    probe.send_goal(42.0, 3.0)
    goal_req = SetGoal.Request()
    goal_req.goal.x, goal_req.goal.y = -1.0, 5.0
    future = set_goal.call_async(goal_req)
    assert ros_graph.spin_until(future.done)
    assert not future.result().success and "outside the map" in future.result().message
    reset_req = ResetEpisode.Request(scenario="no_such_map", seed=-1)
    future = reset.call_async(reset_req)
    assert ros_graph.spin_until(future.done)
    assert not future.result().success
    assert sim.session.goal == (7.0, 6.0) and sim.session.scenario.name == "empty"
    assert sim.steps_total == 2 and sim.session.running

    err = capfd.readouterr().err
    assert "rejected /cmd_vel: not finite" in err
    assert "beyond the robot's limits: clipped" in err
    assert "rejected /goal_pose" in err and "outside the map" in err
    assert not sim.set_parameters([Parameter("real_time_factor", value=-2.0)])[0].successful
    assert not sim.set_parameters([Parameter("scenario", value="simple")])[0].successful

    # a valid reset aborts the running episode (reported) and starts a new one
    good = ResetEpisode.Request(seed=5, use_goal=True)
    good.goal.x, good.goal.y = 3.0, 3.0
    future = reset.call_async(good)
    assert ros_graph.spin_until(future.done) and future.result().success
    assert ros_graph.spin_until(lambda: len(probe.episodes) == 1)
    assert probe.episodes[0].status == EpisodeOutcome.ABORTED and probe.episodes[0].steps == 2
    assert sim.session.goal == (3.0, 3.0) and sim.session.seed == 5


def test_stale_inputs_make_the_policy_stop_the_robot(ros_graph, checkpoint):
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint,
                                       use_sim_time=False, stale_timeout=0.3))
    probe = Probe(ros_graph)
    scan_pub = probe.node.create_publisher(LaserScan, "/scan", 10)
    odom_pub = probe.node.create_publisher(Odometry, "/odom", 10)
    assert ros_graph.spin_until(lambda: scan_pub.get_subscription_count() == 1
                                and probe.goal_pub.get_subscription_count() == 1)
    probe.send_goal(8.0, 2.0)
    ros_graph.spin_until(lambda: policy.controller.goal is not None)
    for k in range(1, 4):
        scan_pub.publish(scan(np.full(180, 3.0), k))
        odom_pub.publish(odom(2.0, 2.0, k))
        ros_graph.spin_until(lambda k=k: len(probe.cmds) == k)
    assert probe.cmds[-1].linear.x > 0.0  # driving
    assert ros_graph.spin_until(lambda: len(probe.cmds) >= 6, timeout=3.0)
    assert policy.stale
    assert all(c.linear.x == 0.0 and c.angular.z == 0.0 for c in probe.cmds[3:])
    scan_pub.publish(scan(np.full(180, 3.0), 10))
    odom_pub.publish(odom(2.0, 2.0, 10))
    assert ros_graph.spin_until(lambda: not policy.stale)


def test_rate_mode_waits_for_its_subscribers_before_the_first_step(ros_graph):
    """``wait_for_subscribers`` 1: with nobody on /odom the world stands still; once a node
    subscribes, it steps, and that node hears the start. A bad value is one clear error."""
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", mode="rate",
                                 real_time_factor=10.0, wait_for_goal=False,
                                 wait_for_subscribers=1))
    ros_graph.spin_until(lambda: False, timeout=1.0)  # 10 steps' worth of the clock
    assert sim.steps_total == 0 and sim.tick == 0
    probe = Probe(ros_graph)  # subscribes /odom
    assert ros_graph.spin_until(lambda: sim.steps_total >= 3)
    assert ros_graph.spin_until(lambda: len(probe.odom) >= 3)
    with pytest.raises(ValueError, match="wait_for_subscribers must be an integer >= 0"):
        sim_node(ros_graph.context, scenario="empty", mode="rate", wait_for_subscribers=-1)


def test_rate_mode_steps_on_the_clock_and_stops_on_stale_commands(ros_graph):
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", mode="rate",
                                 real_time_factor=10.0, wait_for_goal=False, cmd_timeout=0.3))
    probe = Probe(ros_graph)
    cmd_pub = probe.node.create_publisher(Twist, "/cmd_vel", 10)
    assert ros_graph.spin_until(lambda: cmd_pub.get_subscription_count() == 2)
    assert ros_graph.spin_until(lambda: sim.steps_total >= 3)  # the clock steps, no command
    assert sim.session.position == (2.0, 2.0)
    msg = Twist()
    msg.linear.x = 0.8
    cmd_pub.publish(msg)
    assert ros_graph.spin_until(lambda: abs(sim.session.command[0] - 0.8) < 1e-6)
    assert ros_graph.spin_until(lambda: sim.session.command == (0.0, 0.0), timeout=5.0)
    x_stopped = sim.session.position[0]
    assert x_stopped > 2.0  # it drove while the command was fresh
    steps = sim.steps_total
    assert ros_graph.spin_until(lambda: sim.steps_total >= steps + 3)
    assert sim.session.position[0] == x_stopped  # and stands still on zero commands
