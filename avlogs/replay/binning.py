"""From a real free flight to a replayable grid: estimate a lattice under its poses.

A real flight is not a grid scan: the UAV hovers and drifts. :func:`estimate_grid`
fits a :class:`~avlogs.types.GridSpec` to the camera poses: the lattice plane is
perpendicular to the mean viewing direction (the image plane), ``u``/``v`` follow the
mean image x/y axes projected into it, the centre cell sits at the median camera
position (or at a given origin), the spacing is ``step_multiple`` paper steps at the
given standoff (``step_multiple * step_px * Z / fx``), and the half extents cover every
pose. The depth tolerance covers the flight's spread along the viewing direction.
:func:`bin_flight` rewrites the flight as a ``grid-scan`` with that spec (all messages
copied, metadata kept, ``x.binned_from`` added); the view index then snaps the views
(with a tolerance of 0.5 every pose lands on its nearest cell) and reports holes and
duplicates, so replay works on it like on a simulated grid.

The spacing needs the camera's focal length: a flight imported without a calibration
(unknown intrinsics) is binned only with focal lengths given (:func:`grid_camera`,
``avlogs grid --fx PX [--fy PX]``), which the grid scan then records as its camera.
A flight without camera frames cannot be binned: a grid scan is views.
"""

from __future__ import annotations

import math
import os
from dataclasses import replace
from pathlib import Path

import numpy as np

from avlogs.errors import AvlogsError, ReplayError
from avlogs.io import Flight, FlightWriter, PoseTrack
from avlogs.io import schema as s
from avlogs.io.messages import build_camera_info, ns_from_stamp
from avlogs.types import CameraModel, FlightKind, GridSpec

__all__ = ["bin_flight", "estimate_grid", "grid_camera", "require_frames", "rotation_matrices"]


def rotation_matrices(quats_xyzw: np.ndarray) -> np.ndarray:
    """``(N, 3, 3)`` rotation matrices (camera → world) of ``(N, 4)`` unit quaternions."""
    q = np.asarray(quats_xyzw, dtype=np.float64)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    x, y, z, w = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )


def estimate_grid(
    track: PoseTrack,
    fx_px: float,
    standoff_m: float,
    *,
    step_px: float = 10.0,
    step_multiple: int = 2,
    origin_m: tuple[float, float, float] | None = None,
) -> GridSpec:
    """Fit a lattice to a flight's camera poses (see the module docstring).

    Raises:
        ReplayError: Fewer than 2 poses, a non-positive standoff or step.
    """
    if len(track) < 2:
        raise ReplayError(
            f"A grid needs at least 2 poses, the flight has {len(track)}; import its odometry"
            " (--pose-topic) first."
        )
    if not standoff_m > 0 or not step_px > 0 or step_multiple < 1:
        raise ReplayError(
            f"standoff_m and step_px must be positive and step_multiple >= 1; got"
            f" {standoff_m}, {step_px}, {step_multiple}."
        )
    rot = rotation_matrices(track.orientations_xyzw)
    n = rot[:, :, 2].mean(axis=0)  # mean optical z (viewing direction)
    n /= np.linalg.norm(n)
    u = rot[:, :, 0].mean(axis=0)
    u -= (u @ n) * n
    if np.linalg.norm(u) < 1e-9:
        raise ReplayError("The camera's x axis is degenerate over the flight; cannot fit a grid.")
    u /= np.linalg.norm(u)
    v = np.cross(n, u)  # image y (down) = z × x in the optical frame
    pos = track.positions_m
    o = np.median(pos, axis=0) if origin_m is None else np.asarray(origin_m, dtype=np.float64)
    spacing = step_multiple * step_px * standoff_m / fx_px
    d = pos - o
    a, b, depth = d @ u / spacing, d @ v / spacing, d @ n
    return GridSpec(
        origin_m=(float(o[0]), float(o[1]), float(o[2])),
        u_axis=(float(u[0]), float(u[1]), float(u[2])),
        v_axis=(float(v[0]), float(v[1]), float(v[2])),
        spacing_m=float(spacing),
        half_x=math.ceil(float(np.abs(a).max())),
        half_y=math.ceil(float(np.abs(b).max())),
        standoff_m=float(standoff_m),
        frames_per_cell=1,
        depth_tolerance_m=float(np.abs(depth).max()),
    )


