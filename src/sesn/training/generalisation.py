"""Generalisation report: select each run on the validation suite, score it on the test suites.

    python -m sesn.training.generalisation [RUN_DIR ...] --out docs/generalisation
        [--episodes 100] [--validation-episodes 20] [--snapshots 5] [--pictures WEIGHTS]
        [--baseline WEIGHTS] [--shield auto|on|off] [--waypoints auto|on|off] [--jobs 1]

For every run: the last ``--snapshots`` snapshots (the final one among them) are scored on the
validation suite (``--validation-episodes`` per map, the default w) and the best is chosen
(``RULE``; never the test suites). The chosen policy then runs ``--episodes`` episodes on every
map of the ``test`` suite and of the ``paper`` suite (the simple and difficult maps from their
own task and from 20 random start/goal pairs). Results are cached in each run directory
(``generalisation.json``), so a second call only rewrites the report.

Writes OUT/README.md (tables per layout kind and seed, the targets and whether they hold, each
run's training wall time) and OUT/results.json; with ``--pictures WEIGHTS``, OUT/img/<kind>.png
shows that policy's paths on the first test map of each layout kind. ``--baseline WEIGHTS``
adds a column for a policy file (e.g. the shipped one) scored the same way without selection
(cached in OUT/baseline.json); with no RUN_DIR the report is of that file alone.
``--shield on|off`` runs every policy with or without the safety filter (``sesn.agents.shield``;
default auto: as each file was trained) and keeps its caches apart (``*-shield-on.json``);
``--waypoints on|off`` likewise for the waypoint planner (``sesn.agents.waypoints``: the policy
aimed along a path on a map of its own scans; ``*-waypoints-on.json``). ``--jobs N`` runs the
snapshots' validation and the test and paper suites of every run and of the baseline in up to
N processes side by side (same results: every suite has its own episodes and seeds).
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
from collections.abc import Callable
from concurrent.futures import Executor, Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from sesn.agents.shield import add_shield_argument, shield_choice
from sesn.agents.waypoints import add_waypoints_argument
from sesn.preferences import DEFAULT_PREFERENCE
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads
from sesn.training.result_cache import cached, choice_tag, defaults_key, file_digest
from sesn.training.workers import add_jobs_argument, process_pool

RULE = "max validation-suite mean SR, then min mean CR, then the later snapshot"
TARGETS = {
    "test mean SR": ("test", "mean", "sr", ">=", 0.90),
    "test every kind SR": ("test", "min_group", "sr", ">=", 0.75),
    "test mean CR": ("test", "mean", "cr", "<=", 0.05),
    "difficult SR": ("paper", "difficult", "sr", ">=", 0.97),
    "simple SR": ("paper", "simple", "sr", ">=", 0.99),
    "difficult random tasks SR": ("paper", "difficult (random tasks)", "sr", ">=", 0.97),
    "simple random tasks SR": ("paper", "simple (random tasks)", "sr", ">=", 0.99),
    "open path ratio": ("test", "open", "path_ratio", "<=", 1.25),
}
"""Targets of the generalisation issue: (suite, row, key, comparison, bound)."""
OPEN_KINDS = ("open", "crowd")


def _candidates(run: Path, last: int) -> list[Path]:
    """The last snapshots (the final one among them), else the run's final policy.pt."""
    snaps = sorted((run / "snapshots").glob("policy_*.pt"))[-last:] if last > 0 else []
    final = run / "policy.pt"
    return snaps or ([final] if final.exists() else [])


def _suite(policy_path: Path, suite: str, episodes: int, seed: int,
           shield: bool | None = None, waypoints: bool | None = None) -> dict[str, Any]:
    from sesn.agents import load_policy
    from sesn.evaluation import suite_rows
    from sesn.world.suites import load_suite

    policy = load_policy(policy_path, shield=shield, waypoints=waypoints)
    return suite_rows(policy.act, load_suite(suite), episodes, DEFAULT_PREFERENCE,
                      num_envs=min(episodes, 50), seed=seed,
                      world_options=policy.world_options, waypoints=policy.waypoints)


