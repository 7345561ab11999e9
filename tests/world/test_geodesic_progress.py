"""Geodesic progress: the goal-distance field and the r_g it gives in the env."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sesn.env import FactoryNavEnv
from sesn.reward import RewardParams
from sesn.world.family import WorldFamily
from sesn.world.geodesic import reachability_of
from sesn.world.layouts import LayoutError, generate_layout


def test_field_follows_the_path_round_the_wall() -> None:
    scn = generate_layout("gap", 3)
    reach = reachability_of(scn)
    assert reachability_of(scn) is reach  # one per scenario object
    field = reach.goal_distance(scn.goal)
    path = reach.path_length(scn.start, scn.goal)
    assert field(*scn.start[:2]) == pytest.approx(path, abs=0.15)
    assert field(*scn.start[:2]) > math.dist(scn.start[:2], scn.goal) + 1.0
    assert field(*scn.goal) < 0.15
    # finite and continuous everywhere, also inside the inflation next to walls
    assert np.isfinite(field.values).all()
    x0, y0, x1, y1 = scn.bounds
    xs = np.linspace(x0 + 0.3, x1 - 0.3, 200)
    steps = np.abs(np.diff([field(x, scn.start[1]) for x in xs]))
    assert steps.max() < 2.0 * (xs[1] - xs[0]) + 1e-9


def _first_step_r_e(progress: str, scn, action) -> tuple[float, tuple[float, float]]:
    env = FactoryNavEnv(scn, preference=(0.4, 0.4, 0.2),
                        reward_params=RewardParams(progress=progress))
    env.reset(seed=5)
    _, _, _, _, info = env.step(np.asarray(action, dtype=np.float32))
    pose = env.unwrapped._core.world.pose[0]
    return float(info["vector_reward"][1]), (float(pose[0]), float(pose[1]))


def test_env_rewards_geodesic_progress_and_keeps_the_rest_of_r_e() -> None:
    scn = generate_layout("gap", 3)
    action = (1.0, 0.3)
    straight, p1 = _first_step_r_e("straight", scn, action)
    geodesic, q1 = _first_step_r_e("geodesic", scn, action)
    assert p1 == q1  # same world, same step
    p0 = scn.start[:2]
    gamma = RewardParams().gamma_g
    field = reachability_of(scn).goal_distance(scn.goal)
    straight_rg = gamma * (math.dist(p0, scn.goal) - math.dist(p1, scn.goal))
    geodesic_rg = gamma * (field(*p0) - field(*p1))
    assert geodesic - straight == pytest.approx(geodesic_rg - straight_rg, abs=1e-4)


def test_set_goal_retargets_the_geodesic_field() -> None:
    scn = generate_layout("gap", 3)
    env = FactoryNavEnv(scn, preference=(0.4, 0.4, 0.2),
                        reward_params=RewardParams(progress="geodesic"))
    env.reset(seed=1)
    core = env.unwrapped._core
    goal = (scn.start[0] + 1.0, scn.start[1])
    env.set_goal(goal)
    assert core.dist[0] == pytest.approx(1.0, abs=0.2)


def test_unknown_progress_measure_is_rejected() -> None:
    with pytest.raises(ValueError, match="progress must be one of"):
        RewardParams(progress="manhattan")


def test_kind_weights_shift_the_episode_mix() -> None:
    family = WorldFamily(["gap", "open"], pool_size=4, kind_weights={"gap": 3.0})
    rng = np.random.default_rng(0)
    kinds = [family.draw(rng)[0].name.split("-")[1] for _ in range(200)]
    share = kinds.count("gap") / len(kinds)
    assert 0.65 < share < 0.85  # 3 : 1
    with pytest.raises(LayoutError, match="not among the family's kinds"):
        WorldFamily(["gap"], 4, kind_weights={"maze": 1.0})
    with pytest.raises(LayoutError, match="finite and >= 0"):
        WorldFamily(["gap", "open"], 4, kind_weights={"gap": -1.0})
