"""Actor and critic networks for SESN and the baselines.

Both read the flat observation of ``sesn.env`` (OBS_DIM = 388, layout, slices and bounds in
``sesn.observation``):

    scan o_t (180) --min-pool [and max-pool]--> static branch (Linear + ReLU) --+
    scan diff z_t (180) -------> dynamic branch (Linear + ReLU) --+--> MLP --> head
    goal (2), velocity (2), [preference w (3)], [history (6)], [people (15)],
    [action (2), critic only] --------------------------------------------------------+

The dynamic branch sees the difference of the *pooled* scans, min_pool(o_t) - min_pool(o_{t-1}),
so pooling keeps z_t's meaning. Networks built with ``use_preference=False`` (the DDPG and TD3
baselines) drop w from their input; without ``use_history`` (the paper's networks and every
policy trained before HISTORY existed) they ignore the pose history, and without
``use_people`` the tracked people (PEOPLE). Every layer is an
``EnsembleLinear`` so the twin critics run as one batched matrix product; the actor is an
ensemble of one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn
from torch.nn import functional as F

from sesn.observation import (  # noqa: F401  (OBS_DIM: re-exported for the agents)
    GOAL_VEL,
    HISTORY,
    N_BEAMS,
    OBS_DIM,
    PEOPLE,
    PREF,
    SCAN,
    SCAN_DIFF,
)

ACTION_DIM = 2


@dataclass
class NetworkConfig:
    """Sizes of the actor and critic networks."""

    hidden: tuple[int, ...] = (256, 256)
    """Widths of the hidden layers after the feature extractor."""
    scan_features: int = 64
    """Width of each of the static and dynamic scan branches."""
    scan_pool: int = 1
    """Min-pool the 180 beams in groups of this size before the branches (1 = no pooling)."""
    scan_open: bool = False
    """Also feed the static branch the max-pooled scan (not in the paper): a min-pooled sector
    shows its nearest return only, so a doorway narrower than a sector is invisible beyond a few
    metres; the sector's farthest return shows the opening."""
    diff_scale: float = 10.0
    """Fixed normalisation of z_t: multiplied by this, then clipped to [-1, 1]."""
    use_preference: bool = True
    """Feed w to the networks (SESN); False for the single-objective baselines."""
    use_history: bool = False
    """Feed HISTORY (where the robot was 2, 6 and 18 s ago) to the networks (not in the
    paper: a memory for dead ends and loops)."""
    use_people: bool = False
    """Feed PEOPLE (the nearest people a tracker sees, /people on the graph) to the networks
    (not in the paper: the scan alone does not tell a person from a shelf)."""


class EnsembleLinear(nn.Module):
    """``n`` independent linear layers applied to input of shape (n, B, in) in one bmm."""

    def __init__(self, n: int, in_features: int, out_features: int) -> None:
        super().__init__()
        bound = 1.0 / math.sqrt(in_features)  # the nn.Linear default initialisation
        weight = torch.empty(n, in_features, out_features).uniform_(-bound, bound)
        self.weight = nn.Parameter(weight)
        self.bias = nn.Parameter(torch.empty(n, 1, out_features).uniform_(-bound, bound))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.baddbmm(self.bias, x, self.weight)


class Trunk(nn.Module):
    """Feature extractor plus MLP, ``n`` copies side by side; returns (n, B, out_dim)."""

    def __init__(self, cfg: NetworkConfig, n: int, extra_inputs: int, out_dim: int) -> None:
        super().__init__()
        if N_BEAMS % cfg.scan_pool:
            raise ValueError(f"scan_pool={cfg.scan_pool} must divide the {N_BEAMS} beams")
        self.cfg = cfg
        self.n = n
        beams = N_BEAMS // cfg.scan_pool
        self.static = EnsembleLinear(n, beams * (2 if cfg.scan_open else 1), cfg.scan_features)
        self.dynamic = EnsembleLinear(n, beams, cfg.scan_features)
        width = (2 * cfg.scan_features + 4 + (3 if cfg.use_preference else 0)
                 + (HISTORY.stop - HISTORY.start if cfg.use_history else 0)
                 + (PEOPLE.stop - PEOPLE.start if cfg.use_people else 0) + extra_inputs)
        layers = []
        for h in cfg.hidden:
            layers.append(EnsembleLinear(n, width, h))
            width = h
        self.hidden = nn.ModuleList(layers)
        self.head = EnsembleLinear(n, width, out_dim)

    def scan_features(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The static branch's input (pooled scan, and with ``scan_open`` the max-pooled scan
        after it) and the pooled scan difference, each (B, beams) or (B, 2 beams)."""
        raw, diff = obs[:, SCAN], obs[:, SCAN_DIFF]
        scan, pool = raw, self.cfg.scan_pool
        if pool > 1:
            prev = raw - diff
            scan = -F.max_pool1d(-raw.unsqueeze(1), pool).squeeze(1)
            diff = scan + F.max_pool1d(-prev.unsqueeze(1), pool).squeeze(1)
        if self.cfg.scan_open:
            scan = torch.cat([scan, F.max_pool1d(raw.unsqueeze(1), pool).squeeze(1)], dim=1)
        return scan, (diff * self.cfg.diff_scale).clamp(-1.0, 1.0)

    def forward(self, obs: torch.Tensor, extra: torch.Tensor | None = None) -> torch.Tensor:
        scan, diff = self.scan_features(obs)
        n = self.n
        static = F.relu(self.static(scan.expand(n, -1, -1)))
        dynamic = F.relu(self.dynamic(diff.expand(n, -1, -1)))
        parts = [obs[:, GOAL_VEL]]
        if self.cfg.use_preference:
            parts.append(obs[:, PREF])
        if self.cfg.use_history:
            parts.append(obs[:, HISTORY])
        if self.cfg.use_people:
            parts.append(obs[:, PEOPLE])
        if extra is not None:
            parts.append(extra)
        flat = torch.cat(parts, dim=1).expand(n, -1, -1)
        x = torch.cat([static, dynamic, flat], dim=2)
        for layer in self.hidden:
            x = F.relu(layer(x))
        return self.head(x)


class Actor(nn.Module):
    """Deterministic policy pi(s[, w]) -> a in [-1, 1]^2."""

    def __init__(self, cfg: NetworkConfig) -> None:
        super().__init__()
        self.trunk = Trunk(cfg, 1, 0, ACTION_DIM)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.trunk(obs)[0])


class Critics(nn.Module):
    """``n`` independent Q(s, a[, w]) networks; forward returns (n, B), or (n, B, outputs)
    for a vector-valued critic (``outputs`` = 3: one value per objective)."""

    def __init__(self, cfg: NetworkConfig, n: int = 2, outputs: int = 1) -> None:
        super().__init__()
        self.outputs = outputs
        self.trunk = Trunk(cfg, n, ACTION_DIM, outputs)

    def forward(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        q = self.trunk(obs, action)
        return q.squeeze(-1) if self.outputs == 1 else q


def polyak_update(source: nn.Module, target: nn.Module, tau: float) -> None:
    """target <- tau * source + (1 - tau) * target, in place."""
    with torch.no_grad():
        for p, tp in zip(source.parameters(), target.parameters(), strict=True):
            tp.lerp_(p, tau)
