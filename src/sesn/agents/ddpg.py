"""DDPG (Lillicrap et al. 2016), the paper's first baseline (Sec. 5.1).

One critic, no target policy smoothing, no delayed updates: actor and both targets step after
every critic step. It trains on the scalar reward of the fixed preference [0.5, 0.4, 0.1] and,
built with ``use_preference=False``, does not see w. Exploration noise on the behaviour actions
is the trainer's (the paper's "no noise" refers to the target smoothing noise of TD3).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import torch
from torch.nn import functional as F

from sesn.agents.networks import Actor, Critics, NetworkConfig, polyak_update
from sesn.training.buffer import Batch


@dataclass
class DDPGConfig:
    """Hyper-parameters of DDPG (shared values from the paper's Table 1)."""

    network: NetworkConfig = field(default_factory=lambda: NetworkConfig(use_preference=False))
    """Actor and critic sizes."""
    gamma: float = 0.99
    """Discount factor (Table 1)."""
    lr_actor: float = 3e-4
    """Actor learning rate (Table 1)."""
    lr_critic: float = 3e-4
    """Critic learning rate (Table 1)."""
    tau: float = 0.005
    """Polyak rate of the target updates."""
    grad_clip: float = 0.0
    """Clip gradient norms to this value (0 = no clipping)."""


class DDPG:
    """Deterministic policy gradient with one critic and soft target networks."""

    def __init__(self, cfg: DDPGConfig, device: str = "cpu") -> None:
        self.cfg = cfg
        self.device = torch.device(device)
        self.actor = Actor(cfg.network).to(self.device)
        self.critic = Critics(cfg.network, 1).to(self.device)
        self.actor_target = copy.deepcopy(self.actor).requires_grad_(False)
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=cfg.lr_actor)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=cfg.lr_critic)
        self.updates = 0

    @torch.no_grad()
    def act(self, obs: torch.Tensor) -> torch.Tensor:
        """Deterministic action for a batch of observations (B, OBS_DIM)."""
        return self.actor(obs)

    def update(self, batch: Batch) -> dict[str, float]:
        """One critic step, one actor step, one soft update of both targets."""
        cfg = self.cfg
        self.updates += 1
        with torch.no_grad():
            next_q = self.critic_target(batch.next_obs, self.actor_target(batch.next_obs))[0]
            target = batch.reward + cfg.gamma * (1.0 - batch.done) * next_q
        q = self.critic(batch.obs, batch.action)[0]
        critic_loss = F.mse_loss(q, target)
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        if cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(self.critic.parameters(), cfg.grad_clip)
        self.critic_opt.step()

        self.critic.requires_grad_(False)
        actor_loss = -self.critic(batch.obs, self.actor(batch.obs))[0].mean()
        self.critic.requires_grad_(True)
        self.actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        if cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(self.actor.parameters(), cfg.grad_clip)
        self.actor_opt.step()
        polyak_update(self.actor, self.actor_target, cfg.tau)
        polyak_update(self.critic, self.critic_target, cfg.tau)
        return {
            "critic_loss": critic_loss.item(),
            "actor_loss": actor_loss.item(),
            "q_mean": q.mean().item(),
        }

    def state_dict(self) -> dict:
        """Every tensor needed to continue training (see sesn.agents.checkpoint)."""
        return {
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "actor_target": self.actor_target.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "actor_opt": self.actor_opt.state_dict(),
            "critic_opt": self.critic_opt.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.actor_target.load_state_dict(state["actor_target"])
        self.critic_target.load_state_dict(state["critic_target"])
        self.actor_opt.load_state_dict(state["actor_opt"])
        self.critic_opt.load_state_dict(state["critic_opt"])
        self.updates = int(state["updates"])
