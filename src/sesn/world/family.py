"""Training worlds drawn from the procedural family, and the seed streams that keep sets apart.

Seeds: world k of the training pool has seed ``TRAINING_STREAM + k``; the validation and test
suites (``sesn.world.suites``) use their own streams, so no suite world is ever trained on.

``WorldFamily.draw(rng, max_distance)`` gives one episode's (scenario, start, goal): a world
picked uniformly from the pool (generated on first use and kept), and either the world's own
task (its characteristic start and goal) or a random start and a goal joined to it, at most
``max_distance`` apart in a straight line (the curriculum's current reach). ``detour_share``
of the random tasks are detour tasks (``sesn.world.layouts.detour_task``: the shortest path at
least ``detour_ratio`` times the straight line, i.e. round a wall through its doorway, round a
shelf row, out of a pocket), within the same reach. ``kind_weights``
makes some kinds more frequent than others (a kind first, by weight, then one of its worlds).
Shipped scenario names (e.g. ``training``) may be listed among the kinds: they join the pool
with random tasks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sesn.world.geodesic import Reachability, reachability_of
from sesn.world.layouts import (
    LAYOUT_KINDS,
    LayoutError,
    detour_task,
    generate_layout,
    random_task,
)
from sesn.world.scenario import SHIPPED, Scenario, load_scenario

TRAINING_STREAM = 10_000_000
"""Seeds of training-pool worlds start here."""
VALIDATION_STREAM = 20_000_000
"""Seeds of validation-suite worlds start here."""
TEST_STREAM = 30_000_000
"""Seeds of test-suite worlds start here."""
STREAM_SIZE = 10_000_000
"""Worlds per stream (pool sizes and suite indices stay below it)."""
DETOUR_RATIO = 1.3
"""A detour task's shortest path is at least this many times its straight line."""
DETOUR_GIVE_UP = 3
"""Detour draws in a row that find none before a world gets random tasks only (open floors)."""


@dataclass
class FamilyWorld:
    """A world of the pool with its reachability grid."""

    scenario: Scenario
    reach: Reachability
    own_task: bool
    """True when the world's start and goal are its kind's characteristic task."""


class WorldFamily:
    """A pool of procedural worlds (see the module docstring)."""

    def __init__(self, kinds: list[str] | tuple[str, ...], pool_size: int,
                 own_task_share: float = 0.3, min_distance: float = 2.0,
                 kind_weights: dict[str, float] | None = None, detour_share: float = 0.0,
                 detour_ratio: float = DETOUR_RATIO) -> None:
        kinds = list(kinds)
        if not kinds:
            raise LayoutError("a world family needs at least one layout kind")
        bad = [k for k in kinds if k not in LAYOUT_KINDS and k not in SHIPPED]
        if bad:
            raise LayoutError(f"unknown layout kind(s) {bad}; known: {', '.join(LAYOUT_KINDS)} "
                              f"or a shipped scenario ({', '.join(SHIPPED)})")
        if not 1 <= pool_size <= STREAM_SIZE:
            raise LayoutError(f"pool_size must be in 1..{STREAM_SIZE}, got {pool_size}")
        if not 0.0 <= own_task_share <= 1.0:
            raise LayoutError(f"own_task_share must be in [0, 1], got {own_task_share}")
        if not 0.0 <= detour_share <= 1.0:
            raise LayoutError(f"detour_share must be in [0, 1], got {detour_share}")
        if not (math.isfinite(detour_ratio) and detour_ratio > 1.0):
            raise LayoutError(f"detour_ratio must be a number > 1, got {detour_ratio}")
        weights = dict(kind_weights or {})
        stray = sorted(set(weights) - set(kinds))
        if stray:
            raise LayoutError(f"layout weights name kind(s) {stray} that are not among the "
                              f"family's kinds {kinds}")
        if any(not (math.isfinite(v) and v >= 0.0) for v in weights.values()):
            raise LayoutError(f"layout weights must be finite and >= 0, got {weights}")
        if pool_size < len(kinds) and weights:
            raise LayoutError(f"layout weights need pool_size >= {len(kinds)} (one world of "
                              f"every kind), got {pool_size}")
        self._kind_p = None
        if weights:
            p = np.array([weights.get(k, 1.0) for k in kinds], dtype=np.float64)
            if p.sum() <= 0.0:
                raise LayoutError(f"layout weights are all zero: {weights}")
            self._kind_p = p / p.sum()
        self.kinds = kinds
        self.pool_size = pool_size
        self.own_task_share = own_task_share
        self.detour_share = detour_share
        self.detour_ratio = detour_ratio
        self._no_detour: dict[int, int] = {}  # world -> detour draws in a row that found none
        self.min_distance = min_distance
        self._worlds: dict[int, FamilyWorld] = {}

    def world(self, k: int) -> FamilyWorld:
        """World k of the pool (kind k mod len(kinds)), generated on first use."""
        if k not in self._worlds:
            kind = self.kinds[k % len(self.kinds)]
            if kind in SHIPPED:
                scn = load_scenario(kind)
            else:
                scn = generate_layout(kind, TRAINING_STREAM + k, name=f"train-{kind}-{k}")
            self._worlds[k] = FamilyWorld(scn, reachability_of(scn), kind not in SHIPPED)
        return self._worlds[k]

    def _pick(self, rng: np.random.Generator) -> int:
        """Index of the pool world of the next episode."""
        if self._kind_p is None:
            return int(rng.integers(self.pool_size))
        n = len(self.kinds)
        kind = int(rng.choice(n, p=self._kind_p))
        of_kind = (self.pool_size - kind + n - 1) // n  # pool indices kind, kind + n, ...
        return kind + n * int(rng.integers(of_kind))

    def draw(self, rng: np.random.Generator, max_distance: float = math.inf
             ) -> tuple[Scenario, tuple[float, float, float], tuple[float, float], bool]:
        """(scenario, start, goal, own_task) of a new episode."""
        while True:
            k = self._pick(rng)
            fw = self.world(k)
            scn = fw.scenario
            if fw.own_task and rng.random() < self.own_task_share \
                    and math.dist(scn.start[:2], scn.goal) <= max_distance:
                start = (scn.start[0], scn.start[1], float(rng.uniform(-math.pi, math.pi)))
                return scn, start, scn.goal, True
            reach_m = max(max_distance, self.min_distance + 1.0)
            task = None
            if self.detour_share > 0.0 and self._no_detour.get(k, 0) < DETOUR_GIVE_UP \
                    and rng.random() < self.detour_share:
                task = detour_task(fw.reach, rng, self.min_distance, reach_m, self.detour_ratio)
                self._no_detour[k] = 0 if task is not None else self._no_detour.get(k, 0) + 1
            if task is None:
                task = random_task(fw.reach, rng, self.min_distance, reach_m)
            if task is not None:
                return scn, task[0], task[1], False
