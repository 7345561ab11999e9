"""The report's text and tables: the header (sweep, invocations, machine), the runs, Table 2,
Table 3, the Pareto front's per-seed numbers and the missing results. Each returns the Markdown
lines of its section."""

from __future__ import annotations

import json
import os
import platform
from typing import Any

from sesn.preferences import DEFAULT_PREFERENCE
from sesn.report.data import (
    PENDING,
    Sweep,
    all_problems,
    map_label,
    method_label,
    planned_ids,
    seed_rows,
    w_text,
)
from sesn.report.paper import PAPER_LABEL, PAPER_TABLE2, PAPER_TABLE3, PaperRow
from sesn.report.stats import Estimate, format_estimate, format_scientific, mean_ci
from sesn.sweep.spec import CORNERS, PAPER_PREFERENCES, run_name

MAX_LISTED = 40
"""Missing results listed one by one up to this many; the rest are counted."""
ROW_HEADER = "| AC rad/m | AP m | AT s | SR | CR | TR |"


def plural(n: int, noun: str) -> str:
    return f"{n} {noun}{'' if n == 1 else 's'}"


def cell(value: Any, fmt: str = "") -> str:
    return "-" if value is None else format(value, fmt)


# ---------------------------------------------------------------------------- header


def sweep_command(sweep: Sweep) -> str:
    """The ``sesn sweep`` command line that the stored specification stands for."""
    s = sweep.spec
    parts = ["sesn sweep", f"--methods {','.join(sweep.methods)}",
             f"--seeds {','.join(str(x) for x in sweep.seeds)}", f"--config {s.get('config')}"]
    if s.get("total_env_steps") is not None:
        parts.append(f"--total-env-steps {s['total_env_steps']}")
    for flag, key in (("--maps", "maps"), ("--episodes", "episodes"), ("--grid-step", "grid_step"),
                      ("--grid-map", "grid_map"), ("--grid-episodes", "grid_episodes"),
                      ("--checkpoint", "checkpoint"),
                      ("--validation-episodes", "validation_episodes")):
        if key in s:
            value = ",".join(s[key]) if isinstance(s[key], list) else s[key]
            parts.append(f"{flag} {value}")
    return " ".join(parts + [f"--out {sweep.root}"])


def job_counts(sweep: Sweep) -> str:
    """Planned jobs by status (a sweep still running has pending ones)."""
    jobs = sweep.data.get("jobs", {})
    ids = planned_ids(sweep)
    counts: dict[str, int] = {}
    for job_id in ids:
        status = str(jobs.get(job_id, {}).get("status", PENDING))
        counts[status] = counts.get(status, 0) + 1
    return (f"{plural(len(ids), 'planned job')}: "
            + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))


def header(sweep: Sweep) -> list[str]:
    s = sweep.spec
    steps = (f"{s['total_env_steps']} per run (--total-env-steps)"
             if s.get("total_env_steps") is not None else "the config's run.total_env_steps")
    checkpoint = {"selected": "the snapshot chosen on the validation maps "
                              f"({s.get('validation_episodes')} episodes per validation map; "
                              "never the test maps)",
                  "final": "the final policy of each run"}.get(str(s.get("checkpoint")),
                                                               str(s.get("checkpoint")))
    lines = [f"# SESN sweep report: `{sweep.root}`", "",
             "The paper's evaluation (Table 2, Table 3, Fig. 4, 6, 7, the Pareto front) on this "
             "repository's simulator and maps, written by `sesn report` from the sweep directory "
             "alone.", "",
             "## Sweep", "", "```", sweep_command(sweep), "```", "",
             f"* methods: {', '.join(method_label(m) for m in sweep.methods)}; "
             f"seeds: {', '.join(str(x) for x in sweep.seeds)}",
             f"* config: `{s.get('config')}` (resolved config sha256 "
             f"`{str(s.get('config_sha256', ''))[:12]}`); env steps: {steps}",
             f"* evaluated checkpoint: {checkpoint}",
             f"* episodes per evaluation row: {s.get('episodes')} (seed of the evaluation worlds "
             f"{s.get('eval_seed')}); simplex grid: step {s.get('grid_step')} on "
             f"`{s.get('grid_map')}`, {s.get('grid_episodes')} episodes per preference",
             f"* jobs: {job_counts(sweep)}"]
    if s.get("extra"):
        lines.append(f"* extra: `{json.dumps(s['extra'])}`")
    return lines + [""] + invocations(sweep) + [""] + [machine_line(), ""]


def invocations(sweep: Sweep) -> list[str]:
    inv = sweep.data.get("invocations", [])
    total = sum(float(i.get("wall_s") or 0.0) for i in inv)
    lines = [f"Sweep wall time: {total:.0f} s ({total / 3600:.2f} h), the sum over "
             f"{len(inv)} invocation(s) of `sesn sweep`:", "",
             "| started | ended | wall s | Ray address | num_cpus | outcome |",
             "|---|---|---|---|---|---|"]
    for i in inv:
        cpus = i.get("num_cpus")
        lines.append(f"| {i.get('started', '-')} | {i.get('ended', '-')} | "
                     f"{float(i.get('wall_s') or 0.0):.0f} | {i.get('address', '-')} | "
                     f"{'all of the machine' if cpus is None else cpus} | "
                     f"{i.get('outcome', '-')} |")
    if any(i.get("outcome") == "running" for i in inv):
        lines += ["", "An invocation marked running is still going (or was killed): its wall "
                      "time is as of the index's last save."]
    return lines


