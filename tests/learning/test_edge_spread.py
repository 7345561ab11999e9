"""The edges across layouts: the per-step spread on hand-made numbers, the twin maps' seeds,
and one small real run with a corrupt part."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from sesn.agents import DEFAULT_WEIGHTS
from sesn.training import edge_spread as es
from sesn.world.layouts import LAYOUT_KINDS
from sesn.world.suites import GENERATED_SUITES, GUARD_MAPS, GUARD_SEED, MAPS_PER_KIND, suite_seed


def test_a_step_counts_its_maps_with_and_against_the_weight_and_the_paired_z() -> None:
    # map 3 has no value before (no success there): left out; gains +1, -1, +1
    got = es.step_spread([1.0, 2.0, 3.0, math.nan], [2.0, 1.0, 4.0, 5.0], +1)
    assert (got["maps"], got["with"], got["against"], got["equal"]) == (3, 2, 1, 0)
    assert got["before"] == pytest.approx(2.0) and got["after"] == pytest.approx(7.0 / 3.0)
    # mean gain 1/3, its standard deviation (ddof 1) sqrt(4/3), over sqrt(3) maps: z 0.5
    assert got["z"] == pytest.approx(0.5)
    down = es.step_spread([1.0, 2.0, 3.0, math.nan], [2.0, 1.0, 4.0, 5.0], -1)
    assert (down["with"], down["against"]) == (1, 2) and down["z"] == pytest.approx(-0.5)
    flat = es.step_spread([1.0, 2.0], [1.0, 2.0], +1)
    assert (flat["equal"], flat["z"]) == (2, 0.0)
    assert es.step_spread([1.0], [2.0], +1)["z"] is None  # one map: no spread over maps


def test_a_rows_episode_variance_is_over_the_episodes_it_averages() -> None:
    row = {"n": 11, "sr": 0.5454545, "ac": 0.1, "ac_std": 0.02, "jerk": 0.03,
           "jerk_std": 0.01}
    # AC over its 6 successes: 0.02^2 / 5; jerk over all 11 episodes: 0.01^2 / 10
    assert es.episode_variance(row, "ac") == pytest.approx(0.02 ** 2 / 5)
    assert es.episode_variance(row, "jerk") == pytest.approx(0.01 ** 2 / 10)
    assert math.isnan(es.episode_variance({**row, "sr": 0.09}, "ac"))  # one success
    assert math.isnan(es.episode_variance({"n": 11, "sr": 1.0}, "speed"))  # no spread stored


def test_the_spread_over_maps_splits_into_the_layouts_and_the_episodes() -> None:
    before, after = [1.0, 2.0, 3.0, 4.0], [1.5, 1.5, 4.5, 3.5]  # gains +0.5, -0.5, +1.5, -0.5
    # observed variance of the gains (ddof 1): 0.9167; the episodes' alone: 0.1 + 0.1
    got = es.step_spread(before, after, +1, [0.1] * 4, [0.1] * 4)
    assert got["gain"] == pytest.approx(0.25)
    assert got["episode_sd"] == pytest.approx(math.sqrt(0.2))
    assert got["layout_sd"] == pytest.approx(math.sqrt(11.0 / 12.0 - 0.2))
    # on one map at 4x the episodes: sd sqrt(0.7167 + 0.2 / 4); Phi(0.25 / that)
    p = es.one_map_chance(got, 0.25)
    assert p == pytest.approx(0.5 * (1 + math.erf(0.25 / math.sqrt(2 * (0.71667 + 0.05)))),
                              abs=1e-4)
    assert p < es.one_map_chance(got, 0.0) < 1.0  # unlimited episodes: the layouts alone
    # episodes that explain all of the spread: no layout part, and more episodes decide it
    noisy = es.step_spread(before, after, +1, [1.0] * 4, [1.0] * 4)
    assert noisy["layout_sd"] == 0.0 and es.one_map_chance(noisy, 0.0) == 1.0
    assert es.step_spread(before, after, +1)["layout_sd"] is None  # no episode spread given
    assert es.one_map_chance(es.step_spread(before, after, +1), 1.0) is None
    edge = [{"metrics": {"ac": {"one_map_chance": 0.5}, "at": {"one_map_chance": 0.8}}},
            {"metrics": {"ac": {"one_map_chance": 0.9}}}]
    assert es.edge_chance(edge, "one_map_chance") == pytest.approx(0.36)
    edge[1]["metrics"]["ac"]["one_map_chance"] = None
    assert es.edge_chance(edge, "one_map_chance") is None


def test_twin_maps_follow_the_recipe_with_seeds_outside_every_suite() -> None:
    used = {suite_seed(s, kind, k) for s in GENERATED_SUITES for kind in LAYOUT_KINDS
            for k in range(MAPS_PER_KIND)} | {GUARD_SEED + k for k in range(GUARD_MAPS)}
    assert not used & {es.TWIN_SEED + k for k in range(1000)}
    a, b = es.twin_maps(2), es.twin_maps(2)
    assert [m.to_dict() for m in a] == [m.to_dict() for m in b]  # the same maps every call
    assert a[0].to_dict() != a[1].to_dict()
    assert all(m.bounds == (0.0, 0.0, 25.0, 40.0) and m.people for m in a)


def test_a_small_real_run_writes_the_tables_and_scores_a_corrupt_part_again(
        tmp_path: Path) -> None:
    out = tmp_path / "spread"
    argv = [str(DEFAULT_WEIGHTS), "--labels", "shipped", "--out", str(out), "--maps", "2",
            "--episodes", "1", "--edges", "efficiency-smoothness", "--waypoints", "on"]
    assert es.main(argv) == 0
    first = json.loads((out / "results.json").read_text())
    steps = first["policies"]["shipped"]["edges"]["efficiency-smoothness"]
    assert len(steps) == 4 and set(first["policies"]["shipped"]["edges"]) == {
        "efficiency-smoothness"}
    for s in steps:
        assert set(s["metrics"]) == {"at", "ac", "jerk"}
        for v in s["metrics"].values():
            assert v["with"] + v["against"] + v["equal"] == v["maps"] <= 2
    readme = (out / "README.md").read_text()
    assert "| step | metric | mean over maps |" in readme
    assert "Edges monotone in every metric on the mean over maps: " in readme
    parts = sorted((out / "shipped").glob("w-*.json"))
    assert len(parts) == 5
    stamps = {p: p.stat().st_mtime_ns for p in parts}
    parts[2].write_text("{")  # torn by a kill: scored again, the others reused
    assert es.main(argv) == 0
    assert json.loads(parts[2].read_text())["rows"]
    assert all(p.stat().st_mtime_ns == stamps[p] for p in parts if p != parts[2])
    assert json.loads((out / "results.json").read_text()) == first  # the same episodes
    for v in steps[0]["metrics"].values():  # 1 episode per point: no episode spread
        assert v["episode_sd"] is None and v["one_map_chance"] is None

    # the policy file gone: --stored rewrites the same report from the parts alone
    gone = [str(tmp_path / "gone.pt"), *argv[1:], "--stored"]
    (out / "results.json").unlink()
    assert es.main(gone) == 0
    assert json.loads((out / "results.json").read_text()) == first
    assert all(p.stat().st_mtime_ns == stamps[p] for p in parts if p != parts[2])


def test_stored_parts_of_other_settings_or_missing_give_one_line(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "spread"
    argv = [str(DEFAULT_WEIGHTS), "--labels", "shipped", "--out", str(out), "--maps", "2",
            "--episodes", "1", "--edges", "efficiency-smoothness", "--waypoints", "on"]
    assert es.main(argv) == 0
    capsys.readouterr()
    assert es.main([*argv[:8], "2", *argv[9:], "--stored"]) == 2  # 2 episodes asked
    assert "stored with other episodes" in capsys.readouterr().err
    next(iter(sorted((out / "shipped").glob("w-*.json")))).unlink()
    assert es.main([*argv, "--stored"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no stored part to use" in err[0]


@pytest.mark.parametrize("extra, message", [
    (["--edges", "safety-comfort"], "unknown edge 'safety-comfort'"),
    (["--maps", "1"], "--maps must be at least 2"),
    (["--episodes", "0"], "--episodes must be at least 1"),
    (["--labels", "a,b"], "2 labels for 1 policies"),
])
def test_bad_arguments_give_one_line_and_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture,
                                                extra: list[str], message: str) -> None:
    assert es.main([str(DEFAULT_WEIGHTS), "--out", str(tmp_path / "o"), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("edge_spread: ") and message in err[0]
    assert not (tmp_path / "o").exists()  # nothing written


def test_a_missing_policy_file_gives_one_line(tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    assert es.main([str(tmp_path / "none.pt"), "--out", str(tmp_path / "o")]) == 2
    assert "none.pt: no such policy file" in capsys.readouterr().err
