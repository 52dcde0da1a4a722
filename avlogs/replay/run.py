"""Replay many episodes over many grids: start cells, seeds, workers, the results table.

Each grid's episodes depend only on ``(seed, flight_id, episode number)``, so results
are identical for any number of workers and any order of grids. The results table has
one row per episode (columns in :data:`RESULT_COLUMNS`).
"""

from __future__ import annotations

import math
import os
import zlib
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
import pandas as pd

from avlogs.errors import ReplayError
from avlogs.executor import Executor, make_executor
from avlogs.io import Flight, open_flight
from avlogs.models.runtime import single_thread
from avlogs.replay.controllers import (
    ActiveConfig,
    ActiveController,
    ActivePlusConfig,
    ActivePlusController,
    Controller,
    OracleController,
    PassiveController,
    RandomController,
)
from avlogs.replay.engine import Episode, EpisodeConfig, run_episode
from avlogs.replay.index import Cell, ViewIndex, load_or_build_view_index
from avlogs.replay.modes import MODES, Mode
from avlogs.replay.plugins import check_spec, load_controller
from avlogs.replay.starts import (
    NoNearCellError,
    StartSpec,
    object_views,
    parse_starts,
    start_cells,
    start_facts,
)
from avlogs.replay.views import (
    CachedViews,
    LiveViews,
    PerceptionTable,
    ViewPerceiver,
    ViewSource,
    load_or_build_table,
)
from avlogs.types import CameraModel, FlightKind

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
    "start_cells",
    "start_facts",
]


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
    "engine",
    "end_x_px",
    "end_y_px",
    "starts",
    "start_x_px",
    "start_y_px",
    "start_ring",
    "start_share",
    "train_seed",
    "variant",
)

#: How an episode's moves are answered: the logged views (replay) or flown and rendered.
Engine = Literal["replay", "closed-loop"]
ENGINES: Final = ("replay", "closed-loop")


@dataclass(frozen=True, slots=True)
class ReplayConfig:
    """One replay experiment.

    Attributes:
        mode: Controller: a built-in mode (:data:`~avlogs.replay.modes.MODES`), or the
            ``name`` of the user controller ``controller``.
        episode: Threshold, budget, off-grid rule, fusion.
        active: Options of the active controller (also the step cap of random/oracle
            and the moves of active-plus).
        active_plus: The stopping rules of ``active-plus``.
        controller: A user controller's spec (:mod:`avlogs.replay.plugins`):
            ``package.module:ClassName`` or ``/absolute/path/file.py:ClassName``, rebuilt
            in each worker; ``None`` for the built-in modes.
        episodes_per_grid: Episodes started on each grid.
        seed: Seed of start cells and random moves.
        starts: The start distribution (:mod:`avlogs.replay.starts`): ``uniform`` (every
            recorded cell), ``near`` (the whole object in every frame of the cell, from
            ground-truth masks) or ``ring:R1-R2`` (image offset from the centre between
            R1 and R2 px in the larger axis); a :class:`~avlogs.replay.starts.StartSpec`,
            or its text, parsed once here. Start cells are drawn uniformly from it.
        start_max_px: Also keep only cells whose image offset from the centre cell is at
            most this in both axes (``None``: no limit).
        cache: Use the per-view perception cache (results are identical without).
        tolerance: View-index snap tolerance (fraction of the spacing).
        engine: ``replay`` (logged views) or ``closed-loop`` (each move flown in the
            simulator, :mod:`avlogs.replay.closed_loop`).
        motion_noise_px: Closed loop only: σ of the actuation noise per axis and move,
            in image pixels.
        only_first: Run only the first N of each grid's ``episodes_per_grid`` episodes
            (their start cells and seeds are those of the full set, so they pair with it).
    """

    mode: Mode | str = "active"
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    active: ActiveConfig = field(default_factory=ActiveConfig)
    active_plus: ActivePlusConfig = field(default_factory=ActivePlusConfig)
    controller: str | None = None
    episodes_per_grid: int = 50
    seed: int = 0
    starts: StartSpec | str = "uniform"
    start_max_px: float | None = None
    cache: bool = True
    tolerance: float = 0.3
    engine: Engine = "replay"
    motion_noise_px: float = 0.0
    only_first: int | None = None

    def __post_init__(self) -> None:
        if self.only_first is not None and self.only_first < 1:
            raise ReplayError(f"--only-first must be >= 1, got {self.only_first}.")
        if self.engine not in ENGINES:
            raise ReplayError(f"engine must be one of {list(ENGINES)}, got {self.engine!r}.")
        if not (math.isfinite(self.motion_noise_px) and self.motion_noise_px >= 0):
            raise ReplayError(
                f"--motion-noise-px must be a finite number >= 0, got {self.motion_noise_px}."
            )
        if self.motion_noise_px > 0 and self.engine != "closed-loop":
            raise ReplayError("--motion-noise-px needs --engine closed-loop.")
        if self.engine == "closed-loop" and self.mode == "oracle":
            raise ReplayError(
                "The oracle needs every view's true-class probability; it runs in replay only"
                " (drop oracle from --mode, or use --engine replay)."
            )
        if self.controller is None and self.mode not in MODES:
            raise ReplayError(
                f"Mode must be one of {list(MODES)} or a controller's name given with"
                f" --controller, got {self.mode!r}."
            )
        if self.controller is not None:
            check_spec(self.controller)
            if self.mode in MODES:
                raise ReplayError(
                    f"Controller {self.controller!r} runs as mode {self.mode!r}, a built-in"
                    " mode's name; a user controller's mode is its own name."
                )
        if self.episodes_per_grid < 1:
            raise ReplayError(f"episodes_per_grid must be >= 1, got {self.episodes_per_grid}.")
        # Parsed once (refuses anything but uniform, near, ring:R1-R2); a spec stays.
        object.__setattr__(self, "starts", parse_starts(self.starts))
        if self.start_max_px is not None and self.start_max_px < 0:
            raise ReplayError(f"start_max_px must be >= 0, got {self.start_max_px}.")

    @property
    def start_spec(self) -> StartSpec:
        """``starts`` as the spec it always is after ``__post_init__``."""
        return parse_starts(self.starts)  # the spec itself: nothing is parsed again

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready; ``starts`` in its text form (``ring:0-120``)."""
        return asdict(self) | {"starts": str(self.starts)}


def episode_seed(seed: int, flight_id: str) -> list[int]:
    """The seed sequence of one grid's episodes (independent of workers and order)."""
    return [seed, zlib.crc32(flight_id.encode())]


