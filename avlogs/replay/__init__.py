"""Replay: view index, perception cache, controllers, the step loop, results.

A controller starts at a cell of a grid-scan flight's lattice (drawn from a start distribution,
:func:`parse_starts`) and each commanded move is
answered with the logged view where it lands, so controllers, thresholds and models are
evaluated counterfactually without flying. :func:`build_view_index` maps logged views to
cells; :class:`ViewPerceiver` perceives a view (cached per flight, model and config);
:func:`run_episode` is the step loop; :func:`replay` runs many episodes over many grids
into a results table; :func:`estimate_grid` / :func:`bin_flight` make a real free
flight replayable.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from avlogs._lazy import attach

if TYPE_CHECKING:
    from avlogs.replay.binning import bin_flight, estimate_grid, grid_camera, require_frames
    from avlogs.replay.controllers import (
        ActiveConfig,
        ActiveController,
        ActivePlusConfig,
        ActivePlusController,
        Controller,
        Move,
        Observation,
        OracleController,
        PassiveController,
        RandomController,
        Stop,
    )
    from avlogs.replay.engine import Episode, EpisodeConfig, Step, run_episode
    from avlogs.replay.episodes import save_episode
    from avlogs.replay.index import ViewIndex, build_view_index, load_or_build_view_index
    from avlogs.replay.model import perceiver_from_run
    from avlogs.replay.plugins import load_controller
    from avlogs.replay.results import STEP_COLUMNS, load_results, load_steps, save_results
    from avlogs.replay.run import (
        MODES,
        RESULT_COLUMNS,
        GridReplay,
        ReplayConfig,
        prepare_caches,
        replay,
    )
    from avlogs.replay.starts import (
        NoNearCellError,
        StartKind,
        StartSpec,
        parse_starts,
        ring_label,
    )
    from avlogs.replay.tune import TuneResult, choose_on_validation
    from avlogs.replay.views import (
        CachedViews,
        LiveViews,
        PerceptionTable,
        ViewPerceiver,
        ViewPerception,
    )

__all__ = [
    "MODES",
    "RESULT_COLUMNS",
    "STEP_COLUMNS",
    "ActiveConfig",
    "ActiveController",
    "ActivePlusConfig",
    "ActivePlusController",
    "CachedViews",
    "Controller",
    "Episode",
    "EpisodeConfig",
    "GridReplay",
    "LiveViews",
    "Move",
    "NoNearCellError",
    "Observation",
    "OracleController",
    "PassiveController",
    "PerceptionTable",
    "RandomController",
    "ReplayConfig",
    "StartKind",
    "StartSpec",
    "Step",
    "Stop",
    "TuneResult",
    "ViewIndex",
    "ViewPerceiver",
    "ViewPerception",
    "bin_flight",
    "build_view_index",
    "choose_on_validation",
    "estimate_grid",
    "grid_camera",
    "load_controller",
    "load_or_build_view_index",
    "load_results",
    "load_steps",
    "parse_starts",
    "perceiver_from_run",
    "prepare_caches",
    "replay",
    "require_frames",
    "ring_label",
    "run_episode",
    "save_episode",
    "save_results",
]

__getattr__, __dir__ = attach(__name__, __file__)
