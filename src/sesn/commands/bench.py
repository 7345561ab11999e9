"""``sesn bench sim``: simulator throughput on a scenario (default: the difficult map);
``sesn bench learner``: the learner's updates per second and its share of the sgemm peak;
``sesn bench eval``: evaluation episodes per second with 1 and with all torch threads, one
process alone and two side by side (why the evaluation commands default to --torch-threads 1).

Prints env-steps per second for 1, 16 and 64 worlds (people moving, FCL checks on, the
observation and vector reward computed, auto-reset), LiDAR scans per second (compiled kernel,
batched kernel, numpy reference), the share of a 16-world step spent in LiDAR, people, FCL and
Python glue, and the memory of 64 worlds. The robots follow a smooth random "wander" policy,
so some episodes end in collisions and exercise the resets. Run it on an idle machine
(``nice`` it on a shared one); figures vary with load.
"""

from __future__ import annotations

import argparse
import gc
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from sesn.world.scenario import Scenario


def _rss_mb() -> float:
    """Resident set size of this process in MiB (Linux /proc)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def _wander(rng: np.random.Generator, n: int, prev: np.ndarray) -> np.ndarray:
    """Smooth random actions: mostly forward, slowly varying turn rate."""
    a = prev + rng.normal(0.0, 0.15, size=(n, 2))
    a[:, 0] = np.clip(a[:, 0], 0.0, 1.0)
    a[:, 1] = np.clip(a[:, 1], -0.8, 0.8)
    return a.astype(np.float32)


def bench_env(scenario: str, n: int, steps: int, seed: int = 0, fcl_gate: bool = True,
              parallel: bool = False, noise: float = 0.0) -> dict[str, float]:
    """env-steps/s of VectorFactoryNav(n) plus the in-run split kernel / FCL / rest."""
    from sesn.env import VectorFactoryNav
    from sesn.world.sim import WorldOptions

    opts = WorldOptions(fcl_gate=fcl_gate, parallel=parallel)
    venv = VectorFactoryNav(n, scenario, seed=seed, world_options=opts, lidar_noise_std=noise,
                            lidar_dropout=noise)
    venv.reset()
    rng = np.random.default_rng(seed)
    acts = np.zeros((n, 2), np.float32)
    world = venv.world
    for _ in range(20):  # warm-up (compilation is cached, but first calls allocate)
        acts = _wander(rng, n, acts)
        venv.step(acts)
    fcl_time = [0.0]
    kernel_time = [0.0]
    orig_check = world._check_collisions
    orig_step = world.step

    def timed_check(idx: np.ndarray) -> None:
        t0 = time.perf_counter()
        orig_check(idx)
        fcl_time[0] += time.perf_counter() - t0

    def timed_step(v: np.ndarray, phi: np.ndarray) -> None:
        t0 = time.perf_counter()
        orig_step(v, phi)
        kernel_time[0] += time.perf_counter() - t0

    world._check_collisions = timed_check  # type: ignore[method-assign]
    world.step = timed_step  # type: ignore[method-assign]
    q0 = world.fcl_queries
    episodes = 0
    action_seq = []
    for _ in range(steps):
        acts = _wander(rng, n, acts)
        action_seq.append(acts)
    gc.collect()
    t0 = time.perf_counter()
    for k in range(steps):
        _, _, term, trunc, _ = venv.step(action_seq[k])
        episodes += int(np.count_nonzero(term | trunc))
    total = time.perf_counter() - t0
    world._check_collisions = orig_check  # type: ignore[method-assign]
    world.step = orig_step  # type: ignore[method-assign]
    fcl = fcl_time[0]
    return {"n": n, "steps_per_s": n * steps / total, "total_s": total,
            "kernel_s": kernel_time[0] - fcl, "fcl_s": fcl,
            "glue_s": total - kernel_time[0], "episodes": episodes,
            "fcl_queries_per_step": (world.fcl_queries - q0) / (n * steps)}


def bench_gym_env(scenario: str, steps: int) -> float:
    """Steps per second of the Gymnasium FactoryNavEnv (one world, resets included)."""
    from sesn.env import FactoryNavEnv

    env = FactoryNavEnv(scenario)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = np.zeros((1, 2), np.float32)
    seq = []
    for _ in range(steps):
        acts = _wander(rng, 1, acts)
        seq.append(acts[0])
    t0 = time.perf_counter()
    for a in seq:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


def _free_poses(scn: Scenario, rng: np.random.Generator, count: int) -> np.ndarray:
    poses: list[tuple[float, float, float]] = []
    while len(poses) < count:
        x = rng.uniform(scn.bounds[0], scn.bounds[2])
        y = rng.uniform(scn.bounds[1], scn.bounds[3])
        if scn.static_clearance(x, y) > 0.4:
            poses.append((x, y, rng.uniform(-math.pi, math.pi)))
    return np.array(poses)


def bench_lidar(scenario: str, seconds: float = 1.0) -> dict[str, float]:
    """Scans per second: compiled per call, compiled batch of 64, numpy reference."""
    from sesn.world.lidar import (
        LIDAR_RANGE,
        N_BEAMS,
        scan_batch,
        scan_batch_parallel,
        scan_into,
        scan_reference,
    )
    from sesn.world.scenario import load_scenario

    scn = load_scenario(scenario)
    rng = np.random.default_rng(0)
    poses = _free_poses(scn, rng, 64)
    p = max(1, len(scn.people))
    people = rng.uniform([scn.bounds[0], scn.bounds[1]], [scn.bounds[2], scn.bounds[3]],
                         size=(64, p, 2))
    pr = np.full(p, 0.25)
    room, boxes, circles = scn.room_array(), scn.boxes_array(), scn.circles_array()
    out = np.empty(N_BEAMS)

    def rate(fn: Callable[[int], None], per_call: int) -> float:
        fn(0)
        count = 0
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            fn(count)
            count += 1
        return count * per_call / (time.perf_counter() - t0)

    def single(k: int) -> None:
        w = k % 64
        scan_into(out, poses[w, 0], poses[w, 1], poses[w, 2], room, boxes, circles, people[w],
                  pr, LIDAR_RANGE)

    def batch(k: int) -> None:
        scan_batch(poses, room, boxes, circles, people, pr, LIDAR_RANGE)

    def batch_parallel(k: int) -> None:
        scan_batch_parallel(poses, room, boxes, circles, people, pr, LIDAR_RANGE)

    def reference(k: int) -> None:
        w = k % 64
        scan_reference(poses[w], room, boxes, circles, people[w], pr)

    return {"compiled": rate(single, 1), "compiled_batch64": rate(batch, 64),
            "compiled_batch64_parallel": rate(batch_parallel, 64),
            "numpy_reference": rate(reference, 1),
            "primitives": float(len(boxes) * 4 + 4 + len(circles) + p)}


def component_split(scenario: str, n: int, steps: int = 300) -> dict[str, float]:
    """Per-world-step seconds of the people kernel and the LiDAR kernel alone (serial)."""
    from sesn.env import VectorFactoryNav
    from sesn.world import kernels
    from sesn.world.lidar import scan_into
    from sesn.world.robot import DT

    venv = VectorFactoryNav(n, scenario, seed=1)
    venv.reset()
    w = venv.world
    c = w.crowd
    pose = w.pose.copy()
    ppos, pvel = w.people_pos.copy(), w.people_vel.copy()
    pwp, pdir = w.people_wp.copy(), w.people_dir.copy()
    kernels.people_only(pose, ppos, pvel, pwp, pdir, c.route_points, c.route_offsets, c.loop,
                        c.speed, c.radius, c.reactive, w.room, w.boxes, w.circles, w.sf_params,
                        DT)
    t0 = time.perf_counter()
    for _ in range(steps):
        kernels.people_only(pose, ppos, pvel, pwp, pdir, c.route_points, c.route_offsets,
                            c.loop, c.speed, c.radius, c.reactive, w.room, w.boxes, w.circles,
                            w.sf_params, DT)
    people_s = (time.perf_counter() - t0) / (steps * n)
    out = np.empty(w.scans.shape[1])
    t0 = time.perf_counter()
    for _ in range(steps):
        for k in range(n):
            scan_into(out, pose[k, 0], pose[k, 1], pose[k, 2], w.room, w.boxes, w.circles,
                      ppos[k], c.radius, w.options.lidar_range)
    lidar_s = (time.perf_counter() - t0) / (steps * n)
    return {"people_s": people_s, "lidar_s": lidar_s}


_MEMORY_PROBE = """
import sys, numpy as np
from sesn.commands.bench import _rss_mb, _wander
from sesn.env import VectorFactoryNav
import sesn.world.kernels, sesn.world.stepper
before = _rss_mb()
venv = VectorFactoryNav(int(sys.argv[2]), sys.argv[1], seed=3)
venv.reset()
acts = np.zeros((venv.num_envs, 2), np.float32)
rng = np.random.default_rng(0)
for _ in range(200):
    acts = _wander(rng, venv.num_envs, acts)
    venv.step(acts)
