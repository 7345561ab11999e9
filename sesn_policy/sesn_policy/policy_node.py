"""policy_node: the TD3 actor on the ROS graph (DESIGN.md section 4).

Subscribes /scan, /odom, /goal_pose, /preference (transient-local), /episode and /people;
publishes /cmd_vel once per (scan, odom) pair of the same stamp. The tracked people of /people
go into the observation when their stamp is within ``people_max_age`` seconds of the scan's
(else the policy sees nobody tracked, and one that reads people gets a throttled warning).
Bad messages are logged (throttled: one line per second per cause, with a count) and dropped;
goals go through the shared validator ``sesn.goals.check_goal`` (against the ``scenario`` map
when one is set) and ``goal_in_map`` (base_link goals placed by the latest odometry). Scan or
odom that have not arrived for ``stale_timeout`` seconds of the steady clock, whatever
``use_sim_time`` says (a dead sim stops /clock too), make it publish zero velocity until they
return (a new goal restarts that clock: a sim may send no scans while it waits for one). The
``shield`` parameter puts the safety filter (``sesn.agents.shield``) between the actor and
/cmd_vel: ``auto`` (default) as the policy file was trained, ``on`` or ``off``.
``waypoints`` hands the policy waypoints from a map it builds of its own scans and odometry
(``sesn.agents.waypoints``) instead of the goal: ``auto`` (default) as the policy file says,
``on`` or ``off``. Logic lives in ``sesn_policy.controller``.
"""

from __future__ import annotations

import contextlib
import sys
import time
from collections import deque
from pathlib import Path
from typing import Any

from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from sesn_bringup.node_main import run_node
from sesn_bringup.qos import LATCHED, STREAM
from sesn_bringup.throttle import ThrottledLog, rejection_cause

from sesn.agents.shield import SHIELD_CHOICES
from sesn.agents.waypoints import WAYPOINTS_CHOICES
from sesn.goals import MAP_FRAMES
from sesn.preferences import DEFAULT_PREFERENCE, PreferenceError, validate_preference
from sesn_msgs.msg import EpisodeOutcome, People, Preference
from sesn_policy import conversions as conv
from sesn_policy.controller import Controller, Pose2D, check_pose
from sesn_policy.navigate_server import NavigateServer

LATENCIES_KEPT = 20_000
"""/scan -> /cmd_vel latencies kept for the summary (the last 20k commands: about 0.7 MiB, so a
node that runs for days stays flat; a 3.2 MiB buffer of 100k showed as growth in the soak)."""
NO_MAP_WARNING = ("no `scenario` parameter: goals are checked for finiteness only; set "
                  "`scenario` to check them against the map")


POLICY_PARAMETERS = ("checkpoint", "shield", "waypoints")
"""Parameters whose change reloads the policy file."""


def load_checkpoint_policy(path: str, shield: str = "auto", waypoints: str = "auto"):
    """The policy at ``path`` ("" = the shipped default) with the safety filter as ``shield``
    says (auto: as the file was trained; on; off) and the waypoint planner as ``waypoints``
    says (auto: as the file says; on; off); raises on any problem."""
    from sesn.agents import DEFAULT_WEIGHTS, load_policy
    from sesn.agents.shield import shield_choice

    target = Path(path) if path else DEFAULT_WEIGHTS
    policy = load_policy(target, shield=shield_choice(shield),
                         waypoints=shield_choice(waypoints))
    warm_up(policy)
    return policy, (f"{target} (safety filter {'on' if policy.shield else 'off'}, waypoints "
                    f"{'on' if policy.waypoints else 'off'})")


def warm_up(policy) -> None:
    """Run the policy (and its planner) once on a made-up open-floor observation, so that the
    numba kernels of the filter and the planner compile now (seconds on a cold cache) and not
    on the first /scan: a first step that long would let the scan watchdog send a zero
    command in between, which a lockstep sim then drives."""
    import numpy as np

    from sesn.agents.waypoints import WaypointPlanner
    from sesn.observation import make_observation
    from sesn.preferences import DEFAULT_PREFERENCE
    from sesn.world.lidar import N_BEAMS

    r = policy.lidar_range
    goal = (3.0, 0.0)
    obs = make_observation(np.full(N_BEAMS, r), None, 0.0, 0.0, 0.0, 0.0, 0.0, goal,
                           np.asarray(DEFAULT_PREFERENCE), max_range=r)
    if policy.waypoints is not None:
        planner = WaypointPlanner(1, policy.waypoints, r)
        obs = planner.steer(obs[None], np.zeros((1, 3)), np.array([goal]))[0]
    policy.act(obs)
    policy.reset_rows()


