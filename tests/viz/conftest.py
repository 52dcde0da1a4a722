"""Factory fixtures: a small simulated grid scan, a free flight and a replayed episode
(a real simulator grid, the real perception pipeline and a randomly initialised CNN)."""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from avlogs.io import open_flight
from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import PerceptionConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.episodes import save_episode
from avlogs.replay.index import build_view_index
from avlogs.replay.run import ReplayConfig, replay
from avlogs.replay.views import ViewPerceiver
from tests.conftest import render_grid_and_free

#: Replay setup of the episodes the viewer tests show.
EPISODE_CFG = ReplayConfig(
    mode="active", episode=EpisodeConfig(threshold=0.3, budget=6), episodes_per_grid=6
)


@pytest.fixture(scope="session")
def sim_flights(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A 7x5-cell mug grid (40 px cells, 1 frame per cell) and a 3-frame free flight."""
    return render_grid_and_free(tmp_path_factory.mktemp("viz"), frames_per_cell=1)


@pytest.fixture(scope="session")
def episodes(sim_flights: dict[str, Path], tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """Two active episodes replayed on the mug grid, saved as flight logs (longest first)."""
    root = tmp_path_factory.mktemp("viz-episodes")
    model = build_model(CnnConfig(), seed=0)
    perceiver = ViewPerceiver(FastClassifier(model), PerceptionConfig(), "random-seed-0")
    flight = open_flight(sim_flights["mug-grid"])
    _, grids = replay([flight.path], perceiver, EPISODE_CFG, cache_dir=root / "cache")
    eps = sorted(grids[0].episodes, key=lambda e: -len(e.steps))[:2]
    index = build_view_index(flight)
    return [
        save_episode(
            root / f"ep-{i}.mcap", flight, index, ep, perceiver.class_names, EPISODE_CFG, i
        )
        for i, ep in enumerate(eps)
    ]


def rerun_bin() -> Path:
    """The ``rerun`` CLI of the SDK, beside this Python."""
    return Path(sys.executable).parent / "rerun"


def verify(path: Path) -> None:
    """Assert that ``rerun rrd verify`` accepts ``path``."""
    res = subprocess.run(
        [str(rerun_bin()), "rrd", "verify", str(path)],
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "RERUN_ANALYTICS": "0"},
    )
    assert res.returncode == 0, res.stderr + res.stdout


@dataclass
class Store:
    """One recording read back: entity → step values (``None`` for static rows)."""

    steps: dict[str, list[int | None]] = field(default_factory=dict)
    columns: dict[str, dict[str, list[Any]]] = field(default_factory=dict)

    def logged_steps(self, entity: str) -> list[int]:
        return sorted(v for v in self.steps.get(entity, []) if v is not None)


def read_rrd(path: Path) -> dict[str, Store]:
    """Read a recording file back with ``rerun.chunk.RrdReader``: recording id → store."""
    from rerun.chunk import RrdReader

    reader = RrdReader(path)
    out: dict[str, Store] = {}
    for entry in reader.recordings():
        store = out.setdefault(entry.recording_id, Store())
        for chunk in reader.stream(store=entry):
            batch = chunk.to_record_batch()
            names = batch.schema.names
            steps = batch.column("step").to_pylist() if "step" in names else [None] * len(batch)
            store.steps.setdefault(chunk.entity_path, []).extend(steps)
            cols = store.columns.setdefault(chunk.entity_path, {})
            for name in names:
                if ":" in name:
                    cols.setdefault(name, []).extend(batch.column(name).to_pylist())
    return out


def read_rows(path: Path, entity: str, component: str) -> list[tuple[int | None, Any]]:
    """``(step, value)`` of every row of ``entity`` that has ``component`` (in all the
    file's recordings), sorted by step; static rows have step ``None`` and come first."""
    from rerun.chunk import RrdReader

    reader = RrdReader(path)
    rows: list[tuple[int | None, Any]] = []
    for entry in reader.recordings():
        for chunk in reader.stream(store=entry):
            batch = chunk.to_record_batch()
            names = batch.schema.names
            if chunk.entity_path != entity or component not in names:
                continue
            steps = batch.column("step").to_pylist() if "step" in names else [None] * len(batch)
            values = batch.column(component).to_pylist()
            rows.extend((step, value) for step, value in zip(steps, values, strict=True) if value)
    return sorted(rows, key=lambda r: -1 if r[0] is None else r[0])
