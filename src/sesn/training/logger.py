"""Run logging at the edge of the trainer: CSV rows, TensorBoard scalars, a progress bar."""

from __future__ import annotations

import csv
import sys
from pathlib import Path
from typing import Any


class RunLogger:
    """Appends scalar rows to ``progress.csv`` and TensorBoard event files under ``out``."""

    def __init__(self, out: Path, total: int, initial: int = 0, progress: bool = True) -> None:
        self.out = Path(out)
        self.csv_path = self.out / "progress.csv"
        self._fields: list[str] | None = None
        if self.csv_path.exists():
            with open(self.csv_path, newline="") as f:
                header = next(csv.reader(f), None)
            self._fields = header or None
        self.tb: Any = None
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tb = SummaryWriter(str(self.out / "tb"))
        except ImportError:  # tensorboard is optional at run time
            self.tb = None
        self.bar: Any = None
        if progress:
            from tqdm import tqdm

            self.bar = tqdm(total=total or None, initial=initial, unit="step", smoothing=0.05,
                            dynamic_ncols=True, file=sys.stderr)

    def scalars(self, step: int, values: dict[str, float]) -> None:
        """One CSV row and one TensorBoard point per value."""
        row = {"env_steps": step, **values}
        if self._fields is None:
            self._fields = list(row)
            with open(self.csv_path, "w", newline="") as f:
                csv.writer(f).writerow(self._fields)
        with open(self.csv_path, "a", newline="") as f:
            csv.writer(f).writerow([row.get(k, "") for k in self._fields])
        if self.tb is not None:
            for k, v in values.items():
                self.tb.add_scalar(k, v, step)
            self.tb.flush()

    def progress(self, advance: int, postfix: dict[str, Any]) -> None:
        """Advance the bar by ``advance`` steps and show ``postfix``."""
        if self.bar is not None:
            self.bar.update(advance)
            self.bar.set_postfix(postfix, refresh=False)

    def write(self, message: str) -> None:
        """A line above the bar (or on stderr)."""
        if self.bar is not None:
            self.bar.write(message, file=sys.stderr)
        else:
            print(message, file=sys.stderr)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        if self.tb is not None:
            self.tb.close()
