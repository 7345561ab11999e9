"""The generalisation report's view of a run: its training summary comes from the furthest file."""

from __future__ import annotations

import shutil

from test_training import tiny_config

from sesn.training.generalisation import _summary
from sesn.training.trainer import Trainer


def test_a_resumed_run_stopped_early_reports_its_checkpoint_not_its_old_final(tmp_path):
    """A run fine-tuned with --resume and stopped before its end keeps the final.pt of its
    first end; the report must give the steps the checkpoint reached."""
    Trainer(tiny_config(total_env_steps=200), "sesn", 0, tmp_path, progress=False).train()
    shutil.copy(tmp_path / "final.pt", tmp_path / "final-200.pt")
    Trainer(tiny_config(), "sesn", 0, tmp_path, resume=True, progress=False,
            run_overrides={"total_env_steps": 400}).train()
    assert _summary(tmp_path)["env_steps"] == 400
    shutil.copy(tmp_path / "final-200.pt", tmp_path / "final.pt")  # as a stopped resume leaves it
    assert _summary(tmp_path)["env_steps"] == 400
    (tmp_path / "checkpoint.pt").unlink()
    assert _summary(tmp_path)["env_steps"] == 200
    assert _summary(tmp_path / "nothing") == {}
