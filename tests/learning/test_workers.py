"""The reports' worker processes (sesn.training.workers): --jobs is checked, and a worker whose
parent was killed stops instead of computing on for nobody."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sesn.training.workers import PARENT_CHECK_S, job_count

PARENT = """
import os, time
from sesn.training.workers import process_pool

if __name__ == "__main__":
    with process_pool(2, 1) as pool:
        pids = {pool.submit(os.getpid).result() for _ in range(6)}
        for _ in range(2):
            pool.submit(time.sleep, 300)  # a part that would run long after its parent
        print(" ".join(map(str, sorted(pids))), flush=True)
        time.sleep(300)
"""


def running(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        state = Path(f"/proc/{pid}/status").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return False
    return "\nState:\tZ" not in state


def test_job_count_takes_whole_numbers_from_one():
    assert job_count("3") == 3
    for bad in ("0", "-1", "two", "1.5"):
        with pytest.raises(argparse.ArgumentTypeError, match="--jobs"):
            job_count(bad)


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads /proc")
def test_workers_stop_when_their_parent_is_killed(tmp_path):
    script = tmp_path / "parent.py"
    script.write_text(PARENT)
    parent = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True,
                              env={**os.environ, "OMP_NUM_THREADS": "1"})
    try:
        line = parent.stdout.readline()
        pids = [int(x) for x in line.split()]
        assert pids and all(running(pid) for pid in pids), line
    finally:
        parent.kill()  # SIGKILL: the parent cannot shut its pool down
        parent.wait(timeout=30)
    deadline = time.monotonic() + 20 * PARENT_CHECK_S + 10.0
    while any(running(pid) for pid in pids) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not any(running(pid) for pid in pids), f"workers {pids} outlived their parent"
