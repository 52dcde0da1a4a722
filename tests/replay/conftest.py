"""Factory fixtures: a small grid scan and a free flight from the real simulator, and a
real (randomly initialised) CNN behind the perception pipeline."""

from __future__ import annotations

from pathlib import Path

import pytest

from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import PerceptionConfig
from avlogs.replay.views import ViewPerceiver
from avlogs.sim.flights import FlightSpec, FreeFlightConfig, GridScanConfig, generate_flight
from avlogs.types import FlightKind, Split


@pytest.fixture(scope="session")
def sim_flights(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A 7x5-cell mug grid (40 px cells, 2 frames per cell) and a 3-frame free flight."""
    root = tmp_path_factory.mktemp("replay")
    grid = FlightSpec(
        flight_id="mug-grid",
        label="mug",
        instance_index=3,
        instance_seed=11,
        kind=FlightKind.GRID_SCAN,
        split=Split.TEST,
        seed=5,
        grid=GridScanConfig(step_multiple=4, extent_px=(120.0, 80.0), frames_per_cell=2),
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


@pytest.fixture(scope="session")
def perceiver() -> ViewPerceiver:
    model = build_model(CnnConfig(), seed=0)
    return ViewPerceiver(FastClassifier(model), PerceptionConfig(), "random-seed-0")
