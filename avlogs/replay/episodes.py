"""Saved episodes: a replayed episode written as a flight log (kind ``episode``).

:func:`save_episode` turns an :class:`~avlogs.replay.engine.Episode` into the typed
:class:`~avlogs.io.episode.EpisodeLog` and writes it with the episode codec: the views
it saw (logged frames, or the rendered ones of a closed-loop flight), their poses,
requested and executed moves, probabilities, regions and the decision.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from avlogs._version import __version__
from avlogs.errors import ReplayError
from avlogs.io import Flight
from avlogs.io.episode import STEP_NS, EpisodeDecision, EpisodeLog, EpisodeStep, write_episode
from avlogs.replay.engine import Episode
from avlogs.replay.index import ViewIndex
from avlogs.replay.run import ReplayConfig
from avlogs.types import FlightKind, Pose

__all__ = ["save_episode"]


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
