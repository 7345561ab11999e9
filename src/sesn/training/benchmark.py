"""Throughput benchmark of the learning side (speed is measured here, never in unit tests).

    python -m sesn.training.benchmark --config fast [--seconds 10]

Prints, for the config's networks and worlds: environment steps per second of the vectorised
training worlds under random actions, gradient updates per second, the latency of
``Policy.act`` on one observation, and the end-to-end throughput of the real trainer loop
(env steps/s and updates/s), together with the machine's load average, since the 2 cores are
shared with other work.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sesn.observation import OBS_DIM
from sesn.training.config import TrainConfig


def bench_env(cfg: TrainConfig, seconds: float) -> float:
    from sesn.env import VectorFactoryNav

    n = cfg.env.num_envs
    venv = VectorFactoryNav(n, scenario=cfg.env.scenario, seed=0)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(20):
        venv.step(rng.uniform(-1, 1, (n, 2)).astype(np.float32))
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        venv.step(rng.uniform(-1, 1, (n, 2)).astype(np.float32))
        steps += n
    return steps / (time.perf_counter() - t0)


def bench_updates(cfg: TrainConfig, seconds: float) -> float:
    """Updates per second at the config's own mini-batch size."""
    return bench_learner(cfg, cfg.run.batch_size, seconds)


def sgemm_gflops(threads: int, size: int = 1024, seconds: float = 2.0) -> float:
    """The machine's float32 matrix-multiply rate (GFLOP/s) on ``threads`` torch threads."""
    old = torch.get_num_threads()
    torch.set_num_threads(threads)
    a, b = torch.randn(size, size), torch.randn(size, size)
    for _ in range(3):
        torch.mm(a, b)
    k, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        torch.mm(a, b)
        k += 1
    dt = time.perf_counter() - t0
    torch.set_num_threads(old)
    return 2.0 * size**3 * k / dt / 1e9


def trunk_flops(cfg: TrainConfig, critic: bool) -> float:
    """Multiply-add FLOPs of one forward pass of one actor or critic trunk for one sample."""
    net = cfg.td3.network
    beams = 180 // net.scan_pool
    flops = 2 * 2 * beams * net.scan_features
    width = 2 * net.scan_features + 4 + (3 if net.use_preference else 0) + (2 if critic else 0)
    for h in net.hidden:
        flops += 2 * width * h
        width = h
    outputs = (3 if cfg.td3.critic == "vector" else 1) if critic else 2
    return float(flops + 2 * width * outputs)


def update_flops(cfg: TrainConfig, batch: int) -> float:
    """Estimated FLOPs of one TD3 update (backward = 2 x forward): target actor and critics,
    critic forward and backward, and the delayed actor step's share."""
    a, q = trunk_flops(cfg, False), trunk_flops(cfg, True)
    n = cfg.td3.n_critics
    per_critic_step = a + n * q + 3 * n * q
    per_actor_step = 3 * a + 3 * n * q
    return batch * (per_critic_step + per_actor_step / cfg.td3.actor_update_every)


def bench_learner(cfg: TrainConfig, batch: int, seconds: float, device: str = "cpu",
                  bf16: bool = False) -> float:
    """Updates per second of the config's agent at mini-batch ``batch`` (optionally under
    bfloat16 autocast)."""
    from sesn.agents import make_agent
    from sesn.training.buffer import ReplayBuffer

    rng = np.random.default_rng(0)
    n = 20_000
    buf = ReplayBuffer(n)
    buf.add(rng.random((n, OBS_DIM), dtype=np.float32),
            rng.uniform(-1, 1, (n, 2)).astype(np.float32),
            rng.normal(size=(n, 3)).astype(np.float32),
            rng.random((n, OBS_DIM), dtype=np.float32), rng.random(n) < 0.01)
    agent = make_agent("sesn", cfg.td3, cfg.ddpg, device)
    dev = torch.device(device)

    def one() -> None:
        b = buf.sample(batch, rng, relabel_fraction=0.0)
        b = b.to(dev)
        with torch.autocast(dev.type, dtype=torch.bfloat16, enabled=bf16):
            agent.update(b)

    for _ in range(5):
        one()
    k, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        one()
        k += 1
    if dev.type == "cuda":
        torch.cuda.synchronize()
    return k / (time.perf_counter() - t0)


