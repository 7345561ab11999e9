"""One policy against many: the front of one SESN policy over the simplex grid against the front
of fixed-w baselines (the preference issue, item 4), by hypervolume and expected utility.

    python -m sesn.training.one_vs_many --sesn POLICY --fixed POLICY [POLICY ...] --out DIR
        [--map difficult] [--episodes 20] [--grid-step 0.1] [--waypoints auto|on|off]

SESN runs every w of the simplex grid (``--grid-step``) and contributes one point (its mean
undiscounted vector return [safety, efficiency, smoothness]) per w. A fixed-w policy (``sesn
train --method td3 --baseline-preference W``) does not read w, so it runs once and contributes one
point. Both fronts are measured against the same reference point
(``sesn.evaluation.default_ref_point`` of the map) and, for the expected utility, the same
weights (the grid): EU = mean over the grid's w of the best w . v that the set offers
(``sesn.mo_metrics``). The env steps that trained each policy are read from its run directory
(the snapshot's name, else the run's final summary), so the table shows whether the totals are
equal.

``--waypoints`` runs every policy with or without the waypoint planner (default auto: as each
file says), so both sets drive with the same stack; the safety filter is as each file was
trained.

Writes OUT/README.md (the comparison, every point), OUT/results.json (with each file's sha256
and the digests of the filter's and planner's code) and OUT/img/front.png (pairs of
objectives); evaluations are cached per policy file and preference set in OUT/cache/ (keyed by
the file's bytes).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np

from sesn.agents.shield import shield_choice
from sesn.agents.waypoints import add_waypoints_argument
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads
from sesn.training.result_cache import cached, choice_tag, defaults_key, file_digest


def training_steps(policy: Path) -> int | None:
    """Env steps that produced a policy file: policy_<steps>.pt, else its run's final summary."""
    m = re.fullmatch(r"policy_(\d+)", policy.stem)
    if m:
        return int(m.group(1))
    from sesn.agents.checkpoint import load_checkpoint

    final = policy.parent / "final.pt"
    if final.exists():
        return int(load_checkpoint(final)["trainer"]["summary"]["env_steps"])
    return None


def training_preference(policy: Path) -> list[float] | None:
    """The fixed w a baseline was trained on, from its run's run.json (None if not found)."""
    for run in (policy.parent, policy.parent.parent):
        info = run / "run.json"
        if info.exists():
            cfg = json.loads(info.read_text()).get("config", {})
            return cfg.get("env", {}).get("baseline_preference")
    return None


def _points(policy: Path, scenario: Any, prefs: np.ndarray, episodes: int, seed: int,
            waypoints: bool | None = None) -> dict[str, Any]:
    from sesn.agents import load_policy
    from sesn.evaluation import preference_rows

    pol = load_policy(policy, waypoints=waypoints)
    rows, _ = preference_rows(pol.act, scenario, [tuple(w) for w in prefs], episodes, seed=seed,
                              world_options=pol.world_options, waypoints=pol.waypoints)
    return {"rows": rows}


