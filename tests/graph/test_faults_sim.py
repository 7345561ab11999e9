"""Issue 10's faults on the sim and curriculum side: goals re-latched for late subscribers,
bursts of bad input throttled, bad parameters as one line and exit 2, goal frames, and
curriculum reports validated."""

from __future__ import annotations

import math
import subprocess
import time

import numpy as np
import pytest
from geometry_msgs.msg import Point, PoseStamped
from nodes_helpers import sim_node
from rclpy.parameter import Parameter
from sesn_bringup.qos import LATCHED, STREAM
from sesn_curriculum.curriculum_node import CurriculumNode

from sesn_msgs.msg import EpisodeOutcome, Preference
from sesn_msgs.srv import NextGoal, ResetEpisode


def goal_pose(x: float, y: float, frame: str = "map") -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id = frame
    msg.pose.position.x, msg.pose.position.y = float(x), float(y)
    msg.pose.orientation.w = 1.0
    return msg


def xy(msg: PoseStamped) -> tuple[float, float]:
    return msg.pose.position.x, msg.pose.position.y


def latched_goals(graph, name: str) -> list[PoseStamped]:
    """A node that joins now and listens on /goal_pose as the policy does (transient-local)."""
    received: list[PoseStamped] = []
    graph.node(name).create_subscription(PoseStamped, "/goal_pose", received.append, LATCHED)
    return received


# -- case 2: every accepted goal is on the latched /goal_pose, in every mode ----------------------
@pytest.mark.parametrize("mode", ["rate", "lockstep"])
def test_a_late_subscriber_gets_a_goal_equal_to_the_maps_own(ros_graph, mode):
    # kick_period: the lockstep kick timer (which re-sent the goal) must not stand in for the latch
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", mode=mode,
                                 wait_for_goal=True, kick_period=600.0, markers_every=0))
    assert sim.holding and sim.session.goal == (7.0, 6.0)  # the empty room's own goal
    user = ros_graph.node("user")
    seen: list[PoseStamped] = []  # what a volatile listener sees, the user's goal included
    user.create_subscription(PoseStamped, "/goal_pose", seen.append, STREAM)
    pub = user.create_publisher(PoseStamped, "/goal_pose", STREAM)
    assert ros_graph.spin_until(lambda: pub.get_subscription_count() >= 2)
    pub.publish(goal_pose(7.0, 6.0))
    assert ros_graph.spin_until(lambda: not sim.holding)

    restarted = latched_goals(ros_graph, "restarted_policy")
    assert ros_graph.spin_until(lambda: bool(restarted), timeout=15.0), \
        "a subscriber that joins after the goal never learns it"
    assert xy(restarted[-1]) == (7.0, 6.0) and restarted[-1].header.frame_id == "map"
    # the sim hears its own latched goal come back and does not take it as a new one
    ros_graph.spin_until(lambda: False, timeout=1.0)
    assert len(seen) == 2 and sim.session.episode == 0 and not sim.holding


