"""The episode codec: a replayed episode as a typed value ↔ its flight log.

A replayed episode is a flight log of kind ``episode`` (``docs/format.md``): the views it
saw on the image topic, the poses of their cells, and per step the class probabilities,
the salient region, the requested move (image steps) and the executed move (lattice
cells); at the end one decision record. Its metadata names the source grid, the mode and
the replay config. :func:`write_episode` turns an :class:`EpisodeLog` into those MCAP
records and :func:`read_episode` turns them back, so the replay engine writes with this
module and the viewer and the report read with it; nobody else parses the JSON payloads
(the decision string and the ``replay_config`` metadata value).

Step ``k`` is stamped ``start_ns + k`` seconds on the episode's own clock, one frame per
step.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Final

from avlogs.errors import LogFormatError
from avlogs.io import messages as m
from avlogs.io import schema as s
from avlogs.io.jsonutil import dumps_strict
from avlogs.io.reader import Flight, open_flight
from avlogs.io.writer import FlightWriter
from avlogs.types import FlightKind, FlightMeta, Pose

__all__ = [
    "EPISODE_TOPICS",
    "STEP_NS",
    "EpisodeDecision",
    "EpisodeLog",
    "EpisodeStep",
    "read_episode",
    "write_episode",
]

#: Time between two steps on an episode's clock.
STEP_NS: Final = 1_000_000_000

#: Topics an episode log has beside the camera and pose topics, and what each holds.
EPISODE_TOPICS: Final[dict[str, str]] = {
    s.TOPIC_PROBABILITIES: "class probabilities",
    s.TOPIC_SALIENT_REGION: "salient regions",
    s.TOPIC_STEP_CMD: "commanded moves",
    s.TOPIC_STEP_EXEC: "executed moves",
    s.TOPIC_DECISION: "decision",
}

# Keys of FlightMeta.extra that an episode log carries.
_X_SOURCE: Final = "source_flight"
_X_MODE: Final = "mode"
_X_END: Final = "end_reason"
_X_CONFIG: Final = "replay_config"
#: The default image step when a log does not say (the paper's 10 px).
_DEFAULT_STEP_PX: Final = 10.0


@dataclass(frozen=True, slots=True)
class EpisodeStep:
    """One step: the view perceived there, then the move made from it.

    Attributes:
        index: Step number, from 0.
        log_time_ns: Stamp of the step on the episode's clock.
        cell: Lattice cell ``(ix, iy)`` of the view (None when read from a log without
            a grid spec).
        pose: Camera pose of the view (the cell's position), or None.
        probabilities: Class probabilities of the view, in ``EpisodeLog.class_names``
            order (empty when the log has none).
        region_px: Salient region's centre (x, y) in full-frame pixels, or None.
        requested_steps: The controller's move in image steps (x right, y down), or None
            on the last step.
        executed_cells: The lattice move executed for it, in cells (fractional for a
            closed-loop flight), or None.
    """

    index: int
    log_time_ns: int
    cell: tuple[int, int] | None = None
    pose: Pose | None = None
    probabilities: tuple[float, ...] = ()
    region_px: tuple[float, float] | None = None
    requested_steps: tuple[float, float] | None = None
    executed_cells: tuple[float, float] | None = None


@dataclass(frozen=True, slots=True)
class EpisodeDecision:
    """How the episode ended.

    Attributes:
        decided: Whether the belief reached the threshold.
        predicted: The decided (or forced argmax) class name.
        probability: Its probability in the final belief.
        end_reason: Why the episode ended (``threshold``, ``budget``, ...).
        threshold: The decision threshold.
        moves: Moves executed.
    """

    decided: bool
    predicted: str
    probability: float
    end_reason: str
    threshold: float
    moves: int

    def to_json(self) -> str:
        """Return the decision record's JSON payload (RFC 8259: NaN is null)."""
        data = {
            "decided": self.decided,
            "predicted": self.predicted,
            "probability": self.probability,
            "end_reason": self.end_reason,
            "threshold": self.threshold,
            "moves": self.moves,
        }
        return dumps_strict(data)

    @classmethod
    def from_json(cls, text: str) -> EpisodeDecision:
        """Parse :meth:`to_json` output.

        Raises:
            LogFormatError: If the text is not such a record.
        """
        try:
            d = json.loads(text)
            prob = d["probability"]
            return cls(
                decided=bool(d["decided"]),
                predicted=str(d["predicted"]),
                probability=math.nan if prob is None else float(prob),
                end_reason=str(d.get("end_reason", "")),
                threshold=float(d["threshold"]),
                moves=int(d["moves"]),
            )
        except (ValueError, KeyError, TypeError) as err:
            raise LogFormatError(
                f"Episode decision record {text[:80]!r} is not the JSON object docs/format.md"
                f" specifies ({type(err).__name__}: {err})."
            ) from err


@dataclass(frozen=True, slots=True)
class EpisodeLog:
    """A replayed episode, as its flight log holds it.

    Attributes:
        meta: The log's metadata (kind ``episode``; grid and camera of the source grid).
        source_flight: Id of the grid scan it was replayed on.
        mode: Controller mode (``passive``, ``active``, ...).
        class_names: Names of the probability columns.
        steps: The steps, in order.
        decision: The decision record, or None when the log has none.
        replay_config: The replay config it ran with (``ReplayConfig.to_dict()``), or {}.
    """

    meta: FlightMeta
    source_flight: str
    mode: str
    class_names: tuple[str, ...]
    steps: tuple[EpisodeStep, ...]
    decision: EpisodeDecision | None = None
    replay_config: dict[str, Any] = field(default_factory=dict)

    @property
    def threshold(self) -> float | None:
        """The decision threshold, from the decision or the replay config."""
        if self.decision is not None:
            return self.decision.threshold
        value = self.replay_config.get("episode", {}).get("threshold")
        return float(value) if isinstance(value, int | float) else None

    @property
    def step_px(self) -> float:
        """One image step in pixels (the replay config's ``step_px``; 10 by default)."""
        value = self.replay_config.get("episode", {}).get("step_px", _DEFAULT_STEP_PX)
        return float(value) if isinstance(value, int | float) else _DEFAULT_STEP_PX

    @property
    def cell_px(self) -> tuple[float, float] | None:
        """Image shift of one lattice cell along image x and y in pixels (fx·spacing/Z,
        fy·spacing/Z, as the replay engine rounds moves), or None without a grid."""
        grid = self.meta.grid
        if grid is None:
            return None
        cam = self.meta.camera
        return (grid.cell_shift_px(cam.fx_px), grid.cell_shift_px(cam.fy_px))


def episode_meta_extra(
    source_flight: str, mode: str, end_reason: str, replay_config: dict[str, Any]
) -> dict[str, str]:
    """The ``FlightMeta.extra`` entries of an episode log."""
    return {
        _X_SOURCE: source_flight,
        _X_MODE: mode,
        _X_END: end_reason,
        _X_CONFIG: dumps_strict(replay_config, sort_keys=True),
    }


def write_episode(
    path: str | os.PathLike[str], episode: EpisodeLog, frames: Sequence[bytes]
) -> Path:
    """Write an episode as a flight log (atomically), one frame per step.

    Args:
        path: Output ``.mcap``.
        episode: The episode; ``episode.meta.kind`` must be ``episode``. Its source,
            mode, end reason and replay config are stored in the metadata.
        frames: Encoded image (JPEG/PNG) of each step's view, as logged.

    Raises:
        LogFormatError: Frames and steps differ in number, or the kind is not episode.
        LogError: The file cannot be written.
    """
    if len(frames) != len(episode.steps):
        raise LogFormatError(
            f"An episode needs one frame per step; got {len(frames)} frames for"
            f" {len(episode.steps)} steps."
        )
    if episode.meta.kind is not FlightKind.EPISODE:
        raise LogFormatError(
            f"write_episode writes kind 'episode', got {episode.meta.kind.value!r}."
        )
    end = episode.decision.end_reason if episode.decision else ""
    extra = {
        **episode.meta.extra,
        **episode_meta_extra(episode.source_flight, episode.mode, end, episode.replay_config),
    }
    meta = replace(episode.meta, extra=extra)
    names = episode.class_names
    with FlightWriter(path, meta) as w:
        for step, data in zip(episode.steps, frames, strict=True):
            t = step.log_time_ns
            w.add_frame(t, data)
            if step.pose is not None:
                w.add_pose(t, step.pose)
            if step.probabilities:
                msg = m.build_probabilities(step.probabilities, names)
                w.add_message(s.TOPIC_PROBABILITIES, s.TYPE_FLOAT32_MULTI_ARRAY, msg, t)
            if step.region_px is not None:
                msg = m.build_point_stamped(t, (*step.region_px, 0.0))
                w.add_message(s.TOPIC_SALIENT_REGION, s.TYPE_POINT_STAMPED, msg, t)
            if step.requested_steps is not None:
                w.add_step(t, *step.requested_steps)
                ex = step.executed_cells or (0, 0)
                msg = m.build_vector3_stamped(t, (float(ex[0]), float(ex[1]), 0.0))
                w.add_message(s.TOPIC_STEP_EXEC, s.TYPE_VECTOR3_STAMPED, msg, t)
        if episode.decision is not None:
            t_end = episode.steps[-1].log_time_ns if episode.steps else 0
            msg = m.build_string(episode.decision.to_json())
            w.add_message(s.TOPIC_DECISION, s.TYPE_STRING, msg, t_end)
    return Path(path)


def read_episode(source: Flight | str | os.PathLike[str]) -> EpisodeLog:
    """Read an episode log back into an :class:`EpisodeLog`.

    Steps are the frames on the image topic, in order; each gets the episode records
    stamped at its time (a log that lacks a topic gives steps without that field).

    Raises:
        LogFormatError: The log is not an avlogs episode, or a record is malformed.
        LogError: The file cannot be read (from :func:`open_flight`).
    """
    flight = source if isinstance(source, Flight) else open_flight(source)
    meta = flight.meta
    if meta is None or meta.kind is not FlightKind.EPISODE:
        kind = meta.kind.value if meta else "not an avlogs flight"
        raise LogFormatError(
            f"{flight.path} is not a replayed episode (kind: {kind}); pass an episode log"
            " written by `avlogs replay --save-episodes`."
        )
    config = _parse_config(meta.extra.get(_X_CONFIG, ""), flight.path)
    topics = [t for t in EPISODE_TOPICS if flight.summary.topic(t) is not None]
    by_time: dict[int, dict[str, Any]] = {}
    decision: EpisodeDecision | None = None
    class_names: tuple[str, ...] = ()
    for topic, t_ns, msg in flight.iter_messages(topics) if topics else ():
        if topic == s.TOPIC_DECISION:
            decision = EpisodeDecision.from_json(str(msg.data))
            continue
        rec = by_time.setdefault(t_ns, {})
        if topic == s.TOPIC_PROBABILITIES:
            values = tuple(float(v) for v in msg.data)
            label = msg.layout.dim[0].label if len(msg.layout.dim) else ""
            names = tuple(label.split(",")) if label else ()
            if len(names) != len(values):
                names = tuple(f"class_{k}" for k in range(len(values)))
            class_names = class_names or names
            rec["probabilities"] = values
        elif topic == s.TOPIC_SALIENT_REGION:
            rec["region_px"] = (float(msg.point.x), float(msg.point.y))
        elif topic == s.TOPIC_STEP_CMD:
            rec["requested_steps"] = (float(msg.vector.x), float(msg.vector.y))
        elif topic == s.TOPIC_STEP_EXEC:
            rec["executed_cells"] = (float(msg.vector.x), float(msg.vector.y))
    grid = meta.grid
    steps: list[EpisodeStep] = []
    pose_topic = s.TOPIC_POSE if flight.summary.topic(s.TOPIC_POSE) else None
    for frame in flight.iter_frames(pose_topic=pose_topic, decode=False):
        rec = by_time.get(frame.log_time_ns, {})
        cell = grid.nearest_cell(frame.pose.position_m) if grid and frame.pose else None
        steps.append(
            EpisodeStep(
                index=frame.index, log_time_ns=frame.log_time_ns, cell=cell, pose=frame.pose, **rec
            )
        )
    return EpisodeLog(
        meta=meta,
        source_flight=meta.extra.get(_X_SOURCE, ""),
        mode=meta.extra.get(_X_MODE, ""),
        class_names=class_names,
        steps=tuple(steps),
        decision=decision,
        replay_config=config,
    )


def _parse_config(text: str, path: Path) -> dict[str, Any]:
    if not text:
        return {}
    try:
        data = json.loads(text)
    except ValueError as err:
        raise LogFormatError(
            f"{path}: the episode's replay_config metadata is not JSON ({err})."
        ) from err
    if not isinstance(data, dict):
        raise LogFormatError(f"{path}: the episode's replay_config metadata is not an object.")
    return data
