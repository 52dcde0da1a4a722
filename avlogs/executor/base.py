"""What every executor shares: the protocol, the retry count, argument checks, messages."""

from __future__ import annotations

import signal
from collections.abc import Callable, Sequence
from typing import Final, Protocol, TypeVar

from avlogs.errors import ConfigError, ExecutorError

__all__ = [
    "EXECUTORS",
    "MAX_RETRIES",
    "Executor",
    "OnResult",
    "check_retries",
    "check_workers",
    "exit_text",
    "first_line",
    "lost_task",
]

#: The executor kinds :func:`~avlogs.executor.make_executor` builds (``--executor``).
EXECUTORS: Final = ("local", "ray")

#: Re-runs of a task whose worker process (or node) died, by every backend.
MAX_RETRIES: Final = 3

T = TypeVar("T")
R = TypeVar("R")

#: Called as ``on_result(task index, result)`` in the caller's process as each task ends.
OnResult = Callable[[int, R], None]


class Executor(Protocol):
    """Runs independent tasks; see :mod:`avlogs.executor` for the contract."""

    @property
    def workers(self) -> int:
        """How many tasks run at once."""
        ...

    def map(
        self, fn: Callable[[T], R], tasks: Sequence[T], *, on_result: OnResult[R] | None = None
    ) -> list[R]:
        """Return ``[fn(t) for t in tasks]``, in task order."""
        ...

    def close(self) -> None:
        """Release what the executor holds; it may not be used afterwards."""
        ...


def check_workers(workers: object) -> int:
    """``workers`` as a task count.

    Raises:
        ConfigError: Not an integer >= 1.
    """
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ConfigError(f"--workers must be an integer >= 1, got {workers!r}.")
    return workers


def check_retries(max_retries: object) -> int:
    """``max_retries`` as a count of re-runs.

    Raises:
        ConfigError: Not an integer >= 0.
    """
    if isinstance(max_retries, bool) or not isinstance(max_retries, int) or max_retries < 0:
        raise ConfigError(f"max_retries must be an integer >= 0, got {max_retries!r}.")
    return max_retries


def first_line(err: BaseException) -> str:
    """The first line of an error's message (its class name when it has none)."""
    text = str(err).strip()
    return text.splitlines()[0] if text else type(err).__name__


def lost_task(
    i: int, total: int, fn: Callable[..., object], attempts: int, why: str, *, died: str, whose: str
) -> ExecutorError:
    """The error for task ``i``, lost to a dying worker on each of its ``attempts``.

    Args:
        i: The task's index (0-based; the message counts from 1).
        total: Tasks in the map.
        fn: The task function (named in the message).
        attempts: Runs of the task, each lost.
        why: What the last loss looked like (``WorkerCrashedError: …``).
        died: What kept dying (``a worker process or node``).
        whose: Whose memory to check (``the nodes'``).
    """
    name = getattr(fn, "__qualname__", repr(fn))
    return ExecutorError(
        f"Task {i + 1} of {total} ({name}) was lost {attempts} times ({why}): {died} kept"
        f" dying. Rerun the same command to resume; check {whose} memory."
    )


def exit_text(exitcode: int | None) -> str:
    """How a process ended, in words (``killed by SIGKILL``, ``exited with status 1``)."""
    if exitcode is None:
        return "ended without an exit status"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exited with status {exitcode}"
