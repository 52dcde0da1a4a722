"""Import real flights: ROS 1 bags, ROS 2 bag folders (sqlite3 or mcap) and bare MCAP.

A flight imports what its log has: camera frames, poses, velocity commands, take-off and
landing, each on its own (a bag of states and commands without a camera is a flight
with no frames). Each part comes from one topic:

- named by its flag (``--image-topic`` …): the topic must exist and be of one of the
  part's types, else the import is refused with the types it takes; ``none`` imports
  nothing for that part;
- else the bebop_autonomy topic, when present (:data:`DEFAULT_TOPICS`,
  :data:`CAMERA_TILT_TOPICS`); one of another type is skipped, with the reason;
- else, for the camera frames and the ``CameraInfo`` only, the one topic of that type
  (several: the import asks for the flag). Poses and commands are never guessed.

The camera model: the bag's ``sensor_msgs/CameraInfo`` (beside the image topic, the
driver's, or the only one), or an ``--intrinsics`` calibration file (which wins over
the bag's), else the frames' size with unknown intrinsics — never another camera's.
A model whose size is not the frames' is refused. Raw ``sensor_msgs/Image`` frames of
the encodings in :data:`RAW_ENCODINGS` are encoded to JPEG (:func:`raw_to_image`),
compressed ones pass through (JPEG or PNG).

The camera pose (:mod:`avlogs.io.transforms`): the pose topic gives the body (``base_link``)
pose; the recorded pose is ``pose ∘ mount ∘ gimbal ∘ body→optical``, with the mount from
``--camera-extrinsics`` or ``/tf_static`` and the gimbal from the Bebop's camera tilt
topic (latest value at each pose). ``--pose-is-camera``: the pose already is the optical
frame. ``docs/format.md`` ("Importing a log") specifies all of it.

ROS 1 bags are read with rosbags' low-level ``rosbag1.Reader`` and only the connections
we use are decoded, with the standard typestore (types it lacks, e.g. ``tf2_msgs`` in
ROS 1 or ``bebop_msgs``, are registered from the definitions the log carries). rosbags'
``AnyReader`` would refuse the whole bag: it parses every connection's message
definition, and Bebop's own ``bebop_msgs`` (the ``/bebop/states/...`` topics) declare
lowercase constants (``uint8 state_landed=0``) it rejects. Every connection not
imported is listed in the report with the reason.
"""

from __future__ import annotations

import json
import math
import os
from collections import Counter, deque
from collections.abc import Generator, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import cv2
import numpy as np
from mcap.exceptions import McapError
from mcap.reader import make_reader
from rosbags.rosbag1 import Reader as Reader1
from rosbags.rosbag2 import Reader as Reader2
from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore

from avlogs._version import __version__
from avlogs.errors import AvlogsError, LogError, LogFormatError, TopicNotFoundError
from avlogs.io import schema as s
from avlogs.io.calibration import load_camera_yaml
from avlogs.io.images import encode_jpeg
from avlogs.io.messages import (
    build_camera_info,
    build_compressed_image,
    build_pose_stamped,
    camera_from_msg,
    ns_from_stamp,
)
from avlogs.io.rawimage import RAW_ENCODINGS, raw_to_image
from avlogs.io.transforms import (
    BODY_TO_OPTICAL_XYZW,
    IDENTITY_XYZW,
    Rigid,
    camera_pose,
    gimbal_rotation,
)
from avlogs.io.writer import FlightWriter
from avlogs.types import CameraModel, FlightKind, FlightMeta, FlightSource, Pose

__all__ = [
    "ACCEPTED_TYPES",
    "BODY_TO_OPTICAL_XYZW",
    "CAMERA_TILT_TOPICS",
    "DEFAULT_TOPICS",
    "NO_TOPIC",
    "RAW_ENCODINGS",
    "TF_STATIC_TOPIC",
    "TF_TOPIC",
    "ImportConfig",
    "ImportReport",
    "body_to_camera",
    "import_log",
    "raw_to_image",
]

#: bebop_autonomy topic names.
DEFAULT_TOPICS: Final = s.BEBOP_TOPICS
#: The Bebop's camera tilt and pan, in the order they are looked for: the state the
#: drone reports (float, then int8 degrees), then the commands sent to the driver.
CAMERA_TILT_TOPICS: Final = (
    "/bebop/states/ardrone3/CameraState/OrientationV2",
    "/bebop/states/ardrone3/CameraState/Orientation",
    "/bebop/camera_control",
)
TF_TOPIC: Final = "/tf"
TF_STATIC_TOPIC: Final = "/tf_static"
#: A topic flag's value that imports nothing for that part.
NO_TOPIC: Final = "none"

_IMAGE = "sensor_msgs/msg/Image"
_COMPRESSED = "sensor_msgs/msg/CompressedImage"
_CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
_ODOM = "nav_msgs/msg/Odometry"
_POSE = "geometry_msgs/msg/PoseStamped"
_POSE_COV = "geometry_msgs/msg/PoseWithCovarianceStamped"
_TRANSFORM = "geometry_msgs/msg/TransformStamped"
_TF = "tf2_msgs/msg/TFMessage"
_TWIST = "geometry_msgs/msg/Twist"
_TWIST_STAMPED = "geometry_msgs/msg/TwistStamped"
_EMPTY = "std_msgs/msg/Empty"
_ORIENTATION_V2 = "bebop_msgs/msg/Ardrone3CameraStateOrientationV2"
_ORIENTATION = "bebop_msgs/msg/Ardrone3CameraStateOrientation"

