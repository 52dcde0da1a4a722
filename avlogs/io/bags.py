"""Import real flights: ROS 1 bags, ROS 2 bag folders (sqlite3 or mcap) and bare MCAP.

Defaults follow the bebop_autonomy driver: camera ``/bebop/image_raw``
(``sensor_msgs/Image``, raw, encoded to JPEG here) or ``/bebop/image_raw/compressed``,
odometry ``/bebop/odom`` (``nav_msgs/Odometry``, turned into the camera's pose),
``/bebop/cmd_vel``, ``/bebop/takeoff``, ``/bebop/land`` and ``/bebop/camera_info``.

ROS 1 bags are read with rosbags' low-level ``rosbag1.Reader`` and only the connections
we use are decoded, with the standard typestore. rosbags' ``AnyReader`` would refuse
the whole bag: it parses every connection's message definition, and Bebop's own
``bebop_msgs`` (the ``/bebop/states/...`` topics) declare lowercase constants
(``uint8 state_landed=0``) it rejects. Every connection not imported is listed in the
report with the reason.

The camera pose: the driver's odometry is the body pose (x forward, y left, z up) in the
``odom`` frame; the front camera looks along the body x axis, so its optical frame
(x right, y down, z forward) is the body frame rotated by the fixed quaternion
:data:`BODY_TO_OPTICAL_XYZW`. The camera's lever arm and tilt are ignored (a few cm;
the Bebop's virtual camera tilt is 0 unless commanded).
"""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import cv2
import numpy as np
from mcap.exceptions import McapError
from mcap.reader import make_reader
from rosbags.rosbag1 import Reader as Reader1
from rosbags.rosbag2 import Reader as Reader2
from rosbags.typesys import Stores, get_typestore

from avlogs.errors import LogError, LogFormatError, TopicNotFoundError
from avlogs.io import schema as s
from avlogs.io.images import encode_jpeg
from avlogs.io.messages import build_pose_stamped, camera_from_msg, ns_from_stamp
from avlogs.io.writer import FlightWriter
from avlogs.types import BEBOP2_CAMERA, FlightKind, FlightMeta, FlightSource, Pose

__all__ = [
    "BODY_TO_OPTICAL_XYZW",
    "DEFAULT_TOPICS",
    "ImportConfig",
    "ImportReport",
    "body_to_camera",
    "import_log",
]

#: Rotation of the camera optical frame in the body frame (optical z = body x).
BODY_TO_OPTICAL_XYZW: Final = (-0.5, 0.5, -0.5, 0.5)

#: bebop_autonomy topic names.
DEFAULT_TOPICS: Final = s.BEBOP_TOPICS

_IMAGE = "sensor_msgs/msg/Image"
_COMPRESSED = "sensor_msgs/msg/CompressedImage"
_ODOM = "nav_msgs/msg/Odometry"
_POSE = "geometry_msgs/msg/PoseStamped"
_TWIST = "geometry_msgs/msg/Twist"
_TWIST_STAMPED = "geometry_msgs/msg/TwistStamped"
_EMPTY = "std_msgs/msg/Empty"
_CAMERA_INFO = "sensor_msgs/msg/CameraInfo"


@dataclass(frozen=True, slots=True)
class ImportConfig:
    """What to import and how.

    Attributes:
        label: Object class of the flight (``unknown`` if not given).
        flight_id: Id of the new flight (default: the source's file name stem).
        image_topic: Camera topic (default: the first bebop_autonomy topic present).
        pose_topic: ``nav_msgs/Odometry`` or ``geometry_msgs/PoseStamped`` topic.
        cmd_topic: ``geometry_msgs/Twist`` velocity commands.
        jpeg_quality: Quality of raw images encoded to JPEG.
        pose_is_camera: The pose topic already gives the camera optical frame (no
            body-to-camera rotation).
    """

    label: str = "unknown"
    flight_id: str | None = None
    image_topic: str | None = None
    pose_topic: str = str(DEFAULT_TOPICS["pose"])
    cmd_topic: str = str(DEFAULT_TOPICS["cmd"])
    takeoff_topic: str = str(DEFAULT_TOPICS["takeoff"])
    land_topic: str = str(DEFAULT_TOPICS["land"])
    camera_info_topic: str = str(DEFAULT_TOPICS["camera_info"])
    jpeg_quality: int = 95
    pose_is_camera: bool = False

    def __post_init__(self) -> None:
        if not 1 <= self.jpeg_quality <= 100:
            raise LogError(f"jpeg_quality must be in 1..100, got {self.jpeg_quality}.")


@dataclass(frozen=True, slots=True)
class ImportReport:
    """What was imported (per output topic) and what was skipped, with reasons."""

    source: Path
    out: Path
    source_format: str
    imported: dict[str, int]
    skipped: tuple[tuple[str, str, int, str], ...] = ()  # topic, type, count, reason
    notes: tuple[str, ...] = field(default_factory=tuple)


@dataclass(frozen=True, slots=True)
class _Conn:
    topic: str
    msgtype: str
    count: int
    handle: Any


