"""The generalisation report's view of a run: its training summary comes from the furthest file."""

from __future__ import annotations

import functools
import shutil

from test_training import tiny_config

import sesn.agents.shield as shield_module
from sesn.agents.waypoints import WaypointConfig
from sesn.training.generalisation import _summary, baseline_key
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


def test_the_baseline_cache_is_keyed_by_the_filter_and_planner_choices_and_defaults(tmp_path,
                                                                                   monkeypatch):
    """A baseline scored with the filter off, or under other filter defaults, must not be
    reused for a report that runs it with the filter (baseline.json once lacked them)."""
    weights = tmp_path / "w.pt"
    weights.write_bytes(b"weights")
    on = baseline_key(weights, 100, None, True)
    assert on != baseline_key(weights, 100, False, True)
    assert on != baseline_key(weights, 100, None, None)
    assert on["shield_defaults"] == shield_module.ShieldConfig().as_dict()
    assert on["waypoints"] == WaypointConfig().as_dict()

    # other defaults of the filter (a changed release): the key changes with them
    monkeypatch.setattr(shield_module, "ShieldConfig",
                        functools.partial(shield_module.ShieldConfig, style_people_base=0.3))
    assert baseline_key(weights, 100, None, True) != on
