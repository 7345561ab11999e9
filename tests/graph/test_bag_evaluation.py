"""Metrics from a bag of graph episodes agree with the in-process runs of the same episodes."""

from __future__ import annotations

import numpy as np
import pytest
from nodes_helpers import policy_checkpoint, policy_node, sim_node
from rclpy.parameter import Parameter
from sesn_bringup.recorder_node import RecorderNode

from sesn.agents import load_policy
from sesn.agents.waypoints import WaypointPlanner
from sesn.env import FactoryNavEnv
from sesn.metrics import aggregate
from sesn.ros_bag import BagError, metrics_from_bag, recorded_episodes
from sesn_msgs.msg import EpisodeOutcome, Preference
from sesn_msgs.srv import ResetEpisode

W = (0.5, 0.375, 0.125)  # exact in float32
TASKS = [(21, (6.0, 8.0)), (22, (12.0, 10.0))]  # (seed, goal) on "simple"


def in_process(checkpoint, seed: int, goal) -> object:
    """The episode driven in process as the policy node drives it: the policy's LiDAR, and
    its waypoint planner where the file carries one (fed the world's pose, as /odom)."""
    policy = load_policy(checkpoint)
    env = FactoryNavEnv("simple", preference=W, world_options=policy.world_options)
    planner = (WaypointPlanner(1, policy.waypoints, policy.lidar_range)
               if policy.waypoints is not None else None)
    obs, _ = env.reset(seed=seed, options={"goal": goal})
    policy.reset_rows()
    while True:
        if planner is not None:
            obs = planner.steer(obs[None], env.world.pose[:1], np.array([goal]))[0]
        obs, _, term, trunc, info = env.step(policy.act(obs))
        if term or trunc:
            return info["episode"]


def test_bag_metrics_agree_with_in_process_evaluation(ros_graph, tmp_path):
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    checkpoint = policy_checkpoint(tmp_path)
    bag = tmp_path / "bag"
    recorder = ros_graph.add(RecorderNode(context=ros_graph.context, parameter_overrides=[
        Parameter("out", value=str(bag))]))
    ros_graph.add(sim_node(ros_graph.context, scenario="simple", markers_every=0))
    ros_graph.add(policy_node(ros_graph.context, checkpoint=checkpoint))
    probe = ros_graph.node("probe")
    live: list[EpisodeOutcome] = []
    probe.create_subscription(EpisodeOutcome, "/episode", live.append, 100)
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         reliability=ReliabilityPolicy.RELIABLE)
    pref = probe.create_publisher(Preference, "/preference", latched)
    reset = probe.create_client(ResetEpisode, "/reset_episode")
    assert ros_graph.spin_until(lambda: reset.service_is_ready()
                                and pref.get_subscription_count() == 3)
    pref.publish(Preference(safety=W[0], efficiency=W[1], smoothness=W[2]))
    ros_graph.spin_until(lambda: False, timeout=0.3)
    for k, (seed, goal) in enumerate(TASKS):
        request = ResetEpisode.Request(seed=seed, use_goal=True)
        request.goal.x, request.goal.y = goal
        future = reset.call_async(request)
        assert ros_graph.spin_until(future.done) and future.result().success
        assert ros_graph.spin_until(lambda k=k: len(live) == k + 1, timeout=30)
    assert ros_graph.spin_until(lambda: recorder.writer.counts["/episode"] == len(TASKS))
    recorder.close()

    graph = recorded_episodes(bag)
    assert [e.metrics.seed for e in graph] == [s for s, _ in TASKS]
    ref = [in_process(checkpoint, seed, goal) for seed, goal in TASKS]
    for g, r in zip(graph, ref, strict=True):
        # the graph carries ranges as float32 (LaserScan): the rounding (1e-7) grows over a
        # long episode, so lengths agree to a few percent, not to the last digit
        assert g.metrics.outcome == r.outcome
        assert abs(g.metrics.steps - r.steps) <= max(1, 0.03 * r.steps)
        assert g.metrics.path_length == pytest.approx(r.path_length, rel=3e-2, abs=1e-3)
        np.testing.assert_allclose(g.metrics.preference, W, atol=1e-7)
    from_bag = metrics_from_bag(bag)
    expected = aggregate(ref)
    for key in ("sr", "cr", "tr"):
        assert from_bag[key] == expected[key]
    for key in ("at", "ap", "ac"):  # the table's means over successes
        assert from_bag[key] == pytest.approx(expected[key], rel=3e-2, nan_ok=True)
    assert from_bag["n"] == len(TASKS)


def test_unreadable_bags_raise_bag_error(tmp_path):
    with pytest.raises(BagError, match="no metadata.yaml"):
        metrics_from_bag(tmp_path)
    (tmp_path / "metadata.yaml").write_text("rosbag2_bagfile_information: {version: 9}\n")
    with pytest.raises(BagError, match="cannot read the bag"):
        metrics_from_bag(tmp_path)
