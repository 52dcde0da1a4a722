"""A drifting free flight binned onto a lattice, indexed and replayed."""

from __future__ import annotations

import json

import numpy as np
import pytest

from avlogs.cli.main import main
from avlogs.errors import ReplayError
from avlogs.io import FlightWriter, PoseTrack, encode_jpeg, open_flight, schema
from avlogs.io.messages import build_compressed_image
from avlogs.replay.binning import bin_flight, estimate_grid, grid_camera
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.index import build_view_index
from avlogs.replay.run import ReplayConfig, replay
from avlogs.types import (
    BEBOP2_CAMERA,
    CameraModel,
    FlightKind,
    FlightMeta,
    FlightSource,
    GridSpec,
    Pose,
)

from ..conftest import synthetic_image


def drifting_flight(path, n: int = 40, seed: int = 0):
    """A lateral sweep at ~1 m with drift in all three axes (like real odometry)."""
    rng = np.random.default_rng(seed)
    meta = FlightMeta("real-01", "mug", FlightKind.FREE_FLIGHT, FlightSource.IMPORT)
    with FlightWriter(path, meta) as w:
        for i in range(n):
            t = 10**18 + i * 200_000_000
            x = -0.15 + 0.3 * i / (n - 1) + rng.normal(0, 0.003)
            y = 0.02 * np.sin(i / 3) + rng.normal(0, 0.003)
            z = -1.0 + rng.normal(0, 0.01)
            w.add_frame(t, encode_jpeg(synthetic_image(i)))
            w.add_pose(t, Pose((x, y, z)))  # camera looks along +z (world = optical)
    return path


def test_estimate_grid_axes_spacing_and_extent(tmp_path):
    flight = open_flight(drifting_flight(tmp_path / "f.mcap"))
    grid = estimate_grid(flight.read_poses(), BEBOP2_CAMERA.fx_px, 1.0, step_multiple=2)
    assert grid.u_axis == pytest.approx((1, 0, 0), abs=1e-9)
    assert grid.v_axis == pytest.approx((0, 1, 0), abs=1e-9)
    assert grid.spacing_m == pytest.approx(20 / BEBOP2_CAMERA.fx_px)
    assert grid.half_x == 5  # 0.15 m / 3.7 cm, rounded up
    assert 0.01 < grid.depth_tolerance_m < 0.05


