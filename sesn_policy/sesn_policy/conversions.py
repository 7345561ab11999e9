"""Message <-> SI conversions of the policy node (the only module here that knows msg types)."""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from sesn.goals import yaw_from_quaternion
from sesn_msgs.msg import People, Preference
from sesn_policy.controller import Pose2D


def scan_ranges(msg: LaserScan) -> np.ndarray:
    """The ranges as float64, readings at or above the message's ``range_max`` as +inf: no
    return (REP 117; a sensor of shorter range than the policy's must not read as a wall at its
    range_max). Validation is the controller's job."""
    r = np.asarray(msg.ranges, dtype=np.float64)
    top = float(msg.range_max)
    if np.isfinite(top) and top > 0.0:
        r = np.where(r >= top, np.inf, r)
    return r


def odom_pose(msg: Odometry) -> Pose2D:
    q = msg.pose.pose.orientation
    return Pose2D(
        x=msg.pose.pose.position.x,
        y=msg.pose.pose.position.y,
        yaw=yaw_from_quaternion(q.x, q.y, q.z, q.w),
        v=msg.twist.twist.linear.x,
        phi=msg.twist.twist.angular.z,
    )


def people_rows(msg: People) -> np.ndarray:
    """Rows (P, 5) of x, y, vx, vy, radius in the message's frame (validation is the
    controller's job)."""
    return np.array([[p.position.x, p.position.y, p.velocity.x, p.velocity.y, p.radius]
                     for p in msg.people], dtype=np.float64).reshape(-1, 5)


def goal_point(msg: PoseStamped) -> tuple[float, float]:
    """(x, y) in the message's own frame (see ``goal_frame``)."""
    return msg.pose.position.x, msg.pose.position.y


def goal_frame(msg: PoseStamped) -> str:
    return str(msg.header.frame_id)


def preference_vector(msg: Preference) -> list[float]:
    return [float(msg.safety), float(msg.efficiency), float(msg.smoothness)]


def twist(v: float, phi: float) -> Twist:
    msg = Twist()
    msg.linear.x = float(v)
    msg.angular.z = float(phi)
    return msg


def stamp_ns(stamp) -> int:  # builtin_interfaces/Time
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)
