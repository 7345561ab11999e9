"""``sesn evaluate``: the paper's metrics table for a checkpoint on a test map.

    sesn evaluate runs/sesn-fast/final.pt --map difficult --episodes 100 --preference 0.55,0.35,0.1
    sesn evaluate --map simple --json                       # the shipped policy
    sesn evaluate CKPT --map difficult --sweep 0.1 --episodes 20   # preferences over the simplex
    sesn evaluate CKPT --suite test --episodes 100          # one row per layout kind + mean

A row gives SR, CR, TR (percent; fractions in --json) and, over the successful episodes, AT (s),
AP (m) and AC (rad/m, total absolute heading change / path length) with standard deviations,
and over all episodes the driving style (sesn.metrics.STYLE_KEYS): the footprint's smallest
clearance to people and to obstacles (m), the share of steps with a person within d_s, the mean
speed, the share of steps over a zone's speed limit and the mean |dv| + |dphi| per step.
``--sweep STEP`` evaluates every preference of the simplex grid with spacing STEP and reports the
multi-objective quality of the mean undiscounted vector returns [safety, efficiency, smoothness]:
hypervolume (reference point: the step limit times the per-step minimum of each objective,
printed with the result, or --ref-point), expected utility over the same grid, and cardinality of
the Pareto front (definitions in sesn.mo_metrics). ``--suite NAME`` runs ``--episodes`` episodes
on every map of a suite (sesn.world.suites) and prints one row per layout kind (its maps'
episodes together) plus the mean over the kinds; a row adds the path ratio (mean over successful
episodes of path length / certified shortest path).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

import numpy as np

from sesn.torch_threads import add_torch_threads_argument, set_torch_threads


def configure(parser: argparse.ArgumentParser) -> None:
    from sesn.agents import DEFAULT_WEIGHTS
    from sesn.agents.shield import add_shield_argument
    from sesn.agents.waypoints import add_waypoints_argument

    parser.add_argument("checkpoint", nargs="?", default=str(DEFAULT_WEIGHTS),
                        help="checkpoint or policy file (default: the shipped policy)")
    parser.add_argument("--map", default="difficult",
                        help="test map: simple or difficult (or a scenario YAML path)")
    parser.add_argument("--episodes", type=int, default=100, help="episodes per preference")
    parser.add_argument("--preference", action="append", default=None, metavar="S,E,M",
                        help="preference w (repeatable); default 0.55,0.35,0.1")
    parser.add_argument("--sweep", type=float, default=None, metavar="STEP",
                        help="evaluate all preferences of the simplex grid with this spacing")
    parser.add_argument("--ref-point", default=None, metavar="S,E,M",
                        help="hypervolume reference point (default: from the step limit)")
    parser.add_argument("--seed", type=int, default=12345, help="seed of the evaluation worlds")
    parser.add_argument("--num-envs", type=int, default=10, help="worlds stepped side by side")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    add_shield_argument(parser)
    add_waypoints_argument(parser)
    parser.add_argument("--suite", default=None, metavar="NAME",
                        help="evaluate every map of a suite (validation, test, paper) and print "
                             "one row per layout kind plus the mean")
    add_torch_threads_argument(parser)
    parser.add_argument("--bag", default=None, metavar="BAG",
                        help="the metrics table of a recorded rosbag2 bag instead of rollouts")


def parse_vector(text: str, what: str) -> np.ndarray:
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError as exc:
        raise ValueError(f"{what} '{text}' is not a comma-separated list of numbers") from exc
    if len(values) != 3:
        raise ValueError(f"{what} '{text}' needs 3 components")
    return np.array(values)


def format_row(name: str, w: np.ndarray | None, m: dict[str, float]) -> str:
    """One table row; ``w`` None stands for episodes run under several preferences."""

    def f(key: str, digits: int) -> str:
        v, s = m[key], m[f"{key}_std"]
        return "-" if math.isnan(v) else f"{v:.{digits}f} ({s:.{digits}f})"

    def g(key: str, digits: int, scale: float = 1.0) -> str:
        v, sd = m.get(key, math.nan), m.get(f"{key}_std", math.nan)
        if v is None or not math.isfinite(v):
            return "-"
        return f"{scale * v:.{digits}f} ({scale * sd:.{digits}f})"

    ws = "all" if w is None else "[" + ", ".join(f"{x:.2f}" for x in w) + "]"
    return (f"| {name} | {ws} | {100 * m['sr']:.0f}% | {100 * m['cr']:.0f}% | "
            f"{100 * m['tr']:.0f}% | {f('at', 2)} | {f('ap', 2)} | {f('ac', 2)} | "
            f"{g('clearance_people', 2)} | {g('clearance_obstacles', 2)} | "
            f"{g('comfort_time', 1, 100)} | {g('speed', 2)} | {g('zone_violations', 1, 100)} | "
            f"{g('jerk', 3)} |")


HEADER = ("| map | preference | SR | CR | TR | AT s (std) | AP m (std) | AC rad/m (std) "
          "| clearance people m | clearance obstacles m | comfort time % | speed m/s "
          "| zone violations % | jerk |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
SUITE_HEADER = ("| layout | episodes | SR | CR | TR | AT s | AP m | AC rad/m | path ratio |\n"
                "|---|---|---|---|---|---|---|---|---|")


def format_suite_row(row: dict[str, Any]) -> str:
    """One row of the suite table (a layout kind, or the mean)."""

    def f(key: str, digits: int) -> str:
        v = row[key]
        return "-" if v is None or not math.isfinite(v) else f"{v:.{digits}f}"

    return (f"| {row['group']} | {row['n']} | {100 * row['sr']:.0f}% | {100 * row['cr']:.0f}% | "
            f"{100 * row['tr']:.0f}% | {f('at', 1)} | {f('ap', 1)} | {f('ac', 2)} | "
            f"{f('path_ratio', 2)} |")


def run_suite(args: argparse.Namespace, policy: Any, w: np.ndarray) -> int:
    from sesn.evaluation import suite_rows
    from sesn.jsonio import strict_json
    from sesn.world.suites import SuiteError, load_suite

    try:
        maps = load_suite(args.suite)
    except SuiteError as exc:
        print(f"sesn evaluate: {exc}", file=sys.stderr)
        return 2
    if not args.json:
        print(f"suite {args.suite}: {len(maps)} maps, {args.episodes} episodes each, "
              f"w = {[round(float(x), 3) for x in w]}, safety filter "
              f"{'on' if policy.shield else 'off'}, waypoints "
              f"{'on' if policy.waypoints else 'off'}", flush=True)
    res = suite_rows(policy.act, maps, args.episodes, [float(x) for x in w], args.num_envs,
                     args.seed, world_options=policy.world_options, waypoints=policy.waypoints)
    if args.json:
        result = {"checkpoint": args.checkpoint, "suite": args.suite, "seed": args.seed,
                  "shield": policy.shield is not None,
                  "waypoints": policy.waypoints is not None, **res}
        print(json.dumps(strict_json(result), allow_nan=False))
        return 0
    print(SUITE_HEADER)
    for row in [*res["groups"], res["mean"]]:
        print(format_suite_row(row))
    return 0


def run(args: argparse.Namespace) -> int:
    if args.bag is not None:
        from sesn.ros_bag import print_bag_metrics

        return print_bag_metrics(args.bag, args.json)
    from sesn.agents import CheckpointError, load_policy
    from sesn.agents.shield import shield_choice
    from sesn.evaluation import default_ref_point, preference_rows
    from sesn.jsonio import strict_json
    from sesn.mo_metrics import front_quality, simplex_grid
    from sesn.preferences import DEFAULT_PREFERENCE, PreferenceError, validate_preference
    from sesn.world.scenario import ScenarioError, load_scenario

    set_torch_threads(args.torch_threads)
    try:
        policy = load_policy(args.checkpoint, shield=shield_choice(args.shield),
                             waypoints=shield_choice(args.waypoints))
        if args.suite is not None and (args.sweep is not None or args.map != "difficult"):
            raise ValueError("--suite runs its own maps at one preference; give no --map or "
                             "--sweep with it")
        scenario = load_scenario(args.map)
        if args.sweep is not None:
            prefs = list(simplex_grid(args.sweep))
        else:
            texts = args.preference or [",".join(str(x) for x in DEFAULT_PREFERENCE)]
            prefs = [validate_preference(parse_vector(t, "preference")) for t in texts]
        if args.episodes < 1:
            raise ValueError("--episodes must be at least 1")
        if args.suite is not None and len(prefs) != 1:
            raise ValueError("--suite takes one --preference")
    except (CheckpointError, ScenarioError, PreferenceError, ValueError) as exc:
        print(f"sesn evaluate: {exc}", file=sys.stderr)
        return 2
    if args.suite is not None:
        return run_suite(args, policy, prefs[0])

    def print_row(row: dict[str, Any]) -> None:
        if not args.json:
            print(format_row(scenario.name, np.asarray(row["preference"]), row), flush=True)

    if not args.json:
        print(HEADER)
    rows, _ = preference_rows(policy.act, scenario, prefs, args.episodes, args.num_envs,
                              args.seed, on_row=print_row, world_options=policy.world_options,
                              waypoints=policy.waypoints)

    result: dict[str, Any] = {"checkpoint": args.checkpoint, "map": scenario.name,
                              "scenario_file": scenario.source, "episodes": args.episodes,
                              "seed": args.seed, "shield": policy.shield is not None,
                              "waypoints": policy.waypoints is not None}
    if args.sweep is not None:
        ref = (parse_vector(args.ref_point, "--ref-point") if args.ref_point
               else default_ref_point(scenario.step_limit))
        mo = front_quality(np.array([r["vector_return"] for r in rows]), np.array(prefs), ref)
        result.update(mo)
        if not args.json:
            print(f"\nhypervolume {mo['hypervolume']:.6g} (reference point "
                  f"{[round(x, 1) for x in mo['ref_point']]}), expected utility "
                  f"{mo['expected_utility']:.2f} over {len(prefs)} preferences, "
                  f"cardinality {mo['cardinality']}")
    if args.json:
        if len(rows) == 1 and args.sweep is None:
            result.update({k: v for k, v in rows[0].items()})
        else:
            result["rows"] = rows
        print(json.dumps(strict_json(result), allow_nan=False))
    return 0