def learner_report(cfg: TrainConfig, seconds: float, batches: list[int], device: str = "cpu",
                   ) -> dict[str, Any]:
    """``sesn bench learner``: updates/s and the share of the sgemm peak, per mini-batch and
    precision, and how long the config's updates take at each setting."""
    threads = max(1, cfg.run.torch_threads)
    torch.set_num_threads(threads)
    peak = sgemm_gflops(threads) if device == "cpu" else float("nan")
    total_updates = cfg.run.total_env_steps * cfg.run.updates_per_step
    samples = total_updates * cfg.run.batch_size
    rows = []
    for batch in batches:
        for bf16 in (False, True):
            ups = bench_learner(cfg, batch, seconds, device, bf16)
            gflops = update_flops(cfg, batch) * ups / 1e9
            # the same number of sampled transitions as the config, in batches of this size
            minutes = samples / batch / ups / 60.0
            rows.append({"batch": batch, "bf16": bf16, "updates_per_s": ups,
                         "samples_per_s": ups * batch, "gflops": gflops,
                         "peak_fraction": gflops / peak if peak == peak else float("nan"),
                         "learner_minutes_for_config_samples": minutes})
    return {"device": device, "torch_threads": threads, "sgemm_gflops": peak,
            "config_updates": total_updates, "config_batch": cfg.run.batch_size,
            "rows": rows, "load_average": os.getloadavg()[0]}


def bench_act(cfg: TrainConfig) -> float:
    from sesn.agents.networks import Actor
    from sesn.agents.policy import Policy

    policy = Policy(Actor(cfg.td3.network), "sesn")
    obs = np.random.default_rng(0).random(OBS_DIM, dtype=np.float32)
    for _ in range(100):
        policy.act(obs)
    n = 2000
    t0 = time.perf_counter()
    for _ in range(n):
        policy.act(obs)
    return (time.perf_counter() - t0) / n * 1e3


def eval_rate(threads: int, episodes: int, policy_path: str, scenario: str = "difficult") -> float:
    """Episodes per second of ``run_tasks`` (the evaluations' loop) with the policy at
    ``policy_path`` on ``threads`` torch threads. Module-level so a spawned process can run it."""
    from sesn.agents import load_policy
    from sesn.evaluation import Task, run_tasks

    torch.set_num_threads(threads)
    policy = load_policy(policy_path)
    tasks = [Task() for _ in range(episodes)]
    run_tasks(policy.act, tasks[:2], scenario, num_envs=2, world_options=policy.world_options)
    t0 = time.perf_counter()
    run_tasks(policy.act, tasks, scenario, num_envs=10, world_options=policy.world_options)
    return episodes / (time.perf_counter() - t0)


def eval_threads_report(episodes: int, policy_path: str,
                        scenario: str = "difficult") -> list[dict[str, Any]]:
    """``eval_rate`` per process with 1 thread and with one thread per core, each run alone
    and as two processes side by side (what running two evaluation commands at once does)."""
    import multiprocessing as mp

    cores = os.cpu_count() or 1
    rows: list[dict[str, Any]] = []
    ctx = mp.get_context("spawn")
    for threads in sorted({1, cores}):
        for procs in (1, 2):
            with ctx.Pool(procs) as pool:
                rates = pool.starmap(eval_rate,
                                     [(threads, episodes, policy_path, scenario)] * procs)
            rows.append({"threads": threads, "processes": procs,
                         "episodes_per_s": float(np.mean(rates))})
    return rows


