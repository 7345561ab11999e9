"""Preference validation and sampling (sesn.preferences)."""

from __future__ import annotations

import numpy as np
import pytest

from sesn.preferences import (
    DEFAULT_PREFERENCE,
    PreferenceError,
    sample_paper_preference,
    sample_simplex_preference,
    validate_preference,
)


def test_valid_preferences() -> None:
    np.testing.assert_allclose(validate_preference([0.5, 0.4, 0.1]), [0.5, 0.4, 0.1])
    validate_preference(DEFAULT_PREFERENCE)
    validate_preference(np.array([1.0, 0.0, 0.0], dtype=np.float32))
    validate_preference(np.full(3, 1.0 / 3.0, dtype=np.float32))  # float32 messages round


@pytest.mark.parametrize(("w", "message"), [
    ([0.6, 0.6, -0.2], "smoothness is negative"),
    ([0.5, 0.5, 0.5], "sum to 1"),
    ([0.333, 0.333, 0.333], r"sum to 1 \(within 1e-06\), they sum to 0.999"),
    ([0.5, 0.5], "needs 3 components"),
    ([float("nan"), 0.5, 0.5], "non-finite"),
    ("abc", "not a vector of numbers"),
])
def test_invalid_preferences(w, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(PreferenceError, match=message):
        validate_preference(w)


def test_paper_range_sampling() -> None:
    rng = np.random.default_rng(0)
    ws = np.array([sample_paper_preference(rng) for _ in range(2000)])
    assert ws[:, 0].min() >= 0.45 and ws[:, 0].max() <= 0.55
    assert ws[:, 1].min() >= 0.35 and ws[:, 1].max() <= 0.45
    assert ws[:, 2].min() >= 0.0 - 1e-12 and ws[:, 2].max() <= 0.2 + 1e-12
    np.testing.assert_allclose(ws.sum(axis=1), 1.0)
    assert abs(ws[:, 0].mean() - 0.5) < 0.01 and abs(ws[:, 1].mean() - 0.4) < 0.01


def test_simplex_sampling_is_uniform() -> None:
    rng = np.random.default_rng(1)
    ws = np.array([sample_simplex_preference(rng) for _ in range(6000)])
    assert np.all(ws >= 0)
    np.testing.assert_allclose(ws.sum(axis=1), 1.0)
    # uniform on the simplex: each marginal is Beta(1, 2) with mean 1/3 and P(w_i > 1/2) = 1/4
    np.testing.assert_allclose(ws.mean(axis=0), 1 / 3, atol=0.02)
    np.testing.assert_allclose((ws > 0.5).mean(axis=0), 0.25, atol=0.03)


def test_simplex_concentration_below_one_crowds_the_draws_towards_the_edges() -> None:
    # at 1 the draws are the flat Dirichlet's, the same numbers as before the setting existed
    a, b = np.random.default_rng(3), np.random.default_rng(3)
    np.testing.assert_array_equal(sample_simplex_preference(a, 1.0), b.dirichlet(np.ones(3)))
    rng = np.random.default_rng(4)
    flat = np.array([sample_simplex_preference(rng) for _ in range(4000)])
    edgy = np.array([sample_simplex_preference(rng, 0.3) for _ in range(4000)])
    assert np.all(edgy >= 0) and np.allclose(edgy.sum(axis=1), 1.0)
    # uniform: P(min w_i < 0.05) = 1 - (1 - 3 x 0.05)^2 = 0.28; Dirichlet(0.3): most draws
    near_flat = (flat.min(axis=1) < 0.05).mean()
    near_edgy = (edgy.min(axis=1) < 0.05).mean()
    assert abs(near_flat - 0.2775) < 0.03 and near_edgy > 0.7
    np.testing.assert_allclose(edgy.mean(axis=0), 1 / 3, atol=0.03)  # still symmetric
