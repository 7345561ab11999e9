"""The waypoint planner (sesn.agents.waypoints): it maps what the LiDAR sees, keeps a wall that
beams graze, leaves tracked people out, routes round a wall across the way, and takes a
goal-seeking driver out of a dead end in a real env where the bare goal leads it into the
wall."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from sesn.agents.waypoints import WaypointConfig, WaypointPlanner
from sesn.env import VectorFactoryNav
from sesn.evaluation import Task, run_tasks
from sesn.metrics import aggregate
from sesn.observation import GOAL, GOAL_ANGLE_INDEX, GOAL_DIST_INDEX, GOAL_DIST_SCALE
from sesn.world.scenario import load_scenario
from sesn.world.sim import WorldOptions

W = (0.55, 0.35, 0.1)
WO = WorldOptions(lidar_range=10.0)


def room_with_wall(tmp_path, wall_half: float = 2.5) -> str:
    """A 14 x 10 m room, start (2, 5) facing east, goal (12, 5), and a 0.2 m wall across the
    way at x = 6 from y = 5 - wall_half to 5 + wall_half (a pocket's back: the straight line
    runs into it)."""
    data = {
        "name": "wall-across", "description": "a wall between start and goal", "seed": 0,
        "bounds": [0.0, 0.0, 14.0, 10.0],
        "robot": {"start": [2.0, 5.0, 0.0], "goal": [12.0, 5.0], "step_limit": 600},
        "walls": [{"start": [6.0, 5.0 - wall_half], "end": [6.0, 5.0 + wall_half],
                   "thickness": 0.2}],
        "obstacles": [], "speed_zones": [], "people": [],
    }
    path = tmp_path / "wall.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def first_step(scenario: str, config: WaypointConfig | None = None
               ) -> tuple[VectorFactoryNav, WaypointPlanner, np.ndarray, np.ndarray]:
    venv = VectorFactoryNav(1, scenario, seed=0, world_options=WO)
    venv.set_task(0, preference=W)
    obs, _ = venv.reset(seed=0)
    planner = WaypointPlanner(1, config or WaypointConfig(), 10.0)
    return venv, planner, obs, planner.steer(obs, *venv.odometry())


def test_a_wall_across_the_way_is_mapped_and_the_waypoint_leads_round_it(tmp_path):
    venv, planner, obs, steered = first_step(room_with_wall(tmp_path))
    mp = planner.maps[0]
    assert mp is not None and planner.searches == 1
    # the wall's face (x = 5.9) is in the grid where the LiDAR sees it
    cell = planner.config.cell
    rows = ((np.array([4.0, 5.0, 6.0]) - mp.origin[1]) / cell).astype(int)
    col = int((5.9 - mp.origin[0]) / cell)
    assert (mp.ev[rows, col - 1:col + 2].max(axis=1) >= planner.config.occupied).all()
    # the path passes beyond the wall's end (y = 5 +- 2.5) with the inflation to spare
    path = mp.path
    crossing = path[np.argmin(np.abs(path[:, 0] - 6.0))]
    assert abs(crossing[1] - 5.0) >= 2.5 + planner.config.inflate
    # only GOAL changed: a waypoint `lookahead` along the path, off to one side of the goal
    # (which is dead ahead: angle 0)
    others = np.ones(obs.shape[1], bool)
    others[GOAL] = False
    np.testing.assert_array_equal(steered[:, others], obs[:, others])
    assert obs[0, GOAL_ANGLE_INDEX] == pytest.approx(0.0, abs=1e-6)
    assert abs(steered[0, GOAL_ANGLE_INDEX]) > 0.1
    reach = planner.config.lookahead + math.sqrt(2.0) * cell  # the first path point past it
    assert steered[0, GOAL_DIST_INDEX] * GOAL_DIST_SCALE <= reach
    np.testing.assert_allclose(planner.waypoint(0), path[np.searchsorted(
        np.cumsum(np.hypot(*np.diff(path, axis=0).T)), planner.config.lookahead) + 1])


def test_with_a_clear_line_the_goal_passes_unchanged_near_the_end(tmp_path):
    """In the empty room the path is the straight line; within lookahead of the goal the
    policy sees the goal itself."""
    venv = VectorFactoryNav(1, "empty", seed=0, world_options=WO)
    venv.set_task(0, start=(5.0, 5.0, 0.0), goal=(7.5, 5.0), preference=W)
    obs, _ = venv.reset(seed=0)
    planner = WaypointPlanner(1, WaypointConfig(), 10.0)
    np.testing.assert_array_equal(planner.steer(obs, *venv.odometry()), obs)
    assert planner.waypoint(0) is None and planner.steered == 0


def test_beams_grazing_a_wall_the_scan_sees_do_not_erase_it(tmp_path):
    """Driving 0.45 m beside the wall for 3 m: every cell of the face that the robot passed
    stays an obstacle although most beams that reach it skim along it."""
    venv = VectorFactoryNav(1, room_with_wall(tmp_path), seed=0, world_options=WO)
    venv.set_task(0, start=(5.45, 2.0, math.pi / 2), goal=(5.45, 9.0), preference=W)
    obs, _ = venv.reset(seed=0)
    planner = WaypointPlanner(1, WaypointConfig(), 10.0)
    for _ in range(30):
        planner.steer(obs, *venv.odometry())
        obs, _, _, _, info = venv.step(np.array([[0.0, 0.0]], np.float32))  # 0.5 m/s ahead
        assert info["episodes"][0] is None
    planner.steer(obs, *venv.odometry())
    mp = planner.maps[0]
    assert mp is not None
    cell = planner.config.cell
    col = int((5.9 - mp.origin[0]) / cell)
    for y in np.arange(2.5, 5.0, cell):
        row = int((y - mp.origin[1]) / cell)
        assert mp.ev[row, col - 1:col + 2].max() >= planner.config.occupied, y


def test_a_tracked_person_leaves_no_obstacle_but_an_untracked_return_does():
    from sesn.observation import make_observation
    from sesn.world.lidar import BEAM_ANGLES, N_BEAMS

    ranges = np.full(N_BEAMS, 10.0)
    ahead = int(np.argmin(np.abs(BEAM_ANGLES)))
    ranges[ahead - 1:ahead + 2] = 2.0  # something 2 m ahead
    person = np.array([[2.25, 0.0, 0.0, 0.0]])
    counts = []
    for people in (person, None):
        obs = make_observation(ranges, None, 0.0, 0.0, 0.0, 0.0, 0.0, (20.0, 0.0),
                               np.array(W), max_range=10.0, people=people,
                               people_radius=0.25)[None]
        planner = WaypointPlanner(1, WaypointConfig(), 10.0)
        planner.steer(obs, np.zeros((1, 3)), np.array([[20.0, 0.0]]))
        counts.append(int((planner.maps[0].ev >= planner.config.occupied).sum()))
    assert counts[0] == 0 and counts[1] >= 1


def test_near_the_robot_a_waypoint_may_be_seen_past_a_wall_but_not_through_it():
    """Within ``near`` of the robot a sight line may pass closer to an obstacle than
    ``inflate`` (the robot may stand beside a wall), but not through an obstacle cell: a
    waypoint seen across a door jamb's corner 0.3 m ahead had the robot drive at the jamb
    and stand there until the time ran out."""
    from sesn.agents.waypoints import _visible

    cfg = WaypointConfig()
    cell = cfg.cell
    clear = np.full((20, 20), 5.0)
    clear[5, 6] = 0.0  # an obstacle cell around (1.3, 1.1)
    clear[6, 6] = 0.5 * cfg.inflate  # beside it, inside the inflation
    assert cfg.near > 0.3
    through = (1.0, 1.1, 3.0, 1.1)
    beside = (1.0, 1.3, 3.0, 1.3)
    assert not _visible(clear, 0.0, 0.0, cell, *through, cfg.inflate, cfg.near)
    assert _visible(clear, 0.0, 0.0, cell, *beside, cfg.inflate, cfg.near)
    # beyond near the inflation counts: seen from further back, both are blocked
    assert not _visible(clear, 0.0, 0.0, cell, 0.2, 1.3, 3.0, 1.3, cfg.inflate, cfg.near)


def test_a_new_goal_or_a_jump_in_the_pose_starts_a_new_map(tmp_path):
    venv, planner, obs, _ = first_step(room_with_wall(tmp_path))
    first = planner.maps[0]
    poses, goals = venv.odometry()
    planner.steer(obs, poses, goals)
    assert planner.maps[0] is first
    planner.steer(obs, poses, goals + 1.0)
    assert planner.maps[0] is not first
    second = planner.maps[0]
    planner.steer(obs, poses + np.array([[2.0, 0.0, 0.0]]), goals + 1.0)
    assert planner.maps[0] is not second
    planner.reset(0)
    assert planner.maps[0] is None


def seek_goal(obs: np.ndarray) -> np.ndarray:
    """A map-free driver: turn towards the goal the observation shows, faster when facing it."""
    angle = obs[:, GOAL_ANGLE_INDEX] * math.pi
    v = np.clip(np.cos(angle), 0.0, 1.0) * 0.8
    return np.stack([2.0 * v - 1.0, np.clip(2.0 * angle, -1.0, 1.0)], axis=-1).astype(
        np.float32)


def test_waypoints_take_a_goal_seeking_driver_round_the_wall_in_a_real_env(tmp_path):
    """The bare goal leads the driver straight into the wall; with waypoints from its own map
    every episode arrives (run_tasks, the evaluation's loop). The driver does not avoid
    obstacles at all (a policy does), so its waypoint is held closer than the default, or it
    cuts the corner at the wall's end."""
    scenario = load_scenario(room_with_wall(tmp_path))
    tasks = [Task(preference=W) for _ in range(4)]
    bare = aggregate(run_tasks(seek_goal, tasks, scenario, num_envs=2, seed=1,
                               world_options=WO))
    led = aggregate(run_tasks(seek_goal, tasks, scenario, num_envs=2, seed=1,
                              world_options=WO, waypoints=WaypointConfig(lookahead=1.5)))
    assert bare["cr"] == 1.0
    assert led["sr"] == 1.0


@pytest.mark.parametrize("field, value", [("cell", 0.0), ("lookahead", -1.0),
                                          ("replan_every", 0), ("hit", 1.5),
                                          ("inflate", float("nan")), ("soft", 0.1),
                                          ("occupied", 20), ("unknown_cost", -1.0),
                                          ("wall_extend", -1.0), ("wall_min", float("inf")),
                                          ("wall_hole", -0.2)])
def test_bad_settings_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"waypoints.{field}"):
        WaypointConfig(**{field: value})
    with pytest.raises(ValueError, match="somewhere: unknown waypoints setting"):
        WaypointConfig.from_dict({"cells": 0.1}, "somewhere")


