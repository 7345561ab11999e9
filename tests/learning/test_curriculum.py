"""The curriculum's pure functions on constructed data, and the Curriculum state machine."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from sesn.curriculum import (
    Curriculum,
    CurriculumConfig,
    difficulties,
    generate_candidates,
    initial_goal,
    near_final,
    normalise_min_max,
    performance_vector,
    select_moderate,
    should_advance,
)


@dataclass
class Ep:
    outcome: str
    path_length: float
    time: float
    avg_curvature: float


def test_trigger_needs_8_of_the_last_10():
    assert not should_advance([True] * 9)  # fewer than 10 episodes
    assert should_advance([True] * 8 + [False] * 2)
    assert not should_advance([True] * 7 + [False] * 3)
    # only the last 10 count: 10 old successes, then 3 failures in the window
    assert not should_advance([True] * 10 + [False] * 3)
    assert should_advance([False] * 5 + [False] + [True] * 8 + [False])


def test_ten_metre_rule():
    assert near_final((30.0, 50.0), (38.0, 56.0))  # exactly 10 m
    assert not near_final((30.0, 50.0), (38.1, 56.0))


def test_candidates_follow_eq21():
    rng = np.random.default_rng(0)
    current, final = (10.0, 10.0), (40.0, 40.0)
    cands = generate_candidates(current, final, 200, rng, lambda x, y: True, max_draws=200)
    assert cands.shape == (200, 2)
    d = np.hypot(cands[:, 0] - 10.0, cands[:, 1] - 10.0)
    bearing = np.arctan2(cands[:, 1] - 10.0, cands[:, 0] - 10.0)
    assert d.min() >= 5.0 - 1e-9 and d.max() <= 10.0 + 1e-9
    assert np.all(np.abs(bearing - math.pi / 4) <= math.pi / 4 + 1e-9)
    # the draws spread over the ranges, they are not a constant
    assert d.max() - d.min() > 4.0 and np.ptp(bearing) > 1.2


def test_candidates_respect_validity_and_can_be_none():
    rng = np.random.default_rng(1)
    cands = generate_candidates((0, 0), (10, 0), 5, rng, lambda x, y: y > 0.0)
    assert len(cands) == 5 and np.all(cands[:, 1] > 0)
    none = generate_candidates((0, 0), (10, 0), 5, rng, lambda x, y: False, max_draws=50)
    assert none.shape == (0, 2)


def test_performance_vector_means_over_all_tests():
    eta = performance_vector([Ep("success", 10, 12, 0.2), Ep("collision", 4, 5, 0.4)])
    np.testing.assert_allclose(eta, [0.5, 7.0, 8.5, 0.3])


def test_min_max_normalisation_eq23():
    eta = np.array([[1.0, 10.0, 5.0, 0.3], [0.0, 20.0, 5.0, 0.1], [0.5, 15.0, 5.0, 0.2]])
    out = normalise_min_max(eta)
    np.testing.assert_allclose(out[:, 0], [1.0, 0.0, 0.5])
    np.testing.assert_allclose(out[:, 1], [0.0, 1.0, 0.5])
    np.testing.assert_allclose(out[:, 2], [0.0, 0.0, 0.0])  # constant column
    np.testing.assert_allclose(out[:, 3], [1.0, 0.0, 0.5])


def test_difficulty_is_distance_to_current_eq24():
    norm = np.array([[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]])
    np.testing.assert_allclose(difficulties(norm), [1.0, 2.0])


def test_select_moderate_picks_middle_cluster_centre():
    # three well separated groups; the middle group is {1.0, 1.1, 1.3}, centre 1.133
    diff = np.array([0.1, 3.0, 1.0, 0.15, 1.3, 3.2, 1.1, 0.12])
    assert select_moderate(diff) == 6  # 1.1 is nearest the middle centre


def test_select_moderate_degenerate_cases():
    assert select_moderate(np.array([])) is None
    assert select_moderate(np.array([0.7, 0.7, 0.7])) == 0  # all equal: the first
    assert select_moderate(np.array([2.0, 1.0])) == 1  # fewer than 3: the easier of two
    assert select_moderate(np.array([0.5])) == 0
    assert select_moderate(np.array([3.0, 1.0, 2.0])) == 2  # exactly 3 distinct: the middle


def test_initial_goal_lies_towards_final():
    g = initial_goal((2, 2), (38, 58), 5.0, lambda x, y: True)
    assert math.dist(g, (2, 2)) == pytest.approx(5.0)
    blocked = initial_goal((2, 2), (38, 58), 5.0, lambda x, y: math.dist((x, y), (2, 2)) < 3.0)
    assert math.dist(blocked, (2, 2)) < 3.0


def _curriculum(**kw):
    cfg = CurriculumConfig(candidates=6, tests=2, **kw)
    return Curriculum((0.0, 0.0), (40.0, 0.0), lambda x, y: True, cfg, seed=3)


def test_curriculum_stage_advances_to_moderate_candidate():
    cur = _curriculum()
    assert cur.goal == pytest.approx((5.0, 0.0))
    for _ in range(7):
        cur.observe("success")
    cur.observe("collision")
    assert not cur.ready
    cur.observe("success")
    assert not cur.ready  # 8 of 9 seen, window of 10 not full
    assert cur.observe("success")
    seen = {}

    def test_fn(goals):
        seen["goals"] = goals.copy()
        # difficulty grows with the distance from the current goal
        out = []
        for g in goals:
            d = math.dist(g, cur.goal)
            out.append([Ep("success" if d < 7.5 else "collision", d, d, 0.1)] * 2)
        return out

    new = cur.next_goal(test_fn)
    assert cur.stage == 1 and len(cur.history) == 0
    assert seen["goals"].shape == (7, 2) and tuple(seen["goals"][0]) == pytest.approx((5.0, 0.0))
    diff = np.array(cur.last_selection["difficulty"])
    pick = cur.last_selection["pick"]
    assert new == pytest.approx(tuple(seen["goals"][1 + pick]))
    # neither the easiest nor the hardest candidate
    assert diff.min() < diff[pick] < diff.max()


def test_curriculum_final_target_rule_and_stale_episodes():
    cur = _curriculum(initial_goal_distance=31.0)
    cur.observe("success", goal=(1.0, 1.0))  # an episode for another goal: ignored
    assert len(cur.history) == 0
    for _ in range(10):
        cur.observe("success")
    assert cur.next_goal(lambda goals: pytest.fail("no test near the final target")) == (40.0, 0.0)
    assert cur.at_final


def test_curriculum_no_valid_candidate_keeps_goal():
    cfg = CurriculumConfig(candidates=4, max_draws=20)
    ok = {"flag": True}
    cur = Curriculum((0, 0), (40, 0), lambda x, y: ok["flag"], cfg, seed=0)
    ok["flag"] = False
    before = cur.goal
    for _ in range(10):
        cur.observe("success")
    assert cur.next_goal(lambda goals: pytest.fail("nothing to test")) == before
    assert cur.stage == 0 and not cur.ready


def test_curriculum_state_round_trip():
    cur = _curriculum()
    for o in ["success", "collision", "success"]:
        cur.observe(o)
    other = _curriculum()
    other.load_state_dict(cur.state_dict())
    assert other.goal == cur.goal and list(other.history) == list(cur.history)
    assert other.rng.random() == cur.rng.random()


def test_stall_guard_reselects_from_the_previous_goal():
    cfg = CurriculumConfig(candidates=4, tests=1, max_stage_episodes=20)
    cur = Curriculum((0.0, 0.0), (40.0, 0.0), lambda x, y: True, cfg, seed=5)

    def test_fn(goals):
        return [[Ep("success", math.dist(g, cur.goal), 1.0, 0.1)] for g in goals]

    first = cur.goal
    for _ in range(10):
        cur.observe("success")
    stuck = cur.next_goal(test_fn)
    assert cur.previous_goal == first
    for _ in range(19):
        cur.observe("timeout")
    assert not cur.stalled
    cur.observe("timeout")
    assert cur.stalled
    new = cur.reselect(test_fn)
    assert new != stuck and cur.previous_goal == first
    assert 5.0 - 1e-9 <= math.dist(new, first) <= 10.0 + 1e-9
    assert "stalled" in cur.last_selection["rule"] and not cur.stalled


def test_stall_guard_off_by_default():
    cur = _curriculum()
    for _ in range(10):
        cur.observe("success")
    cur.next_goal(lambda goals: [[Ep("success", 1.0, 1.0, 0.1)] * 2 for _ in goals])
    for _ in range(500):
        cur.observe("timeout")
    assert not cur.stalled


def test_replay_visited_draws_from_all_stage_goals_after_the_final():
    cfg = CurriculumConfig(candidates=3, tests=1, replay_visited=True, initial_goal_distance=25.0)
    cur = Curriculum((0.0, 0.0), (40.0, 0.0), lambda x, y: True, cfg, seed=2)
    rng = np.random.default_rng(0)
    assert cur.episode_goal(rng) == cur.goal  # before the final target: the current goal
    for _ in range(10):
        cur.observe("success")
    cur.next_goal(lambda goals: [[Ep("success", math.dist(g, cur.goal), 1.0, 0.1)] for g in goals])
    for _ in range(10):
        cur.observe("success")
    assert cur.next_goal(lambda goals: pytest.fail("no test")) == (40.0, 0.0)
    drawn = {cur.episode_goal(rng) for _ in range(200)}
    assert drawn == set(cur.visited) and len(drawn) == 3


def test_replay_fraction_mixes_earlier_goals_before_the_final():
    cfg = CurriculumConfig(candidates=3, tests=1, replay_fraction=0.3)
    cur = Curriculum((0.0, 0.0), (40.0, 0.0), lambda x, y: True, cfg, seed=2)
    first = cur.goal
    for _ in range(10):
        cur.observe("success")
    cur.next_goal(lambda goals: [[Ep("success", math.dist(g, cur.goal), 1.0, 0.1)] for g in goals])
    rng = np.random.default_rng(0)
    draws = [cur.episode_goal(rng) for _ in range(2000)]
    share = sum(d == first for d in draws) / len(draws)
    assert share == pytest.approx(0.3, abs=0.04)
    assert set(draws) == {first, cur.goal}
