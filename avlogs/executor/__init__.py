"""One way to run independent tasks in parallel: map tasks to ordered results.

Simulation (one task per flight), the perception-cache build and replay (one task per
grid) all go through :class:`Executor`. A task is a picklable top-level function applied
to a picklable argument; its result depends on the argument alone, so results are the
same, in the same order, for any number of workers, and any backend: the local process
pool (:class:`LocalExecutor`) or Ray, on one machine or a cluster (:class:`RayExecutor`).

- ``map(fn, tasks, on_result=...)`` returns ``[fn(t) for t in tasks]`` in task order;
  ``on_result(i, result)`` is called in the caller's process as each task finishes (in
  completion order): progress bars and incremental saves hang there.
- A task that raises cancels the tasks not yet started and the error propagates.
- Ctrl-C (``KeyboardInterrupt``) cancels the pending tasks, stops the workers and
  propagates: nothing keeps running behind the caller's back. Workers ignore Ctrl-C
  themselves (the terminal sends it to every process of the command); the caller stops
  them with SIGTERM, which unwinds the running task like an exception — so a
  half-written output removes itself — and ends the worker without a traceback.

- A task whose worker process dies under it (out of memory, SIGKILL: a system failure)
  is run again, up to :data:`MAX_RETRIES` times, by either backend; past that,
  :class:`~avlogs.errors.ExecutorError` (one ``error:`` line from the CLI). An error the
  task raises itself is never retried.

``workers=1`` runs the tasks in the calling process, one after the other (no pickling,
the same results). ``close()`` releases what an executor holds (a Ray it started); both
executors are context managers.

Modules: :mod:`~avlogs.executor.base` (the protocol, the retry count, checks),
:mod:`~avlogs.executor.local` (the process pool), :mod:`~avlogs.executor.ray_backend`
(Ray; a local Ray listens on loopback only).
"""

from __future__ import annotations

from collections.abc import Callable

from avlogs.errors import ConfigError
from avlogs.executor.base import EXECUTORS, MAX_RETRIES, Executor, OnResult
from avlogs.executor.local import LocalExecutor
from avlogs.executor.ray_backend import RAY_INSTALL_HINT, RayExecutor

__all__ = [
    "EXECUTORS",
    "MAX_RETRIES",
    "RAY_INSTALL_HINT",
    "Executor",
    "LocalExecutor",
    "OnResult",
    "RayExecutor",
    "make_executor",
]


def make_executor(
    kind: str = "local",
    workers: int = 1,
    *,
    initializer: Callable[[], None] | None = None,
    address: str | None = None,
) -> Executor:
    """Build the executor ``kind`` names: ``local`` (:class:`LocalExecutor`) or ``ray``
    (:class:`RayExecutor`, on the cluster at ``address``, or a local Ray when None).

    Raises:
        ConfigError: An unknown kind, a bad worker count, an address without ``ray``, or
            ``ray`` without Ray installed.
        ExecutorError: Nothing listens at ``address``.
    """
    if kind == "local":
        if address is not None:
            raise ConfigError(
                f"--ray-address {address} needs --executor ray (the local pool has no address)."
            )
        return LocalExecutor(workers, initializer)
    if kind == "ray":
        return RayExecutor(workers, address, initializer)
    raise ConfigError(f"--executor {kind!r} is unknown; use {' or '.join(EXECUTORS)}.")
