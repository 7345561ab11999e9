"""Exit statuses of a node process (``node_main.run_node``), as the bring-up reads them."""

from __future__ import annotations

import signal

BAD_PARAMETER_EXIT = 2
TEARDOWN_EXPIRED = -signal.SIGALRM  # ended by its own teardown deadline, after its exit work


def stopped_cleanly(status: int | None) -> bool:
    """After a requested stop: 0, or the teardown deadline passed once the node's exit work
    (a summary, closing a bag) was done, so nothing was lost."""
    return status in (0, TEARDOWN_EXPIRED)
