"""What a sweep is: its specification (methods, seeds, config, evaluation plan) and the jobs it
expands into.

A sweep is methods x seeds training runs; each run's checkpoint (the snapshot chosen on the
validation maps, or the final one) is then evaluated on every map at the default preference, the
preference-conditioned methods also at the paper's three preferences and the simplex corners
(Table 3) and over the simplex grid (the Pareto front). The specification is stored in the
sweep's index; a re-run with a different one is refused, so one directory holds one experiment.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import MISSING, asdict, dataclass, field, fields
from typing import Any

from sesn.agents import METHODS, uses_preference
from sesn.preferences import DEFAULT_PREFERENCE

PAPER_PREFERENCES = ((0.45, 0.45, 0.10), (0.50, 0.40, 0.10), (0.55, 0.35, 0.10))
"""Table 3's preferences."""
CORNERS = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
"""The simplex corners: all safety, all efficiency, all smoothness."""
CHECKPOINT_CHOICES = ("selected", "final")


class SweepError(ValueError):
    """A sweep request that cannot run as asked (the message says why)."""


def parse_methods(text: str) -> tuple[str, ...]:
    names = tuple(x.strip() for x in text.split(",") if x.strip())
    unknown = [m for m in names if m not in METHODS]
    if unknown or not names:
        raise SweepError(f"--methods: unknown method {', '.join(unknown) or repr(text)} "
                         f"(choose from {', '.join(METHODS)})")
    if len(set(names)) != len(names):
        raise SweepError(f"--methods: a method is named twice in '{text}'")
    return names


def parse_seeds(text: str) -> tuple[int, ...]:
    """``0,1,2`` or a range ``0-4``."""
    seeds: list[int] = []
    try:
        for part in (p.strip() for p in text.split(",")):
            if "-" in part[1:]:
                lo, hi = part.split("-", 1)
                if int(hi) < int(lo):
                    raise ValueError
                seeds += range(int(lo), int(hi) + 1)
            else:
                seeds.append(int(part))
    except ValueError:
        raise SweepError(f"--seeds: '{text}' is not a list of integers like 0,1,2 or 0-4") \
            from None
    if any(s < 0 for s in seeds) or len(set(seeds)) != len(seeds):
        raise SweepError(f"--seeds: '{text}' must name distinct non-negative integers")
    return tuple(seeds)


@dataclass(frozen=True)
class SweepSpec:
    """Everything that decides a sweep's results (execution details such as --address are not
    part of it)."""

    methods: tuple[str, ...]
    seeds: tuple[int, ...]
    config: str
    """The --config as given (shipped name or path)."""
    config_sha256: str
    """Hash of the resolved training config, overrides applied."""
    total_env_steps: int | None = None
    maps: tuple[str, ...] = ("simple", "difficult")
    episodes: int = 100
    """Episodes per evaluation row (Table 2 / 3)."""
    grid_step: float = 0.1
    """Spacing of the simplex grid of the Pareto front (0 = no grid evaluation)."""
    grid_map: str = "difficult"
    grid_episodes: int = 20
    checkpoint: str = "selected"
    """Which checkpoint of a run is evaluated: the snapshot chosen on the validation maps
    (sesn.training.select, never the test maps) or the final one."""
    validation_episodes: int = 20
    eval_seed: int = 12345
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SweepSpec:
        """The spec stored in an index (lists back to tuples; unknown keys are an error)."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise SweepError(f"sweep spec has unknown field(s) {unknown}")
        return cls(**{k: tuple(v) if isinstance(v, list) else v  # type: ignore[arg-type]
                      for k, v in data.items()})

    def to_dict(self) -> dict[str, Any]:
        return json.loads(json.dumps(asdict(self)))

    def differences(self, stored: dict[str, Any]) -> list[str]:
        """What differs from a stored spec; a field the stored one lacks (an index written
        before the field existed) counts as its default."""
        mine = self.to_dict()
        defaults = {f.name: f.default for f in fields(self) if f.default is not MISSING}
        defaults = json.loads(json.dumps(defaults))
        return [f"{k}: {stored.get(k, defaults.get(k))!r} there, {mine.get(k)!r} asked"
                for k in sorted(set(mine) | set(stored))
                if mine.get(k) != stored.get(k, defaults.get(k))]


def config_digest(cfg_dict: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(cfg_dict, sort_keys=True).encode()).hexdigest()


@dataclass(frozen=True)
class Job:
    """One unit of work: a training run, a checkpoint selection, or one evaluation."""

    id: str
    kind: str
    """``train``, ``select``, ``evaluate`` or ``grid``."""
    run: str
    """The run it belongs to (``<method>-seed<N>``)."""
    deps: tuple[str, ...] = ()
    params: dict[str, Any] = field(default_factory=dict)


def run_name(method: str, seed: int) -> str:
    return f"{method}-seed{seed}"


def pref_tag(w: tuple[float, ...]) -> str:
    return "w" + "-".join(f"{x:.2f}" for x in w)


def job_id(kind: str, run: str, scenario: str | None = None,
           w: tuple[float, ...] | None = None) -> str:
    """``train/RUN``, ``select/RUN``, ``evaluate/RUN/MAP/W``, ``grid/RUN/MAP``."""
    parts = [kind, run] + ([scenario] if scenario else []) + ([pref_tag(w)] if w else [])
    return "/".join(parts)


def result_path(job: str) -> str:
    """Where a select, evaluate or grid job writes its result, relative to the sweep
    directory: evals/RUN/selection.json, evals/RUN/MAP__W.json, evals/RUN/grid__MAP.json."""
    kind, run, *rest = job.split("/")
    name = {"select": "selection", "evaluate": "__".join(rest)}.get(kind,
                                                                  "__".join([kind, *rest]))
    return f"evals/{run}/{name}.json"


def evaluation_preferences(method: str) -> tuple[tuple[float, float, float], ...]:
    """The default w for every method; the paper's three and the corners too where w is seen."""
    prefs: list[tuple[float, float, float]] = [DEFAULT_PREFERENCE]
    if uses_preference(method):
        prefs += [w for w in (*PAPER_PREFERENCES, *CORNERS) if w not in prefs]
    return tuple(prefs)


def plan(spec: SweepSpec) -> list[Job]:
    """The jobs of a sweep, each after the jobs it needs."""
    jobs: list[Job] = []
    for method in spec.methods:
        for seed in spec.seeds:
            run = run_name(method, seed)
            train = Job(job_id("train", run), "train", run,
                        params={"method": method, "seed": seed})
            jobs.append(train)
            source = train.id
            if spec.checkpoint == "selected":
                source = job_id("select", run)
                jobs.append(Job(source, "select", run, (train.id,)))
            for scenario in spec.maps:
                for w in evaluation_preferences(method):
                    jobs.append(Job(job_id("evaluate", run, scenario, w), "evaluate", run,
                                    (source,), {"map": scenario, "preference": list(w)}))
            if spec.grid_step > 0 and uses_preference(method):
                jobs.append(Job(job_id("grid", run, spec.grid_map), "grid", run, (source,),
                                {"map": spec.grid_map}))
    return jobs