def _summary(run: Path) -> dict[str, Any]:
    """The training summary of the run's furthest file: final.pt, or checkpoint.pt where the
    run went on (a resumed, fine-tuned run stopped before its end keeps an older final.pt)."""
    from sesn.agents.checkpoint import load_checkpoint

    found = [dict(load_checkpoint(run / name)["trainer"]["summary"])
             for name in ("final.pt", "checkpoint.pt") if (run / name).exists()]
    return max(found, key=lambda d: d.get("env_steps", 0), default={})


def validation_result(weights: Path, episodes: int, shield: bool | None = None,
                      waypoints: bool | None = None) -> dict[str, Any]:
    """The validation suite's rows for one policy file, cached beside it (keyed by its bytes),
    so snapshots can be scored while the run still trains and selection reuses the scores.
    ``shield``, ``waypoints``: ``load_policy``'s (None: as the file was trained)."""
    from sesn.world.suites import load_suite

    cache = weights.with_name(
        f"{weights.stem}.validation-{episodes}{choice_tag(shield, waypoints)}.json")
    maps = [m.scenario.name for m in load_suite("validation")]  # a changed suite is re-scored
    return cached(cache, {"sha256": file_digest(weights), "episodes": episodes, "maps": maps,
                          **defaults_key(waypoints, shield)},
                   lambda: _suite(weights, "validation", episodes, seed=2024, shield=shield,
                                  waypoints=waypoints))


