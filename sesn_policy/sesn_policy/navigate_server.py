"""navigate_server: the /navigate_to_goal action of the policy node (a Nav2-style goal interface).

``NavigateServer(node)`` serves ``sesn_msgs/action/NavigateToGoal`` next to /goal_pose, on the
policy node and under its single-threaded spin:

- A goal is checked when it arrives, before it is accepted: its frame is placed in the map by
  ``sesn.goals.goal_in_map`` (base_link by the latest /odom), the point by
  ``sesn.goals.check_goal`` against the policy's map (``controller.scenario``; finite only when
  the node has no ``scenario``, and a warning says so), the optional preference by
  ``validate_preference``. A bad goal is rejected (the client's ``accepted`` is false) and the
  reason logged, throttled to one line per second per kind of problem: an action rejection
  carries no text, and rejecting keeps a bad goal from ever touching the robot.
- An accepted goal pre-empts the running one (it ends ABORTED, "pre-empted by a new goal"),
  puts its preference in force (set in the controller at once, and published latched on
  /preference as an operator would, so the sim's episodes and late nodes report it; it stays in
  force after the goal), sets the policy's goal and publishes it on /goal_pose in the map frame
  so the sim follows. Until the sim's latched echo of it comes back, the goal goes out again
  every second, at most ``RESENDS`` times (a robot without a sim echoes nothing): a volatile
  message published before the sim's subscription has matched is lost, and a lockstep sim
  waiting for a goal would wait for ever.
- Feedback at 5 Hz on the steady clock (sim time may run fast or stop): distance from the latest
  /odom to the goal, speed, the preference in force.
- A goal that reaches the policy on /goal_pose meanwhile (an operator, RViz, the curriculum
  through the sim) pre-empts the action goal too, as in Nav2: the goal ends ABORTED as soon as
  the policy's goal is no longer the action's.
- The goal ends when the sim's /episode for it arrives (its goal equals ours): SUCCESS succeeds
  the goal handle, COLLISION, TIMEOUT and ABORTED abort it; the result carries that
  EpisodeOutcome. A cancel stops the robot (the policy holds no goal, a zero Twist goes out at
  once) and ends the goal CANCELED, with time and path length measured from /odom.

The execute callback is a coroutine that awaits the goal's end (a Future that the callbacks
above resolve), so nothing here blocks the node's executor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from geometry_msgs.msg import Point, PoseStamped
from nav_msgs.msg import Odometry
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.action.server import ServerGoalHandle
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.task import Future
from sesn_bringup.qos import EPISODES, LATCHED, STREAM
from sesn_bringup.throttle import ThrottledLog, rejection_cause

from sesn.goals import GoalError, check_goal, goal_in_map
from sesn.outcome import Outcome
from sesn.preferences import PreferenceError, validate_preference
from sesn_msgs.action import NavigateToGoal
from sesn_msgs.msg import EpisodeOutcome, Preference
from sesn_policy import conversions as conv
from sesn_policy.controller import TELEPORT_DISTANCE

if TYPE_CHECKING:
    from sesn_policy.policy_node import PolicyNode

ACTION_NAME = "/navigate_to_goal"
FEEDBACK_PERIOD = 0.2
"""Seconds between feedback messages (steady clock)."""
SAME_GOAL = 1e-6
"""An /episode whose goal is this close to the running goal's (m) reports that goal."""
RESEND_EVERY = 5
"""Feedback periods (1 s) between two publications of a goal the sim has not echoed yet."""
RESENDS = 10
"""Publications of one goal after the first, at most."""


@dataclass
class _Run:
    """One accepted goal until it ends."""

    handle: ServerGoalHandle
    goal: tuple[float, float]
    ended: Future = field(default_factory=Future)
    """Resolved once with (how, Result): how is "succeeded", "aborted" or "canceled"."""
    start_stamp: float | None = None
    """Sim time [s] of the first odometry seen for this goal."""
    last_xy: tuple[float, float] | None = None
    path_length: float = 0.0
    unanswered: int = 0
    """Feedback periods since the goal went out, while no echo came back (``RESEND_EVERY``)."""
    echoed: bool = False
    """Whether the sim's latched /goal_pose has shown this goal."""


