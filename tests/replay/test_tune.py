"""Choosing active-plus's settings on validation grids: the choice, its table, its rule
for ties, and the refusal of test grids."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from avlogs.errors import ReplayError
from avlogs.replay.controllers import ActivePlusConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.run import ReplayConfig, replay
from avlogs.replay.tune import (
    DEFAULT_CANDIDATES,
    TABLE_COLUMNS,
    TUNED_MODE,
    choose_on_validation,
)
from avlogs.types import FlightKind, Split

BASE = ReplayConfig(episode=EpisodeConfig(threshold=0.99, budget=5), episodes_per_grid=6)


@pytest.fixture(scope="module")
def val_grid(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 7x5-cell mug grid of the validation split (the real simulator)."""
    from avlogs.sim.flight_config import FlightSpec, GridScanConfig
    from avlogs.sim.flights import generate_flight

    spec = FlightSpec(
        flight_id="mug-val",
        label="mug",
        instance_index=2,
        instance_seed=7,
        kind=FlightKind.GRID_SCAN,
        split=Split.VAL,
        seed=9,
        grid=GridScanConfig(step_multiple=4, extent_px=(120.0, 80.0)),
    )
    path = tmp_path_factory.mktemp("tune") / "mug-val.mcap"
    generate_flight(spec, path)
    return path


def test_default_candidates_start_with_the_paper_law():
    assert DEFAULT_CANDIDATES[0] == ActivePlusConfig(0.0, None)
    assert len(set(DEFAULT_CANDIDATES)) == len(DEFAULT_CANDIDATES) == 15


def test_chooses_the_best_validation_accuracy(val_grid, perceiver, tmp_path):
    cands = [ActivePlusConfig(0.0, None), ActivePlusConfig(1.0, None), ActivePlusConfig(0.5, 0.1)]
    cache = tmp_path / "cache"
    result = choose_on_validation([val_grid], perceiver, BASE, cands, cache_dir=cache)
    t = result.table
    assert list(t.columns) == list(TABLE_COLUMNS) and len(t) == 3
    assert t["chosen"].sum() == 1
    best = t.sort_values(["accuracy", "mean_moves"], ascending=[False, True], kind="stable")
    assert result.chosen == cands[int(best.iloc[0]["candidate"])]
    # Each row is what the replay itself gives for that setting.
    for i, cand in enumerate(cands):
        cfg = replace(BASE, mode=TUNED_MODE, active_plus=cand)
        table, _ = replay([val_grid], perceiver, cfg, cache_dir=cache)
        assert t.loc[i, "accuracy"] == table["correct"].mean()
        assert t.loc[i, "mean_moves"] == table["moves"].mean()
        assert t.loc[i, "episodes"] == 6
    assert result.apply(BASE).active_plus == result.chosen
    assert result.apply(BASE).mode == BASE.mode
    record = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert record["mode"] == "active-plus" and record["flights"] == [str(val_grid)]
    assert record["candidates"][0]["max_drop"] is None
    assert record["chosen"] == {
        "min_relative_strength": result.chosen.min_relative_strength,
        "max_drop": result.chosen.max_drop,
    }


def test_ties_go_to_fewer_moves_then_the_earlier(val_grid, perceiver, tmp_path):
    # max_drop=1 can never fire (a drop is at most 1): the same episodes as off.
    same = [ActivePlusConfig(0.0, 1.0), ActivePlusConfig(0.0, None)]
    result = choose_on_validation([val_grid], perceiver, BASE, same, cache_dir=tmp_path)
    assert result.table["accuracy"].nunique() == 1
    assert result.chosen == same[0]


def test_test_grids_are_refused(sim_flights, perceiver):
    with pytest.raises(ReplayError, match=r"is a test grid \(mug-grid\); settings are chosen on"):
        choose_on_validation([sim_flights["mug-grid"]], perceiver, BASE)


@pytest.mark.parametrize(
    ("cands", "match"),
    [
        ([], r"No active-plus candidates"),
        ([ActivePlusConfig(), ActivePlusConfig()], r"is given twice"),
    ],
)
def test_bad_candidates(val_grid, perceiver, cands, match):
    with pytest.raises(ReplayError, match=match):
        choose_on_validation([val_grid], perceiver, BASE, cands)


def test_no_flights(perceiver):
    with pytest.raises(ReplayError, match=r"No validation grid scans"):
        choose_on_validation([], perceiver, BASE)