def require_frames(flight: Flight) -> None:
    """Refuse a flight that is not an avlogs flight or has no camera frames.

    Raises:
        ReplayError: No avlogs metadata, or no frames on the image topic.
    """
    if flight.meta is None:
        raise ReplayError(f"{flight.path} is not an avlogs flight (no metadata); import it first.")
    image = flight.summary.topic(s.TOPIC_IMAGE)
    if image is None or image.count == 0:
        raise ReplayError(
            f"Flight {flight.meta.flight_id!r} ({flight.path}) has no camera frames (no"
            f" messages on {s.TOPIC_IMAGE}); a grid scan is made of views. Import a log with"
            " a camera topic."
        )


def grid_camera(
    camera: CameraModel, fx_px: float | None = None, fy_px: float | None = None, what: str = ""
) -> CameraModel:
    """The camera a grid scan of a flight with ``camera`` records.

    Without focal lengths: ``camera`` itself, which must have known intrinsics. With
    them (one given: the other is the same, square pixels): ``camera`` with those focal
    lengths; a camera of unknown intrinsics gets its principal point at the image centre
    ``(width / 2, height / 2)`` and no distortion.

    Raises:
        ReplayError: Unknown intrinsics and no focal length, or a camera of unknown size.
    """
    if fx_px is None and fy_px is None:
        try:
            return camera.require_intrinsics(what or "A grid")
        except AvlogsError as err:
            raise ReplayError(str(err)) from err
    fx = float(fx_px if fx_px is not None else fy_px)  # type: ignore[arg-type]
    fy = float(fy_px if fy_px is not None else fx)
    if camera.intrinsics_known:
        return replace(camera, fx_px=fx, fy_px=fy)
    if not camera.size_known:
        raise ReplayError(
            f"{what or 'A grid'} needs camera frames, and this flight has none (its camera"
            " size is unknown)."
        )
    w, h = camera.width_px, camera.height_px
    return CameraModel(w, h, fx, fy, w / 2, h / 2)


def bin_flight(
    flight: Flight,
    out: str | os.PathLike[str],
    grid: GridSpec,
    camera: CameraModel | None = None,
) -> Path:
    """Write ``flight`` again as a ``grid-scan`` flight with ``grid`` (messages copied).

    Args:
        flight: An avlogs flight with camera frames.
        out: The grid-scan flight to write.
        grid: Its lattice (:func:`estimate_grid`).
        camera: The camera the grid records (:func:`grid_camera`); None keeps the
            flight's. A new camera replaces the flight's ``CameraInfo`` message by its own,
            written before the first frame.

    Raises:
        ReplayError: Not an avlogs flight, or one without camera frames.
    """
    require_frames(flight)
    assert flight.meta is not None  # internal: checked by require_frames; narrows the type
    new_camera = camera is not None and camera != flight.meta.camera
    meta = replace(
        flight.meta,
        kind=FlightKind.GRID_SCAN,
        grid=grid,
        camera=camera if camera is not None else flight.meta.camera,
        extra={**flight.meta.extra, "binned_from": flight.meta.flight_id},
    )
    types = {t.topic: t.msgtype for t in flight.summary.topics}
    info_written = False
    with FlightWriter(out, meta) as w:
        # Verbatim: header stamps and log times stay as they were.
        for topic, log_time, msg in flight.iter_messages():
            if new_camera and topic == s.TOPIC_CAMERA_INFO:
                continue
            if new_camera and topic == s.TOPIC_IMAGE and not info_written:
                info = build_camera_info(ns_from_stamp(msg.header.stamp), meta.camera)
                w.add_message(s.TOPIC_CAMERA_INFO, s.TYPE_CAMERA_INFO, info, log_time)
                info_written = True
            w.add_message(topic, types[topic], msg, log_time)
    return Path(out)