# -- case 4: bursts of bad messages are throttled, the state stays --------------------------------
def test_bursts_of_bad_preferences_and_goals_give_at_most_two_lines_each(ros_graph, capfd):
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", wait_for_goal=False,
                                 markers_every=0))
    user = ros_graph.node("user")
    pref_pub = user.create_publisher(Preference, "/preference", LATCHED)
    goal_pub = user.create_publisher(PoseStamped, "/goal_pose", STREAM)
    assert ros_graph.spin_until(lambda: pref_pub.get_subscription_count() == 1
                                and goal_pub.get_subscription_count() == 1)
    before = (sim.session.goal, sim.session.preference.copy())
    capfd.readouterr()

    def received(cause: str) -> int:
        return sim.rejections.total.get(cause, 0)

    bad_preferences = [Preference(safety=-0.2, efficiency=1.0, smoothness=0.2),
                       Preference(safety=0.5, efficiency=0.5, smoothness=0.5),
                       Preference(safety=math.nan, efficiency=0.5, smoothness=0.5)]
    bad_goals = [goal_pose(50.0, 5.0), goal_pose(math.nan, 1.0), goal_pose(5.0, -3.0)]
    start = time.monotonic()
    for k in range(100):
        # /preference keeps one message (transient-local, depth 1): wait for each to be taken
        pref_pub.publish(bad_preferences[k % 3])
        assert ros_graph.spin_until(lambda k=k: received("/preference") == k + 1)
        goal_pub.publish(bad_goals[k % 3])
        assert ros_graph.spin_until(lambda k=k: received("/goal_pose") == k + 1)
    elapsed = time.monotonic() - start
    err = capfd.readouterr().err
    allowed = 2 + int(elapsed)  # one line now, one per further second of burst (2 under 1 s)
    assert 1 <= err.count("rejected /preference") <= allowed, err
    assert 1 <= err.count("rejected /goal_pose") <= allowed, err
    assert sim.session.goal == before[0]
    np.testing.assert_array_equal(sim.session.preference, before[1])

    # a second later the next one is logged with the count of those held back
    ros_graph.spin_until(lambda: False, timeout=1.1)
    goal_pub.publish(goal_pose(50.0, 5.0))
    assert ros_graph.spin_until(lambda: received("/goal_pose") == 101)
    assert "more like it" in capfd.readouterr().err


# -- case 5: every bad parameter is one line and exit 2 -------------------------------------------
BAD_PARAMETERS = [
    ("sesn_sim", "sim_node", ["-p", "real_time_factor:=2"], "real_time_factor"),
    ("sesn_sim", "sim_node", ["-p", "seed:=abc"], "seed"),
    ("sesn_sim", "sim_node", ["-p", "mode:=bogus"], "mode"),
    ("sesn_sim", "sim_node", ["-p", "lidar_range:=-1.0"], "lidar_range"),
    ("sesn_sim", "sim_node", ["-p", "seed"], "seed"),  # an override rule rcl cannot parse
    ("sesn_sim", "sim_node", ["--params-file", "BAD_YAML"], "params-file"),
    ("sesn_policy", "policy_node", ["-p", "stale_timeout:=abc"], "stale_timeout"),
    ("sesn_curriculum", "curriculum_node", ["-p", "candidates:=1.5"], "candidates"),
    ("sesn_bringup", "recorder_node", [], "out"),
]


def test_bad_parameters_give_one_line_and_exit_2(tmp_path):
    from sesn_bringup.up import entry_script

    bad_yaml = tmp_path / "bad.yaml"
    bad_yaml.write_text("sim_node: {ros__parameters: {seed: [1, 2}}\n")
    procs = []
    for package, node, args, name in BAD_PARAMETERS:  # all at once: each start takes a while
        args = [str(bad_yaml) if a == "BAD_YAML" else a for a in args]
        command = [str(entry_script(package, node)), "--ros-args", *args]
        procs.append((command, name, subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)))
    for command, name, proc in procs:
        out, _ = proc.communicate(timeout=120)
        lines = [line for line in out.splitlines() if line.strip()]
        assert proc.returncode == 2, (command, out)
        assert len(lines) == 1 and name in lines[0], (command, out)
        assert "Traceback" not in out


