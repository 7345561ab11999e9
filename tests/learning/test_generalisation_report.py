"""The generalisation report: a run's training summary comes from the furthest file; the report
renders runs and a baseline, or a baseline file alone."""

from __future__ import annotations

import functools
import json
import shutil
from pathlib import Path

import pytest
from test_training import tiny_config

import sesn.agents.shield as shield_module
import sesn.agents.waypoints as waypoints_module
from sesn.agents.waypoints import WaypointConfig
from sesn.training.generalisation import _summary, baseline_key, main, write_report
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


@pytest.mark.parametrize("module", [shield_module, waypoints_module], ids=["filter", "planner"])
def test_the_baseline_cache_is_keyed_by_the_code_of_the_filter_and_the_planner(
        tmp_path, monkeypatch, module):
    """A fix of the filter or the planner that changes none of its settings must not let a
    result of the old code be reused (What was tried 47 changed the filter's code only)."""
    weights = tmp_path / "w.pt"
    weights.write_bytes(b"weights")
    # the module switched off: the filter with shield False, the planner with waypoints False
    off = (False, True) if module is shield_module else (None, False)
    before, before_off = baseline_key(weights, 100, None, True), baseline_key(weights, 100, *off)
    assert before == baseline_key(weights, 100, None, True)  # the same code: reused
    edited = tmp_path / Path(module.__file__).name
    edited.write_text(Path(module.__file__).read_text() + "\n# a fix that changes no setting\n")
    monkeypatch.setattr(module, "__file__", str(edited))
    assert baseline_key(weights, 100, None, True) != before
    assert baseline_key(weights, 100, *off) == before_off  # off, its code does not matter


DOCS = Path(__file__).resolve().parents[2] / "docs" / "generalisation" / "box-people-runs"


def _tables(report: Path) -> list[str]:
    return [line for line in report.read_text().splitlines() if line.startswith("|")]


def test_the_report_renders_the_committed_runs_as_before_and_a_policy_file_alone(tmp_path):
    """The committed report's results, rendered again, give its tables line for line; with no
    runs the report is of the baseline file alone (its column and targets, no seed columns)."""
    saved = json.loads((DOCS / "results.json").read_text())
    baseline = json.loads((DOCS / "baseline.json").read_text())
    runs = [Path(r) for r in saved["runs"]]
    again = write_report(runs, saved["results"], tmp_path / "runs", [], [], baseline)
    assert _tables(again) == _tables(DOCS / "README.md")

    alone = write_report([], [], tmp_path / "alone", ["--baseline", "w.pt"], [], baseline)
    lines = _tables(alone)
    name = f"`{Path(baseline['key']['weights']).name}` (no selection)"
    assert "| layout | " + name + " |" in lines
    assert not any("seed" in line or "validation SR" in line for line in lines)
    mean = baseline["test"]["mean"]
    assert any(line.startswith(f"| mean | {100 * mean['sr']:.0f} (") for line in lines)
    assert f"| test mean CR | <= 5 % | {100 * mean['cr']:.0f} " \
           f"{'yes' if mean['cr'] <= 0.05 else 'no'} |" in lines
    with pytest.raises(ValueError, match="at least one run or a baseline"):
        write_report([], [], tmp_path / "none", [], [])
    with pytest.raises(SystemExit):
        main(["--out", str(tmp_path / "none")])


def test_jobs_score_the_suites_in_worker_processes_with_the_same_results(tmp_path):
    """--jobs 2 sends the test and paper suites to worker processes; every suite has its own
    episodes and seeds, so the cached result equals the one-process one."""
    from sesn.agents import DEFAULT_WEIGHTS

    args = ["--baseline", str(DEFAULT_WEIGHTS), "--episodes", "1", "--waypoints", "on"]
    assert main([*args, "--out", str(tmp_path / "one")]) == 0
    assert main([*args, "--out", str(tmp_path / "two"), "--jobs", "2"]) == 0
    one = json.loads((tmp_path / "one" / "baseline.json").read_text())
    two = json.loads((tmp_path / "two" / "baseline.json").read_text())
    assert len(one["test"]["maps"]) == 35 and len(one["paper"]["maps"]) == 4
    for suite in ("test", "paper"):
        assert json.dumps(two[suite]) == json.dumps(one[suite]), suite
    with pytest.raises(SystemExit):
        main([*args, "--out", str(tmp_path / "bad"), "--jobs", "0"])
