"""Edges across layouts: do the preference's style steps hold on maps other than the difficult one?

    python -m sesn.training.edge_spread POLICY [POLICY ...] --out DIR [--labels A,B]
        [--maps 10] [--episodes 20] [--edges all|EDGE,...] [--seed 555]
        [--check-episodes 100] [--waypoints auto|on|off] [--jobs 1] [--stored]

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
on a third of the layouts.

Whether that spread is the layouts' or only the episodes' is split out too: the per-map
difference's spread expected from the episodes alone (each point's episode standard deviation
over its episodes), and what is left of the observed spread, the layouts' (a random-effects
split; 0 where the episodes account for all of it). From both, the chance that the step goes
with its weight on one fresh map of the recipe at ``--check-episodes`` per point (the
preference report's count on the difficult map): Phi(mean / sqrt(layout^2 + episodes^2 x
``--episodes`` / ``--check-episodes``)), a normal model. With unlimited episodes (the layouts'
spread alone) the chance says how far more episodes can help: a step whose chance stays low
there is decided by the layout, one whose chance rises to 1, by the episodes.

Each point of each policy is cached in OUT/<label>/<point>.json, keyed by the policy file's
sha256, the counts, the seed and the filter's and planner's settings and code; a killed run
goes on from the points it finished, and a second call only rewrites the report; ``--stored``
rewrites it from the stored parts alone, where the policy files are gone (their sha256 stays in
the parts). OUT/README.md has the tables, OUT/results.json the numbers. ``--jobs N`` runs
points side by side (the same results: each map and point has its own episodes and seeds).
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
    edge_directions,
    edge_points,
    episodes_behind,
    policy_digest,
    policy_driver,
    slug,
    style_row,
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
    return [style_row(policy, [scn], w, episodes, seed + 7919 * k) for k, scn in enumerate(maps)]


def _point_in_worker(path: Path, waypoints: bool | None, w: tuple[float, ...], n_maps: int,
                     episodes: int, seed: int) -> list[dict[str, Any]]:
    """``point_rows`` in a ``--jobs`` worker, with a driver and maps of its own."""
    return point_rows(policy_driver(path, waypoints), twin_maps(n_maps), w, episodes, seed)


def episode_variance(row: dict[str, Any], metric: str) -> float:
    """The variance of a report row's mean of ``metric`` from its episodes alone: the episode
    variance (the row's population ``_std`` squared) over its episodes less one; NaN where it
    rests on fewer than two episodes or the row has no spread stored."""
    k = round(episodes_behind(row, metric))
    std = row.get(f"{metric}_std")
    if std is None or k < 2 or not math.isfinite(std):
        return math.nan
    return float(std) ** 2 / (k - 1)


def step_spread(before: list[float], after: list[float], direction: int,
                noise_before: list[float] | None = None,
                noise_after: list[float] | None = None) -> dict[str, Any]:
    """One step along an edge for one metric, from its per-map values at both ends:
    ``direction`` the sign the metric should change with; ``noise_*``: each value's variance
    from its episodes (``episode_variance``), for the split of the spread over the maps into
    the episodes' (``episode_sd``) and the layouts' (``layout_sd``). Maps where either end is
    not finite (AT and AC are over successes: a map without one has none) are left out."""
    a, b = np.asarray(before, dtype=np.float64), np.asarray(after, dtype=np.float64)
    ok = np.isfinite(a) & np.isfinite(b)
    gain = direction * (b[ok] - a[ok])  # > 0: the step goes with its weight
    n = int(ok.sum())
    out: dict[str, Any] = {
        "before": float(a[ok].mean()) if n else math.nan,
        "after": float(b[ok].mean()) if n else math.nan,
        "gain": float(gain.mean()) if n else math.nan,
        "maps": n, "with": int((gain > 0).sum()), "against": int((gain < 0).sum()),
        "equal": int((gain == 0).sum()), "z": None, "episode_sd": None, "layout_sd": None}
    if n >= 2:
        se = float(gain.std(ddof=1)) / math.sqrt(n)
        mean = float(gain.mean())
        out["z"] = mean / se if se > 0.0 else (0.0 if mean == 0.0 else math.copysign(
            math.inf, mean))
    if n >= 2 and noise_before is not None and noise_after is not None:
        noise = (np.asarray(noise_before, dtype=np.float64)
                 + np.asarray(noise_after, dtype=np.float64))[ok]
        if np.all(np.isfinite(noise)):
            episodes = float(noise.mean())
            out["episode_sd"] = math.sqrt(episodes)
            out["layout_sd"] = math.sqrt(max(float(gain.var(ddof=1)) - episodes, 0.0))
    return out


def one_map_chance(step: dict[str, Any], scale: float) -> float | None:
    """The chance that a step (``step_spread``) goes with its weight on one fresh map of the
    recipe, with each point's episodes ``1 / scale`` times as many as here (a normal model of
    the per-map difference: its mean over the maps, the layouts' spread and the episodes'
    spread scaled); None without the split."""
    if step["layout_sd"] is None or step["episode_sd"] is None:
        return None
    gain = step["gain"]  # the mean paired difference, > 0 with the weight
    sd = math.sqrt(step["layout_sd"] ** 2 + step["episode_sd"] ** 2 * scale)
    if sd == 0.0:
        return 1.0 if gain > 0 else 0.0 if gain < 0 else 0.5
    return 0.5 * (1.0 + math.erf(gain / (sd * math.sqrt(2.0))))


def edge_chance(steps: list[dict[str, Any]], kind: str) -> float | None:
    """The product of an edge's per-step, per-metric chances of ``kind`` (``one_map_chance``
    or ``layout_chance``): the chance that the whole edge is monotone on one map if its steps
    were independent (they share points, so it is a rough figure); None if any is missing."""
    chances = [v[kind] for s in steps for v in s["metrics"].values()]
    return None if any(p is None for p in chances) else math.prod(chances)


def edge_spread(points: dict[str, list[dict[str, Any]]], edges: list[str], scale: float
                ) -> dict[str, list[dict[str, Any]]]:
    """Edge -> its steps: from, to, and per driven metric ``step_spread`` with its
    ``one_map_chance`` at ``scale`` (``--episodes`` / ``--check-episodes``) and with unlimited
    episodes (``layout_chance``: the layouts' spread alone); ``points``: the per-map rows of
    every point (``_point_key``)."""
    out = {}
    for edge in edges:
        ws = [tuple(float(x) for x in w) for w in edge_points(edge)]
        steps = []
        for w0, w1 in zip(ws[:-1], ws[1:], strict=True):
            r0, r1 = points[_point_key(w0)], points[_point_key(w1)]
            metrics = {}
            for m, d in edge_directions(edge).items():
                step = step_spread([r[m] for r in r0], [r[m] for r in r1], d,
                                   [episode_variance(r, m) for r in r0],
                                   [episode_variance(r, m) for r in r1])
                metrics[m] = {**step, "one_map_chance": one_map_chance(step, scale),
                              "layout_chance": one_map_chance(step, 0.0)}
            steps.append({"from": list(w0), "to": list(w1), "metrics": metrics})
        out[edge] = steps
    return out


def _point_key(w: tuple[float, ...]) -> str:
    return "w-" + "-".join(f"{x:.2f}" for x in w)


def _fmt(x: float | None) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.4g}"


def _z(z: float | None) -> str:
    return "-" if z is None else f"{z:+.1f}"


def _step_name(step: dict[str, Any]) -> str:
    return (f"[{', '.join(f'{x:.2f}' for x in step['from'])}] -> "
            f"[{', '.join(f'{x:.2f}' for x in step['to'])}]")


def _chance(p: float | None) -> str:
    return "-" if p is None else f"{p:.2f}"


def render(results: dict[str, Any], maps: int, episodes: int, check_episodes: int) -> str:
    lines = ["# The edges of the simplex across layouts", "",
             "Made by `python -m sesn.training.edge_spread` (see its docstring): each edge's "
             f"five points on {maps} fresh maps of the difficult map's recipe (validation "
             f"seeds of their own), {episodes} episodes per map and point. Per step and "
             "metric: the means over the maps; on how many maps the step goes with its "
             "weight / against it / not at all; z, the mean paired per-map difference over "
             "its standard error (positive: with the weight); the spread of the per-map "
             f"difference split into the layouts' and the one its {episodes} episodes per "
             "point give alone; and from them the chance that the step goes with its weight "
             f"on one fresh map at {check_episodes} episodes per point and with unlimited "
             "episodes (the layouts' spread alone; a normal model).", ""]
    for label, res in results.items():
        lines += [f"## {label}", "", f"Policy `{res['policy']}`.", ""]
        for edge, steps in res["edges"].items():
            lines += [f"### {edge}", "",
                      "| step | metric | mean over maps | maps with / against / equal | z "
                      f"| sd: layouts / episodes | chance on one map at {check_episodes} "
                      "episodes / unlimited |",
                      "|---|---|---|---|---|---|---|"]
            for s in steps:
                step = _step_name(s)
                for m, v in s["metrics"].items():
                    lines.append(f"| {step} | {m} | {_fmt(v['before'])} -> {_fmt(v['after'])}"
                                 f" | {v['with']} / {v['against']} / {v['equal']} of "
                                 f"{v['maps']} | {_z(v['z'])} | {_fmt(v['layout_sd'])} / "
                                 f"{_fmt(v['episode_sd'])} | {_chance(v['one_map_chance'])} / "
                                 f"{_chance(v['layout_chance'])} |")
            every_step = [edge_chance(steps, k) for k in ("one_map_chance", "layout_chance")]
            if None not in every_step:
                lines += ["", f"Chance that every step of this edge goes with its weight on "
                              f"one fresh map, its steps taken as independent: "
                              f"{every_step[0]:.2f} at {check_episodes} episodes, "
                              f"{every_step[1]:.2f} with unlimited episodes."]
            lines.append("")
        tally = [v for steps in res["edges"].values() for s in steps
                 for v in s["metrics"].values()]
        on_mean = sum(v["z"] is not None and v["z"] > 0 for v in tally)
        every = sum(v["against"] == 0 and v["maps"] > 0 for v in tally)
        monotone = sum(all(v["z"] is not None and v["z"] > 0 for s in steps
                               for v in s["metrics"].values())
                       for steps in res["edges"].values())
        chances = sorted((v["one_map_chance"], f"{m} {_step_name(s)}")
                         for steps in res["edges"].values() for s in steps
                         for m, v in s["metrics"].items() if v["one_map_chance"] is not None)
        weak = [f"{name} {p:.2f}" for p, name in chances if p < 0.9]
        lines += [f"Steps with their weight on the mean over maps: {on_mean} of {len(tally)}; "
                  f"on no map against it: {every} of {len(tally)}. Edges monotone in every "
                  f"metric on the mean over maps: {monotone} of {len(res['edges'])}. Steps "
                  f"whose chance on one map at {check_episodes} episodes is below 0.9: "
                  f"{len(weak)} of {len(chances)}" + (f" ({'; '.join(weak)})" if weak else "")
                  + ".", ""]
    return "\n".join(lines)


def policy_points(path: Path, label: str, ws: list[tuple[float, ...]], args: argparse.Namespace,
                  waypoints: bool | None, pool: Executor | None
                  ) -> dict[str, list[dict[str, Any]]]:
    """Point -> its per-map rows for one policy: from OUT/<label>/ where stored with the same
    key, else driven (in ``pool``'s processes when there is one) and stored as each is done."""
    caches = _caches(label, ws, args.out)
    key = {"policy": str(path), "sha256": policy_digest(path), "seed": args.seed,
           "maps": args.maps, "episodes": args.episodes, "twin_seed": TWIN_SEED,
           "waypoints": args.waypoints, **defaults_key(waypoints)}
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
        policy, maps = policy_driver(path, waypoints), twin_maps(args.maps)
        for w in todo:
            store(w, point_rows(policy, maps, w, args.episodes, args.seed))
    return points


class StoredPartError(ValueError):
    """A stored part ``--stored`` cannot use: missing, unreadable, or of other settings."""


def _caches(label: str, ws: list[tuple[float, ...]], out: Path) -> dict[tuple[float, ...], Path]:
    return {w: out / slug(label) / f"{_point_key(w)}.json" for w in ws}


def stored_points(label: str, ws: list[tuple[float, ...]], args: argparse.Namespace,
                  waypoints: bool | None) -> tuple[dict[str, list[dict[str, Any]]], str]:
    """``--stored``: every point's rows from its stored part, without the policy file (a
    report kept after its policy is gone), and the policy path the parts name. Each part
    must hold the counts, seed and code of this call, and all of one label the same policy
    (path and sha256); else StoredPartError."""
    caches = _caches(label, ws, args.out)
    want = {"seed": args.seed, "maps": args.maps, "episodes": args.episodes,
            "twin_seed": TWIN_SEED, "waypoints": args.waypoints, **defaults_key(waypoints)}
    points: dict[str, list[dict[str, Any]]] = {}
    digests = set()
    for w, cache in caches.items():
        try:
            saved = json.loads(cache.read_text())
            key, rows = saved["key"], saved["rows"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise StoredPartError(f"{cache}: no stored part to use ({e})") from None
        other = sorted(k for k, v in {**want, "preference": list(w)}.items()
                       if key.get(k) != v)
        if other:
            raise StoredPartError(f"{cache}: stored with other {', '.join(other)}")
        digests.add((key.get("policy"), key.get("sha256")))
        points[_point_key(w)] = rows
    if len(digests) != 1:
        raise StoredPartError(f"{label}: its parts come from {len(digests)} policy files")
    return points, str(next(iter(digests))[0])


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
    ap.add_argument("--check-episodes", type=int, default=100,
                    help="episodes per point of the one-map check whose chance is estimated "
                         "(default 100, the preference report's on the difficult map)")
    ap.add_argument("--stored", action="store_true",
                    help="drive nothing: the report from the parts stored in OUT, whose "
                         "policy files need not exist any more (each part must hold this "
                         "call's counts, seed and code)")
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
    if args.check_episodes < 1:
        problems.append(f"--check-episodes must be at least 1, got {args.check_episodes}")
    labels = args.labels.split(",") if args.labels else [p.stem for p in args.policies]
    if len(labels) != len(args.policies):
        problems.append(f"{len(labels)} labels for {len(args.policies)} policies")
    problems += [f"{p}: no such policy file" for p in args.policies
                 if str(p) != TEACHER and not p.is_file() and not args.stored]
    if problems:
        print(f"edge_spread: {problems[0]}", file=sys.stderr)
        return 2
    waypoints = shield_choice(args.waypoints)
    ws = list(dict.fromkeys(tuple(float(x) for x in w) for e in edges for w in edge_points(e)))
    results: dict[str, Any] = {}
    with process_pool(1 if args.stored else args.jobs, args.torch_threads) as pool:
        for label, path in zip(labels, args.policies, strict=True):
            try:
                points, shown = (stored_points(label, ws, args, waypoints) if args.stored
                                 else (policy_points(path, label, ws, args, waypoints, pool),
                                       str(path)))
            except StoredPartError as e:
                print(f"edge_spread: {e}", file=sys.stderr)
                return 2
            results[label] = {"policy": shown, "edges": edge_spread(
                points, edges, args.episodes / args.check_episodes)}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "README.md").write_text(render(results, args.maps, args.episodes,
                                                     args.check_episodes))
    (args.out / "results.json").write_text(json.dumps(strict_json(
        {"maps": args.maps, "episodes": args.episodes, "seed": args.seed,
         "check_episodes": args.check_episodes,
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
