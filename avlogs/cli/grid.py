"""``avlogs grid FLIGHT --out GRID.mcap --standoff-m Z``: a real flight made replayable.

Fit a lattice to a flight's camera poses (plane perpendicular to the mean viewing
direction, centred on the median position or --origin) and write the flight again as a
grid scan; then report which cells have views, the holes and the duplicates. Replay it
with `avlogs replay ... --tolerance 0.5`.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from avlogs.cli._common import add_verb
from avlogs.errors import ConfigError
from avlogs.io import open_flight
from avlogs.replay.binning import bin_flight, estimate_grid
from avlogs.replay.index import build_view_index

#: The verb's line in ``avlogs --help``.
SUMMARY = "bin a (real) free flight's poses onto a lattice: a replayable grid scan"


def add_parser(sub: Any) -> None:
    """Register the ``grid`` verb."""
    p = add_verb(sub, "grid", SUMMARY, __doc__ or "")
    p.add_argument("flight", metavar="FLIGHT", help="an imported or simulated flight")
    p.add_argument("--out", required=True, help="the grid-scan flight to write")
    p.add_argument(
        "--standoff-m", type=float, required=True, help="distance from the camera to the object"
    )
    p.add_argument("--step-px", type=float, default=10.0, help="one paper step in pixels")
    p.add_argument("--step-multiple", type=int, default=2, help="paper steps per lattice cell")
    p.add_argument("--origin", default=None, help="centre cell position 'x,y,z' in metres")
    p.add_argument("--tolerance", type=float, default=0.5, help="snap tolerance (spacings)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def run(args: argparse.Namespace) -> int:
    """Fit, write, index, report."""
    origin = None
    if args.origin is not None:
        try:
            x, y, z = (float(v) for v in args.origin.split(","))
        except ValueError as err:
            raise ConfigError(
                f"--origin must be three numbers 'x,y,z' in metres, got {args.origin!r}."
            ) from err
        origin = (x, y, z)
    flight = open_flight(args.flight)
    if flight.camera is None:
        raise ConfigError(f"{args.flight} has no camera model; import it with `avlogs import`.")
    grid = estimate_grid(
        flight.read_poses(),
        flight.camera.fx_px,
        args.standoff_m,
        step_px=args.step_px,
        step_multiple=args.step_multiple,
        origin_m=origin,
    )
    out = bin_flight(flight, args.out, grid)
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
