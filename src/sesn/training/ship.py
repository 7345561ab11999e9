"""Ship a trained run as the default policy: the actor file plus a YAML sidecar.

    python -m sesn.training.ship RUN_DIR [--checkpoint final.pt] [--episodes 100]

Copies RUN_DIR's policy export to src/sesn/weights/sesn_default.pt and writes
sesn_default.yaml beside it with the exact training command, seed, wall time, environment steps,
updates, the git commit the run was trained from, and the ``sesn evaluate`` rows (JSON figures
and the Markdown table) on the simple and difficult maps at the default preference. With
``--waypoints`` the shipped file records the waypoint planner's settings (``waypoints``:
``sesn.agents.waypoints.WaypointConfig``), so that every evaluation and the policy node drive
it with the planner unless told ``--waypoints off``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from sesn.agents import DEFAULT_WEIGHTS
from sesn.agents.checkpoint import git_commit, load_checkpoint, save_checkpoint
from sesn.agents.policy import export_policy
from sesn.agents.waypoints import WaypointConfig


def record_waypoints(weights: Path, config: WaypointConfig) -> None:
    """Rewrite the policy file ``weights`` with the planner's settings in its ``waypoints``
    key (the policy then loads with the planner: ``load_policy(waypoints=None)``)."""
    data = load_checkpoint(weights)
    data["waypoints"] = config.as_dict()
    header = ("format", "format_version", "sesn_version")
    save_checkpoint(weights, {k: v for k, v in data.items() if k not in header})


def evaluate_json(weights: Path, scenario: str, episodes: int, preference: str) -> dict:
    cmd = [sys.executable, "-m", "sesn.cli", "evaluate", str(weights), "--map", scenario,
           "--episodes", str(episodes), "--preference", preference, "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def _full_run(run_dir: Path) -> dict | None:
    final = run_dir / "final.pt"
    if not final.exists():
        return None
    return dict(load_checkpoint(final)["trainer"]["summary"])


def _suite_summary(path: Path) -> dict:
    """Selection rule and per-layout-kind rows of a generalisation.json (no per-map detail)."""
    data = json.loads(path.read_text())
    keep = ("sr", "cr", "tr", "at", "ap", "ac", "path_ratio", "n")

    def rows(block: dict) -> dict:
        out = {g["group"]: {k: g.get(k) for k in keep} for g in block["groups"]}
        out["mean"] = {k: block["mean"].get(k) for k in (*keep, "min_group_sr")}
        return out

    return {"rule": data["rule"], "selected": data["selected"],
            "episodes_per_map": data["key"]["episodes"],
            "validation_episodes_per_map": data["key"]["validation_episodes"],
            "selection": [{k: r[k] for k in ("path", "val_sr", "val_cr")}
                          for r in data["selection"]],
            "test": rows(data["test"]), "paper": rows(data["paper"])}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--checkpoint", default="final.pt", help="checkpoint in RUN_DIR to ship")
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--preference", default="0.55,0.35,0.1")
    ap.add_argument("--out", type=Path, default=DEFAULT_WEIGHTS)
    ap.add_argument("--note", default="", help="free text recorded in the sidecar")
    ap.add_argument("--selection", type=Path, default=None,
                    help="selection.json of sesn.training.select, recorded in the sidecar")
    ap.add_argument("--suites", type=Path, default=None, metavar="GENERALISATION_JSON",
                    help="RUN_DIR/generalisation.json of sesn.training.generalisation: its "
                         "selection and per-layout suite results go into the sidecar")
    ap.add_argument("--waypoints", action="store_true",
                    help="record the waypoint planner (default settings) in the shipped file")
    args = ap.parse_args(argv)

    ckpt = args.run_dir / args.checkpoint
    data = load_checkpoint(ckpt)
    run = json.loads((args.run_dir / "run.json").read_text())
    summary = data.get("trainer", {}).get("summary") or data.get("trainer_summary") or {}
    if "agent" in data and set(data["agent"]) != {"actor"}:
        export_policy(ckpt, args.out)
    else:
        args.out.write_bytes(ckpt.read_bytes())
    if args.waypoints:
        record_waypoints(args.out, WaypointConfig())

    from sesn.commands.evaluate import HEADER, format_row

    rows, table = {}, []
    for scenario in ("simple", "difficult"):
        res = evaluate_json(args.out, scenario, args.episodes, args.preference)
        rows[scenario] = {k: res[k] for k in ("sr", "cr", "tr", "at", "at_std", "ap", "ap_std",
                                              "ac", "ac_std")}
        w = np.array([float(x) for x in args.preference.split(",")])
        table.append(format_row(scenario, w, res))
    sidecar = {
        "weights": args.out.name,
        "method": data["method"],
        "command": run.get("command"),
        "seed": run.get("seed"),
        "resumes": run.get("resumes"),
        "git_commit": data.get("git_commit"),
        "sesn_version": data.get("sesn_version"),
        "wall_time_s": round(float(summary.get("wall_time_s", float("nan"))), 1),
        "env_steps": summary.get("env_steps"),
        "episodes": summary.get("episodes"),
        "updates": summary.get("updates"),
        "train_sr100": summary.get("train_sr100"),
        "checkpoint_shipped": args.checkpoint,
        "waypoints": WaypointConfig().as_dict() if args.waypoints else None,
        "note": args.note,
        "wall_time_note": ("wall_time_s, env_steps, episodes and updates are the run's counters "
                           "when the shipped checkpoint was written"),
        "full_run": _full_run(args.run_dir),
        "selection": (json.loads(args.selection.read_text()) if args.selection else None),
        "suites": _suite_summary(args.suites) if args.suites else None,
        "evaluation": {
            "command": (f"sesn evaluate {args.out.name} --map MAP --episodes {args.episodes} "
                        f"--preference {args.preference}"),
            "episodes": args.episodes,
            "git_commit": git_commit(),
            "preference": [float(x) for x in args.preference.split(",")],
            "results": rows,
            "table": "\n".join([HEADER, *table]),
        },
        "config": run.get("config"),
    }
    side = args.out.with_suffix(".yaml")
    side.write_text(yaml.safe_dump(sidecar, sort_keys=False, width=100))
    print(sidecar["evaluation"]["table"])
    print(f"wrote {args.out} ({args.out.stat().st_size} bytes) and {side}")
    git = subprocess.run(["git", "status", "--short", str(args.out.parent)],
                         capture_output=True, text=True)
    print(git.stdout, end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
