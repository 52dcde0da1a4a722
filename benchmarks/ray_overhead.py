"""Ray's cost beside the local process pool: per task, per map, to start, and on real work.

``--executor ray`` runs the same tasks as the local pool (one per flight or grid) as Ray
tasks. What that costs, on one machine, both with 2 workers:

- a trivial task: the marginal cost per task (map of N tasks minus map of 4, over N-4)
  and the fixed cost of one map of 4 tasks — the local pool spawns its processes on
  every map; Ray's workers stay up between maps;
- starting and stopping a local single-node Ray (what a verb run without
  ``--ray-address`` pays once);
- real work, with 1 and with 2 workers, on Ray and on the local pool (whose 1 worker is
  this process itself, and whose 2 are spawned, importing their libraries, per map):
  the perception cache of 8 simulated grid scans (the paper's CNN with random weights,
  one torch thread per worker) and simulating 4 free flights of the ``demo`` preset
  (12 frames each). ``--quick``: 2 small grids, 2 flights of ``tiny``.

Ray listens on every network interface, so the measurement runs inside a network
namespace with only ``lo`` (``unshare -n``; the script re-runs itself there, with its
own Ray folder and token); where that is refused, or Ray is not installed, the Ray
figures are reported as not measured.

Run: ``.venv/bin/python benchmarks/ray_overhead.py [--quick]``.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, median, print_table, write_result

#: Set in the re-run inside the namespace.
INNER = "AVLOGS_BENCH_RAY_INNER"
NAME = "ray_overhead"


def noop(x: int) -> int:
    """The trivial task."""
    return x


def loopback_only() -> bool:
    """Whether this process's network namespace has ``lo`` alone."""
    return [name for _, name in socket.if_nameindex()] == ["lo"]


def not_measured(why: str) -> None:
    rows = [Row("Ray overhead vs the local pool", "not measured", "", None, why, None)]
    print_table(rows, "ray overhead")
    write_result(NAME, rows, {"not_measured": why})


def rerun_in_namespace() -> int:
    """Run this script again inside a loopback-only namespace; its status."""
    probe = subprocess.run(
        ["unshare", "-n", "sh", "-c", "ip link set lo up"], capture_output=True, check=False
    )
    if probe.returncode != 0:
        not_measured(f"no loopback-only namespace: {probe.stderr.decode().strip()[:80]}")
        return 0
    folder = tempfile.mkdtemp(prefix="avray", dir="/tmp")  # short: Ray's socket paths
    env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}
    env |= {INNER: "1", "RAY_TMPDIR": folder, "RAY_AUTH_TOKEN": secrets.token_hex(32)}
    script = 'ip link set lo up && exec "$0" "$@"'
    try:
        cmd = ["unshare", "-n", "sh", "-c", script, sys.executable, __file__, *sys.argv[1:]]
        return subprocess.run(cmd, env=env, check=False).returncode
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def make_grids(folder: Path, count: int, quick: bool) -> list[Path]:
    """``count`` simulated grid scans (mugs, 40-px cells) to perceive."""
    from avlogs.sim.flight_config import FlightSpec, GridScanConfig
    from avlogs.sim.flights import generate_flight
    from avlogs.types import FlightKind, Split

    extent = (80.0, 40.0) if quick else (200.0, 120.0)
    paths = []
    for i in range(count):
        path = folder / f"grid-{i}.mcap"
        grid = GridScanConfig(step_multiple=4, extent_px=extent)
        kind, split = FlightKind.GRID_SCAN, Split.TEST
        spec = FlightSpec(f"grid-{i}", "mug", 2 + i, 7, kind, split, 1, grid=grid)
        generate_flight(spec, path)
        paths.append(path)
    return paths