def _quat_mul(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def body_to_camera(position_m: tuple[float, float, float], body_xyzw: tuple[float, ...]) -> Pose:
    """Return the camera optical-frame pose of a body pose (x forward, y left, z up)."""
    q = _quat_mul(body_xyzw, BODY_TO_OPTICAL_XYZW)
    n = float(np.linalg.norm(q)) or 1.0
    return Pose(position_m, (q[0] / n, q[1] / n, q[2] / n, q[3] / n))


class _Source:
    """One input log: its connections and a way to iterate decoded messages in time order."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._stack: Any = None
        if path.is_dir():
            if not (path / "metadata.yaml").exists():
                raise LogFormatError(
                    f"{path} is a folder without metadata.yaml, so not a ROS 2 bag. Pass a"
                    " ROS 1 .bag, a ROS 2 bag folder or an .mcap file."
                )
            self.format = "rosbag2"
            self.typestore = get_typestore(Stores.ROS2_HUMBLE)
            self._reader: Any = Reader2(path)
        elif path.suffix == ".bag":
            self.format = "rosbag1"
            self.typestore = get_typestore(Stores.ROS1_NOETIC)
            self._reader = Reader1(path)
        elif path.suffix == ".mcap":
            self.format = "mcap"
            self.typestore = get_typestore(Stores.ROS2_HUMBLE)
            self._reader = None
        else:
            raise LogFormatError(
                f"{path} is not a known log (suffix {path.suffix!r}); expected a ROS 1 .bag,"
                " a ROS 2 bag folder (with metadata.yaml) or an .mcap file."
            )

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
            counts: Counter[str] = Counter()
            out = []
            for c in self._reader.connections:
                counts[c.topic] += c.msgcount
                out.append(_Conn(c.topic, c.msgtype, c.msgcount, c))
            return out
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
        return [
            _Conn(ch.topic, summary.schemas[ch.schema_id].name, stats.get(cid, 0), cid)
            for cid, ch in summary.channels.items()
            if ch.schema_id in summary.schemas
        ]

    def messages(self, conns: list[_Conn]) -> Iterator[tuple[_Conn, int, Any]]:
        """Yield (connection, log time ns, decoded message) for ``conns``, in time order."""
        # rosbags connections and MCAP channels are both known by their integer id.
        by_handle = {c.handle.id if self._reader is not None else c.handle: c for c in conns}
        try:
            if self._reader is not None:
                handles = [c.handle for c in conns]
                for conn, t, raw in self._reader.messages(connections=handles):
                    c = by_handle[conn.id]
                    yield c, int(t), self._decode(raw, c.msgtype)
                return
            with open(self.path, "rb") as f:
                for _, channel, message in make_reader(f).iter_messages():
                    found = by_handle.get(channel.id)
                    if found is not None:
                        yield (
                            found,
                            int(message.log_time),
                            self._decode(message.data, found.msgtype),
                        )
        except LogError:
            raise
        except Exception as err:  # rosbags/mcap raise many types on damaged files
            raise LogFormatError(
                f"{self.path} is damaged: reading its messages failed ({type(err).__name__}:"
                f" {err}). If it was cut short, only its complete parts can be saved."
            ) from err

    def _decode(self, raw: bytes, msgtype: str) -> Any:
        try:
            if self.format == "rosbag1":
                return self.typestore.deserialize_ros1(raw, msgtype)
            return self.typestore.deserialize_cdr(raw, msgtype)
        except Exception as err:  # rosbags raises plain exceptions on bad payloads
            raise LogFormatError(
                f"A {msgtype} message in {self.path} cannot be decoded ({type(err).__name__}:"
                f" {err})."
            ) from err


def _raw_to_bgr(msg: Any) -> np.ndarray:
    enc = str(msg.encoding).lower()
    h, w = int(msg.height), int(msg.width)
    data = np.asarray(msg.data, dtype=np.uint8)
    channels = {"rgb8": 3, "bgr8": 3, "mono8": 1, "rgba8": 4, "bgra8": 4}
    if enc not in channels:
        raise LogFormatError(
            f"Raw image encoding {msg.encoding!r} is not supported; expected one of"
            f" {sorted(channels)} (the Bebop driver publishes rgb8)."
        )
    c = channels[enc]
    step = int(msg.step) or w * c
    img = data.reshape(h, step)[:, : w * c].reshape(h, w, c)
    conv = {"rgb8": cv2.COLOR_RGB2BGR, "rgba8": cv2.COLOR_RGBA2BGR, "bgra8": cv2.COLOR_BGRA2BGR}
    if enc in conv:
        return np.asarray(cv2.cvtColor(img, conv[enc]))
    return img if c == 3 else img[:, :, 0]


def import_log(
    source: str | os.PathLike[str], out: str | os.PathLike[str], config: ImportConfig
) -> ImportReport:
    """Convert a ROS bag or MCAP log into an avlogs flight log (kind ``free-flight``).

    Raises:
        LogFormatError: Unknown or unreadable input, an unsupported image encoding.
        TopicNotFoundError: No camera topic (the message lists the topics there are).
    """
    src = Path(source)
    if not src.exists():
        raise LogError(f"{src} does not exist. Check the path.")
    with _Source(src) as log:
        conns = log.connections()
        by_topic = {c.topic: c for c in conns}
        topics = sorted(by_topic)
        image = _pick_image(config, by_topic, topics, src)
        wanted: dict[str, set[str]] = {
            image.topic: {_IMAGE, _COMPRESSED},
            config.pose_topic: {_ODOM, _POSE},
            config.cmd_topic: {_TWIST, _TWIST_STAMPED},
            config.takeoff_topic: {_EMPTY},
            config.land_topic: {_EMPTY},
            config.camera_info_topic: {_CAMERA_INFO},
        }
        use, skipped = [], []
        for c in conns:
            types = wanted.get(c.topic)
            if types is None:
                skipped.append((c.topic, c.msgtype, c.count, "not an imported topic"))
            elif c.msgtype not in types:
                skipped.append((c.topic, c.msgtype, c.count, f"type not one of {sorted(types)}"))
            else:
                use.append(c)
        camera = BEBOP2_CAMERA
        notes: list[str] = []
        info = by_topic.get(config.camera_info_topic)
        if info is not None and info in use:
            for _, _, msg in log.messages([info]):
                camera = camera_from_msg(msg)
                break
        else:
            notes.append("no camera_info: the Bebop 2 default intrinsics were recorded")
        meta = FlightMeta(
            flight_id=config.flight_id or src.stem.replace(".", "-"),
            label=config.label,
            kind=FlightKind.FREE_FLIGHT,
            source=FlightSource.IMPORT,
            camera=camera,
            generator="avlogs import",
            extra={"source_file": src.name, "source_format": log.format},
        )
        counts: Counter[str] = Counter()
        with FlightWriter(out, meta) as w:
            for c, t, msg in log.messages([u for u in use if u.topic != config.camera_info_topic]):
                _write(w, c, t, msg, config, counts)
    if counts[s.TOPIC_POSE] == 0:
        notes.append(f"no poses: topic {config.pose_topic!r} absent or empty")
    return ImportReport(
        source=src,
        out=Path(out),
        source_format=log.format,
        imported=dict(sorted(counts.items())),
        skipped=tuple(skipped),
        notes=tuple(notes),
    )


def _pick_image(
    config: ImportConfig, by_topic: dict[str, _Conn], topics: list[str], src: Path
) -> _Conn:
    names = (config.image_topic,) if config.image_topic else DEFAULT_TOPICS["image"]
    for name in names:
        if name in by_topic:
            conn = by_topic[name]
            if conn.msgtype not in (_IMAGE, _COMPRESSED):
                raise LogFormatError(
                    f"Image topic {name!r} in {src} has type {conn.msgtype!r}; expected"
                    f" {_IMAGE} or {_COMPRESSED}. Pass --image-topic."
                )
            return conn
    raise TopicNotFoundError(
        f"No camera topic {list(names)} in {src}; it has {topics}. Pass --image-topic."
    )


def _write(
    w: FlightWriter,
    c: _Conn,
    t: int,
    msg: Any,
    config: ImportConfig,
    counts: Counter[str],
) -> None:
    if c.msgtype in (_IMAGE, _COMPRESSED):
        stamp = ns_from_stamp(msg.header.stamp) or t
        if c.msgtype == _IMAGE:
            data = encode_jpeg(_raw_to_bgr(msg), config.jpeg_quality)
        else:
            data = np.asarray(msg.data, dtype=np.uint8).tobytes()
        w.add_frame(stamp, data)
        counts[s.TOPIC_IMAGE] += 1
    elif c.msgtype in (_ODOM, _POSE):
        stamp = ns_from_stamp(msg.header.stamp) or t
        p = msg.pose.pose if c.msgtype == _ODOM else msg.pose
        pos = (float(p.position.x), float(p.position.y), float(p.position.z))
        q = (
            float(p.orientation.x),
            float(p.orientation.y),
            float(p.orientation.z),
            float(p.orientation.w),
        )
        pose = Pose(pos, q) if config.pose_is_camera else body_to_camera(pos, q)
        w.add_message(s.TOPIC_POSE, s.TYPE_POSE_STAMPED, build_pose_stamped(stamp, pose), t)
        counts[s.TOPIC_POSE] += 1
    elif c.msgtype in (_TWIST, _TWIST_STAMPED):
        tw = msg.twist if c.msgtype == _TWIST_STAMPED else msg
        lin = (float(tw.linear.x), float(tw.linear.y), float(tw.linear.z))
        ang = (float(tw.angular.x), float(tw.angular.y), float(tw.angular.z))
        w.add_cmd_vel(t, lin, ang)
        counts[s.TOPIC_CMD_VEL] += 1
    elif c.msgtype == _EMPTY:
        topic = s.TOPIC_TAKEOFF if c.topic == config.takeoff_topic else s.TOPIC_LAND
        w.add_event(topic, t)
        counts[topic] += 1
