"""``sesn report`` on a real tiny sweep (2 methods x 2 seeds, 2000 env steps, both shipped maps,
run here with sesn.sweep.runner.Runner): every table and figure is there, the confidence
intervals are the Student-t ones, a missing result is a "-" and not a crash, and a non-sweep is
exit 2."""

from __future__ import annotations

import json
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from sesn.cli import main
from sesn.report import PAPER_LABEL, Estimate, format_estimate, mean_ci
from sesn.sweep.spec import CORNERS, PAPER_PREFERENCES, SweepSpec, config_digest

METHODS = ("sesn", "td3")
LABELS = {"sesn": "SESN", "td3": "TD3"}
MAPS = ("simple", "difficult")
T_975 = {1: 12.706204736174704, 2: 4.302652729911275}
"""Student t quantiles t(0.975, dof), from a table."""
IMAGE = re.compile(r"!\[[^\]]*\]\(([^)]+)\)")
METRICS = (("ac", 2, 1.0, ""), ("ap", 2, 1.0, ""), ("at", 2, 1.0, ""),
           ("sr", 0, 100.0, " %"), ("cr", 0, 100.0, " %"), ("tr", 0, 100.0, " %"))
"""Table 2 / 3's columns: metric, digits, scale, unit."""


def tiny_config(path: Path) -> Path:
    """fast.yaml with a short warm-up, two worlds and frequent snapshots and log rows."""
    from sesn.training.config import resolve_config_path

    cfg = yaml.safe_load(resolve_config_path("fast").read_text())
    cfg["env"]["num_envs"] = 2
    cfg["run"].update(random_steps=500, learning_starts=500, snapshot_every_steps=1000,
                      log_every_steps=500, buffer_capacity=5000, checkpoint_minutes=10.0)
    path.write_text(yaml.safe_dump(cfg))
    return path


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from sesn.sweep.runner import Runner
    from sesn.training.config import config_to_dict, load_config

    root = tmp_path_factory.mktemp("report")
    cfg = tiny_config(root / "tiny.yaml")
    spec = SweepSpec(methods=METHODS, seeds=(0, 1), config=str(cfg),
                     config_sha256=config_digest(config_to_dict(load_config(cfg))),
                     total_env_steps=2000, maps=MAPS, episodes=3, grid_step=0.5,
                     grid_map="difficult", grid_episodes=2, validation_episodes=2)
    # Most of the cost is fixed (each process's imports, Ray): an evaluation's episodes run side
    # by side, so fewer would not be cheaper; 2000 steps give two snapshots to select from.
    out = root / "sweep"
    assert Runner(spec, out, num_cpus=2, progress=False, say=lambda _: None).run() == 0
    return out


