"""The jobs of a sweep as plain functions: what a Ray worker runs.

Each takes the sweep directory and plain data, writes its files under it and returns a small
JSON-able result dict with ``status`` ``done`` or ``failed`` (then ``error`` and ``log``).
Training runs in a child process (``sesn train``, its output in the run's train.log), so a
crashing run is one failed job and the trainer's own checkpointing and ``--resume`` are used as
they are. Evaluations run in the worker process itself (the simulator's compiled kernels stay
warm between jobs). Every file is written to a temporary name and renamed, so a killed sweep
leaves each result either complete or absent.
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import traceback
from pathlib import Path
from typing import Any

import numpy as np

from sesn.atomic import atomic_write_text
from sesn.jsonio import strict_json
from sesn.sweep.spec import job_id, result_path

TRAJECTORY_STRIDE = 5
"""Keep every 5th position of a stored trajectory (0.5 s apart)."""
TRAJECTORIES_KEPT = 3


def write_json(path: Path, data: Any) -> None:
    """Atomically write strict JSON (no bare NaN)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, json.dumps(strict_json(data), indent=1, allow_nan=False))


def _failed(error: str, log: Path, sweep_dir: Path) -> dict[str, Any]:
    return {"status": "failed", "error": error, "log": str(log.relative_to(sweep_dir))}


def _last_line(log: Path) -> str:
    try:
        lines = [x for x in log.read_text(errors="replace").splitlines() if x.strip()]
    except OSError:
        return "no log"
    return lines[-1][-300:] if lines else "empty log"


def _die_with_parent() -> None:
    """In the trainer child: get SIGINT if the Ray worker that started it dies without Ray
    killing its children first, so no orphan keeps writing into the run."""
    with contextlib.suppress(OSError):
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGINT)  # PR_SET_PDEATHSIG


RUN_OUTPUTS = ("checkpoint.pt", "replay.npz", "final.pt", "policy.pt", "progress.csv",
               "episodes.csv", "run.json", "tb", "snapshots")


def train(sweep_dir: str, run: str, method: str, seed: int, config: str,
          total_env_steps: int | None) -> dict[str, Any]:
    """Train (or finish) one run in SWEEP/runs/RUN: skipped when final.pt exists, resumed with
    ``--resume`` when a checkpoint exists, started afresh otherwise."""
    root = Path(sweep_dir)
    run_dir = root / "runs" / run
    run_dir.mkdir(parents=True, exist_ok=True)
    log = run_dir / "train.log"
    # The lock travels into the trainer (pass_fds), so a trainer left over from a killed sweep
    # holds it until it has written its last checkpoint and exited.
    lock = os.open(run_dir / ".lock", os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (run_dir / "final.pt").exists():
            resume = (run_dir / "checkpoint.pt").exists()
            if not resume:  # killed before its first checkpoint: start again, cleanly
                for name in RUN_OUTPUTS:
                    p = run_dir / name
                    if p.is_dir():
                        shutil.rmtree(p)
                    elif p.exists():
                        p.unlink()
            cmd = [sys.executable, "-m", "sesn.cli", "train", "--method", method,
                   "--config", config, "--seed", str(seed), "--out", str(run_dir),
                   "--no-progress"]
            if total_env_steps is not None:
                cmd += ["--total-env-steps", str(total_env_steps)]
            if resume:
                cmd.append("--resume")
            with open(log, "a") as out:
                out.write(f"\n[sesn sweep {time.strftime('%Y-%m-%d %H:%M:%S')}] "
                          f"{' '.join(cmd[2:])}\n")
                out.flush()
                rc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT,
                                    stdin=subprocess.DEVNULL, preexec_fn=_die_with_parent,
                                    pass_fds=(lock,)).returncode
            if rc != 0:
                return _failed(f"sesn train exited with {rc}: {_last_line(log)}", log, root)
        # a finished run is never resumed: its replay buffer (~1.5 GB at 0.5M steps) goes
        (run_dir / "replay.npz").unlink(missing_ok=True)
        from sesn.agents.checkpoint import load_checkpoint

        summary = dict(load_checkpoint(run_dir / "final.pt")["trainer"]["summary"])
        return {"status": "done", "policy": f"runs/{run}/policy.pt",
                "env_steps": summary.get("env_steps"), "episodes": summary.get("episodes"),
                "updates": summary.get("updates"), "wall_time_s": summary.get("wall_time_s"),
                "train_sr100": summary.get("train_sr100")}
    except Exception as exc:  # noqa: BLE001 - any failure is this run's, reported with its log
        with open(log, "a") as out:
            out.write(traceback.format_exc())
        return _failed(f"{type(exc).__name__}: {exc}", log, root)
    finally:
        os.close(lock)


def _guard(job_log: Path, root: Path, fn: Any, *args: Any) -> dict[str, Any]:
    try:
        return dict(fn(*args))
    except Exception as exc:  # noqa: BLE001
        job_log.parent.mkdir(parents=True, exist_ok=True)
        job_log.write_text(traceback.format_exc())
        return _failed(f"{type(exc).__name__}: {exc}", job_log, root)


