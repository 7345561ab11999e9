"""Automatic curriculum learning (ACL, Sec. 4.4 and Algorithm 1 of the paper).

The robot always starts at the start corner. Training begins with the goal ``p_s`` near it.
After 8 successes in the last 10 episodes on the current goal g: if g is within 10 m of the final
target p_t, the goal becomes p_t; otherwise K candidates are drawn by eq. 21, the current policy is
tested M times on each candidate and on g, the performance vectors eta = [success rate, mean
path length, mean time, mean curvature] are min-max normalised over the K + 1 points (eq. 23), a
candidate's difficulty is the Euclidean distance of its normalised vector to g's (eq. 24), the
difficulties are clustered by k-means into 3 clusters, and the next goal is the candidate nearest
the centre of the middle cluster.

Interpretations (also in docs/learning.md): eta's path length, time and curvature are means over
all M test episodes (failed ones included, so a goal the policy never reaches still has a
vector); a metric that is equal on all K + 1 points normalises to 0; when the difficulties have
fewer distinct values than clusters, the distinct values are the clusters and the middle one is
the lower middle ((n - 1) // 2 in ascending order, the easier of two); when no valid candidate
can be drawn the goal stays and the success history restarts. The optional stall guard
(``max_stage_episodes``, off by default and in paper.yaml) is our addition: a goal the policy
cannot learn within that many episodes is abandoned and the selection is run again from the
previous goal. So is ``replay_visited``: once the final target is the goal, the training
episodes keep visiting the earlier stages' goals too, instead of only the final one.

The functions are pure; ``Curriculum`` holds the state (goal, stage, outcome history) and is used
by the in-process trainer and by the ROS curriculum node alike.
"""

from __future__ import annotations

import math
import warnings
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np


class EpisodeLike(Protocol):
    """What the curriculum reads of an episode (sesn.metrics.EpisodeMetrics has it)."""

    outcome: str
    path_length: float
    time: float
    avg_curvature: float


@dataclass
class CurriculumConfig:
    """Parameters of the automatic curriculum (Sec. 4.4)."""

    window: int = 10
    """Number of most recent episodes on the current goal that the trigger looks at."""
    successes: int = 8
    """Successes within the window that trigger the next stage (paper: 8 of 10)."""
    final_radius: float = 10.0
    """When the current goal is this close to the final target (m), train on the final target."""
    candidates: int = 10
    """K, candidate goals per stage (the paper does not give K)."""
    tests: int = 3
    """M, test rollouts of the current policy per candidate and on the current goal."""
    d_min: float = 5.0
    """Smallest step from the current goal to a candidate (m, eq. 21)."""
    d_max: float = 10.0
    """Largest step from the current goal to a candidate (m, eq. 21)."""
    theta_max: float = math.pi / 4
    """Largest deviation of a candidate's bearing from the bearing to the final target (rad)."""
    clearance: float = 0.6
    """A candidate must be at least this far from every obstacle (m)."""
    clusters: int = 3
    """k-means clusters of the difficulties (easy, moderate, hard)."""
    initial_goal_distance: float = 5.0
    """p_s: the first goal lies this far from the start towards the final target (m)."""
    max_draws: int = 200
    """Draws of eq. 21 per stage before giving up on finding K valid candidates."""
    replay_visited: bool = False
    """After the final target is reached, draw each training episode's goal uniformly from all
    goals of the curriculum so far, the final one included (not in the paper; False = off)."""
    replay_fraction: float = 0.0
    """Before the final target is reached, this fraction of training episodes draws its goal
    from the earlier stages' goals instead of the current one (not in the paper; 0 = off)."""
    max_stage_episodes: int = 0
    """Stall guard (not in the paper; 0 = off): after this many episodes on one goal without
    the trigger, go back to the previous goal and select again from there."""


# ---------------------------------------------------------------- pure functions of the paper


def should_advance(history: Sequence[bool], window: int = 10, successes: int = 8) -> bool:
    """True when at least ``successes`` of the last ``window`` outcomes are successes."""
    if len(history) < window:
        return False
    return sum(bool(x) for x in list(history)[-window:]) >= successes


def near_final(goal: Sequence[float], final: Sequence[float], radius: float = 10.0) -> bool:
    """Algorithm 1, line 9: ||g - p_t|| <= 10 m."""
    return math.dist(goal, final) <= radius


