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

``workers=1`` runs the tasks in the calling process, one after the other (no pickling,
the same results). ``close()`` releases what an executor holds (a Ray it started); both
executors are context managers.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
import importlib.util
import logging
import os
import pickle
import signal
import socket
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from multiprocessing import get_context
from types import FrameType, TracebackType
from typing import Any, Final, Protocol, TypeVar

from avlogs.errors import ConfigError, ExecutorError

__all__ = [
    "EXECUTORS",
    "RAY_INSTALL_HINT",
    "Executor",
    "LocalExecutor",
    "OnResult",
    "RayExecutor",
    "make_executor",
]

#: The executor kinds :func:`make_executor` builds (``--executor``).
EXECUTORS: Final = ("local", "ray")

#: What to do when ``--executor ray`` finds no Ray.
RAY_INSTALL_HINT: Final = (
    "--executor ray needs Ray, which is not installed here; install it with"
    " `pip install 'avlogs[ray]'` (on the driver and every node of the cluster),"
    " or use --executor local."
)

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

    def close(self) -> None:
        """Release what the executor holds; it may not be used afterwards."""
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


class RayExecutor:
    """Tasks as Ray tasks: on a single-node Ray this process starts, or on a cluster.

    Each task runs ``fn(task)`` in a Ray worker process (one CPU each), in the folder
    the caller runs in (so relative paths mean the same there: a cluster's nodes need
    the caller's files at the same paths, e.g. a shared file system). Outputs are
    written by the tasks themselves, atomically, as with :class:`LocalExecutor`.

    - At most ``workers`` tasks are in flight; the next is submitted as one ends, and
      ``on_result`` is called here as each ends (a ``ray.wait`` loop).
    - A task whose worker process or node dies (a system failure) is run again, up to
      ``max_retries`` times, anywhere in the cluster; past that, :class:`ExecutorError`.
      An error raised by the task itself (an :class:`~avlogs.errors.AvlogsError`, or a
      bug) is never retried: it propagates here as the same class with the same message,
      after the tasks in flight are cancelled.
    - Ctrl-C cancels the tasks in flight (``ray.cancel``: a running task unwinds as on
      ``KeyboardInterrupt``, so a half-written output removes itself), submits nothing
      more and propagates.
    - Ray starts on the first :meth:`map` that has tasks. With no ``address`` this
      starts a local single-node Ray with ``workers`` CPUs (no dashboard, worker output
      not forwarded here) and :meth:`close` shuts it down; with an ``address`` it
      connects to that cluster and :meth:`close` only disconnects. A Ray this process
      had already initialised is used as it is and left running.

    Args:
        workers: Tasks in flight at once (>= 1); also the CPUs of a Ray this starts.
        address: ``HOST:PORT`` of a running cluster's head node (what ``ray start
            --head`` prints), or ``auto`` (the cluster started on this machine); None
            starts a local Ray.
        initializer: Called once in each Ray worker process before its first task.
        max_retries: Re-runs of a task lost to a dead worker process or node (>= 0).

    Raises:
        ConfigError: Ray is not installed (``pip install 'avlogs[ray]'``), a bad worker
            or retry count, or an address that is not ``HOST:PORT``.
        ExecutorError: Nothing listens at ``address`` (checked here, in 5 s at most).
    """

    def __init__(
        self,
        workers: int = 1,
        address: str | None = None,
        initializer: Callable[[], None] | None = None,
        *,
        max_retries: int = 3,
    ) -> None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ConfigError(f"--workers must be an integer >= 1, got {workers!r}.")
        if isinstance(max_retries, bool) or not isinstance(max_retries, int) or max_retries < 0:
            raise ConfigError(f"max_retries must be an integer >= 0, got {max_retries!r}.")
        if address is not None and not address.strip():
            raise ConfigError("--ray-address is empty; pass HOST:PORT of the head node.")
        if importlib.util.find_spec("ray") is None:
            raise ConfigError(RAY_INSTALL_HINT)
        if address is not None:
            _check_reachable(address)  # before any output is written, not at the first map
        self._workers = workers
        self._address = address
        self._initializer = initializer
        self._max_retries = max_retries
        self._ray: Any = None  # the ray module, once started
        self._remote: Any = None  # the task wrapper as a Ray remote function
        self._owned = False  # whether close() shuts Ray down

    @property
    def workers(self) -> int:
        """How many tasks run at once."""
        return self._workers

    @property
    def address(self) -> str | None:
        """The cluster's address, or None for a local Ray."""
        return self._address

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, err: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        """Shut down the Ray this executor started (a cluster only disconnects)."""
        ray, self._ray, self._remote = self._ray, None, None
        if ray is not None and self._owned and ray.is_initialized():
            ray.shutdown()
        self._owned = False

    def map(
        self, fn: Callable[[T], R], tasks: Sequence[T], *, on_result: OnResult[R] | None = None
    ) -> list[R]:
        """Run the tasks on Ray; results in task order (class and module docstrings).

        Raises:
            ExecutorError: The cluster cannot be reached, or a task was lost more often
                than ``max_retries`` allows.
        """
        items = list(tasks)
        if not items:
            return []
        self.start()
        ray, remote = self._ray, self._remote
        cwd = os.getcwd()
        results: dict[int, R] = {}
        pending: dict[Any, int] = {}
        order = iter(enumerate(items))

        def submit() -> None:
            for i, task in order:
                pending[remote.remote(fn, self._initializer, cwd, task)] = i
                if len(pending) >= self._workers:
                    return

        try:
            submit()
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                for ref in sorted(done, key=pending.__getitem__):
                    i = pending.pop(ref)
                    results[i] = self._get(ref, i, len(items), fn)
                    if on_result is not None:
                        on_result(i, results[i])
                submit()
        except BaseException:
            _cancel(ray, list(pending))
            raise
        return [results[i] for i in range(len(items))]

    def start(self) -> None:
        """Start or join Ray now (:meth:`map` does it when first given tasks); once.

        A caller running several verbs in one process (the pipeline) starts it first:
        the verbs' own executors then share this Ray and its warm worker processes.

        Raises:
            ConfigError: Ray cannot be imported.
            ExecutorError: The cluster cannot be reached, or a local Ray not started.
        """
        if self._ray is not None:
            return
        try:
            ray: Any = importlib.import_module("ray")
        except ImportError as err:
            raise ConfigError(f"{RAY_INSTALL_HINT} ({err})") from err
        self._remote = ray.remote(_run_ray_task).options(
            num_cpus=1, max_retries=self._max_retries, retry_exceptions=False
        )
        if ray.is_initialized():
            self._ray, self._owned = ray, False
            return
        options: dict[str, Any] = {"log_to_driver": False, "logging_level": logging.WARNING}
        if self._address is None:
            # "local": a new single-node Ray even where RAY_ADDRESS names a cluster; its
            # node's address is loopback (no probe of the network for one).
            options |= {
                "address": "local",
                "num_cpus": self._workers,
                "include_dashboard": False,
                "_node_ip_address": "127.0.0.1",
            }
        else:
            options["address"] = self._address
        try:
            ray.init(**options)
        except (Exception, SystemExit) as err:
            # Ray exits the process when a cluster stops answering while it connects;
            # a wrong token, another Ray version, a full /tmp: all the environment's.
            why = _first_line(err).rstrip(".")
            if self._address is None:
                raise ExecutorError(f"Could not start a local Ray: {why}.") from err
            raise ExecutorError(
                f"Could not connect to the Ray cluster at {self._address}: {why}. Check"
                " --ray-address (HOST:PORT of the head node, as `ray start --head` prints"
                " it), the cluster's token (RAY_AUTH_TOKEN or ~/.ray/auth_token) and that"
                " Ray's version here matches the cluster's."
            ) from err
        _ray_messages_to_stderr()
        self._ray, self._owned = ray, True

    def _get(self, ref: Any, i: int, total: int, fn: Callable[..., Any]) -> Any:
        """A finished task's result; its own error re-raised as it was raised."""
        ray = self._ray
        try:
            return ray.get(ref)
        except ray.exceptions.RayTaskError as err:
            cause = getattr(err, "cause", None)
            if isinstance(cause, Exception):
                raise cause from err  # the task's own error: same class, same message
            raise
        except ray.exceptions.TaskCancelledError:
            # Cancelled by someone else (`ray.cancel` elsewhere): as an interrupt.
            raise KeyboardInterrupt from None
        except ray.exceptions.RayError as err:
            name = getattr(fn, "__qualname__", repr(fn))
            raise ExecutorError(
                f"Task {i + 1} of {total} ({name}) was lost {self._max_retries + 1} times"
                f" ({type(err).__name__}: {_first_line(err)}): a worker process or node"
                " kept dying. Rerun the same command to resume; check the nodes' memory."
            ) from err


