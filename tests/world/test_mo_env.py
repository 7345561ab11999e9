"""The MO-Gymnasium environment sesn/FactoryNav-mo-v0: MO-Gymnasium's own checks, the vector
reward and its bounds, and agreement with sesn/FactoryNav-v0."""

from __future__ import annotations

import math
import subprocess
import sys
import warnings
from typing import Any

import gymnasium as gym
import mo_gymnasium as mo_gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from mo_gymnasium.wrappers import LinearReward, MORecordEpisodeStatistics
from mo_gymnasium.wrappers.vector import MOSyncVectorEnv

import sesn  # noqa: F401  (registers the envs)
from sesn.env import GOAL, PREF, FactoryNavEnv, command_to_action
from sesn.evaluation import default_ref_point
from sesn.metrics import EpisodeMetrics
from sesn.mo_env import MOFactoryNavEnv, reward_bounds
from sesn.reward import R_COLLISION, R_JERK, R_LIVING, R_SLOW, R_SPEED_LIMIT, RewardParams
from sesn.world.robot import DT, V_MAX

MO_ID = "sesn/FactoryNav-mo-v0"
W = np.array([0.5, 0.4, 0.1])


def _heading(obs: np.ndarray, away: bool = False) -> np.ndarray:
    """Full speed, steering at the goal (or straight away from it)."""
    angle = obs[GOAL.start + 1] * math.pi
    if away:
        angle = (angle + 2.0 * math.pi) % (2.0 * math.pi) - math.pi
    return command_to_action(V_MAX, float(np.clip(2.0 * angle, -1.0, 1.0)))


def _check_reward(env: gym.Env, r: Any, info: dict[str, Any]) -> None:
    assert isinstance(r, np.ndarray) and r.shape == (3,) and r.dtype == np.float32
    assert env.unwrapped.reward_space.contains(r), r  # type: ignore[attr-defined]
    np.testing.assert_array_equal(r, info["vector_reward"])


def test_mo_make_and_reward_space() -> None:
    env = mo_gym.make(MO_ID)
    u = env.unwrapped
    assert isinstance(u, MOFactoryNavEnv)
    assert u.reward_dim == 3
    space = u.reward_space
    assert isinstance(space, gym.spaces.Box)
    assert space.shape == (3,) and space.dtype == np.float32
    reach = RewardParams().gamma_g * V_MAX * DT
    np.testing.assert_array_equal(space.low, [R_COLLISION + R_SPEED_LIMIT,
                                              R_LIVING + R_SLOW - reach, 2 * R_JERK])
    np.testing.assert_array_equal(space.high, [0.0, R_LIVING + reach, 0.0])
    np.testing.assert_array_equal(space.low, [-20.0, -8.0, -4.0])
    np.testing.assert_array_equal(space.high, [0.0, 1.0, 0.0])
    # the hypervolume reference point is the per-step minimum over an episode
    step_limit = u.scenario.step_limit
    np.testing.assert_allclose(step_limit * space.low, default_ref_point(step_limit))
    # the bounds follow the env's RewardParams (gamma_g scales r_g)
    params = RewardParams(gamma_g=5.0)
    other = mo_gym.make(MO_ID, reward_params=params).unwrapped
    assert isinstance(other, MOFactoryNavEnv)
    low, high = reward_bounds(params)
    assert other.reward_space.low[1] <= low[1] and other.reward_space.high[1] >= high[1]
    assert high[1] == pytest.approx(R_LIVING + 5.0 * V_MAX * DT)
    env.close()


def test_mo_gymnasium_env_checker() -> None:
    """MO-Gymnasium's own test of its envs: Gymnasium's check_env on LinearReward(env)."""
    env = mo_gym.make(MO_ID)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*is different from the unwrapped version")
        check_env(LinearReward(env.unwrapped, weight=W))
    env.close()


def test_vector_reward_within_bounds_on_difficult() -> None:
    env = mo_gym.make(MO_ID, scenario="difficult")
    env.reset(seed=3)
    env.action_space.seed(3)
    episodes = 0
    for _ in range(300):
        _, r, term, trunc, info = env.step(env.action_space.sample())
        _check_reward(env, r, info)
        if term or trunc:
            episodes += 1
            assert isinstance(info["episode_metrics"], EpisodeMetrics)
            assert "episode" not in info
            env.reset()
    # full speed at the goal and away from it: r_e reaches its bounds' neighbourhood
    for away in (False, True):
        obs, _ = env.reset(seed=4)
        for _ in range(40):
            obs, r, term, trunc, info = env.step(_heading(obs, away))
            _check_reward(env, r, info)
            if term or trunc:
                break
    env.close()


def test_progress_reward_reaches_its_bound_and_stays_inside() -> None:
    """Straight at the goal in the empty room r_g is gamma_g V_MAX DT: r_e sits on its maximum."""
    env = mo_gym.make(MO_ID, scenario="empty", preference=tuple(W))
    obs, _ = env.reset(seed=0)
    best = -np.inf
    for _ in range(300):
        obs, r, term, trunc, info = env.step(_heading(obs))
        _check_reward(env, r, info)
        best = max(best, float(np.asarray(r)[1]))
        if term or trunc:
            break
    u = env.unwrapped
    assert isinstance(u, MOFactoryNavEnv)
    assert best == pytest.approx(float(u.reward_space.high[1]), abs=1e-4)
    env.close()