print(before, _rss_mb())
"""


def _memory_of_worlds(scenario: str, n: int) -> tuple[float, float]:
    """RSS (MiB) of a fresh interpreter after the imports, and after stepping n worlds."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", _MEMORY_PROBE, scenario, str(n)], check=True,
                         capture_output=True, text=True).stdout.split()
    return float(out[0]), float(out[1])


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("target", choices=["sim", "learner", "eval", "shield"],
                        help="what to benchmark")
    parser.add_argument("--config", default="factory",
                        help="learner: the training config whose networks are measured")
    parser.add_argument("--batches", type=int, nargs="+", default=[256, 1024],
                        help="learner: mini-batch sizes to measure")
    parser.add_argument("--seconds", type=float, default=5.0,
                        help="learner: seconds per measurement")
    parser.add_argument("--device", default="auto", help="learner: auto, cpu or cuda[:N]")
    parser.add_argument("--scenario", default="difficult", help="scenario name or file")
    parser.add_argument("--steps", type=int, default=1000, help="batch steps per measurement")
    parser.add_argument("--worlds", type=int, nargs="+", default=[1, 16, 64],
                        help="batch sizes to measure")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per env-steps measurement (the median is printed)")
    parser.add_argument("--lidar-seconds", type=float, default=1.0,
                        help="seconds per LiDAR measurement")
    parser.add_argument("--episodes", type=int, default=20,
                        help="eval: episodes (on --scenario) per process and measurement")
    parser.add_argument("--policy", default=None,
                        help="eval, shield: policy file (default: the shipped weights)")
    parser.add_argument("--expert-episodes", type=int, default=100,
                        help="episodes of the scripted reference driver per test map (0: skip)")


