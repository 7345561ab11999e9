"""Hypervolume, expected utility, cardinality and the Pareto filter on hand-made fronts."""

from __future__ import annotations

import numpy as np
import pytest

from sesn.mo_metrics import (
    cardinality,
    expected_utility,
    hypervolume,
    pareto_front,
    simplex_grid,
)


def test_hypervolume_of_one_box_and_of_a_union():
    assert hypervolume(np.array([[2.0, 3.0, 4.0]]), np.zeros(3)) == pytest.approx(24.0)
    # two boxes 2x1x1 and 1x2x1 overlap in a 1x1x1 cube: 2 + 2 - 1
    pts = np.array([[2.0, 1.0, 1.0], [1.0, 2.0, 1.0]])
    assert hypervolume(pts, np.zeros(3)) == pytest.approx(3.0)
    # a shifted reference point; a dominated point adds nothing; one not beyond ref neither
    pts = np.array([[1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [-2.0, 5.0, 5.0]])
    assert hypervolume(pts, np.array([-1.0, -1.0, -1.0])) == pytest.approx(8.0)


def test_hypervolume_matches_monte_carlo():
    rng = np.random.default_rng(0)
    pts = rng.uniform(0.0, 1.0, size=(12, 3))
    exact = hypervolume(pts, np.zeros(3))
    samples = rng.uniform(0.0, 1.0, size=(200_000, 3))
    dominated = (samples[:, None, :] <= pts[None, :, :]).all(axis=2).any(axis=1)
    assert exact == pytest.approx(dominated.mean(), abs=0.01)


def test_pareto_front_and_cardinality():
    pts = np.array([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.5, 0.5, 0.0], [1.0, 2.0, 0.0]])
    front = pareto_front(pts)
    assert cardinality(front) == 2
    assert {tuple(p) for p in front} == {(1.0, 2.0, 0.0), (2.0, 1.0, 0.0)}


def test_expected_utility_is_mean_of_best_linear_utility():
    front = np.array([[1.0, 0.0], [0.0, 1.0]])
    weights = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
    assert expected_utility(front, weights) == pytest.approx((1.0 + 0.5 + 1.0) / 3)


def test_simplex_grid():
    grid = simplex_grid(0.1)
    assert grid.shape == (66, 3)
    np.testing.assert_allclose(grid.sum(axis=1), 1.0)
    assert (grid >= 0).all()