def test_cli_grid_then_replay(tmp_path, capsys, perceiver):
    src = drifting_flight(tmp_path / "f.mcap")
    out = tmp_path / "grid.mcap"
    assert main(["grid", str(src), "--out", str(out), "--standoff-m", "1.0", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["unmatched_frames"] == 0  # tolerance 0.5: every frame snaps to a cell
    assert rec["cells_with_views"] + rec["holes"] == rec["cells"]
    assert rec["holes"] > 0 and rec["duplicates"] > 0  # drift: gaps and doubles
    flight = open_flight(out)
    assert (
        flight.meta.kind is FlightKind.GRID_SCAN and flight.meta.extra["binned_from"] == "real-01"
    )
    assert build_view_index(flight, tolerance=0.5).holes  # holes are reported
    cfg = ReplayConfig(
        episode=EpisodeConfig(threshold=0.9, budget=4), episodes_per_grid=5, tolerance=0.5
    )
    table, _ = replay([out], perceiver, cfg, cache_dir=tmp_path / "c")
    assert len(table) == 5


def test_grid_needs_poses_and_valid_origin(tmp_path, capsys):
    with pytest.raises(ReplayError, match=r"A grid needs at least 2 poses, the flight has 1"):
        estimate_grid(PoseTrack.build([0], [(0, 0, 0)], [(0, 0, 0, 1)]), 500.0, 1.0)
    src = drifting_flight(tmp_path / "f.mcap", n=5)
    assert (
        main(
            [
                "grid",
                str(src),
                "--out",
                str(tmp_path / "g.mcap"),
                "--standoff-m",
                "1",
                "--origin",
                "1,2",
            ]
        )
        == 2
    )
    err = capsys.readouterr().err
    assert "error: argument --origin: expected three numbers 'x,y,z', got '1,2'" in err


GRID = GridSpec((0.0, 0.0, -1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.02, 2, 1, 1.0)


def test_grid_camera_needs_focal_lengths_when_intrinsics_are_unknown():
    unknown = CameraModel.unknown(752, 480)
    with pytest.raises(
        ReplayError, match=r"`avlogs grid` on x.mcap needs the camera's focal lengths.*752x480"
    ):
        grid_camera(unknown, what="`avlogs grid` on x.mcap")
    assert grid_camera(unknown, 600.0) == CameraModel(752, 480, 600.0, 600.0, 376.0, 240.0)
    assert grid_camera(unknown, None, 590.0).fx_px == 590.0  # square pixels
    assert grid_camera(BEBOP2_CAMERA) is BEBOP2_CAMERA
    given = grid_camera(BEBOP2_CAMERA, 500.0, 510.0)
    assert (given.fx_px, given.fy_px, given.cx_px) == (500.0, 510.0, BEBOP2_CAMERA.cx_px)
    with pytest.raises(ReplayError, match=r"needs camera frames, and this flight has none"):
        grid_camera(CameraModel.unknown(), 600.0)


def unknown_camera_flight(path, n: int = 12):
    """A sweep whose camera has no calibration (as `avlogs import` writes one)."""
    meta = FlightMeta(
        "real-02", "mug", FlightKind.FREE_FLIGHT, FlightSource.IMPORT, CameraModel.unknown(160, 90)
    )
    with FlightWriter(path, meta) as w:
        for i in range(n):
            t = 10**18 + i * 200_000_000
            jpeg = encode_jpeg(synthetic_image(i, 90, 160))
            w.add_message(
                schema.TOPIC_IMAGE,
                schema.TYPE_COMPRESSED_IMAGE,
                build_compressed_image(t, jpeg),
                t,
            )
            w.add_pose(t, Pose((-0.1 + 0.2 * i / (n - 1), 0.0, -1.0)))
    return path


def test_cli_grid_with_unknown_intrinsics_takes_fx(tmp_path, capsys):
    src = unknown_camera_flight(tmp_path / "f.mcap")
    out = tmp_path / "g.mcap"
    args = ["grid", str(src), "--out", str(out), "--standoff-m", "1.0", "--json"]
    assert main(args) == 2
    assert "has unknown intrinsics" in capsys.readouterr().err and not out.exists()
    assert main([*args, "--fx", "200", "--fy", "210"]) == 0
    rec = json.loads(capsys.readouterr().out)
    assert (rec["fx_px"], rec["fy_px"]) == (200.0, 210.0)
    flight = open_flight(out)
    assert flight.camera == CameraModel(160, 90, 200.0, 210.0, 80.0, 45.0)
    assert flight.meta.grid.spacing_m == pytest.approx(2 * 10 * 1.0 / 200)
    (info,) = [m for _, _, m in flight.iter_messages([schema.TOPIC_CAMERA_INFO])]
    assert (info.k[0], info.k[2], info.k[4], info.k[5]) == (200.0, 80.0, 210.0, 45.0)
    assert main(["grid", str(src), "--out", str(out), "--standoff-m", "1", "--fx", "0"]) == 2
    assert "argument --fx: expected a number in (0, 100000], got 0" in capsys.readouterr().err


def test_a_grid_scan_without_frames_is_refused(tmp_path):
    meta = FlightMeta(
        "g-01", "mug", FlightKind.GRID_SCAN, FlightSource.IMPORT, CameraModel.unknown(), grid=GRID
    )
    with FlightWriter(tmp_path / "g.mcap", meta) as w:
        for i in range(3):
            w.add_pose(10**18 + i, Pose((0.02 * i, 0.0, -1.0)))
    with pytest.raises(
        ReplayError,
        match=r"Grid scan 'g-01' \(.*g\.mcap\) has no camera frames \(no messages on"
        r" /camera/image/compressed\); a replay answers moves with logged views",
    ):
        build_view_index(open_flight(tmp_path / "g.mcap"), tolerance=0.5)
    flight = open_flight(tmp_path / "g.mcap")
    with pytest.raises(ReplayError, match=r"Flight 'g-01' \(.*\) has no camera frames"):
        bin_flight(flight, tmp_path / "h.mcap", GRID)
