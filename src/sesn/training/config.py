"""The training configuration: one YAML file with sections ``env``, ``td3``, ``ddpg``,
``curriculum`` and ``run`` (see src/sesn/configs/paper.yaml and fast.yaml)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from sesn.agents.shield import SHAPES
from sesn.agents.td3 import TD3Config, ddpg_config
from sesn.curriculum import CurriculumConfig
from sesn.preferences import BASELINE_PREFERENCE, PreferenceError, validate_preference
from sesn.training.dataclass_io import ConfigError, from_dict, to_dict
from sesn.world.lidar import LIDAR_RANGE

CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs"
PREFERENCE_SAMPLING = ("paper", "simplex", "mixed")


@dataclass
class EnvConfig:
    """The training worlds."""

    scenario: str = "training"
    """Scenario name or YAML path the agent trains on (evaluation uses the test maps)."""
    num_envs: int = 1
    """Worlds stepped side by side in one process (sesn.env.VectorFactoryNav)."""
    preference_sampling: str = "paper"
    """SESN's w per episode: paper range, uniform over the simplex, or mixed (half each)."""
    simplex_concentration: float = 1.0
    """Concentration of the symmetric Dirichlet behind the simplex draws of ``simplex`` and
    ``mixed`` (and their relabelling): 1 is uniform; below 1 more of the episodes' w lie near
    the simplex's edges and corners, where a weight is 0 (not in the paper)."""
    reward_params: dict[str, Any] = field(default_factory=dict)
    """Overrides of sesn.reward's parameters (e.g. terminal bonus), passed to the env."""
    reward_scale: float = 1.0
    """The learner multiplies the scalarised reward by this (a normalisation of its scale)."""
    random_start_yaw: bool = False
    """Start each training episode at the scenario's start position with a uniformly random
    heading (not in the paper)."""
    layouts: list[str] = field(default_factory=list)
    """Train on the procedural family instead of ``scenario``: a fresh world of one of these
    layout kinds (sesn.world.layouts; shipped scenario names allowed) every episode, with a
    random start and goal (not in the paper; empty = the one scenario)."""
    layout_pool: int = 500
    """Worlds in the training pool of the family (seeds disjoint from the suites)."""
    layout_weights: dict[str, float] = field(default_factory=dict)
    """Relative share of episodes per layout kind (kinds not named: 1; empty: every world of
    the pool equally likely)."""
    own_task_share: float = 0.3
    """Share of family episodes that run the world's characteristic task (aisle end, room
    behind the last wall, ...) instead of a random start and goal."""
    detour_share: float = 0.0
    """Share of the family's random tasks that are detour tasks: the shortest path at least 1.3
    times the straight line (round a wall through its doorway, round a shelf row); 0 = none."""
    baseline_preference: list[float] = field(default_factory=lambda: list(BASELINE_PREFERENCE))
    """The fixed w of the td3 and ddpg baselines' reward (SESN draws w every episode instead)."""
    lidar_range: float = LIDAR_RANGE
    """LiDAR maximum range of the training worlds, metres (the paper's TurtleBot3 LDS: 3.5 m).
    The observation's scans are normalised by it and the policy file records it, so evaluation
    and the policy node use the range the policy was trained with."""
    time_limit: float = 0.0
    """Training episodes end (truncated) after this many times the steps of driving the
    start-goal distance at full speed, plus 100, at most the scenario's step limit (0 = the
    scenario's limit, as in the paper; evaluation always uses the scenario's)."""


