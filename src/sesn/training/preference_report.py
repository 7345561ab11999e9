"""Preference report: does w change how a policy drives? The targets of the preference issue.

    python -m sesn.training.preference_report POLICY [POLICY ...] --out docs/preference
        [--labels A,B] [--episodes 100] [--edge-episodes 100] [--grid-episodes 100]
        [--grid-step 0.1] [--waypoints auto|on|off] [--jobs 1]

For every policy file (a shipped weights file or a run's snapshot; ``teacher`` in place of a
file: the styled training teacher, ``GeodesicTeacher(style=TeacherStyle())``, which reads the
map and the people, so what imitating it could give at best):

* **Styles**: the safety-heavy, efficiency-heavy and smoothness-heavy preferences (and the
  default one) on the difficult map and on the crowded layouts of the ``test`` suite,
  ``--episodes`` each per map, with every style metric (and in the cache its ``<key>_std``
  over the episodes, as in every row); the targets (``TARGETS``) are checked on
  both map sets.
* **Edges**: 5 points along each edge of the simplex on the difficult map; each metric must move
  monotonically with the weight that should drive it (``DRIVERS``); that strict check is the
  target. Beside it, the steps against the weight by more than ``NOISE_Z`` standard errors of
  the difference (from the rows' spreads), so a failure can be told from noise. A plot per
  edge.
* **Grid**: every w of the simplex grid (``--grid-step``) on the difficult map: its SR must stay
  within 5 points of the default w's; the hypervolume and expected utility of the front of mean
  vector returns, and a Pareto-front picture (pairs of objectives).

``--waypoints`` runs the policies with or without the waypoint planner (``sesn.agents.waypoints``;
default auto: as each file says). Results are cached per policy in OUT/<label>.json, keyed by
the policy file's sha256, the seed and ``--waypoints``, each part (styles, edges, grid) by its
own counts (a second call only rewrites the report; a call with more edge episodes re-runs
only the edges);
OUT/README.md has the tables, OUT/img/ the plots. ``--jobs N`` runs a policy's parts that are
not cached in up to N processes side by side (same results: each part has its own episodes
and seeds).
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sesn.agents.shield import shield_choice
from sesn.agents.waypoints import add_waypoints_argument
from sesn.preferences import DEFAULT_PREFERENCE
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads
from sesn.training.result_cache import defaults_key, file_digest, source_digest
from sesn.training.workers import add_jobs_argument, process_pool

SAFE, FAST, SMOOTH = (0.8, 0.1, 0.1), (0.1, 0.8, 0.1), (0.1, 0.1, 0.8)
STYLES = {"safety-heavy": SAFE, "efficiency-heavy": FAST, "smoothness-heavy": SMOOTH,
          "default": tuple(DEFAULT_PREFERENCE)}
STYLE_METRICS = ("sr", "cr", "at", "ac", "clearance_people", "clearance_obstacles",
                 "comfort_time", "speed", "jerk")
TARGETS = (
    ("clearance_people: safety-heavy >= efficiency-heavy + 0.25 m",
     lambda r: r["safety-heavy"]["clearance_people"] - r["efficiency-heavy"]["clearance_people"],
     ">=", 0.25),
    ("comfort_time: safety-heavy <= 0.7 x efficiency-heavy",
     lambda r: _ratio(r["safety-heavy"]["comfort_time"], r["efficiency-heavy"]["comfort_time"]),
     "<=", 0.70),
    ("CR: safety-heavy <= efficiency-heavy",
     lambda r: r["safety-heavy"]["cr"] - r["efficiency-heavy"]["cr"], "<=", 0.0),
    ("AT: efficiency-heavy <= 0.85 x safety-heavy",
     lambda r: _ratio(r["efficiency-heavy"]["at"], r["safety-heavy"]["at"]), "<=", 0.85),
    ("AC: smoothness-heavy <= 0.75 x efficiency-heavy",
     lambda r: _ratio(r["smoothness-heavy"]["ac"], r["efficiency-heavy"]["ac"]), "<=", 0.75),
    ("jerk: smoothness-heavy <= 0.75 x efficiency-heavy",
     lambda r: _ratio(r["smoothness-heavy"]["jerk"], r["efficiency-heavy"]["jerk"]), "<=", 0.75),
)
"""(name, value of a style table, comparison, bound) of the preference issue's item 3."""
EDGES = {"safety-efficiency": (0, 1), "efficiency-smoothness": (1, 2),
         "smoothness-safety": (2, 0)}