#: The message types each part of a flight is imported from.
ACCEPTED_TYPES: Final[dict[str, tuple[str, ...]]] = {
    "image": (_IMAGE, _COMPRESSED),
    "camera_info": (_CAMERA_INFO,),
    "pose": (_POSE, _POSE_COV, _TRANSFORM, _ODOM, _TF),
    "cmd": (_TWIST, _TWIST_STAMPED),
    "takeoff": (_EMPTY,),
    "land": (_EMPTY,),
    "camera_tilt": (_ORIENTATION_V2, _ORIENTATION, _TWIST),
}

#: bebop_autonomy clamps ``camera_control`` commands to these (degrees).
_TILT_RANGE_DEG: Final = (-90.0, 17.0)
_PAN_RANGE_DEG: Final = (-35.0, 35.0)


@dataclass(frozen=True, slots=True)
class ImportConfig:
    """What to import and how.

    Topic fields: ``None`` takes the bebop_autonomy topic when present (for the image
    and the camera info, else the one topic of that type); a name must exist with one
    of the types of :data:`ACCEPTED_TYPES`; :data:`NO_TOPIC` imports nothing for it.

    Attributes:
        label: Object class of the flight (``unknown`` if not given).
        flight_id: Id of the new flight (default: the source's file name stem).
        image_topic: ``sensor_msgs/Image`` or ``CompressedImage`` camera frames.
        pose_topic: Body poses: ``nav_msgs/Odometry``, ``geometry_msgs/PoseStamped``,
            ``PoseWithCovarianceStamped``, ``TransformStamped``, or ``tf2_msgs/TFMessage``
            with ``tf_frames`` (default ``/tf`` when ``tf_frames`` is given).
        cmd_topic: ``geometry_msgs/Twist`` (or ``TwistStamped``) velocity commands.
        takeoff_topic: ``std_msgs/Empty`` take-off events.
        land_topic: ``std_msgs/Empty`` landing events.
        camera_info_topic: ``sensor_msgs/CameraInfo`` intrinsics.
        camera_tilt_topic: The Bebop's camera tilt/pan: ``bebop_msgs``
            ``Ardrone3CameraStateOrientation(V2)`` or ``geometry_msgs/Twist`` commands
            (``angular.y`` tilt, ``angular.z`` pan, degrees).
        tf_frames: ``(parent, child)``: poses are the ``tf2_msgs/TFMessage`` transforms
            whose ``header.frame_id`` is ``parent`` and ``child_frame_id`` is ``child``
            (leading ``/`` ignored; no chains).
        intrinsics: A ROS ``camera_calibration`` YAML file (wins over the bag's
            ``CameraInfo``).
        camera_extrinsics: ``(x, y, z, roll, pitch, yaw)``: the camera mount in the
            pose's body frame, metres and radians (``R = Rz(yaw) Ry(pitch) Rx(roll)``);
            wins over ``/tf_static``.
        jpeg_quality: Quality of raw images encoded to JPEG.
        pose_is_camera: The pose topic already gives the camera optical frame (no
            body-to-camera rotation, no extrinsics, no tilt).
    """

    label: str = "unknown"
    flight_id: str | None = None
    image_topic: str | None = None
    pose_topic: str | None = None
    cmd_topic: str | None = None
    takeoff_topic: str | None = None
    land_topic: str | None = None
    camera_info_topic: str | None = None
    camera_tilt_topic: str | None = None
    tf_frames: tuple[str, str] | None = None
    intrinsics: str | os.PathLike[str] | None = None
    camera_extrinsics: tuple[float, float, float, float, float, float] | None = None
    jpeg_quality: int = 95
    pose_is_camera: bool = False

    def __post_init__(self) -> None:
        if not 1 <= self.jpeg_quality <= 100:
            raise LogError(f"jpeg_quality must be in 1..100, got {self.jpeg_quality}.")
        for role in ACCEPTED_TYPES:
            topic = getattr(self, f"{role}_topic")
            if topic is not None and (not topic.strip() or topic != topic.strip()):
                raise LogError(
                    f"{_flag(role)} must be a topic name (or {NO_TOPIC!r}), got {topic!r}."
                )
        if self.tf_frames is not None:
            frames = tuple(self.tf_frames)
            if len(frames) != 2 or not all(f.strip("/").strip() for f in frames):
                raise LogError(f"tf_frames must be two frame ids (PARENT CHILD), got {frames}.")
            if _frame_id(frames[0]) == _frame_id(frames[1]):
                raise LogError(f"tf_frames needs two different frames, got {frames}.")
        if self.camera_extrinsics is not None and (
            len(self.camera_extrinsics) != 6
            or not all(math.isfinite(v) for v in self.camera_extrinsics)
        ):
            raise LogError(
                "camera_extrinsics must be six finite numbers x,y,z,roll,pitch,yaw, got"
                f" {self.camera_extrinsics}."
            )
        if self.pose_is_camera and self.camera_extrinsics is not None:
            raise LogError(
                "--pose-is-camera says the pose already is the camera's optical frame, so"
                " --camera-extrinsics cannot apply; pass one of them."
            )
        tilt = self.camera_tilt_topic
        if self.pose_is_camera and tilt is not None and tilt != NO_TOPIC:
            raise LogError(
                "--pose-is-camera says the pose already is the camera's optical frame, so a"
                " --camera-tilt-topic cannot apply; pass one of them."
            )
        info = self.camera_info_topic
        if self.intrinsics is not None and info is not None and info != NO_TOPIC:
            raise LogError(
                f"--intrinsics and --camera-info-topic {info} both give the camera model;"
                " pass one of them."
            )


