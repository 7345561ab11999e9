"""Replay buffer that keeps the vector reward, so a sample can be relabelled with another w.

A transition is (s, a, r, s', terminated) with r = [r_s, r_e, r_m] (eq. 13). The preference w the
episode ran with is part of s and s' (the PREF slice of the observation), so the tuple is the
paper's (s, a, r, w, s') without a second copy of w. ``sample`` scalarises r with the w of each
sample (eq. 20) and, for a ``relabel_fraction`` of the batch, first replaces w in s and s' by a
fresh draw w' and scalarises with w' instead. This is sound because the world's dynamics and the
vector reward do not depend on w. SESN's fast config uses it (see docs/learning.md); paper.yaml
sets relabel_fraction 0, i.e. no relabelling.

Memory: float32 s and s' (2 x 388 x 4 B), action and the teacher's action (2 x 2 x 4 B), vector
reward (3 x 4 B) and a bool flag (1 B): 3133 bytes per transition, 4.70 GB (4.38 GiB) for Table
1's 1.5M transitions.
numpy allocates lazily, so an unfilled buffer costs only what it holds.
"""

from __future__ import annotations

import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch

from sesn.agents.networks import ACTION_DIM
from sesn.atomic import atomic_write
from sesn.observation import OBS_DIM, PRE_PEOPLE_OBS_DIM, PREF

PreferenceSampler = Callable[[np.random.Generator, int], np.ndarray]
"""(rng, n) -> (n, 3) preferences."""


class Batch(NamedTuple):
    """A mini-batch as torch tensors: ``reward`` is the scalarised w . r (B,), ``vector_reward``
    the same samples' r (B, 3) and ``pref`` their w (B, 3), both after relabelling and scaling
    (a vector-valued critic learns from these)."""

    obs: torch.Tensor
    action: torch.Tensor
    reward: torch.Tensor
    next_obs: torch.Tensor
    done: torch.Tensor
    vector_reward: torch.Tensor | None = None
    pref: torch.Tensor | None = None
    teacher: torch.Tensor | None = None
    """The teacher's action in each state (B, 2); NaN rows where none was stored."""

    def to(self, device: torch.device | str) -> Batch:
        """The same batch with every tensor on ``device``."""
        def move(t: torch.Tensor | None) -> torch.Tensor | None:
            return None if t is None else t.to(device, non_blocking=True)
        return Batch(self.obs.to(device), self.action.to(device), self.reward.to(device),
                     self.next_obs.to(device), self.done.to(device), move(self.vector_reward),
                     move(self.pref), move(self.teacher))


def bytes_per_transition(obs_dim: int = OBS_DIM) -> int:
    """Bytes that one stored transition takes."""
    return 2 * obs_dim * 4 + 2 * ACTION_DIM * 4 + 3 * 4 + 1


