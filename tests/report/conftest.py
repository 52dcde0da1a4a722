"""Factory fixtures for the report: real replays of a simulated grid, and small tables."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from avlogs.io import open_flight
from avlogs.io.environment import describe_environment
from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import PerceptionConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.episodes import save_episode
from avlogs.replay.index import build_view_index
from avlogs.replay.results import STEP_COLUMNS, STEPS_FILE, save_results
from avlogs.replay.run import RESULT_COLUMNS, ReplayConfig, replay
from avlogs.replay.views import ViewPerceiver
from tests.conftest import render_grid_and_free

#: Columns of results tables that earlier releases did not write.
LATER_COLUMNS = (
    "starts",
    "start_x_px",
    "start_y_px",
    "start_ring",
    "start_share",
    "train_seed",
    "variant",
)

#: The replays' main threshold (the report's accuracy table) and the active sweep's other.
MAIN_THRESHOLD = 0.9
SWEEP_THRESHOLD = 0.3


def write_run(run: Path, class_names: Sequence[str]) -> Path:
    """Write a run folder's ``metrics.csv`` and offline ``predictions.csv`` (as
    ``avlogs train`` and ``avlogs eval`` name their columns) for two free flights."""
    (run / "eval_offline").mkdir(parents=True)
    pd.DataFrame(
        {
            "epoch": [1, 2],
            "train_loss": [0.7, 0.6],
            "train_accuracy": [0.5, 0.75],
            "val_loss": [0.72, 0.66],
            "val_accuracy": [0.5, 0.5],
        }
    ).to_csv(run / "metrics.csv", index=False)
    a, b = class_names[0], class_names[-1]
    pd.DataFrame(
        {
            "flight_id": ["f0", "f0", "f0", "f1", "f1", "f1"],
            "true": [a, a, a, b, b, b],
            "predicted": [a, b, a, b, b, a],
            "p_max": [0.9, 0.6, 0.8, 0.7, 0.9, 0.55],
        }
    ).to_csv(run / "eval_offline" / "predictions.csv", index=False)
    return run


def machine_environment(**changes: Any) -> dict[str, Any]:
    """This machine's environment as a run records it (``config.json``'s
    ``environment``), with ``changes`` for another machine (``packages`` merged)."""
    env = describe_environment()
    packages = env["packages"] | changes.pop("packages", {})
    return env | {"packages": packages} | changes


def write_run_config(
    run: Path,
    *,
    environment: dict[str, Any] | None = None,
    root: Path | None = None,
    manifest: Path | None = None,
) -> Path:
    """Write a training run's ``config.json`` as ``avlogs train`` does: its seed, its data
    (manifest, data root, variant) and, unless None, its environment."""
    run.mkdir(parents=True, exist_ok=True)
    data: dict[str, Any] = {"variant": "default", "kinds": ["free"]}
    if manifest is not None:
        data["manifest"] = str(manifest)
    if root is not None:
        data["root"] = str(root)
    config: dict[str, Any] = {"train": {"seed": 0}, "data": data}
    if environment is not None:
        config["environment"] = environment
    (run / "config.json").write_text(json.dumps(config, indent=1))
    return run


@pytest.fixture(scope="session")
def replayed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A results folder of real replays of a simulated mug grid by a random CNN.

    Passive, random and oracle at the main threshold, active at it and at a second one
    (a sweep), two saved active episodes; its run folder has an offline evaluation and
    training curves.
    """
    root = tmp_path_factory.mktemp("report")
    grid = render_grid_and_free(root)["mug-grid"]
    perceiver = ViewPerceiver(
        FastClassifier(build_model(CnnConfig(), seed=0)), PerceptionConfig(), "random-seed-0"
    )
    base = ReplayConfig(episode=EpisodeConfig(threshold=MAIN_THRESHOLD, budget=6))
    base = replace(base, episodes_per_grid=4)
    runs = [(m, MAIN_THRESHOLD) for m in ("passive", "active", "random", "oracle")]
    tables = []
    folder = root / "replay"
    for mode, thr in [*runs, ("active", SWEEP_THRESHOLD)]:
        cfg = replace(base, mode=mode, episode=replace(base.episode, threshold=thr))
        table, grids = replay([grid], perceiver, cfg, cache_dir=root / "cache")
        tables.append(table)
        if mode == "active" and thr == MAIN_THRESHOLD:
            flight = open_flight(grid)
            index = build_view_index(flight)
            for n, ep in enumerate(grids[0].episodes[:2]):
                path = folder / "episodes" / f"{flight.meta.flight_id}-active-{n:04d}.mcap"
                path.parent.mkdir(parents=True, exist_ok=True)
                save_episode(path, flight, index, ep, perceiver.class_names, cfg, n)
    config = {
        "class_names": list(perceiver.class_names),
        "thresholds": [MAIN_THRESHOLD],
        "sweep": [SWEEP_THRESHOLD],
        "run": str(write_run(root / "run", perceiver.class_names)),
        "checkpoint": "random-seed-0",
        "flights": [str(grid)],
    }
    save_results(folder, pd.concat(tables, ignore_index=True), config)
    return folder