def generate_candidates(
    current: Sequence[float],
    final: Sequence[float],
    k: int,
    rng: np.random.Generator,
    is_valid: Callable[[float, float], bool],
    d_range: tuple[float, float] = (5.0, 10.0),
    theta_max: float = math.pi / 4,
    max_draws: int = 200,
) -> np.ndarray:
    """Up to ``k`` valid candidates (n, 2) by eq. 21; fewer (maybe 0) if draws run out."""
    xc, yc = float(current[0]), float(current[1])
    bearing = math.atan2(float(final[1]) - yc, float(final[0]) - xc)
    found: list[tuple[float, float]] = []
    for _ in range(max_draws):
        if len(found) == k:
            break
        d = rng.uniform(*d_range)
        theta = rng.uniform(-theta_max, theta_max)
        # eq. 21
        x, y = xc + d * math.cos(bearing + theta), yc + d * math.sin(bearing + theta)
        if is_valid(x, y):
            found.append((x, y))
    return np.array(found, dtype=np.float64).reshape(-1, 2)


def performance_vector(episodes: Sequence[EpisodeLike]) -> np.ndarray:
    """eta = [success rate, mean path length, mean time, mean curvature] over the test episodes."""
    if not episodes:
        raise ValueError("performance_vector needs at least one test episode")
    return np.array(
        [
            np.mean([e.outcome == "success" for e in episodes]),
            np.mean([e.path_length for e in episodes]),
            np.mean([e.time for e in episodes]),
            np.mean([e.avg_curvature for e in episodes]),
        ],
        dtype=np.float64,
    )


def normalise_min_max(eta: np.ndarray) -> np.ndarray:
    """eq. 23: each column scaled to [0, 1] over the rows; a constant column becomes 0."""
    eta = np.asarray(eta, dtype=np.float64)
    lo, hi = eta.min(axis=0), eta.max(axis=0)
    span = hi - lo
    out = np.zeros_like(eta)
    ok = span > 1e-12
    out[:, ok] = (eta[:, ok] - lo[ok]) / span[ok]
    return out


def difficulties(eta_norm: np.ndarray) -> np.ndarray:
    """eq. 24: distance of each candidate's row (1..K) to the current goal's row 0."""
    eta_norm = np.asarray(eta_norm, dtype=np.float64)
    return np.linalg.norm(eta_norm[1:] - eta_norm[0], axis=1)


def select_moderate(diff: np.ndarray, clusters: int = 3, seed: int = 0) -> int | None:
    """Index of the candidate nearest the centre of the middle k-means cluster (None if empty)."""
    diff = np.asarray(diff, dtype=np.float64).reshape(-1)
    if diff.size == 0:
        return None
    distinct = np.unique(diff)
    if distinct.size <= clusters:
        centres = distinct  # each distinct value is its own cluster, already ascending
        labels = np.searchsorted(distinct, diff)
    else:
        from sklearn.cluster import KMeans

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            km = KMeans(n_clusters=clusters, n_init=10, random_state=seed).fit(diff[:, None])
        order = np.argsort(km.cluster_centers_[:, 0])
        centres = km.cluster_centers_[order, 0]
        rank = np.empty_like(order)
        rank[order] = np.arange(order.size)
        labels = rank[km.labels_]
    middle = (len(centres) - 1) // 2
    members = np.flatnonzero(labels == middle)
    return int(members[np.argmin(np.abs(diff[members] - centres[middle]))])


def initial_goal(
    start: Sequence[float],
    final: Sequence[float],
    distance: float,
    is_valid: Callable[[float, float], bool],
) -> tuple[float, float]:
    """p_s: the first free point on the line start -> final at ``distance`` m (or closer)."""
    sx, sy = float(start[0]), float(start[1])
    bearing = math.atan2(float(final[1]) - sy, float(final[0]) - sx)
    for d in np.linspace(distance, 1.0, 17):
        x, y = sx + d * math.cos(bearing), sy + d * math.sin(bearing)
        if is_valid(x, y):
            return (x, y)
    raise ValueError(f"no free initial goal on the line from {start} towards {final}")


# ---------------------------------------------------------------- state


TestFn = Callable[[np.ndarray], Sequence[Sequence[EpisodeLike]]]
"""goals (n, 2) -> for each goal the list of its M test episodes with the current policy."""


