"""Episode metrics and their aggregate."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.metrics import EpisodeMetrics, aggregate, average_curvature, heading_change, path_length


def test_path_length_and_curvature_of_an_arc() -> None:
    radius = 2.0
    t = np.linspace(0.0, math.pi / 2, 201)
    xy = np.column_stack([radius * np.cos(t), radius * np.sin(t)])
    yaw = t + math.pi / 2  # tangent heading
    assert path_length(xy) == pytest.approx(radius * math.pi / 2, rel=1e-4)
    assert average_curvature(xy, yaw) == pytest.approx(1.0 / radius, rel=1e-4)


def test_straight_line_has_zero_curvature_and_wraps() -> None:
    xy = np.column_stack([np.arange(5.0), np.zeros(5)])
    assert average_curvature(xy, np.zeros(5)) == 0.0
    # heading crossing +-pi: 3.1 -> -3.1 is a 0.083 rad turn, not 6.2
    assert heading_change(np.array([3.1, -3.1])) == pytest.approx(2 * math.pi - 6.2)
    assert average_curvature(np.zeros((3, 2)), np.array([0.0, 1.0, 2.0])) == 0.0


def _ep(outcome: str, time: float, length: float, curv: float) -> EpisodeMetrics:
    return EpisodeMetrics(outcome, int(time * 10), time, length, curv, np.zeros(3), (0.0, 0.0),
                          np.array([0.5, 0.4, 0.1]), "test")


def test_aggregate_by_hand() -> None:
    eps = [_ep("success", 50.0, 40.0, 0.5), _ep("success", 60.0, 44.0, 0.7),
           _ep("collision", 5.0, 3.0, 2.0), _ep("timeout", 150.0, 20.0, 1.0)]
    agg = aggregate(eps)
    assert agg["n"] == 4
    assert (agg["sr"], agg["cr"], agg["tr"]) == (0.5, 0.25, 0.25)
    assert agg["at"] == pytest.approx(55.0) and agg["at_std"] == pytest.approx(5.0)
    assert agg["ap"] == pytest.approx(42.0) and agg["ap_std"] == pytest.approx(2.0)
    assert agg["ac"] == pytest.approx(0.6) and agg["ac_std"] == pytest.approx(0.1)


def test_aggregate_without_successes_and_bad_input() -> None:
    agg = aggregate([_ep("collision", 1.0, 1.0, 0.0)])
    assert agg["cr"] == 1.0 and math.isnan(agg["at"])
    with pytest.raises(ValueError):
        aggregate([])
    with pytest.raises(ValueError, match="running"):
        aggregate([_ep("running", 1.0, 1.0, 0.0)])


def test_footprint_gaps_are_exact_for_people_boxes_circles_and_walls() -> None:
    from sesn.world.geometry import pack_box
    from sesn.world.style import HX, HY, footprint_gaps

    pose = np.array([[5.0, 5.0, 0.0], [5.0, 5.0, np.pi / 2]])
    people = np.array([[[6.0, 5.0]], [[6.0, 5.0]]])  # ahead of robot 0, beside robot 1
    radius = np.array([0.25])
    room = np.array([0.0, 0.0, 10.0, 10.0])
    boxes = np.array([pack_box(5.0, 7.0, np.pi / 4, 1.0, 1.0)])  # a diamond above the robots
    circles = np.array([[2.0, 5.0, 0.5]])
    gp, gs, gc = np.zeros(2), np.zeros(2), np.zeros(2)
    footprint_gaps(pose, people, radius, room, boxes, circles, gp, gs, gc)
    assert gp[0] == pytest.approx(1.0 - HX - 0.25)  # facing the person: the front edge
    assert gp[1] == pytest.approx(1.0 - HY - 0.25)  # the person beside: the side edge
    np.testing.assert_allclose(gc, [0.75, 0.75])
    # the diamond's lowest corner is at y = 7 - sqrt(0.5); the footprint's top edge at 5 + HY
    # (first robot) or 5 + HX (second, turned); the circle is 3 m left of the centre
    expect0 = min(7.0 - np.sqrt(0.5) - (5.0 + HY), 3.0 - HX - 0.5)
    expect1 = min(7.0 - np.sqrt(0.5) - (5.0 + HX), 3.0 - HY - 0.5)
    np.testing.assert_allclose(gs, [expect0, expect1], atol=1e-12)
    near_wall = np.array([[0.6, 5.0, 0.0]])
    footprint_gaps(near_wall, np.zeros((1, 0, 2)), np.zeros(0), room, boxes[:0], circles[:0],
                   gp[:1], gs[:1], gc[:1])
    assert gs[0] == pytest.approx(0.6 - HX)
    assert gp[0] == np.inf


def test_style_figures_of_an_episode() -> None:
    from sesn.env import FactoryNavEnv, command_to_action
    from sesn.world.scenario import scenario_from_dict

    scn = scenario_from_dict({
        "name": "zone", "bounds": [0, 0, 10, 10],
        "robot": {"start": [2, 5, 0], "goal": [8, 5], "step_limit": 60},
        "speed_zones": [{"v_max": 0.5, "box": [4, 3, 6, 7]}],
        "people": [{"route": [[8, 8], [8, 9]], "speed": 0.5}]})
    env = FactoryNavEnv(scn, preference=(0.5, 0.4, 0.1))
    env.reset(seed=0)
    v = 0.0
    while True:
        v = min(1.0, v + 0.1)
        _, _, term, trunc, info = env.step(command_to_action(v, 0.0))
        if term or trunc:
            break
    ep = info["episode"]
    assert ep.outcome == "success"
    assert 0.0 < ep.zone_violations < 0.5  # 2 m of the 6 m at up to 1 m/s inside the zone
    assert ep.speed == pytest.approx(ep.path_length / ep.time, rel=1e-6)
    assert ep.jerk == pytest.approx(1.0 / ep.steps, rel=1e-6)  # v rose 0 -> 1 in 0.1 steps
    assert ep.clearance_people > 2.0 and ep.comfort_time == 0.0
    # nearest static thing: the wall behind the start (x = 2, rear edge 0.25 m behind the
    # centre), measured after the first step of 0.01 m
    assert ep.clearance_obstacles == pytest.approx(2.0 + 0.01 - 0.25, abs=1e-6)
    m = aggregate([ep, ep])
    assert m["speed"] == pytest.approx(ep.speed) and m["speed_std"] == 0.0