@dataclass(frozen=True, slots=True)
class ImportReport:
    """What was imported (per output topic) and what was skipped, with reasons.

    Attributes:
        camera: Where the camera model came from (and whether its intrinsics are known).
        extrinsics: Where the camera mount came from.
    """

    source: Path
    out: Path
    source_format: str
    imported: dict[str, int]
    skipped: tuple[tuple[str, str, int, str], ...] = ()  # topic, type, count, reason
    notes: tuple[str, ...] = field(default_factory=tuple)
    camera: str = ""
    extrinsics: str = ""


def body_to_camera(position_m: tuple[float, float, float], body_xyzw: tuple[float, ...]) -> Pose:
    """Return the camera optical-frame pose of a body pose (x forward, y left, z up),
    with the camera at the body origin looking along body x."""
    x, y, z, w = body_xyzw
    return camera_pose(Pose(position_m, (x, y, z, w)))


def _flag(role: str) -> str:
    return f"--{role.replace('_', '-')}-topic"


def _frame_id(name: str) -> str:
    """A tf frame id without ROS 1's leading slash."""
    return name.strip().lstrip("/")


# -- the input log ------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Conn:
    topic: str
    msgtype: str
    count: int
    handle: Any  # a rosbags Connection, or an MCAP channel id
    definition: tuple[str, str] | None = None  # ("msg" | "idl", text)
    encoding: str = "cdr"


def _source_kind(path: Path) -> str:
    if path.is_dir():
        if not (path / "metadata.yaml").exists():
            raise LogFormatError(
                f"{path} is a folder without metadata.yaml, so not a ROS 2 bag. Pass a"
                " ROS 1 .bag, a ROS 2 bag folder or an .mcap file."
            )
        return "rosbag2"
    if path.suffix == ".bag":
        return "rosbag1"
    if path.suffix == ".mcap":
        return "mcap"
    if path.suffix == ".db3":
        if (path.parent / "metadata.yaml").exists():
            raise LogFormatError(
                f"{path} is one storage file of the ROS 2 bag {path.parent}; pass the bag"
                f" folder: `avlogs import {path.parent} ...`."
            )
        raise LogFormatError(
            f"{path} is a ROS 2 sqlite3 storage file without the metadata.yaml of its bag"
            " folder; pass the bag folder (recreate a lost metadata.yaml with `ros2 bag"
            " reindex FOLDER`)."
        )
    raise LogFormatError(
        f"{path} is not a known log (suffix {path.suffix!r}); expected a ROS 1 .bag,"
        " a ROS 2 bag folder (with metadata.yaml) or an .mcap file."
    )


