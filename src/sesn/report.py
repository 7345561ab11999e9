"""``sesn report``: the paper's evaluation (Table 2, Table 3, Fig. 4, 6, 7 and the Pareto front)
reproduced from a sweep directory, as Markdown (OUT/README.md) with PNG figures beside it.

Only the sweep directory is read: DIR/sweep.json and the files its jobs wrote (sesn.sweep.work).
A number is a mean over seeds with a 95 % Student-t confidence interval (one seed: the mean
alone). Anything missing (a failed, blocked or pending job, or a result file that is gone) is a
"-" in its cell and is listed under "Missing results"; the report never stops for it. The
paper's own figures (PAPER_TABLE2, PAPER_TABLE3) are printed beside ours, labelled
PAPER_LABEL: they come from the paper's Gazebo worlds, not ours.
"""

from __future__ import annotations

import contextlib
import csv
import json
import math
import os
import platform
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sesn.preferences import DEFAULT_PREFERENCE
from sesn.sweep.index import SweepIndex
from sesn.sweep.spec import (
    CORNERS,
    PAPER_PREFERENCES,
    SweepError,
    SweepSpec,
    plan,
    pref_tag,
    run_name,
)

# ---------------------------------------------------------------------------- the paper's numbers

PAPER_LABEL = "paper (Gazebo, their worlds)"


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's tables: AC, AP, AT as (mean, std) as printed; SR, CR, TR in %."""

    ac: tuple[float, float]
    ap: tuple[float, float]
    at: tuple[float, float]
    sr: int
    cr: int
    tr: int


PAPER_TABLE2: dict[str, dict[str, PaperRow]] = {
    "simple": {
        "ddpg": PaperRow((0.61, 0.21), (41.86, 1.24), (47.90, 1.81), 69, 31, 0),
        "td3": PaperRow((0.60, 0.16), (43.47, 1.52), (47.59, 1.55), 82, 18, 0),
        "sesn-no-acl": PaperRow((0.56, 0.07), (43.18, 0.53), (63.39, 1.54), 93, 7, 0),
        "sesn": PaperRow((0.67, 0.11), (43.18, 1.36), (50.36, 2.09), 96, 4, 0),
    },
    "difficult": {
        "ddpg": PaperRow((0.90, 0.35), (42.68, 0.90), (55.20, 1.57), 33, 49, 18),
        "td3": PaperRow((0.66, 0.30), (44.25, 1.50), (55.66, 2.43), 44, 56, 0),
        "sesn-no-acl": PaperRow((1.50, 0.41), (43.98, 0.73), (67.30, 2.92), 52, 48, 0),
        "sesn": PaperRow((0.58, 0.05), (43.34, 0.52), (55.04, 1.78), 93, 7, 0),
    },
}
"""The paper's Table 2 (facts from the paper): scenario -> method -> row, w = [0.55, 0.35, 0.1]."""

PAPER_TABLE3: dict[str, dict[str, dict[tuple[float, float, float], PaperRow]]] = {
    "difficult": {
        "sesn": {
            (0.45, 0.45, 0.10): PaperRow((0.57, 0.05), (43.34, 0.80), (54.11, 1.13), 85, 15, 0),
            (0.50, 0.40, 0.10): PaperRow((0.60, 0.13), (43.32, 0.80), (54.39, 1.66), 87, 13, 0),
            (0.55, 0.35, 0.10): PaperRow((0.58, 0.05), (43.34, 0.52), (55.04, 1.78), 93, 7, 0),
        },
    },
}
"""The paper's Table 3 (fact from the paper): SESN on the difficult map at three preferences."""

METHOD_LABELS = {"sesn": "SESN", "sesn-no-acl": "SESN without ACL", "td3": "TD3", "ddpg": "DDPG"}
PREFERENCE_METHODS = ("sesn", "sesn-no-acl")
"""The methods whose networks see w (sesn.agents.uses_preference): Table 3 and the grid."""
OBJECTIVES = ("safety", "efficiency", "smoothness")
REWARD_BINS = 40
MAX_POINT_LABELS = 21
"""Pareto pictures label their points with w only up to this many (step 0.2)."""
MAX_LISTED = 40
"""Missing results listed one by one up to this many; the rest are counted."""
PENDING = "pending"
"""Status of a planned job the sweep has not run (yet)."""

# ---------------------------------------------------------------------------- statistics


@dataclass(frozen=True)
class Estimate:
    """A mean over seeds and its 95 % confidence half-width (None with fewer than two seeds)."""

    mean: float | None
    half: float | None
    n: int


def mean_ci(values: Iterable[float | None]) -> Estimate:
    """Mean and Student-t 95 % half-width t(0.975, n-1) s / sqrt(n) of the finite values."""
    x = np.array([v for v in values if v is not None and math.isfinite(v)], dtype=np.float64)
    if len(x) == 0:
        return Estimate(None, None, 0)
    if len(x) == 1:
        return Estimate(float(x[0]), None, 1)
    from scipy.stats import t

    half = float(t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))
    return Estimate(float(x.mean()), half, len(x))


