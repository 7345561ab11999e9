"""`sesn bench learner`, `eval` and `shield` run and report every row (speed itself is never
asserted here)."""

from __future__ import annotations

from sesn.cli import main
from sesn.training.benchmark import trunk_flops, update_flops
from sesn.training.config import load_config


def test_flop_count_grows_with_batch_and_vector_outputs() -> None:
    cfg = load_config("factory")
    assert update_flops(cfg, 512) == 2 * update_flops(cfg, 256)
    scalar = trunk_flops(cfg, critic=True)
    cfg.td3.critic = "vector"
    assert trunk_flops(cfg, critic=True) > scalar


def test_bench_learner_prints_a_row_per_batch_and_precision(capsys) -> None:
    assert main(["bench", "learner", "--config", "fast", "--seconds", "0.2",
                 "--batches", "32", "64", "--device", "cpu"]) == 0
    out = capsys.readouterr().out
    assert "sgemm peak" in out
    rows = [line for line in out.splitlines() if line.strip().startswith(("32 ", "64 "))]
    assert len(rows) == 4, out


def test_bench_eval_prints_one_row_per_thread_count_and_process_count(capsys) -> None:
    import os

    assert main(["bench", "eval", "--episodes", "1", "--scenario", "empty"]) == 0
    out = capsys.readouterr().out
    rows = [line.split() for line in out.splitlines()[2:]]
    assert {(r[0], r[1]) for r in rows} == {(str(t), str(p)) for t in {1, os.cpu_count() or 1}
                                           for p in (1, 2)}
    assert float(rows[0][3]) == 1.0  # the baseline row is the ratios' reference


def test_bench_shield_prints_each_part_and_the_share_replaced(capsys) -> None:
    assert main(["bench", "shield", "--scenario", "simple", "--worlds", "4", "--steps", "30",
                 "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    parts = {line.rsplit(None, 2)[0].strip(): line.split()[-1] for line in out.splitlines()
             if line.strip().startswith(("env step", "actor forward", "filter (", "waypoint"))}
    assert set(parts) == {"env step", "actor forward", "filter (circle)", "filter (box)",
                          "waypoint planner"}, out
    assert float(parts["actor forward"]) == 1.0  # the ratios' reference
    assert "actions the filter replaced: circle" in out