def select(sweep_dir: str, run: str, episodes: int) -> dict[str, Any]:
    """Choose the run's checkpoint on the validation maps (sesn.training.select's rule)."""
    root = Path(sweep_dir)
    return _guard(root / "evals" / run / "select.log", root, _select, root, run, episodes)


def _select(root: Path, run: str, episodes: int) -> dict[str, Any]:
    from sesn.preferences import DEFAULT_PREFERENCE
    from sesn.training import select as sel

    out = root / result_path(job_id("select", run))
    paths = sel.candidates([root / "runs" / run])
    if not paths:
        raise FileNotFoundError(f"runs/{run} has no policy.pt or snapshots")
    maps = [sel.validation_map(s) for s in sel.VALIDATION_SEEDS[:2]]
    rows = sel.validate(paths, maps, episodes)
    for r in rows:
        r["path"] = str(Path(r["path"]).relative_to(root))
    best = sel.choose(rows)
    write_json(out, {"rule": sel.RULE, "validation_seeds": list(sel.VALIDATION_SEEDS[:2]),
                     "episodes_per_map": episodes, "preference": list(DEFAULT_PREFERENCE),
                     "best": best, "rows": rows})
    return {"status": "done", "policy": best["path"], "val_sr": best["val_sr"],
            "val_cr": best["val_cr"], "env_steps": best["env_steps"],
            "output": str(out.relative_to(root))}


def _trajectories(episodes: list[Any]) -> list[dict[str, Any]]:
    """The first successful and the first failed episodes' paths, thinned."""
    first_ok = next((k for k, e in enumerate(episodes) if e.outcome == "success"), None)
    first_bad = next((k for k, e in enumerate(episodes) if e.outcome != "success"), None)
    keep = [k for k in (first_ok, first_bad) if k is not None]
    keep += [k for k in range(len(episodes)) if k not in keep][: TRAJECTORIES_KEPT - len(keep)]
    picked = [episodes[k] for k in keep]
    out = []
    for e in picked:
        if e.trajectory is None:
            continue
        t = np.asarray(e.trajectory)
        xy = np.vstack([t[::TRAJECTORY_STRIDE], t[-1:]])
        out.append({"outcome": e.outcome, "xy": np.round(xy, 3).tolist()})
    return out


def evaluate(sweep_dir: str, job: str, policy: str, scenario: str,
             preference: list[float], episodes: int, seed: int) -> dict[str, Any]:
    """One evaluation row (sesn evaluate's figures) of ``policy`` on a map at one w."""
    root = Path(sweep_dir)
    out = root / result_path(job)
    return _guard(out.with_suffix(".log"), root, _evaluate, root, out, policy, scenario,
                  preference, episodes, seed)


def _evaluate(root: Path, out: Path, policy: str, scenario: str, preference: list[float],
              episodes: int, seed: int) -> dict[str, Any]:
    from sesn.agents import load_policy
    from sesn.evaluation import preference_rows
    from sesn.world.scenario import load_scenario

    scn = load_scenario(scenario)
    pol = load_policy(root / policy)
    rows, eps = preference_rows(pol.act, scn, [preference], episodes, 10, seed,
                                world_options=pol.world_options)
    write_json(out, {"checkpoint": policy, "map": scn.name, "scenario": scenario,
                     "episodes": episodes, "seed": seed, **rows[0],
                     "trajectories": _trajectories(eps[0])})
    return {"status": "done", "output": str(out.relative_to(root)), **strict_json(rows[0])}


def grid(sweep_dir: str, job: str, policy: str, scenario: str, step: float, episodes: int,
         seed: int) -> dict[str, Any]:
    """The simplex grid of spacing ``step``: one row per w and the front's quality."""
    root = Path(sweep_dir)
    out = root / result_path(job)
    return _guard(out.with_suffix(".log"), root, _grid, root, out, policy, scenario, step,
                  episodes, seed)


def _grid(root: Path, out: Path, policy: str, scenario: str, step: float, episodes: int,
          seed: int) -> dict[str, Any]:
    from sesn.agents import load_policy
    from sesn.evaluation import default_ref_point, preference_rows
    from sesn.mo_metrics import front_quality, simplex_grid
    from sesn.world.scenario import load_scenario

    scn = load_scenario(scenario)
    pol = load_policy(root / policy)
    prefs = simplex_grid(step)
    rows, _ = preference_rows(pol.act, scn, list(prefs), episodes, 10, seed,
                              world_options=pol.world_options)
    mo = front_quality(np.array([r["vector_return"] for r in rows]), prefs,
                       default_ref_point(scn.step_limit))
    write_json(out, {"checkpoint": policy, "map": scn.name, "scenario": scenario,
                     "episodes": episodes, "seed": seed, "step": step, **mo, "rows": rows})
    return {"status": "done", "output": str(out.relative_to(root)), **strict_json(mo)}
