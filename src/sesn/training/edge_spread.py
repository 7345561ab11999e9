"""Edges across layouts: do the preference's style steps hold on maps other than the difficult one?

    python -m sesn.training.edge_spread POLICY [POLICY ...] --out DIR [--labels A,B]
        [--maps 10] [--episodes 20] [--edges all|EDGE,...] [--seed 555]
        [--waypoints auto|on|off] [--jobs 1]

The preference report (``sesn.training.preference_report``) checks each edge of the simplex on
the difficult map alone, so a step along an edge is judged on one layout. Here the same five
points per edge are driven on ``--maps`` fresh maps of the difficult map's recipe
(``sesn.world.generate.generate_paper_style``: 25 x 40 m, 10-25 obstacles, 5-12 people; seeds
``TWIN_SEED + k``, from the validation stream and outside every suite, so nothing here is a
test map), ``--episodes`` per map and point. For every step along an edge and every metric its
weight drives (``preference_report.DRIVERS``): the means over the maps at both ends, on how
many maps the step goes with its weight, against it or not at all, and the z-score of the
paired per-map difference (the maps as the unit, so the spread between layouts counts, not
only the spread between episodes). A step can hold on the mean and still go against its weight
on a third of the layouts; then the strict check on any one map is decided by the layout.

Each point of each policy is cached in OUT/<label>/<point>.json, keyed by the policy file's
sha256, the counts, the seed and the filter's and planner's settings and code; a killed run
goes on from the points it finished, and a second call only rewrites the report. OUT/README.md
has the tables, OUT/results.json the numbers. ``--jobs N`` runs points side by side (the same
results: each map and point has its own episodes and seeds).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import Executor, as_completed
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from sesn.agents.shield import shield_choice
from sesn.agents.waypoints import add_waypoints_argument
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads
from sesn.training.preference_report import (
    DRIVERS,
    EDGES,
    TEACHER,
    _digest,
    _driver,
    _row,
    _slug,
    edge_directions,
    edge_points,
)
from sesn.training.result_cache import cached, defaults_key
from sesn.training.workers import add_jobs_argument, process_pool
from sesn.world.family import VALIDATION_STREAM

TWIN_SEED = VALIDATION_STREAM + 950_000
"""Seed of twin map 0 (map k: + k): the validation stream, past its paper-style guard maps
(``sesn.world.suites.GUARD_SEED``, + 900,000) and its layout kinds (+ 1000 per kind)."""


def twin_maps(n: int) -> list[Any]:
    """The first ``n`` maps of the difficult map's recipe with seeds of their own."""
    from sesn.world.generate import generate_paper_style

    return [generate_paper_style(f"twin-{k}", TWIN_SEED + k) for k in range(n)]


def point_rows(policy: Any, maps: list[Any], w: tuple[float, ...], episodes: int,
               seed: int) -> list[dict[str, Any]]:
    """The report row of ``w`` on each map, ``episodes`` each (map k: seed + 7919 k)."""
    return [_row(policy, [scn], w, episodes, seed + 7919 * k) for k, scn in enumerate(maps)]


def _point_in_worker(path: Path, waypoints: bool | None, w: tuple[float, ...], n_maps: int,
                     episodes: int, seed: int) -> list[dict[str, Any]]:
    """``point_rows`` in a ``--jobs`` worker, with a driver and maps of its own."""
    return point_rows(_driver(path, waypoints), twin_maps(n_maps), w, episodes, seed)


def step_spread(before: list[float], after: list[float], direction: int) -> dict[str, Any]:
    """One step along an edge for one metric, from its per-map values at both ends:
    ``direction`` the sign the metric should change with. Maps where either end is not
    finite (AT and AC are over successes: a map without one has none) are left out."""
    a, b = np.asarray(before, dtype=np.float64), np.asarray(after, dtype=np.float64)
    ok = np.isfinite(a) & np.isfinite(b)
    gain = direction * (b[ok] - a[ok])  # > 0: the step goes with its weight
    n = int(ok.sum())
    out: dict[str, Any] = {
        "before": float(a[ok].mean()) if n else math.nan,
        "after": float(b[ok].mean()) if n else math.nan,
        "maps": n, "with": int((gain > 0).sum()), "against": int((gain < 0).sum()),
        "equal": int((gain == 0).sum()), "z": None}
    if n >= 2:
        se = float(gain.std(ddof=1)) / math.sqrt(n)
        mean = float(gain.mean())
        out["z"] = mean / se if se > 0.0 else (0.0 if mean == 0.0 else math.copysign(
            math.inf, mean))
    return out


