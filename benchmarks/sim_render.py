"""Frames/s of the simulate path vs a bare MuJoCo render loop of the same scene.

Interleaves rounds of (a) bare ``SceneRenderer.render`` on the grid poses and (b) the
full path (render, distortion, noise, JPEG, MCAP write, bookkeeping) through
``generate_flight``, takes medians, prints a table and writes
``benchmarks/results/sim_render.json``. Run: ``.venv/bin/python benchmarks/sim_render.py
[--quick]``.

What ours adds per 856x480 frame (cProfile, 2 cores): remap ~1.3 ms and JPEG encode
~1.2 ms (the product's distortion and format), noise 0.1 ms, CDR + MCAP writes ~0.4 ms,
and per flight ~0.25 s of set-up (GL context and scene upload 0.14 s, noise bank 0.06 s,
sha256). Run inline that is ~1.24x the bare render; ``generate_flight`` runs the frame's
sensor work and writes on a second thread while the next frame renders (Mesa's renderer
uses ~1.7 of 2 cores), which brings it to ~1.1-1.16x on an idle machine. With both cores
busy (two simulate workers, or other load) the overlap buys nothing and the ratio tends
to the inline figure.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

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
from avlogs.sim.flight_config import CaptureConfig
from avlogs.types import BEBOP2_CAMERA, FlightKind, Split


def main() -> None:
    """Run the benchmark."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="fewer frames and rounds")
    args = ap.parse_args()
    rounds = 2 if args.quick else 4
    grid_cfg = GridScanConfig(step_multiple=8 if args.quick else 4)
    rows: dict[str, list[float]] = {
        "bare render": [],
        "simulate (no masks)": [],
        "bare render+mask": [],
        "simulate (masks)": [],
    }
    inst = build_instance("mug", 0, 1)
    scene = build_scene(inst, 2)
    grid = build_grid_spec(scene, grid_cfg, BEBOP2_CAMERA)
    rot = np.stack([grid.u_axis, grid.v_axis, np.cross(grid.u_axis, grid.v_axis)], axis=1)
    poses = [
        pose_from_rotation(grid.cell_position_m(ix, iy), rot)
        for iy in range(-grid.half_y, grid.half_y + 1)
        for ix in range(-grid.half_x, grid.half_x + 1)
    ]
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
                spec = FlightSpec(
                    "bench",
                    "mug",
                    0,
                    1,
                    FlightKind.GRID_SCAN,
                    Split.TEST,
                    2,
                    grid=grid_cfg,
                    capture=CaptureConfig(masks=masks),
                )
                t = time.perf_counter()
                generate_flight(spec, Path(tmp) / "bench.mcap")
                rows[key].append(len(poses) / (time.perf_counter() - t))
    med = {k: statistics.median(v) for k, v in rows.items()}
    # Ratios per round (runs of one round are back to back), then the median.
    ratio = statistics.median(
        b / s for b, s in zip(rows["bare render"], rows["simulate (no masks)"], strict=True)
    )
    ratio_m = statistics.median(
        b / s for b, s in zip(rows["bare render+mask"], rows["simulate (masks)"], strict=True)
    )
    n = len(poses)
    table = [
        Row(
            f"simulate grid scan, {n} frames (frames/s) vs bare MuJoCo render",
            f"{med['simulate (no masks)']:.1f}",
            f"{med['bare render']:.1f}",
            ratio,
            "<= 1.25x",
            ratio <= 1.25,
        ),
        Row(
            "simulate with ground-truth masks vs bare render + segmentation",
            f"{med['simulate (masks)']:.1f}",
            f"{med['bare render+mask']:.1f}",
            ratio_m,
            "<= 1.25x",
            ratio_m <= 1.25,
        ),
    ]
    print_table(table, f"sim_render ({rounds} rounds; simulate includes per-flight setup)")
    write_result("sim_render", table, {"frames": n, "rounds": rounds, "rounds_fps": rows})


if __name__ == "__main__":
    main()
