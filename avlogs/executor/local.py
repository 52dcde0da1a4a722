"""The local backend: tasks in this process, or on a pool of spawned worker processes."""

from __future__ import annotations

import functools
import os
import signal
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from multiprocessing import get_context
from types import FrameType, TracebackType
from typing import Any, TypeVar

from avlogs.executor.base import OnResult, check_workers

__all__ = ["LocalExecutor"]

T = TypeVar("T")
R = TypeVar("R")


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
        self._workers = check_workers(workers)
        self._initializer = initializer

    @property
    def workers(self) -> int:
        """How many tasks run at once."""
        return self._workers

    def close(self) -> None:
        """Nothing to release: each :meth:`map` starts and stops its own pool."""

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, err: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def map(
        self, fn: Callable[[T], R], tasks: Sequence[T], *, on_result: OnResult[R] | None = None
    ) -> list[R]:
        """Run the tasks here or on the pool; results in task order (:mod:`avlogs.executor`)."""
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
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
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
