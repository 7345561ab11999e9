"""Shortest collision-free paths on the occupancy grid of ``sesn.world.planning``.

``Reachability`` caches one scenario's free grid and its connected regions, so training can draw
start/goal pairs that are certainly joined; ``shortest_path_length`` is the length (metres) of
the shortest 8-connected grid path for the inflated footprint (Dijkstra, diagonal steps cost
sqrt(2) cells). It is the "certified shortest path" that path-length ratios are measured
against: an upper bound on the true shortest path (the grid path zig-zags by at most ~8 %) that
keeps the footprint's circumradius plus 5 cm from every obstacle.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from sesn.world.planning import DEFAULT_INFLATION, free_grid
from sesn.world.scenario import Scenario

RESOLUTION = 0.1
"""Grid cell size, metres."""
_STEPS = ((0, 1, 1.0), (1, 0, 1.0), (1, 1, math.sqrt(2.0)), (1, -1, math.sqrt(2.0)))


class Reachability:
    """Free grid and connected regions of one scenario (footprint-inflated, 0.1 m cells)."""

    def __init__(self, scenario: Scenario, inflation: float = DEFAULT_INFLATION,
                 resolution: float = RESOLUTION) -> None:
        self.scenario = scenario
        self.resolution = resolution
        self.free, self.xs, self.ys = free_grid(scenario, resolution, inflation)
        structure = np.ones((3, 3), dtype=bool)
        labels, self.regions = ndimage.label(self.free, structure=structure)
        self.labels = labels.astype(np.int16 if self.regions < 2**15 else np.int32)
        gx, gy = np.meshgrid(self.xs, self.ys)
        self.clearance = scenario.static_clearance(gx, gy).astype(np.float32)
        self._graph = None

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """(row, column) of the cell containing (x, y), clipped to the grid."""
        i = int(np.clip(round((y - self.ys[0]) / self.resolution), 0, len(self.ys) - 1))
        j = int(np.clip(round((x - self.xs[0]) / self.resolution), 0, len(self.xs) - 1))
        return i, j

    def region(self, x: float, y: float) -> int:
        """Label of the free region containing (x, y); 0 when the point is not free."""
        i, j = self.cell(x, y)
        return int(self.labels[i, j])

    def joined(self, a: tuple[float, ...], b: tuple[float, ...]) -> bool:
        """True when a and b lie in the same free region (a certified path joins them)."""
        ra = self.region(a[0], a[1])
        return ra != 0 and ra == self.region(b[0], b[1])

    def points(self, min_clearance: float, region: int | None = None) -> np.ndarray:
        """(K, 2) centres of free cells with at least min_clearance (m), optionally one region."""
        mask = self.free & (self.clearance >= min_clearance)
        if region is not None:
            mask &= self.labels == region
        ii, jj = np.nonzero(mask)
        return np.stack([self.xs[jj], self.ys[ii]], axis=1)

    def _edges(self) -> coo_matrix:
        if self._graph is None:
            ny, nx = self.free.shape
            index = np.arange(ny * nx).reshape(ny, nx)
            rows, cols, costs = [], [], []
            for di, dj, cost in _STEPS:  # di >= 0: each undirected edge once
                j0, j1 = max(0, -dj), nx - max(0, dj)
                ok = self.free[:ny - di, j0:j1] & self.free[di:, j0 + dj:j1 + dj]
                rows.append(index[:ny - di, j0:j1][ok])
                cols.append(index[di:, j0 + dj:j1 + dj][ok])
                costs.append(np.full(int(ok.sum()), cost * self.resolution))
            r, c, w = np.concatenate(rows), np.concatenate(cols), np.concatenate(costs)
            self._graph = coo_matrix((w, (r, c)), shape=(ny * nx, ny * nx)).tocsr()
        return self._graph

    def path_lengths(self, source: tuple[float, ...]) -> np.ndarray:
        """Grid (ny, nx) of shortest path lengths (m) from source; inf where not reachable."""
        i, j = self.cell(source[0], source[1])
        nx = self.free.shape[1]
        dist = dijkstra(self._edges(), directed=False, indices=i * nx + j)
        return dist.reshape(self.free.shape)

    def path_length(self, a: tuple[float, ...], b: tuple[float, ...]) -> float:
        """Length (m) of the shortest certified path from a to b; inf when none exists."""
        if not self.joined(a, b):
            return math.inf
        i, j = self.cell(b[0], b[1])
        return float(self.path_lengths(a)[i, j])


def shortest_path_length(scenario: Scenario, start: tuple[float, ...],
                         goal: tuple[float, ...]) -> float:
    """Length (m) of the shortest certified path from start to goal (inf when cut off)."""
    return Reachability(scenario).path_length(start, goal)