def run_learner(args: argparse.Namespace) -> int:
    from sesn.agents import resolve_device
    from sesn.training.benchmark import learner_report
    from sesn.training.config import load_config

    cfg = load_config(args.config)
    device = resolve_device(args.device)
    rep = learner_report(cfg, args.seconds, args.batches, device)
    net = cfg.td3.network
    print(f"sesn bench learner: config {args.config} (hidden {list(net.hidden)}, "
          f"{cfg.td3.critic} critic), device {device}, torch threads {rep['torch_threads']}, "
          f"load average {rep['load_average']:.2f}")
    print(f"sgemm peak (1024 x 1024 float32, same threads): {rep['sgemm_gflops']:.1f} GFLOP/s")
    print(f"config: {rep['config_updates']:,.0f} updates of batch {rep['config_batch']}")
    print(f"{'batch':>6} {'bf16':>5} {'updates/s':>10} {'samples/s':>10} {'GFLOP/s':>8} "
          f"{'of peak':>8} {'learner min for the config':>27}")
    base = rep["rows"][0]["samples_per_s"]
    for r in rep["rows"]:
        print(f"{r['batch']:>6} {'yes' if r['bf16'] else 'no':>5} {r['updates_per_s']:>10.1f} "
              f"{r['samples_per_s']:>10,.0f} {r['gflops']:>8.2f} {r['peak_fraction']:>8.1%} "
              f"{r['learner_minutes_for_config_samples']:>27.1f}"
              f"   ({r['samples_per_s'] / base:.2f}x samples/s of the first row)")
    print("(GFLOP/s from an analytic count of the networks' multiply-adds, backward = 2 x "
          "forward; the minutes keep the config's sampled transitions, in batches of this size)")
    return 0


