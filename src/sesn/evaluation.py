"""Roll a policy out in the vectorised environment: evaluation tables and curriculum tests.

``run_tasks`` runs one episode per task (goal, start, preference) with a deterministic policy,
spreading the tasks over the worlds of one ``VectorFactoryNav``. A world's next task is queued
with ``set_task`` right after its previous one started, so it is in force at the automatic reset
that ends the previous episode; worlds whose queue is empty keep stepping and their extra
episodes are dropped, so every task contributes exactly one episode, independent of the others'
lengths (no bias towards short episodes).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from sesn.metrics import STYLE_KEYS, EpisodeMetrics, aggregate

ROW_KEYS = ("sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std",
            *STYLE_KEYS, *(f"{k}_std" for k in STYLE_KEYS))
"""The figures of one evaluation row (sesn.metrics.aggregate): the paper's and the style's."""

ActFn = Callable[[np.ndarray], np.ndarray]
PrivilegedActFn = Callable[[np.ndarray, Any], np.ndarray]
"""act(obs, venv): a driver that reads the worlds themselves (``privileged=True``)."""
"""(N, OBS_DIM) observations -> (N, 2) actions in [-1, 1]."""


@dataclass
class Task:
    """One evaluation episode's set-up (None = the scenario's default)."""

    goal: tuple[float, float] | None = None
    """Goal (x, y)."""
    start: tuple[float, float, float] | None = None
    """Start pose (x, y, yaw)."""
    preference: tuple[float, float, float] | None = None
    """Preference w in force for the whole episode."""


def make_vector_env(scenario: Any, num_envs: int, seed: int, **kwargs: Any) -> Any:
    """A VectorFactoryNav (imported lazily so this module loads without the simulator)."""
    from sesn.env import VectorFactoryNav

    return VectorFactoryNav(num_envs, scenario=scenario, seed=seed, **kwargs)


def _apply(venv: Any, i: int, task: Task) -> None:
    venv.set_task(i, goal=task.goal, start=task.start, preference=task.preference)


def run_tasks(
    act: ActFn | PrivilegedActFn,
    tasks: Sequence[Task],
    scenario: Any = "difficult",
    num_envs: int = 8,
    seed: int = 0,
    venv: Any | None = None,
    world_options: Any = None,
    privileged: bool = False,
    waypoints: Any = None,
) -> list[EpisodeMetrics]:
    """One episode per task; returns their metrics in the order of ``tasks``.

    ``world_options`` (``sesn.world.sim.WorldOptions``) are the new env's: pass a policy's
    ``Policy.world_options`` so that it sees the LiDAR it was trained with. ``privileged``:
    ``act`` is called as act(obs, venv), for drivers that read the worlds themselves (the
    training teacher). ``waypoints``: a ``sesn.agents.waypoints.WaypointConfig``; the policy
    then sees each world's waypoint as its goal (a planner on a map built from its own scans
    and odometry)."""
    if not tasks:
        return []
    if venv is None:
        venv = make_vector_env(scenario, min(num_envs, len(tasks)), seed,
                               world_options=world_options)
    n = venv.num_envs
    queues: list[list[int]] = [list(range(i, len(tasks), n)) for i in range(n)]
    running: list[int | None] = [None] * n
    results: list[EpisodeMetrics | None] = [None] * len(tasks)
    for i in range(n):
        if queues[i]:
            running[i] = queues[i].pop(0)
            _apply(venv, i, tasks[running[i]])  # type: ignore[index]
    obs, _ = venv.reset(seed=seed)
    for i in range(n):  # queue the follow-up task for the automatic reset
        if queues[i]:
            _apply(venv, i, tasks[queues[i][0]])
    planner = None
    if waypoints is not None:
        from sesn.agents.waypoints import WaypointPlanner

        planner = WaypointPlanner(n, waypoints, venv.world.options.lidar_range)
        obs = planner.steer(obs, *venv.odometry())
    # a driver with per-robot state (``Policy.reset_rows``: the stall recovery) hears of
    # every robot's new episode
    reset_rows = getattr(getattr(act, "__self__", None), "reset_rows", None)
    if callable(reset_rows):
        reset_rows(None)
    remaining = len(tasks)
    while remaining:
        actions = (cast(PrivilegedActFn, act)(obs, venv) if privileged
                   else cast(ActFn, act)(obs))
        obs, _, _, _, info = venv.step(actions)
        ended = [i for i, ep in enumerate(info["episodes"]) if ep is not None]
        if callable(reset_rows) and ended:
            reset_rows(ended)
        if planner is not None:
            poses, goals = venv.odometry()
            obs = planner.steer(obs, poses, goals, restarted=ended)
        for i, ep in enumerate(info["episodes"]):
            if ep is None or running[i] is None:
                continue
            results[running[i]] = ep  # type: ignore[index]
            remaining -= 1
            running[i] = queues[i].pop(0) if queues[i] else None
            if queues[i]:
                _apply(venv, i, tasks[queues[i][0]])
    return [r for r in results if r is not None]


def evaluate(
    act: ActFn | PrivilegedActFn,
    scenario: Any,
    episodes: int,
    preference: Sequence[float],
    num_envs: int = 8,
    seed: int = 0,
    world_options: Any = None,
    privileged: bool = False,
    waypoints: Any = None,
) -> tuple[dict[str, float], list[EpisodeMetrics]]:
    """The paper's table row (sesn.metrics.aggregate) over ``episodes`` runs of ``scenario``
    (``privileged``, ``waypoints``: as for ``run_tasks``)."""
    w = tuple(float(x) for x in preference)
    tasks = [Task(preference=w) for _ in range(episodes)]  # type: ignore[arg-type]
    eps = run_tasks(act, tasks, scenario, num_envs, seed, world_options=world_options,
                    privileged=privileged, waypoints=waypoints)
    return aggregate(eps), eps


def preference_rows(
    act: ActFn,
    scenario: Any,
    preferences: Sequence[Sequence[float]],
    episodes: int,
    num_envs: int = 10,
    seed: int = 0,
    on_row: Callable[[dict[str, Any]], None] | None = None,
    world_options: Any = None,
    waypoints: Any = None,
) -> tuple[list[dict[str, Any]], list[list[EpisodeMetrics]]]:
    """One row per preference (the ``sesn evaluate --json`` row: w, ROW_KEYS, n and the mean
    undiscounted vector return) and each preference's episodes; ``on_row`` sees each row as it
    is made (``waypoints``: as for ``run_tasks``)."""
    rows: list[dict[str, Any]] = []
    per_pref: list[list[EpisodeMetrics]] = []
    for w in preferences:
        m, eps = evaluate(act, scenario, episodes, w, num_envs, seed, world_options,
                          waypoints=waypoints)
        vec = np.mean([e.vector_return for e in eps], axis=0)
        rows.append({"preference": [float(x) for x in w], **{k: float(m[k]) for k in ROW_KEYS},
                     "n": int(m["n"]), "vector_return": [float(x) for x in vec]})
        per_pref.append(eps)
        if on_row is not None:
            on_row(rows[-1])
    return rows, per_pref


def default_ref_point(step_limit: int) -> np.ndarray:
    """Hypervolume reference point: step_limit x the per-step minimum of [r_s, r_e, r_m]
    (eqs. 14-19)."""
    from sesn import reward
    from sesn.world.robot import DT, V_MAX

    params = reward.RewardParams()
    r_s = reward.R_COLLISION + reward.R_SPEED_LIMIT
    r_e = reward.R_LIVING + reward.R_SLOW - params.gamma_g * V_MAX * DT
    r_m = 2 * reward.R_JERK
    return step_limit * np.array([r_s, r_e, r_m])


SUITE_KEYS = ("sr", "cr", "tr", "at", "ap", "ac", "path_ratio")
"""The figures of a suite row (ROW_KEYS' rates and means, plus the path ratio)."""


def suite_rows(
    act: ActFn | PrivilegedActFn,
    maps: Sequence[Any],
    episodes: int,
    preference: Sequence[float],
    num_envs: int = 10,
    seed: int = 0,
    on_map: Callable[[dict[str, Any]], None] | None = None,
    world_options: Any = None,
    privileged: bool = False,
    waypoints: Any = None,
) -> dict[str, Any]:
    """Evaluate ``episodes`` episodes on every map of a suite (``sesn.world.suites``).

    Returns {"maps": one row per map, "groups": one row per group (layout kind) over the
    episodes of its maps, "mean": the mean of the group rows}. A row has ROW_KEYS, n and
    ``path_ratio``: the mean over successful episodes of path length / (the certified shortest
    path of its task (``sesn.world.geodesic``) less the goal radius, since an episode ends on
    arriving within it). Map i runs with seed + i. ``privileged``, ``waypoints``: as for
    ``run_tasks``.
    """
    from sesn.world.geodesic import Reachability

    w = tuple(float(x) for x in preference)
    map_rows: list[dict[str, Any]] = []
    by_group: dict[str, list[tuple[EpisodeMetrics, float]]] = {}
    for i, sm in enumerate(maps):
        scn = sm.scenario
        pairs = sm.tasks or ((scn.start, scn.goal),)
        reach = Reachability(scn)
        shortest = [reach.path_length(s, g) for s, g in pairs]
        tasks = [Task(goal=tuple(pairs[k % len(pairs)][1]),
                      start=tuple(pairs[k % len(pairs)][0]),
                      preference=w)  # type: ignore[arg-type]
                 for k in range(episodes)]
        eps = run_tasks(act, tasks, scn, num_envs, seed + i, world_options=world_options,
                        privileged=privileged, waypoints=waypoints)
        scored = [(e, shortest[k % len(pairs)]) for k, e in enumerate(eps)]
        row = _suite_row(scored)
        row.update({"group": sm.group, "map": scn.name, "scenario_file": scn.source})
        map_rows.append(row)
        by_group.setdefault(sm.group, []).extend(scored)
        if on_map is not None:
            on_map(row)
    groups = [{"group": g, **_suite_row(scored)} for g, scored in by_group.items()]
    mean: dict[str, Any] = {"group": "mean"}
    for k in SUITE_KEYS:
        vals = [r[k] for r in groups if np.isfinite(r[k])]
        mean[k] = float(np.mean(vals)) if vals else float("nan")
    mean["n"] = int(sum(r["n"] for r in groups))
    mean["min_group_sr"] = float(min(r["sr"] for r in groups))
    return {"preference": list(w), "episodes_per_map": episodes, "maps": map_rows,
            "groups": groups, "mean": mean}


def _suite_row(scored: Sequence[tuple[EpisodeMetrics, float]]) -> dict[str, Any]:
    m = aggregate([e for e, _ in scored])
    from sesn.env import GOAL_RADIUS

    ratios = [e.path_length / (s - GOAL_RADIUS) for e, s in scored
              if e.outcome == "success" and np.isfinite(s) and s > GOAL_RADIUS]
    row: dict[str, Any] = {k: float(m[k]) for k in ROW_KEYS}
    row["n"] = int(m["n"])
    row["path_ratio"] = float(np.mean(ratios)) if ratios else float("nan")
    return row
