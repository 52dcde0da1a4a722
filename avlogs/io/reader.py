"""Read flight logs: summary, frames with matched poses, one frame by log time.

:func:`open_flight` checks the file (MCAP magic at both ends, a summary section) and
reads only its summary and metadata; nothing stays open. :class:`Flight` then reads what
is asked for, opening the file per call, so a ``Flight`` is a plain value that can be
passed to worker processes. Chunk CRCs are checked by default.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import IO, Any

import numpy as np
import numpy.typing as npt
from mcap.exceptions import McapError, RecordLengthLimitExceeded
from mcap.reader import SeekingReader
from mcap.records import Channel, Message, Schema

from avlogs.errors import LogError, LogFormatError, LogTruncatedError, TopicNotFoundError
from avlogs.io import schema as s
from avlogs.io.chunks import ChunkRef, RawMessage, can_fast_read, iter_chunk_messages
from avlogs.io.codec import deserialize
from avlogs.io.images import decode_image
from avlogs.io.messages import ns_from_stamp
from avlogs.io.poses import DEFAULT_POSE_TOLERANCE_NS, PoseMatch, PoseTrack, match_pose
from avlogs.io.prefetch import prefetch
from avlogs.types import (
    CameraModel,
    FlightKind,
    FlightMeta,
    FlightSource,
    GridSpec,
    Pose,
    Split,
)

__all__ = ["Flight", "FlightSummary", "Frame", "TopicInfo", "meta_from_record", "open_flight"]


@dataclass(frozen=True, slots=True)
class TopicInfo:
    """One topic of a log: name, message type and message count."""

    topic: str
    msgtype: str
    count: int
    channel_id: int = 0


@dataclass(frozen=True, slots=True)
class FlightSummary:
    """What the summary section of a log says, read without touching the messages."""

    path: Path
    size_bytes: int
    profile: str
    library: str
    topics: tuple[TopicInfo, ...]
    start_ns: int
    end_ns: int
    chunk_count: int
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    chunks: tuple[ChunkRef, ...] = ()

    @property
    def duration_s(self) -> float:
        """Seconds between the first and the last message."""
        return max(0, self.end_ns - self.start_ns) / 1e9

    @property
    def message_count(self) -> int:
        """Messages of all topics."""
        return sum(t.count for t in self.topics)

    def topic(self, name: str) -> TopicInfo | None:
        """Return the info of topic ``name``, or ``None``."""
        for info in self.topics:
            if info.topic == name:
                return info
        return None


@dataclass(frozen=True, slots=True)
class Frame:
    """One camera frame with its matched pose.

    Attributes:
        index: Position of the frame on its topic (0-based, log-time order).
        log_time_ns: MCAP log time.
        stamp_ns: Header stamp (sensor time); poses are matched on it.
        data: Encoded image bytes (JPEG as logged).
        image: Decoded ``HxWx3`` BGR (or ``HxW`` grey) uint8, or ``None`` if not decoded.
        pose: Camera pose matched to ``stamp_ns`` (see :mod:`avlogs.io.poses`), or ``None``.
        pose_dt_ns: Distance in time to the pose(s) used, or ``None``.
    """

    index: int
    log_time_ns: int
    stamp_ns: int
    data: bytes
    image: npt.NDArray[np.uint8] | None
    pose: Pose | None
    pose_dt_ns: int | None


def meta_from_record(record: dict[str, str], path: Path | str = "") -> FlightMeta:
    """Parse an ``avlogs.flight`` metadata record into :class:`FlightMeta`."""
    try:
        grid = record.get(s.META_GRID)
        seed = record.get(s.META_SEED)
        camera = record.get(s.META_CAMERA)
        extra = {
            k[len(s.META_EXTRA_PREFIX) :]: v
            for k, v in record.items()
            if k.startswith(s.META_EXTRA_PREFIX)
        }
        kwargs: dict[str, Any] = {}
        if camera:
            kwargs["camera"] = CameraModel.from_json(camera)
        return FlightMeta(
            flight_id=record[s.META_FLIGHT_ID],
            label=record.get(s.META_LABEL, ""),
            kind=FlightKind(record[s.META_KIND]),
            source=FlightSource(record[s.META_SOURCE]),
            instance=record.get(s.META_INSTANCE, ""),
            split=Split(record.get(s.META_SPLIT, Split.NONE.value)),
            grid=GridSpec.from_json(grid) if grid else None,
            generator=record.get(s.META_GENERATOR, ""),
            generator_version=record.get(s.META_GENERATOR_VERSION, ""),
            seed=int(seed) if seed else None,
            extra=extra,
            **kwargs,
        )
    except (KeyError, ValueError, TypeError) as err:
        raise LogFormatError(
            f"Metadata record {s.METADATA_NAME!r} in {path} is malformed ({type(err).__name__}:"
            f" {err}); it has keys {sorted(record)}. See docs/format.md for the fields."
        ) from err


def _check_file(path: Path) -> int:
    """Check that ``path`` looks like a complete MCAP file; return its size."""
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            head = f.read(len(s.MCAP_MAGIC))
            f.seek(max(0, size - len(s.MCAP_MAGIC)))
            tail = f.read(len(s.MCAP_MAGIC))
    except FileNotFoundError as err:
        raise LogError(f"Flight log {path} does not exist. Check the path.") from err
    except IsADirectoryError as err:
        raise LogFormatError(
            f"{path} is a directory, not a flight log; pass an .mcap file"
            " (for a ROS 2 bag folder use `avlogs import`)."
        ) from err
    except OSError as err:
        raise LogError(f"Cannot read {path}: {err.strerror}.") from err
    if size == 0:
        raise LogFormatError(f"{path} is empty (0 bytes); expected an MCAP flight log.")
    if head != s.MCAP_MAGIC:
        raise LogFormatError(
            f"{path} is not an MCAP file (starts with {head[:8]!r}, expected the MCAP magic"
            f" {s.MCAP_MAGIC!r}). Pass an .mcap flight log."
        )
    if size < 2 * len(s.MCAP_MAGIC) or tail != s.MCAP_MAGIC:
        raise LogTruncatedError(
            f"{path} looks truncated: it starts as MCAP but has no footer ({size} bytes, ends"
            f" with {tail!r}). Salvage its complete chunks with"
            f" `avlogs recover {path} --out FIXED.mcap`."
        )
    return size


def _reader(f: IO[bytes], validate_crcs: bool) -> SeekingReader:
    return SeekingReader(f, validate_crcs=validate_crcs)


def _translate(err: Exception, path: Path) -> LogFormatError:
    if isinstance(err, RecordLengthLimitExceeded):
        return LogTruncatedError(
            f"{path} looks truncated or corrupt ({type(err).__name__}: {err}). Salvage it with"
            f" `avlogs recover {path} --out FIXED.mcap`."
        )
    return LogFormatError(
        f"{path} is a damaged MCAP file ({type(err).__name__}: {err}). Try"
        f" `avlogs recover {path} --out FIXED.mcap`."
    )


_READ_ERRORS = (
    McapError,
    ValueError,
    EOFError,
    OSError,
    KeyError,
    IndexError,
    AssertionError,
    OverflowError,
    struct.error,
)


def open_flight(path: str | os.PathLike[str], *, validate_crcs: bool = True) -> Flight:
    """Open a flight log and read its summary and metadata (nothing else).

    Raises:
        LogError: The file does not exist or cannot be read.
        LogFormatError: Empty, not MCAP, no summary section, or malformed metadata.
        LogTruncatedError: An MCAP file that ends early.
    """
    p = Path(path)
    size = _check_file(p)
    try:
        with open(p, "rb") as f:
            reader = _reader(f, validate_crcs)
            header = reader.get_header()
            summary = reader.get_summary()
            if summary is None:
                raise LogFormatError(
                    f"{p} has no summary section, so it cannot be read by index. Rewrite it"
                    f" with `avlogs recover {p} --out FIXED.mcap`."
                )
            metadata = {rec.name: dict(rec.metadata) for rec in reader.iter_metadata()}
    except LogFormatError:
        raise
    except _READ_ERRORS as err:
        raise _translate(err, p) from err
    counts = summary.statistics.channel_message_counts if summary.statistics else {}
    topics = []
    for cid, channel in sorted(summary.channels.items()):
        schema = summary.schemas.get(channel.schema_id)
        name = schema.name if schema else ""
        topics.append(TopicInfo(channel.topic, name, counts.get(cid, 0), cid))
    stats = summary.statistics
    flight_summary = FlightSummary(
        path=p,
        size_bytes=size,
        profile=header.profile,
        library=header.library,
        topics=tuple(topics),
        start_ns=stats.message_start_time if stats else 0,
        end_ns=stats.message_end_time if stats else 0,
        chunk_count=len(summary.chunk_indexes),
        metadata=metadata,
        chunks=tuple(
            ChunkRef(
                offset=ci.chunk_start_offset,
                length=ci.chunk_length,
                start_ns=ci.message_start_time,
                end_ns=ci.message_end_time,
                compression=ci.compression,
                channel_ids=frozenset(ci.message_index_offsets),
            )
            for ci in summary.chunk_indexes
        ),
    )
    record = metadata.get(s.METADATA_NAME)
    meta = meta_from_record(record, p) if record is not None else None
    return Flight(path=p, summary=flight_summary, meta=meta, validate_crcs=validate_crcs)


@dataclass(frozen=True, slots=True)
class Flight:
    """An opened flight log: its summary and metadata; reads on demand.

    ``meta`` is ``None`` for MCAP files from other tools (no ``avlogs.flight`` record).
    """

    path: Path
    summary: FlightSummary
    meta: FlightMeta | None
    validate_crcs: bool = True

    @property
    def camera(self) -> CameraModel | None:
        """The camera model from the metadata, if any."""
        return self.meta.camera if self.meta else None

    def require_topic(self, topic: str, expected_type: str, flag: str) -> TopicInfo:
        """Return ``topic``'s info, or raise a clear error listing the topics there are."""
        info = self.summary.topic(topic)
        if info is None:
            have = [t.topic for t in self.summary.topics]
            raise TopicNotFoundError(
                f"Topic {topic!r} not in {self.path}; it has {have}. Pass {flag}."
            )
        if info.msgtype != expected_type:
            raise LogFormatError(
                f"Topic {topic!r} in {self.path} has type {info.msgtype!r}; expected"
                f" {expected_type!r}. Pass {flag} with a topic of that type, or convert the"
                " log with `avlogs import`."
            )
        return info

    def iter_raw(
        self,
        topics: Sequence[str] | None = None,
        start_ns: int | None = None,
        end_ns: int | None = None,
    ) -> Iterator[tuple[Schema | None, Channel, Message]]:
        """Yield raw ``(schema, channel, message)`` records in log-time order.

        ``start_ns`` is inclusive, ``end_ns`` exclusive; only chunks that overlap are read.
        """
        try:
            with open(self.path, "rb") as f:
                reader = _reader(f, self.validate_crcs)
                yield from reader.iter_messages(
                    topics=list(topics) if topics is not None else None,
                    starting_at=start_ns,
                    ending_before=end_ns,
                )
        except LogError:
            raise
        except _READ_ERRORS as err:
            raise _translate(err, self.path) from err

    def iter_payloads(
        self,
        topics: Sequence[str],
        start_ns: int | None = None,
        end_ns: int | None = None,
        checked: set[int] | None = None,
    ) -> Iterator[tuple[str, RawMessage]]:
        """Yield ``(message type, raw message)`` of ``topics`` in log-time order.

        Takes the chunk fast path (:mod:`avlogs.io.chunks`) when the log allows it, else
        the ``mcap`` reader; both give the same messages in the same order. ``checked``
        carries the offsets of CRC-checked chunks between passes of one operation.
        """
        by_id = {t.channel_id: t.msgtype for t in self.summary.topics if t.topic in topics}
        ids = frozenset(by_id)
        if not can_fast_read(self.summary.chunks, ids):
            for schema, channel, message in self.iter_raw(topics, start_ns, end_ns):
                raw = RawMessage(channel.id, message.log_time, message.publish_time, message.data)
                yield (schema.name if schema else by_id.get(channel.id, "")), raw
            return
        try:
            for raw in iter_chunk_messages(
                self.path, self.summary.chunks, ids, self.validate_crcs, start_ns, end_ns, checked
            ):
                yield by_id[raw.channel_id], raw
        except LogError:
            raise
        except (*_READ_ERRORS, struct.error) as err:
            raise _translate(err, self.path) from err

    def iter_messages(self, topics: Sequence[str] | None = None) -> Iterator[tuple[str, int, Any]]:
        """Yield ``(topic, log_time_ns, message object)`` for every message, decoded."""
        for schema, channel, message in self.iter_raw(topics):
            if schema is None:
                raise LogFormatError(
                    f"Topic {channel.topic!r} in {self.path} has no schema; cannot decode it."
                )
            yield channel.topic, message.log_time, self._decode(message.data, schema.name)

    def _decode(self, data: bytes, typename: str) -> Any:
        try:
            return deserialize(data, typename)
        except Exception as err:  # rosbags raises plain exceptions on bad CDR
            raise LogFormatError(
                f"A {typename} message in {self.path} cannot be decoded"
                f" ({type(err).__name__}: {err})."
            ) from err

    def read_poses(self, topic: str = s.TOPIC_POSE, checked: set[int] | None = None) -> PoseTrack:
        """Read every pose of ``topic`` (``PoseStamped``, or ``Odometry`` from imports).

        Raises:
            LogFormatError: The stamps go backwards.
        """
        info = self.summary.topic(topic)
        if info is None:
            have = [t.topic for t in self.summary.topics]
            raise TopicNotFoundError(
                f"Pose topic {topic!r} not in {self.path}; it has {have}. Pass --pose-topic."
            )
        return self._read_track(topic, None, None, checked)

    def iter_frames(
        self,
        *,
        image_topic: str = s.TOPIC_IMAGE,
        pose_topic: str | None = s.TOPIC_POSE,
        decode: bool = True,
        scale: int = 1,
        grey: bool = False,
        pose_match: PoseMatch = "interpolate",
        pose_tolerance_ns: int = DEFAULT_POSE_TOLERANCE_NS,
        prefetch_depth: int = 8,
    ) -> Iterator[Frame]:
        """Yield the camera frames in log-time order with their matched poses.

        Args:
            image_topic: ``sensor_msgs/msg/CompressedImage`` topic.
            pose_topic: Pose topic, or ``None`` for frames without poses. A log without
                the pose topic yields frames with ``pose=None``.
            decode: Decode the image (else ``Frame.image`` is ``None``).
            scale: Decode at 1/``scale`` size (1, 2, 4, 8), inside libjpeg.
            grey: Decode to one channel.
            pose_match: ``"interpolate"`` or ``"nearest"`` (see :mod:`avlogs.io.poses`).
            pose_tolerance_ns: Largest time distance to a pose that is still used.
            prefetch_depth: Frames read ahead by a background thread while the current
                one decodes (0: no thread). Order and content are the same either way.
        """
        self.require_topic(image_topic, s.TYPE_COMPRESSED_IMAGE, "--image-topic")
        checked: set[int] = set()  # chunks CRC-checked by the pose pass
        track = None
        if pose_topic is not None and self.summary.topic(pose_topic) is not None:
            track = self.read_poses(pose_topic, checked)
        frames = (
            self._frame(index, message, track, pose_match, pose_tolerance_ns)
            for index, (_, message) in enumerate(self.iter_payloads([image_topic], checked=checked))
        )
        if not decode:
            yield from frames
            return
        for frame in prefetch(frames, prefetch_depth):
            yield replace(frame, image=decode_image(frame.data, scale=scale, grey=grey))

    def _frame(
        self,
        index: int,
        message: RawMessage,
        track: PoseTrack | None,
        pose_match: PoseMatch,
        pose_tolerance_ns: int,
    ) -> Frame:
        """Build the frame of an image message, pose matched, image not yet decoded."""
        msg = self._decode(message.data, s.TYPE_COMPRESSED_IMAGE)
        stamp_ns = ns_from_stamp(msg.header.stamp)
        pose, dt = (None, None)
        if track is not None:
            pose, dt = match_pose(track, stamp_ns, pose_match, pose_tolerance_ns)
        return Frame(index, message.log_time_ns, stamp_ns, msg.data.tobytes(), None, pose, dt)

    def frame_at(
        self,
        log_time_ns: int,
        *,
        image_topic: str = s.TOPIC_IMAGE,
        pose_topic: str | None = s.TOPIC_POSE,
        decode: bool = True,
        scale: int = 1,
        grey: bool = False,
        pose_match: PoseMatch = "interpolate",
        pose_tolerance_ns: int = DEFAULT_POSE_TOLERANCE_NS,
    ) -> Frame:
        """Fetch the frame logged at exactly ``log_time_ns`` through the MCAP chunk index.

        Only the chunks whose time range holds ``log_time_ns`` are read. ``Frame.index``
        is -1 (its position on the topic is not known without scanning).

        Raises:
            LogError: No frame has that log time.
        """
        self.require_topic(image_topic, s.TYPE_COMPRESSED_IMAGE, "--image-topic")
        for _, message in self.iter_payloads([image_topic], log_time_ns, log_time_ns + 1):
            track = None
            if pose_topic is not None and self.summary.topic(pose_topic) is not None:
                track = self._poses_near(pose_topic, log_time_ns, pose_tolerance_ns)
            frame = self._frame(-1, message, track, pose_match, pose_tolerance_ns)
            if not decode:
                return frame
            return replace(frame, image=decode_image(frame.data, scale=scale, grey=grey))
        raise LogError(
            f"No frame on {image_topic!r} in {self.path} has log time {log_time_ns} ns; the"
            f" log spans {self.summary.start_ns}..{self.summary.end_ns} ns."
        )

    def _poses_near(self, topic: str, t_ns: int, tol_ns: int) -> PoseTrack:
        # Poses logged around t; their header stamps are then matched as usual.
        return self._read_track(topic, t_ns - 2 * tol_ns, t_ns + 2 * tol_ns + 1)

    def _read_track(
        self,
        topic: str,
        start_ns: int | None,
        end_ns: int | None,
        checked: set[int] | None = None,
    ) -> PoseTrack:
        stamps: list[int] = []
        positions: list[tuple[float, float, float]] = []
        quats: list[tuple[float, float, float, float]] = []
        for typename, message in self.iter_payloads([topic], start_ns, end_ns, checked):
            msg = self._decode(message.data, typename or s.TYPE_POSE_STAMPED)
            # PoseStamped has .pose.position; nav_msgs/Odometry has .pose.pose.position.
            p = msg.pose.pose if hasattr(msg.pose, "pose") else msg.pose
            stamps.append(ns_from_stamp(msg.header.stamp))
            positions.append((p.position.x, p.position.y, p.position.z))
            quats.append((p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))
        return PoseTrack.build(stamps, positions, quats, topic=topic, source=str(self.path))
