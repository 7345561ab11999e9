"""The training loop: vectorised worlds, replay, agent updates, curriculum, checkpoints.

Files in the run directory ``out``:

    checkpoint.pt   agent + trainer state, written atomically every ``checkpoint_minutes``
    replay.npz      the replay buffer, written just before checkpoint.pt (if ``save_buffer``)
    final.pt        the checkpoint at the end of the run; policy.pt its actor-only export
    progress.csv    scalars every ``log_every_steps`` (also in tb/ as TensorBoard events)
    snapshots/      policy_<env steps>.pt every ``snapshot_every_steps`` (actor only)
    episodes.csv    one row per finished training episode
    run.json        method, seed, command, config

``resume=True`` continues from checkpoint.pt: counters, networks, optimisers, RNG states,
curriculum and (if saved) the replay buffer. Episodes in flight when the run stopped are lost: the
resumed run starts fresh episodes, its worlds seeded with (seed, number of resumes), so a resumed
run is repeatable but not identical to an uninterrupted one. Transitions gathered after the last
checkpoint are lost too.
"""

from __future__ import annotations

import csv
import json
import sys
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sesn.agents import METHODS, Agent, make_agent, uses_preference
from sesn.agents.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from sesn.agents.policy import export_policy
from sesn.agents.shield import Shield, ShieldConfig
from sesn.curriculum import Curriculum, ReachCurriculum
from sesn.evaluation import Task, make_vector_env, run_tasks
from sesn.observation import OBS_DIM
from sesn.preferences import (
    BASELINE_PREFERENCE,
    sample_paper_preference,
    sample_simplex_preference,
)
from sesn.reward import RewardParams
from sesn.training.buffer import ReplayBuffer
from sesn.training.config import TrainConfig, config_from_dict, config_to_dict
from sesn.training.logger import RunLogger
from sesn.world.expert import GeodesicTeacher, TeacherStyle

CHECKPOINT = "checkpoint.pt"
BUFFER = "replay.npz"
EPISODE_COLUMNS = ("episode", "env_steps", "outcome", "steps", "goal_x", "goal_y", "stage",
                   "w_s", "w_e", "w_m", "ret_s", "ret_e", "ret_m", "world", "driver")


def _add_driver_column(path: Path) -> None:
    """A run begun before the teacher existed wrote episodes.csv without ``driver``; a resume
    appends rows that have it, so the old rows get it first (all were the learner's).
    Rewritten through a temporary file, so a kill midway leaves the old file whole."""
    if not path.exists() or path.stat().st_size == 0:
        return
    with open(path, newline="") as src:
        rows = csv.reader(src)
        if next(rows) != list(EPISODE_COLUMNS[:-1]):
            return  # the usual case: only the header is read
        tmp = path.with_suffix(".csv.tmp")
        with open(tmp, "w", newline="") as dst:
            writer = csv.writer(dst)
            writer.writerow(EPISODE_COLUMNS)
            writer.writerows(row + ["learner"] for row in rows)
    tmp.replace(path)


def preference_sampler(method: str, mode: str,
                       baseline: Sequence[float] = BASELINE_PREFERENCE,
                       concentration: float = 1.0) -> Any:
    """rng -> w for each training episode: the fixed baseline w, or SESN's sampling mode (its
    simplex draws from a symmetric Dirichlet of ``concentration``)."""
    if not uses_preference(method):
        fixed = np.array(baseline, dtype=np.float64)
        return lambda rng: fixed.copy()
    if mode == "paper":
        return sample_paper_preference

    def simplex(rng: np.random.Generator) -> np.ndarray:
        return sample_simplex_preference(rng, concentration)

    if mode == "simplex":
        return simplex
    return lambda rng: (sample_paper_preference(rng) if rng.random() < 0.5 else simplex(rng))


def batch_sampler(one: Any) -> Any:
    """(rng, n) -> (n, 3) from a one-preference sampler (for relabelling)."""
    return lambda rng, n: np.stack([one(rng) for _ in range(n)])