def make_controller(
    config: ReplayConfig, true_probability: dict[Cell, float] | None = None
) -> Controller:
    """Build the controller of ``config.mode`` (a user controller from its spec).

    Raises:
        ReplayError: A user controller that no longer loads, or is now named otherwise.
    """
    cap = config.active.max_steps_per_move
    if config.controller is not None:
        controller = load_controller(config.controller)
        if controller.name != config.mode:
            raise ReplayError(
                f"Controller {config.controller!r} is named {controller.name!r} now, not"
                f" {config.mode!r} as when the replay was set up; run it again."
            )
        return controller
    if config.mode == "passive":
        return PassiveController()
    if config.mode == "active":
        return ActiveController(config.active)
    if config.mode == "active-plus":
        return ActivePlusController(config.active_plus, config.active)
    if config.mode == "random":
        return RandomController(cap, config.active.axes)
    if true_probability is None:
        raise ReplayError("The oracle needs the true-class probability of every view.")
    return OracleController(true_probability, config.episode.budget, cap)


@dataclass(frozen=True, slots=True, eq=False)
class GridReplay:
    """The episodes of one grid and their table rows.

    ``views`` holds, for a closed-loop flight, the rendered views of its first episodes
    (view id → JPEG and position in logged-cell coordinates), to save them as logs.
    ``skipped`` says why a grid ran no episode (no ``near`` cell), else it is empty.
    """

    flight_id: str
    rows: tuple[dict[str, Any], ...]
    episodes: tuple[Episode, ...]
    views: dict[int, tuple[bytes, tuple[float, float]]] = field(default_factory=dict)
    skipped: str = ""


def true_class_index(index: ViewIndex, class_names: Sequence[str], path: Path) -> int:
    """The class index of the grid's object, or a ReplayError if the model lacks it."""
    if index.label not in class_names:
        raise ReplayError(
            f"Flight {path} shows a {index.label!r}, which the model does not know; its"
            f" classes are {list(class_names)}. Use a model trained on these labels."
        )
    return list(class_names).index(index.label)


