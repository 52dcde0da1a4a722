"""Shared factory fixtures: small real flight logs written by the real writer."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest

from avlogs.io import FlightWriter, encode_jpeg
from avlogs.io.messages import build_pose_stamped
from avlogs.io.schema import TOPIC_POSE, TYPE_POSE_STAMPED
from avlogs.types import FlightKind, FlightMeta, FlightSource, GridSpec, Pose, Split

T0_NS = 1_700_000_000_000_000_000
DT_NS = 100_000_000


@dataclass
class WrittenFlight:
    """A flight written by :func:`make_flight` and what went into it."""

    path: Path
    meta: FlightMeta
    stamps_ns: list[int]
    jpegs: list[bytes]
    poses: list[Pose]


def synthetic_image(i: int, height: int = 480, width: int = 856) -> np.ndarray:
    """A smooth image with a disc that moves with ``i`` (compresses like a real frame)."""
    yy, xx = np.mgrid[0:height, 0:width]
    img = np.stack(
        [(xx * 255 // width), (yy * 255 // height), np.full_like(xx, (i * 37) % 255)], axis=-1
    ).astype(np.uint8)
    cv2.circle(img, (100 + 13 * i % (width - 200), height // 2), 40, (0, 0, 255), -1)
    return img


def grid_meta(flight_id: str = "grid-01") -> FlightMeta:
    grid = GridSpec(
        origin_m=(0.0, 0.0, -1.0),
        u_axis=(1.0, 0.0, 0.0),
        v_axis=(0.0, 1.0, 0.0),
        spacing_m=0.0186,
        half_x=2,
        half_y=1,
        standoff_m=1.0,
    )
    return FlightMeta(
        flight_id=flight_id,
        label="mug",
        kind=FlightKind.GRID_SCAN,
        source=FlightSource.SIM,
        instance="mug-03",
        split=Split.TEST,
        grid=grid,
        generator="test",
        generator_version="0",
        seed=7,
        extra={"scene": "kitchen"},
    )


@pytest.fixture
def make_flight(tmp_path: Path) -> Callable[..., WrittenFlight]:
    """Return a factory writing a real flight log with ``n`` frames, poses and commands."""

    def factory(
        name: str = "flight.mcap",
        n: int = 12,
        meta: FlightMeta | None = None,
        size: tuple[int, int] = (480, 856),
        pose_stamps_ns: list[int] | None = None,
        commands: bool = True,
    ) -> WrittenFlight:
        meta = meta or grid_meta()
        path = tmp_path / name
        stamps = [T0_NS + i * DT_NS for i in range(n)]
        jpegs = [encode_jpeg(synthetic_image(i, *size)) for i in range(n)]
        poses = [
            Pose(
                (0.01 * i, -0.02 * i, -1.0),
                (0.0, 0.0, float(np.sin(0.05 * i)), float(np.cos(0.05 * i))),
            )
            for i in range(n)
        ]
        with FlightWriter(path, meta, chunk_size_bytes=256 * 1024) as w:
            for i, t in enumerate(stamps):
                w.add_frame(t, jpegs[i])
                if pose_stamps_ns is None:
                    w.add_pose(t, poses[i])
                if commands:
                    w.add_cmd_vel(t, (0.1, 0.0, 0.0))
                    w.add_step(t, 1.0, -2.0)
            # Header stamps as given, logged in order: what drifting real odometry looks like.
            for k, t in enumerate(pose_stamps_ns or []):
                msg = build_pose_stamped(t, Pose((0.0, 0.0, -1.0)))
                w.add_message(TOPIC_POSE, TYPE_POSE_STAMPED, msg, T0_NS + k * DT_NS)
        return WrittenFlight(path, meta, stamps, jpegs, poses)

    return factory


def render_grid_and_free(root: Path, frames_per_cell: int = 1) -> dict[str, Path]:
    """Render a 7x5-cell mug grid (40 px cells) and a 3-frame pen free flight.

    The real simulator and writer; used by the replay and viewer fixtures.
    """
    from avlogs.sim.flight_config import FlightSpec, FreeFlightConfig, GridScanConfig
    from avlogs.sim.flights import generate_flight

    grid = FlightSpec(
        flight_id="mug-grid",
        label="mug",
        instance_index=3,
        instance_seed=11,
        kind=FlightKind.GRID_SCAN,
        split=Split.TEST,
        seed=5,
        grid=GridScanConfig(
            step_multiple=4, extent_px=(120.0, 80.0), frames_per_cell=frames_per_cell
        ),
    )
    free = FlightSpec(
        flight_id="pen-free",
        label="pen",
        instance_index=1,
        instance_seed=3,
        kind=FlightKind.FREE_FLIGHT,
        split=Split.TRAIN,
        seed=6,
        free=FreeFlightConfig(frames=3, hover_frames=2),
    )
    out = {}
    for spec in (grid, free):
        path = root / f"{spec.flight_id}.mcap"
        generate_flight(spec, path)
        out[spec.flight_id] = path
    return out