class NavigateServer:
    """The /navigate_to_goal action server of ``node`` (a ``PolicyNode``)."""

    def __init__(self, node: PolicyNode, action_name: str = ACTION_NAME) -> None:
        self.node = node
        self.rejections = ThrottledLog(node.get_logger().error)
        self.warnings = ThrottledLog(node.get_logger().warning)
        self.active: _Run | None = None
        self._runs: dict[bytes, _Run] = {}
        self._checked: tuple[NavigateToGoal.Goal, tuple[float, float], list[float] | None] | None \
            = None
        self.pose: tuple[float, float, float] | None = None   # latest /odom (x, y, yaw)
        self.speed = 0.0
        self.stamp: float | None = None                      # its sim time [s]

        # volatile like RViz's publisher; the policy's own latched subscription cannot match it
        self.goal_pub = node.create_publisher(
            PoseStamped, "/goal_pose", STREAM,
            event_callbacks=PublisherEventCallbacks(incompatible_qos=lambda event: None))
        self.preference_pub = node.create_publisher(Preference, "/preference", LATCHED)
        node.create_subscription(Odometry, "/odom", self._on_odom, STREAM)
        node.create_subscription(EpisodeOutcome, "/episode", self._on_episode, EPISODES)
        self.server = ActionServer(
            node, NavigateToGoal, action_name, execute_callback=self._execute,
            goal_callback=self._on_goal_request, handle_accepted_callback=self._on_accepted,
            cancel_callback=self._on_cancel)
        node.create_timer(FEEDBACK_PERIOD, self._publish_feedback,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))

    # -- goal requests ---------------------------------------------------------------------------
    def check(self, goal: NavigateToGoal.Goal) -> tuple[tuple[float, float], list[float] | None]:
        """(goal in the map, preference or None) of a request; ValueError saying why not."""
        position = goal.pose.pose.position
        xy = goal_in_map(goal.pose.header.frame_id, position.x, position.y, self.pose)
        scenario = self.node.controller.scenario
        xy = check_goal(xy, scenario)
        if scenario is None:
            self.warnings("no map", f"{ACTION_NAME}: no `scenario` parameter: goal checked for "
                          "finiteness only (the sim checks it against its map)")
        if not goal.use_preference:
            return xy, None
        w = conv.preference_vector(goal.preference)
        validate_preference(w)
        return xy, w

    def _on_goal_request(self, goal: NavigateToGoal.Goal) -> GoalResponse:
        try:
            xy, w = self.check(goal)
        except (GoalError, PreferenceError, ValueError) as exc:
            reason = str(exc)
            self.rejections(rejection_cause(ACTION_NAME, reason),
                            f"rejected {ACTION_NAME} goal: {reason}")
            return GoalResponse.REJECT
        self._checked = (goal, xy, w)
        return GoalResponse.ACCEPT

    def _on_accepted(self, handle: ServerGoalHandle) -> None:
        # the goal and accepted callbacks of one request run back to back (no await between),
        # so this is the check of this very request; re-checked should that ever change
        checked, self._checked = self._checked, None
        run = _Run(handle, (math.nan, math.nan))
        self._runs[bytes(handle.goal_id.uuid)] = run
        controller = self.node.controller
        try:
            xy, w = checked[1:] if checked is not None and checked[0] is handle.request else \
                self.check(handle.request)
            run.goal = xy
            controller.set_goal(xy)
        except ValueError as exc:  # only if the map changed between the check and now
            self._end(run, "aborted", self._partial_outcome(run), f"goal not set: {exc}")
            handle.execute()
            return
        if self.active is not None:
            self._end(self.active, "aborted", self._partial_outcome(self.active),
                      "pre-empted by a new goal")
        self.active = run
        if w is not None:
            controller.set_preference(w)
            self.preference_pub.publish(Preference(safety=w[0], efficiency=w[1], smoothness=w[2]))
        self._publish_goal(xy)
        self.node.get_logger().info(
            f"{ACTION_NAME}: goal ({xy[0]:.2f}, {xy[1]:.2f}) accepted"
            + (f" with preference {[round(x, 4) for x in w]}" if w is not None else ""))
        handle.execute()

    def on_latched_goal(self, xy: tuple[float, float]) -> None:
        """The policy node heard a latched /goal_pose (the sim's echo of the goal it took)."""
        run = self.active
        if run is not None and math.dist(xy, run.goal) <= SAME_GOAL:
            run.echoed = True

    def _publish_goal(self, xy: tuple[float, float]) -> None:
        msg = PoseStamped()
        msg.header.frame_id = "map"
        msg.header.stamp = self.node.get_clock().now().to_msg()
        msg.pose.position.x, msg.pose.position.y = xy
        msg.pose.orientation.w = 1.0
        self.goal_pub.publish(msg)

    async def _execute(self, handle: ServerGoalHandle) -> NavigateToGoal.Result:
        run = self._runs[bytes(handle.goal_id.uuid)]
        how, result = await run.ended
        del self._runs[bytes(handle.goal_id.uuid)]
        if how == "succeeded":
            handle.succeed()
        elif how == "canceled" and handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        return result

    def _on_cancel(self, handle: ServerGoalHandle) -> CancelResponse:
        run = self._runs.get(bytes(handle.goal_id.uuid))
        if run is None or run.ended.done():
            return CancelResponse.REJECT  # already ending: its result is on the way
        if run is self.active:
            self.node.controller.clear_goal()
            self.node.cmd_pub.publish(conv.twist(0.0, 0.0))
        outcome = self._partial_outcome(run)
        self._end(run, "canceled", outcome, f"canceled after {outcome.time:.2f} s and "
                  f"{outcome.path_length:.2f} m: robot stopped, the policy holds no goal")
        return CancelResponse.ACCEPT

    # -- ending ----------------------------------------------------------------------------------
    def _end(self, run: _Run, how: str, outcome: EpisodeOutcome, message: str) -> None:
        if run.ended.done():
            return
        if run is self.active:
            self.active = None
        run.ended.set_result((how, NavigateToGoal.Result(outcome=outcome, message=message)))
        self.node.get_logger().info(f"{ACTION_NAME}: goal ({run.goal[0]:.2f}, "
                                    f"{run.goal[1]:.2f}) {how}: {message}")
        if self.node.executor is not None:
            self.node.executor.wake()  # the execute coroutine resumes on the next turn

    def _partial_outcome(self, run: _Run) -> EpisodeOutcome:
        """What /odom tells of a goal that no /episode will report (cancelled, pre-empted)."""
        msg = EpisodeOutcome(status=Outcome.ABORTED.status, path_length=run.path_length)
        if run.start_stamp is not None and self.stamp is not None:
            msg.time = max(0.0, self.stamp - run.start_stamp)
        msg.header.frame_id = "map"
        msg.header.stamp = self.node.get_clock().now().to_msg()
        msg.goal = Point(x=run.goal[0], y=run.goal[1], z=0.0)
        msg.preference = self._preference_msg()
        return msg

    def _on_episode(self, msg: EpisodeOutcome) -> None:
        run = self.active
        if run is None or math.dist((msg.goal.x, msg.goal.y), run.goal) > SAME_GOAL:
            return  # no goal of ours, or an episode that ended on another goal
        try:
            outcome = Outcome.from_status(msg.status)
        except ValueError as exc:
            self._end(run, "aborted", msg, f"the sim reported {exc}")
            return
        self._end(run, "succeeded" if outcome is Outcome.SUCCESS else "aborted", msg,
                  f"{outcome.value}: {msg.path_length:.2f} m in {msg.time:.2f} s")

    # -- odometry and feedback -------------------------------------------------------------------
    def _on_odom(self, msg: Odometry) -> None:
        pose = conv.odom_pose(msg)
        if not all(math.isfinite(v) for v in (pose.x, pose.y, pose.yaw, pose.v)):
            return  # the policy node reports bad odometry
        self.pose, self.speed = (pose.x, pose.y, pose.yaw), pose.v
        self.stamp = conv.stamp_ns(msg.header.stamp) / 1e9
        run = self.active
        if run is None or not self._in_force(run):
            return
        if run.start_stamp is None:
            run.start_stamp = self.stamp
        xy = (pose.x, pose.y)
        if run.last_xy is not None:
            step = math.dist(xy, run.last_xy)
            if step <= TELEPORT_DISTANCE:  # a longer jump is the sim resetting the robot
                run.path_length += step
        run.last_xy = xy

    def _preference_msg(self) -> Preference:
        w = self.node.controller.preference
        return Preference(safety=float(w[0]), efficiency=float(w[1]), smoothness=float(w[2]))

    def _in_force(self, run: _Run) -> bool:
        """Whether the policy still drives to ``run``'s goal; else end it as pre-empted.

        The policy's goal is what the robot drives to: a goal that came on /goal_pose since
        (an operator, RViz, the curriculum through the sim) takes over, as in Nav2, where a
        /goal_pose becomes a new goal that pre-empts the running one.
        """
        goal = self.node.controller.goal
        if goal is not None and math.dist(goal, run.goal) <= SAME_GOAL:
            return True
        now = "holds no goal" if goal is None else f"drives to ({goal[0]:.2f}, {goal[1]:.2f})"
        self._end(run, "aborted", self._partial_outcome(run),
                  f"pre-empted: the policy now {now} (a goal from /goal_pose)")
        return False

    def _publish_feedback(self) -> None:
        run = self.active
        if (run is not None and not run.echoed and run.unanswered < RESEND_EVERY * RESENDS
                and self._in_force(run)):
            run.unanswered += 1
            if run.unanswered % RESEND_EVERY == 0:
                self._publish_goal(run.goal)
        if run is None or self.pose is None or not run.handle.is_active \
                or not self._in_force(run):
            return
        run.handle.publish_feedback(NavigateToGoal.Feedback(
            distance_remaining=math.dist(self.pose[:2], run.goal), speed=float(self.speed),
            preference=self._preference_msg()))

    def destroy(self) -> None:
        self.server.destroy()
