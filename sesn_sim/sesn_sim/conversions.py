"""Message conversions of the sim node: core values in, ROS messages out (and back for inputs)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import Point, PoseStamped, Quaternion, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from sesn.metrics import STYLE_KEYS, EpisodeMetrics
from sesn.outcome import Outcome
from sesn.world.lidar import BEAM_STEP, LIDAR_RANGE, N_BEAMS
from sesn.world.robot import DT
from sesn.world.scenario import Scenario
from sesn_msgs.msg import EpisodeOutcome, People, Person, Preference

MAP_FRAME = "map"
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
SCAN_FRAME = "base_scan"


KIND_COLOURS: dict[str, tuple[float, float, float]] = {
    "shelving_unit": (0.55, 0.35, 0.17), "stacked_goods": (0.85, 0.65, 0.3),
    "stationary_person": (0.9, 0.3, 0.6), "pillar": (0.5, 0.5, 0.5),
    "machine": (0.2, 0.4, 0.8), "wall": (0.25, 0.25, 0.25),
}


def sim_time(step: int) -> Time:
    """Stamp of global step ``step`` (sim time starts at 0 and advances DT per step)."""
    ns = int(round(step * DT * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def quaternion(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2.0), w=math.cos(yaw / 2.0))


def clock_msg(stamp: Time) -> Clock:
    return Clock(clock=stamp)


def scan_msg(ranges: np.ndarray, stamp: Time, range_max: float = LIDAR_RANGE) -> LaserScan:
    """The scan as the sim sees it: a beam without a return reads ``range_max``."""
    msg = LaserScan()
    msg.header.stamp = stamp
    msg.header.frame_id = SCAN_FRAME
    msg.angle_min = -math.pi
    msg.angle_max = -math.pi + (N_BEAMS - 1) * BEAM_STEP
    msg.angle_increment = BEAM_STEP
    msg.time_increment = 0.0
    msg.scan_time = DT
    msg.range_min = 0.0
    msg.range_max = float(range_max)
    msg.ranges = np.asarray(ranges, dtype=np.float32).tolist()
    return msg


def people_msg(people: np.ndarray, stamp: Time) -> People:
    """Every person's true state, rows (P, 5) of x, y, vx, vy, radius, in the odometry's frame
    (the sim's odom frame is its map frame)."""
    msg = People()
    msg.header.stamp = stamp
    msg.header.frame_id = ODOM_FRAME
    for x, y, vx, vy, radius in np.asarray(people, dtype=np.float64).reshape(-1, 5):
        person = Person()
        person.position.x, person.position.y = float(x), float(y)
        person.velocity.x, person.velocity.y = float(vx), float(vy)
        person.radius = float(radius)
        msg.people.append(person)
    return msg


def odom_msg(pose: Sequence[float], command: Sequence[float], stamp: Time) -> Odometry:
    """Odometry (odom -> base_link) with the applied command as the twist."""
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    msg.pose.pose.position.x = float(pose[0])
    msg.pose.pose.position.y = float(pose[1])
    msg.pose.pose.orientation = quaternion(float(pose[2]))
    msg.twist.twist.linear.x = float(command[0])
    msg.twist.twist.angular.z = float(command[1])
    return msg


def goal_msg(goal: Sequence[float], stamp: Time) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.pose.position.x = float(goal[0])
    msg.pose.position.y = float(goal[1])
    msg.pose.orientation.w = 1.0
    return msg


def command(msg: Twist) -> tuple[float, float]:
    """(v, phi) from a Twist: linear.x and angular.z (the other components are ignored)."""
    return float(msg.linear.x), float(msg.angular.z)


def goal_point(msg: PoseStamped) -> tuple[float, float]:
    return float(msg.pose.position.x), float(msg.pose.position.y)


def preference_vector(msg: Preference) -> list[float]:
    return [float(msg.safety), float(msg.efficiency), float(msg.smoothness)]


def preference_msg(w: Sequence[float]) -> Preference:
    return Preference(safety=float(w[0]), efficiency=float(w[1]), smoothness=float(w[2]))


def outcome_msg(m: EpisodeMetrics, episode: int, stamp: Time) -> EpisodeOutcome:
    msg = EpisodeOutcome()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.status = Outcome.parse(m.outcome).status
    msg.episode = int(episode)
    msg.steps = int(m.steps)
    msg.time = float(m.time)
    msg.path_length = float(m.path_length)
    msg.average_curvature = float(m.avg_curvature)
    msg.goal = Point(x=float(m.goal[0]), y=float(m.goal[1]), z=0.0)
    msg.preference = preference_msg(m.preference)
    msg.vector_return = [float(x) for x in m.vector_return]
    msg.scenario = m.scenario
    msg.seed = -1 if m.seed is None else int(m.seed)
    for key in STYLE_KEYS:
        setattr(msg, key, float(getattr(m, key)))
    return msg


# -- markers --------------------------------------------------------------------------------------
def _marker(ns: int | str, mid: int, mtype: int, stamp: Time,
            rgba: tuple[float, float, float, float]) -> Marker:
    m = Marker()
    m.header.frame_id = MAP_FRAME
    m.header.stamp = stamp
    m.ns = str(ns)
    m.id = mid
    m.type = mtype
    m.action = Marker.ADD
    m.pose.orientation.w = 1.0
    m.color = ColorRGBA(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])
    m.lifetime = Duration(sec=0, nanosec=0)
    return m


