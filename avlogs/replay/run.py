"""Replay many episodes over many grids: start cells, seeds, workers, the results table.

Each grid's episodes depend only on ``(seed, flight_id, episode number)``, so results
are identical for any number of workers and any order of grids. The results table has
one row per episode (columns in :data:`RESULT_COLUMNS`).
"""

from __future__ import annotations

import json
import os
import zlib
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
import pandas as pd

from avlogs._version import __version__
from avlogs.errors import ReplayError
from avlogs.io import Flight, FlightWriter, open_flight
from avlogs.io import messages as m
from avlogs.io import schema as s
from avlogs.replay.controllers import (
    ActiveConfig,
    ActiveController,
    Controller,
    OracleController,
    PassiveController,
    RandomController,
)
from avlogs.replay.engine import Episode, EpisodeConfig, run_episode
from avlogs.replay.index import Cell, ViewIndex, load_or_build_view_index
from avlogs.replay.views import (
    CachedViews,
    LiveViews,
    PerceptionTable,
    ViewPerceiver,
    ViewSource,
    load_or_build_table,
)
from avlogs.types import FlightKind, FlightMeta, Pose

__all__ = [
    "MODES",
    "RESULT_COLUMNS",
    "GridReplay",
    "Mode",
    "ReplayConfig",
    "episode_seed",
    "make_controller",
    "prepare_caches",
    "replay",
    "replay_grid",
    "save_episode",
    "start_cells",
]

Mode = Literal["passive", "active", "random", "oracle"]
MODES: Final = ("passive", "active", "random", "oracle")

#: Columns of the results table, one row per episode.
RESULT_COLUMNS: Final = (
    "flight",
    "label",
    "instance",
    "episode",
    "mode",
    "threshold",
    "start_ix",
    "start_iy",
    "end_ix",
    "end_iy",
    "decided",
    "predicted",
    "correct",
    "final_probability",
    "moves",
    "path_px",
    "clamps",
    "on_recorded",
    "end_reason",
    "steps",
    "seed",
)


@dataclass(frozen=True, slots=True)
class ReplayConfig:
    """One replay experiment.

    Attributes:
        mode: Controller (``passive``, ``active``, ``random``, ``oracle``).
        episode: Threshold, budget, off-grid rule, fusion.
        active: Options of the active controller (also the step cap of random/oracle).
        episodes_per_grid: Episodes started on each grid.
        seed: Seed of start cells and random moves.
        start_max_px: Start cells are drawn uniformly among recorded cells whose image
            offset from the centre cell is at most this in both axes (``None``: all).
        cache: Use the per-view perception cache (results are identical without).
        tolerance: View-index snap tolerance (fraction of the spacing).
    """

    mode: Mode = "active"
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    active: ActiveConfig = field(default_factory=ActiveConfig)
    episodes_per_grid: int = 50
    seed: int = 0
    start_max_px: float | None = None
    cache: bool = True
    tolerance: float = 0.3

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ReplayError(f"Mode must be one of {list(MODES)}, got {self.mode!r}.")
        if self.episodes_per_grid < 1:
            raise ReplayError(f"episodes_per_grid must be >= 1, got {self.episodes_per_grid}.")
        if self.start_max_px is not None and self.start_max_px < 0:
            raise ReplayError(f"start_max_px must be >= 0, got {self.start_max_px}.")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def episode_seed(seed: int, flight_id: str) -> list[int]:
    """The seed sequence of one grid's episodes (independent of workers and order)."""
    return [seed, zlib.crc32(flight_id.encode())]


def cell_px(index: ViewIndex, fx_px: float) -> float:
    """Image shift between neighbouring cells: fx * spacing / standoff, in pixels."""
    return fx_px * index.grid.spacing_m / index.grid.standoff_m


def start_cells(
    index: ViewIndex, config: ReplayConfig, fx_px: float, rng: np.random.Generator
) -> list[Cell]:
    """Draw ``episodes_per_grid`` start cells (with replacement when there are fewer)."""
    px = cell_px(index, fx_px)
    lim = config.start_max_px
    cand = [
        c for c in index.cells if lim is None or (abs(c[0]) * px <= lim and abs(c[1]) * px <= lim)
    ]
    if not cand:
        raise ReplayError(
            f"No recorded start cell within {lim} px of the centre of {index.flight_id};"
            f" the grid has {len(index.cells)} recorded cells, {px:.1f} px apart."
        )
    n = config.episodes_per_grid
    picks = rng.choice(len(cand), size=n, replace=n > len(cand))
    return [cand[int(i)] for i in picks]


