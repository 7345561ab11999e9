"""Multi-objective quality of a set of returns, with the definitions morl-baselines uses.

All objectives are maximised (our vector returns are negative costs: closer to 0 is better).

- ``hypervolume(points, ref)``: volume of the region dominated by ``points`` and dominating the
  reference point ``ref`` (points that do not strictly dominate ``ref`` add nothing). Exact, by
  slicing along the last objective (O(n^2 log n) in 3-D).
- ``expected_utility(front, weights)``: mean over the weight vectors of the best linear utility
  w . v any point of the front reaches.
- ``cardinality(front)``: number of points of the front.
- ``pareto_front(points)``: the non-dominated points (duplicates kept once), which is the front
  the two functions above are applied to.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def _dominates(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.all(a >= b) and np.any(a > b))


def pareto_indices(points: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of ``points`` (n, d), each distinct row once, in input
    order."""
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2:
        raise ValueError(f"points must be (n, d), got shape {pts.shape}")
    keep: list[int] = []
    for i, p in enumerate(pts):
        if any(_dominates(q, p) for q in pts):
            continue
        if any(np.array_equal(pts[j], p) for j in keep):
            continue
        keep.append(i)
    return np.array(keep, dtype=np.int64)


def pareto_front(points: np.ndarray) -> np.ndarray:
    """The non-dominated rows of ``points`` (n, d), each distinct row once, in input order."""
    pts = np.asarray(points, dtype=np.float64)
    return pts[pareto_indices(pts)]


def _hv2d(p: np.ndarray) -> float:
    """Dominated area of positive points (n, 2) above the origin."""
    order = np.argsort(-p[:, 0], kind="stable")
    area, best_y = 0.0, 0.0
    xs = p[order, 0]
    ys = p[order, 1]
    for i in range(len(xs)):
        best_y = max(best_y, ys[i])
        next_x = xs[i + 1] if i + 1 < len(xs) else 0.0
        area += (xs[i] - next_x) * best_y
    return float(area)


def _hv(p: np.ndarray) -> float:
    d = p.shape[1]
    if d == 1:
        return float(p[:, 0].max())
    if d == 2:
        return _hv2d(p)
    order = np.argsort(-p[:, -1], kind="stable")
    p = p[order]
    vol = 0.0
    for i in range(len(p)):
        below = p[i + 1, -1] if i + 1 < len(p) else 0.0
        height = p[i, -1] - below
        if height > 0:
            vol += height * _hv(p[: i + 1, :-1])
    return vol


def hypervolume(points: np.ndarray, ref: np.ndarray) -> float:
    """Hypervolume of ``points`` (n, d) with respect to reference point ``ref`` (d,), maximising."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, len(ref))
    ref = np.asarray(ref, dtype=np.float64)
    pts = pts[np.all(pts > ref, axis=1)]
    if len(pts) == 0:
        return 0.0
    return _hv(pts - ref)


def expected_utility(front: np.ndarray, weights: np.ndarray) -> float:
    """Mean over ``weights`` (m, d) of max over ``front`` (n, d) of w . v."""
    front = np.asarray(front, dtype=np.float64)
    weights = np.asarray(weights, dtype=np.float64)
    if len(front) == 0 or len(weights) == 0:
        raise ValueError("expected_utility needs a non-empty front and weight set")
    return float(np.mean(np.max(weights @ front.T, axis=1)))


def cardinality(front: np.ndarray) -> int:
    """Number of points of the front."""
    return int(len(front))


def front_quality(returns: np.ndarray, weights: np.ndarray, ref: np.ndarray) -> dict[str, Any]:
    """Hypervolume, expected utility and cardinality of the Pareto front of ``returns`` (n, d)
    obtained under ``weights`` (n, d), as ``sesn evaluate --sweep`` reports them."""
    ref = np.asarray(ref, dtype=np.float64)
    front = pareto_front(np.asarray(returns, dtype=np.float64))
    return {"hypervolume": hypervolume(front, ref), "ref_point": ref.tolist(),
            "expected_utility": expected_utility(front, np.asarray(weights, dtype=np.float64)),
            "cardinality": cardinality(front), "preferences": len(weights)}


def simplex_grid(step: float = 0.1, dim: int = 3) -> np.ndarray:
    """All preference vectors on the simplex with components on a grid of ``step``."""
    n = int(round(1.0 / step))
    if not np.isclose(n * step, 1.0):
        raise ValueError(f"step {step} must divide 1")
    out: list[list[float]] = []

    def rec(prefix: list[int], left: int, k: int) -> None:
        if k == 1:
            out.append([*prefix, left])
            return
        for i in range(left + 1):
            rec([*prefix, i], left - i, k - 1)

    rec([], n, dim)
    return np.array(out, dtype=np.float64) / n
