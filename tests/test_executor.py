"""The executor contract: ordered results, on_result per task, errors and Ctrl-C stop work."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from avlogs.errors import ConfigError
from avlogs.executor import LocalExecutor, make_executor


def square_slowly(x: int) -> int:
    """Later tasks finish first, so completion order differs from task order."""
    time.sleep(0.05 * (4 - x % 4))
    return x * x


def fail_on_three(x: int) -> int:
    if x == 3:
        raise ValueError(f"task {x} failed")
    return x


@pytest.mark.parametrize("workers", [1, 2])
def test_results_in_task_order(workers: int) -> None:
    seen: list[tuple[int, int]] = []
    out = LocalExecutor(workers).map(
        square_slowly, list(range(6)), on_result=lambda i, r: seen.append((i, r))
    )
    assert out == [x * x for x in range(6)]
    assert sorted(seen) == [(i, i * i) for i in range(6)]


@pytest.mark.parametrize("workers", [1, 2])
def test_a_failing_task_raises_its_error(workers: int) -> None:
    with pytest.raises(ValueError, match="task 3 failed"):
        LocalExecutor(workers).map(fail_on_three, list(range(8)))


def test_empty_and_single_task() -> None:
    assert LocalExecutor(2).map(square_slowly, []) == []
    assert LocalExecutor(2).map(square_slowly, [3]) == [9]


@pytest.mark.parametrize("workers", [0, -1, 1.5, True])
def test_bad_worker_counts(workers: object) -> None:
    with pytest.raises(ConfigError, match="--workers must be an integer >= 1"):
        LocalExecutor(workers)  # type: ignore[arg-type]


def test_unknown_kind() -> None:
    with pytest.raises(ConfigError, match="--executor 'dask' is unknown"):
        make_executor("dask", 1)


def test_ctrl_c_stops_the_workers(tmp_path: Path) -> None:
    """SIGINT to the caller ends the map, and no worker process is left running."""
    script = tmp_path / "run.py"
    script.write_text(
        textwrap.dedent(
            """
            import os, sys, time
            from avlogs.executor import LocalExecutor

            def nap(x):
                print("pid", os.getpid(), flush=True)
                time.sleep(60)
                return x

            if __name__ == "__main__":
                try:
                    LocalExecutor(2).map(nap, list(range(4)))
                except KeyboardInterrupt:
                    print("interrupted", flush=True)
                    sys.exit(130)
            """
        )
    )
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    proc = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, text=True, env=env
    )
    assert proc.stdout is not None
    pids = []
    deadline = time.monotonic() + 60
    while len(pids) < 2 and time.monotonic() < deadline:
        line = proc.stdout.readline()
        if line.startswith("pid "):
            pids.append(int(line.split()[1]))
    assert len(pids) == 2, f"workers did not start: {pids}"
    proc.send_signal(signal.SIGINT)
    rest, _ = proc.communicate(timeout=30)
    assert proc.returncode == 130 and "interrupted" in rest, (proc.returncode, rest)
    deadline = time.monotonic() + 15  # terminated workers may take a moment to go
    alive = pids
    while alive and time.monotonic() < deadline:
        time.sleep(0.2)
        alive = [p for p in pids if Path(f"/proc/{p}").exists() and _running(p)]
    for p in alive:
        os.kill(p, signal.SIGKILL)
    assert not alive, f"worker processes {alive} outlived the interrupted map"


def _running(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        return False
    return state != "Z"