class _Source:
    """One input log: its connections and a way to iterate decoded messages in time order."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.format = _source_kind(path)
        self.typestore = get_typestore(
            Stores.ROS1_NOETIC if self.format == "rosbag1" else Stores.ROS2_HUMBLE
        )
        self._reader: Any = None
        self._schemas: dict[int, Any] = {}
        try:
            if self.format == "rosbag2":
                self._reader = Reader2(path)
            elif self.format == "rosbag1":
                self._reader = Reader1(path)
        except Exception as err:  # rosbags raises its own errors on a bad metadata.yaml
            raise LogFormatError(
                f"{path} cannot be read as a {self.format} ({type(err).__name__}: {err})."
            ) from err

    def __enter__(self) -> _Source:
        if self._reader is not None:
            try:
                self._reader.open()
            except Exception as err:  # rosbags raises its own ReaderError and OS errors
                raise LogFormatError(
                    f"{self.path} cannot be read as a {self.format} ({type(err).__name__}:"
                    f" {err}). If it was cut short, only its complete parts can be saved."
                ) from err
        return self

    def __exit__(self, *exc: object) -> None:
        if self._reader is not None:
            self._reader.close()

    def connections(self) -> list[_Conn]:
        if self._reader is not None:
            return [
                _Conn(c.topic, c.msgtype, c.msgcount, c, _definition(c))
                for c in self._reader.connections
            ]
        try:
            with open(self.path, "rb") as f:
                summary = make_reader(f).get_summary()
        except (McapError, ValueError, EOFError) as err:
            raise LogFormatError(
                f"{self.path} is not a readable MCAP file ({type(err).__name__}: {err}); if it"
                f" was cut short, run `avlogs recover {self.path} --out FIXED.mcap` first."
            ) from err
        if summary is None:
            raise LogFormatError(f"{self.path} has no summary; run `avlogs recover` on it first.")
        stats = summary.statistics.channel_message_counts if summary.statistics else {}
        out = []
        for cid, ch in summary.channels.items():
            schema = summary.schemas.get(ch.schema_id)
            if schema is None:
                continue
            kind = {"ros2msg": "msg", "ros2idl": "idl"}.get(schema.encoding)
            text = schema.data.decode("utf-8", "replace") if kind else ""
            definition = (kind, text) if kind and text else None
            out.append(
                _Conn(
                    ch.topic, schema.name, stats.get(cid, 0), cid, definition, ch.message_encoding
                )
            )
        return out

    def messages(self, conns: Iterable[_Conn]) -> Generator[tuple[_Conn, int, Any], None, None]:
        """Yield (connection, log time ns, decoded message) for ``conns``, in time order."""
        chosen = list(conns)
        if not chosen:
            return
        # rosbags connections and MCAP channels are both known by their integer id.
        by_handle = {c.handle.id if self._reader is not None else c.handle: c for c in chosen}
        try:
            if self._reader is not None:
                handles = [c.handle for c in chosen]
                for conn, t, raw in self._reader.messages(connections=handles):
                    c = by_handle[conn.id]
                    yield c, int(t), self._decode(raw, c)
                return
            with open(self.path, "rb") as f:
                topics = sorted({c.topic for c in chosen})
                for _, channel, message in make_reader(f).iter_messages(topics=topics):
                    found = by_handle.get(channel.id)
                    if found is not None:
                        yield found, int(message.log_time), self._decode(message.data, found)
        except AvlogsError:
            raise
        except Exception as err:  # rosbags/mcap raise many types on damaged files
            raise LogFormatError(
                f"{self.path} is damaged: reading its messages failed ({type(err).__name__}:"
                f" {err}). If it was cut short, only its complete parts can be saved."
            ) from err

    def first(self, conns: list[_Conn]) -> tuple[_Conn, int, Any] | None:
        """The first message of ``conns``, or None."""
        messages = self.messages(conns)
        try:
            return next(messages, None)
        finally:
            messages.close()

    def _register(self, c: _Conn) -> None:
        """Add ``c``'s type (and what it uses) to the typestore from the log's definition."""
        if c.definition is None:
            raise LogFormatError(
                f"Topic {c.topic!r} in {self.path} has type {c.msgtype!r}, which the standard"
                " typestore does not know, and the log carries no definition of it."
            )
        kind, text = c.definition
        try:
            types = (
                get_types_from_msg(text, c.msgtype) if kind == "msg" else get_types_from_idl(text)
            )
            known = self.typestore.fielddefs
            self.typestore.register({k: v for k, v in types.items() if k not in known})
        except Exception as err:  # rosbags' TypesysError on definitions it cannot parse
            raise LogFormatError(
                f"The definition of {c.msgtype!r} (topic {c.topic!r}) in {self.path} cannot be"
                f" parsed ({type(err).__name__}: {str(err).strip()[:200]})."
            ) from err

    def _decode(self, raw: bytes, c: _Conn) -> Any:
        if c.encoding != "cdr" and self.format == "mcap":
            raise LogFormatError(
                f"Topic {c.topic!r} in {self.path} has message encoding {c.encoding!r};"
                " only cdr (ROS 2) MCAP files can be imported."
            )
        if c.msgtype not in self.typestore.types:
            self._register(c)
        try:
            if self.format == "rosbag1":
                return self.typestore.deserialize_ros1(raw, c.msgtype)
            return self.typestore.deserialize_cdr(raw, c.msgtype)
        except Exception as err:  # rosbags raises plain exceptions on bad payloads
            raise LogFormatError(
                f"A {c.msgtype} message on {c.topic!r} in {self.path} cannot be decoded"
                f" ({type(err).__name__}: {err})."
            ) from err


def _definition(conn: Any) -> tuple[str, str] | None:
    msgdef = getattr(conn, "msgdef", None)
    data = getattr(msgdef, "data", None)
    fmt = getattr(getattr(msgdef, "format", None), "name", "")
    if not data or fmt not in ("MSG", "IDL"):
        return None
    return (fmt.lower(), str(data))


# -- choosing the topics ------------------------------------------------------------------


@dataclass(slots=True)
class _Plan:
    """Which connections give which part of the flight, and why others are skipped."""

    src: Path
    by_topic: dict[str, list[_Conn]]
    roles: dict[str, str] = field(default_factory=dict)  # topic -> role
    skipped: dict[str, str] = field(default_factory=dict)  # topic -> reason
    aux: set[str] = field(default_factory=set)  # read, though no part (/tf_static)
    notes: list[str] = field(default_factory=list)

    def conns(self, role: str) -> list[_Conn]:
        return [c for t, r in self.roles.items() if r == role for c in self.by_topic[t]]

    def topic(self, role: str) -> str | None:
        return next((t for t, r in self.roles.items() if r == role), None)

    def type_of(self, topic: str) -> str:
        return self.by_topic[topic][0].msgtype

    def take(self, role: str, topic: str) -> None:
        other = self.roles.get(topic)
        if other is not None:
            raise LogError(
                f"Topic {topic!r} in {self.src} is given both as {_flag(other)} and"
                f" {_flag(role)}; one topic gives one part of a flight."
            )
        self.roles[topic] = role
        self.skipped.pop(topic, None)


def _types_of(conns: list[_Conn]) -> set[str]:
    return {c.msgtype for c in conns}


def _choose(
    plan: _Plan, role: str, explicit: str | None, defaults: tuple[str, ...], auto: bool
) -> None:
    """Give ``role`` its topic: the flag's, else a default present, else (``auto``) the
    one topic of the role's types."""
    types = ACCEPTED_TYPES[role]
    flag = _flag(role)
    if explicit == NO_TOPIC:
        return
    if explicit is not None:
        conns = plan.by_topic.get(explicit)
        if conns is None:
            raise TopicNotFoundError(
                f"{flag} {explicit} is not a topic of {plan.src}; it has {sorted(plan.by_topic)}."
                f" Check the name, or leave {flag} out."
            )
        bad = sorted(_types_of(conns) - set(types))
        if bad:
            raise LogFormatError(
                f"{flag} {explicit} in {plan.src} has type {bad[0]!r}; {flag} takes {list(types)}."
            )
        plan.take(role, explicit)
        return
    for name in defaults:
        conns = plan.by_topic.get(name)
        if conns is None or name in plan.roles:
            continue
        bad = sorted(_types_of(conns) - set(types))
        if bad:
            plan.skipped[name] = f"type not one of {list(types)} ({flag})"
            continue
        plan.take(role, name)
        return
    if not auto:
        return
    candidates = sorted(
        t
        for t, conns in plan.by_topic.items()
        if t not in plan.roles and _types_of(conns) <= set(types)
    )
    if len(candidates) > 1:
        raise LogError(
            f"{plan.src} has several topics of {list(types)}: {candidates}; pass {flag} to"
            f" choose one (or {flag} {NO_TOPIC})."
        )
    if candidates:
        plan.take(role, candidates[0])
        part = flag.removeprefix("--").removesuffix("-topic")
        plan.notes.append(f"{part}: {candidates[0]} (the only topic of its type)")


