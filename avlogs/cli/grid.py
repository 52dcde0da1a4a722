"""``avlogs grid FLIGHT --out GRID.mcap --standoff-m Z``: a real flight made replayable.

Fit a lattice to a flight's camera poses (plane perpendicular to the mean viewing
direction, centred on the median position or --origin) and write the flight again as a
grid scan; then report which cells have views, the holes and the duplicates. Replay it
with `avlogs replay ... --tolerance 0.5`. The lattice spacing needs the camera's focal
length: a flight imported without a calibration (unknown intrinsics, see `avlogs info`)
needs --fx (and --fy), which the grid scan then records.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from avlogs.cli._common import add_verb, in_path, integer, number, out_file

#: The verb's line in ``avlogs --help``.
SUMMARY = "bin a (real) free flight's poses onto a lattice: a replayable grid scan"


def add_parser(sub: Any) -> None:
    """Register the ``grid`` verb."""
    p = add_verb(sub, "grid", SUMMARY, __doc__ or "")
    p.add_argument(
        "flight", type=in_path, metavar="FLIGHT", help="an imported or simulated flight (.mcap)"
    )
    p.add_argument(
        "--out", type=out_file, required=True, metavar="FILE", help="grid-scan flight to write"
    )
    p.add_argument(
        "--standoff-m",
        type=number(0, 100, low_open=True),
        required=True,
        metavar="M",
        help="distance from the camera to the object (metres, > 0)",
    )
    p.add_argument(
        "--step-px", type=number(0, 10_000, low_open=True), default=10.0, help="one step (px)"
    )
    p.add_argument(
        "--step-multiple", type=integer(1, 100), default=2, help="paper steps per lattice cell"
    )
    p.add_argument(
        "--origin", type=_origin, default=None, metavar="X,Y,Z", help="centre cell (metres)"
    )
    p.add_argument(
        "--tolerance",
        type=number(0, 0.5, low_open=True),
        default=0.5,
        help="snap tolerance, in spacings (0-0.5]",
    )
    focal = number(0, 100_000, low_open=True)
    p.add_argument(
        "--fx",
        type=focal,
        metavar="PX",
        help="focal length along image x in pixels: required when the flight's camera"
        " intrinsics are unknown, else it replaces the flight's (principal point: the image"
        " centre when unknown)",
    )
    p.add_argument(
        "--fy",
        type=focal,
        metavar="PX",
        help="focal length along image y in pixels (default: --fx)",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def _origin(text: str) -> tuple[float, float, float]:
    parts = text.split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"expected three numbers 'x,y,z', got {text!r}")
    x, y, z = (number()(v) for v in parts)
    return (x, y, z)


def run(args: argparse.Namespace) -> int:
    """Fit, write, index, report."""
    from avlogs.errors import ConfigError
    from avlogs.io import PoseTrack, open_flight, schema
    from avlogs.replay.binning import bin_flight, estimate_grid, grid_camera, require_frames
    from avlogs.replay.index import build_view_index

    flight = open_flight(args.flight)
    require_frames(flight)
    if flight.camera is None:
        raise ConfigError(f"{args.flight} has no camera model; import it with `avlogs import`.")
    camera = grid_camera(flight.camera, args.fx, args.fy, f"`avlogs grid` on {args.flight}")
    has_poses = flight.summary.topic(schema.TOPIC_POSE) is not None
    grid = estimate_grid(
        flight.read_poses() if has_poses else PoseTrack.build([], [], []),
        camera.fx_px,
        args.standoff_m,
        step_px=args.step_px,
        step_multiple=args.step_multiple,
        origin_m=args.origin,
    )
    out = bin_flight(flight, args.out, grid, camera)
    idx = build_view_index(open_flight(out), tolerance=args.tolerance)
    nx, ny = grid.shape
    rec = {
        "out": str(out),
        "grid": json.loads(grid.to_json()),
        "cells": grid.cell_count,
        "cells_with_views": len(idx.views),
        "holes": len(idx.holes),
        "duplicates": len(idx.duplicates),
        "unmatched_frames": len(idx.unmatched),
        "fx_px": camera.fx_px,
        "fy_px": camera.fy_px,
    }
    if args.json:
        print(json.dumps(rec, sort_keys=True))
    else:
        print(
            f"wrote {out}: {nx}x{ny} cells of {grid.spacing_m * 100:.2f} cm, {len(idx.views)}"
            f" with views, {len(idx.holes)} holes, {len(idx.duplicates)} with several views,"
            f" {len(idx.unmatched)} frames unmatched (depth tolerance"
            f" {grid.depth_tolerance_m * 100:.1f} cm)"
        )
    return 0
