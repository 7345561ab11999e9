"""The scripted reference driver: the shipped test maps are navigable in closed loop."""

from __future__ import annotations

import numpy as np

from sesn.metrics import aggregate
from sesn.world.expert import GridPlanner, expert_rollouts
from sesn.world.scenario import load_scenario


def test_planner_path_is_free_and_reaches_the_goal() -> None:
    scn = load_scenario("difficult")
    planner = GridPlanner(scn, scn.goal)
    pts = [np.array(scn.start[:2])]
    for _ in range(400):
        pts.append(planner.lookahead(np.array([pts[-1][0]]), np.array([pts[-1][1]]), 1)[0])
    path = np.array(pts)
    assert np.hypot(*(path[-1] - scn.goal)) < 0.3
    assert scn.static_clearance(path[1:, 0], path[1:, 1]).min() >= 0.32 + 0.2 - 1e-9


def test_expert_reaches_the_goal_on_the_test_maps() -> None:
    simple = aggregate(expert_rollouts("simple", 16, num_envs=16))
    difficult = aggregate(expert_rollouts("difficult", 32, num_envs=16))
    assert simple["sr"] == 1.0
    assert difficult["sr"] >= 0.9
    assert 40.0 < difficult["ap"] < 50.0  # the short ends are ~42 m apart