def format_estimate(e: Estimate, digits: int, seeds: int, scale: float = 1.0,
                    unit: str = "") -> str:
    """``mean ± half`` (``-`` when no seed has a value); ``(n=k)`` when only k of the seeds do."""
    if e.mean is None:
        return "-"
    text = f"{e.mean * scale:.{digits}f}"
    if e.half is not None:
        text += f" ± {e.half * scale:.{digits}f}"
    text += unit
    return text + (f" (n={e.n})" if e.n < seeds else "")


def format_scientific(e: Estimate, seeds: int) -> str:
    """format_estimate for large numbers (hypervolumes): 2.146672e+12 ± 3.1e+09."""
    if e.mean is None:
        return "-"
    text = f"{e.mean:.6e}" + (f" ± {e.half:.1e}" if e.half is not None else "")
    return text + (f" (n={e.n})" if e.n < seeds else "")


# ---------------------------------------------------------------------------- reading the sweep


class Sweep:
    """A sweep directory, read on demand; every lookup that finds nothing records why."""

    def __init__(self, root: Path, data: dict[str, Any]) -> None:
        self.root = root
        self.data = data
        self.spec: dict[str, Any] = data["spec"]
        self.problems: dict[str, str] = {}
        """job or file -> why it is missing, in the order the report looked for it."""
        self._json: dict[str, Any] = {}

    @classmethod
    def load(cls, root: Path) -> Sweep:
        try:
            index = SweepIndex.read(root)
        except AttributeError:  # valid JSON that is not an object
            raise SweepError(f"{root / 'sweep.json'}: not a sesn sweep index") from None
        spec = index.data.get("spec")
        if not isinstance(spec, dict) or not spec.get("methods") or not spec.get("seeds"):
            raise SweepError(f"{index.path}: has no sweep specification (methods, seeds)")
        return cls(index.root, index.data)

    @property
    def methods(self) -> list[str]:
        return [str(m) for m in self.spec["methods"]]

    @property
    def seeds(self) -> list[int]:
        return sorted(int(s) for s in self.spec["seeds"])

    @property
    def maps(self) -> list[str]:
        return [str(m) for m in self.spec.get("maps", ("simple", "difficult"))]

    def pref_methods(self) -> list[str]:
        return [m for m in self.methods if m in PREFERENCE_METHODS]

    def job(self, job_id: str) -> dict[str, Any] | None:
        """The job's entry if it is done; else None (and the reason is recorded)."""
        entry = self.data.get("jobs", {}).get(job_id)
        if entry is None:
            self.problems.setdefault(job_id, PENDING)
            return None
        if entry.get("status") != "done":
            error = entry.get("result", {}).get("error")
            self.problems.setdefault(job_id, f"{entry.get('status')}"
                                             + (f": {error}" if error else ""))
            return None
        return dict(entry)

    def job_file(self, job_id: str, default: str) -> Any | None:
        """The JSON file a done job wrote (its result's ``output``, else ``default``)."""
        entry = self.job(job_id)
        if entry is None:
            return None
        return self.read_json(str(entry.get("result", {}).get("output") or default), job_id)

    def read_json(self, rel: str, job_id: str) -> Any | None:
        if rel not in self._json:
            try:
                self._json[rel] = json.loads((self.root / rel).read_text())
            except FileNotFoundError:
                self._json[rel] = None
                self.problems.setdefault(job_id, f"done, but {rel} is missing")
            except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
                self._json[rel] = None
                self.problems.setdefault(job_id, f"done, but {rel} is unreadable ({exc})")
            if not isinstance(self._json[rel], dict | None):
                self._json[rel] = None
                self.problems.setdefault(job_id, f"done, but {rel} is not a JSON object")
        return self._json[rel]

    def evaluation(self, method: str, seed: int, scenario: str,
                   w: Sequence[float]) -> dict[str, Any] | None:
        run = run_name(method, seed)
        job_id = f"evaluate/{run}/{scenario}/{pref_tag(tuple(w))}"
        return self.job_file(job_id, f"evals/{run}/{scenario}__{pref_tag(tuple(w))}.json")

    def grid(self, method: str, seed: int) -> dict[str, Any] | None:
        run, scenario = run_name(method, seed), self.spec.get("grid_map", "difficult")
        return self.job_file(f"grid/{run}/{scenario}", f"evals/{run}/grid__{scenario}.json")

    def selection(self, method: str, seed: int) -> dict[str, Any] | None:
        run = run_name(method, seed)
        return self.job_file(f"select/{run}", f"evals/{run}/selection.json")

    def run_csv(self, method: str, seed: int, name: str) -> dict[str, np.ndarray] | None:
        """A finished run's CSV (progress.csv, episodes.csv) as columns; None if absent."""
        run = run_name(method, seed)
        if self.job(f"train/{run}") is None:
            return None
        path = self.root / "runs" / run / name
        try:
            with path.open(newline="") as f:
                rows = list(csv.DictReader(f))
        except OSError:
            self.problems.setdefault(f"runs/{run}/{name}", "missing or unreadable")
            return None
        if not rows:
            self.problems.setdefault(f"runs/{run}/{name}", "empty")
            return None
        return {k: np.array([r.get(k) or "" for r in rows]) for k in rows[0]}


