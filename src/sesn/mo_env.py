"""The factory world for multi-objective RL: ``MOFactoryNavEnv``, registered as
``sesn/FactoryNav-mo-v0`` (MO-Gymnasium's API: the reward of ``step`` is a vector).

It is ``FactoryNavEnv`` with one change of contract: ``step`` returns the vector reward
r = [r_s, r_e, r_m] (eq. 13) itself, float32 of shape (3,), instead of w . r, and the env declares
``reward_space`` / ``reward_dim`` as MO-Gymnasium's envs do, so its wrappers
(``LinearReward``, ``MORecordEpisodeStatistics``, ``MOSyncVectorEnv``, ...) and any MORL library
built on them work unchanged. This module does not import mo_gymnasium: the env is plain
Gymnasium, and ``mo_gymnasium.make("sesn/FactoryNav-mo-v0")`` finds it through Gymnasium's
registry once ``sesn`` is imported.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from sesn import reward as _reward
from sesn.env import FactoryNavEnv
from sesn.reward import RewardParams
from sesn.world.robot import DT, V_MAX

REWARD_DIM = 3
"""Number of objectives: [r_s, r_e, r_m] = safety, efficiency, smoothness."""


def reward_bounds(params: RewardParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) float64 (3,): bounds that every single step's r = [r_s, r_e, r_m] respects.

    r_s = r_c + r_vl with r_c in [R_COLLISION, 0] (eq. 14; the ``people`` comfort variant takes
    the worse of two such terms) and r_vl in {R_SPEED_LIMIT, 0} (eq. 15).
    r_e = r_p + r_g + r_ve with r_p = R_LIVING, r_ve in {R_SLOW, 0} (eq. 17) and
    r_g = gamma_g (d(t-1) - d(t)) (eq. 16): the robot moves v DT <= V_MAX DT per step (unicycle
    step of length v DT, v clipped to [0, V_MAX]), so by the triangle inequality
    |d(t-1) - d(t)| <= V_MAX DT. r_m = r_mv + r_mphi with each in {R_JERK, 0} (eqs. 18-19).
    The low row times the step limit is ``sesn.evaluation.default_ref_point``.
    """
    p = params or RewardParams()
    reach = p.gamma_g * V_MAX * DT
    low = np.array([_reward.R_COLLISION + _reward.R_SPEED_LIMIT,
                    _reward.R_LIVING + _reward.R_SLOW - reach,
                    2.0 * _reward.R_JERK])
    high = np.array([0.0, _reward.R_LIVING + reach, 0.0])
    return low, high


def _outward_float32(low: np.ndarray, high: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The bounds as float32, rounded outwards where float32 cannot hold them exactly."""
    lo, hi = low.astype(np.float32), high.astype(np.float32)
    lo = np.where(lo > low, np.nextafter(lo, np.float32(-np.inf)), lo).astype(np.float32)
    hi = np.where(hi < high, np.nextafter(hi, np.float32(np.inf)), hi).astype(np.float32)
    return lo, hi


class MOFactoryNavEnv(FactoryNavEnv):
    """``FactoryNavEnv`` whose reward is the vector r; registered as ``sesn/FactoryNav-mo-v0``.

    Same constructor arguments, reset options, observation, action, dynamics, episode ends and
    seeding as ``FactoryNavEnv`` (same seed and actions: the same episode). Differences:

    * ``step`` returns r = [r_s, r_e, r_m] as the reward, np.float32 of shape (3,);
      ``info["vector_reward"]`` still holds the same r (float64).
    * ``reward_space``: a Box (3,) float32 with the per-step bounds of ``reward_bounds`` for
      this env's ``RewardParams``; ``reward_dim`` = 3.
    * The end-of-episode ``EpisodeMetrics`` is ``info["episode_metrics"]``, not
      ``info["episode"]``: MO-Gymnasium's ``MORecordEpisodeStatistics`` (single and vector)
      writes its return statistics to ``info["episode"]`` and refuses to overwrite a key that is
      already there.

    The preference w: a MORL library scalarises (or not) with its own weights, but the policy
    input of this project carries w: the observation's PREF slice still holds the w of the
    episode, sampled at every reset from the paper range unless the ``preference`` constructor
    argument or the reset option ``"preference"`` gives it (``reset`` also returns it as
    ``info["preference"]``). A library that conditions on its own weights should pass them in
    that way, so the observed w is the one it scalarises with.
    """

    reward_space: gym.spaces.Box
    reward_dim: int

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        params = self._kwargs["reward_params"]
        assert isinstance(params, RewardParams)
        low, high = _outward_float32(*reward_bounds(params))
        self.reward_space = gym.spaces.Box(low=low, high=high, shape=(REWARD_DIM,),
                                           dtype=np.float32)
        self.reward_dim = REWARD_DIM

    def step(self, action: np.ndarray  # type: ignore[override]
             ) -> tuple[np.ndarray, np.ndarray, bool, bool, dict[str, Any]]:
        obs, _, terminated, truncated, info = super().step(action)
        if "episode" in info:
            info["episode_metrics"] = info.pop("episode")
        # the world computes r in float32 (FactoryNavEnv widens it), so this is exact
        r = np.asarray(info["vector_reward"], dtype=np.float32)
        return obs, r, terminated, truncated, info
