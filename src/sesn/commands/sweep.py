"""``sesn sweep``: train and evaluate methods x seeds as Ray tasks, resumably.

    sesn sweep --methods sesn,sesn-no-acl,td3,ddpg --seeds 0,1,2 --config fast --out sweeps/paper
    sesn sweep ... --address HEAD:6379          # on a running Ray cluster (README)

Each training run (``sesn train`` into OUT/runs/<method>-seed<N>/) is one Ray task of
--cpus-per-run CPUs; its checkpoint is chosen on the validation maps (or --checkpoint final),
then every evaluation (run x map x preference, and the simplex grid for the methods that see w)
is another task. OUT/sweep.json indexes runs, status and results. Running the same command again
resumes: finished jobs are skipped, interrupted runs continue from their checkpoints, failed
ones are tried again. Exit status 1 when a job failed (each named with its log), 2 on bad input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--methods", default="sesn,sesn-no-acl,td3,ddpg",
                        help="comma-separated methods (default: all four)")
    parser.add_argument("--seeds", default="0,1,2", help="training seeds: 0,1,2 or 0-4")
    parser.add_argument("--config", default="fast", help="training config: fast, paper or FILE")
    parser.add_argument("--total-env-steps", type=int, default=None,
                        help="override run.total_env_steps of every run")
    parser.add_argument("--out", required=True, type=Path, help="sweep directory")
    parser.add_argument("--maps", default="simple,difficult",
                        help="evaluation maps (names or scenario YAML paths)")
    parser.add_argument("--episodes", type=int, default=100, help="episodes per evaluation row")
    parser.add_argument("--grid-step", type=float, default=0.1,
                        help="simplex grid spacing of the Pareto front (0: none)")
    parser.add_argument("--grid-map", default="difficult", help="map of the simplex grid")
    parser.add_argument("--grid-episodes", type=int, default=20, help="episodes per grid point")
    parser.add_argument("--checkpoint", choices=("selected", "final"), default="selected",
                        help="evaluate the snapshot chosen on the validation maps, or the final")
    parser.add_argument("--validation-episodes", type=int, default=20,
                        help="episodes per validation map when choosing the snapshot")
    parser.add_argument("--address", default=None,
                        help="join this Ray cluster (HOST:PORT, ray://HOST:PORT, auto) "
                             "instead of starting a local one")
    parser.add_argument("--num-cpus", type=int, default=None,
                        help="CPUs of the local Ray (default: all of this machine's)")
    parser.add_argument("--cpus-per-run", type=float, default=1.0,
                        help="CPUs each training run takes (default 1)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def build_spec(args: argparse.Namespace):
    from sesn.mo_metrics import simplex_grid
    from sesn.sweep.spec import SweepError, SweepSpec, config_digest, parse_methods, parse_seeds
    from sesn.training.config import config_to_dict, load_config
    from sesn.world.scenario import load_scenario

    methods, seeds = parse_methods(args.methods), parse_seeds(args.seeds)
    cfg = load_config(args.config)
    if args.total_env_steps is not None:
        if args.total_env_steps < 1:
            raise SweepError("--total-env-steps must be at least 1")
        cfg.run.total_env_steps = args.total_env_steps
    maps = tuple(x.strip() for x in args.maps.split(",") if x.strip())
    if not maps:
        raise SweepError("--maps names no map")
    for name in (*maps, args.grid_map):
        load_scenario(name)  # a bad map fails here, before anything runs
    for flag, value in (("--episodes", args.episodes), ("--grid-episodes", args.grid_episodes),
                        ("--validation-episodes", args.validation_episodes)):
        if value < 1:
            raise SweepError(f"{flag} must be at least 1, got {value}")
    try:
        if args.grid_step < 0:
            raise ValueError
        if args.grid_step > 0:
            simplex_grid(args.grid_step)
    except (ValueError, ZeroDivisionError):
        raise SweepError(f"--grid-step {args.grid_step} must divide 1 (0.1, 0.2, 0.25, 0.5) "
                         "or be 0") from None
    if args.num_cpus is not None and args.num_cpus <= 0:
        raise SweepError("--num-cpus must be positive")
    if args.cpus_per_run <= 0:
        raise SweepError("--cpus-per-run must be positive")
    if args.address and args.num_cpus is not None:
        raise SweepError("--num-cpus sizes a local Ray; a cluster given by --address has its own")
    # a relative config path is stored as given; the runs resolve it from the same directory
    config = args.config if not Path(args.config).is_file() else str(Path(args.config).resolve())
    return SweepSpec(methods=methods, seeds=seeds, config=config,
                     config_sha256=config_digest(config_to_dict(cfg)),
                     total_env_steps=args.total_env_steps, maps=maps, episodes=args.episodes,
                     grid_step=args.grid_step, grid_map=args.grid_map,
                     grid_episodes=args.grid_episodes, checkpoint=args.checkpoint,
                     validation_episodes=args.validation_episodes)


def run(args: argparse.Namespace) -> int:
    from sesn.sweep.runner import Runner
    from sesn.sweep.spec import SweepError
    from sesn.training.dataclass_io import ConfigError
    from sesn.world.scenario import ScenarioError

    try:
        spec = build_spec(args)
        return Runner(spec, args.out, address=args.address, num_cpus=args.num_cpus,
                      cpus_per_run=args.cpus_per_run, progress=not args.no_progress).run()
    except (SweepError, ConfigError, ScenarioError) as exc:
        print(f"sesn sweep: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"sesn sweep: interrupted; run the same command again to resume ({args.out})",
              file=sys.stderr)
        return 130
