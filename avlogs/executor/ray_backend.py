"""The Ray backend: tasks as Ray tasks, on a single-node Ray this process starts or on a
cluster (``--executor ray [--ray-address HOST:PORT]``, docs/scale.md).

A Ray this process starts listens on the loopback interface only (127.0.0.1): nothing
of it can be reached from another machine. Ray itself turns a node address of
127.0.0.1 into the machine's outward one (and its servers then listen on every
interface) unless it runs as a local-only Ray, the way it runs on macOS and Windows;
:class:`RayExecutor` starts it that way and checks the node's address afterwards. To
serve other machines, start a head node (``ray start --head``) and pass its address.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.util
import ipaddress
import logging
import os
import pickle
import socket
import sys
from collections.abc import Callable, Iterator, Sequence
from types import TracebackType
from typing import Any, Final, TypeVar

from avlogs.errors import ConfigError, ExecutorError
from avlogs.executor.base import (
    MAX_RETRIES,
    OnResult,
    check_retries,
    check_workers,
    first_line,
    lost_task,
)

__all__ = ["LOOPBACK", "RAY_INSTALL_HINT", "RayExecutor"]

#: What to do when ``--executor ray`` finds no Ray.
RAY_INSTALL_HINT: Final = (
    "--executor ray needs Ray, which is not installed here; install it with"
    " `pip install 'avlogs[ray]'` (on the driver and every node of the cluster),"
    " or use --executor local."
)

#: The address a local Ray's node takes, and the only interface it listens on.
LOOPBACK: Final = "127.0.0.1"

T = TypeVar("T")
R = TypeVar("R")


class RayExecutor:
    """Tasks as Ray tasks: on a single-node Ray this process starts, or on a cluster.

    Each task runs ``fn(task)`` in a Ray worker process (one CPU each), in the folder
    the caller runs in (so relative paths mean the same there: a cluster's nodes need
    the caller's files at the same paths, e.g. a shared file system). Outputs are
    written by the tasks themselves, atomically, as with :class:`~avlogs.executor.LocalExecutor`.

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
      not forwarded here, listening on loopback only: module docstring) and
      :meth:`close` shuts it down; with an ``address`` it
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
        max_retries: int = MAX_RETRIES,
    ) -> None:
        workers = check_workers(workers)
        max_retries = check_retries(max_retries)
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
            ExecutorError: The cluster cannot be reached, or a local Ray not started (or
                started on an address other than loopback).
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
            # node's address is loopback, and so is every interface it listens on.
            options |= {
                "address": "local",
                "num_cpus": self._workers,
                "include_dashboard": False,
                "_node_ip_address": LOOPBACK,
            }
        else:
            options["address"] = self._address
        try:
            with _local_only() if self._address is None else contextlib.nullcontext():
                ray.init(**options)
        except (Exception, SystemExit) as err:
            # Ray exits the process when a cluster stops answering while it connects;
            # a wrong token, another Ray version, a full /tmp: all the environment's.
            why = first_line(err).rstrip(".")
            if self._address is None:
                raise ExecutorError(f"Could not start a local Ray: {why}.") from err
            raise ExecutorError(
                f"Could not connect to the Ray cluster at {self._address}: {why}. Check"
                " --ray-address (HOST:PORT of the head node, as `ray start --head` prints"
                " it), the cluster's token (RAY_AUTH_TOKEN or ~/.ray/auth_token) and that"
                " Ray's version here matches the cluster's."
            ) from err
        self._ray, self._owned = ray, True
        if self._address is None:
            _check_loopback(ray, self.close)
        _ray_messages_to_stderr()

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
            raise lost_task(
                i,
                total,
                fn,
                self._max_retries + 1,
                f"{type(err).__name__}: {first_line(err)}",
                died="a worker process or node",
                whose="the nodes'",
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


@contextlib.contextmanager
def _local_only() -> Iterator[None]:
    """Run ``ray.init`` as Ray runs a local-only Ray (on macOS and Windows): there it
    keeps a node address of 127.0.0.1 instead of replacing it with the machine's outward
    address, whose servers listen on every interface. Ray reads the switch
    (``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER``) once, at import, into a constant of its
    private module; it is set for the call and restored. Where a later Ray moved it,
    nothing is set, and :func:`_check_loopback` refuses what starts."""
    constants: Any = None
    with contextlib.suppress(ImportError):
        constants = importlib.import_module("ray._private.ray_constants")
    if constants is None or not hasattr(constants, "ENABLE_RAY_CLUSTER"):
        yield
        return
    before = constants.ENABLE_RAY_CLUSTER
    constants.ENABLE_RAY_CLUSTER = False
    try:
        yield
    finally:
        constants.ENABLE_RAY_CLUSTER = before


def _check_loopback(ray: Any, close: Callable[[], None]) -> None:
    """Refuse a local Ray whose node is not on loopback (it would listen beyond it).

    Raises:
        ExecutorError: The node's address is not a loopback address (after ``close``).
    """
    try:
        node = str(ray.util.get_node_ip_address())
        on_loopback = ipaddress.ip_address(node).is_loopback
    except (AttributeError, ValueError) as err:
        node, on_loopback = f"unknown ({first_line(err)})", False
    if not on_loopback:
        close()
        raise ExecutorError(
            f"The local Ray started on address {node}, not {LOOPBACK}: it would listen"
            " on the network, so it was stopped. Start a Ray head node yourself (`ray"
            " start --head --node-ip-address ADDRESS`) and pass --ray-address, or use"
            " --executor local."
        )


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
