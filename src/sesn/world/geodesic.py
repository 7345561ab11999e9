"""Shortest collision-free paths on the occupancy grid of ``sesn.world.planning``.

``Reachability`` caches one scenario's free grid and its connected regions, so training can draw
start/goal pairs that are certainly joined; ``shortest_path_length`` is the length (metres) of
the shortest 8-connected grid path for the inflated footprint (Dijkstra, diagonal steps cost
sqrt(2) cells). It is the "certified shortest path" that path-length ratios are measured
against: an upper bound on the true shortest path (the grid path zig-zags by at most ~8 %) that
keeps the footprint's circumradius plus 5 cm from every obstacle.

``GoalDistance`` is a whole field of those lengths to one goal, read with bilinear interpolation
anywhere on the map: the geodesic progress term of the reward (``RewardParams.progress``) uses it
so that driving round a wall towards a doorway counts as progress. ``reachability_of`` keeps one
``Reachability`` per scenario object, so the family's task draws and the env's reward share it.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from sesn.world.planning import DEFAULT_INFLATION, free_grid
from sesn.world.scenario import Scenario

RESOLUTION = 0.1
"""Grid cell size, metres."""
FIELDS_KEPT = 16
"""Goal fields kept over all worlds (``Reachability.goal_distance``), most recent first out last."""
_STEPS = ((0, 1, 1.0), (1, 0, 1.0), (1, 1, math.sqrt(2.0)), (1, -1, math.sqrt(2.0)))


class GoalDistance:
    """Shortest certified path length (m) to one goal from anywhere on the map.

    Cells the footprint cannot occupy (inside the inflation, or cut off from the goal) take the
    value of the nearest reachable cell plus the straight distance to it, so the field is
    finite and continuous wherever the robot centre can be; values in between cell centres are
    bilinear."""

    def __init__(self, values: np.ndarray, x0: float, y0: float, resolution: float) -> None:
        self.values = values
        self.x0, self.y0, self.resolution = x0, y0, resolution

    def __call__(self, x: float, y: float) -> float:
        ny, nx = self.values.shape
        fx = min(max((x - self.x0) / self.resolution, 0.0), nx - 1.0)
        fy = min(max((y - self.y0) / self.resolution, 0.0), ny - 1.0)
        j, i = min(int(fx), nx - 2), min(int(fy), ny - 2)
        tx, ty = fx - j, fy - i
        v = self.values
        top = v[i, j] * (1.0 - tx) + v[i, j + 1] * tx
        bottom = v[i + 1, j] * (1.0 - tx) + v[i + 1, j + 1] * tx
        return float(top * (1.0 - ty) + bottom * ty)

    def at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """The field at many points (arrays of one shape), bilinear like ``__call__``."""
        ny, nx = self.values.shape
        fx = np.clip((np.asarray(x, np.float64) - self.x0) / self.resolution, 0.0, nx - 1.0)
        fy = np.clip((np.asarray(y, np.float64) - self.y0) / self.resolution, 0.0, ny - 1.0)
        j = np.minimum(fx.astype(np.int64), nx - 2)
        i = np.minimum(fy.astype(np.int64), ny - 2)
        tx, ty = fx - j, fy - i
        v = self.values
        top = v[i, j] * (1.0 - tx) + v[i, j + 1] * tx
        bottom = v[i + 1, j] * (1.0 - tx) + v[i + 1, j + 1] * tx
        return top * (1.0 - ty) + bottom * ty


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

    def clearance_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Static clearance (m) of the cells containing many points (arrays of one shape)."""
        i = np.clip(np.rint((np.asarray(y) - self.ys[0]) / self.resolution).astype(np.int64),
                    0, len(self.ys) - 1)
        j = np.clip(np.rint((np.asarray(x) - self.xs[0]) / self.resolution).astype(np.int64),
                    0, len(self.xs) - 1)
        return self.clearance[i, j]

    def region(self, x: float, y: float) -> int:
        """Label of the free region containing (x, y); 0 when the point is not free."""
        i, j = self.cell(x, y)
        return int(self.labels[i, j])

    def joined(self, a: tuple[float, ...], b: tuple[float, ...]) -> bool:
        """True when a and b lie in the same free region (a certified path joins them)."""
        ra = self.region(a[0], a[1])
        return ra != 0 and ra == self.region(b[0], b[1])

    def cells(self, min_clearance: float, region: int | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
        """(rows, columns) of the free cells with at least min_clearance (m), optionally of one
        region."""
        mask = self.free & (self.clearance >= min_clearance)
        if region is not None:
            mask &= self.labels == region
        ii, jj = np.nonzero(mask)
        return ii, jj

    def points(self, min_clearance: float, region: int | None = None) -> np.ndarray:
        """(K, 2) centres of the cells of ``cells`` (same order)."""
        ii, jj = self.cells(min_clearance, region)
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

    def goal_distance(self, goal: tuple[float, ...]) -> GoalDistance:
        """The field of shortest path lengths to ``goal`` (see ``GoalDistance``).

        The edge graph is built for this call and dropped (a pool of worlds keeping theirs
        would hold gigabytes); Dijkstra plus the fill take ~20-60 ms on a 40 x 80 m world. The
        last ``FIELDS_KEPT`` fields of all worlds are kept (keyed by world and goal cell), so a
        task drawn with its field (``sesn.world.layouts.detour_task``) does not pay twice."""
        key = (id(self), *self.cell(goal[0], goal[1]))
        hit = _FIELDS.get(key)
        if hit is not None and hit[0] is self:
            _FIELDS.move_to_end(key)
            return hit[1]
        graph_was_cached = self._graph is not None
        lengths = self.path_lengths(goal)
        if not graph_was_cached:
            self._graph = None
        reached = np.isfinite(lengths)
        if not reached.any():  # the goal cell itself is blocked: fall back to straight lines
            gx, gy = np.meshgrid(self.xs, self.ys)
            lengths = np.hypot(gx - goal[0], gy - goal[1])
        else:
            gap, (ii, jj) = ndimage.distance_transform_edt(~reached, return_indices=True)
            lengths = lengths[ii, jj] + gap * self.resolution
        field = GoalDistance(lengths.astype(np.float64), float(self.xs[0]), float(self.ys[0]),
                             self.resolution)
        if len(_FIELDS) >= FIELDS_KEPT:
            _FIELDS.popitem(last=False)
        _FIELDS[key] = (self, field)
        return field

    def path_length(self, a: tuple[float, ...], b: tuple[float, ...]) -> float:
        """Length (m) of the shortest certified path from a to b; inf when none exists."""
        if not self.joined(a, b):
            return math.inf
        i, j = self.cell(b[0], b[1])
        return float(self.path_lengths(a)[i, j])


_FIELDS: OrderedDict[tuple[int, int, int], tuple[Reachability, GoalDistance]] = OrderedDict()
_CACHE: dict[int, tuple[Scenario, Reachability]] = {}
_CACHE_SIZE = 2048


def reachability_of(scenario: Scenario) -> Reachability:
    """The ``Reachability`` of this scenario object, built on first use and kept (at most
    ``_CACHE_SIZE`` scenarios; the oldest goes first)."""
    hit = _CACHE.get(id(scenario))
    if hit is not None and hit[0] is scenario:
        return hit[1]
    if len(_CACHE) >= _CACHE_SIZE:
        del _CACHE[next(iter(_CACHE))]
    reach = Reachability(scenario)
    _CACHE[id(scenario)] = (scenario, reach)
    return reach


def shortest_path_length(scenario: Scenario, start: tuple[float, ...],
                         goal: tuple[float, ...]) -> float:
    """Length (m) of the shortest certified path from start to goal (inf when cut off)."""
    return Reachability(scenario).path_length(start, goal)
