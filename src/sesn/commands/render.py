"""``sesn render SCENARIO --out map.png [--trajectory FILE ...]``: draw a map (and paths)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def load_trajectory(path: Path) -> np.ndarray:
    """A path (K, 2) from .npy, or text (.csv / .txt: two columns x, y, comma or space)."""
    if path.suffix == ".npy":
        arr = np.load(path)
    else:
        text = path.read_text().replace(",", " ")
        arr = np.loadtxt(text.splitlines(), ndmin=2)
    arr = np.asarray(arr, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] < 2 or len(arr) < 1:
        raise ValueError(f"{path}: a trajectory needs rows of x, y; got shape {arr.shape}")
    return arr[:, :2]


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scenario", help="shipped name (training, simple, difficult, empty) "
                                         "or a scenario YAML file")
    parser.add_argument("--out", type=Path, default=Path("map.png"), help="PNG to write")
    parser.add_argument("--trajectory", type=Path, action="append", default=[],
                        help="path file (.npy or x,y text) to draw; repeatable")
    parser.add_argument("--label", action="append", default=[],
                        help="legend label of the corresponding --trajectory")
    parser.add_argument("--title", default=None, help="figure title")


def run(args: argparse.Namespace) -> int:
    from sesn.plots import plot_map
    from sesn.world.scenario import ScenarioError, load_scenario

    try:
        scenario = load_scenario(args.scenario)
        trajectories = [load_trajectory(p) for p in args.trajectory]
    except (ScenarioError, ValueError, OSError) as exc:
        print(f"sesn render: {exc}", file=sys.stderr)
        return 2
    out = plot_map(scenario, args.out, trajectories, args.label, title=args.title)
    print(out)
    return 0