"""Edge name -> (objective at the start, objective at the end): w moves from the first corner
to the second in 5 points."""
DRIVERS = {"clearance_people": (0, +1), "comfort_time": (0, -1), "at": (1, -1),
           "ac": (2, -1), "jerk": (2, -1)}
"""Metric -> (objective whose weight drives it, sign of the expected change as it grows)."""
EDGE_POINTS = 5
SR_BAND = 0.05


def _ratio(a: float, b: float) -> float:
    return a / b if b > 0 else float("nan")


def _check(value: float, op: str, bound: float) -> bool:
    if not np.isfinite(value):
        return False
    return value >= bound if op == ">=" else value <= bound


def edge_points(edge: str) -> np.ndarray:
    """(EDGE_POINTS, 3) preferences from one corner of the edge to the other."""
    a, b = EDGES[edge]
    out = np.zeros((EDGE_POINTS, 3))
    t = np.linspace(0.0, 1.0, EDGE_POINTS)
    out[:, a], out[:, b] = 1.0 - t, t
    return out


def monotone(values: list[float], sign: int) -> bool:
    """True when every consecutive change has the expected sign (or is zero); NaN fails."""
    d = np.diff(np.asarray(values, dtype=np.float64))
    return bool(np.all(np.isfinite(d)) and np.all(sign * d >= 0.0))


def edge_directions(edge: str) -> dict[str, int]:
    """Metric -> the sign its change should have from one point of ``edge`` to the next;
    metrics whose weight stays at 0 along the edge are left out."""
    a, b = EDGES[edge]
    # the weight of b grows along the edge, a's falls
    return {metric: sign if obj == b else -sign
            for metric, (obj, sign) in DRIVERS.items() if obj in (a, b)}


def edge_checks(edge: str, rows: list[dict[str, Any]]) -> dict[str, bool]:
    """Metric -> monotone along ``edge`` in the direction its driving weight moves; metrics
    whose weight stays at 0 along the edge are not checked."""
    return {metric: monotone([r[metric] for r in rows], direction)
            for metric, direction in edge_directions(edge).items()}


NOISE_Z = 2.0
"""A step against a metric's weight counts as beyond noise when it exceeds this many standard
errors of the difference of the two means (reported beside the strict check, which is the
target)."""


OVER_SUCCESSES = frozenset({"at", "ac"})
"""Metrics a report row averages over its successful episodes only (``sesn.metrics.aggregate``)."""


def episodes_behind(row: dict[str, Any], metric: str) -> float:
    """Episodes behind a row's mean of ``metric``: AT and AC are over the successes only."""
    return float(row["n"]) * (float(row["sr"]) if metric in OVER_SUCCESSES else 1.0)


def _count(row: dict[str, Any], metric: str) -> float:
    return max(episodes_behind(row, metric), 1.0)


def steps_against(edge: str, rows: list[dict[str, Any]],
                  z: float = NOISE_Z) -> dict[str, list[tuple[int, float]]]:
    """Metric -> the steps along ``edge`` that go against the direction its weight drives
    it by more than ``z`` standard errors, as (index of the step's end point, z-score); from
    each row's ``<key>_std`` and ``n``. Steps from rows without a spread (older caches) or
    of fewer than 2 episodes (no spread to measure) are skipped."""
    out: dict[str, list[tuple[int, float]]] = {}
    for metric, direction in edge_directions(edge).items():
        found = []
        for i in range(1, len(rows)):
            r0, r1 = rows[i - 1], rows[i]
            if (f"{metric}_std" not in r0 or f"{metric}_std" not in r1
                    or min(r0["n"], r1["n"]) < 2):
                continue
            against = -direction * (r1[metric] - r0[metric])
            se = float(np.sqrt(r0[f"{metric}_std"] ** 2 / _count(r0, metric)
                               + r1[f"{metric}_std"] ** 2 / _count(r1, metric)))
            if against > 0.0 and (se == 0.0 or against > z * se):
                found.append((i, float(against / se) if se > 0.0 else float("inf")))
        out[metric] = found
    return out


# -- evaluation -------------------------------------------------------------------------------
TEACHER = "teacher"
"""The policy argument that names the styled training teacher instead of a file."""


