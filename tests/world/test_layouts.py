"""The procedural family: generated worlds, bad requests, suites, and training over worlds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.curriculum import CurriculumConfig, ReachCurriculum
from sesn.env import OBS_DIM, VectorFactoryNav
from sesn.world.family import (
    DETOUR_GIVE_UP,
    STREAM_SIZE,
    TEST_STREAM,
    TRAINING_STREAM,
    VALIDATION_STREAM,
    WorldFamily,
)
from sesn.world.geodesic import Reachability, shortest_path_length
from sesn.world.layouts import (
    LAYOUT_KINDS,
    MIN_PASSAGE,
    LayoutError,
    detour_task,
    generate_layout,
    random_task,
)
from sesn.world.planning import path_exists
from sesn.world.scenario import WALL_KIND, load_scenario
from sesn.world.suites import (
    GENERATED_SUITES,
    GUARD_GROUP,
    GUARD_MAPS,
    GUARD_SEED,
    MAPS_PER_KIND,
    SuiteError,
    generate_suite,
    load_suite,
    suite_seed,
)


@pytest.mark.parametrize("kind", LAYOUT_KINDS)
def test_every_kind_is_certified_and_repeatable(kind: str) -> None:
    for seed in (0, 1, 2):
        scn = generate_layout(kind, seed)
        assert path_exists(scn, scn.start, scn.goal), (kind, seed)
        assert scn.free_point(*scn.start[:2], clearance=0.6)
        assert scn.step_limit >= 1500
        # three times the certified path at full speed fits in the step limit
        assert 3.0 * shortest_path_length(scn, scn.start, scn.goal) <= scn.step_limit * 0.1 + 0.1
    assert generate_layout(kind, 5) == generate_layout(kind, 5)
    assert generate_layout(kind, 5) != generate_layout(kind, 6)


def test_kinds_have_their_features() -> None:
    walls = generate_layout("doorways", 3).obstacles
    assert any(o.kind == WALL_KIND for o in walls)
    gap = generate_layout("gap", 3)
    # the wall cuts the hall: with the gap closed the goal would be cut off, so the straight
    # line start -> goal crosses the wall and the certified path is longer than it
    assert shortest_path_length(gap, gap.start, gap.goal) > math.dist(gap.start[:2], gap.goal)
    shelves = generate_layout("shelving", 3, aisle=1.6)
    assert sum(o.kind == "shelving_unit" for o in shelves.obstacles) >= 6
    haul = generate_layout("long_haul", 3)
    assert max(haul.bounds[2], haul.bounds[3]) >= 60.0
    crowd = generate_layout("crowd", 3)
    assert len(crowd.people) >= 12
    assert {p.behaviour for p in crowd.people} <= {"reactive", "oblivious"}


def test_pocket_goal_lies_behind_the_pocket() -> None:
    scn = generate_layout("pocket", 4)
    straight = math.dist(scn.start[:2], scn.goal)
    assert shortest_path_length(scn, scn.start, scn.goal) > straight + 1.0


@pytest.mark.parametrize(("kind", "params", "needle"), [
    ("shelving", {"aisle": 0.6}, f"aisle=0.6 m is narrower than the footprint can pass "
                                 f"(limit {MIN_PASSAGE:.2f} m)"),
    ("gap", {"gap": 0.5}, "gap=0.5 m is narrower"),
    ("doorways", {"door": 0.7}, "door=0.7 m is narrower"),
    ("crowd", {"people": 400, "width": 10, "length": 10}, "people=400 is more than the free "
                                                          "floor holds (limit"),
    ("open", {"aisle": 2.0}, "unknown parameter(s) ['aisle']"),
    ("open", {"width": 3}, "width=3 m is below the smallest hall (limit 6 m)"),
])
def test_impossible_requests_fail_at_once(kind: str, params: dict, needle: str) -> None:
    with pytest.raises(LayoutError) as err:
        generate_layout(kind, 0, **params)
    assert needle in str(err.value)
    assert "\n" not in str(err.value)


def test_unknown_kind_lists_the_kinds() -> None:
    with pytest.raises(LayoutError, match="known: open, shelving"):
        generate_layout("maze", 0)


def test_suite_files_match_the_generator_and_seeds_are_disjoint() -> None:
    for suite in GENERATED_SUITES:
        maps = load_suite(suite)
        guards = GUARD_MAPS if suite == "validation" else 0
        assert len(maps) == len(LAYOUT_KINDS) * MAPS_PER_KIND + guards
        generated = dict(generate_suite(suite))
        assert len(generated) == len(maps)
        for sm in maps:
            stem = sm.scenario.name.removeprefix(f"{suite}-")
            assert generated[stem] == sm.scenario, f"{suite}/{stem}.yaml differs from the generator"
    for kind in LAYOUT_KINDS:
        for k in range(MAPS_PER_KIND):
            assert VALIDATION_STREAM <= suite_seed("validation", kind, k) < TEST_STREAM
            assert suite_seed("test", kind, k) >= TEST_STREAM
    assert TRAINING_STREAM + STREAM_SIZE <= VALIDATION_STREAM
    assert VALIDATION_STREAM + 1000 * len(LAYOUT_KINDS) <= GUARD_SEED
    assert GUARD_SEED + GUARD_MAPS <= TEST_STREAM


def test_validation_guards_the_paper_maps_kind_of_start_without_the_paper_maps() -> None:
    maps = load_suite("validation")
    guards = [m for m in maps if m.group == GUARD_GROUP]
    # after every layout kind, so the earlier maps keep their evaluation seeds (seed + index)
    assert maps[-GUARD_MAPS:] == guards and len(guards) == GUARD_MAPS
    paper = [load_scenario(name) for name in ("simple", "difficult")]
    corners = set()
    for sm in guards:
        scn = sm.scenario
        assert scn.bounds == paper[0].bounds
        assert scn.start[1] == paper[0].start[1] and scn.start[2] == paper[0].start[2]
        assert all(scn.obstacles != p.obstacles for p in paper)
        assert 10 <= len(scn.obstacles) <= 25 and 5 <= len(scn.people) <= 12
        assert path_exists(scn, scn.start, scn.goal)
        corners.add(scn.start[0])
    assert corners == {3.0, 22.0}  # both corners of the start edge occur


def test_unknown_suite_lists_the_suites() -> None:
    with pytest.raises(SuiteError, match="suites: validation, test, paper"):
        load_suite("holdout")


def test_paper_suite_random_tasks_are_joined_and_far_apart() -> None:
    maps = load_suite("paper")
    assert [m.group for m in maps] == ["simple", "simple (random tasks)", "difficult",
                                       "difficult (random tasks)"]
    for sm in maps[1::2]:
        reach = Reachability(sm.scenario)
        assert len(sm.tasks) == 20
        for start, goal in sm.tasks:
            assert reach.joined(start, goal)
            assert math.dist(start[:2], goal) >= 10.0


def test_random_task_respects_reach_and_regions() -> None:
    scn = generate_layout("doorways", 7)
    reach = Reachability(scn)
    rng = np.random.default_rng(0)
    for _ in range(30):
        start, goal = random_task(reach, rng, 2.0, 6.0)
        assert 2.0 <= math.dist(start[:2], goal) <= 6.0
        assert reach.joined(start, goal)
        assert scn.free_point(*start[:2], clearance=0.6)


def test_family_draws_many_worlds_and_stays_within_reach() -> None:
    family = WorldFamily(["gap", "open", "training"], pool_size=6, own_task_share=0.5)
    rng = np.random.default_rng(1)
    names = set()
    for _ in range(40):
        scn, start, goal, own = family.draw(rng, max_distance=8.0)
        names.add(scn.name)
        assert math.dist(start[:2], goal) <= 8.0 + 1e-9
        assert not (own and scn.name == "training")
    assert len(names) >= 4
    with pytest.raises(LayoutError, match="unknown layout kind"):
        WorldFamily(["maze"], 4)


def test_detour_tasks_go_round_the_wall() -> None:
    scn = generate_layout("gap", 5)
    reach = Reachability(scn)
    rng = np.random.default_rng(3)
    found = 0
    for _ in range(15):
        task = detour_task(reach, rng, 2.0, 10.0, ratio=1.3)
        if task is None:
            continue
        found += 1
        start, goal = task
        straight = math.dist(start[:2], goal)
        assert 2.0 <= straight <= 10.0
        # checked with a fresh Dijkstra from the start, not the field the task was drawn with
        assert reach.path_length(start, goal) >= 1.3 * straight - 0.15
        assert scn.free_point(*start[:2], clearance=0.6) and scn.free_point(*goal, clearance=0.6)
    assert found >= 10
    # the field to the task's goal is kept for the episode's reward: the same object again
    assert reach.goal_distance(goal) is reach.goal_distance(goal)
    # an empty room has no detour
    assert detour_task(Reachability(load_scenario("empty")), rng, 2.0, 10.0) is None


def test_family_detour_share_and_open_floors() -> None:
    family = WorldFamily(["gap", "empty"], pool_size=2, own_task_share=0.0, detour_share=1.0)
    rng = np.random.default_rng(4)
    ratios = {"gap": [], "empty": []}
    for _ in range(24):
        scn, start, goal, own = family.draw(rng, max_distance=12.0)
        r = Reachability(scn).path_length(start, goal) / math.dist(start[:2], goal)
        ratios["gap" if scn.name.startswith("train-gap") else "empty"].append(r)
    assert ratios["gap"] and min(ratios["gap"]) >= 1.3 - 0.05
    assert ratios["empty"]  # after DETOUR_GIVE_UP failures the empty room gets random tasks
    assert family._no_detour[1] == DETOUR_GIVE_UP
    with pytest.raises(LayoutError, match=r"detour_share must be in \[0, 1\]"):
        WorldFamily(["gap"], 2, detour_share=1.5)
    with pytest.raises(LayoutError, match="detour_ratio must be a number > 1"):
        WorldFamily(["gap"], 2, detour_ratio=1.0)


def test_reach_curriculum_grows_and_shrinks() -> None:
    cur = ReachCurriculum(CurriculumConfig(window=10, successes=8, d_min=5.0,
                                           initial_goal_distance=5.0))
    for _ in range(10):
        cur.observe("success")
    assert cur.reach == 10.0 and cur.stage == 1
    for _ in range(10):
        cur.observe("collision")
    assert cur.reach == 5.0 and cur.stage == 2
    for _ in range(10):  # never below the initial reach
        cur.observe("collision")
    assert cur.reach == 5.0
    state = cur.state_dict()
    other = ReachCurriculum(cur.cfg)
    other.load_state_dict(state)
    assert other.state_dict() == state
    for _ in range(9 * 10):
        cur.observe("success")
    assert cur.unlimited and cur.max_distance == math.inf


class _Source:
    def __init__(self) -> None:
        self.family = WorldFamily(["gap", "pocket"], pool_size=4, own_task_share=0.5)

    def draw(self, rng: np.random.Generator):
        scn, start, goal, _ = self.family.draw(rng, 6.0)
        return scn, start, goal


def test_vector_env_runs_a_new_world_every_episode() -> None:
    venv = VectorFactoryNav(3, "empty", seed=2, world_source=_Source())
    obs, info = venv.reset(seed=2)
    assert obs.shape == (3, OBS_DIM) and info["preferences"].shape == (3, 3)
    seen, ended = set(), 0
    rng = np.random.default_rng(0)
    for _ in range(400):
        obs, r, term, trunc, info = venv.step(rng.uniform(-1, 1, (3, 2)).astype(np.float32))
        assert obs.shape == (3, OBS_DIM) and r.shape == (3, 3)
        seen.update(s.name for s in venv.scenarios)
        for ep in info["episodes"]:
            if ep is not None:
                ended += 1
                assert ep.scenario in seen
    assert ended >= 3 and len(seen) >= 2
    with pytest.raises(ValueError, match="come from the world source"):
        venv.set_task(0, goal=(1.0, 1.0))


def test_vector_env_reset_follows_the_gymnasium_contract() -> None:
    venv = VectorFactoryNav(2, "empty", seed=0)
    obs, info = venv.reset(seed=3, options={"preference": (0.2, 0.7, 0.1)})
    np.testing.assert_allclose(info["preferences"], [[0.2, 0.7, 0.1]] * 2)
    again, _ = venv.reset(seed=3, options={"preference": (0.2, 0.7, 0.1)})
    np.testing.assert_array_equal(obs, again)
    with pytest.raises(ValueError, match="unknown reset option"):
        venv.reset(options={"goal": (1, 1)})


def test_shipped_maps_still_certified() -> None:
    for name in ("simple", "difficult", "training"):
        scn = load_scenario(name)
        assert Reachability(scn).joined(scn.start, scn.goal)