def _call(pool: Executor | None, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Future[Any]:
    """``fn(*args, **kwargs)`` in ``pool`` (a worker process), else here and now."""
    if pool is not None:
        return pool.submit(fn, *args, **kwargs)
    done: Future[Any] = Future()
    done.set_result(fn(*args, **kwargs))
    return done


def evaluate_run(run: Path, episodes: int, val_episodes: int, last: int,
                 log: Any = print, shield: bool | None = None,
                 waypoints: bool | None = None, pool: Executor | None = None) -> dict[str, Any]:
    """Selection and test results of one run (cached in RUN/generalisation.json); ``pool``:
    the snapshots' validation and the test and paper suites run in its processes."""
    candidates = _candidates(run, last)
    key = {"episodes": episodes, "validation_episodes": val_episodes, "snapshots": last,
           "candidates": [str(p) for p in candidates], **defaults_key(waypoints, shield)}
    if not candidates:
        raise FileNotFoundError(f"{run}: no snapshots/policy_*.pt and no policy.pt")

    def select_and_test() -> dict[str, Any]:
        rows: list[dict[str, Any]] = []
        scored = [_call(pool, validation_result, path, val_episodes, shield, waypoints)
                  for path in candidates]
        for path, future in zip(candidates, scored, strict=True):
            res = future.result()
            rows.append({"path": str(path), "val_sr": res["mean"]["sr"],
                         "val_cr": res["mean"]["cr"],
                         "val_groups": {g["group"]: g["sr"] for g in res["groups"]},
                         "order": len(rows)})
            log(f"{path}: validation SR {rows[-1]['val_sr']:.3f} CR {rows[-1]['val_cr']:.3f}")
        best = max(rows, key=lambda r: (r["val_sr"], -r["val_cr"], r["order"]))
        log(f"{run}: selected {best['path']}")
        test = _call(pool, _suite, Path(best["path"]), "test", episodes, seed=4096,
                     shield=shield, waypoints=waypoints)
        paper = _call(pool, _suite, Path(best["path"]), "paper", episodes, seed=8192,
                      shield=shield, waypoints=waypoints)
        return {"rule": RULE, "selection": rows, "selected": best["path"],
                "test": test.result(), "paper": paper.result(),
                "summary": _summary(run),
                "run": json.loads((run / "run.json").read_text())
                if (run / "run.json").exists() else {}}

    return cached(run / f"generalisation{choice_tag(shield, waypoints)}.json", key, select_and_test)


def baseline_key(weights: Path, episodes: int, shield: bool | None,
                 waypoints: bool | None) -> dict[str, Any]:
    """The cache key of ``evaluate_weights``: a result made with other filter or planner
    choices or defaults is not reused."""
    return {"weights": str(weights), "sha256": file_digest(weights), "episodes": episodes,
            "shield_choice": shield, "waypoints_choice": waypoints,
            **defaults_key(waypoints, shield)}


def evaluate_weights(weights: Path, episodes: int, cache: Path, shield: bool | None = None,
                     waypoints: bool | None = None, pool: Executor | None = None
                     ) -> dict[str, Any]:
    """Test and paper suite results of one policy file (cached by its bytes, the episodes and
    the filter's and planner's choices and defaults, as the runs' results are); ``pool``: the
    two suites run in its processes."""
    def score() -> dict[str, Any]:
        test = _call(pool, _suite, weights, "test", episodes, seed=4096, shield=shield,
                     waypoints=waypoints)
        paper = _call(pool, _suite, weights, "paper", episodes, seed=8192, shield=shield,
                      waypoints=waypoints)
        return {"test": test.result(), "paper": paper.result(),
                "run": {"seed": f"baseline {weights.name}"}}

    return cached(cache, baseline_key(weights, episodes, shield, waypoints), score)


def _row(res: dict[str, Any], suite: str, name: str) -> dict[str, Any]:
    block = res[suite]
    if name == "mean":
        return block["mean"]
    if name == "min_group":
        return {"sr": block["mean"]["min_group_sr"]}
    for g in block["groups"]:
        if g["group"] == name:
            return g
    raise KeyError(name)


def _holds(value: float | None, op: str, bound: float) -> bool:
    if value is None or not np.isfinite(value):
        return False
    return value >= bound if op == ">=" else value <= bound


def _pct(v: float | None) -> str:
    return "-" if v is None or not np.isfinite(v) else f"{100 * v:.0f}"


def write_report(runs: list[Path], results: list[dict[str, Any]], out: Path,
                 argv: list[str], pictures: list[str],
                 baseline: dict[str, Any] | None = None,
                 pictures_of: Path | None = None) -> Path:
    seeds = [r["run"].get("seed", "?") for r in results]
    scored = results + ([baseline] if baseline else [])
    if not scored:
        raise ValueError("a report needs at least one run or a baseline")
    names = [f"seed {s}" for s in seeds] + ([f"`{Path(baseline['key']['weights']).name}` "
                                             "(no selection)"] if baseline else [])
    selection = (f"Selection: {RULE}, on the validation suite "
                 f"({results[0]['key']['validation_episodes']} episodes per map)"
                 if results else "No runs: the policy file alone, without selection")
    lines = [
        "# Generalisation to unseen factory layouts",
        "",
        f"Made by `python -m sesn.training.generalisation {' '.join(argv)}` on "
        f"{platform.node()} ({platform.machine()}, Python {platform.python_version()}).",
        "",
        f"Preference w = {list(DEFAULT_PREFERENCE)}. {selection}. Results: "
        f"{scored[0]['key']['episodes']} episodes per map of the test suite (5 maps per "
        "layout kind, seeds of their own) and of the paper's maps. Cells are SR % (CR %).",
    ]
    if results:
        lines += ["", "## Runs", "",
                  "| seed | command | env steps | training wall time | selected | validation SR |",
                  "|---|---|---|---|---|---|"]
    for r in results:
        s = r["summary"]
        sel = next(x for x in r["selection"] if x["path"] == r["selected"])
        lines.append(f"| {r['run'].get('seed')} | `{r['run'].get('command', '')}` | "
                     f"{s.get('env_steps', '?')} | {s.get('wall_time_s', float('nan')) / 60:.1f} "
                     f"min | {Path(r['selected']).name} | {_pct(sel['val_sr'])} % |")
    for suite, title in (("test", "Test suite, by layout kind"),
                         ("paper", "The paper's maps")):
        head = ["layout"] + [f"seed {s}" for s in seeds] + (
            ["mean over seeds", "path ratio (mean over seeds)"] if results else []) + names[
            len(seeds):]
        lines += ["", f"## {title}", "", "| " + " | ".join(head) + " |",
                  "|" + "---|" * len(head)]
        groups = [g["group"] for g in scored[0][suite]["groups"]] + ["mean"]
        for g in groups:
            rows = [_row(r, suite, g) for r in results]
            cells = [g] + [f"{_pct(row['sr'])} ({_pct(row['cr'])})" for row in rows]
            if results:
                ratios = [row["path_ratio"] for row in rows if row.get("path_ratio") is not None]
                cells += [_pct(float(np.mean([row["sr"] for row in rows]))),
                          f"{np.mean(ratios):.2f}" if ratios else "-"]
            if baseline:
                b = _row(baseline, suite, g)
                pr = b.get("path_ratio")
                cells.append(f"{_pct(b['sr'])} ({_pct(b['cr'])}), path ratio "
                             f"{'-' if pr is None else f'{pr:.2f}'}")
            lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## Targets", "",
              "| target | bound | " + " | ".join(names) + " |",
              "|---|---|" + "---|" * len(scored)]
    for name, (suite, which, key, op, bound) in TARGETS.items():
        cells = []
        for r in scored:
            v = _row(r, suite, which).get(key)
            shown = f"{v:.2f}" if key == "path_ratio" and v is not None else _pct(v)
            cells.append(f"{shown} {'yes' if _holds(v, op, bound) else 'no'}")
        limit = f"{op} {bound:.2f}" if key == "path_ratio" else f"{op} {100 * bound:.0f} %"
        lines.append(f"| {name} | {limit} | " + " | ".join(cells) + " |")
    if pictures:
        whose = f"`{pictures_of}`" if pictures_of is not None else "the pictured policy"
        lines += ["", f"## Paths of {whose}, one test map per layout kind", ""]
        lines += [f"![{Path(p).stem}](img/{Path(p).name})" for p in pictures]
    out.mkdir(parents=True, exist_ok=True)
    report = out / "README.md"
    report.write_text("\n".join(lines) + "\n")
    from sesn.jsonio import strict_json

    (out / "results.json").write_text(json.dumps(strict_json(
        {"runs": [str(r) for r in runs], "results": results}), indent=1, allow_nan=False))
    return report