def test_linear_reward_equals_the_scalar_env() -> None:
    """LinearReward(w) over the MO env is FactoryNav-v0's reward, same seed and actions."""
    scalar = gym.make("sesn/FactoryNav-v0", scenario="difficult")
    mo = LinearReward(mo_gym.make(MO_ID, scenario="difficult"))
    actions = np.random.default_rng(5).uniform(-1, 1, size=(250, 2)).astype(np.float32)
    obs_s, info_s = scalar.reset(seed=7)
    obs_m, info_m = mo.reset(seed=7)
    np.testing.assert_array_equal(obs_s, obs_m)
    np.testing.assert_array_equal(info_s["preference"], info_m["preference"])
    mo.set_weight(info_m["preference"])  # the w sampled at reset, also in obs[PREF]
    np.testing.assert_allclose(obs_m[PREF], info_m["preference"], rtol=1e-6)
    for k, a in enumerate(actions):
        obs_s, r_s, term_s, trunc_s, info_s = scalar.step(a)
        obs_m, r_m, term_m, trunc_m, info_m = mo.step(a)
        assert isinstance(r_s, float)  # FactoryNav-v0 is unchanged: a scalar
        assert r_m == pytest.approx(r_s, rel=1e-12, abs=1e-12)
        np.testing.assert_array_equal(obs_s, obs_m)
        np.testing.assert_array_equal(info_s["vector_reward"], info_m["vector_reward"])
        assert (term_s, trunc_s) == (term_m, trunc_m)
        if term_s or trunc_s:
            assert "episode" in info_s and "episode" not in info_m
            obs_s, info_s = scalar.reset(seed=100 + k)
            obs_m, info_m = mo.reset(seed=100 + k)
            mo.set_weight(info_m["preference"])
    scalar.close()
    mo.close()


def test_preference_passes_through() -> None:
    env = mo_gym.make(MO_ID, preference=(0.2, 0.7, 0.1))
    obs, info = env.reset(seed=0)
    np.testing.assert_allclose(obs[PREF], [0.2, 0.7, 0.1], rtol=1e-6)
    np.testing.assert_allclose(info["preference"], [0.2, 0.7, 0.1])
    obs, info = env.reset(seed=0, options={"preference": (0.6, 0.3, 0.1)})
    np.testing.assert_allclose(obs[PREF], [0.6, 0.3, 0.1], rtol=1e-6)
    obs, _, _, _, _ = env.step(np.zeros(2, np.float32))
    np.testing.assert_allclose(obs[PREF], [0.6, 0.3, 0.1], rtol=1e-6)
    env.close()


def test_seeded_rollouts_are_identical() -> None:
    envs = [mo_gym.make(MO_ID) for _ in range(2)]
    firsts = [e.reset(seed=0)[0] for e in envs]
    np.testing.assert_array_equal(*firsts)
    envs[0].action_space.seed(0)
    for _ in range(50):
        a = envs[0].action_space.sample()
        (o1, r1, t1, u1, _), (o2, r2, t2, u2, _) = (e.step(a) for e in envs)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(r1, r2)
        assert (t1, u1) == (t2, u2)
        if t1 or u1:
            for e in envs:
                e.reset(seed=0)


def test_mo_record_episode_statistics() -> None:
    env = MORecordEpisodeStatistics(mo_gym.make(MO_ID), gamma=0.99)
    env.reset(seed=1)
    env.action_space.seed(1)
    total = np.zeros(3)
    steps = 0
    while steps < 1500:
        _, r, term, trunc, info = env.step(env.action_space.sample())
        total += r
        steps += 1
        if term or trunc:
            break
    assert term or trunc
    stats, metrics = info["episode"], info["episode_metrics"]
    assert stats["l"] == steps == metrics.steps
    np.testing.assert_allclose(stats["r"], total, rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(stats["r"], metrics.vector_return, rtol=1e-5, atol=1e-4)
    env.close()


def test_mo_sync_vector_env() -> None:
    envs = MOSyncVectorEnv([lambda: mo_gym.make(MO_ID) for _ in range(2)])  # type: ignore[arg-type]
    envs.reset(seed=0)
    _, rewards, _, _, _ = envs.step(envs.action_space.sample())
    assert rewards.shape == (2, 3) and rewards.dtype == np.float32
    envs.close()


def test_plain_gymnasium_make_and_scalar_env_unchanged() -> None:
    env = gym.make(MO_ID)
    env.reset(seed=0)
    _, r, _, _, _ = env.step(np.zeros(2, np.float32))
    assert np.asarray(r).shape == (3,)
    scalar = gym.make("sesn/FactoryNav-v0")
    assert type(scalar.unwrapped) is FactoryNavEnv
    assert not hasattr(scalar.unwrapped, "reward_space")
    scalar.reset(seed=0)
    _, r0, _, _, _ = scalar.step(np.zeros(2, np.float32))
    assert isinstance(r0, float)


def test_import_sesn_registers_without_mo_gymnasium() -> None:
    code = ("import sys, gymnasium as gym, sesn; "
            "assert 'mo_gymnasium' not in sys.modules and 'sesn.mo_env' not in sys.modules; "
            "assert {'sesn/FactoryNav-v0', 'sesn/FactoryNav-mo-v0'} <= set(gym.registry); "
            "import mo_gymnasium as mo; "
            "assert mo.make('sesn/FactoryNav-mo-v0').unwrapped.reward_dim == 3")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
