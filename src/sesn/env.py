"""Gymnasium environments: ``FactoryNavEnv`` (one world) and ``VectorFactoryNav`` (N worlds).

Both run on ``_NavBatch``, which turns a ``sesn.world.sim.BatchWorld`` into episodes:
observations, the vector reward, outcomes and per-episode metrics.

The action, reward and episode-end spec is the docstring of ``FactoryNavEnv``; the observation
is ``sesn.observation``'s (layout, normalisation, bounds), whose names this module re-exports
(``OBS_DIM``, ``SCAN``, ``SCAN_DIFF``, ``GOAL``, ``VEL``, ``GOAL_VEL``, ``PREF``, ``HISTORY``,
``PEOPLE``, ``GOAL_DIST_SCALE``, ``observation_space``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from sesn.metrics import EpisodeMetrics
from sesn.observation import (  # noqa: F401  (the layout is re-exported from sesn.env)
    GOAL,
    GOAL_DIST_SCALE,
    GOAL_VEL,
    HISTORY,
    HISTORY_LAGS,
    OBS_DIM,
    PEOPLE,
    PREF,
    SCAN,
    SCAN_DIFF,
    VEL,
    history_features,
    observation_space,
)
from sesn.preferences import sample_paper_preference, validate_preference
from sesn.reward import RewardParams, params_array, scalarise
from sesn.world.geodesic import GoalDistance, reachability_of
from sesn.world.lidar import N_BEAMS, apply_noise
from sesn.world.robot import DT, PHI_MAX, V_MAX
from sesn.world.scenario import Scenario, load_scenario
from sesn.world.sim import BatchWorld, WorldOptions
from sesn.world.stepper import (
    COLLISION,
    STATUS_NAMES,
    SUCCESS,
    TIMEOUT,
    observe_row,
    people_rows,
    post_step,
)
from sesn.world.style import footprint_gaps

GOAL_RADIUS = 0.5
"""Arrival: the goal is within this distance of the robot centre, metres."""
TIME_LIMIT_MARGIN = 100
"""Steps added to a task-scaled step limit (``time_limit``): turning round and starting."""

PreferenceSampler = Callable[[np.random.Generator], np.ndarray]


def action_to_command(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Map actions in [-1, 1]^2 (last axis) to (v, phi); values outside are clipped."""
    a = np.clip(np.asarray(a, dtype=np.float64), -1.0, 1.0)
    return (a[..., 0] + 1.0) * 0.5 * V_MAX, a[..., 1] * PHI_MAX


def command_to_action(v: np.ndarray | float, phi: np.ndarray | float) -> np.ndarray:
    """Inverse of action_to_command: (v, phi) -> actions (..., 2) float32."""
    a0 = 2.0 * np.asarray(v, dtype=np.float64) / V_MAX - 1.0
    a1 = np.asarray(phi, dtype=np.float64) / PHI_MAX
    return np.stack(np.broadcast_arrays(a0, a1), axis=-1).astype(np.float32)


def action_space() -> gym.spaces.Box:
    """The Box of one action, [-1, 1]^2."""
    return gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