def make_controller(
    config: ReplayConfig, true_probability: dict[Cell, float] | None = None
) -> Controller:
    """Build the controller of ``config.mode``."""
    cap = config.active.max_steps_per_move
    if config.mode == "passive":
        return PassiveController()
    if config.mode == "active":
        return ActiveController(config.active)
    if config.mode == "random":
        return RandomController(cap, config.active.axes)
    if true_probability is None:
        raise ReplayError("The oracle needs the true-class probability of every view.")
    return OracleController(true_probability, config.episode.budget, cap)


@dataclass(frozen=True, slots=True, eq=False)
class GridReplay:
    """The episodes of one grid and their table rows."""

    flight_id: str
    rows: tuple[dict[str, Any], ...]
    episodes: tuple[Episode, ...]


def _check_classes(index: ViewIndex, class_names: Sequence[str], path: Path) -> int:
    if index.label not in class_names:
        raise ReplayError(
            f"Flight {path} shows a {index.label!r}, which the model does not know; its"
            f" classes are {list(class_names)}. Use a model trained on these labels."
        )
    return list(class_names).index(index.label)


def replay_grid(
    flight: Flight,
    perceiver: ViewPerceiver,
    config: ReplayConfig,
    cache_dir: Path | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> GridReplay:
    """Run ``config.episodes_per_grid`` episodes on one grid-scan flight."""
    index = load_or_build_view_index(flight, tolerance=config.tolerance)
    true_idx = _check_classes(index, perceiver.class_names, flight.path)
    camera = flight.meta.camera if flight.meta else None
    if camera is None:
        raise ReplayError(f"{flight.path} has no camera model in its metadata.")
    centre = (camera.cx_px, camera.cy_px)
    px = cell_px(index, camera.fx_px)
    views: ViewSource
    table: PerceptionTable | None = None
    if config.cache:
        table = load_or_build_table(
            flight, index, perceiver, cache_dir or flight.path.parent / ".avlogs-cache", progress
        )
        views = CachedViews(table)
    else:
        views = LiveViews(flight, perceiver)
    true_prob: dict[Cell, float] | None = None
    if config.mode == "oracle":
        true_prob = {
            c: float(views.view(ts[0]).probabilities[true_idx]) for c, ts in index.views.items()
        }
    seq = episode_seed(config.seed, index.flight_id)
    starts = start_cells(index, config, camera.fx_px, np.random.default_rng(seq))
    controller = make_controller(config, true_prob)
    rows: list[dict[str, Any]] = []
    episodes: list[Episode] = []
    for i, start in enumerate(starts):
        ep = run_episode(
            index,
            views,
            controller,
            start,
            config.episode,
            np.random.default_rng([*seq, i]),
            centre,
            px,
        )
        episodes.append(ep)
        end = ep.steps[-1].cell
        rows.append(
            {
                "flight": index.flight_id,
                "label": index.label,
                "instance": index.instance,
                "episode": i,
                "mode": config.mode,
                "threshold": config.episode.threshold,
                "start_ix": start[0],
                "start_iy": start[1],
                "end_ix": end[0],
                "end_iy": end[1],
                "decided": ep.decided,
                "predicted": perceiver.class_names[ep.predicted],
                "correct": ep.predicted == true_idx,
                "final_probability": ep.final_probability,
                "moves": ep.moves,
                "path_px": ep.path_px,
                "clamps": ep.clamps,
                "on_recorded": ep.clamps == 0,
                "end_reason": ep.end_reason,
                "steps": len(ep.steps),
                "seed": config.seed,
            }
        )
    return GridReplay(index.flight_id, tuple(rows), tuple(episodes))


def _prepare_one(args: tuple[str, ViewPerceiver, float, str | None]) -> str:
    path, perceiver, tolerance, cache_dir = args
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover - torch is a dependency
        pass
    flight = open_flight(path)
    index = load_or_build_view_index(flight, tolerance=tolerance)
    folder = Path(cache_dir) if cache_dir else flight.path.parent / ".avlogs-cache"
    load_or_build_table(flight, index, perceiver, folder)
    return index.flight_id


def prepare_caches(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    *,
    tolerance: float = 0.3,
    cache_dir: Path | None = None,
    workers: int = 1,
    progress: Callable[[str], None] | None = None,
) -> None:
    """Build the view index and perception cache of every grid, ``workers`` at a time.

    Replays afterwards are look-ups; run this once before many replays of the same grids.
    """
    if workers < 1:
        raise ReplayError(f"workers must be >= 1, got {workers}.")
    jobs = [(str(p), perceiver, tolerance, str(cache_dir) if cache_dir else None) for p in flights]
    if workers == 1:
        for job in jobs:
            name = _prepare_one(job)
            if progress:
                progress(name)
        return
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        for name in pool.map(_prepare_one, jobs):
            if progress:
                progress(name)


def _replay_one(args: tuple[str, ViewPerceiver, ReplayConfig, str | None]) -> GridReplay:
    path, perceiver, config, cache_dir = args
    try:
        import torch

        torch.set_num_threads(1)  # one process per core: OpenMP threads would contend
    except ImportError:  # pragma: no cover - torch is a dependency
        pass
    return replay_grid(open_flight(path), perceiver, config, Path(cache_dir) if cache_dir else None)


def replay(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    config: ReplayConfig,
    *,
    cache_dir: Path | None = None,
    workers: int = 1,
    progress: Callable[[str], None] | None = None,
) -> tuple[pd.DataFrame, list[GridReplay]]:
    """Replay every grid; return the results table (rows sorted by flight, episode).

    Raises:
        ReplayError: No flights, a flight that is not a grid scan, mismatched classes.
    """
    if not flights:
        raise ReplayError(
            "No grid-scan flights to replay; pass some or a manifest with grid scans."
        )
    if workers < 1:
        raise ReplayError(f"workers must be >= 1, got {workers}.")
    # Check every flight up front, so a bad one fails before any work.
    for p in flights:
        f = open_flight(p)
        if f.meta is None or f.meta.kind is not FlightKind.GRID_SCAN:
            kind = f.meta.kind.value if f.meta else "not an avlogs flight"
            raise ReplayError(f"{p} is not a grid scan (kind: {kind}); replay needs grid scans.")
        if f.meta.label not in perceiver.class_names:
            raise ReplayError(
                f"Flight {p} shows a {f.meta.label!r}, which the model does not know; its"
                f" classes are {list(perceiver.class_names)}."
            )
    jobs = [(str(p), perceiver, config, str(cache_dir) if cache_dir else None) for p in flights]
    results: list[GridReplay] = []
    if workers == 1:
        for job in jobs:
            results.append(_replay_one(job))
            if progress:
                progress(results[-1].flight_id)
    else:
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
            for res in pool.map(_replay_one, jobs):
                results.append(res)
                if progress:
                    progress(res.flight_id)
    rows = [r for g in results for r in g.rows]
    table = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    table = table.sort_values(["flight", "episode"], kind="stable").reset_index(drop=True)
    return table, results


def save_episode(
    path: Path,
    flight: Flight,
    index: ViewIndex,
    episode: Episode,
    class_names: Sequence[str],
    config: ReplayConfig,
    episode_number: int,
) -> Path:
    """Write an episode as a flight log (kind ``episode``): the views it saw, the poses
    of their cells, requested and executed steps, probabilities, regions, decision."""
    assert flight.meta is not None
    src = flight.meta
    meta = FlightMeta(
        flight_id=f"{src.flight_id}-{config.mode}-{episode_number:04d}",
        label=src.label,
        kind=FlightKind.EPISODE,
        source=src.source,
        camera=src.camera,
        instance=src.instance,
        split=src.split,
        grid=src.grid,
        generator="avlogs replay",
        generator_version=__version__,
        seed=config.seed,
        extra={
            "source_flight": src.flight_id,
            "mode": config.mode,
            "end_reason": episode.end_reason,
            "replay_config": json.dumps(config.to_dict(), sort_keys=True),
        },
    )
    t0 = flight.summary.start_ns
    names = tuple(class_names)
    with FlightWriter(path, meta) as w:
        for k, step in enumerate(episode.steps):
            t = t0 + k * 1_000_000_000  # one second per step on the episode's clock
            frame = flight.frame_at(step.log_time_ns, decode=False)
            w.add_frame(t, frame.data)
            pos = index.grid.cell_position_m(*step.cell)
            orient = frame.pose.orientation_xyzw if frame.pose else (0.0, 0.0, 0.0, 1.0)
            w.add_pose(t, Pose(pos, orient))
            w.add_message(
                s.TOPIC_PROBABILITIES,
                s.TYPE_FLOAT32_MULTI_ARRAY,
                m.build_probabilities(step.probabilities, names),
                t,
            )
            if step.region_px is not None:
                msg = m.build_point_stamped(t, (*step.region_px, 0.0))
                w.add_message(s.TOPIC_SALIENT_REGION, s.TYPE_POINT_STAMPED, msg, t)
            if step.requested is not None:
                w.add_step(t, step.requested.steps_x, step.requested.steps_y)
                ex = step.executed_cells or (0, 0)
                exec_msg = m.build_vector3_stamped(t, (float(ex[0]), float(ex[1]), 0.0))
                w.add_message(s.TOPIC_STEP_EXEC, s.TYPE_VECTOR3_STAMPED, exec_msg, t)
        decision = {
            "decided": episode.decided,
            "predicted": names[episode.predicted],
            "probability": episode.final_probability,
            "end_reason": episode.end_reason,
            "threshold": config.episode.threshold,
            "moves": episode.moves,
        }
        t_end = t0 + max(0, len(episode.steps) - 1) * 1_000_000_000
        w.add_message(s.TOPIC_DECISION, s.TYPE_STRING, m.build_string(json.dumps(decision)), t_end)
    return path