def open_grid(
    flight: Flight, perceiver: ViewPerceiver, tolerance: float
) -> tuple[ViewIndex, int, CameraModel, ViewPerceiver]:
    """What both engines need of a grid: its view index, the true class index, its camera
    (with intrinsics: steps are pixels of it) and the perceiver at its frames' decode scale.

    Raises:
        ReplayError: The model lacks the grid's class, or the flight has no camera model.
        ConfigError: The camera's intrinsics are unknown.
    """
    index = load_or_build_view_index(flight, tolerance=tolerance)
    true_idx = true_class_index(index, perceiver.class_names, flight.path)
    camera = flight.meta.camera if flight.meta else None
    if camera is None:
        raise ReplayError(f"{flight.path} has no camera model in its metadata.")
    camera.require_intrinsics(f"Replaying {flight.path}")
    return index, true_idx, camera, perceiver.for_frames((camera.height_px, camera.width_px))


def replay_grid(
    flight: Flight,
    perceiver: ViewPerceiver,
    config: ReplayConfig,
    cache_dir: Path | None = None,
    progress: Callable[[int, int], None] | None = None,
    spec: Any = None,
    keep_views: int = 0,
) -> GridReplay:
    """Run ``config.episodes_per_grid`` episodes on one grid-scan flight.

    Args:
        spec: The grid's flight spec (``avlogs.sim`` ``FlightSpec``), needed by the
            closed-loop engine to rebuild the scene.
        keep_views: Closed loop: keep the rendered views of this many first episodes.

    Raises:
        NoNearCellError: ``near`` starts and no cell of the grid is near.
    """
    if config.engine == "closed-loop":
        from avlogs.replay.closed_loop import fly_grid

        return fly_grid(flight, perceiver, config, spec, keep_views=keep_views)
    index, true_idx, camera, perceiver = open_grid(flight, perceiver, config.tolerance)
    centre = (camera.cx_px, camera.cy_px)
    px = (index.grid.cell_shift_px(camera.fx_px), index.grid.cell_shift_px(camera.fy_px))
    seq = episode_seed(config.seed, index.flight_id)
    truth = object_views(flight, index)  # before the cache: a skipped grid perceives nothing
    rng = np.random.default_rng(seq)
    starts = start_cells(index, config, (camera.fx_px, camera.fy_px), rng, truth)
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
        end_px = (end[0] * px[0], end[1] * px[1])
        row = episode_row(index, config, i, start, end, end_px, ep, perceiver.class_names, true_idx)
        rows.append(row | start_facts(start, px, truth))
    return GridReplay(index.flight_id, tuple(rows), tuple(episodes))


def episode_row(
    index: ViewIndex,
    config: ReplayConfig,
    number: int,
    start: Cell,
    end: Cell,
    end_px: tuple[float, float],
    ep: Episode,
    class_names: Sequence[str],
    true_idx: int,
) -> dict[str, Any]:
    """The results-table row of one episode (columns :data:`RESULT_COLUMNS`).

    ``end`` is the logged cell nearest the end position, ``end_px`` the end position on
    the lattice plane in image pixels from the centre cell.
    """
    return {
        "flight": index.flight_id,
        "label": index.label,
        "instance": index.instance,
        "episode": number,
        "mode": config.mode,
        "threshold": config.episode.threshold,
        "start_ix": start[0],
        "start_iy": start[1],
        "end_ix": end[0],
        "end_iy": end[1],
        "decided": ep.decided,
        "predicted": class_names[ep.predicted],
        "correct": ep.predicted == true_idx,
        "final_probability": ep.final_probability,
        "moves": ep.moves,
        "path_px": ep.path_px,
        "clamps": ep.clamps,
        "on_recorded": ep.clamps == 0,
        "end_reason": ep.end_reason,
        "steps": len(ep.steps),
        "seed": config.seed,
        "engine": config.engine,
        "end_x_px": end_px[0],
        "end_y_px": end_px[1],
        "starts": str(config.starts),
        # Filled by start_facts (where it started) and by the experiment (which model).
        "start_x_px": math.nan,
        "start_y_px": math.nan,
        "start_ring": "",
        "start_share": math.nan,
        "train_seed": -1,
        "variant": "",
    }