class Curriculum:
    """The ACL state machine: current goal, stage, outcome history (see module docstring)."""

    def __init__(
        self,
        start: Sequence[float],
        final: Sequence[float],
        is_valid: Callable[[float, float], bool],
        cfg: CurriculumConfig | None = None,
        seed: int = 0,
    ) -> None:
        self.cfg = cfg or CurriculumConfig()
        self.start = (float(start[0]), float(start[1]))
        self.final = (float(final[0]), float(final[1]))
        self.is_valid = is_valid
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.goal = initial_goal(self.start, self.final, self.cfg.initial_goal_distance, is_valid)
        self.stage = 0
        self.history: deque[bool] = deque(maxlen=self.cfg.window)
        self.previous_goal = self.goal
        self.stage_episodes = 0
        self.visited: list[tuple[float, float]] = [self.goal]
        self.last_selection: dict[str, Any] = {}

    @classmethod
    def from_scenario(cls, scenario: Any, cfg: CurriculumConfig | None = None, seed: int = 0):
        """A curriculum from the scenario's start corner to its goal (the far corner)."""
        cfg = cfg or CurriculumConfig()
        xmin, ymin, xmax, ymax = scenario.bounds
        margin = cfg.clearance

        def is_valid(x: float, y: float) -> bool:
            inside = xmin + margin <= x <= xmax - margin and ymin + margin <= y <= ymax - margin
            return inside and bool(scenario.free_point(x, y, cfg.clearance))

        return cls(scenario.start[:2], scenario.goal, is_valid, cfg, seed)

    @property
    def at_final(self) -> bool:
        """Whether the current goal is the final target."""
        return self.goal == self.final

    @property
    def ready(self) -> bool:
        """Whether the last outcomes trigger the next stage (8 of the last 10 successful)."""
        return should_advance(self.history, self.cfg.window, self.cfg.successes)

    def observe(self, outcome: str, goal: Sequence[float] | None = None) -> bool:
        """Record a training episode's outcome; episodes run for another goal are ignored.

        Returns ``ready``.
        """
        if goal is not None and math.dist(goal, self.goal) > 1e-6:
            return self.ready
        self.history.append(outcome == "success")
        self.stage_episodes += 1
        return self.ready

    def episode_goal(self, rng: np.random.Generator) -> tuple[float, float]:
        """The goal of the next training episode: the current goal; with ``replay_visited``
        after the final target was reached, a uniform draw from the visited goals; before it,
        with probability ``replay_fraction``, a uniform draw from the earlier goals."""
        if self.cfg.replay_visited and self.at_final and len(self.visited) > 1:
            return self.visited[int(rng.integers(len(self.visited)))]
        earlier = self.visited[:-1]
        if self.cfg.replay_fraction > 0 and earlier and rng.random() < self.cfg.replay_fraction:
            return earlier[int(rng.integers(len(earlier)))]
        return self.goal

    @property
    def stalled(self) -> bool:
        """Whether the stall guard says to give up the current goal (see max_stage_episodes)."""
        limit = self.cfg.max_stage_episodes
        return (limit > 0 and self.stage_episodes >= limit and not self.ready
                and not self.at_final and self.goal != self.previous_goal)

    def reselect(self, test_fn: TestFn) -> tuple[float, float]:
        """Stall guard: return to the previous goal and run the selection again from there."""
        self.goal = self.previous_goal
        goal = self.next_goal(test_fn)
        self.last_selection["rule"] = f"stalled, reselected: {self.last_selection.get('rule')}"
        return goal

    def next_goal(self, test_fn: TestFn) -> tuple[float, float]:
        """Advance one stage (Algorithm 1, lines 8-24) and return the new current goal."""
        cfg = self.cfg
        self.history.clear()
        self.stage_episodes = 0
        if self.at_final:
            self.last_selection = {"rule": "final target reached; goal unchanged"}
            return self.goal
        if near_final(self.goal, self.final, cfg.final_radius):
            self.previous_goal = self.goal
            self.goal = self.final
            self.visited.append(self.goal)
            self.stage += 1
            self.last_selection = {"rule": "within final_radius: final target"}
            return self.goal
        cands = generate_candidates(
            self.goal, self.final, cfg.candidates, self.rng, self.is_valid,
            (cfg.d_min, cfg.d_max), cfg.theta_max, cfg.max_draws,
        )
        if len(cands) == 0:
            self.last_selection = {"rule": "no valid candidate; goal unchanged"}
            return self.goal
        goals = np.vstack([np.array(self.goal)[None], cands])
        results = test_fn(goals)
        if len(results) != len(goals):
            raise ValueError(f"test_fn returned {len(results)} results for {len(goals)} goals")
        eta = np.stack([performance_vector(r) for r in results])
        diff = difficulties(normalise_min_max(eta))
        pick = select_moderate(diff, cfg.clusters, seed=int(self.rng.integers(1 << 31)))
        assert pick is not None  # cands is not empty
        self.previous_goal = self.goal
        self.goal = (float(cands[pick, 0]), float(cands[pick, 1]))
        self.visited.append(self.goal)
        self.stage += 1
        self.last_selection = {
            "rule": "k-means middle cluster",
            "candidates": cands.tolist(),
            "eta": eta.tolist(),
            "difficulty": diff.tolist(),
            "pick": pick,
        }
        return self.goal

    def state_dict(self) -> dict[str, Any]:
        """Plain-value state (for checkpoints)."""
        return {
            "goal": list(self.goal),
            "stage": self.stage,
            "history": list(self.history),
            "previous_goal": list(self.previous_goal),
            "stage_episodes": self.stage_episodes,
            "visited": [list(g) for g in self.visited],
            "rng": self.rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.goal = (float(state["goal"][0]), float(state["goal"][1]))
        self.stage = int(state["stage"])
        self.history = deque((bool(x) for x in state["history"]), maxlen=self.cfg.window)
        self.rng.bit_generator.state = state["rng"]
        prev = state.get("previous_goal", state["goal"])
        self.previous_goal = (float(prev[0]), float(prev[1]))
        self.stage_episodes = int(state.get("stage_episodes", 0))
        self.visited = [(float(g[0]), float(g[1])) for g in state.get("visited", [self.goal])]


class ReachCurriculum:
    """The automatic curriculum for a family of worlds (our addition, not Algorithm 1).

    With a fresh world every episode there is no one final target to walk towards, so the
    curriculum keeps the task of moderate difficulty through the straight-line reach between
    start and goal: it starts at ``initial_goal_distance``; after ``successes`` of the last
    ``window`` episodes succeeded it grows by ``d_min`` (the tasks became easy), and when fewer
    than ``window - successes`` succeeded it shrinks by ``d_min`` (too hard), never below the
    initial reach. Beyond ``reach_limit`` it is unlimited (any joined pair of the world).
    """

    reach_limit = 40.0
    """Reach (m) beyond which goals are drawn anywhere in the world."""

    def __init__(self, cfg: CurriculumConfig | None = None) -> None:
        self.cfg = cfg or CurriculumConfig()
        self.reach = float(self.cfg.initial_goal_distance)
        self.stage = 0
        self.history: deque[bool] = deque(maxlen=self.cfg.window)

    @property
    def unlimited(self) -> bool:
        """Whether goals are drawn anywhere in the world."""
        return self.reach > self.reach_limit

    @property
    def max_distance(self) -> float:
        """The largest start-goal distance of the next episodes (inf once unlimited)."""
        return math.inf if self.unlimited else self.reach

    def observe(self, outcome: str) -> str | None:
        """Record an episode's outcome; returns "grow" or "shrink" when the reach changed."""
        cfg = self.cfg
        self.history.append(outcome == "success")
        if len(self.history) < cfg.window:
            return None
        wins = sum(self.history)
        if wins >= cfg.successes and not self.unlimited:
            self.reach += cfg.d_min
            self.stage += 1
            self.history.clear()
            return "grow"
        if wins < cfg.window - cfg.successes and self.reach > cfg.initial_goal_distance:
            self.reach = max(cfg.initial_goal_distance, self.reach - cfg.d_min)
            self.stage += 1
            self.history.clear()
            return "shrink"
        return None

    def state_dict(self) -> dict[str, Any]:
        """Plain-value state (for checkpoints)."""
        return {"reach": self.reach, "stage": self.stage, "history": list(self.history)}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.reach = float(state["reach"])
        self.stage = int(state["stage"])
        self.history = deque((bool(x) for x in state["history"]), maxlen=self.cfg.window)
