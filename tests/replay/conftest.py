"""Factory fixtures: a small grid scan and a free flight from the real simulator, and a
real (randomly initialised) CNN behind the perception pipeline."""

from __future__ import annotations

from pathlib import Path

import pytest

from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import PerceptionConfig
from avlogs.replay.views import ViewPerceiver
from tests.conftest import render_grid_and_free


@pytest.fixture(scope="session")
def sim_flights(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A 7x5-cell mug grid (40 px cells, 2 frames per cell) and a 3-frame free flight."""
    return render_grid_and_free(tmp_path_factory.mktemp("replay"), frames_per_cell=2)


@pytest.fixture(scope="session")
def perceiver() -> ViewPerceiver:
    model = build_model(CnnConfig(), seed=0)
    return ViewPerceiver(FastClassifier(model), PerceptionConfig(), "random-seed-0")


def render_box_grid(
    root: Path,
    flight_id: str,
    target_size_px: float,
    extent_px: tuple[float, float],
    frames_per_cell: int = 1,
    jitter_px: float = 1.5,
) -> Path:
    """A box grid scan (40 px cells) with ground-truth masks, from the real simulator."""
    from avlogs.sim.flight_config import CaptureConfig, FlightSpec, GridScanConfig
    from avlogs.sim.flights import generate_flight
    from avlogs.types import FlightKind, Split

    spec = FlightSpec(
        flight_id=flight_id,
        label="box",
        instance_index=2,
        instance_seed=21,
        kind=FlightKind.GRID_SCAN,
        split=Split.TEST,
        seed=8,
        grid=GridScanConfig(
            step_multiple=4,
            extent_px=extent_px,
            target_size_px=target_size_px,
            frames_per_cell=frames_per_cell,
            jitter_px=jitter_px,
        ),
        capture=CaptureConfig(masks=True),
    )
    path = root / f"{flight_id}.mcap"
    generate_flight(spec, path)
    return path


@pytest.fixture(scope="session")
def jittered_grid(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 9x5-cell box grid with 2 frames per cell: the hover jitter (4 px) of the second
    frame takes the object over the frame's edge at some cells whose first frame holds
    it whole (cells (-3, 2) and (1, 2))."""
    root = tmp_path_factory.mktemp("jittered")
    return render_box_grid(root, "box-grid-jittered", 314.0, (160.0, 80.0), 2, 4.0)


@pytest.fixture(scope="session")
def small_masked_grid(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 3x3-cell box grid with masks whose centre cells hold the whole object."""
    return render_box_grid(tmp_path_factory.mktemp("small"), "box-grid-small", 200.0, (40.0, 40.0))


@pytest.fixture(scope="session")
def huge_grid(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 3x3-cell box grid with masks where the box (900 px) never fits in the frame:
    no cell is ``near``."""
    return render_box_grid(tmp_path_factory.mktemp("huge"), "box-grid-huge", 900.0, (40.0, 40.0))
