"""Pictures: maps (obstacle kinds, zones, routes, start, goal, paths), episodes on a map,
learning curves with confidence bands, success bars and Pareto fronts (PNG via Agg)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

from sesn.metrics import EpisodeMetrics  # noqa: E402
from sesn.mo_metrics import pareto_indices  # noqa: E402
from sesn.world.geometry import box_corners  # noqa: E402
from sesn.world.scenario import Scenario  # noqa: E402

KIND_COLOURS = {
    "shelving_unit": "#8c564b",
    "stacked_goods": "#ff7f0e",
    "stationary_person": "#9467bd",
    "pillar": "#7f7f7f",
    "machine": "#1f77b4",
    "wall": "#222222",
}
"""Fill colour of each obstacle kind."""
KIND_LABELS = {
    "shelving_unit": "shelving unit", "stacked_goods": "stacked goods",
    "stationary_person": "stationary person", "pillar": "pillar", "machine": "machine",
    "wall": "wall",
}
"""Legend text of each obstacle kind."""


def draw_scenario(ax: Axes, scenario: Scenario, people_xy: np.ndarray | None = None) -> None:
    """Draw a scenario onto ax (metres, equal aspect), with people at people_xy if given."""
    x0, y0, x1, y1 = scenario.bounds
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, lw=2.0, ec="black"))
    for z in scenario.zones:
        ax.add_patch(Polygon(np.array(z.polygon), closed=True, fc="#ffd70044", ec="#c8a000",
                             ls="--", lw=1.0, label=f"speed zone (v_max {z.v_max:g} m/s)"))
    for o in scenario.obstacles:
        colour = KIND_COLOURS[o.kind]
        patch = (Circle((o.x, o.y), o.radius, fc=colour, ec="black", lw=0.5)
                 if o.shape == "circle" else
                 Polygon(box_corners(o.x, o.y, o.yaw, o.length / 2, o.width / 2), closed=True,
                         fc=colour, ec="black", lw=0.5))
        patch.set_label(KIND_LABELS[o.kind])
        ax.add_patch(patch)
    for i, p in enumerate(scenario.people):
        route = np.array(p.route + ((p.route[0],) if p.loop else ()))
        ax.plot(route[:, 0], route[:, 1], ls=":", lw=1.0,
                color="#d62728" if p.behaviour == "oblivious" else "#17becf",
                label=f"route ({p.behaviour} person)")
        ax.plot(*route[0], marker="o", ms=3, color="#17becf")
        if people_xy is not None:
            ax.add_patch(Circle(tuple(people_xy[i]), p.radius, fc="#17becf", ec="black"))
    sx, sy, syaw = scenario.start
    ax.plot(sx, sy, marker="s", ms=8, color="black", label="start")
    ax.arrow(sx, sy, 0.8 * math.cos(syaw), 0.8 * math.sin(syaw), width=0.05, color="black")
    for k, g in enumerate(scenario.goal_set()):
        ax.plot(*g, marker="*", ms=14, color="#e377c2", mec="black",
                label="goal" if k == 0 else None)
    ax.set_xlim(x0 - 0.5, x1 + 0.5)
    ax.set_ylim(y0 - 0.5, y1 + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def _legend(ax: Axes) -> None:
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles, strict=True))
    ax.legend(unique.values(), unique.keys(), loc="upper left", bbox_to_anchor=(1.02, 1.0),
              fontsize=8, frameon=False)


def plot_map(scenario: Scenario, out: str | Path,
             trajectories: Sequence[np.ndarray] = (), labels: Sequence[str] = (),
             people_xy: np.ndarray | None = None, title: str | None = None) -> Path:
    """Draw the scenario (and trajectories (K, 2) with labels) to a PNG file; returns its path."""
    x0, y0, x1, y1 = scenario.bounds
    height = 8.0
    width = height * (x1 - x0) / (y1 - y0) + 3.5
    fig, ax = plt.subplots(figsize=(width, height))
    draw_scenario(ax, scenario, people_xy)
    for k, traj in enumerate(trajectories):
        t = np.asarray(traj, dtype=np.float64).reshape(-1, 2)
        label = labels[k] if k < len(labels) else f"path {k + 1}"
        ax.plot(t[:, 0], t[:, 1], lw=1.5, label=label)
    ax.set_title(title or f"{scenario.name}: {len(scenario.obstacles)} static obstacles, "
                          f"{len(scenario.people)} walking people")
    _legend(ax)
    fig.tight_layout()
    return _save(fig, out)


OUTCOME_COLOURS = {"success": "#2ca02c", "collision": "#d62728", "timeout": "#ff7f0e",
                   "running": "#7f7f7f"}
"""Line colour of a trajectory by episode outcome."""


def plot_episodes(scenario: Scenario, episodes: Sequence[EpisodeMetrics], out: str | Path,
                  title: str | None = None) -> Path:
    """Draw episodes' trajectories on the map, coloured by outcome (x marks a failure's end)."""
    x0, y0, x1, y1 = scenario.bounds
    fig, ax = plt.subplots(figsize=(8.0 * (x1 - x0) / (y1 - y0) + 3.5, 8.0))
    draw_scenario(ax, scenario)
    for e in episodes:
        if e.trajectory is None or len(e.trajectory) == 0:
            continue
        t = np.asarray(e.trajectory)
        colour = OUTCOME_COLOURS.get(e.outcome, "#7f7f7f")
        ax.plot(t[:, 0], t[:, 1], lw=1.0, alpha=0.7, color=colour, label=f"path ({e.outcome})")
        if e.outcome != "success":
            ax.plot(*t[-1], marker="x", ms=7, color=colour)
    ax.set_title(title or f"{scenario.name}: {len(episodes)} episodes")
    _legend(ax)
    fig.tight_layout()
    return _save(fig, out)


def plot_learning_curves(curves: dict[str, tuple[np.ndarray, np.ndarray]], out: str | Path,
                         ylabel: str = "success rate", xlabel: str = "env steps",
                         title: str | None = None, student_t: bool = False) -> Path:
    """Mean and 95 % band (mean +- 1.96 standard errors over runs) of each method's curve;
    with ``student_t`` the band is the Student t interval (n - 1 degrees of freedom), the right
    one for a few seeds.

    ``curves`` maps a label to (x (T,), values (runs, T)); one run draws a plain line.
    """
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    for label, (x, values) in curves.items():
        v = np.atleast_2d(np.asarray(values, dtype=np.float64))
        mean = v.mean(axis=0)
        # few points (snapshots) get markers, so that a single one is visible
        (line,) = ax.plot(x, mean, label=f"{label} (n={v.shape[0]})",
                          marker="o" if np.size(x) <= 20 else None, ms=3)
        if v.shape[0] > 1:
            z = 1.96
            if student_t:
                from scipy.stats import t

                z = float(t.ppf(0.975, v.shape[0] - 1))
            half = z * v.std(axis=0, ddof=1) / np.sqrt(v.shape[0])
            ax.fill_between(x, mean - half, mean + half, color=line.get_color(), alpha=0.2)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(frameon=False)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, out)


def plot_success_bars(rates: dict[str, dict[str, float]], out: str | Path,
                      title: str | None = None) -> Path:
    """Grouped bars: rates[method][map] = success rate (fraction)."""
    methods = list(rates)
    maps = sorted({m for r in rates.values() for m in r})
    width = 0.8 / max(1, len(methods))
    fig, ax = plt.subplots(figsize=(1.6 + 1.5 * len(maps) * max(1, len(methods)) / 2, 4.0))
    for k, method in enumerate(methods):
        xs = np.arange(len(maps)) + (k - (len(methods) - 1) / 2) * width
        ys = [100.0 * rates[method].get(m, np.nan) for m in maps]
        bars = ax.bar(xs, ys, width, label=method)
        ax.bar_label(bars, fmt="%.0f", fontsize=8)
    ax.set_xticks(np.arange(len(maps)), maps)
    ax.set_ylabel("success rate [%]")
    ax.set_ylim(0, 110)
    ax.legend(frameon=False, fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, out)


def plot_pareto(points: np.ndarray, out: str | Path, labels: Sequence[str] = (),
                axes: tuple[int, int] = (0, 1),
                names: Sequence[str] = ("safety return", "efficiency return",
                                        "smoothness return"),
                title: str | None = None) -> Path:
    """Scatter of vector returns (K, 3) on two objectives, non-dominated points joined."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    a, b = axes
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    ax.scatter(p[:, a], p[:, b], s=18, color="#1f77b4", label="policies / preferences")
    for k, text in enumerate(labels[: len(p)]):
        ax.annotate(text, (p[k, a], p[k, b]), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    front = pareto_indices(p[:, [a, b]])
    f = p[front][np.argsort(p[front, a])]
    ax.plot(f[:, a], f[:, b], "-o", color="#d62728", ms=4, label="non-dominated")
    ax.set_xlabel(names[a])
    ax.set_ylabel(names[b])
    ax.grid(alpha=0.3)
    ax.legend(frameon=False, fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, out)


def _save(fig: plt.Figure, out: str | Path) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def render_frame(scenario: Scenario, pose: np.ndarray, people_xy: np.ndarray | None,
                 ranges: np.ndarray | None, goal: tuple[float, float] | np.ndarray,
                 footprint: tuple[float, float] = (0.5, 0.4), view: float = 8.0,
                 pixels: int = 480, max_range: float | None = None) -> np.ndarray:
    """An RGB frame (pixels, pixels, 3) uint8 of the robot's surroundings: map, people, the
    footprint, the LiDAR returns (beams shorter than ``max_range``, default the paper's 3.5 m)
    and the goal, in a view x view metre window about the robot."""
    from sesn.world.lidar import BEAM_ANGLES, LIDAR_RANGE

    max_range = LIDAR_RANGE if max_range is None else max_range

    fig, ax = plt.subplots(figsize=(pixels / 100, pixels / 100), dpi=100)
    draw_scenario(ax, scenario, people_xy)
    x, y, yaw = (float(v) for v in pose)
    if ranges is not None:
        ang = yaw + BEAM_ANGLES
        r = np.asarray(ranges, dtype=np.float64)
        hit = r < max_range - 1e-9  # beams that returned something
        ax.scatter(x + r[hit] * np.cos(ang[hit]), y + r[hit] * np.sin(ang[hit]), s=3,
                   color="#d62728", zorder=5)
    corners = box_corners(x, y, yaw, footprint[0] / 2, footprint[1] / 2)
    ax.add_patch(Polygon(corners, closed=True, fc="#1f77b4", ec="black", zorder=6))
    ax.arrow(x, y, 0.4 * math.cos(yaw), 0.4 * math.sin(yaw), width=0.03, color="white",
             zorder=7)
    ax.plot(*goal, marker="*", ms=14, color="#e377c2", mec="black", zorder=6)
    ax.set_xlim(x - view / 2, x + view / 2)
    ax.set_ylim(y - view / 2, y + view / 2)
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.set_xticks([])
    ax.set_yticks([])
    fig.subplots_adjust(0, 0, 1, 1)
    fig.canvas.draw()
    frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()  # type: ignore[attr-defined]
    plt.close(fig)
    return frame
