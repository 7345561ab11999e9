"""The /navigate_to_goal action (Nav2-style goal interface): the sim and the policy node in one
in-process executor, driven by the Navigator client of sesn_bringup.commander.

The sim runs in rate mode at 10x real time where a test needs a goal in progress (feedback,
cancel, pre-emption): the 5 Hz feedback then sees the drive whatever the machine's speed.
"""

from __future__ import annotations

import math
import time

import pytest
from action_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, Twist
from nodes_helpers import graph_lidar_range, policy_checkpoint, policy_node, sim_node
from sesn_bringup.commander import Navigator

from sesn_msgs.msg import EpisodeOutcome


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    return policy_checkpoint(tmp_path_factory.mktemp("ckpt"))


def start_stack(graph, checkpoint, scenario: str = "empty", **sim_params):
    """Sim (empty room, start (2, 2) heading +x) and policy (knowing the map) in ``graph``."""
    sim = graph.add(sim_node(graph.context, scenario=scenario, seed=1, markers_every=0,
                             **sim_params))
    policy = graph.add(policy_node(graph.context, checkpoint=checkpoint, scenario=scenario))
    return sim, policy


def navigator(graph, name: str = "navigator") -> Navigator:
    nav = Navigator(executor=graph.executor, node_name=name)
    assert nav.wait_for_server(10.0)
    return nav


def test_goal_is_driven_to_success_with_feedback_and_preference(ros_graph, checkpoint):
    sim, policy = start_stack(ros_graph, checkpoint, mode="rate", real_time_factor=10.0)
    nav = navigator(ros_graph)
    try:
        assert nav.go_to(8.0, 2.0, preference=(0.25, 0.625, 0.125))  # 6 m straight ahead
        assert policy.controller.goal == (8.0, 2.0)
        assert policy.controller.preference.tolist() == [0.25, 0.625, 0.125]
        assert nav.wait(timeout=60.0)

        assert nav.status() == GoalStatus.STATUS_SUCCEEDED
        result = nav.result()
        assert result.outcome.status == EpisodeOutcome.SUCCESS
        assert (result.outcome.goal.x, result.outcome.goal.y) == (8.0, 2.0)
        assert result.outcome.time > 0.0 and result.outcome.path_length > 0.0
        assert result.outcome.preference.efficiency == 0.625  # the goal's, in the sim too
        assert result.message.startswith("success")

        distances = [f.distance_remaining for f in nav.feedbacks]
        assert len(distances) >= 2
        assert distances[-1] < distances[0] <= 6.0 + 1e-6  # it got closer
        assert any(f.speed > 0.0 for f in nav.feedbacks)
        assert all(f.preference.efficiency == 0.625 for f in nav.feedbacks)
    finally:
        nav.close()


def test_goal_in_base_link_is_placed_by_the_robot_pose(ros_graph, checkpoint):
    start_stack(ros_graph, checkpoint)  # lockstep
    nav = navigator(ros_graph)
    try:
        ros_graph.spin_until(lambda: nav_pose_known(ros_graph), timeout=10.0)
        assert nav.go_to(2.0, 0.0, frame="base_link")  # 2 m ahead of (2, 2) heading +x
        assert nav.wait(timeout=60.0)
        outcome = nav.result().outcome
        assert nav.status() == GoalStatus.STATUS_SUCCEEDED
        assert (outcome.goal.x, outcome.goal.y) == pytest.approx((4.0, 2.0), abs=1e-9)
    finally:
        nav.close()


def nav_pose_known(graph) -> bool:
    policy = next(n for n in graph.nodes if n.get_name() == "policy_node")
    return policy.navigate_server.pose is not None


def test_cancel_stops_the_robot_and_gives_a_canceled_result(ros_graph, checkpoint):
    sim, policy = start_stack(ros_graph, checkpoint, mode="rate", real_time_factor=10.0)
    cmds: list[Twist] = []
    probe = ros_graph.node("cmd_probe")
    probe.create_subscription(Twist, "/cmd_vel", cmds.append, 100)
    nav = navigator(ros_graph)
    try:
        assert nav.go_to(8.0, 8.0)
        assert ros_graph.spin_until(lambda: any(f.speed > 0.05 for f in nav.feedbacks),
                                    timeout=30.0)  # driving
        before = len(cmds)
        assert nav.cancel()

        assert nav.status() == GoalStatus.STATUS_CANCELED
        result = nav.result()
        assert result.outcome.status == EpisodeOutcome.ABORTED
        assert result.outcome.time > 0.0 and result.outcome.path_length > 0.0
        assert "canceled" in result.message
        assert policy.controller.goal is None
        ros_graph.spin_until(lambda: False, timeout=1.0)
        # from the zero Twist sent at the cancel on (same publisher, so in order): only zeros
        after = cmds[before:]
        first_zero = next(i for i, c in enumerate(after) if c.linear.x == c.angular.z == 0.0)
        stopped = after[first_zero:]
        assert len(stopped) >= 5
        assert all(c.linear.x == 0.0 and c.angular.z == 0.0 for c in stopped)
        assert ros_graph.spin_until(lambda: sim.session.command == (0.0, 0.0))
        assert sim.session.running  # the robot stands in the episode; nothing else ended it
    finally:
        nav.close()


