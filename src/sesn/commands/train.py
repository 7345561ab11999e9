"""``sesn train``: train SESN, SESN without ACL, TD3 or DDPG in the in-process worlds.

    sesn train --method sesn --config fast --seed 0 --out runs/sesn-fast
    sesn train --method sesn --out runs/sesn-fast --resume      # continue a stopped run

Checkpoints go to OUT/checkpoint.pt every few minutes (atomically), the final one to OUT/final.pt
and its actor to OUT/policy.pt; progress.csv and tb/ hold the learning curves.
"""

from __future__ import annotations

import argparse
import json
import shlex
import signal
import sys
from types import FrameType
from typing import Any

from sesn.agents import METHODS
from sesn.agents.shield import SHAPES


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--method", choices=METHODS, default="sesn",
                        help="sesn (TD3 with w + curriculum), sesn-no-acl, td3 or ddpg")
    parser.add_argument("--config", default="fast",
                        help="config YAML path or shipped name: fast (default) or paper")
    parser.add_argument("--seed", type=int, default=0, help="seed of worlds, networks, noise")
    parser.add_argument("--out", required=True, help="run directory")
    parser.add_argument("--resume", action="store_true",
                        help="continue the run in --out from its last checkpoint")
    parser.add_argument("--total-env-steps", type=int, default=None,
                        help="override run.total_env_steps")
    parser.add_argument("--max-minutes", type=float, default=None,
                        help="override run.max_minutes (wall-clock stop)")
    parser.add_argument("--shield", nargs="?", const=SHAPES[0], choices=SHAPES,
                        default=None, metavar="SHAPE",
                        help="train through the safety filter, its clearance kept by the robot "
                             "centre (circle, the default) or by the footprint (box); sets "
                             "run.shield and run.shield_shape, with --resume from the "
                             "checkpoint's step on (fine-tuning a run with it)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--baseline-preference", default=None, metavar="W",
                        help="td3 / ddpg only: the fixed w = safety,efficiency,smoothness of "
                             "the baseline's reward (default: the config's, 0.5,0.4,0.1)")
    parser.add_argument("--device", default="auto",
                        help="where the learner runs: auto (the GPU when torch sees one, "
                             "default), cpu or cuda[:N]")
    parser.add_argument("--backend", choices=["process", "ros"], default="process",
                        help="process: the in-process vectorised worlds (fast); ros: the sim node "
                             "in lockstep with goals from the curriculum node (slow, the paper's "
                             "setting; one world)")


def training_backend(name: str):
    """The trainer registered as ``name`` in the ``sesn.training_backends`` entry points."""
    from importlib.metadata import entry_points

    found = {ep.name: ep for ep in entry_points(group="sesn.training_backends")}
    if name not in found:
        raise ValueError(f"training backend '{name}' is not installed (found: "
                         f"{sorted(found) or 'none'}); run `make setup`")
    return found[name].load()


def _interrupt(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def stop_on_signals() -> None:
    """SIGTERM (kill, systemd, a job scheduler) and SIGINT stop the run like Ctrl-C: the trainer
    writes its checkpoint first. SIGINT is re-armed because a job started in the background by
    a non-interactive shell inherits it ignored."""
    signal.signal(signal.SIGTERM, _interrupt)
    signal.signal(signal.SIGINT, signal.default_int_handler)


def set_baseline_preference(cfg: Any, args: argparse.Namespace) -> None:
    """``--baseline-preference`` into the config; refused where it would mean nothing."""
    from sesn.agents import uses_preference
    from sesn.commands.evaluate import parse_vector
    from sesn.preferences import validate_preference

    if uses_preference(args.method):
        raise ValueError(f"--baseline-preference is the fixed w of td3 and ddpg; "
                         f"{args.method} draws w every episode")
    if args.resume:
        raise ValueError("--baseline-preference cannot change a run being resumed "
                         "(it goes on with its stored config)")
    w = validate_preference(parse_vector(args.baseline_preference, "--baseline-preference"))
    cfg.env.baseline_preference = w.tolist()


def run(args: argparse.Namespace) -> int:
    from sesn.agents.checkpoint import CheckpointError
    from sesn.training.config import load_config
    from sesn.training.dataclass_io import ConfigError
    from sesn.training.trainer import Trainer

    stop_on_signals()
    try:
        cfg = load_config(args.config)
        if args.baseline_preference is not None:
            set_baseline_preference(cfg, args)
        overrides = {k: v for k, v in (("total_env_steps", args.total_env_steps),
                                       ("max_minutes", args.max_minutes)) if v is not None}
        if args.shield:
            overrides.update(shield=True, shield_shape=args.shield)
        command = "sesn train " + shlex.join(sys.argv[2:] if len(sys.argv) > 2 else [])
        if args.backend == "ros":
            if args.shield or cfg.run.shield:
                raise ValueError("run.shield / --shield: the safety filter runs in the "
                                 "in-process trainer only (--backend process)")
            # the same learner fed over the ROS graph, registered by the sesn_policy package
            summary = training_backend("ros")(cfg, args.method, args.seed, args.out,
                                       resume=args.resume, progress=not args.no_progress,
                                       command=command, run_overrides=overrides)
            print(json.dumps(summary, indent=2))
            return 0
        from sesn.agents import resolve_device

        trainer = Trainer(cfg, args.method, args.seed, args.out, resume=args.resume,
                          progress=not args.no_progress, command=command,
                          run_overrides=overrides, device=resolve_device(args.device))
        summary = trainer.train()
    except (ConfigError, CheckpointError, ValueError) as exc:
        print(f"sesn train: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sesn train: interrupted; checkpoint written, resume with --resume",
              file=sys.stderr)
        return 130
    except OSError as exc:  # a full disk while writing the buffer or checkpoint
        print(f"sesn train: could not write the run's files: {exc}; the last complete "
              f"checkpoint in {args.out} is kept: make room, then run the same command with "
              f"--resume", file=sys.stderr)
        return 1
    print(json.dumps(summary, indent=2))
    return 0