def run_eval(args: argparse.Namespace) -> int:
    import os

    from sesn.agents import DEFAULT_WEIGHTS
    from sesn.training.benchmark import eval_threads_report

    policy = args.policy or str(DEFAULT_WEIGHTS)
    print(f"sesn bench eval: {args.episodes} episodes on {args.scenario} per process, policy "
          f"{policy}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    rows = eval_threads_report(args.episodes, policy, args.scenario)
    base = rows[0]["episodes_per_s"]
    print(f"{'torch threads':>13} {'processes':>9} {'episodes/s each':>16} "
          f"{'vs 1 thread alone':>18}")
    for r in rows:
        print(f"{r['threads']:>13} {r['processes']:>9} {r['episodes_per_s']:>16.2f} "
              f"{r['episodes_per_s'] / base:>18.2f}")
    return 0


def run_shield(args: argparse.Namespace) -> int:
    from sesn.agents import DEFAULT_WEIGHTS
    from sesn.torch_threads import set_torch_threads
    from sesn.training.benchmark import shield_report

    set_torch_threads(1)
    policy = args.policy or str(DEFAULT_WEIGHTS)
    worlds = args.worlds[0]
    rep = shield_report(policy, args.scenario, worlds, args.steps, args.repeat)
    print(f"sesn bench shield: {worlds} worlds on {args.scenario}, {args.steps} steps of "
          f"policy {policy} (unfiltered), 1 torch thread; median of {args.repeat} passes over "
          f"the recorded states")
    base = rep["ms_per_step"]["actor forward"]
    print(f"{'part':>16} {'ms per step':>12} {'vs actor forward':>17}")
    for part, ms in rep["ms_per_step"].items():
        print(f"{part:>16} {ms:>12.3f} {ms / base:>17.2f}")
    print("actions the filter replaced: " + ", ".join(
        f"{shape} {share:.1%}" for shape, share in rep["changed"].items()))
    return 0


def run(args: argparse.Namespace) -> int:
    if args.target == "learner":
        return run_learner(args)
    if args.target == "eval":
        return run_eval(args)
    if args.target == "shield":
        return run_shield(args)
    import numba

    print(f"sesn bench sim: scenario {args.scenario}, {args.steps} batch steps per size, "
          f"numba threads {numba.get_num_threads()}")
    print("\n== env-steps per second (people moving, FCL on, obs + vector reward, auto-reset)")
    print(f"(median of {args.repeat} runs, min-max in brackets)")
    print(f"{'worlds':>6} {'kernel':>9} {'env-steps/s':>12} {'min-max':>17} {'episodes':>9} "
          f"{'FCL queries/step':>17}")
    results = {}
    for n in args.worlds:
        steps = max(100, args.steps * 16 // n) if n > 16 else args.steps
        runs = sorted((bench_env(args.scenario, n, steps, seed=k) for k in range(args.repeat)),
                      key=lambda r: r["steps_per_s"])
        r = runs[len(runs) // 2]
        results[n] = r
        span = f"[{runs[0]['steps_per_s']:,.0f}-{runs[-1]['steps_per_s']:,.0f}]"
        print(f"{n:>6} {'serial':>9} {r['steps_per_s']:>12,.0f} {span:>17} {r['episodes']:>9} "
              f"{r['fcl_queries_per_step']:>17.3f}")
    for n in [m for m in args.worlds if m > 1]:
        r = bench_env(args.scenario, n, max(50, args.steps * 4 // n), parallel=True)
        print(f"{n:>6} {'parallel':>9} {r['steps_per_s']:>12,.0f}   (numba prange over worlds)")
    ungated = bench_env(args.scenario, 16, max(100, args.steps // 4), fcl_gate=False)
    print(f"{16:>6} {'serial':>9} {ungated['steps_per_s']:>12,.0f}   "
          f"(FCL query every step, no distance gate)")
    noisy = bench_env(args.scenario, 16, max(100, args.steps // 4), noise=0.01)
    print(f"{16:>6} {'serial':>9} {noisy['steps_per_s']:>12,.0f}   "
          f"(LiDAR noise std 0.01 m and 1 % dropout)")
    print(f"{1:>6} {'gym env':>9} {bench_gym_env(args.scenario, args.steps):>12,.0f}   "
          f"(FactoryNavEnv.step, one world)")

    print("\n== LiDAR scans per second (180 beams, 3.5 m, random free poses, people placed)")
    lid = bench_lidar(args.scenario, args.lidar_seconds)
    print(f"compiled kernel, one call per scan     : {lid['compiled']:>12,.0f}")
    print(f"compiled kernel, batch of 64 (serial)  : {lid['compiled_batch64']:>12,.0f}")
    print(f"compiled kernel, batch of 64 (parallel): {lid['compiled_batch64_parallel']:>12,.0f}")
    print(f"numpy reference (brute force)          : {lid['numpy_reference']:>12,.0f}")
    print(f"(primitives: {lid['primitives']:.0f} segments and circles)")

    if 16 in results:
        r = results[16]
        split = component_split(args.scenario, 16)
        per_step = 1.0 / r["steps_per_s"]
        kernel = r["kernel_s"] / r["total_s"] * per_step
        # the in-run kernel time is split in the proportions measured for the people and the
        # LiDAR kernels alone; the small rest (kinematics, clearance, zones) goes with LiDAR
        share = split["lidar_s"] / (split["people_s"] + split["lidar_s"])
        lidar = kernel * share
        people = kernel * (1.0 - share)
        fcl = r["fcl_s"] / r["total_s"] * per_step
        glue = per_step - kernel - fcl
        print("\n== where a 16-world env-step goes (microseconds per env-step, share)")
        for name, t in (("LiDAR (+ kinematics, clearance)", lidar), ("people", people),
                        ("FCL (gate + exact queries)", fcl),
                        ("Python glue (obs, reward, resets)", glue)):
            print(f"{name:<36} {t * 1e6:>8.2f} us {100 * t / per_step:>6.1f} %")

    if 64 in args.worlds:
        before, after = _memory_of_worlds(args.scenario, 64)
        print(f"\n== memory (fresh process): {before:.0f} MiB RSS after imports, {after:.0f} MiB "
              f"with 64 worlds stepped 200 times (+{after - before:.1f} MiB)")

    if args.expert_episodes > 0:
        from sesn.metrics import aggregate
        from sesn.world.expert import expert_rollouts

        print(f"\n== scripted reference driver (grid planner + LiDAR braking), "
              f"{args.expert_episodes} episodes per map")
        print(f"{'map':>10} {'SR':>6} {'CR':>6} {'TR':>6} {'AT [s]':>14} {'AP [m]':>14} "
              f"{'AC [rad/m]':>14}")
        for name in ("simple", "difficult", "training"):
            a = aggregate(expert_rollouts(name, args.expert_episodes))
            print(f"{name:>10} {a['sr']:>6.2f} {a['cr']:>6.2f} {a['tr']:>6.2f} "
                  f"{a['at']:>7.2f} ({a['at_std']:.2f}) {a['ap']:>7.2f} ({a['ap_std']:.2f}) "
                  f"{a['ac']:>7.3f} ({a['ac_std']:.3f})")
    return 0