def terminal_bonus(outcome: str, params: dict[str, Any]) -> np.ndarray:
    """Vector reward added at the end of an episode: the learner's shaping on top of eq. 13.

    By default the success bonus goes to r_e and the collision penalty to r_s; with
    ``terminal_on_all_objectives`` both go to every objective, so w . bonus is the same for
    every w on the simplex: arriving and not crashing matter equally under every preference,
    which only chooses the driving style (otherwise w_s ~ 0 makes a crash nearly free)."""
    bonus = np.zeros(3, np.float32)
    every = bool(params.get("terminal_on_all_objectives", False))
    if outcome == "success":
        value = float(params.get("success_bonus", 0.0))
        if every:
            bonus[:] += value
        else:
            bonus[1] += value
    elif outcome == "collision":
        value = float(params.get("collision_penalty", 0.0))
        if every:
            bonus[:] += value
        else:
            bonus[0] += value
    return bonus


ENV_REWARD_KEYS = tuple(f.name for f in fields(RewardParams))
LEARNER_REWARD_KEYS = ("success_bonus", "collision_penalty", "terminal_on_all_objectives",
                       "task_share")


def share_task(rvec: np.ndarray, share: float) -> np.ndarray:
    """The learner's reward with ``share`` of r_e (living cost, progress, slow penalty: the
    task of getting there) added to r_s and r_m, in place; (N, 3).

    Then w . r = (w_e + share (w_s + w_m)) r_e + w_s r_s + w_m r_m: every preference keeps at
    least ``share`` of the task, and w chooses the style on top. With share 0 (the paper) a
    safety-heavy w values arriving at 0.1 of what the default w does, and crawls."""
    if share:
        rvec[:, 0] += share * rvec[:, 1]
        rvec[:, 2] += share * rvec[:, 1]
    return rvec


class _FamilySource:
    """Each episode's world and task from the family, within the curriculum's reach."""

    def __init__(self, family: Any, reach: ReachCurriculum | None) -> None:
        self.family, self.reach = family, reach

    def draw(self, rng: np.random.Generator) -> tuple[Any, Any, Any]:
        limit = self.reach.max_distance if self.reach is not None else float("inf")
        scenario, start, goal, _ = self.family.draw(rng, limit)
        return scenario, start, goal


