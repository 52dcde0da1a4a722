"""Replay many episodes over many grids: start cells, seeds, workers, the results table.

Each grid's episodes depend only on ``(seed, flight_id, episode number)``, so results
are identical for any number of workers and any order of grids. The results table has
one row per episode (columns in :data:`RESULT_COLUMNS`).
"""

from __future__ import annotations

import os
import zlib
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
import pandas as pd

from avlogs._version import __version__
from avlogs.errors import ReplayError
from avlogs.executor import Executor, make_executor
from avlogs.io import Flight, open_flight
from avlogs.io.episode import STEP_NS, EpisodeDecision, EpisodeLog, EpisodeStep, write_episode
from avlogs.models.runtime import single_thread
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
from avlogs.types import FlightKind, Pose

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


def start_cells(
    index: ViewIndex,
    config: ReplayConfig,
    focal_px: tuple[float, float] | float,
    rng: np.random.Generator,
) -> list[Cell]:
    """Draw ``episodes_per_grid`` start cells (with replacement when there are fewer)."""
    fx, fy = (focal_px, focal_px) if isinstance(focal_px, int | float) else focal_px
    px, py = index.grid.cell_shift_px(fx), index.grid.cell_shift_px(fy)
    lim = config.start_max_px
    cand = [
        c for c in index.cells if lim is None or (abs(c[0]) * px <= lim and abs(c[1]) * py <= lim)
    ]
    if not cand:
        raise ReplayError(
            f"No recorded start cell within {lim} px of the centre of {index.flight_id};"
            f" the grid has {len(index.cells)} recorded cells, {px:.1f} x {py:.1f} px apart."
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
    px = (index.grid.cell_shift_px(camera.fx_px), index.grid.cell_shift_px(camera.fy_px))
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
    starts = start_cells(index, config, (camera.fx_px, camera.fy_px), np.random.default_rng(seq))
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
    flight = open_flight(path)
    index = load_or_build_view_index(flight, tolerance=tolerance)
    folder = Path(cache_dir) if cache_dir else flight.path.parent / ".avlogs-cache"
    load_or_build_table(flight, index, perceiver, folder)
    return index.flight_id


def _executor(workers: int | Executor) -> Executor:
    if isinstance(workers, int):
        return make_executor("local", workers, initializer=single_thread)
    return workers


def prepare_caches(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    *,
    tolerance: float = 0.3,
    cache_dir: Path | None = None,
    workers: int | Executor = 1,
    progress: Callable[[str], None] | None = None,
) -> None:
    """Build the view index and perception cache of every grid, one task per grid.

    Replays afterwards are look-ups; run this once before many replays of the same grids.

    Args:
        workers: Processes (a local pool) or an :class:`~avlogs.executor.Executor`.
    """
    jobs = [(str(p), perceiver, tolerance, str(cache_dir) if cache_dir else None) for p in flights]
    _executor(workers).map(
        _prepare_one,
        jobs,
        on_result=None if progress is None else (lambda _i, name: progress(name)),
    )


def _replay_one(args: tuple[str, ViewPerceiver, ReplayConfig, str | None]) -> GridReplay:
    path, perceiver, config, cache_dir = args
    return replay_grid(open_flight(path), perceiver, config, Path(cache_dir) if cache_dir else None)


def replay(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    config: ReplayConfig,
    *,
    cache_dir: Path | None = None,
    workers: int | Executor = 1,
    progress: Callable[[str], None] | None = None,
) -> tuple[pd.DataFrame, list[GridReplay]]:
    """Replay every grid, one task per grid; return the results table (rows sorted by
    flight, episode) and the grids' episodes in flight order.

    Args:
        workers: Processes (a local pool) or an :class:`~avlogs.executor.Executor`.

    Raises:
        ReplayError: No flights, a flight that is not a grid scan, mismatched classes.
    """
    if not flights:
        raise ReplayError(
            "No grid-scan flights to replay; pass some or a manifest with grid scans."
        )
    executor = _executor(workers)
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
    results = executor.map(
        _replay_one,
        jobs,
        on_result=None if progress is None else (lambda _i, g: progress(g.flight_id)),
    )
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
    """Write an episode as a flight log (kind ``episode``, :mod:`avlogs.io.episode`): the
    views it saw, the poses of their cells, requested and executed steps, probabilities,
    regions, decision.

    Raises:
        ReplayError: The flight is not an avlogs grid scan (no metadata).
    """
    src = flight.meta
    if src is None:
        raise ReplayError(f"{flight.path} has no avlogs metadata; cannot save its episodes.")
    meta = replace(
        src,
        flight_id=f"{src.flight_id}-{config.mode}-{episode_number:04d}",
        kind=FlightKind.EPISODE,
        generator="avlogs replay",
        generator_version=__version__,
        seed=config.seed,
        extra={},
    )
    t0 = flight.summary.start_ns
    steps: list[EpisodeStep] = []
    frames: list[bytes] = []
    for k, step in enumerate(episode.steps):
        frame = flight.frame_at(step.log_time_ns, decode=False)
        frames.append(frame.data)
        orient = frame.pose.orientation_xyzw if frame.pose else (0.0, 0.0, 0.0, 1.0)
        req = step.requested
        steps.append(
            EpisodeStep(
                index=k,
                log_time_ns=t0 + k * STEP_NS,
                cell=step.cell,
                pose=Pose(index.grid.cell_position_m(*step.cell), orient),
                probabilities=tuple(float(v) for v in step.probabilities),
                region_px=step.region_px,
                requested_steps=None if req is None else (req.steps_x, req.steps_y),
                executed_cells=None if req is None else (step.executed_cells or (0, 0)),
            )
        )
    names = tuple(class_names)
    log = EpisodeLog(
        meta=meta,
        source_flight=src.flight_id,
        mode=config.mode,
        class_names=names,
        steps=tuple(steps),
        decision=EpisodeDecision(
            decided=episode.decided,
            predicted=names[episode.predicted],
            probability=episode.final_probability,
            end_reason=episode.end_reason,
            threshold=config.episode.threshold,
            moves=episode.moves,
        ),
        replay_config=config.to_dict(),
    )
    return write_episode(path, log, frames)
