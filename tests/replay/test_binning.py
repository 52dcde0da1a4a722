"""A drifting free flight binned onto a lattice, indexed and replayed."""

from __future__ import annotations

import json

import numpy as np
import pytest

from avlogs.cli.main import main
from avlogs.errors import ReplayError
from avlogs.io import FlightWriter, PoseTrack, encode_jpeg, open_flight
from avlogs.replay.binning import estimate_grid
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.index import build_view_index
from avlogs.replay.run import ReplayConfig, replay
from avlogs.types import BEBOP2_CAMERA, FlightKind, FlightMeta, FlightSource, Pose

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