@dataclass
class Driver:
    """What drives a report's episodes: a policy's act, the world options it was trained with,
    whether it reads privileged state (the teacher) and its waypoint planner (None: none)."""

    act: Any
    world_options: Any
    privileged: bool = False
    waypoints: Any = None


def policy_driver(path: Path, waypoints: bool | None = None) -> Driver:
    """The ``Driver`` of a policy file, or of the styled teacher for ``TEACHER``; ``waypoints``
    as in ``runs_planner``."""
    if str(path) == TEACHER:
        from sesn.world.expert import GeodesicTeacher, TeacherStyle
        from sesn.world.sim import WorldOptions

        teacher = GeodesicTeacher(style=TeacherStyle())
        return Driver(lambda obs, venv: venv.teacher_actions(teacher),
                      WorldOptions(lidar_range=10.0), privileged=True)
    from sesn.agents import load_policy

    policy = load_policy(path, waypoints=waypoints)
    return Driver(policy.act, policy.world_options, waypoints=policy.waypoints)


def runs_planner(path: Path, waypoints: bool | None) -> bool:
    """Whether the policy file drives behind the waypoint planner with ``--waypoints``
    (None: as the file says; a run's snapshots record no planner, the shipped file does)."""
    if str(path) == TEACHER:
        return False
    from sesn.agents import load_policy

    return load_policy(path, waypoints=waypoints).waypoints is not None


def policy_digest(path: Path) -> str:
    """A policy's identity in cache keys: its file's sha256 (the teacher: its code's)."""
    if str(path) == TEACHER:  # the teacher's code is its identity
        from sesn.world import expert

        return source_digest(expert)
    return file_digest(path)


def style_row(policy: Driver, scenarios: list[Any], w: tuple[float, ...], episodes: int,
              seed: int) -> dict[str, Any]:
    """One report row: the style metrics of ``w`` pooled over ``episodes`` on each scenario
    (scenario k: seed + 7919 k), with their spreads over the episodes and the mean vector
    return."""
    from sesn.evaluation import evaluate
    from sesn.metrics import aggregate

    eps: list[Any] = []
    for k, scn in enumerate(scenarios):
        eps.extend(evaluate(policy.act, scn, episodes, w, num_envs=min(50, episodes),
                            seed=seed + 7919 * k, world_options=policy.world_options,
                            privileged=policy.privileged, waypoints=policy.waypoints)[1])
    m = aggregate(eps)
    row = {"preference": [float(x) for x in w], "n": int(m["n"]),
           **{k: float(m[k]) for k in STYLE_METRICS},
           # the spread over the episodes, so a step along an edge can be set against noise
           **{f"{k}_std": float(m[f"{k}_std"]) for k in STYLE_METRICS if f"{k}_std" in m},
           "vector_return": np.mean([e.vector_return for e in eps], axis=0).tolist()}
    return row


SECTIONS: dict[str, tuple[str, ...]] = {
    "styles": ("episodes",), "edges": ("edge_episodes",),
    "grid": ("grid_episodes", "grid_step")}
"""The report's parts and the counts each depends on: a call that changes only one part's
counts re-runs only that part."""


def _maps() -> tuple[list[Any], list[Any]]:
    """The difficult map, and the test suite's crowd maps."""
    from sesn.world.scenario import load_scenario
    from sesn.world.suites import load_suite

    return ([load_scenario("difficult")],
            [m.scenario for m in load_suite("test") if m.group == "crowd"])


def evaluate_styles(policy: Driver, name: str, episodes: int, seed: int,
                    log: Any = print) -> dict[str, Any]:
    """The four styles on the difficult map and on the test crowds."""
    difficult, crowd = _maps()
    out = {}
    for maps_name, maps in (("difficult", difficult), ("test crowd", crowd)):
        table = {}
        for style, w in STYLES.items():
            table[style] = style_row(policy, maps, w, episodes, seed)
            log(f"{name} {maps_name} {style}: SR {table[style]['sr']:.2f} "
                f"clearance_people {table[style]['clearance_people']:.2f}")
        out[maps_name] = table
    return out


def evaluate_edges(policy: Driver, name: str, episodes: int, seed: int,
                   log: Any = print) -> dict[str, Any]:
    """``EDGE_POINTS`` preferences along each edge of the simplex, on the difficult map."""
    difficult, _ = _maps()
    out = {}
    for edge in EDGES:
        out[edge] = [style_row(policy, difficult, tuple(w), episodes, seed)
                     for w in edge_points(edge)]
        log(f"{name} edge {edge} done")
    return out


