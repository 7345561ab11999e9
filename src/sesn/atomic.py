"""Files written whole or not at all: the one temporary-file-and-rename writer of the project."""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO


@contextmanager
def atomic_write(path: Path, durable: bool = False) -> Iterator[BinaryIO]:
    """A binary file to write in place of ``path``: a temporary file beside it that replaces
    ``path`` when the block ends, after an fsync if ``durable``. On any failure (a full disk,
    an interrupt) the temporary file is removed and ``path`` is left as it was."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as f:
            yield f
            if durable:
                f.flush()
                os.fsync(f.fileno())
    except BaseException:
        tmp.unlink(missing_ok=True)  # a half-written file must not fill the disk further
        raise
    os.replace(tmp, path)


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` with ``atomic_write``."""
    with atomic_write(path) as f:
        f.write(text.encode("utf-8"))