def evaluate_sets(sesn: Path, fixed: list[Path], map_name: str, episodes: int,
                  grid_step: float, out: Path, seed: int = 5150,
                  log: Any = print, waypoints: bool | None = None) -> dict[str, Any]:
    """Both fronts and their quality (see the module docstring)."""
    from sesn.evaluation import default_ref_point
    from sesn.mo_metrics import front_quality, hypervolume, simplex_grid
    from sesn.world.scenario import load_scenario

    scenario = load_scenario(map_name)
    grid = simplex_grid(grid_step)
    ref = default_ref_point(scenario.step_limit)

    def points(policy: Path, prefs: np.ndarray) -> dict[str, Any]:
        digest = file_digest(policy)
        key = {"policy": str(policy), "sha256": digest, "map": map_name,
               "episodes": episodes, "preferences": prefs.round(6).tolist(), "seed": seed,
               **defaults_key(waypoints)}
        # the preference set is in the name too: one file given both as --sesn and --fixed
        # (the grid and its own w) keeps two caches instead of overwriting one with the other
        prefs_tag = hashlib.sha256(json.dumps(key["preferences"]).encode()).hexdigest()[:8]
        name = f"{digest[:16]}-{map_name}-{prefs_tag}{choice_tag(None, waypoints)}.json"
        res = cached(out / "cache" / name, key,
                     lambda: _points(policy, scenario, prefs, episodes, seed, waypoints))
        log(f"{policy}: {len(res['rows'])} point(s) on {map_name}")
        return res

    sesn_res = points(sesn, grid)
    sesn_rows = sesn_res["rows"]
    fixed_rows, fixed_digests = [], []
    for p in fixed:
        w = training_preference(p)
        res = points(p, np.array([w if w is not None else [1 / 3] * 3]))
        (row,) = res["rows"]
        fixed_rows.append({**row, "policy": str(p), "trained_w": w,
                           "steps": training_steps(p)})
        fixed_digests.append(res["key"]["sha256"])
    sets = {
        "SESN (one policy)": {
            "points": sesn_rows, "policies": [str(sesn)], "sha256": [sesn_res["key"]["sha256"]],
            "steps": training_steps(sesn),
            **front_quality(np.array([r["vector_return"] for r in sesn_rows]), grid, ref)},
        f"fixed w ({len(fixed)} policies)": {
            "points": fixed_rows, "policies": [str(p) for p in fixed],
            "sha256": fixed_digests,
            "steps": (sum(r["steps"] for r in fixed_rows)
                      if all(r["steps"] is not None for r in fixed_rows) else None),
            **front_quality(np.array([r["vector_return"] for r in fixed_rows]), grid, ref)},
    }
    # the default reference point (the worst return the step limit allows) is far from every
    # point, so a second one: 1 below the worst return of any point of either set
    every = np.array([r["vector_return"] for s in sets.values() for r in s["points"]])
    nadir = every.min(axis=0) - 1.0
    for s in sets.values():
        s["hypervolume_nadir"] = hypervolume(np.array([r["vector_return"] for r in s["points"]]),
                                             nadir)
    # which files and which filter and planner code made it, so a report of a file trained
    # again, or of other code, can be told from a current one (sesn.training.preference_standing)
    return {"map": map_name, "episodes": episodes, "grid_step": grid_step,
            "waypoints": waypoints, **defaults_key(waypoints),
            "ref_point": [float(x) for x in ref], "nadir_ref_point": nadir.tolist(),
            "sets": sets}


def _fmt_w(w: Any) -> str:
    return "-" if w is None else "[" + ", ".join(f"{x:.2f}" for x in w) + "]"


def _num(x: float | None, digits: int = 2) -> str:
    return "-" if x is None or not np.isfinite(x) else f"{x:.{digits}f}"


def _planner(waypoints: bool | None) -> str:
    return "as each file says" if waypoints is None else ("on" if waypoints else "off")