class _NavBatch:
    """Episodes over a BatchWorld: resets, observations, rewards, outcomes, metrics."""

    def __init__(self, scenario: Scenario, n: int, reward_params: RewardParams,
                 world_options: WorldOptions, lidar_noise_std: float, lidar_dropout: float,
                 goal_radius: float, record_trajectory: bool, time_limit: float = 0.0) -> None:
        if lidar_noise_std < 0 or not 0 <= lidar_dropout < 1:
            raise ValueError("lidar_noise_std must be >= 0 and lidar_dropout in [0, 1)")
        if not (math.isfinite(time_limit) and time_limit >= 0.0):
            raise ValueError(f"time_limit must be a finite number >= 0, got {time_limit!r}")
        self.scenario = scenario
        self.n = n
        self.world = BatchWorld(scenario, n, world_options)
        self.params = reward_params
        self.noise_std = lidar_noise_std
        self.dropout = lidar_dropout
        self.goal_radius = goal_radius
        self.max_range = world_options.lidar_range
        self.record = record_trajectory
        self.goal = np.tile(np.array(scenario.goal, dtype=np.float64), (n, 1))
        self.pref = np.tile(np.array([0.5, 0.4, 0.1]), (n, 1))
        self.obs_scan = np.full((n, N_BEAMS), self.max_range)
        self.dist = np.zeros(n)
        self.steps = np.zeros(n, dtype=np.int64)
        self.time_limit = time_limit
        self.step_limit = np.full(n, scenario.step_limit, dtype=np.int64)
        self.path = np.zeros(n)
        self.turn = np.zeros(n)
        self.vret = np.zeros((n, 3))
        self.seeds: list[int | None] = [None] * n
        self.rngs: list[np.random.Generator] = [np.random.default_rng(0) for _ in range(n)]
        self.traj = np.zeros((n, scenario.step_limit + 1, 2))
        self._rp = params_array(reward_params)
        self._people_comfort = reward_params.comfort == "people"
        self._comfort = np.full(n, np.nan)
        # r_g's distance: NaN (the straight line) unless RewardParams.progress is geodesic
        self._geodesic = reward_params.progress == "geodesic"
        self._goal_fields: list[GoalDistance | None] = [None] * n
        self._progress = np.full(n, np.nan)
        self.d_s = reward_params.d_s
        # driving-style accumulators (sesn.metrics.STYLE_KEYS)
        self.min_people = np.full(n, np.inf)
        self.min_static = np.full(n, np.inf)
        self.comfort_steps = np.zeros(n)
        self.speed_sum = np.zeros(n)
        self.zone_steps = np.zeros(n)
        self.jerk_sum = np.zeros(n)
        self._gap_people = np.zeros(n)
        self._gap_static = np.zeros(n)
        self._gap_centre = np.zeros(n)
        self._all = np.arange(n)
        self._status = np.zeros(n, dtype=np.int8)
        self._obs_buf = np.zeros((n, OBS_DIM), dtype=np.float32)
        self._lags = np.asarray(HISTORY_LAGS, dtype=np.int64)

    def check_goal(self, goal: tuple[float, float] | np.ndarray) -> np.ndarray:
        g = np.asarray(goal, dtype=np.float64).reshape(-1)
        x0, y0, x1, y1 = self.scenario.bounds
        if g.shape != (2,) or not np.all(np.isfinite(g)):
            raise ValueError(f"goal must be two finite numbers (x, y), got {goal!r}")
        if not (x0 <= g[0] <= x1 and y0 <= g[1] <= y1):
            raise ValueError(f"goal {g.tolist()} is outside the map bounds "
                             f"{list(self.scenario.bounds)} of scenario {self.scenario.name!r}")
        return g

    def check_start(self, start: tuple[float, float, float] | np.ndarray) -> np.ndarray:
        s = np.asarray(start, dtype=np.float64).reshape(-1)
        if s.shape != (3,) or not np.all(np.isfinite(s)):
            raise ValueError(f"start must be three finite numbers (x, y, yaw), got {start!r}")
        if not self.scenario.free_point(s[0], s[1]):
            raise ValueError(f"start {s.tolist()} is outside the map or inside/too close to an "
                             f"obstacle of scenario {self.scenario.name!r}")
        return s

    def reset(self, idx: list[int], rngs: list[np.random.Generator], seeds: Sequence[int | None],
              goals: list[np.ndarray], starts: list[np.ndarray],
              prefs: list[np.ndarray]) -> None:
        """Start new episodes in worlds idx (the rngs then drive their people and noise)."""
        for k, w in enumerate(idx):
            self.goal[w] = goals[k]
            self.pref[w] = prefs[k]
            self.rngs[w] = rngs[k]
            self.seeds[w] = seeds[k]
        self.world.reset_worlds(idx, rngs, [tuple(s) for s in starts])
        ia = np.asarray(idx, dtype=np.int64)
        self.steps[ia] = 0
        for acc, start in ((self.min_people, np.inf), (self.min_static, np.inf),
                           (self.comfort_steps, 0.0), (self.speed_sum, 0.0),
                           (self.zone_steps, 0.0), (self.jerk_sum, 0.0)):
            acc[ia] = start
        self.path[ia] = 0.0
        self.turn[ia] = 0.0
        self.vret[ia] = 0.0
        self.retarget(ia)
        self._limit_steps(ia)
        self.traj[ia, 0] = self.world.pose[ia, :2]
        self.obs_scan[ia] = self._observed(ia)

    def retarget(self, idx: np.ndarray) -> None:
        """After the goals of worlds idx changed: their distance to the goal as r_g measures it
        (and, for geodesic progress, the path-length field to the new goal)."""
        ia = np.asarray(idx, dtype=np.int64)
        pose = self.world.pose
        if not self._geodesic:
            self.dist[ia] = np.hypot(self.goal[ia, 0] - pose[ia, 0], self.goal[ia, 1] - pose[ia, 1])
            for w in ia:
                self._goal_fields[w] = None  # built on demand by goal_field
            return
        reach = reachability_of(self.scenario)
        for w in ia:
            field = reach.goal_distance(tuple(self.goal[w]))
            self._goal_fields[w] = field
            self.dist[w] = field(pose[w, 0], pose[w, 1])

    def goal_field(self, row: int) -> GoalDistance:
        """The field of shortest path lengths to world row's goal (built on first use when
        r_g measures straight lines)."""
        field = self._goal_fields[row]
        if field is None:
            field = reachability_of(self.scenario).goal_distance(tuple(self.goal[row]))
            self._goal_fields[row] = field
        return field

    def _limit_steps(self, idx: np.ndarray) -> None:
        """Step limits of new episodes: the scenario's, or with ``time_limit`` > 0 that many
        times the steps of driving the start-goal distance (the one r_g measures) at full
        speed, plus ``TIME_LIMIT_MARGIN``, never above the scenario's."""
        if self.time_limit <= 0.0:
            return
        needed = self.dist[idx] / (V_MAX * DT)
        limit = np.ceil(self.time_limit * needed) + TIME_LIMIT_MARGIN
        self.step_limit[idx] = np.minimum(limit, self.scenario.step_limit).astype(np.int64)

    def _progress_distances(self) -> np.ndarray:
        if self._geodesic:
            pose = self.world.pose
            for w, field in enumerate(self._goal_fields):
                self._progress[w] = field(pose[w, 0], pose[w, 1]) if field else np.nan
        return self._progress

    def _observed(self, idx: np.ndarray) -> np.ndarray:
        ranges = self.world.scans[idx]
        if self.noise_std == 0.0 and self.dropout == 0.0:
            return ranges.copy()  # the world overwrites its scans in place at the next step
        return np.stack([apply_noise(ranges[k], self.rngs[w], self.noise_std, self.dropout,
                                     self.max_range) for k, w in enumerate(idx)])

    def first_observation(self, idx: np.ndarray) -> np.ndarray:
        """Observations (len(idx), OBS_DIM) of worlds just reset (SCAN_DIFF is zero)."""
        for w in idx:
            observe_row(self._obs_buf, int(w), self.obs_scan, self.obs_scan, self.world.pose,
                        self.goal, self.world.cmd, self.pref, self.max_range, GOAL_DIST_SCALE,
                        V_MAX, PHI_MAX)
        self._obs_buf[idx, PEOPLE] = self.people_block(idx)
        return self._obs_buf[idx].copy()

    def people_block(self, idx: np.ndarray) -> np.ndarray:
        """PEOPLE of worlds ``idx`` (``people_features``' rules, compiled, on the observed
        scans)."""
        w = self.world
        out = np.empty((len(idx), PEOPLE.stop - PEOPLE.start))
        people_rows(out, np.asarray(idx, dtype=np.int64), w.pose, w.people_pos, w.people_vel,
                    w.crowd.radius, self.obs_scan, self.max_range)
        return out

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                 np.ndarray, list[str]]:
        """Step all worlds: (obs, vector rewards (N,3), terminated, truncated, outcomes)."""
        a = np.asarray(actions, dtype=np.float64)
        if a.size != 2 * self.n:
            raise ValueError(f"actions must have shape ({self.n}, 2) (one [a_v, a_phi] per world),"
                             f" got shape {a.shape}")
        a = a.reshape(self.n, 2)
        if not np.isfinite(a).all():
            raise ValueError(f"actions must be finite, got {a.tolist()}")
        v, phi = action_to_command(a)
        w = self.world
        prev_cmd = w.cmd.copy()
        prev_pose = w.pose.copy()
        w.step(v, phi)
        prev_scan = self.obs_scan
        self.obs_scan = self._observed(self._all)
        obs = np.empty((self.n, OBS_DIM), dtype=np.float32)
        r = np.empty((self.n, 3), dtype=np.float32)
        status = self._status
        footprint_gaps(w.pose, w.people_pos, w.crowd.radius, w.room, w.boxes, w.circles,
                       self._gap_people, self._gap_static, self._gap_centre)
        if self._people_comfort:
            self._comfort[:] = self._gap_centre
        post_step(w.scans, self.obs_scan, prev_scan, w.pose, prev_pose, w.cmd, prev_cmd,
                  self.goal, self.pref, self.dist, w.speed_limit, w.collided, self.steps,
                  self.path, self.turn, self.vret, self.traj, self._rp, self.goal_radius,
                  self.step_limit, self.max_range, GOAL_DIST_SCALE, V_MAX, PHI_MAX,
                  obs, r, status, self._comfort, self._progress_distances())
        obs[:, HISTORY] = self._history()
        obs[:, PEOPLE] = self.people_block(self._all)
        self._measure_style(prev_cmd)
        terminated = (status == SUCCESS) | (status == COLLISION)
        truncated = status == TIMEOUT
        outcomes = ["running"] * self.n
        if status.any():
            for i in np.flatnonzero(status):
                outcomes[i] = STATUS_NAMES[status[i]]
        return obs, r, terminated, truncated, outcomes

    def _history(self) -> np.ndarray:
        """HISTORY of every world from its trajectory (traj[w, k] is the pose after k steps;
        before a lag has passed, the start)."""
        back = np.maximum(self.steps[:, None] - self._lags, 0)
        past = self.traj[self._all[:, None], np.minimum(back, self.traj.shape[1] - 1)]
        pose = self.world.pose
        return history_features(past, pose[:, 0], pose[:, 1], pose[:, 2])

    def _measure_style(self, prev_cmd: np.ndarray) -> None:
        """Accumulate the style figures of this step (gaps measured before post_step)."""
        w = self.world
        np.minimum(self.min_people, self._gap_people, out=self.min_people)
        np.minimum(self.min_static, self._gap_static, out=self.min_static)
        self.comfort_steps += self._gap_centre <= self.d_s
        self.speed_sum += w.cmd[:, 0]
        self.zone_steps += w.cmd[:, 0] > w.speed_limit + 1e-9
        self.jerk_sum += np.abs(w.cmd[:, 0] - prev_cmd[:, 0]) + np.abs(w.cmd[:, 1] - prev_cmd[:, 1])

    def metrics(self, i: int, outcome: str) -> EpisodeMetrics:
        steps = int(self.steps[i])
        length = float(self.path[i])
        return EpisodeMetrics(
            outcome=outcome, steps=steps, time=steps * DT, path_length=length,
            avg_curvature=float(self.turn[i]) / length if length > 0 else 0.0,
            vector_return=self.vret[i].copy(), goal=(float(self.goal[i, 0]),
                                                     float(self.goal[i, 1])),
            preference=self.pref[i].copy(), scenario=self.scenario.name, seed=self.seeds[i],
            trajectory=self.traj[i, :steps + 1].copy() if self.record else None,
            clearance_people=float(self.min_people[i]),
            clearance_obstacles=float(self.min_static[i]),
            comfort_time=float(self.comfort_steps[i]) / max(steps, 1),
            speed=float(self.speed_sum[i]) / max(steps, 1),
            zone_violations=float(self.zone_steps[i]) / max(steps, 1),
            jerk=float(self.jerk_sum[i]) / max(steps, 1))


