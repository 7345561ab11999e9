"""The report's figures, drawn through sesn.plots as PNGs beside the Markdown: Fig. 4 (learning
curves), Fig. 6 (success rates), Fig. 7 (one trajectory per method) and the Pareto front over the
simplex grid. Each returns its section's Markdown lines."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from sesn.preferences import DEFAULT_PREFERENCE, OBJECTIVES
from sesn.report.data import (
    Sweep,
    difficult_map,
    map_label,
    method_label,
    numbers,
    seed_rows,
    w_text,
)
from sesn.report.stats import mean_ci
from sesn.report.tables import front_table

REWARD_BINS = 40
MAX_POINT_LABELS = 21
"""Pareto pictures label their points with w only up to this many (step 0.2)."""


def figure(name: str, caption: str) -> list[str]:
    """A relative image link (alt text: the file's name) and its caption."""
    return [f"![{Path(name).stem}]({name})", "", f"*{caption}*", ""]


# ---------------------------------------------------------------------------- Fig. 4


def scalarised_returns(cols: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray] | None:
    """(env steps, w · R) of each training episode, w the episode's training preference."""
    try:
        steps = numbers(cols["env_steps"])
        w = np.stack([numbers(cols[k]) for k in ("w_s", "w_e", "w_m")], axis=1)
        r = np.stack([numbers(cols[k]) for k in ("ret_s", "ret_e", "ret_m")], axis=1)
    except KeyError:
        return None
    ret = (w * r).sum(axis=1)
    ok = np.isfinite(steps) & np.isfinite(ret)
    return steps[ok], ret[ok]


def binned_means(x: np.ndarray, y: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Mean of y in each bin of x (NaN for an empty bin); the last bin includes its right edge."""
    bins = len(edges) - 1
    idx = np.clip(np.digitize(x, edges[1:-1]), 0, bins - 1)
    sums = np.bincount(idx, weights=y, minlength=bins)
    counts = np.bincount(idx, minlength=bins)
    return np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)


def common_columns(values: np.ndarray) -> np.ndarray:
    """Mask of the columns of (runs, T) finite in every run: a band needs all seeds."""
    return np.all(np.isfinite(values), axis=0)


def reward_curves(sweep: Sweep) -> tuple[dict[str, tuple[np.ndarray, np.ndarray]], float]:
    """Per method, bin centres and (seeds, bins) mean scalarised returns on one bin grid."""
    per_run: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {}
    for method in sweep.methods:
        for seed in sweep.seeds:
            cols = sweep.run_csv(method, seed, "episodes.csv")
            data = scalarised_returns(cols) if cols is not None else None
            if data is not None and len(data[0]):
                per_run.setdefault(method, []).append(data)
    top = max((float(x.max()) for runs in per_run.values() for x, _ in runs), default=0.0)
    if top <= 0:
        return {}, 0.0
    edges = np.linspace(0.0, top, REWARD_BINS + 1)
    centres = 0.5 * (edges[1:] + edges[:-1])
    curves = {}
    for method, runs in per_run.items():
        values = np.array([binned_means(x, y, edges) for x, y in runs])
        keep = common_columns(values)
        if keep.any():
            curves[method_label(method)] = (centres[keep], values[:, keep])
    return curves, float(edges[1] - edges[0])


def aligned(series: list[dict[float, float]]) -> tuple[np.ndarray, np.ndarray] | None:
    """The x values every run has and (runs, T) values there; None when they share none."""
    if not series:
        return None
    common = sorted(set.intersection(*(set(s) for s in series)))
    if not common:
        return None
    return np.array(common), np.array([[s[x] for x in common] for s in series])


def validation_series(sweep: Sweep, method: str) -> list[list[dict[str, Any]]]:
    """Each seed's candidate snapshots (selection.json rows) with their validation SR."""
    out = []
    for seed in sweep.seeds:
        sel = sweep.selection(method, seed)
        rows = sel.get("rows") if isinstance(sel, dict) else None
        if rows:
            out.append([r for r in rows if r.get("val_sr") is not None
                        and r.get("env_steps") is not None])
    return [rows for rows in out if rows]


def validation_curves(sweep: Sweep) -> tuple[dict[str, Any], dict[str, Any]]:
    """Validation SR of the snapshots against env steps and against mean wall time."""
    by_steps: dict[str, Any] = {}
    by_time: dict[str, Any] = {}
    for method in sweep.methods:
        runs = validation_series(sweep, method)
        sr = aligned([{float(r["env_steps"]): float(r["val_sr"]) for r in rows}
                      for rows in runs])
        if sr is None:
            continue
        by_steps[method_label(method)] = sr
        wall = aligned([{float(r["env_steps"]): float(r.get("wall_time_s") or np.nan)
                         for r in rows} for rows in runs])
        if wall is None:
            continue
        # the seeds wrote snapshot k at the same env steps but not at the same time: the x of
        # a point is their mean wall time (over the seeds that recorded one)
        timed = np.isfinite(wall[1]).any(axis=0)
        if timed.any():
            x = np.array([np.nanmean(col) for col in wall[1][:, timed].T])
            order = np.argsort(x)
            by_time[method_label(method)] = (x[order], sr[1][:, timed][:, order])
    return by_steps, by_time


def training_sr_curves(sweep: Sweep) -> dict[str, Any]:
    """sr100 (training SR over the last 100 training episodes) from progress.csv."""
    curves = {}
    for method in sweep.methods:
        series = []
        for seed in sweep.seeds:
            cols = sweep.run_csv(method, seed, "progress.csv")
            if cols is None or "sr100" not in cols or "env_steps" not in cols:
                continue
            x, y = numbers(cols["env_steps"]), numbers(cols["sr100"])
            ok = np.isfinite(x) & np.isfinite(y)
            series.append(dict(zip(x[ok].tolist(), y[ok].tolist(), strict=True)))
        sr = aligned([s for s in series if s])
        if sr is not None:
            curves[method_label(method)] = sr
    return curves


def fig4(sweep: Sweep, out: Path) -> list[str]:
    from sesn.plots import plot_learning_curves

    lines = ["## Fig. 4: learning curves", "",
             "Mean over seeds (bold line) and 95 % Student-t confidence band (shaded; none with "
             "one seed). The paper averages its rewards over 200 consecutive episodes; here "
             "episodes are averaged in bins of env steps on one grid shared by all runs, and a "
             "bin is drawn only where every seed of the method has an episode.", ""]
    curves, width = reward_curves(sweep)
    if curves:
        plot_learning_curves(curves, out / "fig4_reward.png", ylabel="scalarised return w · R",
                             title="training episodes", student_t=True)
        lines += figure("fig4_reward.png",
                        "Scalarised return w · R of each training episode (w: the episode's "
                        f"training preference), mean per bin of {width:.0f} env steps")
    else:
        lines += ["No training episodes to draw (no finished run with an episodes.csv).", ""]
    by_steps, by_time = validation_curves(sweep)
    if by_steps:
        plot_learning_curves(by_steps, out / "fig4_validation_sr_env_steps.png",
                             ylabel="validation SR of the snapshots", student_t=True)
        lines += figure("fig4_validation_sr_env_steps.png",
                        "Validation SR of the snapshots (the validation maps, "
                        f"w = {w_text(DEFAULT_PREFERENCE)}) against env steps")
    if by_time:
        plot_learning_curves(by_time, out / "fig4_validation_sr_wall_time.png",
                             ylabel="validation SR of the snapshots",
                             xlabel="training wall time [s] (mean over seeds)", student_t=True)
        lines += figure("fig4_validation_sr_wall_time.png",
                        "Validation SR of the snapshots against the training wall time at "
                        "which each was written (mean over seeds)")
    if not by_steps:
        lines += ["No validation SR of snapshots (no done select job"
                  + (": the sweep evaluated the final checkpoints" if
                     sweep.spec.get("checkpoint") == "final" else "") + ").", ""]
    sr100 = training_sr_curves(sweep)
    if sr100:
        plot_learning_curves(sr100, out / "fig4_training_sr100.png",
                             ylabel="training SR over the last 100 episodes", student_t=True)
        lines += figure("fig4_training_sr100.png",
                        "Training SR over the last 100 training episodes (progress.csv) "
                        "against env steps")
    return lines


# ---------------------------------------------------------------------------- Fig. 6 and 7


def fig6(sweep: Sweep, out: Path) -> list[str]:
    from sesn.plots import plot_success_bars

    rates: dict[str, dict[str, float]] = {}
    for method in sweep.methods:
        for scenario in sweep.maps:
            est = mean_ci(r.get("sr") if r else None
                          for r in seed_rows(sweep, method, scenario, DEFAULT_PREFERENCE))
            if est.mean is not None:
                rates.setdefault(method_label(method), {})[map_label(scenario)] = est.mean
    lines = ["## Fig. 6: success rates", ""]
    if not rates:
        return lines + ["No evaluation at the default preference is done yet.", ""]
    plot_success_bars(rates, out / "fig6_success_rates.png",
                      title=f"success rate at w = {w_text(DEFAULT_PREFERENCE)}")
    return lines + figure("fig6_success_rates.png",
                          "Success rate per method and map, mean over seeds (Table 2's SR)")


def example_trajectory(sweep: Sweep, method: str,
                       scenario: str) -> tuple[int, dict[str, Any]] | None:
    """The lowest seed's first successful trajectory at the default w, else its first one."""
    for seed in sweep.seeds:
        row = sweep.evaluation(method, seed, scenario, DEFAULT_PREFERENCE)
        trajectories = [t for t in (row or {}).get("trajectories", []) if t.get("xy")]
        if trajectories:
            ok = [t for t in trajectories if t.get("outcome") == "success"]
            return seed, (ok or trajectories)[0]
    return None


def fig7(sweep: Sweep, out: Path) -> list[str]:
    from sesn.plots import plot_map
    from sesn.world.scenario import ScenarioError, load_scenario

    scenario = difficult_map(sweep)
    lines = [f"## Fig. 7: one trajectory per method on `{map_label(scenario)}`", ""]
    paths, labels = [], []
    for method in sweep.methods:
        found = example_trajectory(sweep, method, scenario)
        if found is not None:
            seed, t = found
            paths.append(np.asarray(t["xy"], dtype=np.float64))
            labels.append(f"{method_label(method)} (seed {seed}, {t.get('outcome')})")
    if not paths:
        return lines + ["No stored trajectory on this map.", ""]
    try:
        scn = load_scenario(scenario)
    except ScenarioError as exc:
        return lines + [f"The map cannot be drawn: {exc}", ""]
    name = f"fig7_trajectories_{map_label(scenario)}.png"
    plot_map(scn, out / name, paths, labels,
             title=f"{map_label(scenario)}, w = {w_text(DEFAULT_PREFERENCE)}")
    return lines + figure(name, "One evaluation episode per method at the default w: the "
                                     "first successful one of the lowest seed, else its first "
                                     "one (outcome in the legend)")


# ---------------------------------------------------------------------------- Pareto front


def mean_front(sweep: Sweep, method: str) -> tuple[np.ndarray, list[str]] | None:
    """Per preference of the grid, the vector return averaged over the seeds that all have it."""
    per_seed = []
    for seed in sweep.seeds:
        g = sweep.grid(method, seed)
        rows = g.get("rows", []) if g else []
        per_seed.append({tuple(round(float(x), 4) for x in r["preference"]):
                         np.asarray(r["vector_return"], dtype=np.float64)
                         for r in rows if r.get("vector_return") is not None})
    found = [p for p in per_seed if p]
    if not found:
        return None
    prefs = sorted(set.intersection(*(set(p) for p in found)))
    if not prefs:
        return None
    points = np.array([np.mean([p[w] for p in found], axis=0) for w in prefs])
    return points, [w_text(w) for w in prefs]


def pareto(sweep: Sweep, out: Path) -> list[str]:
    from sesn.plots import plot_pareto

    grid_map = map_label(sweep.grid_map)
    lines = [f"## Pareto front over the simplex grid (`{grid_map}`)", ""]
    methods = sweep.pref_methods()
    if not methods or not sweep.spec.get("grid_step"):
        return lines + ["The sweep evaluated no simplex grid (no preference-conditioned "
                        "method, or --grid-step 0).", ""]
    lines += [f"Grid step {sweep.spec.get('grid_step')}, {sweep.spec.get('grid_episodes')} "
              "episodes per preference. Hypervolume, expected utility and cardinality are "
              "computed per seed over that seed's mean undiscounted vector returns "
              "[safety, efficiency, smoothness] (sesn.mo_metrics); the mean row is over seeds.",
              ""]
    for method in methods:
        lines += [f"### {method_label(method)}", ""] + front_table(sweep, method)
        front = mean_front(sweep, method)
        if front is None:
            lines += ["No grid result to draw.", ""]
            continue
        points, prefs = front
        labels = prefs if len(prefs) <= MAX_POINT_LABELS else []
        for a, b in ((0, 1), (0, 2), (1, 2)):
            name = f"pareto_{method}_{OBJECTIVES[a]}-{OBJECTIVES[b]}.png"
            plot_pareto(points, out / name, labels, axes=(a, b),
                        title=f"{method_label(method)}: {OBJECTIVES[a]} vs {OBJECTIVES[b]}")
            lines += figure(name,
                            f"{method_label(method)}: vector return per grid preference, "
                            "averaged over the seeds (the preferences every seed has); "
                            f"{OBJECTIVES[a]} against {OBJECTIVES[b]}, the non-dominated points "
                            "of this projection joined")
    return lines