def render(res: dict[str, Any]) -> str:
    ref = ", ".join(f"{x:.0f}" for x in res["ref_point"])
    nadir = ", ".join(f"{x:.0f}" for x in res["nadir_ref_point"])
    lines = ["# One policy against many", "",
             "Made by `python -m sesn.training.one_vs_many` (its docstring says what is "
             f"measured). Map `{res['map']}`, {res['episodes']} episodes per point, simplex grid "
             f"spacing {res['grid_step']}; reference point [{ref}] (the worst returns the "
             f"step limit allows); nadir reference point [{nadir}] (1 below the worst return of "
             f"any point of either set); waypoint planner {_planner(res.get('waypoints'))}.",
             "",
             "| set | policies | env steps in all | hypervolume | hypervolume (nadir ref.) | "
             "expected utility | front size |", "|---|---|---|---|---|---|---|"]
    for name, s in res["sets"].items():
        steps = "-" if s["steps"] is None else f"{s['steps']:,}"
        lines.append(f"| {name} | {len(s['policies'])} | {steps} | {s['hypervolume']:.4g} | "
                     f"{s['hypervolume_nadir']:.4g} | {s['expected_utility']:.2f} | "
                     f"{s['cardinality']} |")
    lines.append("")
    names = list(res["sets"])
    for key, what in (("hypervolume", "Hypervolume"), ("hypervolume_nadir", "Nadir hypervolume")):
        a, b = (res["sets"][n][key] for n in names[:2])
        ratio = f"{a / b:.3f}" if b > 0 else "- (the fixed-w set has none)"
        lines.append(f"{what} ratio {names[0]} / {names[1]}: {ratio}.")
    lines.append("")
    lines += ["## Fixed-w policies", "",
              "| policy | trained w | env steps | SR | CR | AT (s) | vector return |",
              "|---|---|---|---|---|---|---|"]
    for r in res["sets"][names[1]]["points"]:
        v = ", ".join(f"{x:.0f}" for x in r["vector_return"])
        lines.append(f"| `{r['policy']}` | {_fmt_w(r['trained_w'])} | {r['steps']} | "
                     f"{_num(r['sr'])} | {_num(r['cr'])} | {_num(r['at'], 1)} | [{v}] |")
    lines += ["", "## SESN over the grid", "", "| w | SR | CR | AT (s) | vector return |",
              "|---|---|---|---|---|"]
    for r in res["sets"][names[0]]["points"]:
        v = ", ".join(f"{x:.0f}" for x in r["vector_return"])
        lines.append(f"| {_fmt_w(r['preference'])} | {_num(r['sr'])} | {_num(r['cr'])} | "
                     f"{_num(r['at'], 1)} | [{v}] |")
    lines += ["", "Pareto picture: img/front.png (pairs of objectives).", ""]
    return "\n".join(lines)


def draw(res: dict[str, Any], out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from sesn.mo_metrics import pareto_indices

    out.parent.mkdir(parents=True, exist_ok=True)
    names = ("safety", "efficiency", "smoothness")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True)
    for ax, (i, j) in zip(axes, ((0, 1), (1, 2), (0, 2)), strict=True):
        for (label, s), colour, marker in zip(res["sets"].items(), ("#1f77b4", "#d62728"),
                                              ("o", "s"), strict=True):
            p = np.array([r["vector_return"] for r in s["points"]])
            ax.scatter(p[:, i], p[:, j], s=20, color=colour, marker=marker, label=label,
                       alpha=0.8)
            f = p[pareto_indices(p[:, [i, j]])]
            f = f[np.argsort(f[:, i])]
            ax.plot(f[:, i], f[:, j], "-", color=colour, lw=1)
        ax.set_xlabel(f"return {names[i]}")
        ax.set_ylabel(f"return {names[j]}")
        ax.grid(alpha=0.3)
    axes[0].legend(frameon=False, fontsize=8)
    fig.suptitle(f"Mean vector returns on {res['map']}: one SESN policy over the simplex grid "
                 f"against fixed-w policies (lines: 2-D non-dominated points)", fontsize=10)
    fig.savefig(out, dpi=80)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    from sesn.jsonio import strict_json

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sesn", type=Path, required=True, help="the SESN policy file")
    ap.add_argument("--fixed", type=Path, nargs="+", required=True,
                    help="fixed-w policy files (td3 runs with --baseline-preference)")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--map", default="difficult")
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--grid-step", type=float, default=0.1)
    add_torch_threads_argument(ap)
    add_waypoints_argument(ap)
    args = ap.parse_args(argv)
    set_torch_threads(args.torch_threads)
    for p in (args.sesn, *args.fixed):
        if not p.is_file():
            print(f"one_vs_many: {p}: no such policy file", file=sys.stderr)
            return 2
    if args.episodes < 1:
        print("one_vs_many: --episodes must be at least 1", file=sys.stderr)
        return 2
    res = evaluate_sets(args.sesn, args.fixed, args.map, args.episodes, args.grid_step, args.out,
                        waypoints=shield_choice(args.waypoints))
    draw(res, args.out / "img" / "front.png")
    (args.out / "README.md").write_text(render(res))
    (args.out / "results.json").write_text(json.dumps(strict_json(res), indent=1,
                                                      allow_nan=False))
    print(f"wrote {args.out / 'README.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
