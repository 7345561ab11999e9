"""The preference report: its checks on hand-made tables, and one small real run."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sesn.agents import DEFAULT_WEIGHTS
from sesn.training import preference_report as pr


def test_edge_points_run_from_corner_to_corner() -> None:
    pts = pr.edge_points("safety-efficiency")
    np.testing.assert_allclose(pts[0], [1, 0, 0])
    np.testing.assert_allclose(pts[-1], [0, 1, 0])
    np.testing.assert_allclose(pts.sum(axis=1), 1.0)


def test_monotone_and_edge_checks() -> None:
    assert pr.monotone([3, 2, 2, 1], -1) and not pr.monotone([3, 2, 2.5, 1], -1)
    assert not pr.monotone([1, float("nan"), 2], +1)
    # along safety -> efficiency: w_s falls, so clearance should fall, AT should fall
    rows = [{"clearance_people": c, "comfort_time": t, "at": a, "ac": 0.1, "jerk": 0.1}
            for c, t, a in zip([2.0, 1.8, 1.5, 1.2, 1.0], [0.1, 0.2, 0.3, 0.3, 0.5],
                               [90, 80, 70, 60, 65], strict=True)]
    got = pr.edge_checks("safety-efficiency", rows)
    assert got == {"clearance_people": True, "comfort_time": True, "at": False}


def test_steps_against_the_weight_are_set_against_their_noise() -> None:
    # safety -> efficiency: AT should fall; a rise of 5 s with a spread of 10 s over 100
    # episodes per point is 3.5 standard errors (beyond noise), the same rise with a spread of
    # 30 s is 1.2 (noise); a fall never counts, and rows without spreads are skipped
    def rows(spread):
        return [{"at": a, "at_std": spread, "n": 100, "sr": 1.0, "clearance_people": 1.0,
                 "comfort_time": 0.1} for a in (90.0, 80.0, 70.0, 60.0, 65.0)]
    got = pr.steps_against("safety-efficiency", rows(10.0))
    assert [i for i, _ in got["at"]] == [4]
    assert got["at"][0][1] == pytest.approx(5.0 / np.sqrt(2 * 100.0 / 100), rel=1e-6)
    assert got["clearance_people"] == [] and got["comfort_time"] == []
    assert pr.steps_against("safety-efficiency", rows(30.0))["at"] == []
    # AT is a mean over the successes: at SR 0.5 its standard error is sqrt(2) x larger
    half = [dict(r, sr=0.5) for r in rows(10.0)]
    assert pr.steps_against("safety-efficiency", half)["at"][0][1] == pytest.approx(
        got["at"][0][1] / np.sqrt(2.0), rel=1e-6)
    bare = [{k: v for k, v in r.items() if k != "at_std"} for r in rows(10.0)]
    assert pr.steps_against("safety-efficiency", bare)["at"] == []
    single = [dict(r, n=1) for r in rows(10.0)]  # one episode per point: no spread to measure
    assert pr.steps_against("safety-efficiency", single)["at"] == []


def _style(**over):
    base = {"sr": 0.9, "cr": 0.1, "at": 60.0, "ac": 0.2, "clearance_people": 1.0,
            "clearance_obstacles": 0.5, "comfort_time": 0.2, "speed": 0.8, "jerk": 0.2}
    return {**base, **over}


def test_targets_hold_and_fail_as_the_issue_states() -> None:
    good = {"safety-heavy": _style(clearance_people=1.4, comfort_time=0.1, cr=0.05, at=80.0),
            "efficiency-heavy": _style(at=60.0),
            "smoothness-heavy": _style(ac=0.1, jerk=0.1), "default": _style()}
    res = {"styles": {"difficult": good}, "edges": {},
           "grid": {"default": {"sr": 0.9}, "rows": [{"sr": 0.86}, {"sr": 0.93}]}}
    ck = pr.checks(res)
    assert all(c["holds"] for c in ck["styles"]["difficult"])
    assert ck["grid_sr_band"]["holds"]
    bad = dict(good, **{"safety-heavy": _style(clearance_people=1.1)})
    res["styles"]["difficult"] = bad
    res["grid"]["rows"].append({"sr": 0.8})
    ck = pr.checks(res)
    assert not ck["styles"]["difficult"][0]["holds"] and not ck["grid_sr_band"]["holds"]


def test_one_small_real_report(tmp_path, capsys) -> None:
    out = tmp_path / "pref"
    code = pr.main([str(DEFAULT_WEIGHTS), "--out", str(out), "--labels", "shipped",
                    "--episodes", "1", "--edge-episodes", "1", "--grid-episodes", "1",
                    "--grid-step", "0.5"])
    assert code == 0
    text = (out / "README.md").read_text()
    assert "### Styles on difficult" in text and "### Styles on test crowd" in text
    # the shipped file records the planner, and the report says it ran behind it
    assert "waypoint planner on (`--waypoints auto`)" in text
    results = json.loads((out / "results.json").read_text())["shipped"]
    assert len(results["grid"]["rows"]) == 6 and len(results["edges"]) == 3
    assert {"clearance_people", "jerk"} <= set(results["styles"]["difficult"]["default"])
    assert (out / "img" / "shipped-front.png").stat().st_size > 0
    assert (out / "img" / "shipped-safety-efficiency.png").stat().st_size > 0
    cached = (out / "shipped.json").stat().st_mtime
    assert pr.main([str(DEFAULT_WEIGHTS), "--out", str(out), "--labels", "shipped",
                    "--episodes", "1", "--edge-episodes", "1", "--grid-episodes", "1",
                    "--grid-step", "0.5"]) == 0
    assert (out / "shipped.json").stat().st_mtime == cached  # reused, not re-run
    from sesn.training.result_cache import file_digest

    saved = json.loads((out / "shipped.json").read_text())
    # keyed by the file's bytes and the seed too: a retrained policy at the same path re-runs
    assert saved["sha256"] == file_digest(DEFAULT_WEIGHTS) and saved["seed"] == 4242
    # more edge episodes: only the edges run again, the styles and the grid are reused
    capsys.readouterr()
    assert pr.main([str(DEFAULT_WEIGHTS), "--out", str(out), "--labels", "shipped",
                    "--episodes", "1", "--edge-episodes", "2", "--grid-episodes", "1",
                    "--grid-step", "0.5"]) == 0
    printed = capsys.readouterr().out
    assert "edge safety-efficiency done" in printed
    assert "safety-heavy: SR" not in printed and "grid done" not in printed
    # with two episodes per edge point the report sets each step against its noise too
    assert "by more than 2 standard errors" in (out / "README.md").read_text()
    assert "by more than 2 standard errors" not in text  # one episode: no spread to measure
    again = json.loads((out / "shipped.json").read_text())
    assert again["edge_episodes"] == 2 and again["edges"]["safety-efficiency"][0]["n"] == 2
    assert again["styles"] == saved["styles"] and again["grid"] == saved["grid"]


def test_the_styled_teacher_can_stand_in_for_a_policy() -> None:
    from sesn.world.scenario import load_scenario

    driver = pr.policy_driver(Path(pr.TEACHER))
    assert driver.privileged
    row = pr.style_row(driver, [load_scenario("simple")], pr.SAFE, 4, 0)
    assert row["n"] == 4 and row["sr"] >= 0.75
    # each style metric's spread over the episodes travels with its mean
    assert {"at_std", "ac_std", "comfort_time_std", "clearance_people_std"} <= set(row)
    assert all(row[k] >= 0.0 for k in ("at_std", "ac_std", "jerk_std"))
    assert pr.policy_digest(Path(pr.TEACHER)) != pr.policy_digest(DEFAULT_WEIGHTS)


def test_jobs_run_the_parts_side_by_side_with_the_same_results(tmp_path) -> None:
    """--jobs 2 computes styles, edges and grid in worker processes; every part's episodes and
    seeds are its own, so the cache holds what one process computes."""
    args = ["--labels", "shipped", "--episodes", "1", "--edge-episodes", "1",
            "--grid-episodes", "1", "--grid-step", "0.5"]
    assert pr.main([str(DEFAULT_WEIGHTS), "--out", str(tmp_path / "one"), *args]) == 0
    assert pr.main([str(DEFAULT_WEIGHTS), "--out", str(tmp_path / "two"), *args,
                    "--jobs", "2"]) == 0
    one = json.loads((tmp_path / "one" / "shipped.json").read_text())
    two = json.loads((tmp_path / "two" / "shipped.json").read_text())
    for section in pr.SECTIONS:
        assert json.dumps(two[section]) == json.dumps(one[section]), section
    with pytest.raises(SystemExit):
        pr.main([str(DEFAULT_WEIGHTS), "--out", str(tmp_path / "bad"), *args, "--jobs", "0"])


def test_a_file_without_the_planner_is_named_as_running_without_it(tmp_path) -> None:
    from sesn.agents.checkpoint import load_checkpoint, save_checkpoint

    data = load_checkpoint(DEFAULT_WEIGHTS)
    data.pop("waypoints")  # as a run's snapshots are: they record no planner
    bare = tmp_path / "snapshot.pt"
    save_checkpoint(bare, data)
    assert pr.runs_planner(DEFAULT_WEIGHTS, None) and not pr.runs_planner(bare, None)
    assert pr.runs_planner(bare, True) and not pr.runs_planner(DEFAULT_WEIGHTS, False)
    assert not pr.runs_planner(Path(pr.TEACHER), None)
