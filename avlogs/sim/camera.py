"""Camera geometry: Bebop intrinsics in MJCF, look-at poses, projection, ROS ↔ MuJoCo frames.

Poses follow :class:`avlogs.types.Pose`: camera in the world frame, ROS optical axes
(x right, y down, z forward). MuJoCo cameras look along their -z axis with y up, so the
MuJoCo rotation is the optical one with y and z flipped.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from avlogs.errors import SimError
from avlogs.types import CameraModel, Pose

__all__ = [
    "look_at_rotation",
    "mjcf_camera_attrs",
    "pose_from_rotation",
    "project_point",
    "quat_xyzw_from_matrix",
    "rotation_from_pose",
    "sensor_size_m",
]

Mat3 = npt.NDArray[np.float64]

#: Nominal pixel pitch (m) used to express the intrinsics in MuJoCo's length units; it
#: cancels out (MuJoCo divides focal length by sensor size), so any positive value works.
_PIXEL_PITCH_M = 1.0e-5


def sensor_size_m(camera: CameraModel) -> tuple[float, float]:
    """Return the nominal sensor size (m) MuJoCo needs beside ``focalpixel``."""
    return (camera.width_px * _PIXEL_PITCH_M, camera.height_px * _PIXEL_PITCH_M)


def mjcf_camera_attrs(camera: CameraModel) -> str:
    """Return MJCF ``<camera>`` attributes that reproduce ``camera``'s pinhole exactly.

    MuJoCo puts the optical axis at the image centre plus ``principalpixel``, with the
    x offset counted leftwards and y downwards in OpenGL pixel coordinates (pixel centres
    at half integers). Measured on mujoco 3.3.7 by projecting points; a test keeps it so.
    ROS/OpenCV pixel centres are at integers, hence the ``0.5``.

    Args:
        camera: Intrinsics (``fx_px``, ``fy_px``, ``cx_px``, ``cy_px``, image size).

    Returns:
        ``resolution``, ``sensorsize``, ``focalpixel`` and ``principalpixel`` attributes.
    """
    sw, sh = sensor_size_m(camera)
    px = camera.width_px / 2.0 - 0.5 - camera.cx_px
    py = camera.cy_px - camera.height_px / 2.0 + 0.5
    return (
        f'resolution="{camera.width_px} {camera.height_px}" '
        f'sensorsize="{sw:.8f} {sh:.8f}" '
        f'focalpixel="{camera.fx_px:.6f} {camera.fy_px:.6f}" '
        f'principalpixel="{px:.6f} {py:.6f}"'
    )


def look_at_rotation(eye_m: npt.ArrayLike, target_m: npt.ArrayLike, roll_rad: float = 0.0) -> Mat3:
    """Return the optical rotation (columns: right, down, forward) of a camera at ``eye``.

    Args:
        eye_m: Camera position (m), world frame, z up.
        target_m: Point the optical axis goes through (m).
        roll_rad: Rotation about the optical axis (rad, positive turns the image clockwise).

    Returns:
        3x3 matrix whose columns are the camera x, y, z axes in the world.

    Raises:
        SimError: The camera looks straight up or down, or eye equals target.
    """
    eye = np.asarray(eye_m, dtype=np.float64)
    fwd = np.asarray(target_m, dtype=np.float64) - eye
    norm = float(np.linalg.norm(fwd))
    if norm < 1e-9:
        raise SimError(f"Camera at {eye.tolist()} cannot look at itself.")
    fwd /= norm
    right = np.cross(fwd, np.array([0.0, 0.0, 1.0]))
    if float(np.linalg.norm(right)) < 1e-6:
        raise SimError(f"Camera looks straight {'down' if fwd[2] < 0 else 'up'}; tilt it.")
    right /= np.linalg.norm(right)
    down = np.cross(fwd, right)
    c, s = math.cos(roll_rad), math.sin(roll_rad)
    right, down = c * right + s * down, -s * right + c * down
    return np.stack([right, down, fwd], axis=1)


def quat_xyzw_from_matrix(r: Mat3) -> tuple[float, float, float, float]:
    """Convert a rotation matrix to a unit quaternion (x, y, z, w), w >= 0."""
    tr = float(r[0, 0] + r[1, 1] + r[2, 2])
    if tr > 0.0:
        s = math.sqrt(tr + 1.0) * 2.0
        w, x, y, z = (
            0.25 * s,
            (r[2, 1] - r[1, 2]) / s,
            (r[0, 2] - r[2, 0]) / s,
            (r[1, 0] - r[0, 1]) / s,
        )
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2]) * 2.0
        w, x, y, z = (
            (r[2, 1] - r[1, 2]) / s,
            0.25 * s,
            (r[0, 1] + r[1, 0]) / s,
            (r[0, 2] + r[2, 0]) / s,
        )
    elif r[1, 1] > r[2, 2]:
        s = math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2]) * 2.0
        w, x, y, z = (
            (r[0, 2] - r[2, 0]) / s,
            (r[0, 1] + r[1, 0]) / s,
            0.25 * s,
            (r[1, 2] + r[2, 1]) / s,
        )
    else:
        s = math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1]) * 2.0
        w, x, y, z = (
            (r[1, 0] - r[0, 1]) / s,
            (r[0, 2] + r[2, 0]) / s,
            (r[1, 2] + r[2, 1]) / s,
            0.25 * s,
        )
    q = np.array([x, y, z, w], dtype=np.float64)
    q /= np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


def pose_from_rotation(position_m: npt.ArrayLike, rotation: Mat3) -> Pose:
    """Build a :class:`Pose` from a position and an optical rotation matrix."""
    p = np.asarray(position_m, dtype=np.float64)
    return Pose(
        position_m=(float(p[0]), float(p[1]), float(p[2])),
        orientation_xyzw=quat_xyzw_from_matrix(rotation),
    )


def rotation_from_pose(pose: Pose) -> Mat3:
    """Return the optical rotation matrix (camera → world) of ``pose``."""
    x, y, z, w = pose.orientation_xyzw
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ],
        dtype=np.float64,
    )


def project_point(camera: CameraModel, pose: Pose, point_m: npt.ArrayLike) -> tuple[float, float]:
    """Project a world point to pixel coordinates (OpenCV convention, no distortion).

    Args:
        camera: Intrinsics.
        pose: Camera pose in the world.
        point_m: World point (m).

    Returns:
        ``(u_px, v_px)``; pixel centres are at integer coordinates.

    Raises:
        SimError: The point is behind the camera.
    """
    r = rotation_from_pose(pose)
    pc = r.T @ (np.asarray(point_m, dtype=np.float64) - np.asarray(pose.position_m))
    if pc[2] <= 0:
        raise SimError(f"Point {point_m!r} is behind the camera (depth {pc[2]:.3f} m).")
    return (
        camera.fx_px * float(pc[0]) / float(pc[2]) + camera.cx_px,
        camera.fy_px * float(pc[1]) / float(pc[2]) + camera.cy_px,
    )