# -- case 6: goal frames --------------------------------------------------------------------------
def test_goal_frames_base_link_is_turned_by_the_pose_others_named(ros_graph, capfd):
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", wait_for_goal=False,
                                 markers_every=0))
    user = ros_graph.node("user")
    pub = user.create_publisher(PoseStamped, "/goal_pose", STREAM)
    reset = user.create_client(ResetEpisode, "/reset_episode")
    assert ros_graph.spin_until(lambda: reset.service_is_ready()
                                and pub.get_subscription_count() >= 1)
    request = ResetEpisode.Request(seed=1, use_start=True)  # at (3, 4) facing +y
    request.start.position.x, request.start.position.y = 3.0, 4.0
    request.start.orientation.z = math.sin(math.pi / 4)
    request.start.orientation.w = math.cos(math.pi / 4)
    future = reset.call_async(request)
    assert ros_graph.spin_until(future.done) and future.result().success

    pub.publish(goal_pose(2.0, 1.0, "base_link"))  # 2 m ahead, 1 m to the left
    assert ros_graph.spin_until(lambda: sim.session.goal != (7.0, 6.0))
    assert sim.session.goal == pytest.approx((2.0, 6.0))
    latched = latched_goals(ros_graph, "late")
    assert ros_graph.spin_until(lambda: bool(latched), timeout=15.0)
    assert latched[-1].header.frame_id == "map" and xy(latched[-1]) == pytest.approx((2.0, 6.0))

    pub.publish(goal_pose(5.0, 5.0, "odom"))  # the odom frame is the map frame here
    assert ros_graph.spin_until(lambda: sim.session.goal == (5.0, 5.0))
    pub.publish(goal_pose(1.0, 1.0, "camera_link"))
    pub.publish(goal_pose(2.0, 0.0, "base_link"))  # 2 m along +y from (3, 4): (3, 6)
    assert ros_graph.spin_until(lambda: sim.session.goal != (5.0, 5.0))
    assert sim.session.goal == pytest.approx((3.0, 6.0))
    err = capfd.readouterr().err
    assert "rejected /goal_pose" in err and "'camera_link'" in err
    assert sim.rejections.total == {"/goal_pose frame": 1}


# -- case 8: the curriculum validates what it is told ---------------------------------------------
def curriculum_node(context, **params):
    return CurriculumNode(context=context, parameter_overrides=[
        Parameter(k, value=v) for k, v in params.items()])


def outcome(status: int, goal: tuple[float, float], episode: int) -> EpisodeOutcome:
    msg = EpisodeOutcome(status=status, episode=episode, scenario="simple")
    msg.header.stamp.sec = episode
    msg.goal = Point(x=goal[0], y=goal[1], z=0.0)
    return msg


def bad_outcomes(goal: tuple[float, float]) -> list[tuple[EpisodeOutcome, str]]:
    return [(outcome(99, goal, 1), "unknown EpisodeOutcome status 99"),
            (outcome(EpisodeOutcome.SUCCESS, (math.nan, math.nan), 2), "not finite"),
            (outcome(EpisodeOutcome.SUCCESS, (100.0, 5.0), 3), "outside the map")]


def test_next_goal_rejects_unknown_status_and_unusable_goals(ros_graph):
    node = ros_graph.add(curriculum_node(ros_graph.context, scenario="simple"))
    client = ros_graph.node("trainer").create_client(NextGoal, "/next_goal")
    assert ros_graph.spin_until(client.service_is_ready)
    goal = node.curriculum.goal

    def ask(msg: EpisodeOutcome) -> NextGoal.Response:
        future = client.call_async(NextGoal.Request(has_outcome=True, last_outcome=msg))
        assert ros_graph.spin_until(future.done, timeout=30)
        return future.result()

    for msg, reason in bad_outcomes(goal):
        response = ask(msg)
        assert not response.success and reason in response.message, response.message
        assert (response.goal.x, response.goal.y) == goal and response.stage == 0
        assert list(node.curriculum.history) == [] and len(node.seen) == 0
    assert node.rejections.total == {"/next_goal": 3}

    good = ask(outcome(EpisodeOutcome.SUCCESS, goal, 4))
    assert good.success and list(node.curriculum.history) == [True], good.message


def test_episode_topic_rejects_unknown_status_and_unusable_goals(ros_graph):
    node = ros_graph.add(curriculum_node(ros_graph.context, scenario="simple"))
    pub = ros_graph.node("sim").create_publisher(EpisodeOutcome, "/episode", 100)
    assert ros_graph.spin_until(lambda: pub.get_subscription_count() == 1)
    goal = node.curriculum.goal
    for msg, _ in bad_outcomes(goal):
        pub.publish(msg)
    pub.publish(outcome(EpisodeOutcome.COLLISION, goal, 4))  # in order, after the bad ones
    assert ros_graph.spin_until(lambda: len(node.curriculum.history) == 1)
    assert list(node.curriculum.history) == [False] and len(node.seen) == 1
    assert node.rejections.total == {"/episode": 3}
    assert node.curriculum.goal == goal and node.curriculum.stage == 0
