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
