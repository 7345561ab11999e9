"""``sesn report``: the paper's tables and figures from a sweep directory.

    sesn report sweeps/paper                     # writes sweeps/paper/report/README.md + PNGs
    sesn report sweeps/paper --out docs/results  # elsewhere

Reads only the sweep directory made by ``sesn sweep`` (DIR/sweep.json and the files its jobs
wrote) and writes OUT/README.md with Table 2 (every map of the sweep), Table 3, the Pareto front
over the simplex grid and Fig. 4, 6 and 7 as PNGs beside it, each number a mean over seeds with
its 95 % Student-t interval, the paper's own numbers beside ours. A result the sweep has not
produced (failed, blocked, pending, file gone) is a "-" and is listed at the end; a sweep still
running can be reported. Prints the README's path. Exit status 2 when DIR is not a sweep.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("dir", type=Path, metavar="DIR", help="sweep directory (sesn sweep --out)")
    parser.add_argument("--out", type=Path, default=None,
                        help="report directory: README.md and the figures (default DIR/report)")


def run(args: argparse.Namespace) -> int:
    from sesn.report import write_report
    from sesn.sweep.spec import SweepError

    out = args.out if args.out is not None else args.dir / "report"
    try:
        path = write_report(args.dir, out)
    except SweepError as exc:
        print(f"sesn report: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"sesn report: cannot write the report into {out}: {exc}", file=sys.stderr)
        return 1
    print(path)
    return 0