#: Start rings the table factory cycles through, innermost first.
RINGS = ("0-60", "60-120", "120-180", "180-240", "240+")


@pytest.fixture
def make_results(tmp_path: Path) -> Callable[..., Path]:
    """Return a factory writing a results folder from a table built here (no replay).

    Every row has all of :data:`RESULT_COLUMNS`; ``correct`` is drawn per episode, the
    start ring cycles through :data:`RINGS` (all of them with ``uniform`` starts, the
    inner two with ``near``). ``steps=True`` writes ``steps.parquet`` too (one row per
    step, ``p_true`` drawn); ``legacy=True`` writes a table of an earlier release (without
    the start, seed and variant columns) and a config without provenance.
    ``environment`` and ``skipped`` go into the config as a replay records them
    (``environment``, ``skipped_flights``).
    """

    def factory(
        modes: Sequence[str] = ("passive", "active"),
        class_names: Sequence[str] = ("pen", "mug"),
        flights: int = 2,
        episodes: int = 5,
        seed: int = 0,
        run: Path | None = None,
        *,
        starts: str = "uniform",
        train_seed: int = 0,
        variant: str = "default",
        steps: bool = False,
        legacy: bool = False,
        p_correct: float = 0.6,
        name: str | None = None,
        environment: dict[str, Any] | None = None,
        skipped: Sequence[dict[str, str]] = (),
    ) -> Path:
        rng = np.random.default_rng(seed)
        rings = RINGS if starts == "uniform" else RINGS[:2]
        rows, step_rows = [], []
        for f in range(flights):
            label = class_names[f % len(class_names)]
            wrong = class_names[(f + 1) % len(class_names)]
            for mode in modes:
                for e in range(episodes):
                    correct = bool(rng.random() < p_correct)
                    moves = 0 if mode == "passive" else int(rng.integers(0, 4))
                    ring = rings[e % len(rings)]
                    rows.append(
                        {
                            "flight": f"grid-{f:02d}",
                            "label": label,
                            "instance": f"{label}-{f:02d}",
                            "episode": e,
                            "mode": mode,
                            "threshold": MAIN_THRESHOLD,
                            "start_ix": 0,
                            "start_iy": 0,
                            "end_ix": moves,
                            "end_iy": 0,
                            "decided": bool(rng.random() < 0.5),
                            "predicted": label if correct else wrong,
                            "correct": correct,
                            "final_probability": float(rng.random()),
                            "moves": moves,
                            "path_px": 40.0 * moves,
                            "clamps": 0,
                            "on_recorded": True,
                            "end_reason": "stop" if mode == "passive" else "threshold",
                            "steps": moves + 1,
                            "seed": seed,
                            "engine": "replay",
                            "end_x_px": 40.0 * moves,
                            "end_y_px": 0.0,
                            "starts": starts,
                            "start_x_px": 30.0 + 60.0 * RINGS.index(ring),
                            "start_y_px": 0.0,
                            "start_ring": ring,
                            "start_share": 1.0 if starts == "near" else float("nan"),
                            "train_seed": train_seed,
                            "variant": variant,
                        }
                    )
                    for k in range(moves + 1):
                        p_true = float(rng.random())
                        step_rows.append(
                            {
                                "flight": f"grid-{f:02d}",
                                "label": label,
                                "mode": mode,
                                "threshold": MAIN_THRESHOLD,
                                "starts": starts,
                                "train_seed": train_seed,
                                "variant": variant,
                                "episode": e,
                                "step": k,
                                "ix": k,
                                "iy": 0,
                                "p_true": p_true,
                                "p_top": max(p_true, 1 - p_true),
                                "top": label if p_true >= 0.5 else wrong,
                                "belief_true": p_true,
                                "start_ring": ring,
                            }
                        )
        table = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
        config: dict[str, object] = {
            "class_names": list(class_names),
            "thresholds": [MAIN_THRESHOLD],
            "run": str(run if run is not None else tmp_path / "no-run"),
            "checkpoint": "best",
            "flights": [f"grid-{f:02d}.mcap" for f in range(flights)],
        }
        if legacy:
            table = table.drop(columns=list(LATER_COLUMNS))
        else:
            config |= {
                "avlogs_version": "0.1.0",
                "created": "2025-01-02T03:04:05+00:00",
                "command": ["avlogs", "replay", "--starts", starts],
                "manifest": "data/manifest.yaml",
                "manifest_sha256": "ab" * 32,
                "train_seed": train_seed,
                "variant": variant,
                "starts": starts,
            }
        if environment is not None:
            config["environment"] = environment
        if skipped:
            config["skipped_flights"] = list(skipped)
        folder = tmp_path / (name or f"results-{seed}-{starts}-{train_seed}-{variant}")
        save_results(folder, table, config)
        if steps:
            pd.DataFrame(step_rows, columns=list(STEP_COLUMNS)).to_parquet(
                folder / STEPS_FILE, index=False
            )
        return folder

    return factory
