"""Contact sheet of a grid scan: a PNG of views laid out by lattice cell.

Each view is placed at its cell (found from its logged pose and the flight's grid spec);
with ground-truth masks each tile is labelled with the share of the object in frame
relative to the centre cell, so it is visible at a glance that edge cells are hard.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.errors import SimError
from avlogs.io import decode_image, encode_png, open_flight, schema
from avlogs.io.atomic import write_atomic
from avlogs.types import FlightKind, GridSpec, Pose

__all__ = ["cell_of_pose", "make_grid_sheet"]


def cell_of_pose(grid: GridSpec, pose: Pose) -> tuple[int, int]:
    """Return the lattice cell (ix, iy) nearest to ``pose``'s position."""
    d = np.asarray(pose.position_m) - np.asarray(grid.origin_m)
    return (
        round(float(d @ np.asarray(grid.u_axis)) / grid.spacing_m),
        round(float(d @ np.asarray(grid.v_axis)) / grid.spacing_m),
    )


def make_grid_sheet(
    flight_path: str | os.PathLike[str],
    out_path: str | os.PathLike[str],
    *,
    columns: int = 12,
    tile_width_px: int = 150,
) -> Path:
    """Write a contact sheet PNG of a grid-scan flight.

    Args:
        flight_path: A grid-scan flight log.
        out_path: PNG to write (atomically).
        columns: At most this many cells across; cells are subsampled evenly, keeping
            the centre and both edges.
        tile_width_px: Width of one tile (px); height follows the camera's aspect.

    Returns:
        The PNG path.

    Raises:
        SimError: The flight is not a grid scan.
    """
    flight = open_flight(flight_path)
    meta = flight.meta
    if meta is None:
        raise SimError(f"{flight_path} has no avlogs metadata record; cannot find its grid.")
    grid = meta.grid
    if meta.kind is not FlightKind.GRID_SCAN or grid is None:
        raise SimError(f"{flight_path} is a {meta.kind.value} flight, not a grid scan.")
    step = max(1, -(-(2 * grid.half_x + 1) // columns))
    keep_x = [i for i in range(-grid.half_x, grid.half_x + 1) if i % step == 0]
    keep_y = [i for i in range(-grid.half_y, grid.half_y + 1) if i % step == 0]
    cam = meta.camera
    tw = tile_width_px
    th = round(tw * cam.height_px / cam.width_px)
    masks: dict[int, float] = {}
    if flight.summary.topic(schema.TOPIC_GT_MASK) is not None:
        for _topic, t_ns, msg in flight.iter_messages([schema.TOPIC_GT_MASK]):
            masks[t_ns] = float((decode_image(bytes(msg.data), grey=True) > 127).sum())
    centre_area = 0.0
    tiles: dict[tuple[int, int], tuple[npt.NDArray[np.uint8], int]] = {}
    for frame in flight.iter_frames(decode=True, scale=4):
        if frame.pose is None or frame.image is None:
            continue
        cell = cell_of_pose(grid, frame.pose)
        if cell == (0, 0):
            centre_area = masks.get(frame.stamp_ns, 0.0)
        if cell[0] in keep_x and cell[1] in keep_y and cell not in tiles:
            tiles[cell] = (
                np.asarray(
                    cv2.resize(frame.image, (tw, th), interpolation=cv2.INTER_AREA), np.uint8
                ),
                frame.stamp_ns,
            )
    pad, head = 3, 22
    sheet = np.full((head + len(keep_y) * (th + pad), len(keep_x) * (tw + pad), 3), 255, np.uint8)
    title = (
        f"{meta.flight_id}: {meta.label} ({meta.instance}), "
        f"{grid.shape[0]}x{grid.shape[1]} cells, every {step} shown; "
        f"label = object share in frame vs centre"
    )
    cv2.putText(sheet, title, (4, 15), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    for r, iy in enumerate(keep_y):
        for c, ix in enumerate(keep_x):
            if (ix, iy) not in tiles:
                continue
            img, stamp = tiles[(ix, iy)]
            y0, x0 = head + r * (th + pad), c * (tw + pad)
            sheet[y0 : y0 + th, x0 : x0 + tw] = img
            if masks and centre_area > 0:
                share = masks.get(stamp, 0.0) / centre_area
                colour = (
                    (0, 170, 0) if share >= 0.95 else (0, 140, 255) if share >= 0.5 else (0, 0, 230)
                )
                text = f"{min(share, 9.99) * 100:.0f}%"
                cv2.rectangle(sheet, (x0, y0), (x0 + 34, y0 + 13), (255, 255, 255), -1)
                cv2.putText(
                    sheet,
                    text,
                    (x0 + 2, y0 + 10),
                    cv2.FONT_HERSHEY_SIMPLEX,
                    0.35,
                    colour,
                    1,
                    cv2.LINE_AA,
                )
            if ix == 0 and iy == 0:
                cv2.rectangle(sheet, (x0, y0), (x0 + tw - 1, y0 + th - 1), (0, 200, 0), 2)
    return write_atomic(out_path, encode_png(sheet))
