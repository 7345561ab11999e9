"""The deployable policy: a trained actor behind ``act(obs) -> action``, CPU, no gradients.

    >>> from sesn.agents import DEFAULT_WEIGHTS, load_policy
    >>> policy = load_policy(DEFAULT_WEIGHTS)
    >>> action = policy.act(obs)          # obs (388,) or (N, 388) float -> (2,) or (N, 2)

The action is in [-1, 1]^2; ``sesn.env.action_to_command`` maps it to (v, phi). ``act`` is
deterministic (no exploration noise). Networks that were trained without w (the baselines)
ignore the preference slice of the observation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sesn.agents.checkpoint import (
    CheckpointError,
    atomic_torch_save,
    load_checkpoint,
    load_module_state,
)
from sesn.agents.networks import Actor, NetworkConfig
from sesn.agents.recovery import StallRecovery
from sesn.agents.shield import Shield, ShieldConfig
from sesn.agents.waypoints import WaypointConfig
from sesn.observation import LEGACY_OBS_DIM, LIDAR_RANGE, OBS_DIM, PRE_PEOPLE_OBS_DIM
from sesn.training.dataclass_io import ConfigError, from_dict


class Policy:
    """A trained actor pi(s, w); see the module docstring."""

    def __init__(self, actor: Actor, method: str, meta: dict[str, Any] | None = None,
                 lidar_range: float = LIDAR_RANGE, shield: ShieldConfig | None = None,
                 waypoints: WaypointConfig | None = None) -> None:
        self.actor = actor.eval()
        self.method = method
        self.meta = meta or {}
        self.uses_preference = actor.trunk.cfg.use_preference
        self.uses_people = actor.trunk.cfg.use_people
        """Whether the networks read PEOPLE (the tracked people; /people on the graph)."""
        self.lidar_range = float(lidar_range)
        """The LiDAR range the policy was trained with, metres: its scans are normalised by it."""
        self.shield = Shield(shield, self.lidar_range) if shield is not None else None
        """The safety filter ``act`` passes its actions through (``sesn.agents.shield``), or
        None."""
        self.recovery: StallRecovery | None = None
        """The stall recovery ``act`` applies before the filter (``sesn.agents.recovery``),
        there with the waypoint planner unless its ``stall_patience`` is 0."""
        self.waypoints = waypoints

    @property
    def waypoints(self) -> WaypointConfig | None:
        """Settings of the waypoint planner that the evaluation runs in front of ``act``
        (``sesn.agents.waypoints``: it needs the robot's odometry, which ``act`` does not
        see), or None: the policy drives to the goal itself. Setting it sets the stall
        recovery too."""
        return self._waypoints

    @waypoints.setter
    def waypoints(self, config: WaypointConfig | None) -> None:
        self._waypoints = config
        self.recovery = (StallRecovery(config) if config is not None
                         and config.stall_patience > 0 else None)

    def reset_rows(self, rows: Sequence[int] | None = None) -> None:
        """Robots (rows of the batches ``act`` gets) whose episodes ended, or None for all:
        their stall counters start afresh (``run_tasks`` and the policy node call it)."""
        if self.recovery is not None:
            self.recovery.reset(rows)

    @property
    def world_options(self) -> Any:
        """``WorldOptions`` of a simulated world with this policy's LiDAR (for evaluation)."""
        from sesn.world.sim import WorldOptions

        return WorldOptions(lidar_range=self.lidar_range)

    def act(self, obs: np.ndarray) -> np.ndarray:
        """Action(s) in [-1, 1]^2 for one observation (OBS_DIM,) or a batch (N, OBS_DIM)."""
        x = np.asarray(obs, dtype=np.float32)
        single = x.ndim == 1
        if x.shape[-1] != OBS_DIM or x.ndim not in (1, 2):
            raise ValueError(f"observation must have shape ({OBS_DIM},) or (N, {OBS_DIM}), "
                             f"got {x.shape}")
        batch = x.reshape(-1, OBS_DIM)
        with torch.no_grad():
            a = self.actor(torch.from_numpy(batch)).numpy()
        if self.recovery is not None:
            a = self.recovery.apply(batch, a)
        if self.shield is not None:
            a = self.shield.filter(batch, a)
        return a[0] if single else a


def network_config_from(path: Path, data: dict[str, Any]) -> NetworkConfig:
    """The actor's NetworkConfig stored in a checkpoint."""
    try:
        return from_dict(NetworkConfig, data["agent_config"]["network"], "agent_config.network")
    except (ConfigError, KeyError, TypeError) as exc:
        raise CheckpointError(f"{path}: bad network configuration ({exc})") from exc