def measure(quick: bool) -> None:
    import torch

    from avlogs.executor import LocalExecutor, RayExecutor
    from avlogs.io import open_flight
    from avlogs.models import CnnConfig, FastClassifier, build_model
    from avlogs.models.runtime import single_thread
    from avlogs.perception import PerceptionConfig
    from avlogs.replay.index import load_or_build_view_index
    from avlogs.replay.run import prepare_caches
    from avlogs.replay.views import ViewPerceiver
    from avlogs.sim.dataset import _render_one
    from avlogs.sim.presets import build_preset

    torch.set_num_threads(1)  # as in every pool worker (single_thread)
    n_small, n_large = 4, 40 if quick else 400
    preset, flights = ("tiny", 2) if quick else ("demo", 4)
    repeats, warmup = (1, 0) if quick else (3, 1)
    entries = [e for e in build_preset(preset, 0).entries if e.kind.value == "free-flight"]
    entries = entries[:flights]
    frames = sum(e.frames for e in entries)
    perceiver = ViewPerceiver(
        FastClassifier(build_model(CnnConfig(), seed=0)), PerceptionConfig(), "bench"
    )
    t0 = time.perf_counter()
    ray2 = RayExecutor(2, initializer=single_thread)
    ray2.start()
    start_s = time.perf_counter() - t0
    ray1 = RayExecutor(1, initializer=single_thread)  # the same Ray: one task at a time
    # The pools as the verbs make them: simulate's plain, the replay's with one torch
    # thread per worker (which imports torch in each, on every map).
    sim_pools = {"local_1": LocalExecutor(1), "local_2": LocalExecutor(2)}
    replay_pools = {"local_1": LocalExecutor(1), "local_2": LocalExecutor(2, single_thread)}
    rays = {"ray_1": ray1, "ray_2": ray2}
    with tempfile.TemporaryDirectory() as tmp:
        grids = make_grids(Path(tmp), 2 if quick else 8, quick)
        views = sum(len(load_or_build_view_index(open_flight(g)).views) for g in grids)
        runs = [0]

        def fresh() -> Path:
            runs[0] += 1
            return Path(tmp) / f"run-{runs[0]}"

        def render(executor: Any) -> Callable[[], None]:
            def go() -> None:
                folder = fresh()
                jobs = [(e, str(folder / f"{e.flight_id}.mcap")) for e in entries]
                executor.map(_render_one, jobs)
                shutil.rmtree(folder)

            return go

        def perceive(executor: Any) -> Callable[[], None]:
            def go() -> None:
                folder = fresh()
                prepare_caches(grids, perceiver, cache_dir=folder, workers=executor)
                shutil.rmtree(folder)

            return go

        trivial = interleave(
            {
                f"{kind}_{n}": (lambda ex=ex, n=n: ex.map(noop, list(range(n))))
                for kind, ex in (("local", sim_pools["local_2"]), ("ray", ray2))
                for n in (n_small, n_large)
            },
            repeats=1 if quick else 5,
            warmup=1,  # Ray's first map also imports the task's module in each worker
        )
        work = interleave(
            {f"sim_{k}": render(ex) for k, ex in (sim_pools | rays).items()}
            | {f"perceive_{k}": perceive(ex) for k, ex in (replay_pools | rays).items()},
            repeats=repeats,
            warmup=warmup,
        )
    ray1.close()
    t0 = time.perf_counter()
    ray2.close()
    stop_s = time.perf_counter() - t0

    def per_task(kind: str) -> float:
        big, small = median(trivial[f"{kind}_{n_large}"]), median(trivial[f"{kind}_{n_small}"])
        return (big - small) / (n_large - n_small)

    ray_task, local_task = per_task("ray"), per_task("local")
    ray_map, local_map = median(trivial[f"ray_{n_small}"]), median(trivial[f"local_{n_small}"])
    w = {k: median(v) for k, v in work.items()}
    rows = [
        Row(
            f"per-task overhead, trivial task (marginal, {n_small}..{n_large} tasks): Ray vs pool",
            f"{ray_task * 1e3:.2f} ms",
            f"{local_task * 1e3:.2f} ms",
            ray_task / local_task if local_task > 0 else None,
            "report; Ray < 5 ms",
            ray_task < 5e-3,
        ),
        Row(
            f"fixed cost of one map of {n_small} trivial tasks: Ray (warm) vs pool (spawns)",
            f"{ray_map * 1e3:.0f} ms",
            f"{local_map * 1e3:.0f} ms",
            ray_map / local_map,
            "report",
            None,
        ),
        Row(
            "start + stop a local Ray (2 CPUs), once per verb without --ray-address",
            f"{start_s:.1f} + {stop_s:.1f} s",
            "",
            None,
            "report",
            None,
        ),
    ]
    units = {
        "perceive": f"perception cache of {len(grids)} grids ({views} views)",
        "sim": f"simulate {flights} {preset} flights ({frames} frames)",
    }
    for unit, what in units.items():
        r1, r2 = w[f"{unit}_ray_1"], w[f"{unit}_ray_2"]
        l1, l2 = w[f"{unit}_local_1"], w[f"{unit}_local_2"]
        rows += [
            Row(
                f"{what}, Ray: 2 workers vs 1 (speed-up)",
                f"{r2:.2f} s",
                f"{r1:.2f} s",
                r1 / r2,
                "report",
                None,
            ),
            Row(
                f"{what}, local pool: 2 workers vs 1 (in this process)",
                f"{l2:.2f} s",
                f"{l1:.2f} s",
                l1 / l2,
                "report",
                None,
            ),
            Row(f"{what}, 2 workers: Ray vs local pool", f"{r2:.2f} s", f"{l2:.2f} s", r2 / l2,
                "<= 1.2x", r2 / l2 <= 1.2),
        ]  # fmt: skip
    print_table(rows, "ray overhead")
    extra = {"trivial_s": trivial, "work_s": work, "start_s": start_s, "stop_s": stop_s}
    sizes = {"tasks": [n_small, n_large], "preset": preset, "flights": flights, "frames": frames}
    write_result(NAME, rows, extra | sizes | {"grids": len(grids), "views": views})


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run")
    args = ap.parse_args()
    if importlib.util.find_spec("ray") is None:
        not_measured("Ray is not installed (pip install 'avlogs[ray]')")
        return 0
    if not loopback_only():
        if os.environ.get(INNER):
            raise SystemExit("the namespace still has other interfaces than lo")
        return rerun_in_namespace()
    measure(args.quick)
    return 0


if __name__ == "__main__":
    sys.exit(main())