def numbers(column: np.ndarray) -> np.ndarray:
    """A CSV column as floats, NaN where a cell is empty or cut off."""
    out = np.full(len(column), np.nan)
    for i, text in enumerate(column):
        with contextlib.suppress(ValueError):
            out[i] = float(text)
    return out


def spec_object(spec: dict[str, Any]) -> SweepSpec | None:
    """The stored specification as a SweepSpec (for its job plan); None if it does not fit."""
    names = set(SweepSpec.__dataclass_fields__)
    values: dict[str, Any] = {k: tuple(v) if isinstance(v, list) else v
                              for k, v in spec.items() if k in names}
    try:
        return SweepSpec(**values)
    except TypeError:
        return None


def map_label(scenario: str) -> str:
    """A map's column name: the shipped name, or a scenario file's stem."""
    return Path(scenario).stem if scenario.endswith((".yaml", ".yml")) else scenario


def method_label(method: str) -> str:
    return METHOD_LABELS.get(method, method)


def w_text(w: Sequence[float]) -> str:
    return "[" + ", ".join(f"{x:.2f}" for x in w) + "]"


def difficult_map(sweep: Sweep) -> str:
    """The map of Fig. 7: "difficult" where evaluated, else the grid map, else the last map."""
    maps = sweep.maps
    if "difficult" in maps:
        return "difficult"
    grid_map = str(sweep.spec.get("grid_map", ""))
    return grid_map if grid_map in maps else maps[-1]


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


def planned_ids(sweep: Sweep) -> list[str]:
    """The ids of the jobs the specification expands into (the index's own if it cannot)."""
    spec = spec_object(sweep.spec)
    try:
        return [j.id for j in plan(spec)] if spec is not None else list(sweep.data["jobs"])
    except (ValueError, KeyError):  # a method this version does not know
        return list(sweep.data.get("jobs", {}))


def job_counts(sweep: Sweep) -> str:
    """Planned jobs by status (a sweep still running has pending ones)."""
    jobs = sweep.data.get("jobs", {})
    ids = planned_ids(sweep)
    counts: dict[str, int] = {}
    for job_id in ids:
        status = str(jobs.get(job_id, {}).get("status", "pending"))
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


def cell(value: Any, fmt: str = "") -> str:
    return "-" if value is None else format(value, fmt)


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

ROW_HEADER = "| AC rad/m | AP m | AT s | SR | CR | TR |"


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


def seed_rows(sweep: Sweep, method: str, scenario: str,
              w: Sequence[float]) -> list[dict[str, Any] | None]:
    return [sweep.evaluation(method, s, scenario, w) for s in sweep.seeds]


def sources(rows: list[dict[str, Any] | None]) -> str:
    return f"ours ({plural(sum(r is not None for r in rows), 'seed')})"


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


def figure(name: str, caption: str) -> list[str]:
    """A relative image link (alt text: the file's name) and its caption."""
    return [f"![{Path(name).stem}]({name})", "", f"*{caption}*", ""]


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

    grid_map = map_label(str(sweep.spec.get("grid_map", "difficult")))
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


# ---------------------------------------------------------------------------- the rest


def not_in_sweep() -> list[str]:
    return ["## Generalisation suites and driving-style metrics", "",
            "Not part of this sweep: it evaluated only the maps of Table 2 (each map of "
            "`--maps` has its own rows there) and stored no per-preference style metrics, so "
            "there is no suite table (per layout kind) and no style table.", ""]


def all_problems(sweep: Sweep) -> dict[str, str]:
    """Every lookup of the report that found nothing, and every planned job not done."""
    jobs = sweep.data.get("jobs", {})
    problems = dict(sweep.problems)
    for job_id in planned_ids(sweep):
        status = jobs.get(job_id, {}).get("status", PENDING)
        if status != "done":
            error = jobs.get(job_id, {}).get("result", {}).get("error")
            problems.setdefault(job_id, str(status) + (f": {error}" if error else ""))
    return problems


def plural(n: int, noun: str) -> str:
    return f"{n} {noun}{'' if n == 1 else 's'}"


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


def build_report(sweep: Sweep, out: Path) -> str:
    """The Markdown text; the figures are written into ``out`` on the way."""
    sections = [header(sweep), runs_table(sweep), statistics_note(sweep), table2(sweep),
                table3(sweep), fig4(sweep, out), fig6(sweep, out), fig7(sweep, out),
                pareto(sweep, out), not_in_sweep(), missing(sweep)]  # missing() last: it lists
    return "\n".join(line for section in sections for line in section)  # the others' gaps


def write_report(sweep_dir: Path, out: Path) -> Path:
    """Write OUT/README.md and its figures from the sweep in ``sweep_dir``; returns the path.
    SweepError when ``sweep_dir`` is not a sweep directory."""
    sweep = Sweep.load(Path(sweep_dir))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    text = build_report(sweep, out)
    path = out / "README.md"
    tmp = out / f".README.md.tmp{os.getpid()}"
    tmp.write_text(text)
    os.replace(tmp, path)
    return path