#: Per Ray worker process: the initializers already run (their pickled bytes).
_READY: set[bytes] = set()


def _run_ray_task(
    fn: Callable[[T], R], initializer: Callable[[], None] | None, cwd: str, task: T
) -> R:
    """One task in a Ray worker: set the process up once, work in the caller's folder."""
    if initializer is not None:
        key = pickle.dumps(initializer)
        if key not in _READY:
            initializer()
            _READY.add(key)
    try:
        if os.getcwd() != cwd:
            os.chdir(cwd)
    except OSError as err:
        raise ExecutorError(
            f"Folder {cwd} (where the command runs) is missing on Ray node"
            f" {socket.gethostname()}: the nodes need the caller's files at the same paths"
            f" (a shared file system). ({err.strerror})"
        ) from None
    return fn(task)


def _cancel(ray: Any, refs: list[Any]) -> None:
    """Cancel tasks in flight and give them a moment to unwind (their partial outputs)."""
    for ref in refs:
        with contextlib.suppress(Exception):  # already finished, or its node is gone
            ray.cancel(ref, force=False)
    if refs:
        with contextlib.suppress(Exception):  # Ray itself is going down
            ray.wait(refs, num_returns=len(refs), timeout=10)


def _ray_messages_to_stderr() -> None:
    """Send the cluster messages Ray's driver prints (a task retried because its node
    died, autoscaler events) to stderr: Ray prints them on stdout, where a verb's
    ``--json`` object goes. Uses Ray's private printer; left alone where it is absent."""
    worker = sys.modules.get("ray._private.worker")
    printer = getattr(worker, "print_to_stdstream", None)
    if worker is None or printer is None or printer in _OUR_PRINTERS:
        return

    def to_stderr(data: dict[str, Any], ignore_prefix: bool) -> None:
        printer({**data, "is_err": True}, ignore_prefix)

    _OUR_PRINTERS.add(to_stderr)
    setattr(worker, "print_to_stdstream", to_stderr)  # noqa: B010 - a module of Ray's


#: The printers :func:`_ray_messages_to_stderr` installed (so it wraps Ray's once).
_OUR_PRINTERS: set[Callable[..., None]] = set()


def _check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """Refuse an address where nothing listens (Ray itself retries for minutes, then exits).

    Raises:
        ConfigError: Not ``HOST:PORT`` (or ``auto``).
        ExecutorError: Nothing accepts a connection there.
    """
    if address == "auto":
        return
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ConfigError(
            f"--ray-address {address!r} is not HOST:PORT (e.g. 10.0.0.5:6379) or auto."
        )
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
    except OSError as err:
        raise ExecutorError(
            f"Nothing answers at --ray-address {address} ({err.strerror or err}): start the"
            f" head node there (`ray start --head --port {port}`) or pass its address."
        ) from None


def _first_line(err: BaseException) -> str:
    text = str(err).strip()
    return text.splitlines()[0] if text else type(err).__name__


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