@dataclass
class RunConfig:
    """Length, exploration, updates and bookkeeping of a training run."""

    total_env_steps: int = 4_500_000
    """Stop after this many environment transitions (0 = no limit)."""
    max_episodes: int = 3000
    """Stop after this many finished training episodes (Table 1: 3000; 0 = no limit)."""
    max_minutes: float = 0.0
    """Stop after this much wall-clock time (0 = no limit; breaks exact repeatability)."""
    random_steps: int = 10_000
    """Transitions with uniformly random actions before the actor drives."""
    learning_starts: int = 10_000
    """Transitions in the buffer before the first gradient step."""
    updates_per_step: float = 1.0
    """Gradient updates per environment transition (the update-to-data ratio)."""
    batch_size: int = 512
    """Mini-batch size (Table 1: 512)."""
    buffer_capacity: int = 1_500_000
    """Replay capacity in transitions (Table 1: 1.5M)."""
    exploration_noise: float = 0.2
    """Std of the Gaussian noise added to the actor's actions while training."""
    relabel_fraction: float = 0.0
    """Fraction of each SESN mini-batch relabelled with a fresh w (0 = the paper's: none)."""
    checkpoint_minutes: float = 5.0
    """Write checkpoint.pt (and the replay buffer) at least this often."""
    save_buffer: bool = True
    """Include the replay buffer in checkpoints so --resume continues with it."""
    log_every_steps: int = 5000
    """Write CSV / TensorBoard scalars every this many environment steps."""
    snapshot_every_steps: int = 0
    """Also keep the actor as snapshots/policy_<steps>.pt every this many steps (0 = never)."""
    torch_threads: int = 1
    """torch.set_num_threads for the learner (the machine has 2 cores)."""
    teacher_weight: float = 0.0
    """Imitation of the map-aware ``GeodesicTeacher`` (0 = none, the paper): the actor loss
    adds this times the batch's mean |Q| times the mean squared gap between the actor's and
    the teacher's action in each stored state (the scaling of TD3+BC)."""
    teacher_share: float = 0.0
    """Probability that a training episode is driven by the teacher (plus exploration noise);
    its transitions are learned from like any other, but it is not counted in the
    curriculum's or the training success rate."""
    teacher_steps: int = 0
    """teacher_weight and teacher_share fall linearly to ``teacher_floor`` of their value over
    this many env steps (0: they stay constant)."""
    teacher_floor: float = 0.0
    """The fraction of teacher_weight and teacher_share that stays after ``teacher_steps``
    (0: the teacher is gone by then)."""
    shield: bool = False
    """Train through the safety filter (``sesn.agents.shield``): every executed action, the
    learner's, the teacher's and the random ones, is the filter's, and that is what the replay
    buffer holds; the policy files record it, so they load with the filter on."""
    shield_shape: str = "circle"
    """The filter's ``ShieldConfig.shape``: ``circle`` (clearance from the robot centre) or
    ``box`` (from the footprint rectangle)."""
    teacher_style: bool = False
    """The teacher drives in the style of each episode's w (``sesn.world.expert.TeacherStyle``:
    distance from people, speed, turn and speed changes); a relabelled sample then has no
    teacher action (the stored one was for another w)."""


@dataclass
class TrainConfig:
    """Everything ``sesn train`` reads from its --config file."""

    env: EnvConfig = field(default_factory=EnvConfig)
    """The training worlds."""
    td3: TD3Config = field(default_factory=TD3Config)
    """TD3 / SESN hyper-parameters."""
    ddpg: TD3Config = field(default_factory=ddpg_config)
    """DDPG hyper-parameters: TD3 settings with one critic, no smoothing and no delays
    (``sesn.agents.td3.ddpg_config``); a YAML ``ddpg`` section overrides some of them."""
    curriculum: CurriculumConfig = field(default_factory=CurriculumConfig)
    """The automatic curriculum."""
    run: RunConfig = field(default_factory=RunConfig)
    """Run length and bookkeeping."""

    def __post_init__(self) -> None:
        if self.env.preference_sampling not in PREFERENCE_SAMPLING:
            raise ConfigError(
                f"env.preference_sampling must be one of {PREFERENCE_SAMPLING}, "
                f"got '{self.env.preference_sampling}'"
            )
        conc = self.env.simplex_concentration
        if not (isinstance(conc, int | float) and not isinstance(conc, bool)
                and math.isfinite(conc) and conc > 0.0):
            raise ConfigError(f"env.simplex_concentration must be a finite number > 0, "
                              f"got {conc!r}")
        if self.env.num_envs < 1:
            raise ConfigError(f"env.num_envs must be at least 1, got {self.env.num_envs}")
        if self.env.layouts:
            from sesn.world.family import WorldFamily
            from sesn.world.layouts import LayoutError

            try:
                WorldFamily(self.env.layouts, self.env.layout_pool, self.env.own_task_share,
                            detour_share=self.env.detour_share)
            except LayoutError as exc:
                raise ConfigError(f"env.layouts: {exc}") from exc
        try:
            self.env.baseline_preference = validate_preference(
                self.env.baseline_preference).tolist()
        except PreferenceError as exc:
            raise ConfigError(f"env.baseline_preference: {exc}") from exc
        r = self.env.lidar_range
        if not (isinstance(r, int | float) and math.isfinite(r) and r > 0.0):
            raise ConfigError(f"env.lidar_range must be a positive number of metres, got {r!r}")
        t = self.env.time_limit
        if not math.isfinite(t) or t < 0.0 or 0.0 < t < 1.0:
            raise ConfigError(f"env.time_limit must be 0 (the scenario's step limit) or a "
                              f"number >= 1 (times the full-speed steps of the task), got {t!r}")
        run = self.run
        if not (math.isfinite(run.teacher_weight) and run.teacher_weight >= 0.0):
            raise ConfigError(f"run.teacher_weight must be a number >= 0, got "
                              f"{run.teacher_weight!r}")
        if not 0.0 <= run.teacher_share <= 1.0:
            raise ConfigError(f"run.teacher_share must be in [0, 1], got {run.teacher_share!r}")
        if run.teacher_steps < 0:
            raise ConfigError(f"run.teacher_steps must be >= 0, got {run.teacher_steps!r}")
        if not 0.0 <= run.teacher_floor <= 1.0:
            raise ConfigError(f"run.teacher_floor must be in [0, 1], got {run.teacher_floor!r}")
        if run.shield_shape not in SHAPES:
            raise ConfigError(f"run.shield_shape must be one of {', '.join(SHAPES)}, got "
                              f"{run.shield_shape!r}")
        if not 0.0 <= self.run.relabel_fraction <= 1.0:
            raise ConfigError(
                f"run.relabel_fraction must be in [0, 1], got {self.run.relabel_fraction}"
            )