def _resolve_scenario(scenario: str | Path | Scenario) -> Scenario:
    return load_scenario(scenario)


class FactoryNavEnv(gym.Env[np.ndarray, np.ndarray]):
    """One robot in one factory scenario; registered as ``sesn/FactoryNav-v0``.

    Args: scenario (shipped name, YAML path or Scenario), preference (fixed w, or None to
    sample from the paper range at every reset), reward_params, world_options, LiDAR noise
    (Gaussian std in m, dropout probability), goal_radius, record_trajectory.

    ``reset(seed=, options=)`` options: "scenario" (switches the map, kept for later resets),
    "goal" (x, y), "start" (x, y, yaw), "preference" w (these three: that episode only).

    Observation (float32, OBS_DIM = 388): the layout, normalisation and bounds are the module
    docstring of ``sesn.observation`` (SCAN, SCAN_DIFF, GOAL, VEL, PREF, HISTORY, PEOPLE);
    scans are normalised by ``WorldOptions.lidar_range``.

    Action: float32 in [-1, 1]^2 -> v = (a0 + 1) / 2 V_MAX, phi = a1 PHI_MAX
    (``action_to_command``).

    Reward: ``step`` returns w . r (eq. 20) and ``info["vector_reward"]`` = r = [r_s, r_e, r_m]
    (eqs. 13-19, ``sesn.reward``), with l_min the smallest noise-free range (or, with
    ``RewardParams.proximity`` ``footprint``, its footprint form) and the speed limit of the zone
    where the robot is after the step.

    Episode end: ``terminated`` on collision (FCL: the footprint touches an obstacle, wall or
    person; checked first) or arrival (goal within GOAL_RADIUS of the robot centre);
    ``truncated`` at the scenario's step limit. ``info["outcome"]`` is "running", "success",
    "collision" or "timeout"; at the end ``info["episode"]`` is an ``EpisodeMetrics``.

    Reward terms (``sesn.reward``, thresholds in ``RewardParams``):

    ====================  ==========================================================  ======
    term                  value                                                       eq.
    ====================  ==========================================================  ======
    r_c                   -10 if l_min <= d_c; -10((d_s - l_min)/(d_s - d_c))^2 if    14
                          l_min <= d_s; else 0
    r_vl                  -10 if v > v_max of the zone where the robot is, else 0     15
    r_p                   -1 every step                                               4.3
    r_g                   gamma_g (d(t-1) - d(t))                                     16
    r_ve                  -5 if v <= v_min, else 0                                    17
    r_mv, r_mphi          -2 if abs(dv) > v_c, resp. abs(dphi) > phi_c, else 0        18, 19
    r = [r_s, r_e, r_m]   [r_c + r_vl, r_p + r_g + r_ve, r_mv + r_mphi]               13
    reward                w . r                                                       20
    ====================  ==========================================================  ======
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 10}  # noqa: RUF012

    def __init__(self, scenario: str | Path | Scenario = "difficult",
                 preference: np.ndarray | tuple[float, float, float] | None = None,
                 reward_params: RewardParams | None = None,
                 world_options: WorldOptions | None = None, lidar_noise_std: float = 0.0,
                 lidar_dropout: float = 0.0, goal_radius: float = GOAL_RADIUS,
                 record_trajectory: bool = True, render_mode: str | None = None) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"FactoryNavEnv has no render mode {render_mode!r}; "
                             "use 'rgb_array' (or `sesn render` for map pictures)")
        self.render_mode = render_mode
        self._kwargs = dict(reward_params=reward_params or RewardParams(),
                            world_options=world_options or WorldOptions(),
                            lidar_noise_std=lidar_noise_std, lidar_dropout=lidar_dropout,
                            goal_radius=goal_radius, record_trajectory=record_trajectory)
        self._preference = None if preference is None else validate_preference(preference)
        self._core = _NavBatch(_resolve_scenario(scenario), 1, **self._kwargs)  # type: ignore[arg-type]
        self.observation_space = observation_space()
        self.action_space = action_space()
        self._done = True
        self._last_seed: int | None = None

    @property
    def scenario(self) -> Scenario:
        """The scenario in use."""
        return self._core.scenario

    @property
    def world(self) -> BatchWorld:
        """The underlying one-world BatchWorld (poses, people, scans) for adapters and plots."""
        return self._core.world

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = sorted(set(options) - {"scenario", "goal", "start", "preference"})
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; "
                             "allowed: scenario, goal, start, preference")
        if options.get("scenario") is not None:
            scen = _resolve_scenario(options["scenario"])
            if scen != self._core.scenario:
                self._core = _NavBatch(scen, 1, **self._kwargs)  # type: ignore[arg-type]
        core = self._core
        goal = core.check_goal(options["goal"] if options.get("goal") is not None
                               else core.scenario.goal)
        start = core.check_start(options["start"] if options.get("start") is not None
                                 else core.scenario.start)
        if options.get("preference") is not None:
            pref = validate_preference(options["preference"])
        elif self._preference is not None:
            pref = self._preference
        else:
            pref = sample_paper_preference(self.np_random)
        core.reset([0], [self.np_random], [seed], [goal], [start], [pref])
        self._done = False
        obs = core.first_observation(np.array([0]))[0]
        return obs, {"outcome": "running", "preference": pref.copy()}

    def render(self) -> np.ndarray | None:
        """An RGB frame (480, 480, 3) around the robot when render_mode is "rgb_array"."""
        if self.render_mode != "rgb_array":
            return None
        from sesn.plots import render_frame

        w = self._core.world
        return render_frame(self.scenario, w.pose[0], w.people_pos[0], w.scans[0],
                            self._core.goal[0], max_range=self._core.max_range)

    def set_goal(self, goal: tuple[float, float] | np.ndarray) -> np.ndarray:
        """Change the goal of the running episode (robot and people stay where they are).

        r_g of the next step differences against the distance to the new goal; returns the
        goal as an array. Raises ValueError for a goal outside the map.
        """
        core = self._core
        g = core.check_goal(goal)
        core.goal[0] = g
        core.retarget(np.array([0]))
        return g.copy()

    def episode_so_far(self, outcome: str = "aborted") -> EpisodeMetrics:
        """Metrics of the running episode up to now, labelled ``outcome`` (changes nothing)."""
        return self._core.metrics(0, outcome)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._done:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        obs, r, term, trunc, outcomes = self._core.step(np.asarray(action))
        info: dict[str, Any] = {"vector_reward": r[0].astype(np.float64),
                                "outcome": outcomes[0]}
        if term[0] or trunc[0]:
            self._done = True
            info["episode"] = self._core.metrics(0, outcomes[0])
        reward = float(scalarise(self._core.pref[0], r[0].astype(np.float64)))
        return obs[0], reward, bool(term[0]), bool(trunc[0]), info


class WorldSource(Protocol):
    """Where a family-trained vector env gets each episode's world and task."""

    def draw(self, rng: np.random.Generator) -> tuple[Scenario, Sequence[float],
                                                      Sequence[float]]:
        """(scenario, start (x, y, yaw), goal (x, y)) of a new episode."""
        ...


