"""Bag metrics carry the driving-style figures, and bags from before they existed still read."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from rclpy.serialization import serialize_message
from sesn_sim.conversions import outcome_msg

from sesn.metrics import STYLE_KEYS, EpisodeMetrics
from sesn.ros_bag import BagWriter, bag_result, episodes_from_bag, msg_definition_dirs
from sesn_msgs.msg import EpisodeOutcome

STYLE = {"clearance_people": 1.25, "clearance_obstacles": 0.5, "comfort_time": 0.125,
         "speed": 0.75, "zone_violations": 0.0, "jerk": 0.0625}


def _metrics(k: int) -> EpisodeMetrics:
    return EpisodeMetrics(outcome="success", steps=40, time=4.0, path_length=3.0,
                          avg_curvature=0.1, vector_return=np.array([1.0, 2.0, 3.0]),
                          goal=(3.0, 0.0), preference=np.array([0.5, 0.4, 0.1]),
                          scenario="empty", seed=k, **STYLE)


def test_style_figures_go_through_episode_and_the_bag(tmp_path: Path) -> None:
    bag = tmp_path / "bag"
    with BagWriter(bag, {"/episode": "sesn_msgs/msg/EpisodeOutcome"}) as writer:
        for k in range(2):
            msg = outcome_msg(_metrics(k), k, EpisodeOutcome().header.stamp)
            msg.header.stamp.sec = k + 1
            writer.write("/episode", (k + 1) * 1_000_000_000, serialize_message(msg))
    eps = episodes_from_bag(bag)
    assert len(eps) == 2
    for key, value in STYLE.items():
        assert getattr(eps[0], key) == value
    result = bag_result(bag)
    assert result["clearance_people"] == 1.25 and result["jerk_std"] == 0.0


def _old_definition() -> str:
    """EpisodeOutcome.msg as it was before the style fields (everything above them)."""
    text = (msg_definition_dirs()[0] / "EpisodeOutcome.msg").read_text()
    return text.split("# Driving style over the episode")[0]


def test_bag_recorded_with_the_old_message_reads_with_nan_style(tmp_path: Path) -> None:
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    pref_text = (msg_definition_dirs()[0] / "Preference.msg").read_text()
    store.register(get_types_from_msg(pref_text, "sesn_msgs/msg/Preference"))
    store.register(get_types_from_msg(_old_definition(), "sesn_msgs/msg/EpisodeOutcome"))
    T = store.types
    msgtype = "sesn_msgs/msg/EpisodeOutcome"
    old = T[msgtype](
        header=T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=0),
                                        frame_id="map"),
        status=0, episode=0, steps=40, time=4.0, path_length=3.0, average_curvature=0.1,
        goal=T["geometry_msgs/msg/Point"](x=3.0, y=0.0, z=0.0),
        preference=T["sesn_msgs/msg/Preference"](safety=0.5, efficiency=0.4, smoothness=0.1),
        vector_return=np.array([1.0, 2.0, 3.0]), scenario="empty", seed=3)
    bag = tmp_path / "old"
    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection("/episode", msgtype, typestore=store)
        writer.write(conn, 1_000_000_000, store.serialize_cdr(old, msgtype))
    (ep,) = episodes_from_bag(bag)
    assert (ep.outcome, ep.steps, ep.path_length, ep.seed) == ("success", 40, 3.0, 3)
    assert all(math.isnan(getattr(ep, key)) for key in STYLE_KEYS)
    assert math.isnan(bag_result(bag)["clearance_people"])  # not measured, not a made-up 0
