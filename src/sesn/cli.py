"""The sesn command line: one subcommand per job, each implemented in its own module.

Every command module exposes ``configure(parser)`` to add its arguments and
``run(args) -> int`` to do the work. Modules are imported only when their
command runs, so ``sesn --help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# command name -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "render": ("sesn.commands.render", "draw a scenario (and trajectories) to a PNG"),
    "bench": ("sesn.commands.bench", "benchmark the simulator (the ROS graph: make bench-graph)"),
    "train": ("sesn.commands.train", "train a policy (SESN, SESN without ACL, TD3, DDPG)"),
    "evaluate": ("sesn.commands.evaluate", "evaluate a checkpoint or a recorded bag"),
    "record": ("sesn.commands.record", "record ROS topics to a rosbag2 bag"),
    "up": ("sesn.commands.up", "start the sim, policy and curriculum nodes"),
    "demo": ("sesn.commands.demo", "the README's main job: drive, record, evaluate, plot"),
}


def build_parser() -> tuple[argparse.ArgumentParser, dict[str, argparse.ArgumentParser]]:
    parser = argparse.ArgumentParser(prog="sesn", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    subparsers = {}
    for name, (_, help_text) in COMMANDS.items():
        subparsers[name] = sub.add_parser(name, help=help_text, description=help_text)
    return parser, subparsers


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser, subparsers = build_parser()
    name = argv[0] if argv and argv[0] in COMMANDS else None
    if name is None:
        parser.parse_args(argv)  # prints help or the error for an unknown command
        parser.print_help()
        return 2
    module = importlib.import_module(COMMANDS[name][0])
    module.configure(subparsers[name])
    args = parser.parse_args(argv)
    return int(module.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
