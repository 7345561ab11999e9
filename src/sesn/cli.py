"""The sesn command line: one subcommand per job, each implemented in its own module.

Every command module exposes ``configure(parser)`` to add its arguments and
``run(args) -> int`` to do the work. Modules are imported only when their
command runs, so ``sesn --help`` stays fast. The commands that run ROS nodes
(``up``, ``record``, ``demo``, ``view``) belong to the ``sesn_bringup`` package,
which registers them under the ``sesn.commands`` entry-point group: the core
names no ROS module and imports no rclpy.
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
    "probe": ("sesn.commands.probe", "which doorway widths a policy drives through"),
    "bag": ("sesn.commands.bag", "rosbag2 bag tools: reindex a bag whose recorder was killed"),
    "sweep": ("sesn.commands.sweep", "train and evaluate methods x seeds as Ray tasks, resumably"),
    "report": ("sesn.commands.report", "the paper's tables and figures from a sweep directory"),
}
PLUGIN_GROUP = "sesn.commands"


def plugin_commands() -> dict[str, tuple[str, str]]:
    """Commands registered by installed packages (sesn_bringup): name -> (module, help).

    The help line is the module docstring's first line, read without importing the module.
    """
    import ast
    from importlib.metadata import entry_points
    from importlib.util import find_spec

    found: dict[str, tuple[str, str]] = {}
    for ep in entry_points(group=PLUGIN_GROUP):
        help_text = f"(from {ep.value})"
        spec = find_spec(ep.value.split(":")[0]) if ep.value else None
        if spec is not None and spec.origin:
            try:
                with open(spec.origin) as source:
                    doc = ast.get_docstring(ast.parse(source.read())) or ""
                if doc:
                    help_text = doc.splitlines()[0].split(": ", 1)[-1].rstrip(".")
            except (OSError, SyntaxError):
                pass
        found.setdefault(ep.name, (ep.value, help_text))
    return found


def all_commands() -> dict[str, tuple[str, str]]:
    return {**plugin_commands(), **COMMANDS}


def build_parser() -> tuple[argparse.ArgumentParser, dict[str, argparse.ArgumentParser]]:
    parser = argparse.ArgumentParser(prog="sesn", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    subparsers = {}
    for name, (_, help_text) in all_commands().items():
        subparsers[name] = sub.add_parser(name, help=help_text, description=help_text)
    return parser, subparsers


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser, subparsers = build_parser()
    commands = all_commands()
    name = argv[0] if argv and argv[0] in commands else None
    if name is None:
        parser.parse_args(argv)  # prints help or the error for an unknown command
        parser.print_help()
        return 2
    module = importlib.import_module(commands[name][0])
    module.configure(subparsers[name])
    args = parser.parse_args(argv)
    return int(module.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