def edge_spread(points: dict[str, list[dict[str, Any]]], edges: list[str]
                ) -> dict[str, list[dict[str, Any]]]:
    """Edge -> its steps: from, to, and per driven metric ``step_spread``; ``points``: the
    per-map rows of every point (``_point_key``)."""
    out = {}
    for edge in edges:
        ws = [tuple(float(x) for x in w) for w in edge_points(edge)]
        steps = []
        for w0, w1 in zip(ws[:-1], ws[1:], strict=True):
            r0, r1 = points[_point_key(w0)], points[_point_key(w1)]
            steps.append({"from": list(w0), "to": list(w1), "metrics": {
                m: step_spread([r[m] for r in r0], [r[m] for r in r1], d)
                for m, d in edge_directions(edge).items()}})
        out[edge] = steps
    return out


def _point_key(w: tuple[float, ...]) -> str:
    return "w-" + "-".join(f"{x:.2f}" for x in w)


def _fmt(x: float | None) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.4g}"


def _z(z: float | None) -> str:
    return "-" if z is None else f"{z:+.1f}"


def render(results: dict[str, Any], maps: int, episodes: int) -> str:
    lines = ["# The edges of the simplex across layouts", "",
             "Made by `python -m sesn.training.edge_spread` (see its docstring): each edge's "
             f"five points on {maps} fresh maps of the difficult map's recipe (validation "
             f"seeds of their own), {episodes} episodes per map and point. Per step and "
             "metric: the means over the maps; on how many maps the step goes with its "
             "weight / against it / not at all; z, the mean paired per-map difference over "
             "its standard error (positive: with the weight).", ""]
    for label, res in results.items():
        lines += [f"## {label}", "", f"Policy `{res['policy']}`.", ""]
        for edge, steps in res["edges"].items():
            lines += [f"### {edge}", "",
                      "| step | metric | mean over maps | maps with / against / equal | z |",
                      "|---|---|---|---|---|"]
            for s in steps:
                step = (f"[{', '.join(f'{x:.2f}' for x in s['from'])}] -> "
                        f"[{', '.join(f'{x:.2f}' for x in s['to'])}]")
                for m, v in s["metrics"].items():
                    lines.append(f"| {step} | {m} | {_fmt(v['before'])} -> {_fmt(v['after'])}"
                                 f" | {v['with']} / {v['against']} / {v['equal']} of "
                                 f"{v['maps']} | {_z(v['z'])} |")
            lines.append("")
        tally = [v for steps in res["edges"].values() for s in steps
                 for v in s["metrics"].values()]
        on_mean = sum(v["z"] is not None and v["z"] > 0 for v in tally)
        every = sum(v["against"] == 0 and v["maps"] > 0 for v in tally)
        monotone = sum(all(v["z"] is not None and v["z"] > 0 for s in steps
                               for v in s["metrics"].values())
                       for steps in res["edges"].values())
        lines += [f"Steps with their weight on the mean over maps: {on_mean} of {len(tally)}; "
                  f"on no map against it: {every} of {len(tally)}. Edges monotone in every "
                  f"metric on the mean over maps: {monotone} of {len(res['edges'])}.", ""]
    return "\n".join(lines)


