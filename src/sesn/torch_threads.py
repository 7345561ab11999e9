"""The ``--torch-threads`` option of the commands that run a policy (evaluation, reports).

Their networks run batches of about ten observations, which one thread computes as fast as
several, while torch's default takes every core: two evaluations side by side on a 2-core
machine (or one beside a training run) then oversubscribe it and run many times slower. So
these commands use one thread unless told otherwise (``sesn bench`` measures the difference).
"""

from __future__ import annotations

import argparse

DEFAULT_TORCH_THREADS = 1


def thread_count(text: str) -> int:
    """argparse type: a whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--torch-threads must be a whole number, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"--torch-threads must be at least 1, got {n}")
    return n


def add_torch_threads_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--torch-threads", type=thread_count, default=DEFAULT_TORCH_THREADS,
                        metavar="N", help="threads torch may use for the policy's networks "
                        f"(default {DEFAULT_TORCH_THREADS}: evaluations side by side do not "
                        "oversubscribe the cores)")


def set_torch_threads(n: int) -> None:
    """torch.set_num_threads(n) for this process (torch imported only here)."""
    import torch

    torch.set_num_threads(thread_count(str(n)))
