"""``sesn view``: the graph served over the Foxglove WebSocket protocol, read by a real client.

The view node runs in-process next to the real sim node (lockstep, driven by a test node), and
a WebSocket client speaking the protocol (websockets' sync API, in a thread) reads the
advertised channels, subscribes to each and decodes the payloads with the advertised schemas:
protobuf from the FileDescriptorSet the server sends, JSON as text.
"""

from __future__ import annotations

import base64
import json
import math
import os
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import foxglove
import pytest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from nodes_helpers import sim_node
from sensor_msgs.msg import LaserScan
from sesn_bringup.qos import EPISODES, LATCHED, STREAM
from sesn_bringup.view import CHANNELS, Resender, ViewNode, serve
from visualization_msgs.msg import Marker, MarkerArray
from websockets.sync.client import ClientConnection, connect
from websockets.typing import Subprotocol

from sesn.world.lidar import N_BEAMS
from sesn_msgs.msg import EpisodeOutcome, Preference
from sesn_msgs.srv import ResetEpisode

SUBPROTOCOLS = [Subprotocol("foxglove.sdk.v1"), Subprotocol("foxglove.websocket.v1")]
MESSAGE_DATA = 0x01  # binary opcode of the protocol's Message Data
SESN = [str(Path(sys.executable).parent / "sesn")]


class FoxgloveClient:
    """Subscribes to every channel the server advertises and keeps each message by topic."""

    def __init__(self, port: int) -> None:
        self.ws: ClientConnection = connect(f"ws://127.0.0.1:{port}", subprotocols=SUBPROTOCOLS,
                                            open_timeout=10, legacy=True)
        self.server_info: dict[str, Any] | None = None
        self.channels: dict[int, dict[str, Any]] = {}
        self.messages: dict[str, list[bytes]] = defaultdict(list)
        self._decoders: dict[str, Any] = {}
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        try:
            for frame in self.ws:
                if isinstance(frame, str):
                    self._on_text(json.loads(frame))
                elif frame[0] == MESSAGE_DATA:
                    subscription, _log_time = struct.unpack_from("<IQ", frame, 1)
                    with self._lock:
                        topic = self.channels[subscription]["topic"]
                        self.messages[topic].append(bytes(frame[13:]))
        except Exception:  # closed by the test or the server: the test asserts on what came
            pass

    def _on_text(self, msg: dict[str, Any]) -> None:
        if msg["op"] == "serverInfo":
            self.server_info = msg
        elif msg["op"] == "advertise":
            new = [c for c in msg["channels"] if c["id"] not in self.channels]
            with self._lock:
                for c in new:
                    self.channels[c["id"]] = c
            # subscription id = channel id, so a message names its channel
            self.ws.send(json.dumps({"op": "subscribe", "subscriptions": [
                {"id": c["id"], "channelId": c["id"]} for c in new]}))

    def topics(self) -> dict[str, dict[str, Any]]:
        with self._lock:
            return {c["topic"]: c for c in self.channels.values()}

    def count(self, topic: str) -> int:
        with self._lock:
            return len(self.messages[topic])

    def decoded(self, topic: str) -> list[Any]:
        """Every message of ``topic``, decoded with the schema its channel advertised."""
        channel = self.topics()[topic]
        with self._lock:
            payloads = list(self.messages[topic])
        if channel["encoding"] == "json":
            return [json.loads(p) for p in payloads]
        assert channel["encoding"] == "protobuf" and channel["schemaEncoding"] == "protobuf"
        decoder = self._decoders.get(topic) or protobuf_class(channel["schemaName"],
                                                             channel["schema"])
        self._decoders[topic] = decoder
        return [decoder.FromString(p) for p in payloads]

    def last(self, topic: str) -> Any:
        return self.decoded(topic)[-1]

    def close(self) -> None:
        self.ws.close()
        self._thread.join(5)