def evaluate_grid(policy: Driver, name: str, episodes: int, step: float, seed: int,
                  log: Any = print) -> dict[str, Any]:
    """Every w of the simplex grid and the default w on the difficult map, with the front's
    hypervolume and expected utility."""
    from sesn.evaluation import default_ref_point
    from sesn.mo_metrics import front_quality, simplex_grid

    difficult, _ = _maps()
    grid = simplex_grid(step)
    rows = [style_row(policy, difficult, tuple(w), episodes, seed) for w in grid]
    default = style_row(policy, difficult, tuple(DEFAULT_PREFERENCE), episodes, seed)
    ref = default_ref_point(difficult[0].step_limit)
    returns = np.array([r["vector_return"] for r in rows])
    log(f"{name} grid done")
    return {"rows": rows, "default": default, **front_quality(returns, grid, ref)}


def _section(policy: Driver, name: str, section: str, counts: dict[str, Any],
             seed: int) -> Any:
    """One part of ``evaluate_policy`` (``SECTIONS``)."""
    if section == "styles":
        return evaluate_styles(policy, name, counts["episodes"], seed)
    if section == "edges":
        return evaluate_edges(policy, name, counts["edge_episodes"], seed)
    return evaluate_grid(policy, name, counts["grid_episodes"], counts["grid_step"], seed)


def _section_in_worker(path: Path, waypoints: bool | None, section: str,
                       counts: dict[str, Any], seed: int) -> Any:
    """``_section`` in a ``--jobs`` worker process, with a driver of its own."""
    return _section(policy_driver(path, waypoints), path.name, section, counts, seed)


def evaluate_policy(path: Path, episodes: int, edge_episodes: int, grid_episodes: int,
                    grid_step: float, seed: int, waypoints: bool | None = None,
                    reuse: dict[str, Any] | None = None,
                    pool: Executor | None = None) -> dict[str, Any]:
    """Styles, edges and grid of one policy (see the module docstring); ``waypoints``:
    ``load_policy``'s (None: as the file says). ``reuse``: an earlier result of the same
    policy, seed and settings; each part whose counts (``SECTIONS``) are unchanged is taken
    from it instead of run again. ``pool``: the parts left run in its processes side by side
    (each part's episodes and seeds are its own, so the results are the same)."""
    counts = {"episodes": episodes, "edge_episodes": edge_episodes,
              "grid_episodes": grid_episodes, "grid_step": grid_step}
    out: dict[str, Any] = {"policy": str(path), **counts}
    todo = []
    for section, depends in SECTIONS.items():
        if reuse is not None and section in reuse and all(
                reuse.get(k) == counts[k] for k in depends):
            out[section] = reuse[section]
        else:
            todo.append(section)
    if pool is not None and len(todo) > 1:
        futures = {sec: pool.submit(_section_in_worker, path, waypoints, sec, counts, seed)
                   for sec in todo}
        out.update({sec: f.result() for sec, f in futures.items()})
    elif todo:
        policy = policy_driver(path, waypoints)
        out.update({sec: _section(policy, path.name, sec, counts, seed) for sec in todo})
    return out


# -- report -----------------------------------------------------------------------------------
def checks(result: dict[str, Any]) -> dict[str, Any]:
    """Every target of the report with its value and whether it holds."""
    out: dict[str, Any] = {"styles": {}, "edges": {}}
    for maps_name, table in result["styles"].items():
        out["styles"][maps_name] = [
            {"target": name, "value": float(fn(table)), "holds": _check(float(fn(table)), op, b)}
            for name, fn, op, b in TARGETS]
    for edge, rows in result["edges"].items():
        out["edges"][edge] = edge_checks(edge, rows)
    grid = result["grid"]
    base = grid["default"]["sr"]
    worst = max(abs(r["sr"] - base) for r in grid["rows"])
    out["grid_sr_band"] = {"default_sr": base, "largest_gap": worst,
                           "holds": bool(worst <= SR_BAND + 1e-9)}
    return out


def _fmt(x: float | None, digits: int = 2) -> str:
    return "-" if x is None or not np.isfinite(x) else f"{x:.{digits}f}"


