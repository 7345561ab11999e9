"""Means over seeds with their 95 % Student-t confidence interval, and how the report prints
them."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Estimate:
    """A mean over seeds and its 95 % confidence half-width (None with fewer than two seeds)."""

    mean: float | None
    half: float | None
    n: int


def mean_ci(values: Iterable[float | None]) -> Estimate:
    """Mean and Student-t 95 % half-width t(0.975, n-1) s / sqrt(n) of the finite values."""
    x = np.array([v for v in values if v is not None and math.isfinite(v)], dtype=np.float64)
    if len(x) == 0:
        return Estimate(None, None, 0)
    if len(x) == 1:
        return Estimate(float(x[0]), None, 1)
    from scipy.stats import t

    half = float(t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))
    return Estimate(float(x.mean()), half, len(x))


def format_estimate(e: Estimate, digits: int, seeds: int, scale: float = 1.0,
                    unit: str = "") -> str:
    """``mean ± half`` (``-`` when no seed has a value); ``(n=k)`` when only k of the seeds do."""
    if e.mean is None:
        return "-"
    text = f"{e.mean * scale:.{digits}f}"
    if e.half is not None:
        text += f" ± {e.half * scale:.{digits}f}"
    text += unit
    return text + (f" (n={e.n})" if e.n < seeds else "")


def format_scientific(e: Estimate, seeds: int) -> str:
    """format_estimate for large numbers (hypervolumes): 2.146672e+12 ± 3.1e+09."""
    if e.mean is None:
        return "-"
    text = f"{e.mean:.6e}" + (f" ± {e.half:.1e}" if e.half is not None else "")
    return text + (f" (n={e.n})" if e.n < seeds else "")
