"""Real training runs: every method runs, learning works on the empty room, runs are
repeatable, and a run killed with kill -9 resumes from its last checkpoint."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from sesn.agents import load_policy
from sesn.agents.checkpoint import load_checkpoint
from sesn.evaluation import evaluate
from sesn.observation import OBS_DIM
from sesn.training.config import TrainConfig, config_from_dict
from sesn.training.trainer import Trainer


def tiny_config(**run) -> TrainConfig:
    cfg = config_from_dict({
        "env": {"scenario": "empty", "num_envs": 4,
                "reward_params": {"success_bonus": 100.0, "collision_penalty": -100.0}},
        "td3": {"network": {"hidden": [64, 64], "scan_features": 16, "scan_pool": 4},
                "actor_update_every": 2, "actor_target_every": 2, "critic_target_every": 2,
                "tau": 0.01},
        "ddpg": {"network": {"hidden": [64, 64], "scan_features": 16, "scan_pool": 4,
                             "use_preference": False}},
        "curriculum": {"candidates": 3, "tests": 2, "d_min": 1.0, "d_max": 2.0,
                       "initial_goal_distance": 2.0, "final_radius": 3.0},
        "run": {"total_env_steps": 400, "max_episodes": 0, "random_steps": 100,
                "learning_starts": 100, "updates_per_step": 0.25, "batch_size": 32,
                "buffer_capacity": 5000, "log_every_steps": 100, "checkpoint_minutes": 10.0,
                **run},
    })
    return cfg


@pytest.mark.parametrize("method", ["sesn", "sesn-no-acl", "td3", "ddpg"])
def test_each_method_runs_a_few_hundred_steps(tmp_path, method):
    summary = Trainer(tiny_config(), method, 0, tmp_path, progress=False).train()
    assert summary["env_steps"] == 400
    assert summary["updates"] == pytest.approx((400 - 100) * 0.25, abs=2)
    data = load_checkpoint(tmp_path / "final.pt")
    assert data["method"] == method
    assert data["agent_config"]["network"]["use_preference"] == (method.startswith("sesn"))
    policy = load_policy(tmp_path / "policy.pt")
    assert policy.act(np.zeros(OBS_DIM, np.float32)).shape == (2,)
    rows = (tmp_path / "progress.csv").read_text().splitlines()
    assert rows[0].startswith("env_steps,") and len(rows) >= 4
    assert list((tmp_path / "tb").iterdir())  # TensorBoard event file written


def test_seeded_runs_are_repeatable(tmp_path):
    a = Trainer(tiny_config(), "sesn", 7, tmp_path / "a", progress=False)
    a.train()
    b = Trainer(tiny_config(), "sesn", 7, tmp_path / "b", progress=False)
    b.train()
    for pa, pb in zip(a.agent.actor.parameters(), b.agent.actor.parameters(), strict=True):
        assert torch.equal(pa, pb)
    assert (tmp_path / "a" / "episodes.csv").read_text() == (
        tmp_path / "b" / "episodes.csv").read_text()


def test_resume_continues_counters_buffer_and_curriculum(tmp_path):
    first = Trainer(tiny_config(), "sesn", 1, tmp_path, progress=False)
    first.train()
    saved = load_checkpoint(tmp_path / "checkpoint.pt")
    assert saved["trainer"]["counters"]["env_steps"] == 400
    cfg = tiny_config(total_env_steps=800)
    second = Trainer(cfg, "sesn", 1, tmp_path, resume=True, progress=False,
                     run_overrides={"total_env_steps": 800})  # the stored config said 400
    assert second.cfg.run.total_env_steps == 800
    assert second.counters.env_steps == 400 and second.counters.resumes == 1
    assert len(second.buffer) == 400
    assert second.curriculum is not None and first.curriculum is not None
    assert second.curriculum.goal == first.curriculum.goal
    for pa, pb in zip(first.agent.critic.parameters(), second.agent.critic.parameters(),
                      strict=True):
        assert torch.equal(pa, pb)
    summary = second.train()
    assert summary["env_steps"] == 800 and len(second.buffer) == 800


def test_unknown_run_override_is_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown run setting 'epochs'"):
        Trainer(tiny_config(), "sesn", 0, tmp_path, progress=False, run_overrides={"epochs": 3})


def test_resume_refuses_another_method(tmp_path):
    Trainer(tiny_config(), "td3", 0, tmp_path, progress=False).train()
    with pytest.raises(ValueError, match="--method td3, not ddpg"):
        Trainer(tiny_config(), "ddpg", 0, tmp_path, resume=True, progress=False)


@pytest.mark.slow
def test_sigterm_writes_a_checkpoint_then_resume_goes_on(tmp_path):
    """kill (SIGTERM) stops `sesn train` like Ctrl-C: a checkpoint of where it stood, exit 130.
    Periodic checkpoints are 10 min apart here, so the checkpoint can only be the signal's."""
    import yaml

    from sesn.training.config import config_to_dict

    cfg_path = tmp_path / "cfg.yaml"
    cfg_path.write_text(yaml.safe_dump(config_to_dict(tiny_config(
        total_env_steps=200_000, checkpoint_minutes=10.0, log_every_steps=400))))
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "sesn.cli", "train", "--config", str(cfg_path), "--seed", "5",
           "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        logged = 0
        while time.monotonic() < deadline and logged < 1200:
            rows = (out / "progress.csv").read_text().splitlines()[1:] if (
                out / "progress.csv").exists() else []
            logged = int(rows[-1].split(",")[0]) if rows else 0
            time.sleep(0.3)
        assert logged >= 1200, "the run did not get going in time"
        assert not (out / "checkpoint.pt").exists()
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert "checkpoint written" in err
    at_stop = load_checkpoint(out / "checkpoint.pt")["trainer"]["counters"]["env_steps"]
    assert at_stop >= logged
    resumed = subprocess.run(cmd + ["--resume", "--total-env-steps", str(at_stop + 400)],
                             capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads(resumed.stdout)["env_steps"] == at_stop + 400


def _file_size_limit(limit: int):
    """preexec_fn: files the child writes may not grow past ``limit`` bytes (EFBIG, as a full
    disk gives ENOSPC: a real failing write, no mock)."""
    import resource

    def apply() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


@pytest.mark.slow
def test_a_failing_write_keeps_the_last_checkpoint_and_says_so(tmp_path):
    import yaml

    from sesn.training.config import config_to_dict

    cfg_path = tmp_path / "cfg.yaml"
    cfg_path.write_text(yaml.safe_dump(config_to_dict(tiny_config())))
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "sesn.cli", "train", "--config", str(cfg_path), "--seed", "2",
           "--out", str(out), "--no-progress"]
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stderr
    buffer_size = (out / "replay.npz").stat().st_size
    kept = (out / "checkpoint.pt").read_bytes()
    # the resumed run's buffer (now larger) cannot be written: the write fails half-way
    more = cmd + ["--resume", "--total-env-steps", "800"]
    failed = subprocess.run(more, capture_output=True, text=True, timeout=300,
                            preexec_fn=_file_size_limit(buffer_size + 1000))
    assert failed.returncode == 1, failed.stderr
    assert "could not write the run's files" in failed.stderr and "--resume" in failed.stderr
    assert "Traceback" not in failed.stderr
    assert not list(out.glob("*.tmp")) and not list(out.glob(".*.tmp"))  # nothing half-written
    assert (out / "checkpoint.pt").read_bytes() == kept
    assert (out / "replay.npz").stat().st_size == buffer_size
    again = subprocess.run(more, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["env_steps"] == 800


@pytest.mark.slow
def test_kill_9_then_resume_goes_on_from_last_checkpoint(tmp_path):
    cfg_path = tmp_path / "cfg.yaml"
    import yaml

    from sesn.training.config import config_to_dict

    cfg = config_to_dict(tiny_config(total_env_steps=200_000, checkpoint_minutes=0.02,
                                     log_every_steps=400))
    cfg_path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "sesn.cli", "train", "--method", "sesn", "--config",
           str(cfg_path), "--seed", "3", "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        ckpt = out / "checkpoint.pt"
        steps = 0
        while time.monotonic() < deadline:
            if ckpt.exists():
                steps = load_checkpoint(ckpt)["trainer"]["counters"]["env_steps"]
                if steps >= 2000:
                    break
            time.sleep(0.5)
        assert steps >= 2000, "no checkpoint written in time"
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    at_kill = load_checkpoint(out / "checkpoint.pt")["trainer"]["counters"]["env_steps"]
    assert not list(out.glob(".*.tmp"))  # no half-written checkpoint is left as the real one
    resumed = subprocess.run(cmd + ["--resume", "--total-env-steps", str(at_kill + 800)],
                             capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    summary = json.loads(resumed.stdout)
    assert summary["env_steps"] == at_kill + 800
    data = load_checkpoint(out / "final.pt")
    assert data["trainer"]["counters"]["resumes"] == 1
    assert json.loads((out / "run.json").read_text())["resumes"] == 1


@pytest.mark.slow
def test_learning_reaches_the_goal_in_the_empty_room(tmp_path):
    """SESN without ACL, 40k steps on the empty room (goal 6.4 m away): the deterministic
    policy must reach the goal in at least 80% of 20 evaluation episodes (an untrained actor
    reaches it in none: checked below)."""
    cfg = config_from_dict({
        "env": {"scenario": "empty", "num_envs": 8,
                "reward_params": {"success_bonus": 100.0, "collision_penalty": -100.0}},
        "td3": {"network": {"hidden": [128, 128], "scan_features": 32, "scan_pool": 4},
                "actor_update_every": 2, "actor_target_every": 2, "critic_target_every": 2,
                "tau": 0.01},
        "run": {"total_env_steps": 40_000, "max_episodes": 0, "random_steps": 2000,
                "learning_starts": 2000, "updates_per_step": 0.125, "batch_size": 256,
                "buffer_capacity": 100_000, "log_every_steps": 5000},
    })
    trainer = Trainer(cfg, "sesn-no-acl", 0, tmp_path, progress=False)
    untrained = load_policy_from(trainer)
    before, _ = evaluate(untrained, "empty", 20, (0.55, 0.35, 0.1), num_envs=10, seed=99)
    assert before["sr"] == 0.0
    trainer.train()
    policy = load_policy(tmp_path / "policy.pt")
    after, _ = evaluate(policy.act, "empty", 20, (0.55, 0.35, 0.1), num_envs=10, seed=99)
    assert after["sr"] >= 0.8, after


def load_policy_from(trainer: Trainer):
    actor = trainer.agent.actor

    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return actor(torch.from_numpy(obs.astype(np.float32))).numpy()

    return act


def test_family_training_draws_worlds_and_resumes_its_curriculum(tmp_path):
    import csv

    cfg = tiny_config(total_env_steps=1500)
    cfg.env.layouts = ["gap", "open", "empty"]
    cfg.env.layout_pool = 6
    cfg.env.reward_params["comfort"] = "people"
    cfg.env.reward_params["progress"] = "geodesic"
    cfg.env.reward_params["proximity"] = "footprint"
    cfg.env.layout_weights = {"gap": 2.0}
    cfg.env.time_limit = 1.5
    cfg.env.detour_share = 0.5
    cfg.td3.critic = "vector"
    cfg.curriculum.initial_goal_distance = 3.0
    first = Trainer(cfg, "sesn", 3, tmp_path, progress=False)
    assert first.curriculum is None and first.reach is not None
    first.train()
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    worlds = {r["world"] for r in rows}
    assert len(worlds) >= 2, worlds
    # the env got the reward's proximity measure and the task-scaled step limit
    cores = first.venv._cores
    assert {c.params.proximity for c in cores} == {"footprint"}
    assert all(c.time_limit == 1.5 and (c.step_limit < c.scenario.step_limit).all()
               for c in cores)
    assert first.venv.world_source.family.detour_share == 0.5
    saved = load_checkpoint(tmp_path / "checkpoint.pt")["trainer"]["curriculum"]
    assert saved == first.reach.state_dict()
    cfg2 = tiny_config(total_env_steps=1800)
    second = Trainer(cfg2, "sesn", 3, tmp_path, resume=True, progress=False,
                     run_overrides={"total_env_steps": 1800})
    assert second.cfg.env.layouts == ["gap", "open", "empty"]  # the stored config is used
    assert second.reach is not None and second.reach.state_dict() == saved
    assert second.train()["env_steps"] == 1800


def test_bad_layouts_fail_at_config_time():
    from sesn.training.dataclass_io import ConfigError

    with pytest.raises(ConfigError, match=r"env.layouts: unknown layout kind\(s\) \['maze'\]"):
        config_from_dict({"env": {"layouts": ["open", "maze"]}})


def test_shipped_configs_load():
    from sesn.training.config import load_config

    paper = load_config("paper")
    assert paper.run.batch_size == 512 and paper.run.buffer_capacity == 1_500_000
    assert paper.td3.actor_target_every == 5 and paper.td3.critic_target_every == 10
    assert paper.run.max_episodes == 3000 and paper.td3.gamma == 0.99
    fast = load_config("fast")
    assert fast.env.scenario == "training"
    factory = load_config("factory")
    assert "shelving" in factory.env.layouts and factory.env.reward_params["comfort"] == "people"
    geodesic = load_config("factory-geodesic")
    assert geodesic.env.reward_params["progress"] == "geodesic"
    assert geodesic.env.layout_weights["doorways"] == 2.0
    memory = load_config("factory-memory")
    assert memory.td3.network.use_history and not factory.td3.network.use_history
    assert memory.env.reward_params == geodesic.env.reward_params
    footprint = load_config("factory-footprint")
    assert footprint.env.reward_params["proximity"] == "footprint"
    assert footprint.env.time_limit == 3.0 and not footprint.td3.network.use_history
    assert memory.env.time_limit == 0.0
    detour = load_config("factory-detour")
    assert detour.env.detour_share == 0.5 and footprint.env.detour_share == 0.0
    assert detour.env.reward_params == footprint.env.reward_params
    style = load_config("factory-style")  # factory-detour plus two reward departures
    assert {k: v for k, v in style.env.reward_params.items()
            if k not in ("d_s", "smooth_cost")} == detour.env.reward_params
    assert style.env.reward_params["d_s"] == 1.5 and style.env.reward_params["smooth_cost"] == 0.5
    assert style.env.detour_share == detour.env.detour_share
    ranged = load_config("factory-range")  # factory-detour plus a 10 m LiDAR and open sectors
    assert ranged.env.lidar_range == 10.0 and detour.env.lidar_range == 3.5
    assert ranged.td3.network.scan_open and not detour.td3.network.scan_open
    assert ranged.env.reward_params == detour.env.reward_params
    assert ranged.env.detour_share == detour.env.detour_share
    comfort = load_config("factory-range-comfort")  # factory-range plus people's d_s 1.5 m
    assert comfort.env.reward_params == {**ranged.env.reward_params, "d_s": 1.5}
    assert comfort.env.lidar_range == 10.0 and comfort.td3.network.scan_open
    social = load_config("factory-range-social")  # factory-range plus a speed cost near people
    assert social.env.reward_params == {**ranged.env.reward_params, "people_speed_cost": 2.0,
                                         "d_p": 2.0}
    wide = load_config("factory-wide")  # factory-range with 128 features per scan branch
    assert wide.td3.network.scan_features == 128 and ranged.td3.network.scan_features == 32
    assert wide.env == ranged.env and wide.run == ranged.run
    updates = load_config("factory-range-updates")  # factory-range with 2x the updates
    assert updates.run.updates_per_step == 2 * ranged.run.updates_per_step == 0.25
    assert updates.env == ranged.env and updates.td3 == ranged.td3
    teacher = load_config("factory-teacher")  # factory-range plus the fading teacher
    assert (teacher.run.teacher_weight, teacher.run.teacher_share) == (1.0, 0.3)
    assert teacher.run.teacher_steps == teacher.run.total_env_steps == 1_000_000
    assert ranged.run.teacher_weight == ranged.run.teacher_share == 0.0
    assert teacher.env == ranged.env and teacher.td3 == ranged.td3
    floor = load_config("factory-teacher-floor")  # the teacher held at a tenth from 600k
    assert (floor.run.teacher_steps, floor.run.teacher_floor) == (600_000, 0.1)
    assert teacher.run.teacher_floor == 0.0
    assert floor.env == teacher.env and floor.td3 == teacher.td3
    style = load_config("factory-teacher-style")  # the floor plus a teacher styled by w
    assert style.run.teacher_style and not floor.run.teacher_style
    assert (style.run.teacher_steps, style.run.teacher_floor) == (600_000, 0.1)
    assert style.env == teacher.env and style.td3 == teacher.td3
    strong = load_config("factory-teacher-strong")  # the styled teacher held at 0.4
    assert strong.run.teacher_style and strong.run.teacher_floor == 0.4
    assert strong.run.teacher_steps == 600_000
    assert strong.env == teacher.env and strong.td3 == teacher.td3
    people = load_config("factory-teacher-people")  # item 22's config, networks read PEOPLE
    assert people.td3.network.use_people and not style.td3.network.use_people
    assert people.run == style.run and people.env == style.env


@pytest.mark.parametrize("value", [-1.0, 0.0, float("nan"), float("inf"), "10"])
def test_bad_lidar_range_fails_at_config_time(value):
    from sesn.training.dataclass_io import ConfigError

    with pytest.raises(ConfigError, match="env.lidar_range"):
        config_from_dict({"env": {"lidar_range": value}})


def test_a_run_on_a_longer_lidar_trains_sees_and_records_it(tmp_path):
    """The worlds of the run, its curriculum tests and its policy files use env.lidar_range."""
    cfg = tiny_config(total_env_steps=200, snapshot_every_steps=200)
    cfg.env.lidar_range = 6.0
    trainer = Trainer(cfg, "sesn", 0, tmp_path, progress=False)
    assert trainer.venv.world.options.lidar_range == 6.0
    trainer.train()
    assert trainer.test_env is None or trainer.test_env.world.options.lidar_range == 6.0
    for name in ("final.pt", "policy.pt", "snapshots/policy_000000200.pt"):
        policy = load_policy(tmp_path / name)
        assert policy.lidar_range == 6.0, name
        assert policy.world_options.lidar_range == 6.0


@pytest.mark.parametrize("value", [0.0, -0.3, float("nan"), float("inf"), True, "0.3"])
def test_bad_simplex_concentration_fails_at_config_time(value):
    from sesn.training.dataclass_io import ConfigError

    with pytest.raises(ConfigError, match="env.simplex_concentration"):
        config_from_dict({"env": {"simplex_concentration": value}})


def test_the_trainer_draws_w_with_the_configured_concentration(tmp_path):
    """mixed: half the episodes from the paper's range, half from the Dirichlet of
    env.simplex_concentration; the relabelling draws from the same sampler."""
    cfg = tiny_config(total_env_steps=200)
    cfg.env.preference_sampling = "mixed"
    cfg.env.simplex_concentration = 0.2
    trainer = Trainer(cfg, "sesn", 0, tmp_path, progress=False)
    ws = np.array([trainer.sample_w(trainer.rng) for _ in range(3000)])
    paper = (ws[:, 0] >= 0.45) & (ws[:, 0] <= 0.55) & (ws[:, 1] >= 0.35) & (ws[:, 1] <= 0.45)
    assert abs(paper.mean() - 0.5) < 0.05
    # a uniform draw has a weight below 0.02 one time in nine; at 0.2 most of them do
    assert (ws[~paper].min(axis=1) < 0.02).mean() > 0.6


@pytest.mark.parametrize("value", [-1.0, 0.5, float("nan"), True, "3"])
def test_bad_time_limit_fails_at_config_time(value):
    from sesn.training.dataclass_io import ConfigError

    with pytest.raises(ConfigError, match="env.time_limit"):
        config_from_dict({"env": {"time_limit": value}})


def test_task_share_gives_every_objective_part_of_r_e(tmp_path):
    from sesn.training.trainer import share_task

    r = np.array([[-3.0, 2.0, -2.0], [0.0, -1.0, 0.0]], np.float32)
    out = share_task(r.copy(), 0.5)
    np.testing.assert_allclose(out, [[-2.0, 2.0, -1.0], [-0.5, -1.0, -0.5]])
    w = np.array([0.8, 0.1, 0.1])  # w . r' = (w_e + share (w_s + w_m)) r_e + w_s r_s + w_m r_m
    np.testing.assert_allclose(out @ w, (0.1 + 0.5 * 0.9) * r[:, 1] + 0.8 * r[:, 0]
                               + 0.1 * r[:, 2], rtol=1e-6)
    np.testing.assert_array_equal(share_task(r.copy(), 0.0), r)
    cfg = tiny_config()
    cfg.env.reward_params["task_share"] = 1.5
    with pytest.raises(ValueError, match=r"task_share must be a number in \[0, 1\], got 1.5"):
        Trainer(cfg, "sesn", 0, tmp_path, progress=False)


def test_bad_config_names_the_key(tmp_path):
    from sesn.training.config import load_config
    from sesn.training.dataclass_io import ConfigError

    bad = tmp_path / "bad.yaml"
    bad.write_text("run: {batch_sise: 3}\n")
    with pytest.raises(ConfigError, match=r"bad.yaml.run.*batch_sise"):
        load_config(bad)
    assert Path(bad).exists()


def test_a_config_extends_another_and_overrides_it_key_by_key(tmp_path):
    from sesn.training.config import load_config
    from sesn.training.dataclass_io import ConfigError

    base = load_config("factory-detour")
    child = tmp_path / "child.yaml"
    child.write_text("extends: factory-detour\n"
                     "env: {reward_params: {d_w: 0.4}, layouts: [open, gap]}\n"
                     "run: {total_env_steps: 1234}\n")
    cfg = load_config(child)
    assert cfg.env.reward_params == {**base.env.reward_params, "d_w": 0.4}  # merged
    assert cfg.env.layouts == ["open", "gap"]  # a list replaces
    assert cfg.run.total_env_steps == 1234 and cfg.run.batch_size == base.run.batch_size
    assert cfg.env.detour_share == base.env.detour_share  # from the parent's parent chain
    grandchild = tmp_path / "grandchild.yaml"  # a path relative to the file
    grandchild.write_text("extends: child.yaml\nrun: {batch_size: 64}\n")
    assert load_config(grandchild).run.total_env_steps == 1234
    loop_a, loop_b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    loop_a.write_text("extends: b.yaml\n")
    loop_b.write_text("extends: a.yaml\n")
    with pytest.raises(ConfigError, match=r"extends itself \(a.yaml -> b.yaml -> a.yaml\)"):
        load_config(loop_a)
    missing = tmp_path / "missing.yaml"
    missing.write_text("extends: no-such-config\n")
    with pytest.raises(ConfigError, match=r"missing.yaml: extends: config 'no-such-config' not "
                                          r"found \(shipped configs: .*factory-range"):
        load_config(missing)
    for text in ("extends: [a, b]\n", "- 1\n- 2\n"):
        bad = tmp_path / "bad.yaml"
        bad.write_text(text)
        with pytest.raises(ConfigError, match="bad.yaml"):
            load_config(bad)


def test_device_choice_names_what_is_missing():
    from sesn.agents import resolve_device

    assert resolve_device("cpu") == "cpu"
    assert resolve_device("auto") == ("cuda" if torch.cuda.is_available() else "cpu")
    with pytest.raises(ValueError, match="must be auto, cpu or cuda"):
        resolve_device("tpu")
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match="sees no CUDA device"):
            resolve_device("cuda")


def test_baseline_trains_on_its_fixed_preference(tmp_path):
    import csv

    from sesn.cli import main

    cfg = tiny_config(total_env_steps=1300)  # the empty room's step limit is 300
    cfg.env.baseline_preference = [0.8, 0.1, 0.1]
    Trainer(cfg, "td3", 0, tmp_path, progress=False).train()
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    assert rows
    assert {(r["w_s"], r["w_e"], r["w_m"]) for r in rows} == {("0.800", "0.100", "0.100")}
    # the command line sets it for baselines only, and not on a resumed run
    out = str(tmp_path / "cli")
    assert main(["train", "--method", "sesn", "--baseline-preference", "1,0,0", "--out", out]) == 2
    assert main(["train", "--method", "td3", "--baseline-preference", "0.5,0.6,0", "--out", out,
                 "--resume"]) == 2
    assert main(["train", "--method", "td3", "--baseline-preference", "0.5,0.6,0", "--out",
                 out]) == 2
    assert not Path(out).exists()
