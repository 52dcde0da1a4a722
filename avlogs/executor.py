"""One way to run independent tasks in parallel: map tasks to ordered results.

Simulation (one task per flight), the perception-cache build and replay (one task per
grid) all go through :class:`Executor`. A task is a picklable top-level function applied
to a picklable argument; its result depends on the argument alone, so results are the
same, in the same order, for any number of workers, and any backend (the local process
pool here; a cluster backend plugs in behind the same :class:`Executor` protocol).

- ``map(fn, tasks, on_result=...)`` returns ``[fn(t) for t in tasks]`` in task order;
  ``on_result(i, result)`` is called in the caller's process as each task finishes (in
  completion order): progress bars and incremental saves hang there.
- A task that raises cancels the tasks not yet started and the error propagates.
- Ctrl-C (``KeyboardInterrupt``) cancels the pending tasks, stops the workers and
  propagates: nothing keeps running behind the caller's back. Workers ignore Ctrl-C
  themselves (the terminal sends it to every process of the command); the caller stops
  them with SIGTERM, which unwinds the running task like an exception — so a
  half-written output removes itself — and ends the worker without a traceback.

``workers=1`` runs the tasks in the calling process, one after the other (no pickling,
the same results).
"""

from __future__ import annotations

import functools
import os
import signal
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_EXCEPTION, Future, ProcessPoolExecutor, wait
from multiprocessing import get_context
from types import FrameType
from typing import Any, Protocol, TypeVar

from avlogs.errors import ConfigError

__all__ = ["Executor", "LocalExecutor", "OnResult", "make_executor"]

T = TypeVar("T")
R = TypeVar("R")

#: Called as ``on_result(task index, result)`` in the caller's process as each task ends.
OnResult = Callable[[int, R], None]


class Executor(Protocol):
    """Runs independent tasks; see the module docstring for the contract."""

    @property
    def workers(self) -> int:
        """How many tasks run at once."""
        ...

    def map(
        self, fn: Callable[[T], R], tasks: Sequence[T], *, on_result: OnResult[R] | None = None
    ) -> list[R]:
        """Return ``[fn(t) for t in tasks]``, in task order."""
        ...


class LocalExecutor:
    """Tasks in this process (``workers=1``) or a pool of ``workers`` spawned processes.

    Args:
        workers: Processes running tasks at once (>= 1).
        initializer: Called once in each worker process before its first task (e.g. to
            give torch one thread per process, so OpenMP threads do not contend). Not
            called for ``workers=1``, which runs in the caller's process as it is.

    Raises:
        ConfigError: If ``workers < 1``.
    """

    def __init__(self, workers: int = 1, initializer: Callable[[], None] | None = None) -> None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ConfigError(f"--workers must be an integer >= 1, got {workers!r}.")
        self._workers = workers
        self._initializer = initializer

    @property
    def workers(self) -> int:
        """How many tasks run at once."""
        return self._workers

    def map(
        self, fn: Callable[[T], R], tasks: Sequence[T], *, on_result: OnResult[R] | None = None
    ) -> list[R]:
        """Run the tasks here or on the pool; results in task order (module docstring)."""
        items = list(tasks)
        if self._workers == 1 or len(items) <= 1:
            out: list[R] = []
            for i, task in enumerate(items):
                out.append(fn(task))
                if on_result is not None:
                    on_result(i, out[-1])
            return out
        return self._pool_map(fn, items, on_result)

    def _pool_map(
        self, fn: Callable[[T], R], items: list[T], on_result: OnResult[R] | None
    ) -> list[R]:
        results: dict[int, R] = {}
        pool = ProcessPoolExecutor(
            min(self._workers, len(items)),
            mp_context=get_context("spawn"),
            initializer=functools.partial(_worker_start, self._initializer),
        )
        try:
            pending: dict[Future[R], int] = {
                pool.submit(_run_task, fn, t): i for i, t in enumerate(items)
            }
            while pending:
                done, _ = wait(pending, return_when=FIRST_EXCEPTION)
                for fut in sorted(done, key=pending.__getitem__):
                    i = pending.pop(fut)
                    results[i] = fut.result()  # re-raises a task's error here
                    if on_result is not None:
                        on_result(i, results[i])
        except BaseException:
            _stop(pool)
            raise
        pool.shutdown(wait=True)
        return [results[i] for i in range(len(items))]


class _Terminated(SystemExit):
    """Raised in a worker by SIGTERM: unwinds its task, then the worker exits quietly."""


def _on_sigterm(signum: int, _frame: FrameType | None) -> None:
    raise _Terminated(128 + signum)


def _worker_start(initializer: Callable[[], None] | None) -> None:
    """Set up a worker process: Ctrl-C is the caller's to handle, SIGTERM unwinds."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _on_sigterm)
    if initializer is not None:
        initializer()


def _run_task(fn: Callable[[T], R], task: T) -> R:
    """Run one task in a worker; when stopped, leave once the task has unwound."""
    try:
        return fn(task)
    except _Terminated as stop:
        os._exit(int(stop.code or 143))  # the pool would otherwise wait for its next task


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers now (an error or Ctrl-C)."""
    # The pool forgets its processes on shutdown: take them first.
    procs: dict[Any, Any] = dict(getattr(pool, "_processes", None) or {})
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in list(procs.values()):
        if proc.is_alive():
            proc.terminate()
    for proc in list(procs.values()):
        proc.join(timeout=5)
        if proc.is_alive():  # a task that ignores SIGTERM (stuck in C code)
            proc.kill()
            proc.join(timeout=5)


def make_executor(
    kind: str = "local", workers: int = 1, *, initializer: Callable[[], None] | None = None
) -> Executor:
    """Build the executor ``kind`` names (``local``: :class:`LocalExecutor`).

    Raises:
        ConfigError: An unknown kind or a bad worker count.
    """
    if kind == "local":
        return LocalExecutor(workers, initializer)
    raise ConfigError(f"--executor {kind!r} is unknown; use local.")