def policy_points(path: Path, label: str, ws: list[tuple[float, ...]], args: argparse.Namespace,
                  waypoints: bool | None, pool: Executor | None
                  ) -> dict[str, list[dict[str, Any]]]:
    """Point -> its per-map rows for one policy: from OUT/<label>/ where stored with the same
    key, else driven (in ``pool``'s processes when there is one) and stored as each is done."""
    key = {"policy": str(path), "sha256": _digest(path), "seed": args.seed,
           "maps": args.maps, "episodes": args.episodes, "twin_seed": TWIN_SEED,
           "waypoints": args.waypoints, **defaults_key(waypoints)}
    caches = {w: args.out / _slug(label) / f"{_point_key(w)}.json" for w in ws}
    keys = {w: {**key, "preference": list(w)} for w in ws}
    points: dict[str, list[dict[str, Any]]] = {}
    todo = []
    for w in ws:
        rows = _stored_rows(caches[w], keys[w])
        if rows is None:  # a part of other settings, or a torn or corrupt file: scored again
            caches[w].unlink(missing_ok=True)
            todo.append(w)
        else:
            points[_point_key(w)] = rows

    def store(w: tuple[float, ...], rows: list[dict[str, Any]]) -> None:
        saved = cached(caches[w], keys[w], partial(dict, rows=rows))
        points[_point_key(w)] = saved["rows"]
        print(f"{label} {list(w)} done", flush=True)

    if pool is not None and todo:
        futures = {pool.submit(_point_in_worker, path, waypoints, w, args.maps,
                               args.episodes, args.seed): w for w in todo}
        for f in as_completed(futures):  # each point kept as soon as it is done
            store(futures[f], f.result())
    elif todo:
        policy, maps = _driver(path, waypoints), twin_maps(args.maps)
        for w in todo:
            store(w, point_rows(policy, maps, w, args.episodes, args.seed))
    return points


def main(argv: list[str] | None = None) -> int:
    from sesn.jsonio import strict_json

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+", type=Path,
                    help=f"policy files; {TEACHER!r}: the styled training teacher")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--labels", default=None, help="comma-separated names, one per policy")
    ap.add_argument("--maps", type=int, default=10)
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--edges", default="all",
                    help=f"comma-separated edges of {', '.join(EDGES)} (default all)")
    ap.add_argument("--seed", type=int, default=555)
    add_jobs_argument(ap, "the points of the edges")
    add_torch_threads_argument(ap)
    add_waypoints_argument(ap)
    args = ap.parse_args(argv)
    set_torch_threads(args.torch_threads)
    edges = list(EDGES) if args.edges == "all" else args.edges.split(",")
    problems = [f"unknown edge {e!r} (one of {', '.join(EDGES)})" for e in edges
                if e not in EDGES]
    if args.maps < 2:
        problems.append(f"--maps must be at least 2 (a spread over maps), got {args.maps}")
    if args.episodes < 1:
        problems.append(f"--episodes must be at least 1, got {args.episodes}")
    labels = args.labels.split(",") if args.labels else [p.stem for p in args.policies]
    if len(labels) != len(args.policies):
        problems.append(f"{len(labels)} labels for {len(args.policies)} policies")
    problems += [f"{p}: no such policy file" for p in args.policies
                 if str(p) != TEACHER and not p.is_file()]
    if problems:
        print(f"edge_spread: {problems[0]}", file=sys.stderr)
        return 2
    waypoints = shield_choice(args.waypoints)
    ws = list(dict.fromkeys(tuple(float(x) for x in w) for e in edges for w in edge_points(e)))
    results: dict[str, Any] = {}
    with process_pool(args.jobs, args.torch_threads) as pool:
        for label, path in zip(labels, args.policies, strict=True):
            points = policy_points(path, label, ws, args, waypoints, pool)
            results[label] = {"policy": str(path), "edges": edge_spread(points, edges)}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "README.md").write_text(render(results, args.maps, args.episodes))
    (args.out / "results.json").write_text(json.dumps(strict_json(
        {"maps": args.maps, "episodes": args.episodes, "seed": args.seed,
         "twin_seed": TWIN_SEED, "drivers": {m: list(v) for m, v in DRIVERS.items()},
         "policies": results}), indent=1, allow_nan=False))
    print(f"wrote {args.out / 'README.md'}")
    return 0


def _stored_rows(cache: Path, key: dict[str, Any]) -> list[dict[str, Any]] | None:
    """The rows of a point stored with this key (not computed again), else None."""
    try:
        saved = json.loads(cache.read_text())
    except (OSError, ValueError):
        return None
    return saved.get("rows") if isinstance(saved, dict) and saved.get("key") == key else None


if __name__ == "__main__":
    raise SystemExit(main())