def static_markers(scenario: Scenario, stamp: Time) -> MarkerArray:
    """Room walls and static obstacles, one namespace per kind (published once, latched)."""
    out = MarkerArray()
    clear = Marker()
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    counts: dict[str, int] = {}
    for o in scenario.obstacles:
        i = counts.get(o.kind, 0)
        counts[o.kind] = i + 1
        rgb = KIND_COLOURS.get(o.kind, (0.6, 0.6, 0.6))
        if o.shape == "circle":
            m = _marker(o.kind, i, Marker.CYLINDER, stamp, (*rgb, 1.0))
            m.scale.x = m.scale.y = 2.0 * o.radius
        else:
            m = _marker(o.kind, i, Marker.CUBE, stamp, (*rgb, 1.0))
            m.scale.x, m.scale.y = o.length, o.width
            m.pose.orientation = quaternion(o.yaw)
        m.scale.z = 1.0
        m.pose.position.x, m.pose.position.y, m.pose.position.z = o.x, o.y, 0.5
        out.markers.append(m)
    xmin, ymin, xmax, ymax = scenario.bounds
    room = _marker("room", 0, Marker.LINE_STRIP, stamp, (0.1, 0.1, 0.1, 1.0))
    room.scale.x = 0.1
    room.points = [Point(x=float(x), y=float(y), z=0.0) for x, y in
                   ((xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax), (xmin, ymin))]
    out.markers.append(room)
    return out


def dynamic_markers(people: Sequence[tuple[float, float, float]], goal: Sequence[float],
                    path: Sequence[tuple[float, float]], stamp: Time) -> MarkerArray:
    """Walking people, the goal and the driven path of the current episode."""
    out = MarkerArray()
    for i, (x, y, r) in enumerate(people):
        m = _marker("people", i, Marker.CYLINDER, stamp, (0.95, 0.45, 0.1, 1.0))
        m.scale.x = m.scale.y = 2.0 * r
        m.scale.z = 1.7
        m.pose.position.x, m.pose.position.y, m.pose.position.z = x, y, 0.85
        out.markers.append(m)
    g = _marker("goal", 0, Marker.SPHERE, stamp, (0.1, 0.8, 0.2, 0.9))
    g.scale.x = g.scale.y = g.scale.z = 0.6
    g.pose.position.x, g.pose.position.y = float(goal[0]), float(goal[1])
    out.markers.append(g)
    p = _marker("path", 0, Marker.LINE_STRIP, stamp, (0.1, 0.3, 0.9, 1.0))
    p.scale.x = 0.05
    p.points = [Point(x=x, y=y, z=0.02) for x, y in path]
    if len(p.points) < 2:  # a line strip needs two points
        p.action = Marker.DELETE
    out.markers.append(p)
    return out