def test_a_new_goal_pre_empts_the_running_one(ros_graph, checkpoint):
    start_stack(ros_graph, checkpoint, mode="rate", real_time_factor=10.0)
    first, second = navigator(ros_graph, "first"), navigator(ros_graph, "second")
    try:
        assert first.go_to(8.0, 8.0)
        assert ros_graph.spin_until(lambda: len(first.feedbacks) >= 1, timeout=30.0)
        assert second.go_to(4.0, 2.0)

        assert first.wait(timeout=10.0)
        assert first.status() == GoalStatus.STATUS_ABORTED
        assert first.result().outcome.status == EpisodeOutcome.ABORTED
        assert "pre-empted" in first.result().message
        assert second.wait(timeout=60.0)
        assert second.status() == GoalStatus.STATUS_SUCCEEDED
        outcome = second.result().outcome
        assert (outcome.goal.x, outcome.goal.y) == (4.0, 2.0)
        assert outcome.status == EpisodeOutcome.SUCCESS
    finally:
        first.close()
        second.close()


def test_invalid_goals_are_rejected_with_a_logged_reason(ros_graph, checkpoint, capfd):
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint,
                                       scenario="difficult"))
    nav = navigator(ros_graph)
    pillar = policy.controller.scenario.obstacles[0]
    try:
        assert not nav.go_to(50.0, 5.0)  # off the 25 x 40 m map
        assert "rejected" in nav.rejection
        assert not nav.go_to(math.nan, 5.0)
        assert not nav.go_to(pillar.x, pillar.y)
        assert not nav.go_to(5.0, 5.0, frame="camera_link")
        assert not nav.go_to(5.0, 5.0, frame="base_link")  # no odometry to place it by
        assert not nav.go_to(5.0, 5.0, preference=(0.5, 0.5, 0.5))
        with pytest.raises(ValueError, match="3 components"):
            nav.go_to(5.0, 5.0, preference=(0.5, 0.5))
        assert policy.controller.goal is None  # nothing reached the policy
        assert policy.controller.preference.tolist() == pytest.approx([0.55, 0.35, 0.1])

        assert nav.go_to(5.0, 5.0)  # a good goal is still taken
        assert policy.controller.goal == (5.0, 5.0)
        err = capfd.readouterr().err
        assert "rejected /navigate_to_goal goal" in err
        assert "outside the map" in err and "not finite" in err
        assert "inside an obstacle" in err and "'camera_link' is not supported" in err
        assert "no odometry yet" in err and "sum to 1" in err

        for _ in range(20):  # a burst of one kind: one line now, the rest throttled
            nav.go_to(60.0, 5.0)
        err = capfd.readouterr().err
        assert err.count("outside the map") <= 2
    finally:
        nav.cancel()
        nav.close()


@pytest.mark.slow
def test_navigator_in_a_plain_script_spins_itself(tmp_path, checkpoint):
    """The nodes as processes (as `sesn up` runs them), the Navigator with its own context and
    executor, as in the script example of sesn_bringup.commander."""
    from sesn_bringup.up import Stack

    stack = Stack(log_dir=tmp_path / "logs", echo=False)
    stack.start("sim", {"scenario": "empty", "seed": 1, "lidar_range": graph_lidar_range()})
    stack.start("policy", {"checkpoint": str(checkpoint), "scenario": "empty",
                           "use_sim_time": True})
    try:
        with Navigator(server_timeout=60.0) as nav:
            assert nav.go_to(4.0, 2.0)
            # a deadline in wall time: is_done() spins up to 0.1 s a call, less when the
            # machine is loaded, so a count of calls was a shorter wait exactly then
            deadline = time.monotonic() + 120.0
            done = nav.is_done()
            while not done and time.monotonic() < deadline:
                done = nav.is_done()
            assert done and nav.status() == GoalStatus.STATUS_SUCCEEDED
            assert nav.result().outcome.path_length > 0.0
        assert not stack.died()
    finally:
        stack.stop()


def test_a_goal_on_goal_pose_pre_empts_the_action_goal(ros_graph, checkpoint):
    start_stack(ros_graph, checkpoint, mode="rate", real_time_factor=10.0)
    operator = ros_graph.node("operator")
    goal_pub = operator.create_publisher(PoseStamped, "/goal_pose", 10)
    nav = navigator(ros_graph)
    try:
        assert nav.go_to(8.0, 8.0)
        assert ros_graph.spin_until(lambda: len(nav.feedbacks) >= 1, timeout=30.0)
        msg = PoseStamped()
        msg.header.frame_id = "map"
        msg.pose.position.x, msg.pose.position.y = 4.0, 2.0
        goal_pub.publish(msg)  # as RViz's "2D Goal Pose" or `sesn up`'s console would

        assert nav.wait(timeout=10.0)
        assert nav.status() == GoalStatus.STATUS_ABORTED
        assert nav.result().outcome.status == EpisodeOutcome.ABORTED
        assert "pre-empted" in nav.result().message and "(4.00, 2.00)" in nav.result().message
    finally:
        nav.close()


def test_a_goal_accepted_before_the_sim_is_up_still_reaches_it(ros_graph, checkpoint):
    """The policy node alone accepts a goal (its /goal_pose message has no sim to reach); a
    lockstep sim that waits for a goal starts 1.5 s later. The goal goes out again until
    /odom answers, so the sim starts the episode and the robot arrives."""
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint,
                                       scenario="empty"))
    nav = navigator(ros_graph)
    try:
        assert nav.go_to(4.0, 2.0)
        assert policy.controller.goal == (4.0, 2.0)
        ros_graph.spin_until(lambda: False, timeout=1.5)
        sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", seed=1,
                                     markers_every=0))
        assert nav.wait(timeout=60.0)
        assert nav.status() == GoalStatus.STATUS_SUCCEEDED
        assert tuple(sim.session.goal) == pytest.approx((4.0, 2.0))
    finally:
        nav.close()
