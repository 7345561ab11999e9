"""Model selection on validation maps, never on the test maps.

    python -m sesn.training.select RUN_DIR [RUN_DIR ...] [--episodes 20] [--maps 2]

Policy quality swings from snapshot to snapshot (TD3 with a constant learning rate), so the
shipped policy is chosen among the snapshots (snapshots/policy_*.pt) and final policies of the
given runs by their success rate on *validation* maps: difficult-like 25 x 40 m maps (20 static
obstacles, 10 walking people, one oblivious) drawn by the world's generator with seeds 1001,
1002, ... that neither training nor the test maps use. Ties go to the lower collision rate, then
to the later snapshot. Writes selection.json into the first RUN_DIR and prints the ranking.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from sesn.preferences import DEFAULT_PREFERENCE
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads

VALIDATION_SEEDS = (1001, 1002, 1003, 1004)


def validation_map(seed: int) -> Any:
    """A difficult-like map (the paper's test-map recipe: 20 obstacles, 10 people, one
    oblivious) with its own seed."""
    from sesn.world.generate import paper_recipe_map

    return paper_recipe_map(f"validation-{seed}", 20, 10, (4,), (), f"validation map {seed}",
                            seed=seed)


def candidates(run_dirs: list[Path]) -> list[Path]:
    out: list[Path] = []
    for d in run_dirs:
        out += sorted((d / "snapshots").glob("policy_*.pt"))
        if (d / "policy.pt").exists():
            out.append(d / "policy.pt")
    return out


RULE = "max validation SR, then min CR, then later snapshot"


def validate(paths: list[Path], maps: list[Any], episodes: int,
             report: Any = None) -> list[dict[str, Any]]:
    """Validation SR and CR of each policy file over ``maps`` (``episodes`` each, the default
    w); ``report(row)`` sees each row as it is made."""
    from sesn.agents import load_policy
    from sesn.evaluation import evaluate

    rows: list[dict[str, Any]] = []
    for path in paths:
        policy = load_policy(path)
        eps = []
        for m in maps:
            _, e = evaluate(policy.act, m, episodes, DEFAULT_PREFERENCE, 10, seed=777,
                            world_options=policy.world_options)
            eps += e
        sr = float(np.mean([e.outcome == "success" for e in eps]))
        cr = float(np.mean([e.outcome == "collision" for e in eps]))
        summary = policy.meta.get("trainer_summary", {})
        rows.append({"path": str(path), "val_sr": sr, "val_cr": cr,
                     "env_steps": int(summary.get("env_steps") or 0),
                     "wall_time_s": float(summary.get("wall_time_s") or float("nan"))})
        if report is not None:
            report(rows[-1])
    return rows


def choose(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The row the selection rule (RULE) picks."""
    return max(rows, key=lambda r: (r["val_sr"], -r["val_cr"], r["env_steps"]))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dirs", nargs="+", type=Path)
    ap.add_argument("--episodes", type=int, default=20, help="episodes per validation map")
    ap.add_argument("--maps", type=int, default=2, help="number of validation maps")
    add_torch_threads_argument(ap)
    args = ap.parse_args(argv)
    set_torch_threads(args.torch_threads)
    maps = [validation_map(s) for s in VALIDATION_SEEDS[: args.maps]]

    def show(row: dict[str, Any]) -> None:
        print(f"{row['path']}: validation SR {row['val_sr']:.3f} CR {row['val_cr']:.3f}",
              flush=True)

    rows = validate(candidates(args.run_dirs), maps, args.episodes, show)
    best = choose(rows)
    result = {"rule": RULE, "validation_seeds": list(VALIDATION_SEEDS[: args.maps]),
              "episodes_per_map": args.episodes, "preference": list(DEFAULT_PREFERENCE),
              "best": best, "rows": rows}
    (args.run_dirs[0] / "selection.json").write_text(json.dumps(result, indent=2))
    print(f"selected {best['path']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