def checkpoint_problem(path: str, exc: Exception) -> str:
    """One line for an unloadable checkpoint; the file is named once."""
    text = str(exc) or type(exc).__name__
    return f"cannot load checkpoint: {text}" if path and path in text else \
        f"cannot load checkpoint '{path}': {text}"


def load_map(name: str):
    """The Scenario called ``name`` (a shipped name or a YAML path), None for ""."""
    if not name:
        return None
    from sesn.world.scenario import load_scenario

    return load_scenario(name)


class PolicyNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("policy_node", **kwargs)
        self.declare_parameter("checkpoint", "")
        self.declare_parameter("stale_timeout", 0.5)
        self.declare_parameter("watchdog_period", 0.1)
        self.declare_parameter("preference", list(DEFAULT_PREFERENCE))
        self.declare_parameter("scenario", "")
        self.declare_parameter("torch_threads", 1)
        self.declare_parameter("people_max_age", 0.5)
        self.declare_parameter("shield", "auto")
        self.declare_parameter("waypoints", "auto")
        names = ("checkpoint", "stale_timeout", "watchdog_period", "preference", "scenario",
                 "torch_threads", "people_max_age", "shield", "waypoints")
        reason = self._check([self.get_parameter(n) for n in names])
        if reason is not None:
            raise ValueError(f"policy_node: bad parameter: {reason}")
        try:
            scenario = load_map(self.get_parameter("scenario").value)
        except Exception as exc:
            raise ValueError(f"policy_node: bad parameter: scenario: {exc}") from None
        self.rejections = ThrottledLog(self.get_logger().error)
        """Every rejection log line goes through here: one per second per cause."""
        import torch  # one small forward pass per step: extra threads only add contention

        torch.set_num_threads(self.get_parameter("torch_threads").value)

        path = self.get_parameter("checkpoint").value
        policy = None
        try:
            policy, where = load_checkpoint_policy(path, self.get_parameter("shield").value,
                                                   self.get_parameter("waypoints").value)
            self.get_logger().info(f"loaded policy {where}")
        except Exception as exc:  # any unreadable checkpoint: keep running, stand still
            self.get_logger().error(f"{checkpoint_problem(path, exc)}; standing still")
        self.controller = Controller(policy, self.get_parameter("preference").value, scenario)
        if scenario is None:
            self.get_logger().warning(NO_MAP_WARNING)
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.scan: tuple[int, object, float] | None = None   # (stamp ns, ranges, arrival)
        self.odom: tuple[int, Pose2D] | None = None
        self.people_stamp: int | None = None
        """Stamp (ns) of the people the controller holds; None: none received."""
        self.pose: Pose2D | None = None
        """The latest finite odometry pose: where base_link goals are placed from."""
        # Input ages are measured on the steady clock, never on sim time: when the sim dies,
        # /clock stops with it and sim-time ages would never grow.
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.last_input: dict[str, int | None] = {"scan": None, "odom": None}  # steady ns
        self.goal_since: int = 0
        """Steady ns of the last goal change: a sim that waited for a goal sent no scans, and
        judging them stale before its first one arrives would send a zero command that a
        lockstep sim takes as the answer to that scan (seeded runs then differed)."""
        self._last_watchdog_tick: int | None = None
        self.stale = False
        self.steps = 0
        self.warned_range = False
        self.latencies: deque[float] = deque(maxlen=LATENCIES_KEPT)
        """Seconds from /scan arrival to /cmd_vel publish of the last commands (benchmarks)."""

        self.cmd_pub = self.create_publisher(Twist, "/cmd_vel", STREAM)
        self.create_subscription(Preference, "/preference", self._on_preference, LATCHED)
        # volatile for RViz-style publishers, transient-local for the goal the sim latches
        self.create_subscription(PoseStamped, "/goal_pose", self._on_goal, STREAM)
        # (volatile publishers cannot serve it: that mismatch is expected, so no warning)
        self.create_subscription(
            PoseStamped, "/goal_pose", self._on_latched_goal, LATCHED,
            event_callbacks=SubscriptionEventCallbacks(incompatible_qos=lambda event: None))
        self.create_subscription(EpisodeOutcome, "/episode", self._on_episode, STREAM)
        # /people before /odom and /scan: the executor serves ready subscriptions in the order
        # they were made, so people that came with the pair are set before it acts on it (made
        # after, they were a step old whenever all three arrived together: seeded runs differed)
        self.create_subscription(People, "/people", self._on_people, STREAM)
        self.create_subscription(Odometry, "/odom", self._on_odom, STREAM)
        self.create_subscription(LaserScan, "/scan", self._on_scan, STREAM)
        self.create_timer(self.get_parameter("watchdog_period").value, self._watchdog,
                          clock=self.steady)
        self.navigate_server = NavigateServer(self)  # /navigate_to_goal, next to /goal_pose

    # -- parameters ------------------------------------------------------------------------------
    def _check(self, params) -> str | None:
        for p in params:
            if p.name == "stale_timeout" and not (p.value >= 0.0):
                return "stale_timeout must be >= 0 (0 disables the watchdog)"
            if p.name == "people_max_age" and not (p.value >= 0.0):
                return "people_max_age must be >= 0 seconds"
            if p.name == "watchdog_period" and not (p.value > 0.0):
                return "watchdog_period must be > 0"
            if p.name == "shield" and p.value not in SHIELD_CHOICES:
                return f"shield must be one of {', '.join(SHIELD_CHOICES)}, got {p.value!r}"
            if p.name == "waypoints" and p.value not in WAYPOINTS_CHOICES:
                return (f"waypoints must be one of {', '.join(WAYPOINTS_CHOICES)}, got "
                        f"{p.value!r}")
            if p.name == "torch_threads" and not (isinstance(p.value, int) and p.value >= 1):
                return "torch_threads must be an integer >= 1"
            if p.name == "preference":
                try:
                    validate_preference(list(p.value))
                except PreferenceError as exc:
                    return str(exc)
        return None

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        reason = self._check(params)
        loaded: dict[str, Any] = {}  # everything is loaded before anything changes
        given = {p.name: p.value for p in params}
        for p in params if reason is None else ():
            try:
                if p.name in POLICY_PARAMETERS and "policy" not in loaded:
                    path = given.get("checkpoint", self.get_parameter("checkpoint").value)
                    shield = given.get("shield", self.get_parameter("shield").value)
                    waypoints = given.get("waypoints", self.get_parameter("waypoints").value)
                    loaded["policy"] = load_checkpoint_policy(path, shield, waypoints)
                elif p.name == "scenario":
                    loaded["scenario"] = load_map(p.value)
            except Exception as exc:
                reason = (checkpoint_problem(path, exc) if p.name in POLICY_PARAMETERS
                          else f"scenario: {exc}")
                break
        if reason is not None:
            self._reject("parameters", reason)
            return SetParametersResult(successful=False, reason=reason)
        if "policy" in loaded:
            self.controller.policy, where = loaded["policy"]
            self.get_logger().info(f"loaded policy {where}")
        for p in params:
            if p.name == "preference":
                self.controller.set_preference(list(p.value))
                self.get_logger().info(f"preference now {list(p.value)}")
            elif p.name == "scenario":
                self.controller.scenario = loaded["scenario"]
                if self.controller.scenario is None:
                    self.get_logger().warning(NO_MAP_WARNING)
                else:
                    self.get_logger().info(f"goals now checked against '{p.value}'")
        return SetParametersResult(successful=True)

    def _reject(self, topic: str, reason: str, keeping: str = "") -> None:
        """Log a rejected input, throttled per kind of problem (a broken sensor at 10 Hz or a
        burst of bad messages gives a line a second with a count, not a line each)."""
        self.rejections(rejection_cause(topic, reason), f"rejected {topic}: {reason}{keeping}")

    # -- inputs ----------------------------------------------------------------------------------
    def _on_preference(self, msg: Preference) -> None:
        w = conv.preference_vector(msg)
        try:
            changed = self.controller.set_preference(w)
        except PreferenceError as exc:
            self._reject("/preference", str(exc),
                         f"; keeping {self.controller.preference.round(4).tolist()}")
            return
        if changed:
            self.get_logger().info(f"preference now [safety, efficiency, smoothness] = "
                                   f"{[round(x, 4) for x in w]} (from the next step)")

    def _on_latched_goal(self, msg: PoseStamped) -> None:
        """A goal from a latched publisher: the sim's echo of the goal it took (which tells
        /navigate_to_goal that its goal arrived), or another node's latched goal."""
        self.navigate_server.on_latched_goal(conv.goal_point(msg))
        self._on_goal(msg)

    def _on_goal(self, msg: PoseStamped) -> None:
        frame, point = conv.goal_frame(msg), conv.goal_point(msg)
        try:
            changed = self.controller.set_goal(point, frame, self.pose)
        except ValueError as exc:
            self._reject("/goal_pose", str(exc), f"; keeping {self.controller.goal}")
            return
        if changed:
            self.goal_since = self._steady_ns()
            given = "" if frame.lstrip("/") in MAP_FRAMES else \
                f" (given as {tuple(point)} in {frame})"
            self.get_logger().info(f"goal now {self.controller.goal}{given}")

    def _on_episode(self, msg: EpisodeOutcome) -> None:
        self.controller.new_episode()

    def _on_people(self, msg: People) -> None:
        frame = msg.header.frame_id.lstrip("/")
        if frame not in MAP_FRAMES:
            self._reject("/people", f"frame '{msg.header.frame_id}' is not the odometry's "
                         "(odom; map and '' read as the same)", "; keeping the previous people")
            return
        try:
            self.controller.set_people(conv.people_rows(msg))
        except ValueError as exc:
            self._reject("/people", str(exc), "; keeping the previous people")
            return
        self.people_stamp = conv.stamp_ns(msg.header.stamp)

    def _fresh_people(self, stamp: int) -> None:
        """Keep the controller's people only when they are no older than people_max_age
        against the scan's ``stamp``; a policy that reads them is told when they are not."""
        age = None if self.people_stamp is None else abs(stamp - self.people_stamp) / 1e9
        if age is not None and age <= self.get_parameter("people_max_age").value:
            return
        self.controller.set_people(None)
        if self.controller.uses_people:
            self.rejections("people-missing", "no /people within people_max_age of the scan: "
                            "the policy reads tracked people and now sees nobody")

    def _steady_ns(self) -> int:
        return self.steady.now().nanoseconds

    def _on_odom(self, msg: Odometry) -> None:
        pose = conv.odom_pose(msg)
        self.odom = (conv.stamp_ns(msg.header.stamp), pose)
        self.last_input["odom"] = self._steady_ns()
        # a bad pose is reported with the scan it pairs with; base_link goals keep the last good one
        with contextlib.suppress(ValueError):
            self.pose = check_pose(pose)
        self._maybe_act()

    def _on_scan(self, msg: LaserScan) -> None:
        trained = self.controller.max_range
        if not self.warned_range and 0.0 < msg.range_max < trained - 1e-6:
            self.warned_range = True  # the policy still drives: say once what it sees
            self.get_logger().warning(
                f"/scan range_max {msg.range_max:g} m is shorter than the {trained:g} m LiDAR "
                f"the policy was trained with: beams without a return read as {trained:g} m")
        self.scan = (conv.stamp_ns(msg.header.stamp), conv.scan_ranges(msg), time.perf_counter())
        self.last_input["scan"] = self._steady_ns()
        self._maybe_act()

    def _maybe_act(self) -> None:
        """Act once per (scan, odom) pair that carries the same stamp."""
        if self.scan is None or self.odom is None or self.scan[0] != self.odom[0]:
            return
        (stamp, ranges, arrival), (_, pose) = self.scan, self.odom
        self.scan = self.odom = None
        self._fresh_people(stamp)
        try:
            v, phi = self.controller.command(ranges, pose)
        except ValueError as exc:
            self._reject("/scan + /odom", str(exc))
            return
        if self.stale:
            self.stale = False
            self.get_logger().info("scan and odom are back: driving again")
        self.cmd_pub.publish(conv.twist(v, phi))
        self.latencies.append(time.perf_counter() - arrival)
        self.steps += 1

    def latency_summary(self) -> str:
        """One line: commands sent and the /scan -> /cmd_vel latency percentiles."""
        import numpy as np

        if not self.latencies:
            return f"policy_node: {self.steps} commands"
        ms = np.asarray(self.latencies) * 1e3
        return (f"policy_node: {self.steps} commands; /scan -> /cmd_vel latency p50 "
                f"{np.percentile(ms, 50):.3f} ms, p99 {np.percentile(ms, 99):.3f} ms, "
                f"max {ms.max():.3f} ms")

    def _watchdog(self) -> None:
        now = self._steady_ns()
        previous_tick, self._last_watchdog_tick = self._last_watchdog_tick, now
        timeout = self.get_parameter("stale_timeout").value
        if timeout <= 0.0 or all(t is None for t in self.last_input.values()):
            return
        if previous_tick is not None and (now - previous_tick) / 1e9 > timeout:
            # This process itself did not run for longer than the timeout (a loaded machine):
            # inputs may be waiting in its queues, so the gap is no evidence that they stopped
            # (and a zero command would step a lockstep sim). Judge on the next tick.
            return
        missing = [k for k, t in self.last_input.items()
                   if (now - max(t or 0, self.goal_since)) / 1e9 > timeout]
        if missing:
            if not self.stale:
                self.stale = True
                self.get_logger().warning(f"{' and '.join(missing)} stale for more than "
                                          f"{timeout} s (steady clock): publishing zero velocity")
            self.cmd_pub.publish(conv.twist(0.0, 0.0))


def main(args: list[str] | None = None) -> None:
    run_node("policy_node", PolicyNode, args,
             on_exit=lambda node: print(node.latency_summary(), file=sys.stderr, flush=True))


if __name__ == "__main__":
    main()