def shield_report(policy_path: str, scenario: str, worlds: int, steps: int,
                  repeat: int = 3) -> dict[str, Any]:
    """Milliseconds per batch step of ``worlds`` worlds: the env step, the actor's forward
    pass, the safety filter of each shape (``sesn.agents.shield``) and the waypoint planner
    (``sesn.agents.waypoints``, default settings, replayed from a fresh map over the rollout
    with its episode ends), measured on the observations, actions and poses of one recorded
    rollout of the policy (unfiltered, without the planner) so that every part sees the same
    states; medians of ``repeat`` passes. Their cost depends on how many returns are near and
    how many people are tracked, hence a rollout, not one observation."""
    import dataclasses

    from sesn.agents import load_policy
    from sesn.agents.shield import Shield, ShieldConfig
    from sesn.env import VectorFactoryNav

    policy = load_policy(policy_path, shield=False)
    venv = VectorFactoryNav(worlds, scenario, seed=0, world_options=policy.world_options,
                            record_trajectory=False)
    obs, _ = venv.reset(seed=0)
    observations, actions, odometry, ends = [], [], [], []
    t_env = 0.0
    for _ in range(steps):
        a = policy.act(obs)
        observations.append(obs.copy())
        actions.append(a)
        odometry.append(venv.odometry())
        t0 = time.perf_counter()
        obs, _, _, _, info = venv.step(a)
        t_env += time.perf_counter() - t0
        ends.append([i for i, ep in enumerate(info["episodes"]) if ep is not None])

    def per_step(fn: Any) -> float:
        fn(observations[0], actions[0])  # compile / warm up outside the clock
        runs = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            for o, a in zip(observations, actions, strict=True):
                fn(o, a)
            runs.append((time.perf_counter() - t0) / steps * 1e3)
        return float(np.median(runs))

    shields = {shape: Shield(dataclasses.replace(ShieldConfig(), shape=shape),
                             policy.lidar_range) for shape in ("circle", "box")}
    rows = {"env step": t_env / steps * 1e3,
            "actor forward": per_step(lambda o, a: policy.act(o))}
    for shape, shield in shields.items():
        rows[f"filter ({shape})"] = per_step(shield.filter)
    rows["waypoint planner"] = _planner_ms(observations, odometry, ends, policy.lidar_range,
                                           repeat)
    changed = {shape: sh.changed / max(sh.steps, 1) for shape, sh in shields.items()}
    return {"ms_per_step": rows, "changed": changed, "worlds": worlds, "steps": steps}


def _planner_ms(observations: list[np.ndarray], odometry: list[Any], ends: list[list[int]],
                lidar_range: float, repeat: int) -> float:
    """Milliseconds per batch step of ``WaypointPlanner.steer`` replayed over a rollout, each
    pass from fresh maps (the first pass also compiles)."""
    from sesn.agents.waypoints import WaypointConfig, WaypointPlanner

    def replay() -> float:
        planner = WaypointPlanner(len(observations[0]), WaypointConfig(), lidar_range)
        t0 = time.perf_counter()
        restarted: list[int] = []
        for o, (poses, goals), ended in zip(observations, odometry, ends, strict=True):
            planner.steer(o, poses, goals, restarted=restarted)
            restarted = ended
        return (time.perf_counter() - t0) / len(observations) * 1e3

    replay()  # compile / warm up
    return float(np.median([replay() for _ in range(repeat)]))


def bench_trainer(cfg: TrainConfig, steps: int) -> dict[str, float]:
    from sesn.training.trainer import Trainer

    cfg.run.total_env_steps = steps
    cfg.run.random_steps = min(cfg.run.random_steps, steps // 4)
    cfg.run.learning_starts = cfg.run.random_steps
    cfg.run.save_buffer = False
    cfg.run.log_every_steps = steps + 1
    with tempfile.TemporaryDirectory() as out:
        trainer = Trainer(cfg, "sesn", 0, Path(out), progress=False)
        t0 = time.perf_counter()
        s = trainer.train()
        dt = time.perf_counter() - t0
    return {"env_steps_per_s": s["env_steps"] / dt, "updates_per_s": s["updates"] / dt,
            "wall_s": dt, "env_steps": s["env_steps"], "updates": s["updates"]}


def main(argv: list[str] | None = None) -> int:
    from sesn.training.config import load_config

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="fast")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--trainer-steps", type=int, default=40_000)
    args = ap.parse_args(argv)
    cfg = load_config(args.config)
    torch.set_num_threads(cfg.run.torch_threads)
    result = {
        "config": args.config,
        "num_envs": cfg.env.num_envs,
        "hidden": list(cfg.td3.network.hidden),
        "batch_size": cfg.run.batch_size,
        "torch_threads": cfg.run.torch_threads,
        "load_average_before": os.getloadavg()[0],
        "env_steps_per_s_random_actions": bench_env(cfg, args.seconds),
        "updates_per_s": bench_updates(cfg, args.seconds),
        "policy_act_ms_one_obs": bench_act(cfg),
    }
    if args.trainer_steps > 0:
        result["trainer"] = bench_trainer(cfg, args.trainer_steps)
    result["load_average_after"] = os.getloadavg()[0]
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
