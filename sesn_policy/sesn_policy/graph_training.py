"""Training over the ROS graph (DESIGN.md section 5): the in-process learner fed by the sim node.

``GraphVectorEnv`` is a one-world stand-in for ``sesn.env.VectorFactoryNav`` whose world is the
sim node in lockstep: ``step`` publishes /cmd_vel and waits for the next (scan, odom) pair or the
/episode message; the observation is built exactly as the policy node builds it
(``sesn_policy.controller.build_observation``) and the vector reward is recomputed from the
messages with ``sesn.reward.vector_reward`` (eqs. 13-19). Each episode starts with a goal from
the curriculum node's /next_goal (given the last outcome) and /reset_episode on the sim.
``GraphTrainer`` is ``sesn.training.trainer.Trainer`` with this env (same agent, replay,
checkpoints; the curriculum runs in the node, so the trainer's own is off).

Approximations (documented in docs/nodes.md): the terminal scan is not published, so the final
observation of an episode reuses the previous scan with the final pose; l_min comes from the
float32 LaserScan ranges.
"""

from __future__ import annotations

import math
import time
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from sesn_bringup.exit_status import stopped_cleanly
from sesn_bringup.qos import EPISODES, LATCHED, STREAM

from sesn.env import action_to_command
from sesn.observation import HISTORY_LAGS, LIDAR_RANGE
from sesn.reward import RewardParams, proximity_range, vector_reward
from sesn.ros_bag import outcome_metrics
from sesn.training.trainer import Trainer
from sesn.world.robot import V_MAX
from sesn.world.scenario import load_scenario
from sesn_msgs.msg import EpisodeOutcome, People, Preference
from sesn_msgs.srv import NextGoal, ResetEpisode
from sesn_policy import conversions as conv
from sesn_policy.controller import Pose2D, build_observation, check_people, check_ranges


class GraphError(RuntimeError):
    """The graph did not answer (a node is missing or died)."""