class ReplayBuffer:
    """Fixed-capacity ring buffer of transitions with vector rewards."""

    def __init__(self, capacity: int, obs_dim: int = OBS_DIM) -> None:
        if capacity <= 0:
            raise ValueError(f"replay capacity must be positive, got {capacity}")
        self.capacity = capacity
        self.obs = np.zeros((capacity, obs_dim), np.float32)
        self.next_obs = np.zeros((capacity, obs_dim), np.float32)
        self.action = np.zeros((capacity, ACTION_DIM), np.float32)
        self.teacher = np.full((capacity, ACTION_DIM), np.nan, np.float32)
        self.reward = np.zeros((capacity, 3), np.float32)
        self.terminated = np.zeros(capacity, np.bool_)
        self.pos = 0
        self.size = 0

    def __len__(self) -> int:
        return self.size

    def add(
        self,
        obs: np.ndarray,
        action: np.ndarray,
        vector_reward: np.ndarray,
        next_obs: np.ndarray,
        terminated: np.ndarray,
        teacher: np.ndarray | None = None,
    ) -> None:
        """Append a batch of transitions, each argument with a leading axis of length n
        (``teacher``: the teacher's actions in obs, NaN or None where there is none)."""
        n = len(obs)
        idx = (self.pos + np.arange(n)) % self.capacity
        self.obs[idx] = obs
        self.action[idx] = action
        self.reward[idx] = vector_reward
        self.next_obs[idx] = next_obs
        self.terminated[idx] = terminated
        self.teacher[idx] = np.nan if teacher is None else teacher
        self.pos = int((self.pos + n) % self.capacity)
        self.size = min(self.size + n, self.capacity)

    def sample(
        self,
        batch_size: int,
        rng: np.random.Generator,
        reward_scale: float = 1.0,
        relabel_fraction: float = 0.0,
        sampler: PreferenceSampler | None = None,
        relabel_keeps_teacher: bool = True,
    ) -> Batch:
        """Uniform mini-batch, reward = reward_scale * w . r with w from s (or relabelled).
        ``relabel_keeps_teacher`` False: relabelled samples lose their teacher action (NaN),
        for a teacher whose action depends on w."""
        idx = rng.integers(0, self.size, size=batch_size)
        obs = self.obs[idx]
        next_obs = self.next_obs[idx]
        n_relabel = int(round(relabel_fraction * batch_size))
        if n_relabel > 0:
            if sampler is None:
                raise ValueError("relabel_fraction > 0 needs a preference sampler")
            new_w = sampler(rng, n_relabel).astype(np.float32)
            obs[:n_relabel, PREF] = new_w
            next_obs[:n_relabel, PREF] = new_w
        teacher = self.teacher[idx]
        if n_relabel > 0 and not relabel_keeps_teacher:
            teacher[:n_relabel] = np.nan
        w = obs[:, PREF]
        vector = (reward_scale * self.reward[idx]).astype(np.float32)
        reward = np.einsum("ij,ij->i", w, vector)
        return Batch(
            torch.from_numpy(obs),
            torch.from_numpy(self.action[idx]),
            torch.from_numpy(reward.astype(np.float32)),
            torch.from_numpy(next_obs),
            torch.from_numpy(self.terminated[idx].astype(np.float32)),
            torch.from_numpy(vector),
            torch.from_numpy(np.ascontiguousarray(w)),
            torch.from_numpy(teacher),
        )

    def save(self, path: Path) -> None:
        """Write the filled part to ``path`` (.npz) atomically."""
        path = Path(path)
        n = self.size
        with atomic_write(path) as f:
            np.savez(
                f,
                obs=self.obs[:n],
                next_obs=self.next_obs[:n],
                action=self.action[:n],
                reward=self.reward[:n],
                terminated=self.terminated[:n],
                teacher=self.teacher[:n],
                pos=np.array(self.pos),
                capacity=np.array(self.capacity),
            )

    @classmethod
    def load(cls, path: Path, capacity: int | None = None) -> ReplayBuffer:
        """Read a buffer written by ``save``; raises ValueError naming the file if it is bad."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                arrays = {k: data[k] for k in
                          ("obs", "next_obs", "action", "reward", "terminated", "pos", "capacity")}
                if "teacher" in data:  # buffers written before the teacher existed have none
                    arrays["teacher"] = data["teacher"]
        except (OSError, KeyError, EOFError, ValueError, zipfile.BadZipFile) as exc:
            raise ValueError(f"{path}: not a readable replay buffer file ({exc})") from exc
        saved_capacity = int(arrays["capacity"])
        cap = saved_capacity if capacity is None else capacity
        if cap != saved_capacity:
            raise ValueError(
                f"{path}: replay buffer was saved with capacity {saved_capacity}, "
                f"the config asks for {cap}"
            )
        n = len(arrays["obs"])
        if arrays["obs"].ndim != 2 or n > cap:
            raise ValueError(f"{path}: replay buffer arrays have shape {arrays['obs'].shape}")
        width = arrays["obs"].shape[1]
        if width not in (OBS_DIM, PRE_PEOPLE_OBS_DIM):
            raise ValueError(f"{path}: replay buffer observations have {width} entries, "
                             f"expected {OBS_DIM} (or {PRE_PEOPLE_OBS_DIM}, before PEOPLE)")
        # files from before PEOPLE existed: their networks never read it, zeros fill it
        buf = cls(cap)
        buf.obs[:n, :width] = arrays["obs"]
        buf.next_obs[:n, :width] = arrays["next_obs"]
        for name in ("action", "reward", "terminated", "teacher"):
            if name in arrays:
                getattr(buf, name)[:n] = arrays[name]
        buf.size = n
        buf.pos = int(arrays["pos"])
        return buf
