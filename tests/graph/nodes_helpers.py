"""Helpers for the node graph tests: a checkpoint to drive with, and node factories."""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

from rclpy.parameter import Parameter


def trained_checkpoint() -> Path | None:
    """$SESN_GRAPH_TEST_CHECKPOINT (e.g. a run's checkpoint, by hand), else the shipped
    default policy if present, else None."""
    import os

    from sesn.agents import DEFAULT_WEIGHTS

    if os.environ.get("SESN_GRAPH_TEST_CHECKPOINT"):
        return Path(os.environ["SESN_GRAPH_TEST_CHECKPOINT"])
    return DEFAULT_WEIGHTS if DEFAULT_WEIGHTS.is_file() else None


def policy_checkpoint(tmp_dir: Path) -> Path:
    """``trained_checkpoint()``, else an untrained actor in the real format.

    The untrained actor (fixed torch seed) drives forward at about half speed, enough to reach
    a goal straight ahead; the tests that need a trained policy say so and skip without one.
    """
    return trained_checkpoint() or untrained_checkpoint(tmp_dir / "untrained.pt")


def untrained_checkpoint(path: Path, **network) -> Path:
    """An untrained actor in the real format; ``network``: NetworkConfig fields to change."""
    import torch

    from sesn.agents import TD3, NetworkConfig, TD3Config, save_checkpoint
    from sesn.observation import OBS_DIM

    if path.is_file():
        return path
    torch.manual_seed(0)
    cfg = TD3Config(network=NetworkConfig(**network))
    agent = TD3(cfg)
    save_checkpoint(path, {
        "method": "sesn", "obs_dim": OBS_DIM, "agent_config": asdict(cfg),
        "normalisation": {"diff_scale": cfg.network.diff_scale, "reward_scale": 1.0},
        "agent": {"actor": agent.actor.state_dict()}, "git_commit": "test",
    })
    return path


def graph_lidar_range() -> float:
    """The LiDAR range of the policy ``policy_checkpoint`` gives (the paper's 3.5 m for the
    untrained actor): the simulator of a graph test scans as far as the policy was trained
    to see, as ``sesn up`` and the demo start it."""
    from sesn.agents.policy import trained_lidar_range
    from sesn.observation import LIDAR_RANGE

    path = trained_checkpoint()
    return trained_lidar_range(path) if path is not None else LIDAR_RANGE


def sim_node(context, **params):
    """A sim node; its ``lidar_range`` defaults to ``graph_lidar_range()``."""
    from sesn_sim.sim_node import SimNode

    params.setdefault("lidar_range", graph_lidar_range())
    return SimNode(context=context, parameter_overrides=[
        Parameter(k, value=v) for k, v in params.items()])


def policy_node(context, **params):
    from sesn_policy.policy_node import PolicyNode

    params.setdefault("use_sim_time", True)
    return PolicyNode(context=context, parameter_overrides=[
        Parameter(k, value=str(v) if isinstance(v, Path) else v) for k, v in params.items()])
