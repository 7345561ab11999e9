"""The ``--jobs`` option of the reports: their independent parts in worker processes.

Every part (a suite, a report section) has its own episodes and seeds, so running parts side
by side gives the same results as one process. Workers are spawned, not forked (torch's and
numba's threads do not survive a fork), and take the parent's ``--torch-threads``: a spawned
interpreter would otherwise give torch every core and oversubscribe the machine. A worker
whose parent is gone (killed by a signal it could not pass on) stops within a second instead
of computing on for nobody.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager

from sesn.torch_threads import set_torch_threads


def job_count(text: str) -> int:
    """argparse type: a whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--jobs must be a whole number, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"--jobs must be at least 1, got {n}")
    return n


def add_jobs_argument(parser: argparse.ArgumentParser, what: str) -> None:
    parser.add_argument("--jobs", type=job_count, default=1, metavar="N",
                        help=f"processes that run {what} side by side (default 1: in turn; "
                             "the results are the same)")


PARENT_CHECK_S = 1.0
"""Seconds between a worker's checks that its parent still runs."""


def _exit_when_orphaned(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(PARENT_CHECK_S)
    os._exit(1)  # the parent is gone: nobody will read this worker's results


def _start_worker(torch_threads: int, parent: int) -> None:
    """Worker initializer: the parent's torch threads, and a watch on the parent."""
    set_torch_threads(torch_threads)
    threading.Thread(target=_exit_when_orphaned, args=(parent,), daemon=True).start()


@contextmanager
def process_pool(jobs: int, torch_threads: int) -> Iterator[ProcessPoolExecutor | None]:
    """A pool of ``jobs`` spawned workers using ``torch_threads`` each, shut down on leaving;
    None for one job (the parts run here, in turn)."""
    if jobs <= 1:
        yield None
        return
    with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_start_worker,
                             initargs=(torch_threads, os.getpid())) as pool:
        yield pool