def protobuf_class(name: str, schema_b64: str) -> Any:
    """The message class of ``name`` from a base64 FileDescriptorSet (what Foxglove decodes)."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    files = list(descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(schema_b64)).file)
    pool = descriptor_pool.DescriptorPool()
    while files:  # dependencies first, whatever order the set lists them in
        for f in list(files):
            if all(dep not in {g.name for g in files} for dep in f.dependency):
                pool.Add(f)
                files.remove(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(name))


class View:
    """A ViewNode in the test's graph with a Foxglove server on a free port."""

    def __init__(self, graph: Any) -> None:
        self.context = foxglove.Context()
        listener = Resender()
        self.server = serve("127.0.0.1", 0, self.context, listener)
        self.node = ViewNode(self.context, ros_context=graph.context, rate_hz=50.0)
        listener.view = self.node
        graph.add(self.node.node)
        self.port = self.server.port
        self.clients: list[FoxgloveClient] = []

    def client(self) -> FoxgloveClient:
        client = FoxgloveClient(self.port)
        self.clients.append(client)
        return client

    def close(self) -> None:
        for client in self.clients:
            client.close()
        self.server.stop()


@pytest.fixture
def view(ros_graph):
    served = View(ros_graph)
    try:
        yield served
    finally:
        served.close()


class Driver:
    """The test's node: drives the lockstep sim (a /cmd_vel per /scan while ``steps_left``),
    publishes /preference (latched) and calls /reset_episode."""

    def __init__(self, graph: Any) -> None:
        self.graph = graph
        self.node = graph.node("driver")
        self.steps_left = 0
        self.scans = 0
        self.episodes: list[EpisodeOutcome] = []
        self.cmd_pub = self.node.create_publisher(Twist, "/cmd_vel", STREAM)
        self.pref_pub = self.node.create_publisher(Preference, "/preference", LATCHED)
        self.reset = self.node.create_client(ResetEpisode, "/reset_episode")
        self.node.create_subscription(LaserScan, "/scan", self._on_scan, STREAM)
        self.node.create_subscription(EpisodeOutcome, "/episode", self.episodes.append,
                                      EPISODES)

    def _on_scan(self, msg: LaserScan) -> None:
        self.scans += 1
        if self.steps_left > 0:
            self.steps_left -= 1
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = 0.8, 0.1
            self.cmd_pub.publish(cmd)

    def drive(self, steps: int) -> None:
        self.steps_left = steps
        assert self.graph.spin_until(lambda: self.steps_left == 0, timeout=20)

    def abort_episode(self) -> None:
        assert self.graph.spin_until(self.reset.service_is_ready)
        future = self.reset.call_async(ResetEpisode.Request(seed=5))
        assert self.graph.spin_until(future.done) and future.result().success


def run_graph(ros_graph: Any, view: View) -> tuple[Any, Driver, FoxgloveClient]:
    """The sim in lockstep on the difficult map, driven 12 steps, a preference, an aborted
    episode; a client connected from the start."""
    client = view.client()
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="difficult", seed=2,
                                 wait_for_goal=False, markers_every=1))
    driver = Driver(ros_graph)
    assert ros_graph.spin_until(lambda: driver.cmd_pub.get_subscription_count() == 1
                                and view.node.node.count_publishers("/odom") == 1)
    driver.pref_pub.publish(Preference(safety=0.2, efficiency=0.7, smoothness=0.1))
    driver.drive(12)
    assert ros_graph.spin_until(lambda: client.count("/path") > 0 and client.count("/people") > 0)
    driver.abort_episode()
    assert ros_graph.spin_until(lambda: len(driver.episodes) == 1)
    return sim, driver, client


