"""Run a sweep's jobs on Ray: each job a Ray task, submitted as soon as the jobs it needs are
done, its result written to the index as it arrives.

Local Ray by default (started and stopped here); ``address`` joins a running cluster, whose
machines must have this checkout installed at the same path and see the sweep directory at the
same path (a shared file system). Re-running resumes: jobs done are skipped, a training run that
was interrupted continues from its checkpoint, failed and blocked jobs are tried again.
"""

from __future__ import annotations

import fcntl
import os
import socket
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from sesn.sweep import work
from sesn.sweep.index import SweepIndex
from sesn.sweep.spec import Job, SweepError, SweepSpec, plan


def check_address(address: str) -> None:
    """Fail at once, with one line, when a ``host:port`` cluster address does not answer."""
    if address == "auto" or address.startswith("ray://"):
        return
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise SweepError(f"--address '{address}' is not HOST:PORT, ray://HOST:PORT or auto")
    try:
        with socket.create_connection((host, int(port)), timeout=5.0):
            pass
    except OSError as exc:
        raise SweepError(f"--address {address}: no Ray cluster answers there "
                         f"({exc.strerror or exc}); start one with `ray start --head` (README)") \
            from None


def lock_directory(root: Path) -> int:
    root.mkdir(parents=True, exist_ok=True)
    fd = os.open(root / ".sweep.lock", os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise SweepError(f"another sesn sweep is running on {root}") from None
    return fd


def _token_available() -> bool:
    return bool(os.environ.get("RAY_AUTH_TOKEN") or os.environ.get("RAY_AUTH_TOKEN_PATH")
                or (Path.home() / ".ray" / "auth_token").is_file())


class Runner:
    def __init__(self, spec: SweepSpec, root: Path, address: str | None = None,
                 num_cpus: int | None = None, cpus_per_run: float = 1.0,
                 progress: bool = True, say: Callable[[str], None] | None = None) -> None:
        self.spec, self.root = spec, root.resolve()
        self.address, self.num_cpus, self.cpus_per_run = address, num_cpus, cpus_per_run
        self.progress = progress
        self.say = say or (lambda text: print(text, file=sys.stderr))
        self.jobs = plan(spec)
        self.by_id = {j.id: j for j in self.jobs}

    # ------------------------------------------------------------------ what to submit
    def _source_policy(self, index: SweepIndex, job: Job) -> str:
        return str(index.result(job.deps[0])["policy"])

    def _submit(self, tasks: dict[str, Any], index: SweepIndex, job: Job) -> Any:
        s, root = self.spec, str(self.root)
        if job.kind == "train":
            return tasks["train"].remote(root, job.run, job.params["method"], job.params["seed"],
                                         s.config, s.total_env_steps)
        if job.kind == "select":
            return tasks["select"].remote(root, job.run, s.validation_episodes)
        policy = self._source_policy(index, job)
        if job.kind == "evaluate":
            return tasks["evaluate"].remote(root, job.id, policy, job.params["map"],
                                            job.params["preference"], s.episodes, s.eval_seed)
        return tasks["grid"].remote(root, job.id, policy, job.params["map"], s.grid_step,
                                    s.grid_episodes, s.eval_seed)

    # ------------------------------------------------------------------ the loop
    def run(self) -> int:
        """Run every job not yet done; 0 when all are done, 1 when some failed."""
        if self.address:
            check_address(self.address)
        lock = lock_directory(self.root)
        try:
            index = SweepIndex.open(self.root, self.spec)
            # the invocation's wall time includes starting and stopping Ray
            index.begin(self.address, self.num_cpus)
            outcome = "Ray did not start"
            try:
                ray = self._start_ray()
                outcome = "interrupted"
                try:
                    failed = self._loop(ray, index)
                    outcome = "failed" if failed else "done"
                finally:
                    ray.shutdown()
            finally:
                index.end(outcome)
        finally:
            os.close(lock)
        self._summary(index)
        return 1 if failed else 0

    def _start_ray(self) -> Any:
        os.environ.setdefault("RAY_DEDUP_LOGS", "0")
        if self.address and "RAY_AUTH_MODE" not in os.environ and _token_available():
            # `ray start --head` turns token authentication on and keeps the token in
            # ~/.ray/auth_token; a driver sends it only in token mode
            os.environ["RAY_AUTH_MODE"] = "token"
        import ray

        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                                  "logging_level": "ERROR"}
        try:
            if self.address:
                ray.init(address=self.address, **kwargs)
            else:
                # "local": a new Ray of our own even where `ray start` runs on this machine
                ray.init(address="local", num_cpus=self.num_cpus, **kwargs)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise SweepError(f"cannot start or join Ray ({self.address or 'local'}): "
                             f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") \
                from None
        return ray

    def _tasks(self, ray: Any) -> dict[str, Any]:
        return {"train": ray.remote(num_cpus=self.cpus_per_run, max_retries=0)(work.train),
                "select": ray.remote(num_cpus=1, max_retries=0)(work.select),
                "evaluate": ray.remote(num_cpus=1, max_retries=0)(work.evaluate),
                "grid": ray.remote(num_cpus=1, max_retries=0)(work.grid)}

    def _loop(self, ray: Any, index: SweepIndex) -> int:
        tasks = self._tasks(ray)
        total_cpus = float(ray.cluster_resources().get("CPU", 1.0))
        train_slots = max(1, int(total_cpus // self.cpus_per_run))
        state = {j.id: ("done" if index.status(j.id) == "done" else "pending")
                 for j in self.jobs}
        # a run counts as done only while its final.pt exists
        for j in self.jobs:
            if j.kind == "train" and state[j.id] == "done" and \
                    not (self.root / "runs" / j.run / "final.pt").exists():
                state[j.id] = "pending"
        bar = self._bar(sum(s == "done" for s in state.values()))
        in_flight: dict[Any, tuple[Job, float]] = {}
        failed = 0
        while True:
            trains = sum(1 for job, _ in in_flight.values() if job.kind == "train")
            for job in self.jobs:
                if state[job.id] != "pending":
                    continue
                dep_states = [state[d] for d in job.deps]
                if any(s in ("failed", "blocked") for s in dep_states):
                    state[job.id] = "blocked"
                    index.block(job, f"needs {job.deps[0]}, which did not finish")
                    bar.update(1)
                    continue
                if not all(s == "done" for s in dep_states):
                    continue
                if job.kind == "train":
                    # evaluations of finished runs go before further training runs
                    if trains >= train_slots:
                        continue
                    trains += 1
                in_flight[self._submit(tasks, index, job)] = (job, time.time())
                state[job.id] = "running"
            if not in_flight:
                break
            bar.set_postfix_str(self._postfix(state), refresh=True)
            ready, _ = ray.wait(list(in_flight), num_returns=1)
            for ref in ready:
                job, started = in_flight.pop(ref)
                try:
                    result = ray.get(ref)
                except Exception as exc:  # noqa: BLE001 - a lost worker fails this job only
                    result = {"status": "failed",
                              "error": f"Ray task failed: {str(exc).splitlines()[0]}"}
                index.record(job, result, started)
                state[job.id] = result.get("status", "failed")
                if state[job.id] != "done":
                    failed += 1
                    where = f" (log: {self.root / result['log']})" if result.get("log") else ""
                    bar.write(f"sesn sweep: {job.id} failed: {result.get('error')}{where}",
                              file=sys.stderr)
                bar.update(1)
        index.save()
        bar.close()
        return failed

    def _postfix(self, state: dict[str, str]) -> str:
        counts = {k: sum(1 for v in state.values() if v == k)
                  for k in ("running", "failed", "blocked")}
        return ", ".join(f"{k} {v}" for k, v in counts.items() if v)

    def _bar(self, initial: int) -> Any:
        from tqdm import tqdm

        return tqdm(total=len(self.jobs), initial=initial, unit="job", file=sys.stderr,
                    disable=not self.progress, dynamic_ncols=True, desc="sweep")

    def _summary(self, index: SweepIndex) -> None:
        jobs = index.data["jobs"]
        counts: dict[str, int] = {}
        for j in self.jobs:
            st = jobs.get(j.id, {}).get("status", "pending")
            counts[st] = counts.get(st, 0) + 1
        self.say(f"sesn sweep: {self.root}: " + ", ".join(f"{v} {k}" for k, v in
                                                           sorted(counts.items()))
                 + f"; wall time {index.data['wall_time_s']:.0f} s over "
                   f"{len(index.data['invocations'])} invocation(s); index {index.path}")
        for j in self.jobs:
            e = jobs.get(j.id, {})
            if e.get("status") == "failed":
                log = e["result"].get("log")
                self.say(f"  failed: {j.id}: {e['result'].get('error')}"
                         + (f" (log: {self.root / log})" if log else ""))