def test_steer_checks_the_batch_sizes():
    planner = WaypointPlanner(2, WaypointConfig(), 10.0)
    with pytest.raises(ValueError, match="needs 2 observations"):
        planner.steer(np.zeros((1, 388), np.float32), np.zeros((1, 3)), np.zeros((1, 2)))


def test_a_goal_in_sight_beyond_reach_is_brought_to_reach():
    """Open floor, goal 35 m ahead: the policy is handed the point 20 m towards it."""
    from sesn.observation import make_observation
    from sesn.world.lidar import N_BEAMS

    obs = make_observation(np.full(N_BEAMS, 10.0), None, 0.0, 0.0, 0.0, 0.0, 0.0, (35.0, 0.0),
                           np.array(W), max_range=10.0)[None]
    planner = WaypointPlanner(1, WaypointConfig(), 10.0)
    steered = planner.steer(obs, np.zeros((1, 3)), np.array([[35.0, 0.0]]))
    assert steered[0, GOAL_DIST_INDEX] * GOAL_DIST_SCALE == pytest.approx(20.0, abs=1e-4)
    assert steered[0, GOAL_ANGLE_INDEX] == pytest.approx(0.0, abs=1e-6)
    unlimited = WaypointPlanner(1, WaypointConfig(reach=0.0), 10.0)
    np.testing.assert_array_equal(
        unlimited.steer(obs, np.zeros((1, 3)), np.array([[35.0, 0.0]])), obs)


