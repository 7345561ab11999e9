"""One policy against many (sesn.training.one_vs_many): real evaluations, small budget."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sesn.agents import shield
from sesn.evaluation import default_ref_point
from sesn.mo_metrics import front_quality, hypervolume, simplex_grid
from sesn.training.one_vs_many import main, training_preference, training_steps
from sesn.training.result_cache import file_digest, source_digest

WEIGHTS = Path(__file__).resolve().parents[2] / "src" / "sesn" / "weights" / "sesn_default.pt"


def test_report_compares_the_fronts_on_the_same_reference(tmp_path: Path) -> None:
    # a fixed-w "run": the shipped policy file inside a run directory with its run.json
    run = tmp_path / "td3-safe"
    (run / "snapshots").mkdir(parents=True)
    fixed = run / "snapshots" / "policy_000200000.pt"
    fixed.write_bytes(WEIGHTS.read_bytes())
    (run / "run.json").write_text(json.dumps(
        {"config": {"env": {"baseline_preference": [0.8, 0.1, 0.1]}}}))
    assert training_steps(fixed) == 200_000 and training_preference(fixed) == [0.8, 0.1, 0.1]
    out = tmp_path / "report"
    assert main(["--sesn", str(WEIGHTS), "--fixed", str(fixed), "--out", str(out),
                 "--map", "empty", "--episodes", "2", "--grid-step", "0.5"]) == 0
    res = json.loads((out / "results.json").read_text())
    sesn, many = res["sets"].values()
    assert len(sesn["points"]) == len(simplex_grid(0.5)) == 6 and len(many["points"]) == 1
    ref = default_ref_point(300)  # the empty room's step limit
    np.testing.assert_allclose(res["ref_point"], ref)
    for s in (sesn, many):  # each set's quality is front_quality of its own points
        q = front_quality(np.array([p["vector_return"] for p in s["points"]]),
                          simplex_grid(0.5), ref)
        assert s["hypervolume"] == pytest.approx(q["hypervolume"])
        assert s["expected_utility"] == pytest.approx(q["expected_utility"])
        nadir = np.array(res["nadir_ref_point"])
        assert s["hypervolume_nadir"] == pytest.approx(hypervolume(np.array(
            [p["vector_return"] for p in s["points"]]), nadir))
        assert s["hypervolume_nadir"] > 0  # every point lies above the nadir
    assert many["steps"] == 200_000 and many["points"][0]["trained_w"] == [0.8, 0.1, 0.1]
    # which files and which filter code made it (no planner asked for: no planner code)
    assert sesn["sha256"] == many["sha256"] == [file_digest(WEIGHTS)]
    assert res["shield_code"] == source_digest(shield) and "waypoints_code" not in res
    text = (out / "README.md").read_text()
    assert "| SESN (one policy) | 1 |" in text and "| fixed w (1 policies) | 1 | 200,000 |" in text
    assert (out / "img" / "front.png").stat().st_size > 0
    # a second call reads the cache (same files, same budget) and writes the same results
    cached = sorted(p.name for p in (out / "cache").iterdir())
    # the fixed "run" is a byte copy of the SESN file: its one w and the grid keep two caches
    assert len(cached) == 2
    written = {p.name: p.stat().st_mtime_ns for p in (out / "cache").iterdir()}
    assert main(["--sesn", str(WEIGHTS), "--fixed", str(fixed), "--out", str(out),
                 "--map", "empty", "--episodes", "2", "--grid-step", "0.5"]) == 0
    assert json.loads((out / "results.json").read_text()) == res
    assert sorted(p.name for p in (out / "cache").iterdir()) == cached
    assert {p.name: p.stat().st_mtime_ns for p in (out / "cache").iterdir()} == written
    # --waypoints off keeps its own caches (the shipped file drives with the planner)
    assert main(["--sesn", str(WEIGHTS), "--fixed", str(fixed), "--out", str(out),
                 "--map", "empty", "--episodes", "2", "--grid-step", "0.5",
                 "--waypoints", "off"]) == 0
    assert len(list((out / "cache").iterdir())) == 2 * len(cached)
    assert "waypoint planner off" in (out / "README.md").read_text()
    assert "waypoint planner as each file says" in text


def test_missing_policy_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--sesn", str(tmp_path / "no.pt"), "--fixed", str(WEIGHTS), "--out",
                 str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"one_vs_many: {tmp_path / 'no.pt'}: no such policy file"