def _prepare_one(args: tuple[str, ViewPerceiver, float, str | None]) -> str:
    path, perceiver, tolerance, cache_dir = args
    flight = open_flight(path)
    index = load_or_build_view_index(flight, tolerance=tolerance)
    folder = Path(cache_dir) if cache_dir else flight.path.parent / ".avlogs-cache"
    if flight.meta is not None:  # decoded as training decoded frames of this size
        perceiver = perceiver.for_frames(
            (flight.meta.camera.height_px, flight.meta.camera.width_px)
        )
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


def _replay_one(
    args: tuple[str, ViewPerceiver, ReplayConfig, str | None, Any, int],
) -> GridReplay:
    path, perceiver, config, cache_dir, spec, keep = args
    folder = Path(cache_dir) if cache_dir else None
    try:
        return replay_grid(open_flight(path), perceiver, config, folder, spec=spec, keep_views=keep)
    except NoNearCellError as err:  # this grid cannot start near: skipped, and said why
        return GridReplay(err.flight_id, (), (), skipped=err.reason)


def replay(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    config: ReplayConfig,
    *,
    cache_dir: Path | None = None,
    workers: int | Executor = 1,
    progress: Callable[[str], None] | None = None,
    specs: dict[str, Any] | None = None,
    keep_views: int = 0,
) -> tuple[pd.DataFrame, list[GridReplay]]:
    """Replay every grid, one task per grid; return the results table (rows sorted by
    flight, episode) and the grids' episodes in flight order. A grid with no ``near``
    cell is skipped: it has no rows, and its :class:`GridReplay` says why.

    Args:
        workers: Processes (a local pool) or an :class:`~avlogs.executor.Executor`.
        specs: Flight id → flight spec of simulated grids (the closed-loop engine).
        keep_views: Closed loop: keep the rendered views of each grid's first episodes.

    Raises:
        ReplayError: No flights, a flight that is not a grid scan, mismatched classes,
            (closed loop) a grid whose scene cannot be rebuilt, or every grid skipped.
    """
    if not flights:
        raise ReplayError(
            "No grid-scan flights to replay; pass some or a manifest with grid scans."
        )
    executor = _executor(workers)
    # Check every flight up front, so a bad one fails before any work.
    specs = specs or {}
    ids: list[str] = []
    for p in flights:
        f = open_flight(p)
        if f.meta is None or f.meta.kind is not FlightKind.GRID_SCAN:
            kind = f.meta.kind.value if f.meta else "not an avlogs flight"
            raise ReplayError(f"{p} is not a grid scan (kind: {kind}); replay needs grid scans.")
        if config.engine == "closed-loop" and f.meta.flight_id not in specs:
            raise ReplayError(
                f"{p} cannot be flown in closed loop: its scene cannot be rebuilt ({_why(f)});"
                " closed loop needs a simulated grid scan of a manifest. Use --engine replay."
            )
        if f.meta.label not in perceiver.class_names:
            raise ReplayError(
                f"Flight {p} shows a {f.meta.label!r}, which the model does not know; its"
                f" classes are {list(perceiver.class_names)}."
            )
        ids.append(f.meta.flight_id)
    folder = str(cache_dir) if cache_dir else None
    jobs = [
        (str(p), perceiver, config, folder, specs.get(fid), keep_views)
        for p, fid in zip(flights, ids, strict=True)
    ]
    results = executor.map(
        _replay_one,
        jobs,
        on_result=None if progress is None else (lambda _i, g: progress(g.flight_id)),
    )
    if all(g.skipped for g in results):
        why = "; ".join(f"{g.flight_id}: {g.skipped}" for g in results)
        raise ReplayError(
            f"Every grid was skipped ({why}); no episode can start --starts {config.starts}"
            " on them. Use --starts uniform or a ring (e.g. --starts ring:0-120)."
        )
    rows = [r for g in results for r in g.rows]
    table = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    table = table.sort_values(["flight", "episode"], kind="stable").reset_index(drop=True)
    return table, results


def _why(flight: Flight) -> str:
    """Why a grid's scene cannot be rebuilt."""
    if flight.meta is not None and flight.meta.source.value != "sim":
        return f"it is a real flight, source {flight.meta.source.value!r}"
    return "its flight id is in no manifest entry given"
