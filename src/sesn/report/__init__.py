"""``sesn report``: the paper's evaluation (Table 2, Table 3, Fig. 4, 6, 7 and the Pareto front)
reproduced from a sweep directory, as Markdown (OUT/README.md) with PNG figures beside it.

Only the sweep directory is read: DIR/sweep.json and the files its jobs wrote (sesn.sweep.work).
A number is a mean over seeds with a 95 % Student-t confidence interval (one seed: the mean
alone). Anything missing (a failed, blocked or pending job, or a result file that is gone) is a
"-" in its cell and is listed under "Missing results"; the report never stops for it. The
paper's own figures (sesn.report.paper) are printed beside ours, labelled PAPER_LABEL: they come
from the paper's Gazebo worlds, not ours.

paper: the paper's numbers; stats: means and intervals; data: reading the sweep; tables and
figures: the report's sections.
"""

from __future__ import annotations

from pathlib import Path

from sesn.atomic import atomic_write_text
from sesn.report.data import Sweep
from sesn.report.figures import fig4, fig6, fig7, pareto
from sesn.report.paper import PAPER_LABEL
from sesn.report.stats import Estimate, format_estimate, mean_ci
from sesn.report.tables import (
    header,
    missing,
    not_in_sweep,
    runs_table,
    statistics_note,
    table2,
    table3,
)

__all__ = ["PAPER_LABEL", "Estimate", "Sweep", "build_report", "format_estimate", "mean_ci",
           "write_report"]


def build_report(sweep: Sweep, out: Path) -> str:
    """The Markdown text; the figures are written into ``out`` on the way."""
    sections = [header(sweep), runs_table(sweep), statistics_note(sweep), table2(sweep),
                table3(sweep), fig4(sweep, out), fig6(sweep, out), fig7(sweep, out),
                pareto(sweep, out), not_in_sweep(), missing(sweep)]  # missing() last: it lists
    return "\n".join(line for section in sections for line in section)  # the others' gaps


def write_report(sweep_dir: Path, out: Path) -> Path:
    """Write OUT/README.md and its figures from the sweep in ``sweep_dir``; returns the path.
    SweepError when ``sweep_dir`` is not a sweep directory."""
    sweep = Sweep.load(Path(sweep_dir))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    text = build_report(sweep, out)
    path = out / "README.md"
    atomic_write_text(path, text)
    return path