def test_every_channel_reaches_a_websocket_client_and_decodes(ros_graph, view):
    sim, driver, client = run_graph(ros_graph, view)
    assert ros_graph.spin_until(lambda: all(client.count(t) > 0 for t in CHANNELS), timeout=10), \
        {t: client.count(t) for t in CHANNELS}
    assert client.server_info is not None
    advertised = client.topics()
    assert {t: c["schemaName"] for t, c in advertised.items()} == CHANNELS

    scan = client.last("/scan")
    assert len(scan.ranges) == N_BEAMS and scan.frame_id == "map"
    assert all(0.0 < r <= sim.session.lidar_range for r in scan.ranges)
    assert scan.start_angle == pytest.approx(-math.pi)
    assert scan.end_angle == pytest.approx(-math.pi + (N_BEAMS - 1) * 2 * math.pi / N_BEAMS)

    scenario = sim.session.scenario
    scene = client.last("/map")
    assert len(scene.entities) == len(scenario.obstacles) + 1  # the obstacles and the room
    assert {e.frame_id for e in scene.entities} == {"map"}
    assert sum(len(e.cubes) + len(e.cylinders) for e in scene.entities) == \
        len(scenario.obstacles)
    room = [e for e in scene.entities if e.lines]
    assert len(room) == 1 and len(room[0].lines[0].points) == 5

    people = [u for u in client.decoded("/people") if u.entities]
    assert len(people[-1].entities) == len(scenario.people) > 0

    # the robot stands where the sim says: the start pose of the new episode after the reset
    x, y, yaw = sim.session.pose

    def robot_at_sim_pose() -> bool:
        position = client.last("/robot").entities[0].cubes[0].pose.position
        return math.dist((position.x, position.y), (x, y)) < 1e-6

    assert ros_graph.spin_until(robot_at_sim_pose)
    robot = client.last("/robot").entities[0]
    assert robot.id == "robot" and robot.frame_id == "map"
    assert (robot.cubes[0].size.x, robot.cubes[0].size.y) == pytest.approx((0.5, 0.4))
    transforms = client.last("/tf").transforms
    assert [(t.parent_frame_id, t.child_frame_id) for t in transforms] == [
        ("map", "odom"), ("odom", "base_link"), ("base_link", "base_scan")]
    assert (transforms[1].translation.x, transforms[1].translation.y) == pytest.approx((x, y))

    driven = [u for u in client.decoded("/path") if u.entities]
    assert driven and len(driven[-1].entities[0].lines[0].points) >= 2
    assert client.decoded("/path")[-1].deletions  # the reset started a new, empty path
    assert any(s["linear"] == pytest.approx(0.8) for s in client.decoded("/robot/state"))

    goal = client.last("/goal").entities[0].spheres[0].pose.position
    assert (goal.x, goal.y) == pytest.approx(tuple(sim.session.goal))
    assert client.last("/preference") == pytest.approx(
        {"safety": 0.2, "efficiency": 0.7, "smoothness": 0.1})
    episode = client.last("/episode")
    assert episode["outcome"] == "aborted" and episode["episode"] == driver.episodes[0].episode
    assert episode["steps"] == 12 and episode["scenario"] == "difficult"


def test_a_late_client_gets_the_map_preference_and_last_episode(ros_graph, view):
    run_graph(ros_graph, view)
    # published once each, long before this client came: the view re-sends them on subscribe
    late = view.client()
    assert ros_graph.spin_until(lambda: all(late.count(t) > 0 for t in
                                            ("/map", "/preference", "/episode", "/goal")),
                                timeout=10), {t: late.count(t) for t in CHANNELS}
    assert len(late.last("/map").entities) > 10
    assert late.last("/preference")["efficiency"] == pytest.approx(0.7)
    assert late.last("/episode")["outcome"] == "aborted"


def odom(x: float, y: float, yaw: float = 0.0) -> Odometry:
    msg = Odometry()
    msg.header.frame_id, msg.child_frame_id = "odom", "base_link"
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return msg


