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
