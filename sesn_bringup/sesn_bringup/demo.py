"""``sesn demo``: the README's main command (``make demo``).

Brings the stack up as separate processes (sim in lockstep on the difficult map, with its
walking people; the shipped policy; a recorder), drives a sequence of goals from the start
corner with an efficiency-leaning preference, then the same goals from the same start with the
same people (the same episode seeds) under a safety-leaning one (published on /preference while
the nodes run), records everything to a rosbag2 bag, stops the stack cleanly and evaluates the
bag: the two preferences' rows hold the driving-style figures (clearance to people and
obstacles, comfort time, speed, jerk) next to SR and AT. Writes into OUT (default out/demo):

    bag/               the rosbag2 bag (MCAP, metadata.yaml, sesn_msgs types embedded)
    metrics.json       sesn.metrics.aggregate of the bag's episodes (the keys of
                       `sesn evaluate --json`), per preference too, and every episode
    trajectories.png   the driven paths on the map, coloured by the preference in force
    logs/<node>.log    each node's output

Exit status: 0 on success; 1 if a node died, the bag is unreadable, or the bag's episodes
disagree with the /episode messages the demo received live; 2 for bad arguments.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

# The preference issue's efficiency-heavy and safety-heavy w: the pair its style targets compare.
EFFICIENCY_LEANING = (0.1, 0.8, 0.1)
SAFETY_LEANING = (0.8, 0.1, 0.1)
METRIC_KEYS = ("sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std",
               "clearance_people", "clearance_obstacles", "comfort_time", "speed", "jerk")


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="out/demo", help="output directory (default out/demo)")
    parser.add_argument("--scenario", default="difficult", help="map (default: difficult)")
    parser.add_argument("--checkpoint", default="", help="policy checkpoint (default: shipped)")
    # 8, not 3: whether an episode meets a walking person at all dominates its clearance to
    # people, so with 3 episodes per w the table showed the encounters, not the style
    parser.add_argument("--goals", type=int, default=8,
                        help="goals per preference (the run drives 2 x this many episodes)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the episodes")
    parser.add_argument("--budget", type=float, default=300.0,
                        help="wall-clock seconds for the driving part before giving up")


def demo_goals(scenario: Any, n: int) -> list[tuple[float, float]]:
    """n goals from the start towards the scenario goal (the last is the goal itself)."""
    sx, sy, _ = scenario.start
    gx, gy = scenario.goal
    goals: list[tuple[float, float]] = []
    for k in range(1, n + 1):
        f = k / n
        px, py = sx + f * (gx - sx), sy + f * (gy - sy)
        if k == n:
            goals.append((float(gx), float(gy)))
            continue
        # nearest free point on a small spiral around the interpolated point
        for r in np.arange(0.0, 6.0, 0.25):
            cands = [(px + r * math.cos(a), py + r * math.sin(a))
                     for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)]
            free = [c for c in cands if scenario.free_point(c[0], c[1], 0.8)]
            if free:
                goals.append((round(float(free[0][0]), 2), round(float(free[0][1]), 2)))
                break
    return goals


def plot_trajectories(scenario: Any, episodes: list[Any], out: Path) -> None:
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    from sesn.plots import draw_scenario

    x0, y0, x1, y1 = scenario.bounds
    fig, ax = plt.subplots(figsize=(8.0 * (x1 - x0) / (y1 - y0) + 3.5, 8.0))
    draw_scenario(ax, scenario)
    cmap = plt.get_cmap("coolwarm")
    for e in episodes:
        xy = e.trajectory
        if len(xy) < 2:
            continue
        w = np.nan_to_num(e.preferences[:, 0], nan=0.5)
        segs = np.stack([xy[:-1], xy[1:]], axis=1)
        ax.add_collection(LineCollection(list(segs), colors=cmap(w[1:]), linewidths=2.0))
        ax.plot(*xy[-1], marker="x" if e.metrics.outcome != "success" else "o", ms=7,
                color=cmap(w[-1]), mec="black")
    for goal in {e.metrics.goal for e in episodes}:
        ax.plot(*goal, marker="*", ms=12, color="#2ca02c", mec="black")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0.0, 1.0))
    fig.colorbar(sm, ax=ax, fraction=0.04, pad=0.02,
                 label="safety weight of the preference in force (w_s)")
    ax.set_title(f"sesn demo on '{scenario.name}': efficiency-leaning "
                 f"{list(EFFICIENCY_LEANING)} then safety-leaning {list(SAFETY_LEANING)}\n"
                 "o: goal reached, x: collision or timeout", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def table(rows: list[tuple[str, np.ndarray, dict[str, float]]]) -> str:
    lines = ["| episodes | preference | n | SR | CR | TR | AT s (std) | AP m (std) "
             "| AC rad/m (std) | clearance people m | clearance obstacles m | comfort time "
             "| speed m/s | jerk |", "|---" * 14 + "|"]

    def cell(m: dict[str, float], key: str, digits: int) -> str:
        v, s = m[key], m[f"{key}_std"]
        return "-" if math.isnan(v) else f"{v:.{digits}f} ({s:.{digits}f})"

    for name, w, m in rows:
        def f(key: str, digits: int, m: dict[str, float] = m) -> str:
            return cell(m, key, digits)
        ws = "[" + ", ".join(f"{x:.2f}" for x in w) + "]" if w.size else "all"
        lines.append(f"| {name} | {ws} | {int(m['n'])} | {100 * m['sr']:.0f}% | "
                     f"{100 * m['cr']:.0f}% | {100 * m['tr']:.0f}% | {f('at', 2)} | "
                     f"{f('ap', 2)} | {f('ac', 2)} | {f('clearance_people', 2)} | "
                     f"{f('clearance_obstacles', 2)} | {f('comfort_time', 2)} | "
                     f"{f('speed', 2)} | {f('jerk', 3)} |")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from sesn.agents import DEFAULT_WEIGHTS
    from sesn.metrics import aggregate
    from sesn.outcome import Outcome
    from sesn.ros_bag import BagError, bag_result, metrics_from_bag, recorded_episodes
    from sesn.world.scenario import ScenarioError, load_scenario
    from sesn_bringup.exit_status import stopped_cleanly
    from sesn_bringup.harness import GraphProbe
    from sesn_bringup.up import NODES, Stack, entry_script, sensor_range

    t0 = time.monotonic()
    out = Path(args.out)
    try:
        scenario = load_scenario(args.scenario)
        for name in ("sim", "policy", "recorder"):
            entry_script(*NODES[name])
        if args.goals < 1:
            raise ValueError("--goals must be at least 1")
    except (ScenarioError, FileNotFoundError, ValueError) as exc:
        print(f"sesn demo: {exc}", file=sys.stderr)
        return 2
    checkpoint = args.checkpoint or str(DEFAULT_WEIGHTS)
    failures: list[str] = []
    if not Path(checkpoint).is_file():
        failures.append(f"no policy at {checkpoint}: the robot stood still")
        print(f"sesn demo: warning: {failures[-1]}", file=sys.stderr)
    bag = out / "bag"
    if bag.exists():
        shutil.rmtree(bag)
    out.mkdir(parents=True, exist_ok=True)
    goals = demo_goals(scenario, args.goals)
    plan = [(g, EFFICIENCY_LEANING) for g in goals] + [(g, SAFETY_LEANING) for g in goals]

    stack = Stack(log_dir=out / "logs")
    driver = None
    give_up = False
    try:
        stack.start("recorder", {"out": str(bag.resolve())})
        stack.start("sim", {"scenario": args.scenario, "mode": "lockstep", "seed": args.seed,
                            "wait_for_goal": True, "markers_every": 10,
                            "lidar_range": sensor_range(checkpoint)})
        stack.start("policy", {"checkpoint": checkpoint, "use_sim_time": True,
                               "scenario": args.scenario,
                               "preference": list(EFFICIENCY_LEANING)})
        driver = GraphProbe(name="sesn_demo")
        if not driver.spin_until(lambda: driver.reset.service_is_ready()
                                 and driver.pref_pub.get_subscription_count() >= 3, 60.0):
            failures.append("the nodes did not come up within 60 s")
            give_up = True
        driver.spin_until(lambda: False, 1.0)  # let the recorder match every publisher
        current = None
        for k, (goal, w) in enumerate(plan):
            if give_up or stack.died():
                break
            if w != current:
                print(f"sesn demo: preference -> {list(w)} (safety, efficiency, smoothness)",
                      flush=True)
                driver.preference(w)
                driver.spin_until(lambda: False, 0.3)  # let it reach the policy and the sim
                current = w
            left = args.budget - (time.monotonic() - t0)
            # the same seed for the same goal under both preferences: the same people
            seed = args.seed + k % len(goals)
            outcome = driver.drive(goal, max(left, 1.0), seed=seed).outcome
            if outcome is None:
                failures.append(f"episode {k + 1} (goal {goal}) did not finish in time")
                give_up = True
                continue
            print(f"sesn demo: episode {k + 1}/{len(plan)} goal {goal}: "
                  f"{Outcome.from_status(outcome.status).value} after "
                  f"{outcome.steps} steps", flush=True)
        driver.spin_until(lambda: False, 0.5)  # let the recorder write the last messages
    except KeyboardInterrupt:
        failures.append("interrupted")
    finally:
        dead = [c.name for c in stack.died()]
        live = list(driver.episodes) if driver is not None else []
        if driver is not None:
            driver.close()
        codes = stack.stop()
    for name in dead:
        failures.append(f"node '{name}' died (exit status {codes.get(name)}); see "
                        f"{out / 'logs' / (name + '.log')}")
    failures += [f"node '{n}' exited with status {c}" for n, c in codes.items()
                 if not stopped_cleanly(c) and n not in dead]

    try:
        metrics = metrics_from_bag(bag)
        episodes = recorded_episodes(bag)
    except BagError as exc:
        print(f"sesn demo: the bag is unreadable: {exc}", file=sys.stderr)
        return 1
    finished = [m for m in live if m.status != 3]
    if len(finished) != len(episodes) or any(
            abs(e.metrics.path_length - m.path_length) > 1e-9 or e.metrics.steps != m.steps
            for e, m in zip(episodes, finished, strict=False)):
        failures.append(f"the bag's {len(episodes)} episodes disagree with the "
                        f"{len(finished)} received on /episode")

    rows = [("all", np.array([]), metrics)]
    by_pref = []
    for w in (EFFICIENCY_LEANING, SAFETY_LEANING):
        eps = [e.metrics for e in episodes if np.allclose(e.metrics.preference, w, atol=1e-3)]
        if eps:
            m = aggregate(eps)
            rows.append(("by w", np.array(w), m))
            by_pref.append({"preference": list(w), **{k: float(m[k]) for k in METRIC_KEYS},
                            "n": int(m["n"])})
    print("\nmetrics from the bag " + str(bag) + ":\n" + table(rows), flush=True)
    result = bag_result(bag)  # the keys of `sesn evaluate --json`, from the bag
    result.update({"checkpoint": checkpoint, "seed": args.seed, "by_preference": by_pref,
                   "node_exit_codes": codes, "wall_time_s": round(time.monotonic() - t0, 1)})
    from sesn.jsonio import strict_json

    (out / "metrics.json").write_text(json.dumps(strict_json(result), indent=2,
                                                 allow_nan=False) + "\n")
    plot_trajectories(scenario, episodes, out / "trajectories.png")
    print(f"sesn demo: wrote {out / 'metrics.json'}, {out / 'trajectories.png'} and {bag} "
          f"in {result['wall_time_s']} s", flush=True)
    for failure in failures:
        print(f"sesn demo: FAILED: {failure}", file=sys.stderr)
    return 1 if failures else 0
