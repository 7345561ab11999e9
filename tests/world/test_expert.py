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


SAFE, FAST, SMOOTH = (0.8, 0.1, 0.1), (0.1, 0.8, 0.1), (0.1, 0.1, 0.8)


def test_teacher_style_settings_move_with_the_weight_that_drives_them() -> None:
    from sesn.world.expert import TeacherStyle

    st = TeacherStyle().settings(np.array([SAFE, FAST, SMOOTH]))
    safe, fast, smooth = 0, 1, 2
    assert st["clearance"][safe] > st["clearance"][fast] + 1.0  # metres from people
    assert st["speed"][fast] == st["speed"][smooth] > st["speed"][safe]  # by 1 - safety
    for key in ("gain", "speed_up", "turn_change"):  # gentler the smoother
        assert st[key][smooth] < 0.6 * st[key][fast], key


def _styled_act(teacher, pref, people, command, goal=(8.5, 5.0)):
    from sesn.world.geodesic import reachability_of

    reach = reachability_of(load_scenario("empty"))
    field = reach.goal_distance(goal)
    return teacher.act([reach], [field], np.array([goal]), np.array([[2.0, 5.0, 0.0]]),
                       np.full((1, 180), 10.0), np.array([np.inf]), people=[people],
                       pref=np.array([pref]), command=np.array([command]))


def test_styled_teacher_keeps_farther_from_a_person_on_its_way_the_safer_w() -> None:
    from sesn.world.expert import GeodesicTeacher, TeacherStyle
    from sesn.world.geodesic import reachability_of

    reach = reachability_of(load_scenario("empty"))
    field = reach.goal_distance((8.5, 5.0))
    person = np.array([[3.2, 5.0, 0.0, 0.0]])  # standing 1.2 m straight ahead of the robot
    styled = GeodesicTeacher(style=TeacherStyle())
    plain = GeodesicTeacher()

    def gap(teacher, pref=None):
        clearance = 0.0 if pref is None else float(
            TeacherStyle().settings(np.array([pref]))["clearance"][0])
        target = teacher.target(reach, field, 2.0, 5.0, np.array([8.5, 5.0]),
                                None if pref is None else person, clearance)
        return float(np.hypot(*(target - person[0, :2])))

    assert gap(plain) < 0.3  # the plain teacher aims straight at the person
    assert gap(styled, FAST) > 0.7
    assert gap(styled, SAFE) > gap(styled, FAST) + 0.5


def test_styled_teacher_limits_speed_up_and_turn_changes_and_needs_its_inputs() -> None:
    from sesn.env import action_to_command
    from sesn.world.expert import GeodesicTeacher, TeacherStyle

    teacher = GeodesicTeacher(style=TeacherStyle())
    no_people = np.zeros((0, 4))
    for pref in (FAST, SMOOTH):
        st = TeacherStyle().settings(np.array([pref]))
        # goal far ahead: from 0.2 m/s it may speed up by speed_up only
        v, _ = action_to_command(_styled_act(teacher, pref, no_people, (0.2, 0.0))[0])
        assert v == pytest.approx(0.2 + st["speed_up"][0])
        # goal to the left: from phi = 0 it may turn by turn_change only
        _, phi = action_to_command(_styled_act(teacher, pref, no_people, (0.5, 0.0),
                                               goal=(2.0, 9.5))[0])
        assert phi == pytest.approx(st["turn_change"][0])
    with pytest.raises(ValueError, match="needs people, pref and command"):
        teacher.act([], [], np.zeros((0, 2)), np.zeros((0, 3)), np.zeros((0, 180)),
                    np.zeros(0))


def test_env_gives_a_styled_teacher_each_worlds_preference_and_command() -> None:
    from sesn.env import VectorFactoryNav
    from sesn.world.expert import GeodesicTeacher, TeacherStyle

    venv = VectorFactoryNav(2, load_scenario("empty"), seed=0)
    for i, pref in enumerate((FAST, SMOOTH)):
        venv.set_task(i, goal=(8.5, 5.0), start=(2.0, 5.0, 0.0), preference=pref)
    venv.reset()
    teacher = GeodesicTeacher(style=TeacherStyle())
    first = venv.teacher_actions(teacher)
    st = TeacherStyle().settings(np.array([FAST, SMOOTH]))
    # at rest after the reset: each world speeds up by its own w's speed_up
    np.testing.assert_allclose((first[:, 0] + 1.0) / 2.0, st["speed_up"], rtol=1e-5)
    venv.step(first)
    second = venv.teacher_actions(teacher)  # from the command just applied
    np.testing.assert_allclose((second[:, 0] + 1.0) / 2.0, 2 * st["speed_up"], rtol=1e-5)