def test_an_unknown_cost_prefers_floor_seen_free_to_an_unseen_shortcut():
    """An open 30 x 30 cell grid, start and goal on one row: the straight row is unseen, a
    detour two rows below has been seen free. With the plain free-space assumption the
    search takes the straight row; with ``unknown_cost`` 1 it pays the detour's extra length
    (about 2 x 0.2 x 2 sqrt 2 m) to stay on seen floor."""
    from sesn.agents.waypoints import _astar

    h = w = 30
    clear = np.full((h, w), 5.0)
    seen = np.zeros((h, w), dtype=np.bool_)
    seen[13, :] = True
    seen[12:16, 2] = seen[12:16, 27] = True
    start, goal = 15 * w + 2, 15 * w + 27
    for cost, rows in ((0.0, {15}), (1.0, {13, 14, 15})):
        path = _astar(clear, 0.2, start, goal, 0.25, 0.6, 0.8, 2.0, seen, cost)
        assert path[0] == start and path[-1] == goal
        assert set((path // w).tolist()) == rows, cost


def test_hysteresis_keeps_a_clear_path_until_a_new_one_is_much_shorter_or_it_is_blocked():
    """An empty map, robot at (2, 5), goal (12, 5), and a last path that detours 1 m north
    (about 10.2 m against the straight 10 m): with hysteresis 0.2 the search keeps it; with
    none it takes the straight one; and a wall mapped across the old detour replaces it
    whatever the hysteresis."""
    from sesn.agents.waypoints import _Map

    pose, goal = np.array([2.0, 5.0, 0.0]), np.array([12.0, 5.0])
    detour = np.array([[2.0, 5.0], [7.0, 6.0], [12.0, 5.0]])
    for hysteresis, kept in ((0.2, True), (0.0, False)):
        cfg = WaypointConfig(hysteresis=hysteresis)
        planner = WaypointPlanner(1, cfg, 10.0)
        mp = _Map(cfg, pose, goal)
        mp.path = detour.copy()
        planner._search(mp, pose)
        assert np.array_equal(mp.path, detour) == kept, hysteresis
        assert np.all(np.abs(mp.path[:, 1] - 5.0) < 1.05)
    cfg = WaypointConfig(hysteresis=0.2)
    planner = WaypointPlanner(1, cfg, 10.0)
    mp = _Map(cfg, pose, goal)
    mp.path = detour.copy()
    j = int((7.0 - mp.origin[0]) / cfg.cell)
    i0, i1 = int((5.6 - mp.origin[1]) / cfg.cell), int((6.6 - mp.origin[1]) / cfg.cell)
    mp.ev[i0:i1, j] = cfg.top  # a wall across the detour, clear of the straight line
    planner._search(mp, pose)
    assert not np.array_equal(mp.path, detour)
    assert np.all(np.abs(mp.path[1:-1, 1] - 5.0) < 0.5)


def test_a_mapped_straight_wall_goes_on_through_unseen_cells_until_a_seen_free_one():
    """Row 10 holds a mapped run of 12 obstacle cells (with a one-cell hole) from column 5:
    it is assumed to go on through the unseen cells on both sides, up to the limit, and stops
    at a cell a beam has seen free; its hole is closed; a run shorter than ``min_cells``
    stays as it is; a column works the same."""
    from sesn.agents.waypoints import _straight_walls

    ev = np.zeros((20, 40), dtype=np.int64)
    seen = np.zeros(ev.shape, dtype=np.bool_)
    ev[10, 5:17] = 9
    ev[10, 9] = 0  # a hole in the face, as at a shallow angle
    seen[10, 5:17] = True
    seen[10, 25] = True  # floor seen free east of the run
    ev[3, 30:34] = 9  # a short run
    seen[3, 30:34] = True
    ev[12:19, 38] = 9  # a column run
    seen[12:19, 38] = True
    out = _straight_walls(ev, ev, seen, 3, 9, 6, 30, 2)
    assert np.all(out[10, 0:5] >= 3)  # west, to the grid's edge
    assert np.all(out[10, 17:25] >= 3) and out[10, 25] == 0  # east, up to the seen cell
    assert out[10, 9] >= 3  # a hole inside the mapped run is closed
    assert out[3, 29] == 0 and out[3, 34] == 0
    assert np.all(out[0:12, 38] >= 3) and out[19, 38] >= 3
    limited = _straight_walls(ev, ev, seen, 3, 9, 6, 3, 2)
    assert np.all(limited[10, 17:20] >= 3) and limited[10, 20] == 0


def test_straight_walls_plan_round_the_hidden_stretch_and_give_way_when_it_is_the_only_way():
    """A wall along y = 5 from x = 3 to 10, seen from x = 3 to 6, with x = 6 to 10
    unseen, and the floor seen free on its line west of x = 3 and east of x = 10; robot
    south of it at (8, 3), goal north at (8, 7). The free-space assumption goes straight
    through the unseen stretch; the straight-walls prior goes round the wall's east end.
    Where the wall reaches the grid's edges, so that the hidden stretch is the only way,
    the search falls back to the plain map and still finds it."""
    from sesn.agents.waypoints import _Map

    pose, goal = np.array([8.0, 3.0, 0.0]), np.array([8.0, 7.0])
    for extend, crosses in ((0.0, True), (20.0, False)):
        cfg = WaypointConfig(wall_extend=extend, margin=6.0)
        planner = WaypointPlanner(1, cfg, 10.0)
        mp = _Map(cfg, pose, goal)
        i = int((5.0 - mp.origin[1]) / cfg.cell)
        j0, j1, j2 = (int((x - mp.origin[0]) / cfg.cell) for x in (3.0, 6.0, 10.0))
        mp.ev[i, j0:j1] = cfg.top
        mp.seen[i, :j1] = True
        mp.seen[i, j2 + 1:] = True
        planner._search(mp, pose)
        assert len(mp.path) > 0
        between = (mp.path[:, 0] > 6.0) & (mp.path[:, 0] < 10.0) & (
            np.abs(mp.path[:, 1] - 5.0) < 0.3)
        assert bool(between.any()) == crosses, extend
    cfg = WaypointConfig(wall_extend=20.0, margin=4.0)
    planner = WaypointPlanner(1, cfg, 10.0)
    mp = _Map(cfg, pose, goal)
    i = int((5.0 - mp.origin[1]) / cfg.cell)
    mp.ev[i, :] = cfg.top
    mp.seen[i, :] = True
    j = int((8.0 - mp.origin[0]) / cfg.cell)
    mp.ev[i, j - 4:j + 5] = 0  # a 1.8 m stretch nobody has seen
    mp.seen[i, j - 4:j + 5] = False
    planner._search(mp, pose)
    assert len(mp.path) > 0 and np.all(np.abs(mp.path[:, 0] - 8.0) < 1.0)


def test_a_hole_narrower_than_wall_hole_in_a_mapped_wall_is_closed_and_a_door_is_not():
    """A wall along y = 5 across the whole map, mapped (seen) everywhere but for a hole of
    3 cells (0.6 m: beams grazing the face) at x = 8 or an opening of 5 cells (1.0 m, the
    narrowest door of the layout family) at x = 4; robot south at (8, 3), goal north at
    (8, 7). The search goes through the door, not the hole; with the hole left open
    (``wall_hole`` 0.4) it goes straight through the hole."""
    from sesn.agents.waypoints import _Map

    pose, goal = np.array([8.0, 3.0, 0.0]), np.array([8.0, 7.0])
    for hole, through_hole in ((0.6, False), (0.4, True)):
        cfg = WaypointConfig(wall_extend=20.0, wall_hole=hole, margin=6.0)
        planner = WaypointPlanner(1, cfg, 10.0)
        mp = _Map(cfg, pose, goal)
        i = int((5.0 - mp.origin[1]) / cfg.cell)
        mp.ev[i, :] = cfg.top
        mp.seen[i - 1:i + 2, :] = True
        jh = int((8.0 - mp.origin[0]) / cfg.cell)
        jd = int((4.0 - mp.origin[0]) / cfg.cell)
        mp.ev[i, jh - 1:jh + 2] = 0
        mp.ev[i, jd - 2:jd + 3] = 0
        planner._search(mp, pose)
        assert len(mp.path) > 0
        crossing = mp.path[np.argmin(np.abs(mp.path[:, 1] - 5.0)), 0]
        assert abs(crossing - (8.0 if through_hole else 4.0)) < 0.5, (hole, crossing)


def test_a_wall_face_worn_down_by_grazing_beams_stays_a_wall_for_the_walls_prior():
    """Row 10: a run of 15 cells once seen solid (peak at the ceiling) whose evidence beams
    have since worn down to 0-2 along most of it, as they do to a shelf row's face seen from
    inside the aisle: the walls prior keeps it a wall; a run that only ever had faint
    evidence (a person's trail, say) is not one."""
    from sesn.agents.waypoints import _straight_walls

    ev = np.zeros((20, 40), dtype=np.int64)
    seen = np.zeros(ev.shape, dtype=np.bool_)
    seen[:, :] = True
    ev[10, 5:20] = [9, 1, 0, 2, 0, 0, 1, 9, 0, 0, 2, 1, 0, 0, 9]
    peak = ev.copy()
    peak[10, 5:20] = 9
    ev[15, 5:20] = 2  # faint all along, never solid
    peak[15, 5:20] = 2
    out = _straight_walls(ev, peak, seen, 3, 9, 6, 30, 3)
    assert np.all(out[10, 5:20] >= 3)
    assert np.all(out[15, 5:20] < 3)
    plain = _straight_walls(ev, ev, seen, 3, 9, 6, 30, 3)  # without the memory
    assert np.any(plain[10, 5:20] < 3)


def test_the_planner_remembers_the_most_evidence_a_cell_has_held():
    """A wall 2 m ahead is seen (its cell reaches the ceiling); then the robot looks through
    where it was (the scan returns nothing there): the evidence wears down, the peak stays."""
    from sesn.agents.waypoints import _Map
    from sesn.observation import make_observation
    from sesn.world.lidar import BEAM_ANGLES, N_BEAMS

    cfg = WaypointConfig()
    planner = WaypointPlanner(1, cfg, 10.0)
    pose = np.array([0.0, 0.0, 0.0])
    mp = _Map(cfg, pose, np.array([6.0, 0.0]))

    def scan(ranges: np.ndarray) -> np.ndarray:
        return make_observation(ranges, None, 0.0, 0.0, 0.0, 0.0, 0.0, (6.0, 0.0),
                                np.array([0.55, 0.35, 0.1]), max_range=10.0)

    ranges = np.full(N_BEAMS, 10.0)
    ranges[np.abs(BEAM_ANGLES) < 0.05] = 2.0
    for _ in range(5):
        planner._enter_scan(mp, scan(ranges), pose)
    cell = mp.cell_of(np.array([2.01, 0.0]), cfg.cell)
    assert mp.ev.flat[cell] == cfg.top and mp.peak.flat[cell] == cfg.top
    for _ in range(12):
        planner._enter_scan(mp, scan(np.full(N_BEAMS, 10.0)), pose)
    assert mp.ev.flat[cell] < cfg.occupied and mp.peak.flat[cell] == cfg.top
