"""recorder_node: writes ROS topics to a rosbag2 bag (MCAP) with ``rosbags`` (no rosbag2 here).

Subscriptions are raw (``raw=True``): the CDR bytes are written as received, stamped with their
arrival time. Topics not in DEFAULT_TYPES get their type from the graph once they appear.
The bag is closed (metadata.yaml written) on Ctrl-C, SIGTERM or node shutdown. What was
recorded is flushed to the storage file every FLUSH_INTERVAL_S of the steady clock (whatever
``use_sim_time`` says, so idle periods and a stopped /clock are covered too): a recorder killed
with SIGKILL loses at most the last second, and ``sesn bag reindex OUT`` makes the bag whole.
Parameters: ``out`` (bag directory, must not exist), ``topics`` (list), ``storage`` (mcap|sqlite3).
"""

from __future__ import annotations

import importlib
import sys
import time

from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from sesn.ros_bag import FLUSH_INTERVAL_S, TRANSIENT_LOCAL_TOPICS, BagError, BagWriter
from sesn_bringup.node_main import run_node
from sesn_bringup.qos import LATCHED, RECORDING

DEFAULT_TYPES = {
    "/scan": "sensor_msgs/msg/LaserScan",
    "/odom": "nav_msgs/msg/Odometry",
    "/people": "sesn_msgs/msg/People",
    "/cmd_vel": "geometry_msgs/msg/Twist",
    "/goal_pose": "geometry_msgs/msg/PoseStamped",
    "/preference": "sesn_msgs/msg/Preference",
    "/episode": "sesn_msgs/msg/EpisodeOutcome",
    "/clock": "rosgraph_msgs/msg/Clock",
    "/world_markers": "visualization_msgs/msg/MarkerArray",
    "/world_markers/static": "visualization_msgs/msg/MarkerArray",
}
# an episode's outcome is what `sesn evaluate --bag` counts: on disk as soon as it is recorded
FLUSH_AFTER = ("/episode",)
DEFAULT_TOPICS = ["/scan", "/odom", "/people", "/cmd_vel", "/goal_pose", "/preference",
                  "/episode", "/clock", "/world_markers/static"]


def message_class(msgtype: str):
    """The Python class of 'pkg/msg/Name'."""
    pkg, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


class RecorderNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("recorder_node", **kwargs)
        self.declare_parameter("out", "")
        self.declare_parameter("topics", DEFAULT_TOPICS)
        self.declare_parameter("storage", "mcap")
        out = self.get_parameter("out").value
        if not out:
            raise ValueError("recorder_node: parameter 'out' (bag directory) is required")
        topics = [t if t.startswith("/") else f"/{t}" for t in self.get_parameter("topics").value]
        known = {t: DEFAULT_TYPES[t] for t in topics if t in DEFAULT_TYPES}
        self.pending = [t for t in topics if t not in known]
        try:
            self.writer = BagWriter(out, known, storage=self.get_parameter("storage").value)
        except BagError as exc:  # an existing directory, a bad storage name: one line, exit 2
            raise ValueError(f"recorder_node: {exc}") from exc
        # the writer also flushes from write() when busy; this covers the quiet periods
        self.flush_timer = self.create_timer(FLUSH_INTERVAL_S, self.writer.flush,
                                             clock=Clock(clock_type=ClockType.STEADY_TIME))
        for topic, msgtype in known.items():
            self._subscribe(topic, msgtype, add=False)
        if self.pending:
            self.discovery = self.create_timer(0.5, self._discover)
        self.get_logger().info(f"recording {topics} to {out}")

    def _subscribe(self, topic: str, msgtype: str, add: bool = True) -> None:
        qos = LATCHED if topic in TRANSIENT_LOCAL_TOPICS else RECORDING
        if add:
            self.writer.add_topic(topic, msgtype)
        self.create_subscription(message_class(msgtype), topic,
                                 lambda data, t=topic: self._write(t, data), qos, raw=True)

    def _discover(self) -> None:
        types = dict(self.get_topic_names_and_types())
        for topic in list(self.pending):
            if topic in types and types[topic]:
                self.pending.remove(topic)
                try:
                    self._subscribe(topic, types[topic][0])
                except Exception as exc:
                    self.get_logger().error(f"cannot record {topic}: {exc}")
        if not self.pending:
            self.discovery.cancel()

    def _write(self, topic: str, data: bytes) -> None:
        if not self.writer.closed:
            self.writer.write(topic, time.time_ns(), data)
            if topic in FLUSH_AFTER:
                # at most every 0.1 s: 1000 /episode in a burst would make 1000 chunks, each
                # with an index the writer keeps in memory until close
                self.writer.flush_if_older(0.1)

    def close(self) -> None:
        if not self.writer.closed:
            self.writer.close()
            counts = ", ".join(f"{t} {n}" for t, n in self.writer.counts.items())
            # the context may already be shut down (Ctrl-C): print, do not log to /rosout
            unseen = f"; never seen: {', '.join(self.pending)}" if self.pending else ""
            print(f"[recorder_node] bag {self.writer.path} closed: {counts}{unseen}",
                  file=sys.stderr, flush=True)


def main(args: list[str] | None = None) -> None:
    run_node("recorder_node", RecorderNode, args, on_exit=lambda node: node.close())


if __name__ == "__main__":
    main()
