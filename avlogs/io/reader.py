"""Read flight logs: frames with matched poses, one frame by log time, poses, messages.

:func:`open_flight` reads only the log's summary and metadata
(:func:`avlogs.io.summary.read_summary`); nothing stays open. :class:`Flight` then reads
what is asked for, opening the file per call, so a ``Flight`` is a plain value that can
be passed to worker processes. Every read goes through ``mcap``'s ``SeekingReader``;
chunk CRCs are checked by default.

What a damaged file makes ``mcap``, the CDR decoder or libjpeg raise is translated into
:class:`~avlogs.errors.LogFormatError` (``raise ... from err``) right where those
libraries are called, and nowhere else: any other exception is a bug and keeps its type.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mcap.records import Channel, Message, Schema
from rosbags.serde import SerdeError

from avlogs.errors import LogError, LogFormatError, TopicNotFoundError
from avlogs.io import schema as s
from avlogs.io.codec import deserialize, typestore
from avlogs.io.mcapfile import guarded, open_reader
from avlogs.io.poserows import POSE_TYPES, PoseRows
from avlogs.io.prefetch import prefetch
from avlogs.io.schema import DEFAULT_POSE_TOLERANCE_NS
from avlogs.io.stamps import check_stamp_order, header_stamp_ns, ns_from_stamp
from avlogs.io.summary import FlightSummary, TopicInfo, read_summary
from avlogs.types import CameraModel, FlightMeta, Pose

if TYPE_CHECKING:  # numpy and the pose track load only when frames or poses are read
    import numpy as np
    import numpy.typing as npt

    from avlogs.io.poses import PoseMatch, PoseTrack

__all__ = ["Flight", "Frame", "open_flight"]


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


def open_flight(path: str | os.PathLike[str], *, validate_crcs: bool = True) -> Flight:
    """Open a flight log and read its summary and metadata (nothing else).

    Raises:
        LogError: The file does not exist or cannot be read.
        LogFormatError: The file is not a readable MCAP log with a summary section, or its
            metadata is malformed (the cases: :func:`~avlogs.io.summary.read_summary`).
        LogTruncatedError: An MCAP file that ends early.
    """
    p = Path(path)
    summary, meta = read_summary(p, validate_crcs)
    return Flight(path=p, summary=summary, meta=meta, validate_crcs=validate_crcs)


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

        Raises:
            LogFormatError: The file is damaged (a chunk fails its CRC check, a record is
                cut short, ...).
        """
        f, reader = open_reader(self.path, self.validate_crcs)
        with f:
            yield from guarded(
                reader.iter_messages(
                    topics=list(topics) if topics is not None else None,
                    starting_at=start_ns,
                    ending_before=end_ns,
                ),
                self.path,
            )

    def iter_messages(self, topics: Sequence[str] | None = None) -> Iterator[tuple[str, int, Any]]:
        """Yield ``(topic, log_time_ns, message object)`` for every message, decoded."""
        for schema, channel, message in self.iter_raw(topics):
            if schema is None:
                raise LogFormatError(
                    f"Topic {channel.topic!r} in {self.path} has no schema; cannot decode it."
                )
            yield channel.topic, message.log_time, self._decode(message.data, schema.name)

    def _decode(self, data: bytes, typename: str) -> Any:
        if typename not in typestore().types:
            raise LogFormatError(
                f"A message in {self.path} has type {typename!r}, which the ROS 2 (Humble)"
                " typestore does not know; cannot decode it. Convert the log with"
                " `avlogs import`."
            )
        try:
            return deserialize(data, typename)
        except SerdeError as err:  # rosbags' one error for CDR bytes that do not decode
            raise LogFormatError(
                f"A {typename} message in {self.path} cannot be decoded ({err}). The file is"
                f" damaged; try `avlogs recover {self.path} --out FIXED.mcap`."
            ) from err

    def _decode_image(self, frame: Frame, scale: int, grey: bool) -> Frame:
        import cv2  # only when images are decoded: `avlogs info` never loads OpenCV

        from avlogs.io.images import decode_image

        try:
            image = decode_image(frame.data, scale=scale, grey=grey)
        except cv2.error as err:  # OpenCV refuses some bytes (e.g. none) instead of failing
            raise LogFormatError(
                f"Frame at log time {frame.log_time_ns} ns in {self.path} cannot be decoded"
                f" ({len(frame.data)} bytes; OpenCV: {str(err).strip()}); expected JPEG or PNG."
            ) from err
        return replace(frame, image=image)

    def read_poses(self, topic: str = s.TOPIC_POSE) -> PoseTrack:
        """Read every pose of ``topic`` (``PoseStamped``, or ``Odometry`` from imports).

        Raises:
            TopicNotFoundError: The log has no ``topic``.
            LogFormatError: ``topic`` is of another type, or its stamps go backwards.
        """
        return self._read_track(self._require_pose_topic(topic), None, None)

    def header_stamps(self, topic: str) -> list[int]:
        """The header stamps (ns) of ``topic``'s messages, in log-time order.

        For topics whose messages start with a ``std_msgs/Header`` (images, poses,
        camera info). Plain CDR is read without decoding the rest of the message
        (:mod:`avlogs.io.stamps`); other bytes are decoded.

        Raises:
            TopicNotFoundError: The log has no ``topic``.
        """
        info = self.summary.topic(topic)
        if info is None:
            have = [t.topic for t in self.summary.topics]
            raise TopicNotFoundError(f"Topic {topic!r} not in {self.path}; it has {have}.")
        out = []
        for _, _, message in self.iter_raw([topic]):
            ns = header_stamp_ns(message.data)
            if ns is None:
                ns = ns_from_stamp(self._decode(message.data, info.msgtype).header.stamp)
            out.append(ns)
        return out

    def read_pose_stamps(self, topic: str = s.TOPIC_POSE) -> list[int]:
        """The stamps of :meth:`read_poses` without the poses: fast, for ``avlogs info``.

        Raises:
            TopicNotFoundError: The log has no ``topic``.
            LogFormatError: ``topic`` is of another type, or its stamps go backwards.
        """
        stamps = self.header_stamps(self._require_pose_topic(topic).topic)
        check_stamp_order(stamps, topic, str(self.path))
        return stamps

    def _require_pose_topic(self, topic: str) -> TopicInfo:
        info = self.summary.topic(topic)
        if info is None:
            have = [t.topic for t in self.summary.topics]
            raise TopicNotFoundError(
                f"Pose topic {topic!r} not in {self.path}; it has {have}. Pass --pose-topic."
            )
        if info.msgtype not in POSE_TYPES:
            raise LogFormatError(
                f"Pose topic {topic!r} in {self.path} has type {info.msgtype!r}; expected one"
                f" of {list(POSE_TYPES)}. Pass --pose-topic with a pose topic."
            )
        return info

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

        Raises:
            TopicNotFoundError: The log has no ``image_topic``.
            LogFormatError: A topic of the wrong type; pose stamps that go backwards; a
                damaged file (a chunk failing its CRC check, a record cut short, CDR or
                image bytes that do not decode), raised where the damage is reached.
        """
        self.require_topic(image_topic, s.TYPE_COMPRESSED_IMAGE, "--image-topic")
        track = None
        if pose_topic is not None and self.summary.topic(pose_topic) is not None:
            track = self.read_poses(pose_topic)
        frames = (
            self._frame(index, message, track, pose_match, pose_tolerance_ns)
            for index, (_, _, message) in enumerate(self.iter_raw([image_topic]))
        )
        if not decode:
            yield from frames
            return
        for frame in prefetch(frames, prefetch_depth):
            yield self._decode_image(frame, scale, grey)

    def _frame(
        self,
        index: int,
        message: Message,
        track: PoseTrack | None,
        pose_match: PoseMatch,
        pose_tolerance_ns: int,
    ) -> Frame:
        """Build the frame of an image message, pose matched, image not yet decoded."""
        from avlogs.io.poses import match_pose

        msg = self._decode(message.data, s.TYPE_COMPRESSED_IMAGE)
        stamp_ns = ns_from_stamp(msg.header.stamp)
        pose, dt = (None, None)
        if track is not None:
            pose, dt = match_pose(track, stamp_ns, pose_match, pose_tolerance_ns)
        return Frame(index, message.log_time, stamp_ns, msg.data.tobytes(), None, pose, dt)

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
            LogFormatError: As for :meth:`iter_frames`.
        """
        self.require_topic(image_topic, s.TYPE_COMPRESSED_IMAGE, "--image-topic")
        for _, _, message in self.iter_raw([image_topic], log_time_ns, log_time_ns + 1):
            track = None
            if pose_topic is not None and self.summary.topic(pose_topic) is not None:
                info = self._require_pose_topic(pose_topic)
                track = self._poses_near(info, log_time_ns, pose_tolerance_ns)
            frame = self._frame(-1, message, track, pose_match, pose_tolerance_ns)
            return self._decode_image(frame, scale, grey) if decode else frame
        raise LogError(
            f"No frame on {image_topic!r} in {self.path} has log time {log_time_ns} ns; the"
            f" log spans {self.summary.start_ns}..{self.summary.end_ns} ns."
        )

    def _poses_near(self, info: TopicInfo, t_ns: int, tol_ns: int) -> PoseTrack:
        # Poses logged around t; their header stamps are then matched as usual.
        return self._read_track(info, t_ns - 2 * tol_ns, t_ns + 2 * tol_ns + 1)

    def _read_track(self, info: TopicInfo, start_ns: int | None, end_ns: int | None) -> PoseTrack:
        rows = PoseRows(info.topic)
        for _, _, message in self.iter_raw([info.topic], start_ns, end_ns):
            rows.add(self._decode(message.data, info.msgtype))
        return rows.track(str(self.path))