def render(results: dict[str, dict[str, Any]]) -> str:
    lines = ["# Preference report: does w change the driving style?", "",
             "Made by `python -m sesn.training.preference_report` (module docstring: what is "
             "measured). Styles: safety-heavy [0.8, 0.1, 0.1], efficiency-heavy "
             "[0.1, 0.8, 0.1], smoothness-heavy [0.1, 0.1, 0.8], default "
             f"{list(DEFAULT_PREFERENCE)}.", ""]
    for label, res in results.items():
        ck = checks(res)
        ran = res.get("planner")
        planner = "not recorded" if ran is None else ("on" if ran else "off")
        choice = res.get("waypoints", "auto")  # where on, the key holds the planner's settings
        choice = choice if isinstance(choice, str) else "on"
        lines += [f"## {label}", "", f"Policy `{res['policy']}`; {res['episodes']} episodes per "
                  f"style and map, {res['edge_episodes']} per edge point, "
                  f"{res['grid_episodes']} per grid point; waypoint planner {planner} "
                  f"(`--waypoints {choice}`).", ""]
        for maps_name, table in res["styles"].items():
            lines += [f"### Styles on {maps_name}", "",
                      "| w | " + " | ".join(STYLE_METRICS) + " |",
                      "|---" * (len(STYLE_METRICS) + 1) + "|"]
            for name, row in table.items():
                lines.append(f"| {name} | " + " | ".join(_fmt(row[k]) for k in STYLE_METRICS)
                             + " |")
            lines += ["", "| target | value | holds |", "|---|---|---|"]
            for c in ck["styles"][maps_name]:
                lines.append(f"| {c['target']} | {_fmt(c['value'])} | "
                             f"{'yes' if c['holds'] else 'no'} |")
            lines.append("")
        lines += ["### Edges of the simplex (difficult map)", ""]
        for edge, rows in res["edges"].items():
            keys = ["sr", *DRIVERS]
            lines += [f"{edge} (plot: img/{slug(label)}-{edge}.png)", "",
                      "| w | " + " | ".join(keys) + " |", "|---" * (len(keys) + 1) + "|"]
            for r in rows:
                w = ", ".join(f"{x:.2f}" for x in r["preference"])
                lines.append(f"| [{w}] | " + " | ".join(_fmt(r[k]) for k in keys) + " |")
            mono = ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in ck["edges"][edge].items())
            lines += ["", f"Monotone with its weight: {mono}.", ""]
            if all(r["n"] >= 2 and any(f"{k}_std" in r for k in DRIVERS) for r in rows):
                beyond = [f"{k} into [{', '.join(f'{x:.2f}' for x in rows[i]['preference'])}]"
                          f" (z {zs:.1f})" for k, found in steps_against(edge, rows).items()
                          for i, zs in found]
                lines += [f"Steps against the weight by more than {NOISE_Z:g} standard errors "
                          f"of the difference: {'; '.join(beyond) if beyond else 'none'}.", ""]
        g, band = res["grid"], ck["grid_sr_band"]
        lines += ["### Simplex grid (difficult map)", "",
                  f"{len(g['rows'])} preferences (spacing {res['grid_step']}): SR from "
                  f"{min(r['sr'] for r in g['rows']):.2f} to "
                  f"{max(r['sr'] for r in g['rows']):.2f}; default w SR {band['default_sr']:.2f},"
                  f" largest gap {band['largest_gap']:.2f} (target <= {SR_BAND}: "
                  f"{'holds' if band['holds'] else 'fails'}). Hypervolume "
                  f"{g['hypervolume']:.4g}, expected utility {g['expected_utility']:.2f}, "
                  f"front size {g['cardinality']}. Pareto picture: "
                  f"img/{slug(label)}-front.png.", ""]
    return "\n".join(lines) + "\n"


def slug(label: str) -> str:
    """A label as a file name: characters other than letters, digits, - and _ become -."""
    return "".join(c if c.isalnum() or c in "-_" else "-" for c in label)


