"""Plots write real PNG files; the Pareto filter they draw is checked by hand."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sesn.metrics import EpisodeMetrics
from sesn.mo_metrics import pareto_indices
from sesn.plots import (
    plot_episodes,
    plot_learning_curves,
    plot_map,
    plot_pareto,
    plot_success_bars,
)
from sesn.world.scenario import load_scenario

PNG = b"\x89PNG\r\n\x1a\n"


def _is_png(path: Path) -> bool:
    return path.read_bytes()[:8] == PNG and path.stat().st_size > 5_000


def test_pareto_front_by_hand() -> None:
    pts = np.array([[1.0, 5.0], [2.0, 4.0], [1.5, 3.0], [3.0, 1.0], [3.0, 0.5], [0.0, 0.0]])
    assert pareto_indices(pts).tolist() == [0, 1, 3]


def test_all_plots_write_pngs(tmp_path: Path) -> None:
    scn = load_scenario("simple")
    traj = np.array([[3.0, 1.5], [10.0, 20.0], [22.0, 38.5]])
    ep = EpisodeMetrics("success", 400, 40.0, 42.0, 0.1, np.zeros(3), scn.goal,
                        np.array([0.5, 0.4, 0.1]), "simple", trajectory=traj)
    bad = EpisodeMetrics("collision", 40, 4.0, 4.0, 0.1, np.zeros(3), scn.goal,
                         np.array([0.5, 0.4, 0.1]), "simple", trajectory=traj[:2])
    x = np.arange(10)
    files = [
        plot_map(scn, tmp_path / "map.png", [traj], ["a path"]),
        plot_episodes(scn, [ep, bad], tmp_path / "episodes.png"),
        plot_learning_curves({"SESN": (x, np.random.default_rng(0).random((3, 10))),
                              "TD3": (x, np.linspace(0, 1, 10))}, tmp_path / "curves.png"),
        plot_success_bars({"SESN": {"simple": 0.9, "difficult": 0.85},
                           "TD3": {"simple": 0.6, "difficult": 0.44}}, tmp_path / "bars.png"),
        plot_pareto(np.random.default_rng(1).normal(size=(8, 3)), tmp_path / "pareto.png",
                    labels=[f"w{i}" for i in range(8)]),
    ]
    assert all(_is_png(f) for f in files)