class GraphVectorEnv:
    """One world over the graph with the VectorFactoryNav interface the Trainer uses."""

    num_envs = 1

    def __init__(self, node: Any, executor: Any, scenario: str, preference_sampler: Any,
                 seed: int = 0, reward_params: RewardParams | None = None,
                 timeout: float = 30.0, lidar_range: float = LIDAR_RANGE) -> None:
        self.node, self.executor = node, executor
        self.max_range = float(lidar_range)
        """The sim node's LiDAR range (its ``lidar_range`` parameter), metres."""
        self.scenario = load_scenario(scenario)
        self.sample_w = preference_sampler
        self.rng = np.random.default_rng(seed)
        self.params = reward_params or RewardParams()
        if self.params.comfort != "nearest":
            raise ValueError(f"reward comfort {self.params.comfort!r} needs the footprint's "
                             "distance to each person, which the graph trainer does not "
                             "recompute from /people; training over the graph supports "
                             "comfort 'nearest' only")
        self.timeout = timeout
        self.cmd_pub = node.create_publisher(Twist, "/cmd_vel", STREAM)
        self.pref_pub = node.create_publisher(Preference, "/preference", LATCHED)
        self.scans: dict[int, np.ndarray] = {}
        self.odoms: dict[int, Pose2D] = {}
        self.people: dict[int, np.ndarray] = {}
        self.outcomes: list[EpisodeOutcome] = []
        node.create_subscription(LaserScan, "/scan", self._on_scan, STREAM)
        node.create_subscription(Odometry, "/odom", self._on_odom, STREAM)
        node.create_subscription(People, "/people", self._on_people, STREAM)
        node.create_subscription(EpisodeOutcome, "/episode", self.outcomes.append, EPISODES)
        self.reset_client = node.create_client(ResetEpisode, "/reset_episode")
        self.goal_client = node.create_client(NextGoal, "/next_goal")
        self.stamp = -1
        self.ranges = np.zeros(0)
        self.prev_ranges: np.ndarray | None = None
        self.pose = Pose2D(0.0, 0.0, 0.0, 0.0, 0.0)
        self.positions: deque[tuple[float, float]] = deque(maxlen=max(HISTORY_LAGS) + 1)
        """This episode's last positions, one per step (the observation's HISTORY)."""
        self.goal = (0.0, 0.0)
        self.w = np.zeros(3)
        self.last_outcome: EpisodeOutcome | None = None

    # -- Trainer interface -----------------------------------------------------------------------
    @property
    def preferences(self) -> np.ndarray:
        return self.w[None].copy()

    def set_task(self, i: int, goal: Any = None, start: Any = None, preference: Any = None) -> None:
        """Goals come from the curriculum node; kept for interface compatibility."""

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self._wait(lambda: self.reset_client.service_is_ready()
                   and self.goal_client.service_is_ready(), 60.0, "sim and curriculum services")
        return self._start_episode()[None], {"preferences": self.preferences}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                 np.ndarray, dict[str, Any]]:
        v, phi = action_to_command(np.asarray(actions, dtype=np.float64).reshape(-1)[:2])
        prev_pose, prev_dist = self.pose, self._dist(self.pose)
        n_out = len(self.outcomes)
        self.cmd_pub.publish(conv.twist(float(v), float(phi)))
        self._wait(lambda: len(self.outcomes) > n_out or self._pair_after(self.stamp) is not None,
                   self.timeout, "the next observation")
        ended = len(self.outcomes) > n_out
        if ended:
            msg = self.outcomes[-1]
            end = conv.stamp_ns(msg.header.stamp)
            self.pose = self.odoms.get(end, self.pose)  # the final pose (its scan is not sent)
            ranges = self.ranges
            people = self.people.get(end, self.people.get(self.stamp))
        else:
            self.stamp = self._pair_after(self.stamp)  # type: ignore[assignment]
            ranges, self.pose = self.scans[self.stamp], self.odoms[self.stamp]
            people = self.people.get(self.stamp)
        r = vector_reward(proximity_range(ranges, self.params), self.pose.v, self.pose.phi,
                          prev_pose.v, prev_pose.phi, prev_dist, self._dist(self.pose),
                          self.scenario.speed_limit_at(self.pose.x, self.pose.y, V_MAX),
                          self.params).astype(np.float32)[None]
        self.positions.append((self.pose.x, self.pose.y))
        obs = build_observation(ranges, self.ranges if not ended else self.prev_ranges,
                                self.pose, self.goal, self.w, self.positions, self.max_range,
                                people)
        info: dict[str, Any] = {"final_obs": np.zeros((1, obs.size), np.float32),
                                "episodes": [None], "outcomes": ["running"]}
        term = np.zeros(1, dtype=bool)
        trunc = np.zeros(1, dtype=bool)
        if ended:
            metrics = outcome_metrics(msg)
            term[0] = metrics.outcome in ("success", "collision")
            trunc[0] = metrics.outcome == "timeout"
            info["final_obs"][0] = obs
            info["episodes"] = [metrics]
            info["outcomes"] = [metrics.outcome]
            self.last_outcome = msg
            obs = self._start_episode()
        else:
            self.prev_ranges, self.ranges = self.ranges, ranges
        return obs[None], r, term, trunc, info

    def close(self) -> None:
        """Nothing to release (the node belongs to the caller)."""

    # -- internals -------------------------------------------------------------------------------
    def _on_scan(self, msg: LaserScan) -> None:
        try:
            self.scans[conv.stamp_ns(msg.header.stamp)] = check_ranges(conv.scan_ranges(msg),
                                                                       self.max_range)
        except ValueError as exc:
            self.node.get_logger().error(f"rejected /scan: {exc}")

    def _on_odom(self, msg: Odometry) -> None:
        self.odoms[conv.stamp_ns(msg.header.stamp)] = conv.odom_pose(msg)

    def _on_people(self, msg: People) -> None:
        try:
            self.people[conv.stamp_ns(msg.header.stamp)] = check_people(conv.people_rows(msg))
        except ValueError as exc:
            self.node.get_logger().error(f"rejected /people: {exc}")

    def _pair_after(self, stamp: int) -> int | None:
        later = [s for s in self.scans if s > stamp and s in self.odoms]
        return min(later) if later else None

    def _dist(self, pose: Pose2D) -> float:
        return math.hypot(self.goal[0] - pose.x, self.goal[1] - pose.y)

    def _wait(self, done: Any, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not done():
            if time.monotonic() > deadline:
                raise GraphError(f"no answer from the graph within {timeout} s: waiting for {what}")
            self.executor.spin_once(timeout_sec=0.05)

    def _call(self, client: Any, request: Any, what: str) -> Any:
        future = client.call_async(request)
        self._wait(future.done, self.timeout, what)
        return future.result()

    def _start_episode(self) -> np.ndarray:
        request = NextGoal.Request(has_outcome=self.last_outcome is not None)
        if self.last_outcome is not None:
            request.last_outcome = self.last_outcome
        answer = self._call(self.goal_client, request, "/next_goal")
        self.goal = (float(answer.goal.x), float(answer.goal.y))
        self.w = np.asarray(self.sample_w(self.rng), dtype=np.float64)
        self.pref_pub.publish(Preference(safety=float(self.w[0]), efficiency=float(self.w[1]),
                                         smoothness=float(self.w[2])))
        reset = ResetEpisode.Request(seed=int(self.rng.integers(2**31)), use_goal=True)
        reset.goal.x, reset.goal.y = self.goal
        self.scans.clear()
        self.odoms.clear()
        self.people.clear()
        if not self._call(self.reset_client, reset, "/reset_episode").success:
            raise GraphError(f"the sim rejected the goal {self.goal}")
        self._wait(lambda: self._pair_after(self.stamp) is not None, self.timeout,
                   "the first observation of the episode")
        self.stamp = self._pair_after(self.stamp)  # type: ignore[assignment]
        self.ranges, self.pose = self.scans[self.stamp], self.odoms[self.stamp]
        self.prev_ranges = None
        self.positions.clear()
        self.positions.append((self.pose.x, self.pose.y))
        return build_observation(self.ranges, None, self.pose, self.goal, self.w, self.positions,
                                 self.max_range, self.people.get(self.stamp))


class GraphTrainer(Trainer):
    """The in-process Trainer with its worlds replaced by the graph (see the module docstring)."""

    def __init__(self, cfg: Any, method: str, seed: int, out: Path, node: Any, executor: Any,
                 **kwargs: Any) -> None:
        if cfg.env.num_envs != 1:
            raise ValueError("training over the graph runs one world: set env.num_envs to 1")
        self._graph = (node, executor)
        super().__init__(cfg, method, seed, out, **kwargs)
        self.curriculum = None  # the curriculum node chooses the goals

    def _make_env(self, seed: int) -> Any:
        node, executor = self._graph
        params = RewardParams(**self.env_reward) if self.env_reward else None
        return GraphVectorEnv(node, executor, self.cfg.env.scenario, self.sample_w, seed, params,
                              lidar_range=self.cfg.env.lidar_range)


def train_over_graph(cfg: Any, method: str, seed: int, out: str | Path, start_nodes: bool = True,
                     **trainer_kwargs: Any) -> dict[str, Any]:
    """``sesn train --backend ros``: start the sim (lockstep) and curriculum nodes as processes,
    train with GraphTrainer, stop them. ``env.num_envs`` is forced to 1 (one sim node)."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from sesn_bringup.up import Stack

    out = Path(out)
    cfg.env.num_envs = 1
    stack = Stack(log_dir=out / "node_logs", echo=False)
    if start_nodes:
        stack.start("sim", {"scenario": cfg.env.scenario, "mode": "lockstep", "seed": seed,
                            "wait_for_goal": True, "markers_every": 0,
                            "lidar_range": float(cfg.env.lidar_range)})
        stack.start("curriculum", {"scenario": cfg.env.scenario, "seed": seed,
                                   "checkpoint": str((out / "checkpoint.pt").resolve()),
                                   "candidates": cfg.curriculum.candidates,
                                   "tests": cfg.curriculum.tests,
                                   "window": cfg.curriculum.window,
                                   "successes": cfg.curriculum.successes})
    context = Context()
    rclpy.init(context=context)
    node = Node("sesn_trainer", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        trainer = GraphTrainer(cfg, method, seed, out, node, executor, **trainer_kwargs)
        return trainer.train()
    finally:
        node.destroy_node()
        executor.shutdown()
        context.try_shutdown()
        codes = stack.stop()
        bad = {n: c for n, c in codes.items() if not stopped_cleanly(c)}
        if bad:
            print(f"sesn train --backend ros: nodes exited with {bad}; logs in "
                  f"{out / 'node_logs'}", flush=True)
