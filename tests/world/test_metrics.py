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
