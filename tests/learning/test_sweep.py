"""``sesn sweep`` on a real local Ray: a small sweep (two methods x two seeds, a few thousand env
steps on the empty room) is killed mid-run, resumed, has one run fail on a corrupted checkpoint
while the others finish, and is then completed; bad requests fail with one line and exit 2."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from sesn.sweep.index import SweepIndex
from sesn.sweep.spec import SweepSpec, plan

TINY = {
    "env": {"scenario": "empty", "num_envs": 2,
            "reward_params": {"success_bonus": 100.0, "collision_penalty": -100.0}},
    "td3": {"network": {"hidden": [32, 32], "scan_features": 8, "scan_pool": 4}},
    "ddpg": {"network": {"hidden": [32, 32], "scan_features": 8, "scan_pool": 4,
                         "use_preference": False}},
    "curriculum": {"candidates": 2, "tests": 1, "d_min": 1.0, "d_max": 2.0,
                   "initial_goal_distance": 2.0, "final_radius": 3.0},
    # a checkpoint every ~0.3 s, so the kill below always finds one to resume from, and runs
    # long enough (several seconds) that none can finish between the kill and Ray's teardown
    "run": {"total_env_steps": 20000, "max_episodes": 0, "random_steps": 300,
            "learning_starts": 300, "updates_per_step": 0.125, "batch_size": 32,
            "buffer_capacity": 25000, "log_every_steps": 2000, "checkpoint_minutes": 0.005,
            "snapshot_every_steps": 5000},
}
METHODS, SEEDS = ("sesn", "td3"), (0, 1)


def sweep_command(out: Path, config: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "sesn.cli", "sweep", "--methods", ",".join(METHODS),
            "--seeds", ",".join(map(str, SEEDS)), "--config", str(config), "--out", str(out),
            "--maps", "empty", "--grid-map", "empty", "--episodes", "2", "--grid-step", "0.5",
            "--grid-episodes", "1", "--validation-episodes", "1", "--num-cpus", "2",
            "--no-progress", *extra]


def sweeps_in_train_log(run_dir: Path) -> int:
    """How many times a sweep started `sesn train` for this run."""
    return (run_dir / "train.log").read_text().count("[sesn sweep ")


@pytest.fixture(scope="module")
def tiny_config(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("cfg") / "tiny.yaml"
    path.write_text(yaml.safe_dump(TINY))
    return path


def wait_for(predicate, timeout: float, what: str) -> None:
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.2)


# four sweeps in a row, each bounded by its own subprocess timeout (300 + 300 + 120 + 120 s):
# the global 300 s would cut the test short whenever a loaded machine slows the trainers
@pytest.mark.timeout(900)
def test_killed_sweep_resumes_a_failed_run_is_kept_apart_and_a_rerun_completes(
        tmp_path, tiny_config):
    out = tmp_path / "sweep"
    runs = out / "runs"
    cmd = sweep_command(out, tiny_config)
    # 1. kill -9 the sweep while two runs are training and have checkpoints
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)

    def two_runs_checkpointed() -> bool:
        return sum((d / "checkpoint.pt").exists() and not (d / "final.pt").exists()
                   for d in runs.glob("*")) >= 2

    try:
        wait_for(two_runs_checkpointed, 120, "two runs with a checkpoint")
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    index = json.loads((out / "sweep.json").read_text())
    assert index["format"] == "sesn-sweep" and index["spec"]["methods"] == list(METHODS)
    # the trainers of the killed sweep die with it; wait until none writes any more, so the
    # corruption below is not overwritten
    wait_for(lambda: not any(_trainer_running(d) for d in runs.glob("*")), 60,
             "the killed sweep's trainers to exit")
    interrupted = sorted(d for d in runs.glob("*") if not (d / "final.pt").exists()
                         and (d / "checkpoint.pt").exists())
    assert len(interrupted) >= 2

    # 2. one interrupted run's checkpoint is corrupted: re-running resumes the other runs,
    #    reports the broken one with its log, blocks its evaluations, exits 1
    broken, resumed = interrupted[0], interrupted[1]
    (broken / "checkpoint.pt").write_text("not a checkpoint\n")
    second = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert second.returncode == 1, second.stderr[-2000:]
    assert f"train/{broken.name} failed" in second.stderr
    assert str(broken / "train.log") in second.stderr
    data = SweepIndex.read(out).data
    jobs = data["jobs"]
    assert jobs[f"train/{broken.name}"]["status"] == "failed"
    assert "text file" in jobs[f"train/{broken.name}"]["result"]["error"]
    assert jobs[f"train/{broken.name}"]["result"]["log"] == f"runs/{broken.name}/train.log"
    spec = SweepSpec.from_dict(data["spec"])
    for job in plan(spec):
        want = "done"
        if job.run == broken.name:
            want = "failed" if job.kind == "train" else "blocked"
        assert jobs[job.id]["status"] == want, job.id
    assert json.loads((resumed / "run.json").read_text())["resumes"] == 1
    assert "resum" in (resumed / "train.log").read_text().lower() or \
        json.loads((resumed / "run.json").read_text())["resumes"] == 1
    assert data["runs"][resumed.name]["env_steps"] == TINY["run"]["total_env_steps"]
    assert not (resumed / "replay.npz").exists()  # finished: its buffer is dropped
    assert len(data["invocations"]) == 2 and data["wall_time_s"] > 0
    done_before = {d.name: sweeps_in_train_log(d) for d in runs.glob("*") if d != broken}

    # 3. with the broken checkpoint removed the run starts afresh; the finished are skipped
    (broken / "checkpoint.pt").unlink()
    third = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert third.returncode == 0, third.stderr[-2000:]
    data = SweepIndex.read(out).data
    assert all(j["status"] == "done" for j in data["jobs"].values())
    assert len(data["jobs"]) == len(plan(spec))
    assert {d: sweeps_in_train_log(runs / d) for d in done_before} == done_before
    assert data["runs"][broken.name]["status"] == "done"
    # every result the index points at exists and is strict JSON
    def no_bare_constants(c: str) -> None:
        pytest.fail(f"bare {c} in a result file")

    for entry in data["jobs"].values():
        if entry["result"].get("output"):
            json.loads((out / entry["result"]["output"]).read_text(),
                       parse_constant=no_bare_constants)
    grid = data["jobs"][f"grid/{METHODS[0]}-seed0/empty"]["result"]
    assert grid["preferences"] == 6 and grid["hypervolume"] >= 0.0
    evaluation = json.loads((out / data["jobs"][
        f"evaluate/{METHODS[0]}-seed0/empty/w0.55-0.35-0.10"]["result"]["output"]).read_text())
    assert evaluation["n"] == 2 and evaluation["trajectories"]
    selection = json.loads((out / "evals" / f"{METHODS[0]}-seed0" / "selection.json").read_text())
    assert len(selection["rows"]) == 5  # snapshots every 5000 steps and the final
    assert data["jobs"][f"evaluate/{METHODS[0]}-seed0/empty/w0.55-0.35-0.10"]["result"] \
        ["output"].startswith("evals/")

    # 4. the same command on a finished sweep does nothing and says so
    fourth = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert fourth.returncode == 0
    assert f"{len(plan(spec))} done" in fourth.stderr


def _trainer_running(run_dir: Path) -> bool:
    """Whether a `sesn train` process writes into run_dir."""
    found = subprocess.run(["pgrep", "-f", "--", f"--out {run_dir}( |$)"], capture_output=True)
    return found.returncode == 0


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sesn.cli", "sweep", *args],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("args, message", [
    (["--methods", "sesn,ppo"], "unknown method ppo"),
    (["--seeds", "0,x"], "--seeds: '0,x' is not a list of integers"),
    (["--seeds", "1,1"], "distinct"),
    (["--maps", "no-such-map"], "no-such-map"),
    (["--grid-step", "0.3"], "--grid-step 0.3 must divide 1"),
    (["--address", "127.0.0.1:1"], "--address 127.0.0.1:1: no Ray cluster answers there"),
])
def test_bad_requests_give_one_line_and_exit_2(tmp_path, args, message):
    out = tmp_path / "sweep"
    res = run_cli("--out", str(out), "--no-progress", *args)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sesn sweep: ") and message in lines[0], \
        res.stderr
    assert not (out / "sweep.json").exists()


def test_a_directory_of_another_sweep_or_no_sweep_is_refused_untouched(tmp_path, tiny_config):
    out = tmp_path / "sweep"
    spec = SweepSpec(methods=METHODS, seeds=SEEDS, config=str(tiny_config),
                     config_sha256="0" * 64, maps=("empty",))
    SweepIndex.open(out, spec)
    before = (out / "sweep.json").read_bytes()
    res = run_cli("--out", str(out), "--methods", "sesn", "--seeds", "0,1", "--config",
                  str(tiny_config), "--maps", "empty", "--no-progress")
    assert res.returncode == 2
    line = res.stderr.strip()
    assert "\n" not in line and "made by a different configuration" in line
    assert "methods" in line and "config_sha256" in line
    assert (out / "sweep.json").read_bytes() == before
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    res = run_cli("--out", str(other), "--no-progress")
    assert res.returncode == 2 and "is not a sweep directory" in res.stderr
    assert [p.name for p in other.iterdir() if p.name != ".sweep.lock"] == ["notes.txt"]


def test_address_joins_a_running_cluster_with_nothing_else_changed(tmp_path, tiny_config):
    """`ray start --head` as a user would type it, then the same sweep with --address."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    ray_bin = Path(sys.executable).with_name("ray")
    head = subprocess.Popen([str(ray_bin), "start", "--head", "--port", str(port),
                             "--num-cpus", "2", "--include-dashboard=false", "--block"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        wait_for(lambda: _answers(port), 60, "the Ray head")
        out = tmp_path / "sweep"
        cmd = [sys.executable, "-m", "sesn.cli", "sweep", "--methods", "td3", "--seeds", "0",
               "--config", str(tiny_config), "--total-env-steps", "1000", "--out", str(out),
               "--maps", "empty", "--episodes", "2", "--validation-episodes", "1",
               "--address", f"127.0.0.1:{port}", "--no-progress"]
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
        assert res.returncode == 0, res.stderr[-2000:]
        data = SweepIndex.read(out).data
        assert [i["address"] for i in data["invocations"]] == [f"127.0.0.1:{port}"]
        assert {j["status"] for j in data["jobs"].values()} == {"done"}
        assert len(data["jobs"]) == 3  # train, select, one evaluation
    finally:
        os.killpg(head.pid, signal.SIGTERM)
        try:
            head.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(head.pid, signal.SIGKILL)
        time.sleep(2)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(head.pid, signal.SIGKILL)  # what SIGTERM left of the head's processes


def _answers(port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=1.0):
            return True
    except OSError:
        return False
