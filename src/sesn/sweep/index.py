"""The sweep's index, DIR/sweep.json: the specification, every job's status and result, the
runs' summary and the wall time of every invocation. Rewritten atomically after each job."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from sesn.sweep.spec import Job, SweepError, SweepSpec
from sesn.sweep.work import write_json

INDEX = "sweep.json"
FORMAT = "sesn-sweep"
VERSION = 1


class SweepIndex:
    def __init__(self, root: Path, data: dict[str, Any]) -> None:
        self.root = root
        self.data = data
        self._current: dict[str, Any] | None = None
        self._t0 = time.monotonic()

    @property
    def path(self) -> Path:
        return self.root / INDEX

    @classmethod
    def open(cls, root: Path, spec: SweepSpec) -> SweepIndex:
        """The index of ``root``, created for ``spec`` if absent; SweepError if ``root`` holds
        another sweep, something that is not a sweep, or an unreadable index."""
        path = root / INDEX
        if path.exists():
            try:
                data = json.loads(path.read_text())
            except (OSError, json.JSONDecodeError) as exc:
                raise SweepError(f"{path}: not a readable sweep index ({exc})") from None
            if not isinstance(data, dict) or data.get("format") != FORMAT:
                raise SweepError(f"{path}: not a sesn sweep index")
            diff = spec.differences(data.get("spec", {}))
            if diff:
                raise SweepError(f"{root} holds a sweep made by a different configuration "
                                 f"({'; '.join(diff)}); use another --out")
            return cls(root, data)
        if root.exists() and any(p.name != ".sweep.lock" for p in root.iterdir()):
            raise SweepError(f"{root} exists and is not a sweep directory (no {INDEX}); "
                             "use a new or empty --out")
        index = cls(root, {"format": FORMAT, "version": VERSION, "spec": spec.to_dict(),
                           "created": _now(), "invocations": [], "wall_time_s": 0.0,
                           "jobs": {}, "runs": {}})
        index.save()
        return index

    @classmethod
    def read(cls, root: Path) -> SweepIndex:
        """An existing index, for reading (``sesn report``)."""
        path = root / INDEX
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise SweepError(f"{root} is not a sweep directory (no {INDEX})") from None
        except (OSError, json.JSONDecodeError) as exc:
            raise SweepError(f"{path}: not a readable sweep index ({exc})") from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise SweepError(f"{path}: not a sesn sweep index")
        return cls(root, data)

    # ------------------------------------------------------------------ jobs
    def status(self, job_id: str) -> str:
        return str(self.data["jobs"].get(job_id, {}).get("status", "pending"))

    def result(self, job_id: str) -> dict[str, Any]:
        return dict(self.data["jobs"].get(job_id, {}).get("result", {}))

    def record(self, job: Job, result: dict[str, Any], started: float) -> None:
        entry = {"kind": job.kind, "run": job.run, "status": result.get("status", "failed"),
                 "result": result, "since_submit_s": round(time.time() - started, 1),
                 "finished": _now()}
        self.data["jobs"][job.id] = entry
        if job.kind == "train":
            self.data["runs"][job.run] = {"method": job.params["method"],
                                          "seed": job.params["seed"],
                                          "dir": f"runs/{job.run}", "status": entry["status"],
                                          **{k: v for k, v in result.items() if k != "status"}}
        self.save()

    def block(self, job: Job, reason: str) -> None:
        self.data["jobs"][job.id] = {"kind": job.kind, "run": job.run, "status": "blocked",
                                     "result": {"status": "blocked", "error": reason}}

    # ------------------------------------------------------------------ invocations
    def begin(self, address: str | None, num_cpus: int | None) -> None:
        """Start an invocation; its wall time is kept up to date on every save, so a killed
        sweep's time still counts."""
        self._current = {"started": _now(), "address": address or "local",
                         "num_cpus": num_cpus, "wall_s": 0.0, "outcome": "running"}
        self._t0 = time.monotonic()
        self.data["invocations"].append(self._current)
        self.save()

    def end(self, outcome: str) -> None:
        if self._current is not None:
            self._current.update({"ended": _now(), "outcome": outcome})
        self.save()
        self._current = None

    def save(self) -> None:
        if self._current is not None:
            self._current["wall_s"] = round(time.monotonic() - self._t0, 1)
        self.data["wall_time_s"] = round(sum(i.get("wall_s", 0.0)
                                             for i in self.data["invocations"]), 1)
        write_json(self.path, self.data)


def _now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%S%z")
