"""The scripted reference driver and the training teacher: navigable maps in closed loop."""

from __future__ import annotations

import numpy as np
import pytest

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


def test_goal_field_at_many_points_matches_one_point_reads() -> None:
    from sesn.world.geodesic import Reachability

    scn = load_scenario("difficult")
    reach = Reachability(scn)
    field = reach.goal_distance(scn.goal)
    rng = np.random.default_rng(0)
    x0, y0, x1, y1 = scn.bounds
    xs, ys = rng.uniform(x0 - 1, x1 + 1, 50), rng.uniform(y0 - 1, y1 + 1, 50)  # also off the map
    np.testing.assert_allclose(field.at(xs, ys), [field(x, y) for x, y in zip(xs, ys, strict=True)])
    clear = reach.clearance_at(xs, ys)
    inside = (xs > x0 + 0.2) & (xs < x1 - 0.2) & (ys > y0 + 0.2) & (ys < y1 - 0.2)
    # the cell's clearance is within half a cell diagonal of the point's own
    np.testing.assert_allclose(clear[inside], scn.static_clearance(xs[inside], ys[inside]),
                               atol=0.08)


def _teacher_rollouts(kind: str, seed: int, episodes: int) -> dict:
    from sesn.evaluation import Task, run_tasks
    from sesn.world.expert import GeodesicTeacher
    from sesn.world.layouts import generate_layout

    scn = generate_layout(kind, seed)
    teacher = GeodesicTeacher()
    eps = run_tasks(lambda obs, venv: venv.teacher_actions(teacher),
                    [Task() for _ in range(episodes)], scn, num_envs=8, seed=seed,
                    privileged=True)
    assert len(eps) == episodes
    return aggregate(eps)


@pytest.mark.parametrize("kind", ["shelving", "doorways", "pocket"])
def test_geodesic_teacher_drives_the_layouts_a_map_free_policy_fails(kind: str) -> None:
    # the training teacher must know the way: through the doors, round the pocket, down the
    # right aisle, on worlds it was not written for (seeds outside every suite stream)
    row = _teacher_rollouts(kind, 9_000_017, 8)
    assert row["sr"] >= 0.75, row


def test_teacher_actions_are_in_the_action_box_and_turn_towards_the_path() -> None:
    from sesn.env import VectorFactoryNav
    from sesn.world.expert import GeodesicTeacher

    scn = load_scenario("empty")
    venv = VectorFactoryNav(2, scn, seed=0)
    x, y = 5.0, 5.0
    # goal straight to the robot's left (world 0) and to its right (world 1), heading 0
    venv.set_task(0, goal=(x, y + 3.0), start=(x, y, 0.0))
    venv.set_task(1, goal=(x, y - 3.0), start=(x, y, 0.0))
    venv.reset()
    a = venv.teacher_actions(GeodesicTeacher())
    assert a.shape == (2, 2) and np.all(np.abs(a) <= 1.0)
    assert a[0, 1] > 0.5 and a[1, 1] < -0.5  # a_phi: turn left, turn right
