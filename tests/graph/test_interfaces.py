"""First graph tests: real rclpy nodes exchanging the generated sesn_msgs types."""

from __future__ import annotations

import math

import pytest
from geometry_msgs.msg import Point
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message

from sesn.preferences import PreferenceError, validate_preference
from sesn_msgs.msg import EpisodeOutcome, Preference
from sesn_msgs.srv import NextGoal

LATCHED = QoSProfile(
    depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE
)


def preference_msg(safety: float, efficiency: float, smoothness: float) -> Preference:
    return Preference(safety=safety, efficiency=efficiency, smoothness=smoothness)


def test_preference_arrives_intact_at_another_node(ros_graph):
    publisher_node = ros_graph.node("operator")
    listener = ros_graph.node("listener")
    received: list[Preference] = []
    listener.create_subscription(Preference, "/preference", received.append, LATCHED)
    pub = publisher_node.create_publisher(Preference, "/preference", LATCHED)
    sent = preference_msg(0.5, 0.375, 0.125)  # exact in float32, so equality is exact

    assert ros_graph.spin_until(lambda: pub.get_subscription_count() > 0)
    pub.publish(sent)
    assert ros_graph.spin_until(lambda: len(received) == 1)
    assert received[0] == sent


def test_late_subscriber_gets_last_preference_through_transient_local(ros_graph):
    pub = ros_graph.node("operator").create_publisher(Preference, "/preference", LATCHED)
    pub.publish(preference_msg(0.25, 0.625, 0.125))
    pub.publish(preference_msg(0.625, 0.25, 0.125))
    received: list[Preference] = []
    late = ros_graph.node("late_listener")
    late.create_subscription(Preference, "/preference", received.append, LATCHED)

    assert ros_graph.spin_until(lambda: len(received) >= 1)
    assert received[-1] == preference_msg(0.625, 0.25, 0.125)
    assert len(received) == 1  # depth 1: only the last one is kept


def test_next_goal_service_round_trips(ros_graph):
    server = ros_graph.node("curriculum")
    requests: list[NextGoal.Request] = []

    def serve(request: NextGoal.Request, response: NextGoal.Response) -> NextGoal.Response:
        requests.append(request)
        response.success = True
        response.goal = Point(x=request.last_outcome.goal.x + 5.0, y=2.5, z=0.0)
        response.stage = 3
        response.difficulty = 0.42
        response.message = "advanced"
        return response

    server.create_service(NextGoal, "/next_goal", serve)
    client = ros_graph.node("trainer").create_client(NextGoal, "/next_goal")
    assert ros_graph.spin_until(client.service_is_ready)

    request = NextGoal.Request(has_outcome=True)
    request.last_outcome.status = EpisodeOutcome.SUCCESS
    request.last_outcome.goal = Point(x=10.0, y=1.0, z=0.0)
    future = client.call_async(request)
    assert ros_graph.spin_until(future.done)

    response = future.result()
    assert response.success and response.stage == 3 and response.message == "advanced"
    assert (response.goal.x, response.goal.y) == (15.0, 2.5)
    assert response.difficulty == pytest.approx(0.42)
    assert requests[0].last_outcome.status == EpisodeOutcome.SUCCESS


def test_episode_outcome_survives_serialization():
    outcome = EpisodeOutcome(
        status=EpisodeOutcome.COLLISION, episode=7, steps=431, time=43.1, path_length=37.25,
        average_curvature=0.625, goal=Point(x=12.5, y=38.0, z=0.0),
        preference=preference_msg(0.5, 0.375, 0.125), scenario="difficult", seed=1234,
    )
    outcome.header.frame_id = "map"
    outcome.header.stamp.sec = 43
    outcome.vector_return = [-120.5, 310.25, -14.0]

    decoded = deserialize_message(serialize_message(outcome), EpisodeOutcome)

    # compare decoded messages, never raw bytes (CDR padding may be uninitialised)
    assert decoded == outcome
    assert list(decoded.vector_return) == [-120.5, 310.25, -14.0]
    assert {EpisodeOutcome.SUCCESS, EpisodeOutcome.COLLISION, EpisodeOutcome.TIMEOUT,
            EpisodeOutcome.ABORTED} == {0, 1, 2, 3}


def as_vector(msg: Preference) -> list[float]:
    return [msg.safety, msg.efficiency, msg.smoothness]


def test_valid_preference_message_passes_validation():
    w = validate_preference(as_vector(preference_msg(0.55, 0.35, 0.1)))  # float32 rounding
    assert w.sum() == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize(
    ("values", "complaint"),
    [
        ((-0.1, 0.6, 0.5), "safety is negative"),
        ((math.nan, 0.5, 0.5), "non-finite"),
        ((0.5, math.inf, 0.1), "non-finite"),
        ((0.5, 0.5, 0.5), "sum to 1"),
        ((0.1, 0.1, 0.1), "they sum to 0.3"),
    ],
)
def test_malformed_preference_message_is_rejected_with_reason(values, complaint):
    with pytest.raises(PreferenceError, match=complaint):
        validate_preference(as_vector(preference_msg(*values)))


def test_preference_of_wrong_length_is_rejected():
    with pytest.raises(PreferenceError, match="needs 3 components"):
        validate_preference([0.5, 0.5])
