"""Passage probe: through which opening widths a policy drives, and from where.

One world per width: a 12 x 12 m hall split at y = 6 by a wall with one opening of that width,
centred at x = 6; no clutter, no people. Each episode starts 2 m before the wall, facing it, at a
lateral offset from the opening's axis; the goal is 2.7 m beyond the wall on the axis. From an
offset start the straight line to the goal meets the wall, so the policy has to find the
opening with its LiDAR. It isolates the skill that the doorway, gap and shelving layouts need
(docs/learning.md, What was tried 8 and 11) in a few seconds of simulation, where a validation
suite takes minutes; it is a diagnostic, never a selection criterion.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from sesn.evaluation import ActFn, Task, run_tasks
from sesn.world.layouts import MIN_PASSAGE
from sesn.world.scenario import Scenario, scenario_from_dict

HALL = 12.0
"""Side of the square hall, metres."""
WALL_Y = 6.0
"""Where the dividing wall runs (along x), metres."""
WALL_T = 0.2
"""Thickness of the dividing wall, metres."""
START_BEFORE = 2.0
"""Distance of the start before the wall's near face, metres."""
GOAL_BEYOND = 2.7
"""Distance of the goal beyond the wall's far face, metres."""
STEP_LIMIT = 400
"""Step limit of a probe episode (40 s for a path of about 5-8 m)."""
PROBE_WIDTHS = (1.0, 1.2, 1.4, 1.6, 2.0)
"""Default opening widths, metres (the doorway layouts draw 1.0-1.6 m)."""
PROBE_OFFSETS = (0.0, -1.0, 1.0, -2.0, 2.0, -3.0, 3.0)
"""Default lateral start offsets from the opening's axis, metres."""
MAX_OFFSET = HALL / 2 - 1.0
"""Largest |offset| that keeps the start 1 m from the side walls, metres."""


def check_widths(widths: Sequence[float]) -> list[float]:
    """The widths as floats; a width the footprint cannot pass or the hall cannot hold fails."""
    out = []
    for w in widths:
        w = float(w)
        if not math.isfinite(w) or w < MIN_PASSAGE or w > HALL - 2.0:
            raise ValueError(f"probe width {w:g} m is outside {MIN_PASSAGE:.2f}..{HALL - 2.0:g} m "
                             f"(the footprint's narrowest passage .. the hall less 2 m)")
        out.append(w)
    if not out:
        raise ValueError("the probe needs at least one width")
    return out


def check_offsets(offsets: Sequence[float]) -> list[float]:
    """The offsets as floats; one that would start the robot in a side wall fails."""
    out = []
    for dx in offsets:
        dx = float(dx)
        if not math.isfinite(dx) or abs(dx) > MAX_OFFSET:
            raise ValueError(f"probe offset {dx:g} m is outside -{MAX_OFFSET:g}..{MAX_OFFSET:g} m")
        out.append(dx)
    if not out:
        raise ValueError("the probe needs at least one offset")
    return out


def passage_world(width: float) -> Scenario:
    """The probe's hall with one opening of ``width`` metres (see the module docstring)."""
    (width,) = check_widths([width])
    a, b = HALL / 2 - width / 2, HALL / 2 + width / 2

    def wall(x0: float, x1: float) -> dict[str, Any]:
        return {"start": [x0, WALL_Y], "end": [x1, WALL_Y], "thickness": WALL_T}

    data = {
        "name": f"passage-{width:.2f}",
        "description": f"Passage probe: a {width:.2f} m opening in a wall across a "
                       f"{HALL:g} x {HALL:g} m hall.",
        "bounds": [0.0, 0.0, HALL, HALL],
        "robot": {"start": [HALL / 2, WALL_Y - WALL_T / 2 - START_BEFORE, math.pi / 2],
                  "goal": [HALL / 2, WALL_Y + WALL_T / 2 + GOAL_BEYOND],
                  "step_limit": STEP_LIMIT},
        "walls": [wall(0.0, a), wall(b, HALL)],
    }
    return scenario_from_dict(data, where=f"passage probe (width {width:g} m)")


def passage_probe(act: ActFn, widths: Sequence[float] = PROBE_WIDTHS,
                  offsets: Sequence[float] = PROBE_OFFSETS,
                  preference: Sequence[float] = (0.55, 0.35, 0.1), seed: int = 0,
                  num_envs: int = 8, world_options: Any = None) -> list[dict[str, Any]]:
    """One row per width: {width, episodes, sr, cr, timeouts, outcomes} where ``outcomes`` is
    a string of one letter per offset (s success, c collision, t timeout), in offset order."""
    widths, offsets = check_widths(widths), check_offsets(offsets)
    w = tuple(float(x) for x in preference)
    rows = []
    for width in widths:
        scn = passage_world(width)
        y0 = scn.start[1]
        tasks = [Task(start=(HALL / 2 + dx, y0, math.pi / 2), preference=w)  # type: ignore
                 for dx in offsets]
        eps = run_tasks(act, tasks, scn, min(num_envs, len(tasks)), seed,
                        world_options=world_options)
        letters = "".join(e.outcome[0] for e in eps)
        rows.append({"width": width, "episodes": len(eps),
                     "sr": float(np.mean([e.outcome == "success" for e in eps])),
                     "cr": float(np.mean([e.outcome == "collision" for e in eps])),
                     "timeouts": int(sum(e.outcome == "timeout" for e in eps)),
                     "outcomes": letters})
    return rows