def machine_line() -> str:
    return (f"Machine that wrote this report (not necessarily the one that ran the sweep): "
            f"{os.cpu_count()} CPUs, {platform.platform()}, Python {platform.python_version()}.")


# ---------------------------------------------------------------------------- runs


def runs_table(sweep: Sweep) -> list[str]:
    lines = ["## Runs", "",
             "| run | status | env steps | episodes | updates | training wall s | "
             "training SR (last 100) | evaluated checkpoint |", "|---|---|---|---|---|---|---|---|"]
    runs = sweep.data.get("runs", {})
    for method in sweep.methods:
        for seed in sweep.seeds:
            run = run_name(method, seed)
            r = runs.get(run, {})
            lines.append(f"| {run} | {r.get('status', 'not finished')} | "
                         f"{cell(r.get('env_steps'))} | "
                         f"{cell(r.get('episodes'))} | {cell(r.get('updates'))} | "
                         f"{cell(r.get('wall_time_s'), '.0f')} | "
                         f"{cell(r.get('train_sr100'), '.0%')} | {checkpoint_cell(sweep, run)} |")
    return lines + [""]


def checkpoint_cell(sweep: Sweep, run: str) -> str:
    """Which policy file the evaluations used (the select job's choice, else the final)."""
    source = "select" if sweep.spec.get("checkpoint", "selected") == "selected" else "train"
    entry = sweep.data.get("jobs", {}).get(f"{source}/{run}", {})
    result = entry.get("result", {}) if entry.get("status") == "done" else {}
    if not result.get("policy"):
        return "-"
    if source == "train":
        return f"`{result['policy']}`"
    return (f"`{result['policy']}` ({cell(result.get('env_steps'))} steps, validation SR "
            f"{cell(result.get('val_sr'), '.0%')})")


def statistics_note(sweep: Sweep) -> list[str]:
    n = len(sweep.seeds)
    how = ("mean ± half-width of the 95 % confidence interval over seeds (Student t, "
           f"t(0.975, n-1) · s / √n, n = {n} seeds)" if n > 1 else
           "the mean of the single seed (one seed: no confidence interval)")
    return ["## How to read the tables", "",
            f"Each of our cells is {how}. \"(n=k)\" marks a cell that only k seeds contribute to "
            "(a missing result, or AC/AP/AT of a seed without any successful episode: those are "
            "means over successful episodes). \"-\": no seed has the value. SR/CR/TR are "
            "percent. AC is our total |heading change| / path length in rad/m; the paper's AC "
            "definition may differ. The paper's rows give its own mean (std) as printed, "
            f"labelled \"{PAPER_LABEL}\".", ""]


# ---------------------------------------------------------------------------- Tables 2 and 3


def row_estimates(rows: list[dict[str, Any] | None]) -> dict[str, Estimate]:
    """Per-metric estimates over the seeds' evaluation rows (None: the seed's row is missing)."""
    present = [r for r in rows if r is not None]
    return {k: mean_ci(r.get(k) for r in present) for k in ("ac", "ap", "at", "sr", "cr", "tr")}


def our_cells(est: dict[str, Estimate], seeds: int) -> str:
    f = format_estimate
    return (f"| {f(est['ac'], 2, seeds)} | {f(est['ap'], 2, seeds)} | {f(est['at'], 2, seeds)} "
            f"| {f(est['sr'], 0, seeds, 100, ' %')} | {f(est['cr'], 0, seeds, 100, ' %')} "
            f"| {f(est['tr'], 0, seeds, 100, ' %')} |")


def paper_cells(p: PaperRow) -> str:
    return (f"| {p.ac[0]:.2f} ({p.ac[1]:.2f}) | {p.ap[0]:.2f} ({p.ap[1]:.2f}) "
            f"| {p.at[0]:.2f} ({p.at[1]:.2f}) | {p.sr} % | {p.cr} % | {p.tr} % |")


def sources(rows: list[dict[str, Any] | None]) -> str:
    """"ours (n seeds; SR per seed)": with 3 seeds the interval is wide, the seeds show why."""
    per_seed = ", ".join("-" if r is None or r.get("sr") is None else f"{100 * r['sr']:.0f}"
                         for r in rows)
    return f"ours ({plural(sum(r is not None for r in rows), 'seed')}; SR per seed {per_seed} %)"


