"""Frames/s of the simulate path vs a bare MuJoCo render loop of the same scene.

Interleaves rounds of (a) bare ``SceneRenderer.render`` on the grid poses and (b) the
full path (render, distortion, noise, JPEG, MCAP write, bookkeeping) through
``generate_flight``, takes medians, prints a table and writes
``benchmarks/results/sim_render.json``. Run: ``.venv/bin/python benchmarks/sim_render.py
[--quick]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from avlogs.sim import (
    FlightSpec,
    GridScanConfig,
    SceneRenderer,
    build_grid_spec,
    build_instance,
    build_scene,
    generate_flight,
    pose_from_rotation,
)
from avlogs.sim.flights import CaptureConfig
from avlogs.types import BEBOP2_CAMERA, FlightKind, Split


def main() -> None:
    """Run the benchmark."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="fewer frames and rounds")
    args = ap.parse_args()
    rounds = 2 if args.quick else 4
    grid_cfg = GridScanConfig(step_multiple=8 if args.quick else 4)
    rows: dict[str, list[float]] = {"bare render": [], "simulate (no masks)": [],
                                    "bare render+mask": [], "simulate (masks)": []}
    inst = build_instance("mug", 0, 1)
    scene = build_scene(inst, 2)
    grid = build_grid_spec(scene, grid_cfg, BEBOP2_CAMERA)
    rot = np.stack([grid.u_axis, grid.v_axis, np.cross(grid.u_axis, grid.v_axis)], axis=1)
    poses = [pose_from_rotation(grid.cell_position_m(ix, iy), rot)
             for iy in range(-grid.half_y, grid.half_y + 1)
             for ix in range(-grid.half_x, grid.half_x + 1)]
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(rounds):
            with SceneRenderer(scene, BEBOP2_CAMERA) as r:
                t = time.perf_counter()
                for p in poses:
                    r.render(p)
                rows["bare render"].append(len(poses) / (time.perf_counter() - t))
                t = time.perf_counter()
                for p in poses:
                    r.render_with_mask(p)
                rows["bare render+mask"].append(len(poses) / (time.perf_counter() - t))
            for masks, key in ((False, "simulate (no masks)"), (True, "simulate (masks)")):
                spec = FlightSpec("bench", "mug", 0, 1, FlightKind.GRID_SCAN, Split.TEST, 2,
                                  grid=grid_cfg, capture=CaptureConfig(masks=masks))
                t = time.perf_counter()
                generate_flight(spec, Path(tmp) / "bench.mcap")
                rows[key].append(len(poses) / (time.perf_counter() - t))
    med = {k: statistics.median(v) for k, v in rows.items()}
    ratio = med["bare render"] / med["simulate (no masks)"]
    ratio_m = med["bare render+mask"] / med["simulate (masks)"]
    print(f"{'path':<22}{'frames/s':>10}{'ms/frame':>10}")
    for k, v in med.items():
        print(f"{k:<22}{v:>10.1f}{1000 / v:>10.1f}")
    print(f"simulate time / bare render time: {ratio:.2f}x (no masks), {ratio_m:.2f}x (masks);"
          " target <= 1.25x. Simulate includes per-flight setup (scene build, GL context,"
          " distortion maps).")
    out = Path(__file__).parent / "results" / "sim_render.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"frames": len(poses), "rounds": rounds, "median_fps": med,
                               "rounds_fps": rows, "ratio": ratio, "ratio_masks": ratio_m},
                              indent=2))


if __name__ == "__main__":
    main()