def draw_pictures(weights: Path, out: Path, episodes: int = 10,
                  shield: bool | None = None, waypoints: bool | None = None) -> list[str]:
    """The policy's paths on the first test map of every layout kind (OUT/img/<kind>.png)."""
    from sesn.agents import load_policy
    from sesn.evaluation import evaluate
    from sesn.plots import plot_episodes
    from sesn.world.suites import load_suite

    policy = load_policy(weights, shield=shield, waypoints=waypoints)
    seen: set[str] = set()
    paths = []
    for sm in load_suite("test"):
        if sm.group in seen:
            continue
        seen.add(sm.group)
        m, eps = evaluate(policy.act, sm.scenario, episodes, DEFAULT_PREFERENCE, episodes, 99,
                          policy.world_options, waypoints=policy.waypoints)
        p = plot_episodes(sm.scenario, eps, out / "img" / f"{sm.group}.png",
                          title=f"{sm.group}: {sm.scenario.name}, {episodes} episodes, "
                                f"SR {100 * m['sr']:.0f} %")
        paths.append(str(p))
    return paths


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*", type=Path)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--validation-episodes", type=int, default=20)
    ap.add_argument("--snapshots", type=int, default=5, help="last snapshots considered")
    ap.add_argument("--pictures", type=Path, default=None, metavar="WEIGHTS")
    ap.add_argument("--baseline", type=Path, default=None, metavar="WEIGHTS")
    add_torch_threads_argument(ap)
    add_shield_argument(ap)
    add_waypoints_argument(ap)
    add_jobs_argument(ap, "the suites")
    args = ap.parse_args(argv)
    if not args.runs and args.baseline is None:
        ap.error("give at least one RUN_DIR or --baseline WEIGHTS")
    set_torch_threads(args.torch_threads)
    shield = shield_choice(args.shield)
    waypoints = shield_choice(args.waypoints)
    # threads only wait: each run's and the baseline's suites go to the pool together
    # (one thread, in turn, without a pool)
    with (process_pool(args.jobs, args.torch_threads) as pool,
          ThreadPoolExecutor(len(args.runs) + 1 if pool is not None else 1) as wait):
        runs = [wait.submit(evaluate_run, r, args.episodes, args.validation_episodes,
                            args.snapshots, shield=shield, waypoints=waypoints, pool=pool)
                for r in args.runs]
        base = (wait.submit(evaluate_weights, args.baseline, args.episodes,
                            args.out / "baseline.json", shield, waypoints, pool)
                if args.baseline else None)
        results = [f.result() for f in runs]
        baseline = base.result() if base is not None else None
    pictures = (draw_pictures(args.pictures, args.out, shield=shield, waypoints=waypoints)
                if args.pictures else [])
    print(write_report(args.runs, results, args.out, argv, pictures, baseline, args.pictures))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
