"""Task functions for the RayExecutor's contract (``tests/ray_run.py contract``).

In a module of their own, importable by Ray's worker processes (``PYTHONPATH`` holds the
repository), so that a worker keeps module state between tasks as a pool process does.
Attempts are counted in files under the folder each task is given, since a crashed
worker takes its memory with it.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from avlogs.errors import ReplayError

#: Times :func:`count_init` ran in this process.
INIT_CALLS = [0]


def count_init() -> None:
    """The initializer: counts its calls in this process."""
    INIT_CALLS[0] += 1


def describe(job: tuple[int, float]) -> tuple[int, int, int, str]:
    """Sleep ``job[1]`` s; return (task, process id, initializer calls here, folder)."""
    i, nap_s = job
    time.sleep(nap_s)
    return i, os.getpid(), INIT_CALLS[0], os.getcwd()


def _attempt(folder: str, i: int) -> int:
    """Record one more attempt of task ``i``; return how many there were before."""
    base = Path(folder)
    before = len(list(base.glob(f"{i}.*")))
    (base / f"{i}.{before}").touch()
    return before


def fail_on_three(job: tuple[str, int]) -> int:
    """Task 3 raises a ReplayError (an application error: never retried)."""
    folder, i = job
    _attempt(folder, i)
    if i == 3:
        raise ReplayError(f"task {i} failed: grid {i} has no views")
    time.sleep(0.2)
    return i


def crash_once(job: tuple[str, int]) -> int:
    """The worker process dies on each task's first attempt (a system failure)."""
    folder, i = job
    if _attempt(folder, i) == 0:
        os._exit(1)
    return i * 10


def crash_always(job: tuple[str, int]) -> int:
    """The worker process dies on every attempt."""
    folder, i = job
    _attempt(folder, i)
    os._exit(1)
