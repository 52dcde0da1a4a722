"""Build and parse the ROS 2 messages of a flight log (typestore objects, no I/O)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from avlogs.errors import LogError, LogFormatError
from avlogs.io import schema as s
from avlogs.io.codec import typestore
from avlogs.io.stamps import ns_from_stamp
from avlogs.types import CameraModel, Pose

__all__ = [
    "build_camera_info",
    "build_compressed_image",
    "build_point_stamped",
    "build_pose_stamped",
    "build_probabilities",
    "build_string",
    "build_twist",
    "build_vector3_stamped",
    "camera_from_msg",
    "ns_from_stamp",
]

_NS_PER_S = 1_000_000_000


def _types() -> Any:
    return typestore().types


def _header(stamp_ns: int, frame_id: str) -> Any:
    t = _types()
    sec, nanosec = divmod(int(stamp_ns), _NS_PER_S)
    return t["std_msgs/msg/Header"](
        stamp=t["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec), frame_id=frame_id
    )


def build_compressed_image(
    stamp_ns: int, data: bytes, fmt: str = s.IMAGE_FORMAT_JPEG, frame_id: str = s.FRAME_CAMERA
) -> Any:
    """Build a ``sensor_msgs/msg/CompressedImage`` holding encoded bytes."""
    return _types()[s.TYPE_COMPRESSED_IMAGE](
        header=_header(stamp_ns, frame_id),
        format=fmt,
        data=np.frombuffer(data, dtype=np.uint8),
    )


def build_pose_stamped(stamp_ns: int, pose: Pose, frame_id: str = s.FRAME_WORLD) -> Any:
    """Build a ``geometry_msgs/msg/PoseStamped`` (camera pose in ``frame_id``)."""
    t = _types()
    x, y, z = pose.position_m
    qx, qy, qz, qw = pose.orientation_xyzw
    return t[s.TYPE_POSE_STAMPED](
        header=_header(stamp_ns, frame_id),
        pose=t["geometry_msgs/msg/Pose"](
            position=t["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=float(z)),
            orientation=t["geometry_msgs/msg/Quaternion"](
                x=float(qx), y=float(qy), z=float(qz), w=float(qw)
            ),
        ),
    )


def _vector3(x: float, y: float, z: float) -> Any:
    return _types()["geometry_msgs/msg/Vector3"](x=float(x), y=float(y), z=float(z))


def build_twist(
    linear: tuple[float, float, float], angular: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> Any:
    """Build a ``geometry_msgs/msg/Twist`` (velocity command, body frame, m/s and rad/s)."""
    return _types()[s.TYPE_TWIST](linear=_vector3(*linear), angular=_vector3(*angular))


def build_vector3_stamped(
    stamp_ns: int, vector: tuple[float, float, float], frame_id: str = s.FRAME_IMAGE
) -> Any:
    """Build a ``geometry_msgs/msg/Vector3Stamped`` (the step-command representation)."""
    return _types()[s.TYPE_VECTOR3_STAMPED](
        header=_header(stamp_ns, frame_id), vector=_vector3(*vector)
    )


def build_camera_info(stamp_ns: int, camera: CameraModel, frame_id: str = s.FRAME_CAMERA) -> Any:
    """Build a ``sensor_msgs/msg/CameraInfo`` for a pinhole camera with no rectification.

    Raises:
        LogError: The camera's intrinsics are not known: a flight without a calibration
            has no ``CameraInfo`` message rather than one with made-up numbers.
    """
    if not camera.intrinsics_known:
        raise LogError(
            f"The camera ({camera.width_px}x{camera.height_px}) has unknown intrinsics; a"
            " flight without a calibration gets no CameraInfo message."
        )
    t = _types()
    fx, fy, cx, cy = camera.fx_px, camera.fy_px, camera.cx_px, camera.cy_px
    return t[s.TYPE_CAMERA_INFO](
        header=_header(stamp_ns, frame_id),
        height=camera.height_px,
        width=camera.width_px,
        distortion_model=camera.distortion_model,
        d=np.asarray(camera.distortion, dtype=np.float64),
        k=np.array([fx, 0, cx, 0, fy, cy, 0, 0, 1], dtype=np.float64),
        r=np.array([1, 0, 0, 0, 1, 0, 0, 0, 1], dtype=np.float64),
        p=np.array([fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0], dtype=np.float64),
        binning_x=0,
        binning_y=0,
        roi=t["sensor_msgs/msg/RegionOfInterest"](
            x_offset=0, y_offset=0, height=0, width=0, do_rectify=False
        ),
    )


def camera_from_msg(msg: Any, source: str = "a CameraInfo message") -> CameraModel:
    """Return the :class:`CameraModel` of a ``sensor_msgs/CameraInfo`` message.

    Reads ROS 2 (``k``, ``d``) and ROS 1 (``K``, ``D``) field names. A message whose
    ``K`` has no positive focal lengths (all zeros: ROS's "uncalibrated") gives a camera
    of its size with unknown intrinsics.

    Raises:
        LogFormatError: No size (0x0) and no calibration, a ``K`` that is not 9 finite
            numbers, or non-finite distortion.
    """
    k = [float(v) for v in _field(msg, "k")]
    d = tuple(float(v) for v in _field(msg, "d"))
    width, height = int(msg.width), int(msg.height)
    if len(k) != 9 or not all(math.isfinite(v) for v in (*k, *d)):
        raise LogFormatError(
            f"{source} has K {k} and D {list(d)}; expected 9 finite numbers in K and finite"
            " distortion coefficients."
        )
    if not (k[0] > 0 and k[4] > 0):
        if width <= 0 or height <= 0:
            raise LogFormatError(
                f"{source} is uncalibrated (K = {k}) and has no image size"
                f" ({width}x{height}); it says nothing about the camera."
            )
        return CameraModel.unknown(width, height)
    if width <= 0 or height <= 0:
        raise LogFormatError(
            f"{source} has image size {width}x{height}; a calibrated camera needs a positive size."
        )
    return CameraModel(
        width_px=width,
        height_px=height,
        fx_px=k[0],
        fy_px=k[4],
        cx_px=k[2],
        cy_px=k[5],
        distortion=d,
        distortion_model=str(msg.distortion_model) or "plumb_bob",
    )


def _field(msg: Any, name: str) -> Any:
    """A field under its ROS 2 (lower-case) or ROS 1 (upper-case) name."""
    value = getattr(msg, name, None)
    return getattr(msg, name.upper()) if value is None else value


def build_probabilities(values: Any, class_names: tuple[str, ...]) -> Any:
    """Build a ``std_msgs/msg/Float32MultiArray`` of class probabilities.

    The one dimension is labelled with the class names joined by ``,`` so a reader can
    tell the columns apart without the episode's metadata.
    """
    t = _types()
    dim = t["std_msgs/msg/MultiArrayDimension"](
        label=",".join(class_names), size=len(class_names), stride=len(class_names)
    )
    layout = t["std_msgs/msg/MultiArrayLayout"](dim=[dim], data_offset=0)
    return t[s.TYPE_FLOAT32_MULTI_ARRAY](
        layout=layout, data=np.asarray(values, dtype=np.float32).reshape(-1)
    )


def build_point_stamped(
    stamp_ns: int, point: tuple[float, float, float], frame_id: str = s.FRAME_IMAGE
) -> Any:
    """Build a ``geometry_msgs/msg/PointStamped`` (a salient region: x, y px, z strength)."""
    t = _types()
    x, y, z = point
    return t[s.TYPE_POINT_STAMPED](
        header=_header(stamp_ns, frame_id),
        point=t["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=float(z)),
    )


def build_string(text: str) -> Any:
    """Build a ``std_msgs/msg/String``."""
    return _types()[s.TYPE_STRING](data=text)