@pytest.fixture(scope="module")
def report(sweep_dir: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report_out")
    assert main(["report", str(sweep_dir), "--out", str(out)]) == 0
    return out


def damaged_copy(sweep_dir: Path, dest: Path) -> Path:
    """A copy of the sweep without its (large, unread) checkpoints."""
    shutil.copytree(sweep_dir, dest, ignore=shutil.ignore_patterns("*.pt", "*.npz", "tb"))
    return dest


def section(text: str, title: str) -> str:
    """The Markdown from the heading starting with ``title`` to the next heading of level 2."""
    start = text.index(title)
    end = text.find("\n## ", start + 1)
    return text[start:] if end < 0 else text[start:end]


# ---------------------------------------------------------------------------- statistics


def test_mean_ci_is_the_student_t_interval_computed_by_hand():
    # [1, 2, 3]: mean 2, s = 1, half = t(0.975, 2) * 1 / sqrt(3)
    e = mean_ci([1.0, 2.0, 3.0])
    assert e.mean == pytest.approx(2.0) and e.n == 3
    assert e.half == pytest.approx(4.302652729911275 / math.sqrt(3))
    # [0.2, 0.6]: mean 0.4, s = sqrt(0.08), half = t(0.975, 1) * s / sqrt(2) = 12.706 * 0.2
    e = mean_ci([0.2, 0.6, None, float("nan")])  # a missing seed or a value-less one drops
    assert e == Estimate(pytest.approx(0.4), pytest.approx(12.706204736174704 * 0.2), 2)
    assert mean_ci([5.0]) == Estimate(5.0, None, 1)
    assert mean_ci([None]) == Estimate(None, None, 0)


def test_format_estimate():
    assert format_estimate(mean_ci([1.0, 2.0, 3.0]), 2, seeds=3) == "2.00 ± 2.48"
    assert format_estimate(mean_ci([0.9, 1.0]), 0, seeds=3, scale=100, unit=" %") \
        == "95 ± 64 % (n=2)"
    assert format_estimate(mean_ci([0.5]), 2, seeds=1) == "0.50"
    assert format_estimate(mean_ci([]), 2, seeds=2) == "-"


# ---------------------------------------------------------------------------- the report


@pytest.mark.slow
def test_report_has_every_table_row(report: Path):
    text = (report / "README.md").read_text()
    assert "sesn sweep --methods sesn,td3 --seeds 0,1" in text
    assert "Machine that wrote this report" in text and "Sweep wall time:" in text
    table2 = section(text, "## Table 2")
    for scenario in MAPS:
        for method in METHODS:
            assert f"| {scenario} | {LABELS[method]} | ours (2 seeds; SR per seed " in table2
    assert f"| difficult | SESN | {PAPER_LABEL} | 0.58 (0.05) | 43.34 (0.52) | 55.04 (1.78) " \
           "| 93 % | 7 % | 0 % |" in table2
    assert f"| simple | TD3 | {PAPER_LABEL} | 0.60 (0.16) |" in table2
    table3 = section(text, "## Table 3")
    for scenario in MAPS:
        for w in (*PAPER_PREFERENCES, *CORNERS):
            ws = "[" + ", ".join(f"{x:.2f}" for x in w) + "]"
            assert f"| {scenario} | SESN | {ws} | ours (2 seeds; SR per seed " in table3
    assert "| TD3 |" not in table3  # TD3 does not see w
    assert f"| difficult | SESN | [0.45, 0.45, 0.10] | {PAPER_LABEL} | 0.57 (0.05)" in table3
    assert "not part of this sweep" in text.lower()
    assert "None: every planned job is done" in section(text, "## Missing results")


@pytest.mark.slow
def test_pareto_numbers_are_the_mean_and_interval_over_the_seeds_grids(report: Path,
                                                                     sweep_dir: Path):
    text = section((report / "README.md").read_text(), "## Pareto front")
    grids = [json.loads((sweep_dir / f"evals/sesn-seed{s}/grid__difficult.json").read_text())
             for s in (0, 1)]
    for s, g in enumerate(grids):
        assert f"| {s} | {g['hypervolume']:.6e} | {g['expected_utility']:.2f} |" in text
    eu = np.array([g["expected_utility"] for g in grids])
    half = T_975[1] * eu.std(ddof=1) / math.sqrt(2)
    assert f"| mean | {np.mean([g['hypervolume'] for g in grids]):.6e} ± " in text
    assert f"| {eu.mean():.2f} ± {half:.2f} |" in text


def by_hand(values: list[float | None], digits: int, scale: float = 1.0, unit: str = "") -> str:
    """One of our cells over the two seeds: mean ± t(0.975, n-1) s / sqrt(n) of the values."""
    x = np.array([v for v in values if v is not None], dtype=np.float64)
    if len(x) == 0:
        return "-"
    text = f"{scale * x.mean():.{digits}f}"
    if len(x) > 1:
        text += f" ± {scale * T_975[len(x) - 1] * x.std(ddof=1) / math.sqrt(len(x)):.{digits}f}"
    return text + unit + ("" if len(x) == 2 else f" (n={len(x)})")


@pytest.mark.slow
def test_table_cells_are_means_over_the_seeds_evaluations(report: Path, sweep_dir: Path):
    text = (report / "README.md").read_text()
    default = (0.55, 0.35, 0.10)
    cases = [("## Table 2", scenario, method, default) for scenario in MAPS for method in METHODS]
    cases += [("## Table 3", scenario, "sesn", w) for scenario in MAPS
              for w in (*PAPER_PREFERENCES, *CORNERS)]
    intervals = 0
    for table, scenario, method, w in cases:
        tag = "w" + "-".join(f"{x:.2f}" for x in w)
        rows = [json.loads((sweep_dir / f"evals/{method}-seed{s}/{scenario}__{tag}.json")
                           .read_text()) for s in (0, 1)]
        expected = [by_hand([r[k] for r in rows], digits, scale, unit)
                    for k, digits, scale, unit in METRICS]
        ws = "" if table == "## Table 2" else "[" + ", ".join(f"{x:.2f}" for x in w) + "] | "
        start = f"| {scenario} | {LABELS[method]} | {ws}ours"
        line = next(x for x in section(text, table).splitlines() if x.startswith(start))
        assert [c.strip() for c in line.strip("|").split("|")][-6:] == expected, line
        per_seed = ", ".join(f"{100 * r['sr']:.0f}" for r in rows)
        assert f"SR per seed {per_seed} %)" in line, line
        intervals += sum("±" in c for c in expected)
    assert intervals > 0  # the seeds differ somewhere, so the t quantile is checked here too


@pytest.mark.slow
def test_every_figure_is_a_png_that_the_markdown_links(report: Path):
    text = (report / "README.md").read_text()
    linked = IMAGE.findall(text)
    for name in linked:
        assert not Path(name).is_absolute()
        data = (report / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000, name
    expected = {"fig4_reward.png", "fig4_validation_sr_env_steps.png",
                "fig4_validation_sr_wall_time.png", "fig4_training_sr100.png",
                "fig6_success_rates.png", "fig7_trajectories_difficult.png",
                "pareto_sesn_safety-efficiency.png", "pareto_sesn_safety-smoothness.png",
                "pareto_sesn_efficiency-smoothness.png"}
    assert expected <= set(linked)
    assert {p.name for p in report.glob("*.png")} == set(linked)


@pytest.mark.slow
def test_missing_results_are_dashes_and_listed(sweep_dir: Path, tmp_path: Path, capsys):
    copy = damaged_copy(sweep_dir, tmp_path / "sweep")
    index = json.loads((copy / "sweep.json").read_text())
    # td3 on the simple map: seed 0's file is gone, seed 1's job never ran
    (copy / "evals/td3-seed0/simple__w0.55-0.35-0.10.json").unlink()
    del index["jobs"]["evaluate/td3-seed1/simple/w0.55-0.35-0.10"]
    # one grid failed
    index["jobs"]["grid/sesn-seed1/difficult"].update(
        status="failed", result={"status": "failed", "error": "RuntimeError: boom"})
    (copy / "sweep.json").write_text(json.dumps(index))
    assert main(["report", str(copy)]) == 0  # --out defaults to DIR/report
    text = (copy / "report" / "README.md").read_text()
    assert "| simple | TD3 | ours (0 seeds; SR per seed -, - %) | - | - | - | - | - | - |" in text
    assert "| difficult | TD3 | ours (2 seeds; SR per seed " in text
    pareto = section(text, "## Pareto front")
    assert "| 1 | - | - | - | - |" in pareto and "(n=1)" in pareto
    gaps = section(text, "## Missing results")
    assert "evaluate/td3-seed0/simple/w0.55-0.35-0.10`: done, but" in gaps
    assert "grid/sesn-seed1/difficult`: failed: RuntimeError: boom" in gaps
    assert "1 planned job not run yet (1 evaluate)" in gaps
    assert capsys.readouterr().out.strip() == str(copy / "report" / "README.md")


@pytest.mark.parametrize("content", [None, '{"format": "something-else"}', "[1, 2]", "{bad"])
def test_a_directory_that_is_not_a_sweep_is_exit_2_with_one_line(tmp_path, capsys, content):
    if content is not None:
        (tmp_path / "sweep.json").write_text(content)
    assert main(["report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("sesn report: ") and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "report").exists()