def resolve_config_path(name: str | Path) -> Path:
    """A path as given, or the name of a shipped config (``fast``, ``paper.yaml``)."""
    p = Path(name)
    if p.is_file():
        return p
    for cand in (CONFIG_DIR / p.name, CONFIG_DIR / f"{p.name}.yaml"):
        if cand.is_file():
            return cand
    shipped = ", ".join(sorted(x.stem for x in CONFIG_DIR.glob("*.yaml")))
    raise ConfigError(f"config '{name}' not found (shipped configs: {shipped})")


def load_config(name: str | Path) -> TrainConfig:
    """Read a training config file (yaml.safe_load) into a TrainConfig.

    A file may start from another: ``extends: NAME`` (a shipped config's name or a path,
    relative to the file) takes that file's settings and overrides them with this file's,
    section by section (mappings merge key by key; lists and values replace)."""
    path = resolve_config_path(name)
    return config_from_dict(_load_raw(path, ()), str(path))


def _load_raw(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    """The plain dict of ``path`` with its ``extends`` chain merged in."""
    if path.resolve() in chain:
        names = " -> ".join(p.name for p in (*chain, path.resolve()))
        raise ConfigError(f"{path}: extends itself ({names})")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML ({exc})") from exc
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a config is a mapping of sections, got {type(data).__name__}")
    parent = data.pop("extends", None)
    if parent is None:
        return data
    if not isinstance(parent, str) or not parent:
        raise ConfigError(f"{path}: extends must name one config, got {parent!r}")
    local = path.parent / parent
    try:
        base_path = local if local.is_file() else resolve_config_path(parent)
    except ConfigError as exc:
        raise ConfigError(f"{path}: extends: {exc}") from exc
    return _merge(_load_raw(base_path, (*chain, path.resolve())), data)


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = value
    return out


def config_from_dict(data: dict[str, Any], where: str = "config") -> TrainConfig:
    """A TrainConfig from a plain dict (as stored in checkpoints).

    A ``ddpg`` section overrides ``ddpg_config()``'s settings, not TD3's defaults, so a file
    that names only learning rates still gets one critic and no smoothing or delays."""
    data = dict(data)
    if isinstance(data.get("ddpg"), dict):
        defaults = to_dict(ddpg_config())
        section = dict(data["ddpg"])
        if isinstance(section.get("network"), dict):
            section["network"] = {**defaults["network"], **section["network"]}
        data["ddpg"] = {**defaults, **section}
    try:
        return from_dict(TrainConfig, data, where)
    except ValueError as exc:
        if isinstance(exc, ConfigError):
            raise
        raise ConfigError(f"{where}: {exc}") from exc


def config_to_dict(cfg: TrainConfig) -> dict[str, Any]:
    """The plain-dict form of a TrainConfig."""
    return to_dict(cfg)