def load_policy(path: str | Path, expect_method: str | None = None,
                shield: bool | None = None, waypoints: bool | None = None) -> Policy:
    """Load the actor of a training checkpoint or of an exported policy file. ``shield``:
    None runs the safety filter where the file was trained through it (its ``shield``
    settings), True always (those settings, else the defaults), False never. ``waypoints``,
    the same for the waypoint planner (``sesn.agents.waypoints``) and the file's
    ``waypoints`` settings (a shipped policy records them; ``sesn.training.ship``)."""
    path = Path(path)
    data = load_checkpoint(path)
    cfg = network_config_from(path, data)
    if int(data["obs_dim"]) not in readable_obs_dims(cfg):
        raise CheckpointError(
            f"{path}: networks read observations of length {data['obs_dim']}, expected {OBS_DIM}"
        )
    if expect_method is not None and data["method"] != expect_method:
        raise CheckpointError(f"{path}: method '{data['method']}', expected '{expect_method}'")
    actor = Actor(cfg)
    load_module_state(path, actor, actor_state(path, data), "actor weights")
    meta = {k: data.get(k) for k in ("sesn_version", "git_commit", "method", "trainer_summary")}
    trained = shield_from(path, data)
    use = trained is not None if shield is None else shield
    planned = waypoints_from(path, data)
    plan = planned is not None if waypoints is None else waypoints
    return Policy(actor, str(data["method"]), meta, lidar_range_from(path, data),
                  (trained or ShieldConfig()) if use else None,
                  (planned or WaypointConfig()) if plan else None)


def shield_from(path: Path, data: dict[str, Any]) -> ShieldConfig | None:
    """The safety filter a file was trained through (None: none, also for files from before
    it existed)."""
    entry = data.get("shield")
    if entry is None:
        return None
    try:
        return ShieldConfig.from_dict(entry, str(path))
    except ValueError as exc:
        raise CheckpointError(str(exc)) from exc


def waypoints_from(path: Path, data: dict[str, Any]) -> WaypointConfig | None:
    """The waypoint planner a file says to drive with (None: none)."""
    entry = data.get("waypoints")
    if entry is None:
        return None
    try:
        return WaypointConfig.from_dict(entry, str(path))
    except ValueError as exc:
        raise CheckpointError(str(exc)) from exc


def readable_obs_dims(cfg: NetworkConfig) -> tuple[int, ...]:
    """The observation lengths a file's ``obs_dim`` may give for networks of ``cfg``: the
    blocks appended later (HISTORY, PEOPLE) are read only by networks built to use them, so
    files written before each existed hold networks that read a prefix of today's
    observation."""
    if cfg.use_people:
        return (OBS_DIM,)
    if cfg.use_history:
        return (OBS_DIM, PRE_PEOPLE_OBS_DIM)
    return (OBS_DIM, PRE_PEOPLE_OBS_DIM, LEGACY_OBS_DIM)


def actor_state(path: Path, data: dict[str, Any]) -> dict[str, Any]:
    """The actor's state_dict in a loaded checkpoint; CheckpointError naming ``path`` if none."""
    state = data["agent"].get("actor") if isinstance(data["agent"], dict) else None
    if not isinstance(state, dict) or not state:
        raise CheckpointError(f"{path}: checkpoint holds no actor weights")
    return state


def lidar_range_from(path: Path, data: dict[str, Any]) -> float:
    """The LiDAR range of a checkpoint's normalisation (files from before it was recorded were
    all trained with the 3.5 m LiDAR)."""
    norm = data.get("normalisation")
    value = norm.get("lidar_range", LIDAR_RANGE) if isinstance(norm, dict) else LIDAR_RANGE
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
        raise CheckpointError(f"{path}: normalisation.lidar_range must be a positive number of "
                              f"metres, got {value!r}")
    return float(value)


def trained_lidar_range(path: str | Path) -> float:
    """The LiDAR range the policy file at ``path`` was trained with (for starting a simulator
    that matches it); raises CheckpointError for a file that does not load."""
    path = Path(path)
    return lidar_range_from(path, load_checkpoint(path))


def export_policy(checkpoint: str | Path, out: str | Path) -> None:
    """Write a small policy-only file (the actor and its config) from a training checkpoint."""
    data = load_checkpoint(Path(checkpoint))
    small = {k: v for k, v in data.items() if k not in ("agent", "trainer")}
    small["agent"] = {"actor": data["agent"]["actor"]}
    if "trainer" in data:
        small["trainer_summary"] = data["trainer"].get("summary", {})
    atomic_torch_save(small, Path(out))
