"""avlogs on Ray, inside a network namespace: the executor's contract, Ctrl-C, a cluster.

Run by ``tests/test_ray.py`` inside a network namespace that has only ``lo`` (``unshare
-n``), so every socket Ray opens is reachable from this machine alone; there Ray picks
127.0.0.1 by itself. Three scenarios, each writing a JSON report for the test to check:

- ``contract``: :class:`~avlogs.executor.RayExecutor` on a local Ray it starts — results
  in task order, ``on_result`` as each task ends, the initializer once per worker
  process, the caller's folder, a task's own error raised as itself and never retried,
  a worker that dies retried, retries running out, a Ray started before left running.
- ``ctrl-c``: ``avlogs simulate --executor ray`` interrupted as a terminal does it
  (SIGINT to its process group) while flights are written.
- ``cluster``: a head node and a worker node (``ray start --block``, each in its own
  session, so every process a node launches — raylet, GCS, agents, workers, which put
  themselves in process groups of their own — carries that session id and can be found
  and stopped by it, and nothing else is touched: never ``ray stop``), then

  1. ``pipeline``: the tiny pipeline on the cluster (``--executor ray --ray-address``);
  2. ``node-kill``: ``simulate`` on the cluster; as soon as a task runs on the worker
     node, SIGKILL every process of that node's session (a machine going down): the
     lost task is retried on the head and the run completes;
  3. ``driver-kill``: ``simulate`` with its driver SIGKILLed once the manifest records a
     finished flight, then the same command again: it resumes, skipping that flight;
  4. ``wrong-token``: ``simulate`` with another token than the cluster's: refused.

  The cluster is stopped in a ``finally`` (SIGTERM to each node, then SIGKILL to
  whatever of its session is left); the report lists every process id the nodes ever
  had and any that survived.

Usage: ``python tests/ray_run.py SCENARIO WORK REPORT`` (``RAY_TMPDIR``, ``RAY_AUTH_TOKEN``
and ``PYTHONPATH`` set by the caller).
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

AVLOGS = [sys.executable, "-m", "avlogs"]
RAY = str(Path(sys.executable).with_name("ray"))
PORT = 6380
ADDRESS = f"127.0.0.1:{PORT}"
#: What a busy Ray worker process calls itself (``ray::`` + the task function's name).
BUSY = "ray::_run_ray_task"


def session_members(sid: int) -> dict[int, str]:
    """Live (not zombie) processes of session ``sid``: pid → command line."""
    found: dict[int, str] = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            if int(stat[3]) != sid or stat[0] == "Z":
                continue
            cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except (OSError, IndexError, ValueError):
            continue  # gone meanwhile
        found[int(entry.name)] = cmd.strip()
    return found


class Node:
    """One ``ray start --block`` in a session of its own (its id is the process's pid)."""

    def __init__(self, name: str, args: list[str], env: dict[str, str], logs: Path) -> None:
        self.name = name
        self.log = (logs / f"{name}.log").open("wb")
        self.proc = subprocess.Popen(
            [RAY, "start", "--block", "--num-cpus", "1", "--disable-usage-stats", *args],
            env=env,
            stdout=self.log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self.sid = self.proc.pid
        self.seen: set[int] = set()

    def members(self) -> dict[int, str]:
        now = session_members(self.sid)
        self.seen |= set(now)
        return now

    def kill(self, sig: int = signal.SIGKILL) -> list[int]:
        """Send ``sig`` to every process of the node's session; return their ids."""
        pids = list(self.members())
        for pid in pids:
            with contextlib.suppress(ProcessLookupError):  # gone meanwhile
                os.kill(pid, sig)
        return pids

    def stop(self, grace_s: float = 15.0) -> dict[int, str]:
        """SIGTERM the node, then SIGKILL what is left of its session; return survivors."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + grace_s
        while self.members() and time.monotonic() < deadline:
            time.sleep(0.2)
        for _ in range(3):
            if not self.kill(signal.SIGKILL):
                break
            time.sleep(0.5)
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.proc.wait(10)
        self.log.close()
        return self.members()


def wait_for_nodes(count: int, env: dict[str, str], timeout_s: float = 90.0) -> None:
    """Block until the cluster has ``count`` live nodes (a short driver asks the GCS)."""
    code = (
        "import sys, time, ray\n"
        f"ray.init(address={ADDRESS!r}, log_to_driver=False, logging_level='ERROR')\n"
        f"t = time.monotonic() + {timeout_s}\n"
        f"while sum(n['Alive'] for n in ray.nodes()) < {count} and time.monotonic() < t:\n"
        "    time.sleep(0.2)\n"
        f"sys.exit(0 if sum(n['Alive'] for n in ray.nodes()) >= {count} else 1)\n"
    )
    deadline = time.monotonic() + timeout_s
    while True:  # the head's port opens a moment after `ray start` returns to its loop
        done = subprocess.run(
            [sys.executable, "-c", code], env=env, capture_output=True, timeout=timeout_s + 30
        )
        if done.returncode == 0:
            return
        if time.monotonic() > deadline:
            raise RuntimeError(f"the cluster did not reach {count} nodes: {done.stderr[-2000:]!r}")
        time.sleep(1)


def avlogs(args: list[str], env: dict[str, str], timeout_s: float = 600) -> dict[str, Any]:
    t0 = time.monotonic()
    done = subprocess.run(
        [*AVLOGS, *args], env=env, capture_output=True, text=True, timeout=timeout_s
    )
    return {
        "argv": args,
        "rc": done.returncode,
        "stdout": done.stdout,
        "stderr": done.stderr[-4000:],
        "seconds": round(time.monotonic() - t0, 1),
    }


def on_cluster(workers: int) -> list[str]:
    return ["--executor", "ray", "--ray-address", ADDRESS, "--workers", str(workers)]


def node_kill(work: Path, worker: Node, env: dict[str, str]) -> dict[str, Any]:
    """Simulate on both nodes; SIGKILL the worker node while one of its tasks runs."""
    out = work / "node-kill"
    argv = ["simulate", "--preset", "tiny", "--out", str(out), *on_cluster(2), "--json"]
    t0 = time.monotonic()
    proc = subprocess.Popen(
        [*AVLOGS, *argv, "--quiet"],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    busy: list[int] = []
    while proc.poll() is None and time.monotonic() - t0 < 300:
        busy = [pid for pid, cmd in worker.members().items() if cmd.startswith(BUSY)]
        if busy:
            break
        time.sleep(0.01)
    killed = worker.kill() if busy else []
    killed_at = time.monotonic() - t0
    stdout, stderr = proc.communicate(timeout=600)
    return {
        "argv": argv,
        "rc": proc.returncode,
        "stdout": stdout,
        "stderr": stderr[-4000:],
        "busy": busy,
        "killed": killed,
        "killed_at_s": round(killed_at, 2),
        "seconds": round(time.monotonic() - t0, 1),
        "left_on_node": worker.members(),
    }


def driver_kill(work: Path, env: dict[str, str]) -> dict[str, Any]:
    """Simulate with one task at a time; SIGKILL the driver once the manifest records a
    finished flight (a file not yet in the manifest is regenerated, rightly)."""
    out = work / "driver-kill"
    argv = ["simulate", "--preset", "tiny", "--out", str(out), *on_cluster(1), "--json"]
    t0 = time.monotonic()
    proc = subprocess.Popen(
        [*AVLOGS, *argv, "--quiet"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    recorded: list[str] = []
    while proc.poll() is None and time.monotonic() - t0 < 300:
        recorded = finished_flights(out / "manifest.yaml")
        if recorded:
            os.kill(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.01)
    proc.wait(60)
    first = {
        "rc": proc.returncode,
        "recorded": recorded,
        "seconds": round(time.monotonic() - t0, 1),
    }
    return {"first": first, "rerun": avlogs([*argv, "--quiet"], env)}


def finished_flights(manifest: Path) -> list[str]:
    """Ids of the flights a (partly written) preset manifest records a sha256 for."""
    from avlogs.io.manifest import load_manifest

    try:
        return [e.flight_id for e in load_manifest(manifest).entries if e.sha256]
    except Exception:  # not written yet (it is replaced atomically, never half)
        return []


def contract(work: Path) -> dict[str, Any]:
    """The RayExecutor's contract on local Rays it starts (and one it finds running)."""
    import ray

    from avlogs.errors import ExecutorError, ReplayError
    from avlogs.executor import RayExecutor
    from tests import ray_tasks as tasks

    out: dict[str, Any] = {}
    here = work / "cwd"
    here.mkdir()
    os.chdir(here)
    out["driver_cwd"] = str(here)
    with RayExecutor(2, initializer=tasks.count_init) as ex:
        t0 = time.monotonic()
        seen: list[tuple[int, float]] = []
        jobs = [(0, 0.0), (1, 3.0), (2, 0.0), (3, 0.0), (4, 0.0), (5, 0.0)]
        res = ex.map(
            tasks.describe, jobs, on_result=lambda i, r: seen.append((i, time.monotonic() - t0))
        )
        out["map_s"] = time.monotonic() - t0
        out["order"] = [r[0] for r in res]
        out["seen"] = seen
        out["init_calls"] = sorted({r[2] for r in res})
        out["pids"] = sorted({r[1] for r in res})
        out["cwds"] = sorted({r[3] for r in res})
        res = ex.map(tasks.describe, [(i, 0.0) for i in range(4)])
        out["init_calls_again"] = sorted({r[2] for r in res})
        fail = work / "fail"
        fail.mkdir()
        try:
            ex.map(tasks.fail_on_three, [(str(fail), i) for i in range(6)])
            out["error"] = None
        except Exception as err:
            out["error"] = [type(err).__module__, type(err).__name__, str(err)]
            out["error_is_replay_error"] = isinstance(err, ReplayError)
        out["attempts_of_3"] = len(list(fail.glob("3.*")))
        crash = work / "crash"
        crash.mkdir()
        out["crash_once"] = ex.map(tasks.crash_once, [(str(crash), i) for i in range(3)])
        out["crash_attempts"] = [len(list(crash.glob(f"{i}.*"))) for i in range(3)]
        out["running_before_close"] = ray.is_initialized()
    out["running_after_close"] = ray.is_initialized()
    always = work / "always"
    always.mkdir()
    with RayExecutor(1, max_retries=1) as ex:
        try:
            ex.map(tasks.crash_always, [(str(always), 0)])
            out["lost"] = None
        except ExecutorError as err:
            out["lost"] = str(err)
    out["lost_attempts"] = len(list(always.glob("0.*")))
    ray.init(address="local", num_cpus=1, include_dashboard=False, log_to_driver=False)
    with RayExecutor(1) as ex:
        out["shared"] = ex.map(tasks.describe, [(7, 0.0)])[0][0]
    out["shared_left_running"] = ray.is_initialized()
    ray.shutdown()
    return out


def ctrl_c(work: Path, env: dict[str, str]) -> dict[str, Any]:
    """Ctrl-C (SIGINT to the process group) while ``simulate`` writes flights on Ray."""
    out = work / "sim"
    argv = ["simulate", "--preset", "tiny", "--seed", "5", "--out", str(out)]
    proc = subprocess.Popen(
        [*AVLOGS, *argv, "--executor", "ray", "--workers", "2", "--quiet"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own session and process group, as a shell job has
    )
    t0 = time.monotonic()
    writing = False
    while proc.poll() is None and time.monotonic() - t0 < 120:
        if any(out.rglob("*.partial")):
            writing = True
            break
        time.sleep(0.01)
    members = session_members(proc.pid)
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
    t1 = time.monotonic()
    _, stderr = proc.communicate(timeout=120)
    stopped_s = time.monotonic() - t1
    deadline = time.monotonic() + 15
    while session_members(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.2)
    left = session_members(proc.pid)
    for pid in left:  # the test fails on them; they are not left running
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    return {
        "interrupted_while_writing": writing,
        "rc": proc.returncode,
        "stderr": stderr,
        "stopped_s": round(stopped_s, 1),
        "members": members,
        "left": left,
        "partials": [str(p) for p in out.rglob("*.partial")],
        "flights": sorted(p.name for p in out.rglob("*.mcap")),
    }


def cluster(work: Path, env: dict[str, str], report: dict[str, Any]) -> None:
    """The cluster scenario (module docstring); fills ``report`` as it goes."""
    logs = work / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    nodes: list[Node] = []
    t0 = time.monotonic()
    report["address"] = ADDRESS
    steps: dict[str, Any] = report.setdefault("steps", {})
    try:
        head_args = ["--head", "--port", str(PORT), "--include-dashboard=false"]
        nodes.append(Node("head", head_args, env, logs))
        wait_for_nodes(1, env)
        nodes.append(Node("worker", ["--address", ADDRESS], env, logs))
        wait_for_nodes(2, env)
        report["cluster_start_s"] = round(time.monotonic() - t0, 1)
        pipe = ["pipeline", "--preset", "tiny", "--out", str(work / "pipeline"), "--no-view"]
        steps["pipeline"] = avlogs([*pipe, *on_cluster(2), "--quiet"], env)
        steps["node-kill"] = node_kill(work, nodes[1], env)
        steps["driver-kill"] = driver_kill(work, env)
        wrong = env | {"RAY_AUTH_TOKEN": "0" * 64}
        sim = ["simulate", "--out", str(work / "wrong-token"), *on_cluster(1), "--quiet"]
        steps["wrong-token"] = avlogs(sim, wrong)
    finally:
        report["survivors"] = {n.name: n.stop() for n in nodes}
        report["sessions"] = {n.name: n.sid for n in nodes}
        report["pids"] = sorted(set().union(*(n.seen for n in nodes)))


def main() -> int:
    scenario, work, report_path = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}
    os.environ.pop("RAY_ADDRESS", None)
    report: dict[str, Any] = {"scenario": scenario}
    t0 = time.monotonic()
    try:
        if scenario == "contract":
            report |= contract(work)
        elif scenario == "ctrl-c":
            report |= ctrl_c(work, env)
        elif scenario == "cluster":
            cluster(work, env, report)
        else:
            raise ValueError(f"unknown scenario {scenario!r}")
    except Exception as err:  # recorded for the test, which fails on it
        report["error_in_run"] = f"{type(err).__name__}: {err}"
    finally:
        report["seconds"] = round(time.monotonic() - t0, 1)
        report_path.write_text(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
