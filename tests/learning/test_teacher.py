"""The training teacher (run.teacher_*): stored labels, the imitation term, taught episodes."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import torch
from test_training import tiny_config  # same folder: pytest puts it on sys.path

from sesn.agents import TD3, NetworkConfig, TD3Config
from sesn.agents.networks import OBS_DIM
from sesn.training.buffer import Batch, ReplayBuffer
from sesn.training.config import config_from_dict
from sesn.training.dataclass_io import ConfigError
from sesn.training.trainer import Trainer


def test_buffer_keeps_teacher_actions_and_reads_files_without_them(tmp_path):
    rng = np.random.default_rng(0)
    buf = ReplayBuffer(20)
    obs = rng.random((6, OBS_DIM), dtype=np.float32)
    act = rng.uniform(-1, 1, (6, 2)).astype(np.float32)
    teacher = rng.uniform(-1, 1, (6, 2)).astype(np.float32)
    buf.add(obs, act, np.zeros((6, 3), np.float32), obs, np.zeros(6, bool), teacher)
    buf.add(obs, act, np.zeros((6, 3), np.float32), obs, np.zeros(6, bool))  # no labels
    assert np.isnan(buf.teacher[6:12]).all()
    buf.save(tmp_path / "b.npz")
    back = ReplayBuffer.load(tmp_path / "b.npz")
    np.testing.assert_array_equal(back.teacher[:6], teacher)
    assert np.isnan(back.teacher[6:12]).all()
    # a file of a run from before the teacher existed: every label missing
    with np.load(tmp_path / "b.npz") as data:
        old = {k: data[k] for k in data.files if k != "teacher"}
    np.savez(tmp_path / "old.npz", **old)
    older = ReplayBuffer.load(tmp_path / "old.npz")
    assert len(older) == 12 and np.isnan(older.teacher[:12]).all()
    batch = older.sample(8, rng)
    assert batch.teacher is not None and torch.isnan(batch.teacher).all()


def test_relabelled_samples_drop_the_teacher_action_of_a_styled_teacher():
    rng = np.random.default_rng(3)
    buf = ReplayBuffer(50)
    obs = rng.random((50, OBS_DIM), dtype=np.float32)
    act = rng.uniform(-1, 1, (50, 2)).astype(np.float32)
    buf.add(obs, act, np.zeros((50, 3), np.float32), obs, np.zeros(50, bool), act)
    fixed = lambda r, n: np.tile(np.float32([0.2, 0.3, 0.5]), (n, 1))  # noqa: E731
    kept = buf.sample(40, np.random.default_rng(0), relabel_fraction=0.5, sampler=fixed)
    dropped = buf.sample(40, np.random.default_rng(0), relabel_fraction=0.5, sampler=fixed,
                         relabel_keeps_teacher=False)
    assert kept.teacher is not None and dropped.teacher is not None
    assert torch.isfinite(kept.teacher).all()  # an unstyled teacher's action holds for any w
    assert torch.isnan(dropped.teacher[:20]).all()  # the styled one's was for the stored w
    torch.testing.assert_close(dropped.teacher[20:], kept.teacher[20:])
    assert np.isfinite(buf.teacher[:50]).all()  # the buffer itself is untouched


def test_a_styled_teacher_run_trains_and_stores_labels(tmp_path):
    trainer = Trainer(_family_config(teacher_share=0.5, teacher_weight=1.0, teacher_style=True),
                      "sesn", 2, tmp_path, progress=False)
    assert trainer.teacher is not None and trainer.teacher.style is not None
    summary = trainer.train()
    assert summary["env_steps"] >= 600
    assert np.isfinite(trainer.buffer.teacher[:len(trainer.buffer)]).all()
    with open(tmp_path / "episodes.csv") as f:
        assert "teacher" in {r["driver"] for r in csv.DictReader(f)}


def _batch(n: int, teacher: torch.Tensor) -> Batch:
    g = torch.Generator().manual_seed(1)
    obs = torch.rand(n, OBS_DIM, generator=g)
    return Batch(obs, torch.rand(n, 2, generator=g) * 2 - 1, torch.randn(n, generator=g), obs,
                 torch.zeros(n), teacher=teacher)


def _agent() -> TD3:
    torch.manual_seed(0)
    return TD3(TD3Config(network=NetworkConfig(hidden=(32, 32), scan_features=8, scan_pool=4),
                         actor_update_every=1))


def test_imitation_term_pulls_the_actor_to_the_teacher_and_skips_missing_labels():
    target = torch.tensor([0.8, -0.6])
    labels = target.repeat(64, 1)
    labels[::2] = float("nan")  # half the samples have no teacher action
    batch = _batch(64, labels)
    taught, free = _agent(), _agent()
    taught.teacher_weight = 5.0

    def gap(agent: TD3) -> float:
        with torch.no_grad():
            return float(((agent.actor(batch.obs[1::2]) - target) ** 2).sum(-1).mean())

    start = gap(taught)
    for _ in range(150):
        metrics = taught.update(batch)
        assert np.isfinite(metrics["teacher_gap"])
        assert "teacher_gap" not in free.update(batch)
    assert gap(taught) < 0.25 * start
    assert gap(free) > 0.5 * start  # without the term nothing pulls it there


def test_no_label_at_all_leaves_the_actor_loss_as_it_is():
    agent = _agent()
    agent.teacher_weight = 1.0
    metrics = agent.update(_batch(16, torch.full((16, 2), float("nan"))))
    assert "teacher_gap" not in metrics and np.isfinite(metrics["actor_loss"])


def _family_config(**run):
    cfg = tiny_config(total_env_steps=600, **run)
    cfg.env.layouts = ["gap", "open"]
    cfg.env.layout_pool = 4
    cfg.curriculum.initial_goal_distance = 3.0
    return cfg


def test_taught_episodes_are_recorded_but_not_counted_as_the_learners(tmp_path):
    trainer = Trainer(_family_config(teacher_share=1.0, teacher_weight=1.0), "sesn", 0,
                      tmp_path, progress=False)
    summary = trainer.train()
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    assert rows and {r["driver"] for r in rows} == {"teacher"}
    assert np.isnan(summary["train_sr100"])  # no learner episode finished
    assert trainer.reach is not None and trainer.reach.stage == 0
    assert np.isfinite(trainer.buffer.teacher[:len(trainer.buffer)]).all()
    # after the random steps the teacher drove: most of its episodes arrive
    late = [r for r in rows if int(r["env_steps"]) > 300]
    assert late and sum(r["outcome"] == "success" for r in late) >= len(late) / 2


def test_the_teacher_fades_out_over_teacher_steps(tmp_path):
    trainer = Trainer(_family_config(teacher_share=0.5, teacher_weight=2.0, teacher_steps=300),
                      "sesn", 1, tmp_path, progress=False)
    trainer.train()
    assert trainer.teacher_scale() == 0.0 and trainer.agent.teacher_weight == 0.0
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    drivers = {r["driver"] for r in rows}
    assert "learner" in drivers
    # an episode is taught only if it started before the share reached 0 (at 300 steps)
    for r in rows:
        if r["driver"] == "teacher":
            assert int(r["env_steps"]) - int(r["steps"]) * 4 < 300 + 4 * 8


def test_a_teacher_floor_keeps_a_fraction_of_the_teacher_after_teacher_steps(tmp_path):
    trainer = Trainer(_family_config(teacher_share=0.5, teacher_weight=2.0, teacher_steps=200,
                                     teacher_floor=0.25), "sesn", 1, tmp_path, progress=False)
    assert trainer.teacher_scale() == 1.0
    trainer.counters.env_steps = 100  # halfway: halfway between 1 and the floor
    assert trainer.teacher_scale() == pytest.approx(0.625)
    trainer.counters.env_steps = 0
    trainer.train()
    assert trainer.counters.env_steps > 200
    assert trainer.teacher_scale() == 0.25
    assert trainer.agent.teacher_weight == pytest.approx(0.5)


def test_resuming_a_run_from_before_the_teacher_gives_its_old_rows_a_driver(tmp_path):
    Trainer(_family_config(), "sesn", 1, tmp_path, progress=False).train()  # 600 steps
    path = tmp_path / "episodes.csv"
    with open(path, newline="") as f:  # as such a run wrote it: no driver column
        old = [row[:-1] for row in csv.reader(f)]
    assert old[0][-1] == "world" and len(old) > 1
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(old)
    resumed = Trainer(_family_config(), "sesn", 1, tmp_path, resume=True, progress=False,
                      run_overrides={"total_env_steps": 1000})
    resumed.train()
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert all(r["driver"] == "learner" for r in rows)
    assert [r["episode"] for r in rows[:len(old) - 1]] == [row[0] for row in old[1:]]
    assert len(rows) > len(old) - 1 and int(rows[-1]["env_steps"]) > 600
    assert not (tmp_path / "episodes.csv.tmp").exists()


def test_no_teacher_settings_store_no_labels(tmp_path):
    trainer = Trainer(tiny_config(total_env_steps=200), "sesn", 0, tmp_path, progress=False)
    trainer.train()
    assert trainer.teacher is None and np.isnan(trainer.buffer.teacher[:200]).all()


@pytest.mark.parametrize(("key", "value"), [("teacher_weight", -1.0),
                                            ("teacher_weight", float("nan")),
                                            ("teacher_share", 1.5), ("teacher_steps", -5),
                                            ("teacher_floor", -0.1), ("teacher_floor", 2.0)])
def test_bad_teacher_settings_fail_at_config_time(key, value):
    with pytest.raises(ConfigError, match=f"run.{key}"):
        config_from_dict({"run": {key: value}})
