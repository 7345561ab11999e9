"""Message conversions of the curriculum node."""

from __future__ import annotations

from geometry_msgs.msg import Point

from sesn_msgs.msg import EpisodeOutcome

OUTCOMES = {EpisodeOutcome.SUCCESS: "success", EpisodeOutcome.COLLISION: "collision",
            EpisodeOutcome.TIMEOUT: "timeout", EpisodeOutcome.ABORTED: "aborted"}


def outcome_name(msg: EpisodeOutcome) -> str:
    return OUTCOMES.get(msg.status, f"status {msg.status}")


def episode_key(msg: EpisodeOutcome) -> tuple[str, int, int, int]:
    """Identifies one episode of one sim run (seen on /episode and in a NextGoal request)."""
    return (msg.scenario, int(msg.episode), int(msg.header.stamp.sec),
            int(msg.header.stamp.nanosec))


def goal_of(msg: EpisodeOutcome) -> tuple[float, float]:
    return float(msg.goal.x), float(msg.goal.y)


def point(xy: tuple[float, float]) -> Point:
    return Point(x=float(xy[0]), y=float(xy[1]), z=0.0)
