"""``sesn probe [CHECKPOINT]``: which opening widths a policy drives through (sesn.probe)."""

from __future__ import annotations

import argparse
import json
import sys

from sesn.commands.evaluate import parse_vector
from sesn.torch_threads import add_torch_threads_argument, set_torch_threads


def configure(parser: argparse.ArgumentParser) -> None:
    from sesn.agents import DEFAULT_WEIGHTS
    from sesn.probe import PROBE_OFFSETS, PROBE_WIDTHS

    parser.add_argument("checkpoint", nargs="?", default=str(DEFAULT_WEIGHTS),
                        help="checkpoint or policy file (default: the shipped policy)")
    parser.add_argument("--widths", default=",".join(f"{w:g}" for w in PROBE_WIDTHS),
                        help="opening widths in metres, comma-separated (default %(default)s)")
    parser.add_argument("--offsets", default=",".join(f"{d:g}" for d in PROBE_OFFSETS),
                        help="lateral start offsets from the opening's axis in metres, one "
                             "episode each, comma-separated (default %(default)s)")
    parser.add_argument("--preference", default="0.55,0.35,0.1",
                        help="w = safety,efficiency,smoothness (default %(default)s)")
    parser.add_argument("--seed", type=int, default=0)
    add_torch_threads_argument(parser)
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")


def _floats(text: str, name: str) -> list[float]:
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ValueError(f"--{name} must be comma-separated numbers, got {text!r}") from None


def run(args: argparse.Namespace) -> int:
    from sesn.agents import CheckpointError, load_policy
    from sesn.preferences import PreferenceError, validate_preference
    from sesn.probe import check_offsets, check_widths, passage_probe

    try:
        widths = check_widths(_floats(args.widths, "widths"))
        offsets = check_offsets(_floats(args.offsets, "offsets"))
        w = validate_preference(parse_vector(args.preference, "preference"))
        set_torch_threads(args.torch_threads)
        policy = load_policy(args.checkpoint)
    except (CheckpointError, PreferenceError, ValueError) as exc:
        print(f"sesn probe: {exc}", file=sys.stderr)
        return 2
    if not args.json:
        print(f"{'width [m]':>9}  {'SR %':>5}  {'CR %':>5}  outcomes by offset "
              f"({', '.join(f'{d:g}' for d in offsets)} m; s/c/t = success/collision/timeout)")

    rows = passage_probe(policy.act, widths, offsets, tuple(w), args.seed,
                         world_options=policy.world_options)
    if args.json:
        print(json.dumps({"checkpoint": str(args.checkpoint), "preference": w.tolist(),
                          "offsets": offsets, "rows": rows}, indent=2))
    else:
        for r in rows:
            print(f"{r['width']:>9.2f}  {100 * r['sr']:>5.0f}  {100 * r['cr']:>5.0f}  "
                  f"{r['outcomes']}")
    return 0
