"""Grid search for a collision-free path (used to certify generated maps and the curriculum).

The occupancy grid marks a cell free when its centre is at least ``inflation`` from every
static obstacle and wall; with ``inflation`` >= the footprint's circumradius a path through free
cells is collision-free for the footprint in any orientation. Search: breadth-first over the
8-connected grid (numpy wavefront: each sweep grows the reached set by one cell).
"""

from __future__ import annotations

import numpy as np

from sesn.world.robot import CIRCUMRADIUS
from sesn.world.scenario import Scenario

DEFAULT_INFLATION = CIRCUMRADIUS + 0.05
"""Clearance required along certified paths: circumradius plus 5 cm margin, metres."""


def free_grid(scenario: Scenario, resolution: float = 0.1,
              inflation: float = DEFAULT_INFLATION) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Boolean grid (ny, nx) of free cells and the cell-centre coordinates xs (nx,), ys (ny,)."""
    x0, y0, x1, y1 = scenario.bounds
    xs = np.arange(x0 + resolution / 2, x1, resolution)
    ys = np.arange(y0 + resolution / 2, y1, resolution)
    gx, gy = np.meshgrid(xs, ys)
    return scenario.static_clearance(gx, gy) >= inflation, xs, ys


def _cell(xs: np.ndarray, ys: np.ndarray, p: tuple[float, ...]) -> tuple[int, int]:
    return int(np.abs(ys - p[1]).argmin()), int(np.abs(xs - p[0]).argmin())


def path_exists(scenario: Scenario, start: tuple[float, ...], goal: tuple[float, ...],
                resolution: float = 0.1, inflation: float = DEFAULT_INFLATION) -> bool:
    """True when an 8-connected chain of free cells joins the cells of start and goal."""
    return path_cost(scenario, start, goal, resolution, inflation) is not None


def path_cost(scenario: Scenario, start: tuple[float, ...], goal: tuple[float, ...],
              resolution: float = 0.1, inflation: float = DEFAULT_INFLATION) -> int | None:
    """Number of wavefront sweeps (8-connected grid steps) from start to goal, None if cut off."""
    free, xs, ys = free_grid(scenario, resolution, inflation)
    si, sj = _cell(xs, ys, start)
    gi, gj = _cell(xs, ys, goal)
    if not (free[si, sj] and free[gi, gj]):
        return None
    reached = np.zeros_like(free)
    reached[si, sj] = True
    frontier = reached.copy()
    sweeps = 0
    while frontier.any():
        if reached[gi, gj]:
            return sweeps
        grown = frontier.copy()
        grown[1:, :] |= frontier[:-1, :]
        grown[:-1, :] |= frontier[1:, :]
        g2 = grown.copy()
        g2[:, 1:] |= grown[:, :-1]
        g2[:, :-1] |= grown[:, 1:]
        frontier = g2 & free & ~reached
        reached |= frontier
        sweeps += 1
    return sweeps if reached[gi, gj] else None