def _pose_chosen(plan: _Plan) -> bool:
    """Whether the flight gets poses (a camera tilt applies to them only)."""
    return plan.topic("pose") is not None


def _camera_info_defaults(image_topic: str | None) -> tuple[str, ...]:
    """``<namespace>/camera_info`` of the image topic (the ROS camera convention), then
    the driver's."""
    out = []
    if image_topic:
        base = image_topic.removesuffix("/compressed")
        out.append(base.rsplit("/", 1)[0] + "/camera_info")
    out.append(str(DEFAULT_TOPICS["camera_info"]))
    return tuple(dict.fromkeys(out))


def _plan(config: ImportConfig, conns: list[_Conn], src: Path) -> _Plan:
    by_topic: dict[str, list[_Conn]] = {}
    for c in conns:
        by_topic.setdefault(c.topic, []).append(c)
    plan = _Plan(src, by_topic)
    explicit = {role: getattr(config, f"{role}_topic") for role in ACCEPTED_TYPES}
    if config.tf_frames is not None and explicit["pose"] is None:
        explicit["pose"] = TF_TOPIC
        if TF_TOPIC not in by_topic:
            raise TopicNotFoundError(
                f"--tf-frames takes poses from {TF_TOPIC}, which is not a topic of {src}; it"
                f" has {sorted(by_topic)}. Pass --pose-topic with the tf2_msgs/TFMessage topic."
            )
    # Named topics first, so a default never takes a topic a flag names.
    for role, topic in explicit.items():
        if topic is not None:
            _choose(plan, role, topic, (), auto=False)
    pose = plan.topic("pose")
    if pose is not None:
        is_tf = plan.type_of(pose) == _TF
        if is_tf and config.tf_frames is None:
            raise LogFormatError(
                f"--pose-topic {pose} in {src} is a {_TF}; pass --tf-frames PARENT CHILD to"
                " take the poses of one transform from it."
            )
        if config.tf_frames is not None and not is_tf:
            raise LogFormatError(
                f"--tf-frames picks transforms of a {_TF} topic, but --pose-topic {pose} is"
                f" a {plan.type_of(pose)}; leave --tf-frames out, or pass a TFMessage topic."
            )
    defaults: dict[str, tuple[str, ...]] = {
        "image": tuple(DEFAULT_TOPICS["image"]),
        "pose": (str(DEFAULT_TOPICS["pose"]),),
        "cmd": (str(DEFAULT_TOPICS["cmd"]),),
        "takeoff": (str(DEFAULT_TOPICS["takeoff"]),),
        "land": (str(DEFAULT_TOPICS["land"]),),
        "camera_tilt": CAMERA_TILT_TOPICS,
    }
    for role in ("image", "pose", "cmd", "takeoff", "land"):
        if explicit[role] is None:
            _choose(plan, role, None, defaults[role], auto=role == "image")
    if explicit["camera_info"] is None and config.intrinsics is None:
        _choose(plan, "camera_info", None, _camera_info_defaults(plan.topic("image")), auto=True)
    if config.intrinsics is not None:
        for topic, conns in by_topic.items():
            if topic not in plan.roles and _types_of(conns) == {_CAMERA_INFO}:
                plan.skipped[topic] = "CameraInfo not used: --intrinsics gives the camera"
    if explicit["camera_tilt"] is None and not config.pose_is_camera and _pose_chosen(plan):
        _choose(plan, "camera_tilt", None, defaults["camera_tilt"], auto=False)
    return plan


# -- images -------------------------------------------------------------------------------


def _compressed_format(data: bytes, msg: Any, where: str) -> str:
    if data[:3] == b"\xff\xd8\xff":
        return s.IMAGE_FORMAT_JPEG
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return s.IMAGE_FORMAT_PNG
    raise LogFormatError(
        f"{where} (format {str(msg.format)!r}, {len(data)} bytes, starting {data[:4]!r}) is"
        " neither JPEG nor PNG; the importer passes JPEG and PNG frames through."
    )


