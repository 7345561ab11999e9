"""Preference vectors w = [safety, efficiency, smoothness]: validation and sampling.

A preference is valid when it has exactly three finite, non-negative components
that sum to 1 (within ``SUM_TOLERANCE``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

OBJECTIVES = ("safety", "efficiency", "smoothness")
SUM_TOLERANCE = 1e-6
"""Largest |sum(w) - 1| accepted: three float32 components (a /preference message) round by
at most ~2e-7 in their sum, so [0.333, 0.333, 0.333] is refused and [1/3, 1/3, 1/3] in float32
is not."""

PAPER_SAFETY_RANGE = (0.45, 0.55)
PAPER_EFFICIENCY_RANGE = (0.35, 0.45)
DEFAULT_PREFERENCE = (0.55, 0.35, 0.10)
"""The paper's best preference on the difficult map (Table 3)."""
BASELINE_PREFERENCE = (0.5, 0.4, 0.1)
"""The fixed mean preference the single-objective baselines use (Sec. 5.1)."""


class PreferenceError(ValueError):
    """A preference vector that is not a point of the probability simplex."""


def validate_preference(w: Sequence[float] | np.ndarray) -> np.ndarray:
    """Return ``w`` as a float64 array of shape (3,), or raise PreferenceError saying why."""
    try:
        arr = np.asarray(w, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise PreferenceError(f"preference {w!r} is not a vector of numbers") from exc
    if arr.shape != (3,):
        raise PreferenceError(
            f"preference needs 3 components {OBJECTIVES}, got {arr.shape[0]}: {arr.tolist()}"
        )
    if not np.all(np.isfinite(arr)):
        raise PreferenceError(f"preference has a non-finite component: {arr.tolist()}")
    negative = [name for name, x in zip(OBJECTIVES, arr, strict=True) if x < 0.0]
    if negative:
        raise PreferenceError(
            f"preference components must be non-negative; {', '.join(negative)} "
            f"is negative: {arr.tolist()}"
        )
    total = float(arr.sum())
    if abs(total - 1.0) > SUM_TOLERANCE:
        raise PreferenceError(
            f"preference components must sum to 1 (within {SUM_TOLERANCE}), "
            f"they sum to {total:.6g}: {arr.tolist()}"
        )
    return arr


def sample_paper_preference(rng: np.random.Generator) -> np.ndarray:
    """Safety ~ U[0.45, 0.55], efficiency ~ U[0.35, 0.45], smoothness = the rest (Sec. 5.1)."""
    safety = rng.uniform(*PAPER_SAFETY_RANGE)
    efficiency = rng.uniform(*PAPER_EFFICIENCY_RANGE)
    return np.array([safety, efficiency, 1.0 - safety - efficiency])


def sample_simplex_preference(rng: np.random.Generator,
                              concentration: float = 1.0) -> np.ndarray:
    """A point of the 2-simplex from a symmetric Dirichlet: uniform at ``concentration`` 1;
    below 1 the draws crowd towards the edges and corners, where a weight is near 0."""
    return rng.dirichlet(np.full(3, float(concentration)))