def draw(results: dict[str, dict[str, Any]], img: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    img.mkdir(parents=True, exist_ok=True)
    for label, res in results.items():
        for edge, rows in res["edges"].items():
            keys = list(DRIVERS)
            fig, axes = plt.subplots(1, len(keys), figsize=(3.0 * len(keys), 3.0),
                                     constrained_layout=True)
            a, b = EDGES[edge]
            t = [r["preference"][b] for r in rows]
            for ax, k in zip(axes, keys, strict=True):
                ax.plot(t, [r[k] for r in rows], "o-")
                ax.set_title(k, fontsize=9)
                ax.set_xlabel(f"w[{'sem'[b]}] (w[{'sem'[a]}] = 1 - it)", fontsize=8)
            fig.suptitle(f"{label}: edge {edge}, difficult map", fontsize=10)
            fig.savefig(img / f"{slug(label)}-{edge}.png", dpi=80)
            plt.close(fig)
        g = res["grid"]
        ret = np.array([r["vector_return"] for r in g["rows"]])
        names = ("safety", "efficiency", "smoothness")
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
        for ax, (i, j) in zip(axes, ((0, 1), (1, 2), (0, 2)), strict=True):
            sc = ax.scatter(ret[:, i], ret[:, j], c=[r["sr"] for r in g["rows"]], cmap="viridis",
                            vmin=0, vmax=1, s=18)
            ax.set_xlabel(f"return {names[i]}")
            ax.set_ylabel(f"return {names[j]}")
        fig.colorbar(sc, ax=axes, label="SR")
        fig.suptitle(f"{label}: mean vector return per grid w (difficult map)", fontsize=10)
        fig.savefig(img / f"{slug(label)}-front.png", dpi=80)
        plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    from sesn.jsonio import strict_json

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+", type=Path,
                    help=f"policy files; {TEACHER!r}: the styled training teacher")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--labels", default=None, help="comma-separated names, one per policy")
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--edge-episodes", type=int, default=100)
    ap.add_argument("--grid-episodes", type=int, default=100)
    ap.add_argument("--grid-step", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=4242)
    add_jobs_argument(ap, "a policy's styles, edges and grid")
    add_torch_threads_argument(ap)
    add_waypoints_argument(ap)
    args = ap.parse_args(argv)
    set_torch_threads(args.torch_threads)
    waypoints = shield_choice(args.waypoints)
    labels = (args.labels.split(",") if args.labels
              else [p.parent.parent.name + "/" + p.stem if p.parent.name == "snapshots"
                    else p.stem for p in args.policies])
    if len(labels) != len(args.policies):
        print(f"preference_report: {len(labels)} labels for {len(args.policies)} policies",
              file=sys.stderr)
        return 2
    for p in args.policies:
        if str(p) != TEACHER and not p.is_file():
            print(f"preference_report: {p}: no such policy file", file=sys.stderr)
            return 2
    args.out.mkdir(parents=True, exist_ok=True)
    results = {}
    with process_pool(args.jobs, args.torch_threads) as pool:
        for label, path in zip(labels, args.policies, strict=True):
            cache = args.out / f"{slug(label)}.json"
            counts = {"episodes": args.episodes, "edge_episodes": args.edge_episodes,
                      "grid_episodes": args.grid_episodes, "grid_step": args.grid_step}
            key = {"policy": str(path), "sha256": policy_digest(path), "seed": args.seed,
                   # the choice, replaced by the planner's settings where it is on
                   "waypoints": args.waypoints, **defaults_key(waypoints)}
            old = json.loads(cache.read_text()) if cache.exists() else None
            if old is not None and any(old.get(k) != v for k, v in key.items()):
                old = None  # another policy, seed or setting: nothing in it can be reused
            planner = runs_planner(path, waypoints)
            if not planner and args.waypoints == "auto" and str(path) != TEACHER:
                print(f"note: {path} records no waypoint planner, so it runs without it "
                      "(--waypoints on adds it)", file=sys.stderr)
            res = old
            if res is None or any(res.get(k) != v for k, v in counts.items()):
                res = {**evaluate_policy(path, args.episodes, args.edge_episodes,
                                         args.grid_episodes, args.grid_step, args.seed,
                                         waypoints=waypoints, reuse=old, pool=pool), **key}
                cache.write_text(json.dumps(res, indent=1))  # a cache: NaN kept as NaN
            results[label] = {**res, "planner": planner}
    draw(results, args.out / "img")
    (args.out / "README.md").write_text(render(results))
    (args.out / "results.json").write_text(json.dumps(
        strict_json({label: {**res, "checks": checks(res)} for label, res in results.items()}),
        indent=1, allow_nan=False))
    print(f"wrote {args.out / 'README.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
