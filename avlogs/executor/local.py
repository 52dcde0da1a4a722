"""The local backend: tasks in this process, or on a pool of spawned worker processes.

A worker process that dies while it runs a task (out of memory, SIGKILL, a crash in C
code) breaks the whole pool: every task in flight on it fails with
``BrokenProcessPool``. The task that was running in the process that died is charged
one attempt; the others in flight were only stopped, and are not. All of them are run
again on a fresh pool, a task at most :data:`~avlogs.executor.base.MAX_RETRIES` times
more, as the Ray backend retries a task whose worker died; past that,
:class:`~avlogs.errors.ExecutorError`. Which task a process ran is known from a shared
array each worker writes when a task starts and ends.
"""

from __future__ import annotations

import functools
import logging
import os
import signal
from collections import deque
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from multiprocessing import get_context
from types import FrameType, TracebackType
from typing import Any, Final, TypeVar

from avlogs.executor.base import (
    MAX_RETRIES,
    OnResult,
    check_retries,
    check_workers,
    exit_text,
    lost_task,
)

__all__ = ["LocalExecutor"]

T = TypeVar("T")
R = TypeVar("R")

_log = logging.getLogger(__name__)

#: A task's slot in the shared array: not started (or re-queued), ended (returned or
#: raised), stopped by SIGTERM; while it runs, the slot holds its worker's process id.
_WAITING: Final = 0
_ENDED: Final = -1
_STOPPED: Final = -2


class LocalExecutor:
    """Tasks in this process (``workers=1``) or a pool of ``workers`` spawned processes.

    Args:
        workers: Processes running tasks at once (>= 1).
        initializer: Called once in each worker process before its first task (e.g. to
            give torch one thread per process, so OpenMP threads do not contend). Not
            called for ``workers=1``, which runs in the caller's process as it is.
        max_retries: Re-runs of a task whose worker process died while running it (>= 0).

    Raises:
        ConfigError: If ``workers < 1`` or ``max_retries < 0``.
    """

    def __init__(
        self,
        workers: int = 1,
        initializer: Callable[[], None] | None = None,
        *,
        max_retries: int = MAX_RETRIES,
    ) -> None:
        self._workers = check_workers(workers)
        self._max_retries = check_retries(max_retries)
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
        """Run the tasks here or on the pool; results in task order (:mod:`avlogs.executor`).

        Raises:
            ExecutorError: A task's worker process died more often than ``max_retries``
                allows.
        """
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
        lost_runs = [0] * len(items)
        todo = deque(range(len(items)))
        slots = get_context("spawn").RawArray("q", len(items))
        while todo:
            lost, exitcodes = self._pool_round(fn, items, todo, slots, results, on_result)
            if not lost:
                continue
            # The tasks whose process died under them; if none is known (a worker that
            # died starting up), every task in flight, so that retries still run out.
            dead = [i for i in lost if slots[i] > 0] or lost
            for i in dead:
                lost_runs[i] += 1
            for i in dead:
                if lost_runs[i] > self._max_retries:
                    pid = int(slots[i])
                    why = (
                        f"its worker process {exit_text(exitcodes.get(pid))}"
                        if pid > 0
                        else "a worker process of the pool died"
                    )
                    raise lost_task(
                        i,
                        len(items),
                        fn,
                        lost_runs[i],
                        why,
                        died="a worker process",
                        whose="the machine's",
                    )
            _log.info("a worker process died under tasks %s; running them again", dead)
            for i in reversed(lost):  # first again, in task order
                slots[i] = _WAITING
                todo.appendleft(i)
        return [results[i] for i in range(len(items))]

    def _pool_round(
        self,
        fn: Callable[[T], R],
        items: list[T],
        todo: deque[int],
        slots: Any,
        results: dict[int, R],
        on_result: OnResult[R] | None,
    ) -> tuple[list[int], dict[int, int | None]]:
        """Run ``todo``'s tasks on a fresh pool, at most ``workers`` in flight, until all
        are done or a worker dies; return the tasks in flight that the dead pool lost
        (none: all done) and the exit status of each of its processes, by process id."""
        pool = ProcessPoolExecutor(
            min(self._workers, len(todo)),
            mp_context=get_context("spawn"),
            initializer=functools.partial(_worker_start, self._initializer, slots),
        )
        # The pool forgets its processes when it breaks or shuts down: noted as they
        # start (a pool of spawned processes starts one at a submit, when none is idle).
        procs: dict[int, Any] = {}
        pending: dict[Future[R], int] = {}

        def submit() -> bool:
            """Fill the pool up to ``workers`` tasks in flight; False if it broke."""
            while todo and len(pending) < self._workers:
                try:
                    fut = pool.submit(_run_task, fn, items[todo[0]], todo[0])
                except BrokenProcessPool:  # a worker died since the last wait
                    return False
                pending[fut] = todo.popleft()
                procs.update(getattr(pool, "_processes", None) or {})
            return True

        try:
            whole = submit()
            while pending and whole:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in sorted(done, key=pending.__getitem__):
                    if isinstance(fut.exception(), BrokenProcessPool):
                        whole = False
                        continue
                    i = pending.pop(fut)
                    results[i] = fut.result()  # re-raises a task's error here
                    if on_result is not None:
                        on_result(i, results[i])
                whole = whole and submit()
            if not whole:
                _stop(pool, procs)
                return sorted(pending.values()), {p: q.exitcode for p, q in procs.items()}
        except BaseException:
            _stop(pool, procs)
            raise
        pool.shutdown(wait=True)
        return [], {}


class _Terminated(SystemExit):
    """Raised in a worker by SIGTERM: unwinds its task, then the worker exits quietly."""


def _on_sigterm(signum: int, _frame: FrameType | None) -> None:
    raise _Terminated(128 + signum)


#: In a worker process: the shared array of task slots (see :func:`_run_task`).
_SLOTS: list[Any] = []


def _worker_start(initializer: Callable[[], None] | None, slots: Any) -> None:
    """Set up a worker process: Ctrl-C is the caller's to handle, SIGTERM unwinds."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _on_sigterm)
    _SLOTS[:] = [slots]
    if initializer is not None:
        initializer()


def _run_task(fn: Callable[[T], R], task: T, index: int) -> R:
    """Run task ``index`` in a worker; when stopped, leave once the task has unwound.

    Its slot holds this process's id while it runs: a slot still holding one after the
    pool broke names the task whose process died under it."""
    slots = _SLOTS[0] if _SLOTS else None
    if slots is not None:
        slots[index] = os.getpid()
    try:
        out = fn(task)
    except _Terminated as stop:
        if slots is not None:
            slots[index] = _STOPPED
        os._exit(int(stop.code or 143))  # the pool would otherwise wait for its next task
    except BaseException:
        if slots is not None:
            slots[index] = _ENDED
        raise
    if slots is not None:
        slots[index] = _ENDED
    return out


def _stop(pool: ProcessPoolExecutor, procs: dict[int, Any]) -> None:
    """Cancel what has not started and end the workers now (an error, Ctrl-C, a worker
    that died)."""
    procs.update(getattr(pool, "_processes", None) or {})
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in list(procs.values()):
        if proc.is_alive():
            proc.terminate()
    for proc in list(procs.values()):
        proc.join(timeout=5)
        if proc.is_alive():  # a task that ignores SIGTERM (stuck in C code)
            proc.kill()
            proc.join(timeout=5)
