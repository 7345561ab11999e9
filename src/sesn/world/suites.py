"""Evaluation suites: our validation and test worlds, and the paper's maps from random tasks.

* ``validation`` and ``test``: ``MAPS_PER_KIND`` worlds of every layout kind
  (``sesn.world.layouts``), seeds from their own streams (``sesn.world.family``), so neither is
  ever trained on. Snapshot selection reads validation only; reported results read test only.
  The worlds are shipped as scenario files under ``src/sesn/scenarios/suites/<suite>/`` so a
  later change of the generator cannot silently change a suite; ``python -m
  sesn.world.suites`` rewrites them (a test checks the files still match the generator).
* ``validation`` also holds ``GUARD_MAPS`` maps of group ``paper-style``: the paper's test-map
  recipe (``sesn.world.generate.generate_paper_style``) with validation seeds, so selection
  also sees a start at the edge of a cluttered hall (a snapshot that was best on the layout
  kinds alone drove from the paper maps' start into the goods ahead). They come after the
  layout kinds, so every earlier map keeps its place and its evaluation seed.
* ``paper``: the simple and difficult maps, each from its own start to its own goal and from
  ``PAPER_RANDOM_TASKS`` random start/goal pairs (a seeded draw of joined pairs at least
  ``PAPER_MIN_DISTANCE`` apart).

A suite is a list of ``SuiteMap``: its group (the layout kind, or the map name for ``paper``),
the scenario, and its tasks (None: the scenario's own start and goal for every episode).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sesn.world.family import TEST_STREAM, VALIDATION_STREAM
from sesn.world.generate import generate_paper_style
from sesn.world.geodesic import Reachability
from sesn.world.layouts import LAYOUT_KINDS, generate_layout, random_task
from sesn.world.scenario import SCENARIO_DIR, Scenario, load_scenario

SUITE_DIR = SCENARIO_DIR / "suites"
"""Where the validation and test suites' scenario files live."""
MAPS_PER_KIND = 5
"""Worlds of each layout kind in the validation and test suites."""
GENERATED_SUITES = {"validation": VALIDATION_STREAM, "test": TEST_STREAM}
"""Seed stream of each generated suite."""
GUARD_GROUP = "paper-style"
"""Group of the validation suite's paper-style maps."""
GUARD_MAPS = 5
"""Paper-style maps in the validation suite (none in test: its results stay comparable)."""
GUARD_SEED = VALIDATION_STREAM + 900_000
"""Seed of paper-style map 0 of the validation suite (map k: + k)."""
SUITES = ("validation", "test", "paper")
"""Every suite name ``sesn evaluate --suite`` knows."""
PAPER_RANDOM_TASKS = 20
"""Random start/goal pairs per paper map in the ``paper`` suite."""
PAPER_MIN_DISTANCE = 10.0
"""Smallest straight-line distance of the paper suite's random pairs, metres."""
PAPER_TASK_SEED = 4242
"""Seed of the paper suite's random pairs."""


class SuiteError(ValueError):
    """An unknown suite, or a suite whose files are missing."""


@dataclass(frozen=True)
class SuiteMap:
    """One map of a suite."""

    group: str
    """The row it is reported in: the layout kind (or the paper map's name)."""
    scenario: Scenario
    """The world."""
    tasks: tuple[tuple[tuple[float, float, float], tuple[float, float]], ...] | None = None
    """(start, goal) pairs the episodes cycle through; None: the scenario's own task."""


def suite_seed(suite: str, kind: str, k: int) -> int:
    """Seed of map k of a layout kind in a generated suite."""
    return GENERATED_SUITES[suite] + 1000 * LAYOUT_KINDS.index(kind) + k


def generate_suite(suite: str) -> list[tuple[str, Scenario]]:
    """(file stem, scenario) of every world of a generated suite, from the generator."""
    out = []
    for kind in LAYOUT_KINDS:
        for k in range(MAPS_PER_KIND):
            stem = f"{kind}-{k}"
            out.append((stem, generate_layout(kind, suite_seed(suite, kind, k),
                                              name=f"{suite}-{stem}")))
    if suite == "validation":
        for k in range(GUARD_MAPS):
            stem = f"{GUARD_GROUP}-{k}"
            out.append((stem, generate_paper_style(f"{suite}-{stem}", GUARD_SEED + k)))
    return out


def paper_tasks(scenario: Scenario, n: int = PAPER_RANDOM_TASKS, seed: int = PAPER_TASK_SEED
                ) -> tuple[tuple[tuple[float, float, float], tuple[float, float]], ...]:
    """n random joined start/goal pairs of a map, at least PAPER_MIN_DISTANCE apart."""
    rng = np.random.default_rng([seed, sum(map(ord, scenario.name))])
    reach = Reachability(scenario)
    tasks: list[tuple[tuple[float, float, float], tuple[float, float]]] = []
    while len(tasks) < n:
        task = random_task(reach, rng, PAPER_MIN_DISTANCE, clearance=1.0)
        if task is None:
            raise SuiteError(f"no random task with {PAPER_MIN_DISTANCE} m on {scenario.name}")
        tasks.append(task)
    return tuple(tasks)


def load_suite(suite: str) -> list[SuiteMap]:
    """The maps of a suite (see the module docstring)."""
    if suite == "paper":
        maps = []
        for name in ("simple", "difficult"):
            scn = load_scenario(name)
            maps.append(SuiteMap(name, scn))
            maps.append(SuiteMap(f"{name} (random tasks)", scn, paper_tasks(scn)))
        return maps
    if suite not in GENERATED_SUITES:
        raise SuiteError(f"no suite {suite!r}; suites: {', '.join(SUITES)}")
    folder = SUITE_DIR / suite
    groups = [(kind, MAPS_PER_KIND) for kind in LAYOUT_KINDS]
    if suite == "validation":
        groups.append((GUARD_GROUP, GUARD_MAPS))
    maps = []
    for group, count in groups:
        for k in range(count):
            path = folder / f"{group}-{k}.yaml"
            if not path.is_file():
                raise SuiteError(f"suite {suite!r}: {path} is missing; rewrite the suite files "
                                 f"with `python -m sesn.world.suites`")
            maps.append(SuiteMap(group, load_scenario(path)))
    return maps


def write_suites(out_dir: Path = SUITE_DIR) -> list[Path]:
    """Regenerate the validation and test suites' files; returns the files written."""
    paths = []
    for suite in GENERATED_SUITES:
        folder = out_dir / suite
        folder.mkdir(parents=True, exist_ok=True)
        for stem, scn in generate_suite(suite):
            paths.append(scn.save(folder / f"{stem}.yaml"))
    return paths


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Regenerate the validation and test suites.")
    parser.add_argument("--out", type=Path, default=SUITE_DIR, help="output directory")
    args = parser.parse_args(argv)
    for path in write_suites(args.out):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