class VectorFactoryNav:
    """N worlds stepped together, with auto-reset (one process).

    ``step`` returns (obs (N, D), vector rewards (N, 3) float32, terminated (N,), truncated (N,),
    info) where info["final_obs"] holds the last observation of worlds that just ended (their
    row of obs is already the first observation of their next episode), info["episodes"] their
    EpisodeMetrics (None elsewhere) and info["outcomes"] every world's outcome of this step.
    ``reset(seed=None, options=None)`` returns (obs, info) like Gymnasium's vector envs; options
    may hold "preference" (for every world, sticky like ``set_task``).

    The worlds run one scenario (batched in one compiled call), or, with ``world_source``, each
    episode of each world runs the scenario, start and goal that ``world_source.draw`` gives
    (a procedural family; per-world goals and starts cannot be set then).

    ``time_limit`` > 0 ends (truncates) each episode after that many times the steps of
    driving its start-goal distance (straight, or geodesic with ``progress: geodesic``) at full
    speed, plus ``TIME_LIMIT_MARGIN``, at most the scenario's step limit; 0 keeps the
    scenario's limit. Training uses it so that an episode stuck in front of a doorway stops
    early and the next one starts somewhere else.

    Seeding: world i's k-th episode draws its own seed from world i's generator (seeded from
    ``seed``); ``FactoryNavEnv.reset(seed=that seed)`` with the same task replays it.
    """

    def __init__(self, num_envs: int, scenario: str | Path | Scenario = "difficult",
                 seed: int = 0, preference_sampler: PreferenceSampler | None = None,
                 reward_params: RewardParams | None = None,
                 world_options: WorldOptions | None = None, lidar_noise_std: float = 0.0,
                 lidar_dropout: float = 0.0, goal_radius: float = GOAL_RADIUS,
                 record_trajectory: bool = True, world_source: WorldSource | None = None,
                 time_limit: float = 0.0) -> None:
        if num_envs < 1:
            raise ValueError(f"num_envs must be at least 1, got {num_envs}")
        self.num_envs = num_envs
        self._core_args = (reward_params or RewardParams(), world_options or WorldOptions(),
                           lidar_noise_std, lidar_dropout, goal_radius, record_trajectory,
                           time_limit)
        self.world_source = world_source
        first = _resolve_scenario(scenario)
        if world_source is None:
            self._cores = [_NavBatch(first, num_envs, *self._core_args)]
            self._where = [(0, i) for i in range(num_envs)]
        else:
            self._cores = [_NavBatch(first, 1, *self._core_args) for _ in range(num_envs)]
            self._where = [(i, 0) for i in range(num_envs)]
        self.preference_sampler = preference_sampler or sample_paper_preference
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        self._tasks: list[dict[str, Any]] = [{} for _ in range(num_envs)]
        self._seed = seed
        self._world_rngs = [np.random.default_rng(s)
                            for s in np.random.SeedSequence(seed).spawn(num_envs)]

    @property
    def _core(self) -> _NavBatch:
        return self._cores[0]

    @property
    def scenario(self) -> Scenario:
        """The scenario the worlds run (world 0's current one under a world source)."""
        return self._core.scenario

    @property
    def scenarios(self) -> list[Scenario]:
        """The scenario each world runs now."""
        return [self._cores[c].scenario for c, _ in self._where]

    @property
    def preferences(self) -> np.ndarray:
        """(N, 3) the preference in force in each world."""
        return np.stack([self._cores[c].pref[r] for c, r in self._where])

    @property
    def world(self) -> BatchWorld:
        """The underlying BatchWorld (world 0's under a world source)."""
        return self._core.world

    def set_task(self, i: int, goal: tuple[float, float] | None = None,
                 start: tuple[float, float, float] | None = None,
                 preference: np.ndarray | tuple[float, float, float] | None = None) -> None:
        """Set world i's goal / start / preference for its next and later resets (sticky)."""
        if not 0 <= i < self.num_envs:
            raise IndexError(f"world index {i} out of range 0..{self.num_envs - 1}")
        if self.world_source is not None and (goal is not None or start is not None):
            raise ValueError("goals and starts come from the world source; only the "
                             "preference can be set")
        if goal is not None:
            self._tasks[i]["goal"] = self._core.check_goal(goal)
        if start is not None:
            self._tasks[i]["start"] = self._core.check_start(start)
        if preference is not None:
            self._tasks[i]["preference"] = validate_preference(preference)

    def _reset_worlds(self, idx: list[int]) -> None:
        by_core: dict[int, tuple[list[int], list[Any], list[Any], list[Any], list[Any],
                                 list[Any]]] = {}
        for i in idx:
            s = int(self._world_rngs[i].integers(2**31))
            rng = np.random.default_rng(s)
            t = self._tasks[i]
            pref = t["preference"] if "preference" in t else validate_preference(
                self.preference_sampler(rng))
            if self.world_source is None:
                scn = self.scenario
                goal = t.get("goal", np.array(scn.goal, dtype=np.float64))
                start = t.get("start", np.array(scn.start, dtype=np.float64))
            else:
                scn, start, goal = self.world_source.draw(rng)
                if scn != self._cores[i].scenario:
                    self._cores[i] = _NavBatch(scn, 1, *self._core_args)
                start, goal = np.asarray(start, np.float64), np.asarray(goal, np.float64)
            c, row = self._where[i]
            lists = by_core.setdefault(c, ([], [], [], [], [], []))
            for lst, v in zip(lists, (row, rng, s, goal, start, pref), strict=True):
                lst.append(v)
        for c, (rows, rngs, seeds, goals, starts, prefs) in by_core.items():
            self._cores[c].reset(rows, rngs, seeds, goals, starts, prefs)

    def _first_observation(self, idx: np.ndarray) -> np.ndarray:
        out = np.empty((len(idx), OBS_DIM), dtype=np.float32)
        for k, i in enumerate(idx):
            c, row = self._where[int(i)]
            out[k] = self._cores[c].first_observation(np.array([row]))[0]
        return out

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start a new episode in every world; a seed re-seeds all world generators."""
        options = dict(options or {})
        unknown = sorted(set(options) - {"preference"})
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; allowed: preference")
        if options.get("preference") is not None:
            for i in range(self.num_envs):
                self.set_task(i, preference=options["preference"])
        if seed is not None:
            self._seed = seed
            self._world_rngs = [np.random.default_rng(s)
                                for s in np.random.SeedSequence(seed).spawn(self.num_envs)]
        idx = list(range(self.num_envs))
        self._reset_worlds(idx)
        if len(self._cores) == 1:
            obs = self._core.first_observation(np.arange(self.num_envs))
        else:
            obs = self._first_observation(np.arange(self.num_envs))
        return obs, {"preferences": self.preferences}

    def _step_cores(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                         np.ndarray, list[str]]:
        if len(self._cores) == 1:
            return self._core.step(actions)
        a = np.asarray(actions, dtype=np.float64)
        if a.size != 2 * self.num_envs:
            raise ValueError(f"actions must have shape ({self.num_envs}, 2) (one [a_v, a_phi] "
                             f"per world), got shape {a.shape}")
        a = a.reshape(self.num_envs, 2)
        parts = [core.step(a[i:i + 1]) for i, core in enumerate(self._cores)]
        return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
                np.concatenate([p[2] for p in parts]), np.concatenate([p[3] for p in parts]),
                [p[4][0] for p in parts])

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                 np.ndarray, dict[str, Any]]:
        """Step every world; worlds whose episode ended are reset (see the class docstring)."""
        obs, r, term, trunc, outcomes = self._step_cores(actions)
        ended = np.nonzero(term | trunc)[0]
        final_obs = np.zeros_like(obs)
        episodes: list[EpisodeMetrics | None] = [None] * self.num_envs
        if len(ended):
            final_obs[ended] = obs[ended]
            for i in ended:
                c, row = self._where[int(i)]
                episodes[i] = self._cores[c].metrics(row, outcomes[i])
            self._reset_worlds([int(i) for i in ended])
            if len(self._cores) == 1:
                obs[ended] = self._core.first_observation(ended)
            else:
                obs[ended] = self._first_observation(ended)
        info = {"final_obs": final_obs, "episodes": episodes, "outcomes": outcomes}
        return obs, r, term, trunc, info

    def odometry(self) -> tuple[np.ndarray, np.ndarray]:
        """(poses (N, 3) x, y, yaw; goals (N, 2)) of every world, map frame: what a robot's
        odometry and its operator's goal give (``sesn.agents.waypoints`` reads them)."""
        cores = [(self._cores[c], row) for c, row in self._where]
        return (np.stack([core.world.pose[row] for core, row in cores]),
                np.stack([core.goal[row] for core, row in cores]))

    def teacher_actions(self, teacher: Any) -> np.ndarray:
        """Actions (N, 2) of a privileged teacher (``sesn.world.expert.GeodesicTeacher``) for
        every world's current state: it reads each world's map, goal field, pose, raw LiDAR
        ranges and speed limit, which no policy observation holds; a styled teacher also reads
        the people's positions, the preference and the current command."""
        cores = [(self._cores[c], row) for c, row in self._where]
        styled: dict[str, Any] = {}
        if getattr(teacher, "style", None) is not None:
            styled = {"people": [np.hstack([core.world.people_pos[row],
                                            core.world.people_vel[row]]) for core, row in cores],
                      "pref": np.stack([core.pref[row] for core, row in cores]),
                      "command": np.stack([core.world.cmd[row] for core, row in cores])}
        return teacher.act(
            [reachability_of(core.scenario) for core, _ in cores],
            [core.goal_field(row) for core, row in cores],
            np.stack([core.goal[row] for core, row in cores]),
            np.stack([core.world.pose[row] for core, row in cores]),
            np.stack([core.obs_scan[row] for core, row in cores]),
            np.array([core.world.speed_limit[row] for core, row in cores]), **styled)

    def close(self) -> None:
        """Nothing to release (kept for the Gymnasium-like interface)."""
