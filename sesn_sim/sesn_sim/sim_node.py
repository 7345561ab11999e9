"""sim_node: the factory world on the ROS graph (DESIGN.md section 4).

Publishes /scan, /odom, /people (every person's true state: the tracker a policy with people
reads), /clock, /episode and /world_markers (+ /world_markers/static, latched); subscribes
/cmd_vel, /goal_pose and /preference; serves /reset_episode and /set_goal.
Every goal it accepts (from /goal_pose, /set_goal, /reset_episode, or an episode that starts on
the previous goal) goes out again on the latched /goal_pose in the map frame, so a policy that
starts late or restarts gets the goal in force in either mode. A /goal_pose in base_link is
placed by the current pose, map and odom are taken as they are, other frames are refused.
Rejections are logged through a ThrottledLog: one line per second per cause, with a count.

Timing (parameter ``mode``): ``rate`` steps the world on a wall-clock timer of DT / real_time_factor
with the latest command (zero once it is older than ``cmd_timeout``); ``lockstep`` steps once per
/cmd_vel received after an observation was published, so the graph runs as fast as messages flow.
Rate mode with ``wait_for_subscribers`` N > 0: the world does not step until /odom has N
matched subscriptions (``sesn up --record`` waits for the policy's and the recorder's), so a
bag has the first episode from its start however slow the discovery is; sim time stands still
until then.
Episodes: with ``wait_for_goal`` the sim holds at the start pose (after start-up and after
each episode end) until a goal arrives on /goal_pose or a reset is requested; sim time stands still
while it holds. Logic lives in ``sesn_sim.session``.
"""

from __future__ import annotations

import math
import time
from collections import deque

from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import LaserScan
from sesn_bringup.node_main import run_node
from sesn_bringup.qos import EPISODES, LATCHED, SENSORS, STREAM
from sesn_bringup.throttle import ThrottledLog
from visualization_msgs.msg import MarkerArray

from sesn.goals import GoalError, goal_in_map, yaw_from_quaternion
from sesn.preferences import DEFAULT_PREFERENCE, PreferenceError, validate_preference
from sesn.world.lidar import LIDAR_RANGE
from sesn.world.robot import DT
from sesn.world.scenario import load_scenario
from sesn_msgs.msg import EpisodeOutcome, People, Preference
from sesn_msgs.srv import ResetEpisode, SetGoal
from sesn_sim import conversions as conv
from sesn_sim.session import SimSession

MODES = ("lockstep", "rate")


class SimNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("sim_node", **kwargs)
        self.declare_parameter("scenario", "difficult")
        self.declare_parameter("mode", "lockstep")
        self.declare_parameter("real_time_factor", 1.0)
        self.declare_parameter("seed", 0)
        self.declare_parameter("wait_for_goal", True)
        self.declare_parameter("cmd_timeout", 0.5)
        self.declare_parameter("kick_period", 1.0)
        self.declare_parameter("markers_every", 5)
        self.declare_parameter("preference", list(DEFAULT_PREFERENCE))
        self.declare_parameter("lidar_range", LIDAR_RANGE)
        self.declare_parameter("wait_for_subscribers", 0)
        names = ("scenario", "mode", "real_time_factor", "seed", "wait_for_goal", "cmd_timeout",
                 "kick_period", "markers_every", "preference", "lidar_range",
                 "wait_for_subscribers")
        reason = self._check([self.get_parameter(n) for n in names], startup=True)
        if reason is not None:
            raise ValueError(f"sim_node: bad parameter: {reason}")
        self.mode = self.p("mode")
        self.session = SimSession(self.p("scenario"), self.p("seed"), self.p("preference"),
                                  self.p("lidar_range"))
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.tick = 0                 # global step count: sim time = tick * DT
        self.holding = False          # waiting for a goal before the episode starts
        self.awaiting = False         # lockstep: an observation is out, one command may step
        self.last_obs_wall = time.monotonic()
        self.latest_cmd: tuple[float, float, float] | None = None  # (v, phi, wall time)
        self.warned_clip = False
        self.steps_total = 0
        self.kicks = 0
        self.rejections = ThrottledLog(self.get_logger().error)
        """Every rejection log: one line per second per cause, with a count."""
        self._own_goals: deque[tuple[int, int, float, float]] = deque(maxlen=32)
        """Goals this node published on /goal_pose whose echo has not come back yet."""

        self.scan_pub = self.create_publisher(LaserScan, "/scan", SENSORS)
        self.odom_pub = self.create_publisher(Odometry, "/odom", SENSORS)
        self.people_pub = self.create_publisher(People, "/people", SENSORS)
        self.clock_pub = self.create_publisher(ClockMsg, "/clock", SENSORS)
        self.episode_pub = self.create_publisher(EpisodeOutcome, "/episode", EPISODES)
        # latched, so a policy node that starts late still learns the goal in force
        self.goal_pub = self.create_publisher(PoseStamped, "/goal_pose", LATCHED)
        self.markers_pub = self.create_publisher(MarkerArray, "/world_markers", STREAM)
        self.static_pub = self.create_publisher(MarkerArray, "/world_markers/static", LATCHED)
        self.create_subscription(Preference, "/preference", self._on_preference, LATCHED)
        self.create_subscription(PoseStamped, "/goal_pose", self._on_goal, STREAM)
        self.create_subscription(Twist, "/cmd_vel", self._on_cmd, STREAM)
        self.create_service(ResetEpisode, "/reset_episode", self._on_reset)
        self.create_service(SetGoal, "/set_goal", self._on_set_goal)
        wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.rate_timer = self.create_timer(DT / self.p("real_time_factor"), self._on_rate_tick,
                                            clock=wall, autostart=self.mode == "rate")
        self.create_timer(0.1, self._on_kick_timer, clock=wall)

        self.session.reset()
        self.static_pub.publish(conv.static_markers(self.session.scenario, self.stamp))
        self.holding = bool(self.p("wait_for_goal"))
        self.subscribers_wanted = self.p("wait_for_subscribers") if self.mode == "rate" else 0
        """Rate mode: /odom subscriptions to wait for before the first step (0: none)."""
        self.get_logger().info(
            f"scenario '{self.session.scenario.name}', mode {self.mode}, seed {self.p('seed')}"
            + (": waiting for a goal on /goal_pose or /reset_episode" if self.holding else "")
            + (f"; not stepping until /odom has {self.subscribers_wanted} subscribers"
               if self.subscribers_wanted else ""))
        self._publish_clock()
        if not self.holding:
            self._publish_goal(self.session.goal)
        self._publish_observation(scan=not self.holding)

    def p(self, name: str):
        return self.get_parameter(name).value

    @property
    def stamp(self):
        return conv.sim_time(self.tick)

    # -- parameters ------------------------------------------------------------------------------
    def _check(self, params, startup: bool = False) -> str | None:
        for p in params:
            v = p.value
            if p.name == "scenario":
                if not startup:
                    return "scenario is fixed after start; call /reset_episode with a scenario"
                try:
                    load_scenario(v)
                except Exception as exc:
                    return f"scenario: {exc}"
            elif p.name == "lidar_range" and not (
                    startup and isinstance(v, float) and math.isfinite(v) and v > 0.0):
                return ("lidar_range must be a float > 0 (metres) and is fixed after start; "
                        "match the policy's (sesn.agents.Policy.lidar_range)")
            elif p.name == "mode" and (v not in MODES or not startup):
                return f"mode must be one of {MODES} and is fixed after start"
            elif p.name == "real_time_factor" and not (isinstance(v, float) and 0.0 < v <= 100.0):
                return "real_time_factor must be a float in (0, 100]"
            elif p.name in ("cmd_timeout", "kick_period") and not (
                    isinstance(v, float) and v > 0.0):
                return f"{p.name} must be a float > 0"
            elif p.name == "markers_every" and not (isinstance(v, int) and v >= 0):
                return "markers_every must be an integer >= 0 (0: no dynamic markers)"
            elif p.name == "wait_for_subscribers" and not (
                    startup and isinstance(v, int) and not isinstance(v, bool) and v >= 0):
                return "wait_for_subscribers must be an integer >= 0 and is fixed after start"
            elif p.name == "seed" and not isinstance(v, int):
                return "seed must be an integer"
            elif p.name == "preference":
                try:
                    validate_preference(list(v))
                except PreferenceError as exc:
                    return str(exc)
        return None

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        reason = self._check(params)
        if reason is not None:
            self.rejections("parameters", f"rejected parameters: {reason}")
            return SetParametersResult(successful=False, reason=reason)
        for p in params:
            if p.name == "real_time_factor":
                self.rate_timer.timer_period_ns = int(DT / p.value * 1e9)
                self.rate_timer.reset()
            elif p.name == "preference":
                self.session.set_preference(list(p.value))
        return SetParametersResult(successful=True)

    # -- publishing ------------------------------------------------------------------------------
    def _publish_goal(self, goal) -> None:
        """Every goal the sim accepts goes out on the latched /goal_pose, equal to the last one
        or not: a policy that starts late or restarts gets the goal in force from the latch."""
        msg = conv.goal_msg(goal, self.stamp)
        self._own_goals.append(self._goal_key(msg))
        self.goal_pub.publish(msg)

    @staticmethod
    def _goal_key(msg: PoseStamped) -> tuple[int, int, float, float]:
        return (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.pose.position.x,
                msg.pose.position.y)

    def _publish_clock(self) -> None:
        self.clock_pub.publish(conv.clock_msg(self.stamp))

    def _publish_observation(self, scan: bool = True) -> None:
        s = self.session
        stamp = self.stamp
        # /people before /odom and /scan: a policy node acting on the pair has this step's
        self.people_pub.publish(conv.people_msg(s.people_state, stamp))
        self.odom_pub.publish(conv.odom_msg(s.pose, s.command, stamp))
        if scan:
            self.scan_pub.publish(conv.scan_msg(s.ranges, stamp, s.lidar_range))
            self.awaiting = True
            self.last_obs_wall = time.monotonic()
        every = self.p("markers_every")
        if every and (len(s.path) - 1) % every == 0:
            self.markers_pub.publish(conv.dynamic_markers(s.people, s.goal, s.path, stamp))

    def _end_episode(self, metrics, episode: int | None = None, stamp=None) -> None:
        index = self.session.episode if episode is None else episode
        self.episode_pub.publish(conv.outcome_msg(metrics, index,
                                                  self.stamp if stamp is None else stamp))
        self.get_logger().info(
            f"episode {index} {metrics.outcome}: {metrics.steps} steps, "
            f"{metrics.path_length:.2f} m, goal ({metrics.goal[0]:.2f}, {metrics.goal[1]:.2f})")

    def _start_episode(self, scenario=None, seed=None, start=None, goal=None) -> None:
        """Reset the session (may raise ValueError before anything changed) and advance time."""
        unstarted = self.holding or len(self.session.path) <= 1
        self.session.reset(scenario, seed, start, goal, replace=unstarted)
        self.tick += 1
        self._publish_clock()

    # -- stepping --------------------------------------------------------------------------------
    def _step(self, v: float, phi: float) -> None:
        s = self.session
        result = s.step(v, phi)
        self.steps_total += 1
        if result.clipped and not self.warned_clip:
            self.warned_clip = True
            self.get_logger().warning(
                f"command (v={v:.3g}, phi={phi:.3g}) is beyond the robot's limits: clipped "
                "(logged once)")
        self.tick += 1
        self._publish_clock()
        if result.metrics is None:
            self._publish_observation()
            return
        self.awaiting = False
        self.odom_pub.publish(conv.odom_msg(s.pose, s.command, self.stamp))  # the final pose
        self._end_episode(result.metrics)
        goal = s.goal
        self._start_episode(goal=goal)
        self.holding = bool(self.p("wait_for_goal"))
        if not self.holding:  # the next episode starts at once, on the same goal
            self._publish_goal(goal)
        self._publish_observation(scan=not self.holding)

    def _on_cmd(self, msg: Twist) -> None:
        v, phi = conv.command(msg)
        if not (math.isfinite(v) and math.isfinite(phi)):
            self.rejections("/cmd_vel", f"rejected /cmd_vel: not finite (v={v}, phi={phi})")
            return
        if self.mode == "rate":
            self.latest_cmd = (v, phi, time.monotonic())
            return
        if self.holding or not self.awaiting:
            return  # lockstep: no observation is waiting for this command
        self.awaiting = False
        self._step(v, phi)

    def _on_rate_tick(self) -> None:
        if self.subscribers_wanted:
            if self.odom_pub.get_subscription_count() < self.subscribers_wanted:
                return
            self.get_logger().info(f"/odom has {self.subscribers_wanted} subscribers: stepping")
            self.subscribers_wanted = 0
            self._publish_observation(scan=not self.holding)  # the start, for the newcomers
            return
        if self.holding:
            self._publish_observation()
            return
        v = phi = 0.0
        if self.latest_cmd is not None and (
                time.monotonic() - self.latest_cmd[2] <= self.p("cmd_timeout")):
            v, phi = self.latest_cmd[0], self.latest_cmd[1]
        self._step(v, phi)

    def _on_kick_timer(self) -> None:
        """Lockstep: re-send the observation when no command came for kick_period; while
        holding, re-send /clock and /odom (no scan: nothing is to be stepped) for late joiners."""
        if self.mode != "lockstep":
            return
        if self.holding:
            if time.monotonic() - self.last_obs_wall > self.p("kick_period"):
                self.last_obs_wall = time.monotonic()
                self._publish_clock()
                self._publish_observation(scan=False)
            return
        if not self.awaiting:
            return
        if time.monotonic() - self.last_obs_wall > self.p("kick_period"):
            self.kicks += 1
            self.get_logger().debug("no command since the last observation: re-sending it")
            self._publish_observation()  # (the goal needs no re-send: /goal_pose is latched)

    # -- inputs ----------------------------------------------------------------------------------
    def _on_preference(self, msg: Preference) -> None:
        try:
            self.session.set_preference(conv.preference_vector(msg))
        except PreferenceError as exc:
            self.rejections("/preference", f"rejected /preference: {exc}")

    def _on_goal(self, msg: PoseStamped) -> None:
        key = self._goal_key(msg)
        if msg.header.frame_id == conv.MAP_FRAME and key in self._own_goals:
            self._own_goals.remove(key)  # our own latched goal coming back: already in force
            return
        s = self.session
        x, y = conv.goal_point(msg)
        try:
            goal = goal_in_map(msg.header.frame_id, x, y, s.pose)
        except GoalError as exc:
            self.rejections("/goal_pose frame", f"rejected /goal_pose: {exc}; goal stays "
                            f"({s.goal[0]:.2f}, {s.goal[1]:.2f})")
            return
        try:
            goal = s.check_goal(goal)
        except ValueError as exc:
            self.rejections("/goal_pose", f"rejected /goal_pose: {exc}; goal stays "
                            f"({s.goal[0]:.2f}, {s.goal[1]:.2f})")
            return
        self._publish_goal(goal)
        if self.holding:
            if math.dist(goal, s.goal) > 1e-9:
                s.set_goal(goal)
            self.holding = False
            self.get_logger().info(f"episode {s.episode}: goal ({goal[0]:.2f}, {goal[1]:.2f})")
            self._publish_observation()
        elif math.dist(goal, s.goal) > 1e-9:
            s.set_goal(goal)
            self.get_logger().info(f"goal changed to ({goal[0]:.2f}, {goal[1]:.2f})")

    def _on_set_goal(self, request: SetGoal.Request, response: SetGoal.Response):
        goal = (request.goal.x, request.goal.y)
        try:
            self.session.check_goal(goal)
        except ValueError as exc:
            response.success, response.message = False, str(exc)
            self.rejections("/set_goal", f"rejected /set_goal: {exc}")
            return response
        self.session.set_goal(goal)
        self._publish_goal(self.session.goal)  # the policy follows it
        was_holding = self.holding
        self.holding = False
        if was_holding:
            self._publish_observation()
        response.success, response.message = True, f"goal ({goal[0]:.2f}, {goal[1]:.2f})"
        return response

    def _on_reset(self, request: ResetEpisode.Request, response: ResetEpisode.Response):
        s = self.session
        start = None
        if request.use_start:
            q = request.start.orientation
            yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
            start = (request.start.position.x, request.start.position.y, yaw)
        goal = (request.goal.x, request.goal.y) if request.use_goal else None
        running = s.running and not self.holding and len(s.path) > 1
        previous = (s.episode, s.current_metrics("aborted"), self.stamp) if running else None
        try:
            self._start_episode(request.scenario or None, request.seed, start, goal)
        except Exception as exc:  # bad scenario, start or goal: nothing has changed
            response.success, response.message = False, f"reset rejected: {exc}"
            self.rejections("/reset_episode", response.message)
            return response
        if previous is not None:
            self._end_episode(previous[1], previous[0], previous[2])  # stamped at its last step
        if request.scenario:
            self.static_pub.publish(conv.static_markers(s.scenario, self.stamp))
        self.holding = False
        self._publish_goal(s.goal)
        self._publish_observation()
        response.success = True
        response.goal.x, response.goal.y = s.goal
        response.message = (f"episode {s.episode} on '{s.scenario.name}', seed {s.seed}, "
                            f"goal ({s.goal[0]:.2f}, {s.goal[1]:.2f})")
        return response


def main(args: list[str] | None = None) -> None:
    run_node("sim_node", SimNode, args)


if __name__ == "__main__":
    main()
