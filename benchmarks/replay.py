"""Replay speed: episodes/s with the perception cache vs without, linearity in the
number of episodes (1x, 10x, 100x), and closed-loop flight's cost per episode step
beside the cached replay's, in one run.

A simulated mug grid (the real renderer) and the paper's CNN (random weights: speed does
not depend on them) behind the real perception pipeline. The cache is built once
(timed separately); cached episodes are then table look-ups. Targets: cached >= 100x
uncached; cost linear in episodes (time per episode at 100x within 1.5x of 1x).

Run: ``.venv/bin/python benchmarks/replay.py [--quick]``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, median, print_table, write_result

from avlogs.io import open_flight
from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import PerceptionConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.index import load_or_build_view_index
from avlogs.replay.run import ReplayConfig, replay
from avlogs.replay.views import ViewPerceiver, build_perception_table
from avlogs.sim.flight_config import FlightSpec, GridScanConfig
from avlogs.sim.flights import generate_flight
from avlogs.types import FlightKind, Split


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run")
    ap.add_argument("--episodes", type=int, default=20, help="the 1x episode count")
    args = ap.parse_args()
    torch.set_num_threads(1)
    n1 = 3 if args.quick else args.episodes
    extent = (80.0, 40.0) if args.quick else (200.0, 120.0)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "grid.mcap"
        spec = FlightSpec(
            "bench-grid",
            "mug",
            2,
            7,
            FlightKind.GRID_SCAN,
            Split.TEST,
            1,
            grid=GridScanConfig(step_multiple=4, extent_px=extent),
        )
        generate_flight(spec, path)
        flight = open_flight(path)
        perceiver = ViewPerceiver(
            FastClassifier(build_model(CnnConfig(), seed=0)), PerceptionConfig(), "bench"
        )
        index = load_or_build_view_index(flight)
        t0 = time.perf_counter()
        build_perception_table(flight, index, perceiver)
        build_s = time.perf_counter() - t0
        cache = Path(tmp) / "cache"
        base = ReplayConfig(
            mode="active", episode=EpisodeConfig(threshold=0.99, budget=8), episodes_per_grid=n1
        )
        replay([path], perceiver, base, cache_dir=cache)  # builds and saves the cache

        steps: dict[str, int] = {}

        def run(n: int, cached: bool) -> None:
            table, _ = replay(
                [path], perceiver, replace(base, episodes_per_grid=n, cache=cached), cache_dir=cache
            )
            steps[f"{cached}-{n}"] = int(table["steps"].sum())

        def fly(n: int) -> None:
            cfg = replace(base, episodes_per_grid=n, engine="closed-loop")
            table, _ = replay([path], perceiver, cfg, specs={"bench-grid": spec})
            steps[f"flown-{n}"] = int(table["steps"].sum())

        t = interleave(
            {
                "uncached_1x": lambda: run(n1, False),
                "cached_1x": lambda: run(n1, True),
                "cached_10x": lambda: run(10 * n1, True),
                "cached_100x": lambda: run(100 * n1, True),
                "closed_loop_1x": lambda: fly(n1),
            },
            repeats=1 if args.quick else 3,
            warmup=0 if args.quick else 1,
        )
    eps = {
        k: n * 1 / median(v)
        for k, v, n in (
            ("uncached_1x", t["uncached_1x"], n1),
            ("cached_1x", t["cached_1x"], n1),
            ("cached_10x", t["cached_10x"], 10 * n1),
            ("cached_100x", t["cached_100x"], 100 * n1),
        )
    }
    speed = eps["cached_100x"] / eps["uncached_1x"]
    # Each call has a fixed cost (open the flight, checksum it, load the cache); the
    # marginal cost per episode is what must stay constant as episodes grow.
    fixed = median(t["cached_1x"]) - n1 * (median(t["cached_10x"]) - median(t["cached_1x"])) / (
        9 * n1
    )
    per_ep_10 = (median(t["cached_10x"]) - median(t["cached_1x"])) / (9 * n1)
    per_ep_100 = (median(t["cached_100x"]) - median(t["cached_10x"])) / (90 * n1)
    lin = per_ep_100 / per_ep_10
    # Closed loop renders and perceives every step (a fresh scene per call, so the
    # scene build is in it); the replay's steps are look-ups.
    flown_step = median(t["closed_loop_1x"]) / steps[f"flown-{n1}"]
    replay_step = median(t["cached_100x"]) / steps[f"True-{100 * n1}"]
    rows = [
        Row(
            f"replay episodes/s, cached vs uncached ({index.grid.cell_count} cells)",
            f"{eps['cached_100x']:,.0f}",
            f"{eps['uncached_1x']:,.1f}",
            speed,
            ">= 100x",
            speed >= 100,
        ),
        Row(
            f"replay marginal cost per episode, {10 * n1}..{100 * n1} vs {n1}..{10 * n1} episodes",
            f"{per_ep_100 * 1e3:.3f} ms",
            f"{per_ep_10 * 1e3:.3f} ms",
            lin,
            "<= 1.5x (linear)",
            lin <= 1.5,
        ),
        Row(
            "replay fixed cost per call (open, checksum, load cache)",
            f"{fixed * 1e3:.1f} ms",
            "",
            None,
            "",
            None,
        ),
        Row(
            "closed-loop cost per episode step (render + perceive) vs cached replay",
            f"{flown_step * 1e3:.1f} ms",
            f"{replay_step * 1e6:.1f} µs",
            flown_step / replay_step,
            "report",
            None,
        ),
        Row(
            "perception cache build (views/s, once per grid and model)",
            f"{index.grid.cell_count / build_s:,.1f}",
            "",
            None,
            "",
            None,
        ),
    ]
    print_table(rows, "replay")
    write_result("replay", rows, {"seconds": t, "episodes_1x": n1, "cache_build_s": build_s})


if __name__ == "__main__":
    main()
