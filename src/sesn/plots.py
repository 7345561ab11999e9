"""Pictures of scenarios: obstacles by kind, speed zones, people's routes, start, goal, paths."""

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
                color="#d62728" if p.behaviour == "oblivious" else "#2ca02c",
                label=f"route ({p.behaviour} person)")
        ax.plot(*route[0], marker="o", ms=3, color="#2ca02c")
        if people_xy is not None:
            ax.add_patch(Circle(tuple(people_xy[i]), p.radius, fc="#2ca02c", ec="black"))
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
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