@dataclass
class _Cadence:
    """Loop bookkeeping that is not checkpointed: update credit, metric sums, when the last
    log line, snapshot and checkpoint were written."""

    t_start: float
    log_step: int
    log_time: float
    log_updates: int
    next_snapshot: int
    last_checkpoint: float
    credit: float = 0.0
    metric_sums: dict[str, float] = field(default_factory=dict)
    metric_count: int = 0

    @classmethod
    def start(cls, c: Counters, snapshot_every: int) -> _Cadence:
        now = time.perf_counter()
        first_snap = ((c.env_steps // snapshot_every + 1) * snapshot_every
                      if snapshot_every > 0 else 0)
        return cls(t_start=now - c.elapsed, log_step=c.env_steps, log_time=now,
                   log_updates=c.updates, next_snapshot=first_snap, last_checkpoint=now)


@dataclass
class Counters:
    """Progress counters of a run (checkpointed)."""

    env_steps: int = 0
    episodes: int = 0
    updates: int = 0
    elapsed: float = 0.0
    resumes: int = 0


class Trainer:
    """``sesn train``: see the module docstring."""

    def __init__(self, cfg: TrainConfig, method: str, seed: int, out: Path,
                 resume: bool = False, progress: bool = True, command: str = "",
                 run_overrides: dict[str, Any] | None = None, device: str = "cpu") -> None:
        """``run_overrides`` (e.g. total_env_steps, max_minutes) replace fields of
        ``cfg.run``, also of the config a resumed run restores from its checkpoint. ``device``
        is where the learner runs (the worlds and the replay buffer stay on the CPU; on a GPU
        the run is not bit-repeatable, CUDA's random stream is not checkpointed)."""
        if method not in METHODS:
            raise ValueError(f"unknown method '{method}'; choose one of {', '.join(METHODS)}")
        self.out = Path(out)
        self.out.mkdir(parents=True, exist_ok=True)
        self.counters = Counters()
        saved = None
        if resume:
            path = self.out / CHECKPOINT
            if not path.exists():
                raise CheckpointError(f"{path}: nothing to resume (no checkpoint in {self.out})")
            saved = load_checkpoint(path)
            if saved["method"] != method:
                raise CheckpointError(
                    f"{path}: run was started with --method {saved['method']}, not {method}")
            cfg = config_from_dict(saved["trainer"]["config"], f"{path} config")
            seed = int(saved["trainer"]["seed"])
        for key, value in (run_overrides or {}).items():
            if not hasattr(cfg.run, key):
                raise ValueError(f"unknown run setting {key!r} to override")
            setattr(cfg.run, key, value)
        self.cfg, self.method, self.seed = cfg, method, seed
        torch.set_num_threads(max(1, cfg.run.torch_threads))
        torch.manual_seed(seed)
        self.rng = np.random.default_rng(seed)
        unknown = set(cfg.env.reward_params) - set(ENV_REWARD_KEYS) - set(LEARNER_REWARD_KEYS)
        if unknown:
            raise ValueError(f"env.reward_params: unknown key(s) {sorted(unknown)}")
        self.env_reward = {k: v for k, v in cfg.env.reward_params.items() if k in ENV_REWARD_KEYS}
        self.learner_reward = {k: v for k, v in cfg.env.reward_params.items()
                               if k in LEARNER_REWARD_KEYS}
        share = self.learner_reward.get("task_share", 0.0)
        if not (isinstance(share, int | float) and 0.0 <= share <= 1.0):
            raise ValueError(f"env.reward_params.task_share must be a number in [0, 1], "
                             f"got {share!r}")
        self.device = torch.device(device)
        from sesn.world.sim import WorldOptions

        self.world_options = WorldOptions(lidar_range=float(cfg.env.lidar_range))
        self.shield = (Shield(ShieldConfig(shape=cfg.run.shield_shape),
                              float(cfg.env.lidar_range)) if cfg.run.shield else None)
        self.agent: Agent = make_agent(method, cfg.td3, cfg.ddpg, device)
        self.buffer = ReplayBuffer(cfg.run.buffer_capacity)
        self.sample_w = preference_sampler(method, cfg.env.preference_sampling,
                                           cfg.env.baseline_preference,
                                           cfg.env.simplex_concentration)
        self.relabel = cfg.run.relabel_fraction if uses_preference(method) else 0.0
        self.teacher: GeodesicTeacher | None = None
        if cfg.run.teacher_weight > 0.0 or cfg.run.teacher_share > 0.0:
            self.teacher = GeodesicTeacher(
                style=TeacherStyle() if cfg.run.teacher_style else None)
        self.outcomes: deque[str] = deque(maxlen=100)
        self.last_metrics: dict[str, float] = {}
        if saved is not None:
            self._restore(saved)
        self.curriculum: Curriculum | None = None
        self.reach: ReachCurriculum | None = None
        if method == "sesn" and cfg.env.layouts:
            self.reach = ReachCurriculum(cfg.curriculum)
            if saved is not None and saved["trainer"].get("curriculum"):
                self.reach.load_state_dict(saved["trainer"]["curriculum"])
        self.venv = self._make_env(seed + 1_000_003 * self.counters.resumes)
        self.scenario = self.venv.scenario
        if self.teacher is not None and not hasattr(self.venv, "teacher_actions"):
            raise ValueError("run.teacher_weight / teacher_share: the teacher reads the map of "
                             "in-process worlds; these worlds do not offer it")
        if method == "sesn" and not cfg.env.layouts:
            self.curriculum = Curriculum.from_scenario(self.scenario, cfg.curriculum, seed)
            if saved is not None and saved["trainer"].get("curriculum"):
                self.curriculum.load_state_dict(saved["trainer"]["curriculum"])
            self._set_goal(self.curriculum.goal)
        self.test_env: Any = None
        self.logger = RunLogger(self.out, cfg.run.total_env_steps, self.counters.env_steps,
                                progress)
        run_info = {"method": method, "seed": seed, "command": command,
                    "config": config_to_dict(cfg), "resumes": self.counters.resumes}
        (self.out / "run.json").write_text(json.dumps(run_info, indent=2))

    # ------------------------------------------------------------------ set-up helpers
    def _make_env(self, seed: int) -> Any:
        kwargs: dict[str, Any] = {"preference_sampler": self.sample_w,
                                  "time_limit": self.cfg.env.time_limit,
                                  "world_options": self.world_options}
        if self.env_reward:
            kwargs["reward_params"] = RewardParams(**self.env_reward)
        env = self.cfg.env
        if env.layouts:
            from sesn.world.family import WorldFamily

            family = WorldFamily(env.layouts, env.layout_pool, env.own_task_share,
                                 kind_weights=env.layout_weights,
                                 detour_share=env.detour_share)
            kwargs["world_source"] = _FamilySource(family, self.reach)
            first = family.world(0).scenario
            return make_vector_env(first, env.num_envs, seed, **kwargs)
        return make_vector_env(env.scenario, env.num_envs, seed, **kwargs)

    def _set_goal(self, goal: tuple[float, float]) -> None:
        for i in range(self.venv.num_envs):
            self.venv.set_task(i, goal=goal)

    def _next_task(self, i: int) -> None:
        """Queue world i's next-but-one episode (its next one has already been reset)."""
        if self.cfg.env.layouts:
            return  # the world source gives every episode's world, start and goal
        goal = self.curriculum.episode_goal(self.rng) if self.curriculum is not None else None
        start = None
        if self.cfg.env.random_start_yaw:
            x, y = self.scenario.start[0], self.scenario.start[1]
            start = (x, y, float(self.rng.uniform(-np.pi, np.pi)))
        if goal is not None or start is not None:
            self.venv.set_task(i, goal=goal, start=start)

    @property
    def stage(self) -> int:
        """Curriculum stage (0 without a curriculum)."""
        cur = self.curriculum or self.reach
        return cur.stage if cur is not None else 0

    def _restore(self, saved: dict[str, Any]) -> None:
        path = self.out / CHECKPOINT
        try:
            self.agent.load_state_dict(saved["agent"])
        except (RuntimeError, KeyError, ValueError) as exc:
            raise CheckpointError(f"{path}: agent state does not match: {exc}") from exc
        tr = saved["trainer"]
        self.counters = Counters(**tr["counters"])
        self.counters.resumes += 1
        self.rng.bit_generator.state = tr["rng"]
        torch.set_rng_state(tr["torch_rng"])
        self.outcomes.extend(tr["outcomes"])
        buf_path = self.out / BUFFER
        if self.cfg.run.save_buffer and buf_path.exists():
            self.buffer = ReplayBuffer.load(buf_path, self.cfg.run.buffer_capacity)
        else:
            print(f"sesn train: no replay buffer at {buf_path}; resuming with an empty one",
                  file=sys.stderr)

    # ------------------------------------------------------------------ curriculum tests
    def _test_goals(self, goals: np.ndarray) -> list[list[Any]]:
        """Algorithm 1 lines 13-19: M rollouts of the target actor on each goal."""
        m = self.cfg.curriculum.tests
        if self.test_env is None:
            n = min(len(goals) * m, 3 * 11)
            self.test_env = make_vector_env(self.cfg.env.scenario, n, self.seed + 7,
                                            preference_sampler=self.sample_w,
                                            world_options=self.world_options)
        tasks = [Task(goal=(float(g[0]), float(g[1])),
                      preference=tuple(float(x) for x in self.sample_w(self.rng)))  # type: ignore[arg-type]
                 for g in goals for _ in range(m)]
        actor = self.agent.actor_target

        def act(obs: np.ndarray) -> np.ndarray:
            with torch.no_grad():
                x = torch.from_numpy(obs.astype(np.float32)).to(self.device)
                a = actor(x).cpu().numpy()
            return self.shield.filter(obs, a) if self.shield else a

        eps = run_tasks(act, tasks, venv=self.test_env, seed=int(self.rng.integers(1 << 30)))
        return [eps[i * m:(i + 1) * m] for i in range(len(goals))]

    # ------------------------------------------------------------------ checkpoints
    def save(self, path: Path | None = None) -> Path:
        """Write the replay buffer (optionally) and the checkpoint, both atomically."""
        path = path or self.out / CHECKPOINT
        if self.cfg.run.save_buffer and path.name == CHECKPOINT:
            self.buffer.save(self.out / BUFFER)
        cfg = self.cfg
        agent_cfg = cfg.ddpg if self.method == "ddpg" else cfg.td3
        sr = self.success_rate()
        save_checkpoint(path, {
            "method": self.method,
            "obs_dim": OBS_DIM,
            "agent_config": config_to_dict(agent_cfg),  # type: ignore[arg-type]
            "normalisation": self._normalisation(agent_cfg),
            "shield": self.shield.config.as_dict() if self.shield else None,
            "agent": self.agent.state_dict(),
            "trainer": {
                "config": config_to_dict(cfg),
                "seed": self.seed,
                "counters": vars(self.counters).copy(),
                "rng": self.rng.bit_generator.state,
                "torch_rng": torch.get_rng_state(),
                "outcomes": list(self.outcomes),
                "curriculum": (self.curriculum.state_dict() if self.curriculum
                               else self.reach.state_dict() if self.reach else None),
                "summary": {"env_steps": self.counters.env_steps,
                            "episodes": self.counters.episodes,
                            "updates": self.counters.updates,
                            "wall_time_s": self.counters.elapsed,
                            "train_sr100": sr},
            },
        })
        return path

    def _normalisation(self, agent_cfg: Any) -> dict[str, float]:
        """The checkpoint's ``normalisation``: what a policy's inputs and rewards were scaled by."""
        return {"diff_scale": agent_cfg.network.diff_scale,
                "reward_scale": self.cfg.env.reward_scale,
                "lidar_range": self.cfg.env.lidar_range}

    def snapshot(self) -> Path:
        """An actor-only file snapshots/policy_<env steps>.pt (for learning-curve evaluation)."""
        path = self.out / "snapshots" / f"policy_{self.counters.env_steps:09d}.pt"
        agent_cfg = self.cfg.ddpg if self.method == "ddpg" else self.cfg.td3
        save_checkpoint(path, {
            "method": self.method,
            "obs_dim": OBS_DIM,
            "agent_config": config_to_dict(agent_cfg),  # type: ignore[arg-type]
            "normalisation": self._normalisation(agent_cfg),
            "shield": self.shield.config.as_dict() if self.shield else None,
            "agent": {"actor": self.agent.actor.state_dict()},
            "trainer_summary": {"env_steps": self.counters.env_steps,
                                "episodes": self.counters.episodes,
                                "updates": self.counters.updates,
                                "wall_time_s": self.counters.elapsed,
                                "train_sr100": self.success_rate(),
                                "stage": self.stage},
        })
        return path

    def success_rate(self) -> float:
        """Success rate over the last 100 training episodes (NaN before the first)."""
        if not self.outcomes:
            return float("nan")
        return sum(o == "success" for o in self.outcomes) / len(self.outcomes)

    # ------------------------------------------------------------------ the loop
    def done(self) -> bool:
        run, c = self.cfg.run, self.counters
        return ((run.total_env_steps > 0 and c.env_steps >= run.total_env_steps)
                or (run.max_episodes > 0 and c.episodes >= run.max_episodes)
                or (run.max_minutes > 0 and c.elapsed >= 60.0 * run.max_minutes))

    def train(self) -> dict[str, Any]:
        """Run until a stop criterion holds; returns a summary.

        Each vector step: act, step the worlds and store the transitions (``_act``,
        ``_store``), learn at the configured update-to-data ratio (``_learn``), let
        Algorithm 1 move the goal (``_curriculum_step``), then log, snapshot and checkpoint
        when due (``_cadence``)."""
        c = self.counters
        obs = self._start_episodes()
        episodes_file, self._episodes_csv = self._open_episodes_csv()
        cadence = _Cadence.start(c, self.cfg.run.snapshot_every_steps)
        try:
            while not self.done():
                action = self._act(obs)
                obs = self._store(obs, action, *self.venv.step(action))
                self._learn(cadence)
                self._curriculum_step()
                self._cadence(cadence, episodes_file)
        except KeyboardInterrupt:
            c.elapsed = time.perf_counter() - cadence.t_start
            self.save()
            self.logger.close()
            raise
        finally:
            episodes_file.close()
        c.elapsed = time.perf_counter() - cadence.t_start
        self.save()
        final = self.save(self.out / "final.pt")
        export_policy(final, self.out / "policy.pt")
        self.logger.close()
        return {"env_steps": c.env_steps, "episodes": c.episodes, "updates": c.updates,
                "wall_time_s": c.elapsed, "train_sr100": self.success_rate(),
                "stage": self.stage if (self.curriculum or self.reach) else None,
                "checkpoint": str(final)}

    # ------------------------------------------------------------------ the loop's steps
    def _start_episodes(self) -> np.ndarray:
        """Queue every world's first two tasks, reset the worlds; the first observations."""
        n = self.venv.num_envs
        for i in range(n):
            self._next_task(i)
        obs, _ = self.venv.reset(seed=self.seed + self.counters.resumes)
        for i in range(n):
            self._next_task(i)
        torch.set_num_threads(max(1, self.cfg.run.torch_threads))
        self._relabel_sampler = batch_sampler(self.sample_w)
        self._taught = np.zeros(n, dtype=bool)
        self._teacher_action: np.ndarray | None = None
        for i in range(n):
            self._draw_taught(i)
        return obs

    def _open_episodes_csv(self) -> tuple[Any, Any]:
        path = self.out / "episodes.csv"
        _add_driver_column(path)
        f = open(path, "a", newline="")  # noqa: SIM115
        writer = csv.writer(f)
        if f.tell() == 0:
            writer.writerow(EPISODE_COLUMNS)
        return f, writer

    def teacher_scale(self) -> float:
        """How much of ``teacher_weight`` and ``teacher_share`` is in force now: 1, falling
        linearly to ``teacher_floor`` at ``teacher_steps`` env steps (1 throughout when that
        is 0)."""
        steps, floor = self.cfg.run.teacher_steps, self.cfg.run.teacher_floor
        if steps <= 0:
            return 1.0
        return max(floor, 1.0 - (1.0 - floor) * self.counters.env_steps / steps)

    def _draw_taught(self, i: int) -> None:
        """Whether world i's next episode is driven by the teacher (``teacher_share``)."""
        share = self.cfg.run.teacher_share * self.teacher_scale()
        self._taught[i] = share > 0.0 and bool(self.rng.random() < share)

    def _act(self, obs: np.ndarray) -> np.ndarray:
        """Uniform random actions for the first ``random_steps``, then the actor (or, in the
        episodes the teacher drives, the teacher) plus Gaussian exploration noise, clipped to
        the action box, then through the safety filter when ``run.shield`` is on. The teacher's
        actions in these states are kept for ``_store``."""
        run = self.cfg.run
        shape = (self.venv.num_envs, 2)
        self._teacher_action = (self.venv.teacher_actions(self.teacher)
                                if self.teacher is not None else None)
        if self.counters.env_steps < run.random_steps:
            action = self.rng.uniform(-1.0, 1.0, size=shape)
        else:
            with torch.no_grad():
                action = self.agent.actor(torch.from_numpy(obs).to(self.device)).cpu().numpy()
            if self._teacher_action is not None and self._taught.any():
                action[self._taught] = self._teacher_action[self._taught]
            action = action + self.rng.normal(0.0, run.exploration_noise, size=action.shape)
        action = np.clip(action, -1.0, 1.0).astype(np.float32)
        return self.shield.filter(obs, action) if self.shield else action

    def _store(self, obs: np.ndarray, action: np.ndarray, next_obs: np.ndarray,
               rvec: np.ndarray, terminated: np.ndarray, truncated: np.ndarray,
               info: dict[str, Any]) -> np.ndarray:
        """Add the step's transitions to the replay buffer (the terminal bonus on the last
        reward of an episode, its final observation as s'), book finished episodes and queue
        their worlds' next tasks; returns the observations to act on next."""
        ended = terminated | truncated
        real_next = next_obs.copy()
        rvec = share_task(rvec.astype(np.float32, copy=True),
                          float(self.learner_reward.get("task_share", 0.0)))
        if ended.any():
            real_next[ended] = info["final_obs"][ended]
        for i, ep in enumerate(info["episodes"]):
            if ep is None:
                continue
            rvec[i] += terminal_bonus(ep.outcome, self.learner_reward)
            self._episode_end(ep, self._episodes_csv, taught=bool(self._taught[i]))
            self._next_task(i)
            self._draw_taught(i)
        self.buffer.add(obs, action, rvec, real_next, terminated, self._teacher_action)
        self.counters.env_steps += self.venv.num_envs
        return next_obs

    def _learn(self, cadence: _Cadence) -> None:
        """``updates_per_step`` gradient updates per stored transition (the fraction carried
        over), once ``learning_starts`` transitions are in."""
        run, c = self.cfg.run, self.counters
        if c.env_steps < run.learning_starts or len(self.buffer) < run.batch_size:
            return
        cadence.credit += self.venv.num_envs * run.updates_per_step
        self.agent.teacher_weight = run.teacher_weight * self.teacher_scale()
        while cadence.credit >= 1.0:
            cadence.credit -= 1.0
            batch = self.buffer.sample(run.batch_size, self.rng, self.cfg.env.reward_scale,
                                       self.relabel, self._relabel_sampler,
                                       relabel_keeps_teacher=not run.teacher_style)
            if self.device.type != "cpu":
                batch = batch.to(self.device)
            for k, v in self.agent.update(batch).items():
                cadence.metric_sums[k] = cadence.metric_sums.get(k, 0.0) + v
            cadence.metric_count += 1
            c.updates += 1

    def _curriculum_step(self) -> None:
        """Algorithm 1: a new goal when the current one is mastered or the run stalled."""
        cur, c = self.curriculum, self.counters
        if cur is None or not (cur.ready or cur.stalled):
            return
        old = cur.goal
        goal = cur.next_goal(self._test_goals) if cur.ready else cur.reselect(self._test_goals)
        self._set_goal(goal)
        self.logger.write(
            f"curriculum stage {cur.stage}: goal ({old[0]:.1f}, {old[1]:.1f}) -> "
            f"({goal[0]:.1f}, {goal[1]:.1f}) [{cur.last_selection.get('rule')}] "
            f"at {c.env_steps} steps, {c.episodes} episodes")

    def _cadence(self, cadence: _Cadence, episodes_file: Any) -> None:
        """Scalars every ``log_every_steps``, the progress bar, snapshots and checkpoints."""
        run, c = self.cfg.run, self.counters
        now = time.perf_counter()
        c.elapsed = now - cadence.t_start
        if c.env_steps - cadence.log_step >= run.log_every_steps:
            dt = max(now - cadence.log_time, 1e-9)
            values = {"episodes": float(c.episodes), "updates": float(c.updates),
                      "wall_time_s": c.elapsed, "sr100": self.success_rate(),
                      "env_steps_per_s": (c.env_steps - cadence.log_step) / dt,
                      "updates_per_s": (c.updates - cadence.log_updates) / dt,
                      "stage": float(self.stage)}
            if cadence.metric_count:
                values.update({k: v / cadence.metric_count
                               for k, v in cadence.metric_sums.items()})
            self.logger.scalars(c.env_steps, values)
            # an OpenMP library shared with the simulator may have reset it
            torch.set_num_threads(max(1, run.torch_threads))
            episodes_file.flush()
            cadence.metric_sums, cadence.metric_count = {}, 0
            cadence.log_step, cadence.log_time, cadence.log_updates = c.env_steps, now, c.updates
        self.logger.progress(self.venv.num_envs, {
            "ep": c.episodes, "sr100": f"{self.success_rate():.2f}",
            "stage": self.stage if (self.curriculum or self.reach) else "-", "upd": c.updates})
        if run.snapshot_every_steps > 0 and c.env_steps >= cadence.next_snapshot:
            self.snapshot()
            cadence.next_snapshot += run.snapshot_every_steps
        if now - cadence.last_checkpoint >= 60.0 * run.checkpoint_minutes:
            self.save()
            cadence.last_checkpoint = time.perf_counter()

    def _episode_end(self, ep: Any, writer: Any, taught: bool = False) -> None:
        """Count a finished episode and write its row; one the teacher drove (``taught``)
        moves neither the success rate nor the curriculum, which measure the learner."""
        c = self.counters
        c.episodes += 1
        if not taught:
            self.outcomes.append(ep.outcome)
            if self.curriculum is not None:  # episodes begun before a goal change are ignored
                self.curriculum.observe(ep.outcome, ep.goal)
            if self.reach is not None and self.reach.observe(ep.outcome):
                self.logger.write(f"curriculum stage {self.reach.stage}: reach "
                                  f"{self.reach.max_distance:.0f} m at {c.env_steps} steps, "
                                  f"{c.episodes} episodes")
        w, r = ep.preference, ep.vector_return
        writer.writerow([c.episodes, c.env_steps, ep.outcome, ep.steps,
                         f"{ep.goal[0]:.2f}", f"{ep.goal[1]:.2f}",
                         self.stage,
                         *(f"{x:.3f}" for x in w), *(f"{x:.2f}" for x in r), ep.scenario,
                         "teacher" if taught else "learner"])
