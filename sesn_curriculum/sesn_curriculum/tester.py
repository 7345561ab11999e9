"""Candidate testing for the curriculum node (no ROS): the current checkpoint in VectorFactoryNav.

The checkpoint file is re-read whenever its modification time changes, so the curriculum always
tests the policy the trainer wrote last.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from sesn.evaluation import Task, make_vector_env, run_tasks
from sesn.preferences import sample_paper_preference


class CheckpointTester:
    """``test_fn`` of ``sesn.curriculum.Curriculum.next_goal``: M rollouts per goal."""

    def __init__(self, checkpoint: str, scenario: Any, tests: int, num_envs: int,
                 seed: int = 0) -> None:
        self.checkpoint = checkpoint
        self.scenario = scenario
        self.tests = tests
        self.num_envs = num_envs
        self.rng = np.random.default_rng(seed)
        self.policy: Any = None
        self.loaded: tuple[str, float] | None = None
        self.venv: Any = None

    def path(self) -> Path:
        from sesn.agents import DEFAULT_WEIGHTS

        return Path(self.checkpoint) if self.checkpoint else DEFAULT_WEIGHTS

    def current_policy(self) -> Any:
        """The policy of the checkpoint as it is on disk now (raises CheckpointError)."""
        from sesn.agents import load_policy

        path = self.path()
        stamp = (str(path), path.stat().st_mtime if path.exists() else -1.0)
        if self.policy is None or stamp != self.loaded:
            self.policy = load_policy(path)
            self.loaded = stamp
        return self.policy

    def __call__(self, goals: np.ndarray) -> list[list[Any]]:
        policy = self.current_policy()
        m = self.tests
        if self.venv is None or self.venv.world.options.lidar_range != policy.lidar_range:
            seed = int(self.rng.integers(1 << 30))
            self.venv = make_vector_env(self.scenario, self.num_envs, seed,
                                        world_options=policy.world_options)
        tasks = [Task(goal=(float(g[0]), float(g[1])),
                      preference=tuple(float(x) for x in sample_paper_preference(self.rng)))
                 for g in goals for _ in range(m)]
        eps = run_tasks(policy.act, tasks, venv=self.venv, seed=int(self.rng.integers(1 << 30)))
        return [eps[i * m:(i + 1) * m] for i in range(len(goals))]