def _frame_size(c: _Conn, msg: Any, src: Path) -> tuple[int, int]:
    """(width, height) of a frame message."""
    where = f"The first frame on {c.topic!r} in {src}"
    if c.msgtype == _IMAGE:
        raw_to_image(msg, where)  # refuses what cannot be converted
        return (int(msg.width), int(msg.height))
    data = np.asarray(msg.data, dtype=np.uint8).reshape(-1)
    _compressed_format(data.tobytes(), msg, where)
    image = cv2.imdecode(data, cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise LogFormatError(f"{where} ({data.size} bytes) cannot be decoded.")
    h, w = image.shape[:2]
    return (int(w), int(h))


# -- the camera model ---------------------------------------------------------------------


def _camera(
    config: ImportConfig, plan: _Plan, log: _Source, size: tuple[int, int] | None
) -> tuple[CameraModel, str]:
    """The flight's camera model and where it came from."""
    src = plan.src
    info_topic = plan.topic("camera_info")
    if config.intrinsics is not None:
        camera = load_camera_yaml(config.intrinsics)
        origin = f"intrinsics file {Path(config.intrinsics).name}"
    elif info_topic is not None:
        first = log.first(plan.conns("camera_info"))
        if first is None:
            camera = CameraModel.unknown(*size) if size else CameraModel.unknown()
            origin = f"unknown intrinsics ({info_topic} has no messages)"
        else:
            camera = camera_from_msg(first[2], f"The first CameraInfo on {info_topic!r} in {src}")
            origin = f"CameraInfo on {info_topic}"
            if not camera.intrinsics_known:
                origin = (
                    f"unknown intrinsics (the CameraInfo on {info_topic} is uncalibrated, K = 0)"
                )
    elif size is not None:
        camera = CameraModel.unknown(*size)
        origin = "unknown intrinsics (no CameraInfo, no --intrinsics); size from the frames"
    else:
        camera = CameraModel.unknown()
        origin = "none (no camera frames, no CameraInfo)"
    if size is not None and camera.size_known and (camera.width_px, camera.height_px) != size:
        what = (
            "--intrinsics" if config.intrinsics is not None else f"the CameraInfo on {info_topic}"
        )
        raise LogFormatError(
            f"The camera model from {what} is {camera.width_px}x{camera.height_px}, but the"
            f" frames on {plan.topic('image')} in {src} are {size[0]}x{size[1]}; it is another"
            " camera's (or another resolution's). Pass --intrinsics with a calibration made at"
            f" {size[0]}x{size[1]}, or --camera-info-topic {NO_TOPIC} to record unknown intrinsics."
        )
    return camera, origin


# -- the camera mount ---------------------------------------------------------------------


def _child_frame(config: ImportConfig, plan: _Plan, log: _Source) -> str | None:
    """The pose's child (body) frame id, when its type names one."""
    if config.tf_frames is not None:
        return _frame_id(config.tf_frames[1])
    conns = plan.conns("pose")
    if not conns or conns[0].msgtype not in (_ODOM, _TRANSFORM):
        return None
    first = log.first(conns)
    return _frame_id(str(first[2].child_frame_id)) if first else None


def _static_lookup(edges: dict[tuple[str, str], Rigid], start: str, goal: str) -> Rigid | None:
    """``T_start_goal`` through the tree of static transforms (breadth first)."""
    graph: dict[str, list[tuple[str, Rigid]]] = {}
    for (parent, child), t in edges.items():
        graph.setdefault(parent, []).append((child, t))
        graph.setdefault(child, []).append((parent, t.inverse()))
    seen = {start: Rigid()}
    queue = deque([start])
    while queue:
        frame = queue.popleft()
        if frame == goal:
            return seen[frame]
        for nxt, t in graph.get(frame, []):
            if nxt not in seen:
                seen[nxt] = seen[frame].compose(t)
                queue.append(nxt)
    return None


def _rigid_of(transform: Any) -> Rigid:
    tr, q = transform.translation, transform.rotation
    return Rigid(
        (float(tr.x), float(tr.y), float(tr.z)),
        (float(q.x), float(q.y), float(q.z), float(q.w)),
    )


def _mount(
    config: ImportConfig, plan: _Plan, log: _Source, camera_frame: str | None
) -> tuple[Rigid, str]:
    """``T_body_mount`` and where it came from."""
    if config.pose_is_camera:
        return Rigid(), "none (--pose-is-camera: the pose is the camera's optical frame)"
    if config.camera_extrinsics is not None:
        return Rigid.from_xyz_rpy(*config.camera_extrinsics), "--camera-extrinsics"
    default = "none (the camera at the body origin, looking along body x)"
    statics = [c for c in plan.by_topic.get(TF_STATIC_TOPIC, []) if c.msgtype == _TF]
    if not statics or plan.topic("pose") is None:
        return Rigid(), default
    child = _child_frame(config, plan, log)
    if child is None or not camera_frame:
        why = "the pose has no child frame" if child is None else "the frames have no frame_id"
        plan.skipped[TF_STATIC_TOPIC] = f"not used for the camera mount: {why}"
        return Rigid(), default
    edges: dict[tuple[str, str], Rigid] = {}
    for _, _, msg in log.messages(statics):
        for tf in msg.transforms:
            edges[(_frame_id(str(tf.header.frame_id)), _frame_id(str(tf.child_frame_id)))] = (
                _rigid_of(tf.transform)
            )
    found = _static_lookup(edges, child, camera_frame)
    if found is None:
        plan.skipped[TF_STATIC_TOPIC] = (
            f"no static transforms from {child} to the camera frame {camera_frame}"
        )
        return Rigid(), default
    plan.aux.add(TF_STATIC_TOPIC)
    # The image's frame is an optical frame (ROS: x right, y down, z forward).
    optical_in_mount = Rigid(rotation_xyzw=BODY_TO_OPTICAL_XYZW).inverse()
    return found.compose(optical_in_mount), f"{TF_STATIC_TOPIC} {child} -> {camera_frame}"


def _gimbal_of(c: _Conn, msg: Any) -> tuple[float, float]:
    """(tilt, pan) in degrees of a camera-tilt message."""
    if c.msgtype == _TWIST:
        lo, hi = _TILT_RANGE_DEG
        plo, phi = _PAN_RANGE_DEG
        tilt, pan = float(msg.angular.y), float(msg.angular.z)
        return (min(max(tilt, lo), hi), min(max(pan, plo), phi))
    return (float(msg.tilt), float(msg.pan))


# -- the import ---------------------------------------------------------------------------


def _xyzw(q: Any, where: str) -> tuple[float, float, float, float]:
    v = (float(q.x), float(q.y), float(q.z), float(q.w))
    n = math.sqrt(sum(x * x for x in v))
    if not math.isfinite(n) or n < 1e-9:
        raise LogFormatError(f"{where} has orientation {v}, not a rotation quaternion.")
    return (v[0] / n, v[1] / n, v[2] / n, v[3] / n)


def _xyz(p: Any, where: str) -> tuple[float, float, float]:
    v = (float(p.x), float(p.y), float(p.z))
    if not all(math.isfinite(x) for x in v):
        raise LogFormatError(f"{where} has position {v}, which is not finite.")
    return v


class _Writer:
    """Turns decoded input messages into the flight's messages (one pass, log-time order)."""

    def __init__(
        self, w: FlightWriter, config: ImportConfig, plan: _Plan, camera: CameraModel, mount: Rigid
    ) -> None:
        self.w, self.config, self.plan = w, config, plan
        self.camera, self.mount = camera, mount
        self.gimbal = IDENTITY_XYZW
        self.counts: Counter[str] = Counter()
        self.tilts: list[float] = []
        self.tf_pairs: Counter[tuple[str, str]] = Counter()
        self.frames = 0

    def add(self, c: _Conn, t: int, msg: Any) -> None:
        role = self.plan.roles[c.topic]
        where = f"A {c.msgtype} message on {c.topic!r} at log time {t} ns"
        if role == "image":
            self._frame(c, t, msg, where)
        elif role == "pose":
            self._pose(c, t, msg, where)
        elif role == "cmd":
            tw = msg.twist if c.msgtype == _TWIST_STAMPED else msg
            lin = (float(tw.linear.x), float(tw.linear.y), float(tw.linear.z))
            ang = (float(tw.angular.x), float(tw.angular.y), float(tw.angular.z))
            self.w.add_cmd_vel(t, lin, ang)
            self.counts[s.TOPIC_CMD_VEL] += 1
        elif role in ("takeoff", "land"):
            topic = s.TOPIC_TAKEOFF if role == "takeoff" else s.TOPIC_LAND
            self.w.add_event(topic, t)
            self.counts[topic] += 1
        elif role == "camera_tilt":
            tilt, pan = _gimbal_of(c, msg)
            if not (math.isfinite(tilt) and math.isfinite(pan)):
                raise LogFormatError(f"{where} has tilt {tilt}, pan {pan}, not finite degrees.")
            self.gimbal = gimbal_rotation(tilt, pan)
            self.tilts.append(tilt)

    def _frame(self, c: _Conn, t: int, msg: Any, where: str) -> None:
        stamp = ns_from_stamp(msg.header.stamp) or t
        if c.msgtype == _IMAGE:
            size = (int(msg.width), int(msg.height))
            cam = self.camera
            if cam.size_known and size != (cam.width_px, cam.height_px):
                raise LogFormatError(
                    f"{where} is {size[0]}x{size[1]}, but the flight's frames are"
                    f" {cam.width_px}x{cam.height_px}; a flight has one camera size."
                )
            data = encode_jpeg(raw_to_image(msg, where), self.config.jpeg_quality)
            fmt = s.IMAGE_FORMAT_JPEG
        else:
            data = np.asarray(msg.data, dtype=np.uint8).tobytes()
            fmt = _compressed_format(data, msg, where)
        if self.frames == 0 and self.camera.intrinsics_known:
            info = build_camera_info(stamp, self.camera)
            self.w.add_message(s.TOPIC_CAMERA_INFO, s.TYPE_CAMERA_INFO, info, t)
            self.counts[s.TOPIC_CAMERA_INFO] += 1
        image = build_compressed_image(stamp, data, fmt)
        self.w.add_message(s.TOPIC_IMAGE, s.TYPE_COMPRESSED_IMAGE, image, t)
        self.frames += 1
        self.counts[s.TOPIC_IMAGE] += 1

    def _pose(self, c: _Conn, t: int, msg: Any, where: str) -> None:
        if c.msgtype == _TF:
            assert self.config.tf_frames is not None  # internal: checked in _plan
            parent, child = (_frame_id(f) for f in self.config.tf_frames)
            for tf in msg.transforms:
                pair = (_frame_id(str(tf.header.frame_id)), _frame_id(str(tf.child_frame_id)))
                self.tf_pairs[pair] += 1
                if pair == (parent, child):
                    stamp = ns_from_stamp(tf.header.stamp) or t
                    tr = tf.transform
                    self._write_pose(
                        stamp, t, _xyz(tr.translation, where), _xyzw(tr.rotation, where)
                    )
            return
        stamp = ns_from_stamp(msg.header.stamp) or t
        if c.msgtype == _TRANSFORM:
            pos, rot = msg.transform.translation, msg.transform.rotation
        else:  # Odometry and PoseWithCovarianceStamped: .pose.pose; PoseStamped: .pose
            p = msg.pose if c.msgtype == _POSE else msg.pose.pose
            pos, rot = p.position, p.orientation
        self._write_pose(stamp, t, _xyz(pos, where), _xyzw(rot, where))

    def _write_pose(
        self,
        stamp: int,
        t: int,
        position: tuple[float, float, float],
        xyzw: tuple[float, float, float, float],
    ) -> None:
        body = Pose(position, xyzw)
        pose = body if self.config.pose_is_camera else camera_pose(body, self.mount, self.gimbal)
        self.w.add_message(s.TOPIC_POSE, s.TYPE_POSE_STAMPED, build_pose_stamped(stamp, pose), t)
        self.counts[s.TOPIC_POSE] += 1

    def finish(self, src: Path) -> None:
        """Refuse a TF pose topic in which no transform had the asked frames."""
        frames = self.config.tf_frames
        if frames is not None and self.counts[s.TOPIC_POSE] == 0:
            topic = self.plan.topic("pose")
            seen = [f"{p} -> {c}" for (p, c), _ in self.tf_pairs.most_common(20)]
            raise LogFormatError(
                f"No transform on {topic} in {src} has header.frame_id {frames[0]!r} and"
                f" child_frame_id {frames[1]!r} (no chains are followed); it has {seen}. Pass"
                " --tf-frames with one of those pairs."
            )


def import_log(
    source: str | os.PathLike[str], out: str | os.PathLike[str], config: ImportConfig
) -> ImportReport:
    """Convert a ROS bag or MCAP log into an avlogs flight log (kind ``free-flight``).

    Raises:
        LogError: The source does not exist; a topic given to two flags; several topics
            of the image or CameraInfo types and no flag to choose; conflicting options.
        TopicNotFoundError: A topic named by a flag is not in the log.
        LogFormatError: Unknown or unreadable input; a named topic of the wrong type; an
            unsupported image encoding; a camera model of another size than the frames;
            a bad intrinsics file; no transform with the ``tf_frames``.
    """
    src = Path(source)
    if not src.exists():
        raise LogError(f"{src} does not exist. Check the path.")
    with _Source(src) as log:
        conns = log.connections()
        plan = _plan(config, conns, src)
        image = log.first(plan.conns("image"))
        size = _frame_size(image[0], image[2], src) if image is not None else None
        camera, camera_origin = _camera(config, plan, log, size)
        camera_frame = _frame_id(str(image[2].header.frame_id)) if image is not None else None
        mount, mount_origin = _mount(config, plan, log, camera_frame)
        tilt_topic = plan.topic("camera_tilt")
        extra = {
            "source_file": src.name,
            "source_format": log.format,
            "camera_source": camera_origin,
            "camera_mount": json.dumps(
                {"xyz_rpy": list(mount.xyz_rpy()), "source": mount_origin}, sort_keys=True
            ),
        }
        if tilt_topic is not None:
            extra["camera_tilt_topic"] = tilt_topic
        meta = FlightMeta(
            flight_id=config.flight_id or _default_id(src),
            label=config.label,
            kind=FlightKind.FREE_FLIGHT,
            source=FlightSource.IMPORT,
            camera=camera,
            generator="avlogs import",
            generator_version=__version__,
            extra=extra,
        )
        used = [c for c in conns if c.topic in plan.roles and plan.roles[c.topic] != "camera_info"]
        with FlightWriter(out, meta) as w:
            writer = _Writer(w, config, plan, camera, mount)
            for c, t, msg in log.messages(used):
                writer.add(c, t, msg)
            writer.finish(src)
    notes = _notes(plan, writer, camera_origin, mount_origin)
    skipped = tuple(
        (c.topic, c.msgtype, c.count, plan.skipped.get(c.topic, "not an imported topic"))
        for c in conns
        if c.topic not in plan.roles and c.topic not in plan.aux
    )
    return ImportReport(
        source=src,
        out=Path(out),
        source_format=log.format,
        imported=dict(sorted(writer.counts.items())),
        skipped=skipped,
        notes=tuple(notes),
        camera=camera_origin,
        extrinsics=mount_origin,
    )


def _default_id(src: Path) -> str:
    """The source's name without its suffix (``.`` becomes ``-``), symlinks kept."""
    return (Path(os.path.abspath(src)).stem or "imported").replace(".", "-")


def _notes(plan: _Plan, writer: _Writer, camera_origin: str, mount_origin: str) -> list[str]:
    notes = [*plan.notes]
    notes.append(f"camera: {camera_origin}")
    if plan.topic("pose") is not None:
        notes.append(f"camera mount: {mount_origin}")
    if writer.frames == 0:
        notes.append("no camera frames: the flight cannot be used for training or replay")
    if writer.counts[s.TOPIC_POSE] == 0:
        pose = plan.topic("pose")
        why = (
            f"{pose} has none"
            if pose
            else f"no pose topic ({DEFAULT_TOPICS['pose']} absent; pass --pose-topic)"
        )
        notes.append(f"no poses: {why}")
    tilt = plan.topic("camera_tilt")
    if tilt is not None:
        if writer.tilts:
            lo, hi = min(writer.tilts), max(writer.tilts)
            notes.append(
                f"camera tilt from {tilt}: {len(writer.tilts)} messages, {lo:g}..{hi:g} deg"
            )
        else:
            notes.append(f"camera tilt: {tilt} has no messages (tilt 0)")
    return notes
