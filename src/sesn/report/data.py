"""Reading a sweep directory for the report: the index, the files its jobs wrote, and why a
result is missing (every lookup that finds nothing is recorded, nothing is raised)."""

from __future__ import annotations

import contextlib
import csv
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sesn.agents import METHODS, uses_preference
from sesn.sweep.index import SweepIndex
from sesn.sweep.spec import SweepError, SweepSpec, job_id, plan, result_path, run_name

METHOD_LABELS = {"sesn": "SESN", "sesn-no-acl": "SESN without ACL", "td3": "TD3", "ddpg": "DDPG"}
PENDING = "pending"
"""Status of a planned job the sweep has not run (yet)."""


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

    @property
    def grid_map(self) -> str:
        return str(self.spec.get("grid_map", "difficult"))

    def pref_methods(self) -> list[str]:
        """The methods whose networks see w (Table 3 and the grid); an unknown one does not."""
        return [m for m in self.methods if m in METHODS and uses_preference(m)]

    def job(self, job: str) -> dict[str, Any] | None:
        """The job's entry if it is done; else None (and the reason is recorded)."""
        entry = self.data.get("jobs", {}).get(job)
        if entry is None:
            self.problems.setdefault(job, PENDING)
            return None
        if entry.get("status") != "done":
            error = entry.get("result", {}).get("error")
            self.problems.setdefault(job, f"{entry.get('status')}"
                                             + (f": {error}" if error else ""))
            return None
        return dict(entry)

    def job_file(self, job: str) -> Any | None:
        """The JSON file a done job wrote (its result's ``output``, else where it writes)."""
        entry = self.job(job)
        if entry is None:
            return None
        return self.read_json(str(entry.get("result", {}).get("output") or result_path(job)),
                              job)

    def read_json(self, rel: str, job: str) -> Any | None:
        if rel not in self._json:
            try:
                self._json[rel] = json.loads((self.root / rel).read_text())
            except FileNotFoundError:
                self._json[rel] = None
                self.problems.setdefault(job, f"done, but {rel} is missing")
            except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
                self._json[rel] = None
                self.problems.setdefault(job, f"done, but {rel} is unreadable ({exc})")
            if not isinstance(self._json[rel], dict | None):
                self._json[rel] = None
                self.problems.setdefault(job, f"done, but {rel} is not a JSON object")
        return self._json[rel]

    def evaluation(self, method: str, seed: int, scenario: str,
                   w: Sequence[float]) -> dict[str, Any] | None:
        run = run_name(method, seed)
        return self.job_file(job_id("evaluate", run, scenario, tuple(w)))

    def grid(self, method: str, seed: int) -> dict[str, Any] | None:
        run, scenario = run_name(method, seed), self.grid_map
        return self.job_file(job_id("grid", run, scenario))

    def selection(self, method: str, seed: int) -> dict[str, Any] | None:
        run = run_name(method, seed)
        return self.job_file(job_id("select", run))

    def run_csv(self, method: str, seed: int, name: str) -> dict[str, np.ndarray] | None:
        """A finished run's CSV (progress.csv, episodes.csv) as columns; None if absent."""
        run = run_name(method, seed)
        if self.job(job_id("train", run)) is None:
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


def seed_rows(sweep: Sweep, method: str, scenario: str,
              w: Sequence[float]) -> list[dict[str, Any] | None]:
    """Each seed's evaluation row of a method on a map at w (None where it is missing)."""
    return [sweep.evaluation(method, s, scenario, w) for s in sweep.seeds]


def planned_ids(sweep: Sweep) -> list[str]:
    """The ids of the jobs the specification expands into (the index's own if it cannot)."""
    try:
        return [j.id for j in plan(SweepSpec.from_dict(sweep.spec))]
    except (TypeError, ValueError, KeyError):  # another version's spec, or an unknown method
        return list(sweep.data.get("jobs", {}))


def all_problems(sweep: Sweep) -> dict[str, str]:
    """Every lookup of the report that found nothing, and every planned job not done."""
    for job in planned_ids(sweep):
        sweep.job(job)  # records why a job is not done
    return dict(sweep.problems)


def numbers(column: np.ndarray) -> np.ndarray:
    """A CSV column as floats, NaN where a cell is empty or cut off."""
    out = np.full(len(column), np.nan)
    for i, text in enumerate(column):
        with contextlib.suppress(ValueError):
            out[i] = float(text)
    return out


def difficult_map(sweep: Sweep) -> str:
    """The map of Fig. 7: "difficult" where evaluated, else the grid map, else the last map."""
    maps = sweep.maps
    if "difficult" in maps:
        return "difficult"
    grid_map = str(sweep.spec.get("grid_map", ""))
    return grid_map if grid_map in maps else maps[-1]


def map_label(scenario: str) -> str:
    """A map's column name: the shipped name, or a scenario file's stem."""
    return Path(scenario).stem if scenario.endswith((".yaml", ".yml")) else scenario


def method_label(method: str) -> str:
    return METHOD_LABELS.get(method, method)


def w_text(w: Sequence[float]) -> str:
    return "[" + ", ".join(f"{x:.2f}" for x in w) + "]"
