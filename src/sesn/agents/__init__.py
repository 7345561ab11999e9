"""Agents: SESN (preference-conditioned TD3), the TD3 and DDPG baselines, and the policy API.

``load_policy(path) -> Policy`` and ``DEFAULT_WEIGHTS`` are what the policy node and the demo use.
"""

from __future__ import annotations

from pathlib import Path

from sesn.agents.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from sesn.agents.networks import NetworkConfig
from sesn.agents.policy import Policy, export_policy, load_policy
from sesn.agents.td3 import TD3, TD3Config, ddpg_config

DEFAULT_WEIGHTS = Path(__file__).resolve().parent.parent / "weights" / "sesn_default.pt"
"""The shipped SESN policy (trained by ``sesn train --config fast.yaml``; see its .yaml sidecar)."""

METHODS = ("sesn", "sesn-no-acl", "td3", "ddpg")
"""sesn: TD3 with w and the curriculum; sesn-no-acl: the same without it; td3, ddpg: baselines."""

Agent = TD3
"""Every method's learner is a TD3 (DDPG is ``ddpg_config()``)."""


def uses_preference(method: str) -> bool:
    """Whether the method's networks see w (SESN) or not (the scalar-reward baselines)."""
    if method not in METHODS:
        raise ValueError(f"unknown method '{method}'; choose one of {', '.join(METHODS)}")
    return method in ("sesn", "sesn-no-acl")


def resolve_device(name: str = "auto") -> str:
    """The torch device of ``--device``: ``auto`` is the GPU when torch sees one, else the CPU;
    ValueError for a device this machine does not have."""
    import torch

    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cpu":
        return name
    if name.startswith("cuda"):
        if not torch.cuda.is_available():
            raise ValueError(f"--device {name}: torch {torch.__version__} sees no CUDA device "
                             f"here; use --device cpu or auto")
        return name
    raise ValueError(f"--device must be auto, cpu or cuda[:N], got {name!r}")


def make_agent(method: str, td3: TD3Config, ddpg: TD3Config, device: str = "cpu") -> Agent:
    """The agent of ``method`` (``ddpg``: the ``ddpg`` settings) on ``device``; the baselines
    get networks without w."""
    if method == "ddpg":
        ddpg.network.use_preference = False
        return TD3(ddpg, device)
    td3.network.use_preference = uses_preference(method)
    return TD3(td3, device)


__all__ = [
    "DEFAULT_WEIGHTS",
    "METHODS",
    "TD3",
    "Agent",
    "CheckpointError",
    "NetworkConfig",
    "Policy",
    "TD3Config",
    "export_policy",
    "ddpg_config",
    "load_checkpoint",
    "load_policy",
    "make_agent",
    "resolve_device",
    "save_checkpoint",
    "uses_preference",
]