def test_bad_messages_are_skipped_with_few_lines_and_the_view_goes_on(ros_graph, view):
    client = view.client()
    lines: list[str] = []
    view.node.skipped.emit = lines.append
    pub = ros_graph.node("bad_publisher")
    odom_pub = pub.create_publisher(Odometry, "/odom", STREAM)
    scan_pub = pub.create_publisher(LaserScan, "/scan", STREAM)
    pref_pub = pub.create_publisher(Preference, "/preference", LATCHED)
    goal_pub = pub.create_publisher(PoseStamped, "/goal_pose", STREAM)
    markers_pub = pub.create_publisher(MarkerArray, "/world_markers", STREAM)
    assert ros_graph.spin_until(lambda: all(
        p.get_subscription_count() >= 1 for p in (odom_pub, scan_pub, pref_pub, goal_pub,
                                                   markers_pub)))
    pref_pub.publish(Preference(safety=0.5, efficiency=0.4, smoothness=0.1))
    odom_pub.publish(odom(3.0, 2.0))
    assert ros_graph.spin_until(lambda: client.count("/robot") > 0
                                and client.count("/preference") > 0)

    nan = float("nan")
    person = Marker(ns="people", id=0, type=Marker.CYLINDER, action=Marker.ADD)
    person.pose.orientation.w = 1.0
    person.scale.x = person.scale.y = 0.5
    person.scale.z = 1.7
    broken = Marker(ns="people", id=1, type=Marker.CYLINDER, action=Marker.ADD)
    broken.pose.position.x = nan
    bad_goal = PoseStamped()
    bad_goal.pose.position.x = nan
    counted = view.node.skipped.total
    for k in range(1, 41):  # one of each, then wait for the view to take them (queues are short)
        odom_pub.publish(odom(nan, 2.0))
        scan_pub.publish(LaserScan(angle_min=-math.pi, angle_increment=0.1))  # no ranges
        pref_pub.publish(Preference(safety=0.9, efficiency=0.9, smoothness=0.9))
        goal_pub.publish(bad_goal)
        assert ros_graph.spin_until(lambda k=k: all(
            counted.get(cause, 0) == k for cause in ("/odom", "/scan", "/preference",
                                                     "/goal_pose"))), counted
    markers_pub.publish(MarkerArray(markers=[person, broken]))
    assert ros_graph.spin_until(lambda: counted.get("/world_markers", 0) == 1), counted
    assert len(lines) <= 20, lines  # 161 bad messages: a line per cause, a summary a second
    assert any("/odom" in line and "not finite" in line for line in lines)

    odom_pub.publish(odom(4.0, 2.5, 0.3))
    assert ros_graph.spin_until(lambda: client.count("/people") > 0 and math.isclose(
        client.last("/robot").entities[0].cubes[0].pose.position.x, 4.0))
    for update in client.decoded("/robot"):
        p = update.entities[0].cubes[0].pose.position
        assert math.isfinite(p.x) and math.isfinite(p.y)
    assert [e.id for e in client.last("/people").entities] == ["people/0"]
    assert client.count("/scan") == 0 and client.count("/goal") == 0
    # still in force: none of the bad ones went out. The first may arrive twice (the view's
    # resend to a new subscriber can race the live message; a state is idempotent)
    assert {p["safety"] for p in client.decoded("/preference")} == {0.5}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_sesn_view_serves_until_ctrl_c():
    port = free_port()
    proc = subprocess.Popen([*SESN, "view", "--port", str(port)], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=dict(os.environ))
    try:
        assert proc.stdout is not None
        first = proc.stdout.readline()
        assert f"ws://localhost:{port}" in first, first
        client = FoxgloveClient(port)
        deadline = time.monotonic() + 10
        while len(client.topics()) < len(CHANNELS) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert set(client.topics()) == set(CHANNELS)
        client.close()
        proc.send_signal(signal.SIGINT)
        assert proc.wait(15) == 0
        assert "stopped" in proc.stdout.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_sesn_view_on_a_port_in_use_says_so_in_one_line():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        done = subprocess.run([*SESN, "view", "--port", str(port)], capture_output=True,
                              text=True, timeout=60)
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr.count("\n") == 1 and "in use" in done.stderr, done.stderr


def test_the_foxglove_layout_shows_only_channels_the_view_serves():
    layout = json.loads((Path(__file__).parents[2] / "docs" / "foxglove_layout.json").read_text())
    panels = layout["configById"]
    three_d = next(c for key, c in panels.items() if key.startswith("3D!"))
    assert set(three_d["topics"]) == {"/map", "/scan", "/robot", "/path", "/people", "/goal"}
    plotted = [p["value"].split(".")[0] for key, c in panels.items() if key.startswith("Plot!")
               for p in c["paths"]]
    raw = [c["topicPath"] for key, c in panels.items() if key.startswith("RawMessages!")]
    assert "/robot/state" in plotted and "/preference" in raw
    assert set(three_d["topics"]) | set(plotted) | set(raw) <= set(CHANNELS)

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(layout["layout"])) == sorted(panels)
