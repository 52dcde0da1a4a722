"""Real ROS bags for the import tests, written with rosbags' own writers.

:class:`BagWriter` writes the same messages as a ROS 1 bag (``rosbag1.Writer``) or a
ROS 2 bag folder (``rosbag2.Writer``, sqlite3 or mcap storage), so each import test is
parametrized over :data:`KINDS` and reads a real file of each kind.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

#: ROS 1 bag, ROS 2 bag folder with sqlite3 storage, ROS 2 bag folder with mcap storage.
KINDS = ("ros1", "sqlite3", "mcap")
T0 = 1_600_000_000_000_000_000
DT = 100_000_000

#: bebop_msgs as the driver ships them: lowercase constants (which rosbags' AnyReader and
#: its message parser refuse), so they are written as raw bytes with this definition.
FLYING_STATE_DEF = """std_msgs/Header header
uint8 state_landed=0
uint8 state_takingoff=1
uint8 state_hovering=2
uint8 state
"""
FLYING_STATE = "bebop_msgs/msg/Ardrone3PilotingStateFlyingStateChanged"
#: The Bebop's camera state (no constants: a real message of a type registered here).
ORIENTATION_DEF = "Header header\nint8 tilt\nint8 pan\n"
ORIENTATION = "bebop_msgs/msg/Ardrone3CameraStateOrientation"
ORIENTATION_V2_DEF = "Header header\nfloat32 tilt\nfloat32 pan\n"
ORIENTATION_V2 = "bebop_msgs/msg/Ardrone3CameraStateOrientationV2"
TF_DEF = "geometry_msgs/TransformStamped[] transforms\n"


class BagWriter:
    """Write one bag of ``kind`` at ``folder/name``; :attr:`source` is what to import."""

    def __init__(self, kind: str, folder: Path, name: str = "flight") -> None:
        self.kind = kind
        folder.mkdir(parents=True, exist_ok=True)
        self.ros1 = kind == "ros1"
        self.ts = get_typestore(Stores.ROS1_NOETIC if self.ros1 else Stores.ROS2_HUMBLE)
        extra: dict[str, Any] = {}
        for text, typename in (
            (ORIENTATION_DEF, ORIENTATION),
            (ORIENTATION_V2_DEF, ORIENTATION_V2),
            (TF_DEF, "tf2_msgs/msg/TFMessage"),
        ):
            if typename not in self.ts.types:
                extra.update(get_types_from_msg(text, typename))
        self.ts.register(extra)
        self.T = self.ts.types
        if self.ros1:
            self.source = folder / f"{name}.bag"
            self._w: Any = Writer1(self.source)
        else:
            self.source = folder / f"{name}_{kind}"
            plugin = StoragePlugin.SQLITE3 if kind == "sqlite3" else StoragePlugin.MCAP
            self._w = Writer2(self.source, version=9, storage_plugin=plugin)
        self._seq = 0

    def __enter__(self) -> BagWriter:
        self._w.open()
        return self

    def __exit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._w.close()

    # -- connections and messages -----------------------------------------------------
    def conn(self, topic: str, msgtype: str, raw_def: str | None = None) -> Any:
        """A connection; ``raw_def``: a type we write as raw bytes with that definition."""
        if raw_def is None:
            return self._w.add_connection(topic, msgtype, typestore=self.ts)
        if self.ros1:
            return self._w.add_connection(topic, msgtype, msgdef=raw_def, md5sum="0" * 32)
        return self._w.add_connection(topic, msgtype, msgdef=raw_def, rihs01="RIHS01_" + "0" * 64)

    def write(self, conn: Any, t_ns: int, msg: Any) -> None:
        if isinstance(msg, bytes):
            data = msg
        elif self.ros1:
            data = self.ts.serialize_ros1(msg, conn.msgtype)
        else:
            data = self.ts.serialize_cdr(msg, conn.msgtype)
        self._w.write(conn, t_ns, data)

    def raw_state(self) -> bytes:
        """A FlyingStateChanged payload in the bag's encoding (never decoded)."""
        if self.ros1:  # seq, stamp, frame_id '', state
            return b"\x00" * 16 + b"\x02"
        return b"\x00\x01\x00\x00" + b"\x00" * 8 + b"\x01\x00\x00\x00\x00" + b"\x02"

    # -- builders ---------------------------------------------------------------------
    def header(self, stamp_ns: int, frame_id: str = "") -> Any:
        sec, nsec = divmod(int(stamp_ns), 10**9)
        kw = {"seq": self._next_seq()} if self.ros1 else {}
        stamp = self.T["builtin_interfaces/msg/Time"](sec=sec, nanosec=nsec)
        return self.T["std_msgs/msg/Header"](**kw, stamp=stamp, frame_id=frame_id)

    def _next_seq(self) -> int:
        self._seq += 1
        return self._seq

    def vec(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> Any:
        return self.T["geometry_msgs/msg/Vector3"](x=float(x), y=float(y), z=float(z))

    def quat(self, q: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> Any:
        x, y, z, w = (float(v) for v in q)
        return self.T["geometry_msgs/msg/Quaternion"](x=x, y=y, z=z, w=w)

    def pose(self, p: Sequence[float], q: Sequence[float] = (0, 0, 0, 1)) -> Any:
        point = self.T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=float(p[2]))
        return self.T["geometry_msgs/msg/Pose"](position=point, orientation=self.quat(q))

    def transform(self, p: Sequence[float], q: Sequence[float] = (0, 0, 0, 1)) -> Any:
        return self.T["geometry_msgs/msg/Transform"](
            translation=self.vec(*p), rotation=self.quat(q)
        )

    def odom(self, stamp_ns: int, p: Sequence[float], q: Sequence[float] = (0, 0, 0, 1)) -> Any:
        cov = np.zeros(36)
        twist = self.T["geometry_msgs/msg/Twist"](linear=self.vec(), angular=self.vec())
        return self.T["nav_msgs/msg/Odometry"](
            header=self.header(stamp_ns, "odom"),
            child_frame_id="base_link",
            pose=self.T["geometry_msgs/msg/PoseWithCovariance"](
                pose=self.pose(p, q), covariance=cov
            ),
            twist=self.T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=cov),
        )

    def pose_msg(self, msgtype: str, stamp_ns: int, p: Sequence[float], q: Sequence[float]) -> Any:
        """A pose message of any of the importer's single-pose types."""
        hdr = self.header(stamp_ns, "odom")
        if msgtype == "nav_msgs/msg/Odometry":
            return self.odom(stamp_ns, p, q)
        if msgtype == "geometry_msgs/msg/PoseStamped":
            return self.T[msgtype](header=hdr, pose=self.pose(p, q))
        if msgtype == "geometry_msgs/msg/PoseWithCovarianceStamped":
            pwc = self.T["geometry_msgs/msg/PoseWithCovariance"](
                pose=self.pose(p, q), covariance=np.zeros(36)
            )
            return self.T[msgtype](header=hdr, pose=pwc)
        assert msgtype == "geometry_msgs/msg/TransformStamped"
        return self.T[msgtype](
            header=hdr, child_frame_id="base_link", transform=self.transform(p, q)
        )

    def tf(self, *items: tuple[int, str, str, Sequence[float], Sequence[float]]) -> Any:
        """A TFMessage of (stamp, parent, child, translation, rotation) transforms."""
        transforms = [
            self.T["geometry_msgs/msg/TransformStamped"](
                header=self.header(stamp, parent),
                child_frame_id=child,
                transform=self.transform(p, q),
            )
            for stamp, parent, child, p, q in items
        ]
        return self.T["tf2_msgs/msg/TFMessage"](transforms=transforms)

    def twist(
        self, linear: Sequence[float] = (0, 0, 0), angular: Sequence[float] = (0, 0, 0)
    ) -> Any:
        return self.T["geometry_msgs/msg/Twist"](
            linear=self.vec(*linear), angular=self.vec(*angular)
        )

    def empty(self) -> Any:
        return self.T["std_msgs/msg/Empty"]()

    def image(
        self,
        stamp_ns: int,
        data: np.ndarray,
        encoding: str,
        width: int,
        height: int,
        step: int,
        big_endian: bool = False,
        frame_id: str = "camera_optical",
    ) -> Any:
        return self.T["sensor_msgs/msg/Image"](
            header=self.header(stamp_ns, frame_id),
            height=height,
            width=width,
            encoding=encoding,
            is_bigendian=int(big_endian),
            step=step,
            data=np.ascontiguousarray(data, dtype=np.uint8).reshape(-1),
        )

    def compressed(
        self, stamp_ns: int, data: bytes, fmt: str = "jpeg", frame_id: str = "camera_optical"
    ) -> Any:
        return self.T["sensor_msgs/msg/CompressedImage"](
            header=self.header(stamp_ns, frame_id), format=fmt, data=np.frombuffer(data, np.uint8)
        )

    def camera_info(
        self, stamp_ns: int, width: int, height: int, k: Sequence[float], d: Sequence[float]
    ) -> Any:
        t = self.T["sensor_msgs/msg/CameraInfo"]
        names = ("D", "K", "R", "P") if self.ros1 else ("d", "k", "r", "p")
        fx, _, cx, _, fy, cy, *_ = k
        values = (
            np.asarray(d, np.float64),
            np.asarray(k, np.float64),
            np.eye(3).reshape(-1),
            np.array([fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0], np.float64),
        )
        roi = self.T["sensor_msgs/msg/RegionOfInterest"](
            x_offset=0, y_offset=0, height=0, width=0, do_rectify=False
        )
        return t(
            header=self.header(stamp_ns, "camera_optical"),
            height=height,
            width=width,
            distortion_model="plumb_bob",
            binning_x=0,
            binning_y=0,
            roi=roi,
            **dict(zip(names, values, strict=True)),
        )

    def orientation(self, stamp_ns: int, tilt: float, pan: float, v2: bool = False) -> Any:
        typename = ORIENTATION_V2 if v2 else ORIENTATION
        return self.T[typename](header=self.header(stamp_ns), tilt=tilt, pan=pan)

    def imu(self, stamp_ns: int) -> Any:
        return self.T["sensor_msgs/msg/Imu"](
            header=self.header(stamp_ns, "base_link"),
            orientation=self.quat(),
            orientation_covariance=np.zeros(9),
            angular_velocity=self.vec(),
            angular_velocity_covariance=np.zeros(9),
            linear_acceleration=self.vec(),
            linear_acceleration_covariance=np.zeros(9),
        )