def table2(sweep: Sweep) -> list[str]:
    lines = ["## Table 2: methods on each map at the default preference "
             f"w = {w_text(DEFAULT_PREFERENCE)}", "",
             "Baselines (TD3, DDPG) do not see w; their evaluation runs under the same w. Every "
             "map of the sweep has its own rows.", "",
             "| map | method | source " + ROW_HEADER, "|---|---|---" + "|---" * 6 + "|"]
    for scenario in sweep.maps:
        for method in sweep.methods:
            rows = seed_rows(sweep, method, scenario, DEFAULT_PREFERENCE)
            lines.append(f"| {map_label(scenario)} | {method_label(method)} | {sources(rows)} "
                         + our_cells(row_estimates(rows), len(sweep.seeds)))
            paper = PAPER_TABLE2.get(scenario, {}).get(method)
            if paper is not None:
                lines.append(f"| {map_label(scenario)} | {method_label(method)} | {PAPER_LABEL} "
                             + paper_cells(paper))
    return lines + [""]


def table3_preferences() -> list[tuple[float, float, float]]:
    """The paper's three preferences in its order, then the corners."""
    prefs = list(PAPER_PREFERENCES)
    return prefs + [w for w in CORNERS if w not in prefs]


def table3(sweep: Sweep) -> list[str]:
    methods = sweep.pref_methods()
    lines = ["## Table 3: preferences (the paper's three and the simplex corners)", ""]
    if not methods:
        return lines + ["No preference-conditioned method (SESN, SESN without ACL) in this "
                        "sweep.", ""]
    lines += ["| map | method | w | source " + ROW_HEADER, "|---|---|---|---" + "|---" * 6 + "|"]
    for scenario in sweep.maps:
        for method in methods:
            for w in table3_preferences():
                rows = seed_rows(sweep, method, scenario, w)
                start = f"| {map_label(scenario)} | {method_label(method)} | {w_text(w)} "
                lines.append(start + f"| {sources(rows)} "
                             + our_cells(row_estimates(rows), len(sweep.seeds)))
                paper = PAPER_TABLE3.get(scenario, {}).get(method, {}).get(w)
                if paper is not None:
                    lines.append(start + f"| {PAPER_LABEL} " + paper_cells(paper))
    return lines + [""]


# ---------------------------------------------------------------------------- Pareto front


def front_table(sweep: Sweep, method: str) -> list[str]:
    """Per-seed hypervolume, expected utility and cardinality, and their mean and CI."""
    grids = {s: sweep.grid(method, s) for s in sweep.seeds}
    lines = ["| seed | hypervolume | expected utility | cardinality | preferences |",
             "|---|---|---|---|---|"]
    for seed, g in grids.items():
        if g is None:
            lines.append(f"| {seed} | - | - | - | - |")
            continue
        lines.append(f"| {seed} | {cell(g.get('hypervolume'), '.6e')} | "
                     f"{cell(g.get('expected_utility'), '.2f')} | {cell(g.get('cardinality'))} "
                     f"| {len(g.get('rows', []))} |")
    n = len(sweep.seeds)
    present = [g for g in grids.values() if g is not None]
    hv = mean_ci(g.get("hypervolume") for g in present)
    eu = mean_ci(g.get("expected_utility") for g in present)
    card = mean_ci(g.get("cardinality") for g in present)
    lines.append(f"| mean | {format_scientific(hv, n)} | "
                 f"{format_estimate(eu, 2, n)} | {format_estimate(card, 1, n)} | |")
    ref = next((g.get("ref_point") for g in present if g.get("ref_point")), None)
    if ref is not None:
        lines += ["", f"Reference point of the hypervolume: {ref} (all objectives maximised)."]
    return lines + [""]


# ---------------------------------------------------------------------------- the rest


def not_in_sweep() -> list[str]:
    return ["## Generalisation suites and driving-style metrics", "",
            "Not part of this sweep: it evaluated only the maps of Table 2 (each map of "
            "`--maps` has its own rows there) and stored no per-preference style metrics, so "
            "there is no suite table (per layout kind) and no style table.", ""]


def count_by_kind(job_ids: list[str]) -> str:
    kinds: dict[str, int] = {}
    for job_id in job_ids:
        kinds[job_id.split("/")[0]] = kinds.get(job_id.split("/")[0], 0) + 1
    return ", ".join(f"{v} {k}" for k, v in sorted(kinds.items()))


def missing(sweep: Sweep) -> list[str]:
    """What went wrong one by one; blocked jobs grouped by the job they wait for; jobs the
    sweep has not reached only counted (a sweep still running has many)."""
    problems = all_problems(sweep)
    lines = ["## Missing results", ""]
    if not problems:
        return lines + ["None: every planned job is done and every file the report read is "
                        "present.", ""]
    pending = [k for k, v in problems.items() if v == PENDING]
    blocked: dict[str, list[str]] = {}
    items = []
    for job_id, why in problems.items():
        if why.startswith("blocked"):
            blocked.setdefault(why, []).append(job_id)
        elif why != PENDING:
            items.append(f"* `{job_id}`: {why}")
    more = len(items) - MAX_LISTED
    lines += items[:MAX_LISTED] + ([f"* ... and {more} more"] if more > 0 else [])
    lines += [f"* {plural(len(ids), 'job')} {why} ({count_by_kind(ids)})"
              for why, ids in blocked.items()]
    if pending:
        lines.append(f"* {plural(len(pending), 'planned job')} not run yet "
                     f"({count_by_kind(pending)})")
    return lines + [""]
