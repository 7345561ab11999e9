"""TD3 (Fujimoto et al. 2018), conditioned on the preference w when ``use_preference`` is set.

SESN is this agent with ``use_preference=True``: actor pi(s, w) and twin critics Q(s, a, w) read w
from the observation, and the reward of a sample is w . r (Algorithm 1, lines 26-32). The TD3
baseline is the same agent with ``use_preference=False`` trained on the fixed preference.
DDPG (the paper's other baseline) is a configuration of it, ``ddpg_config()``: one critic, no
target policy smoothing, actor and targets stepped after every critic step.

``critic = "vector"`` (our addition, as in CAPQL / PD-MORL / Envelope Q-learning) makes each
critic Q(s, a, w) in R^3, one value per objective, trained on the vector reward r; the target
takes, per sample, the twin whose scalarised value w . Q' is the smaller, and the actor
maximises w . Q. ``scalar`` (the paper) trains Q on w . r.

``teacher_weight`` > 0 (our addition, set by the trainer from ``run.teacher_*``) adds to the
actor loss an imitation term of the teacher's stored actions, scaled by the batch's mean |Q| so
that the weight means the same whatever the reward scale (as TD3+BC, Fujimoto & Gu 2021).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import torch
from torch.nn import functional as F

from sesn.agents.networks import Actor, Critics, NetworkConfig, polyak_update
from sesn.training.buffer import Batch


@dataclass
class TD3Config:
    """Hyper-parameters of TD3 (defaults: the paper's Table 1 where it gives one)."""

    network: NetworkConfig = field(default_factory=NetworkConfig)
    """Actor and critic sizes."""
    gamma: float = 0.99
    """Discount factor (Table 1)."""
    lr_actor: float = 3e-4
    """Actor learning rate (Table 1)."""
    lr_critic: float = 3e-4
    """Critic learning rate (Table 1)."""
    tau: float = 0.005
    """Polyak rate of each target update (not in Table 1; the TD3 paper's value)."""
    target_noise: float = 0.2
    """Std of the target policy smoothing noise (Table 1 "noise scale factor")."""
    noise_clip: float = 0.5
    """Clip of the target smoothing noise (the TD3 paper's value)."""
    actor_update_every: int = 5
    """Delayed policy update: one actor step per this many critic steps (Table 1: 5)."""
    actor_target_every: int = 5
    """Actor target update period in critic steps (Table 1: 5)."""
    critic_target_every: int = 10
    """Critic target update period in critic steps (Table 1: 10)."""
    grad_clip: float = 0.0
    """Clip gradient norms to this value (0 = no clipping)."""
    n_critics: int = 2
    """Critics whose minimum is the target (TD3: 2, clipped double Q; DDPG: 1)."""
    critic: str = "scalar"
    """``scalar``: Q of w . r (the paper); ``vector``: Q in R^3 of r, the actor maximises w . Q."""

    def __post_init__(self) -> None:
        if self.critic not in CRITIC_KINDS:
            raise ValueError(f"td3.critic must be one of {CRITIC_KINDS}, got {self.critic!r}")
        if self.n_critics < 1:
            raise ValueError(f"td3.n_critics must be at least 1, got {self.n_critics}")
        for name in ("actor_update_every", "actor_target_every", "critic_target_every"):
            if getattr(self, name) < 1:
                raise ValueError(f"td3.{name} must be at least 1, got {getattr(self, name)}")


CRITIC_KINDS = ("scalar", "vector")


def ddpg_config(network: NetworkConfig | None = None, **overrides: object) -> TD3Config:
    """DDPG (Lillicrap et al. 2016) as TD3 settings: one critic, no target smoothing, no delays.

    Its defaults are the shared values of Table 1 with the TD3 paper's tau; the baseline does
    not see w. Exploration noise on behaviour actions is the trainer's (the paper's "no noise"
    for DDPG refers to TD3's target smoothing noise)."""
    cfg = TD3Config(network=network or NetworkConfig(use_preference=False), n_critics=1,
                    target_noise=0.0, noise_clip=0.0, actor_update_every=1,
                    actor_target_every=1, critic_target_every=1)
    for key, value in overrides.items():
        setattr(cfg, key, value)
    cfg.__post_init__()
    return cfg


class TD3:
    """Twin critics, clipped double Q, target policy smoothing, delayed actor and targets."""

    def __init__(self, cfg: TD3Config, device: str = "cpu") -> None:
        self.cfg = cfg
        self.device = torch.device(device)
        self.actor = Actor(cfg.network).to(self.device)
        self.vector = cfg.critic == "vector"
        self.critic = Critics(cfg.network, cfg.n_critics, 3 if self.vector else 1).to(self.device)
        self.actor_target = copy.deepcopy(self.actor).requires_grad_(False)
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=cfg.lr_actor)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=cfg.lr_critic)
        self.updates = 0
        self.teacher_weight = 0.0
        """Weight of the imitation term of the actor loss (set by the trainer's schedule)."""

    @torch.no_grad()
    def act(self, obs: torch.Tensor) -> torch.Tensor:
        """Deterministic action for a batch of observations (B, OBS_DIM)."""
        return self.actor(obs)

    def update(self, batch: Batch) -> dict[str, float]:
        """One critic step, and the delayed actor / target steps when they are due."""
        cfg = self.cfg
        self.updates += 1
        q = self.critic(batch.obs, batch.action)
        target = self._target(batch)
        critic_loss = F.mse_loss(q, target.expand_as(q), reduction="none")
        critic_loss = critic_loss.reshape(q.shape[0], -1).mean(dim=1).sum()
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        if cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(self.critic.parameters(), cfg.grad_clip)
        self.critic_opt.step()
        metrics = {"critic_loss": critic_loss.item(),
                   "q_mean": self._scalar(q, batch).mean().item()}

        if self.updates % cfg.actor_update_every == 0:
            self.critic.requires_grad_(False)
            pi = self.actor(batch.obs)
            q_pi = self._scalar(self.critic(batch.obs, pi)[:1], batch)
            actor_loss = -q_pi.mean()
            if self.teacher_weight > 0.0 and batch.teacher is not None:
                gap = self._teacher_gap(pi, batch.teacher)
                if gap is not None:
                    actor_loss = actor_loss + (self.teacher_weight * q_pi.abs().mean().detach()
                                               * gap)
                    metrics["teacher_gap"] = gap.item()
            self.critic.requires_grad_(True)
            self.actor_opt.zero_grad(set_to_none=True)
            actor_loss.backward()
            if cfg.grad_clip > 0:
                torch.nn.utils.clip_grad_norm_(self.actor.parameters(), cfg.grad_clip)
            self.actor_opt.step()
            metrics["actor_loss"] = actor_loss.item()
        if self.updates % cfg.actor_target_every == 0:
            polyak_update(self.actor, self.actor_target, cfg.tau)
        if self.updates % cfg.critic_target_every == 0:
            polyak_update(self.critic, self.critic_target, cfg.tau)
        return metrics

    @staticmethod
    def _teacher_gap(pi: torch.Tensor, teacher: torch.Tensor) -> torch.Tensor | None:
        """Mean squared distance between the actor's and the teacher's actions over the
        samples that have a teacher action (None when none has)."""
        known = torch.isfinite(teacher).all(dim=-1)
        if not bool(known.any()):
            return None
        return ((pi[known] - teacher[known]) ** 2).sum(dim=-1).mean()

    def _scalar(self, q: torch.Tensor, batch: Batch) -> torch.Tensor:
        """(n, B) scalarised values: q itself, or w . q for a vector critic."""
        if not self.vector:
            return q
        if batch.pref is None:
            raise ValueError("a vector critic needs batches with vector_reward and pref")
        return (q * batch.pref).sum(dim=-1)

    @torch.no_grad()
    def _target(self, batch: Batch) -> torch.Tensor:
        """r + gamma (1 - done) Q'(s', a'), a' the target actor's (smoothed) action; the
        smallest of the target critics (by w . Q' for a vector critic)."""
        cfg = self.cfg
        next_action = self.actor_target(batch.next_obs)
        if cfg.target_noise > 0:
            noise = (torch.randn_like(next_action) * cfg.target_noise).clamp(
                -cfg.noise_clip, cfg.noise_clip)
            next_action = (next_action + noise).clamp(-1.0, 1.0)
        next_q = self.critic_target(batch.next_obs, next_action)
        not_done = 1.0 - batch.done
        if not self.vector:
            return batch.reward + cfg.gamma * not_done * next_q.min(dim=0).values
        if batch.vector_reward is None or batch.pref is None:
            raise ValueError("a vector critic needs batches with vector_reward and pref")
        pick = self._scalar(next_q, batch).argmin(dim=0)  # (B,) index of the smaller twin
        chosen = next_q[pick, torch.arange(next_q.shape[1])]
        return batch.vector_reward + cfg.gamma * not_done.unsqueeze(-1) * chosen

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
