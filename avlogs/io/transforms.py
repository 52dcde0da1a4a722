"""Rigid transforms of the importer: quaternions, roll-pitch-yaw, the camera chain.

Conventions (ROS REP 103): quaternions are ``(x, y, z, w)``; a rigid transform
``T_a_b`` (translation ``t``, rotation ``q``) is the pose of frame ``b`` in frame ``a``,
mapping b-coordinates into a-coordinates: ``p_a = R(q) p_b + t``; ``T_a_b ∘ T_b_c =
T_a_c``. Roll, pitch and yaw are fixed-axis X-Y-Z angles (radians), the rotation
``R = Rz(yaw) · Ry(pitch) · Rx(roll)`` of ``tf2::Quaternion::setRPY``.

The recorded camera pose of a body pose ``T_world_body`` is

    T_world_optical = T_world_body ∘ T_body_mount ∘ G(tilt, pan) ∘ B2O

with ``T_body_mount`` the camera mount (lever arm and fixed tilt, x along the viewing
direction, y left, z up, like the body), ``G`` the Bebop's virtual gimbal (tilt > 0
looks up, pan > 0 looks right, degrees) and ``B2O`` = :data:`BODY_TO_OPTICAL_XYZW`, the
fixed rotation from a forward-looking x-forward frame to the optical frame (x right,
y down, z forward). ``docs/format.md`` ("How an imported camera pose is derived") is
the prose version. Pure Python: no numpy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

from avlogs.types import Pose

__all__ = [
    "BODY_TO_OPTICAL_XYZW",
    "IDENTITY_XYZW",
    "Rigid",
    "camera_pose",
    "gimbal_rotation",
    "quat_from_rpy",
    "quat_mul",
    "quat_rotate",
    "rpy_from_quat",
]

Quat = tuple[float, float, float, float]
Vec = tuple[float, float, float]

#: Rotation of the camera optical frame in a forward-looking body frame (optical z =
#: body x, optical x = body -y, optical y = body -z).
BODY_TO_OPTICAL_XYZW: Final[Quat] = (-0.5, 0.5, -0.5, 0.5)
IDENTITY_XYZW: Final[Quat] = (0.0, 0.0, 0.0, 1.0)


def quat_mul(a: Quat | tuple[float, ...], b: Quat | tuple[float, ...]) -> Quat:
    """Hamilton product ``a ⊗ b`` (rotate by ``b`` first, then by ``a``)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def _normalised(q: Quat | tuple[float, ...]) -> Quat:
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w) or 1.0
    return (x / n, y / n, z / n, w / n)


def _conj(q: Quat) -> Quat:
    return (-q[0], -q[1], -q[2], q[3])


def quat_rotate(q: Quat | tuple[float, ...], v: Vec | tuple[float, ...]) -> Vec:
    """Rotate vector ``v`` by the unit quaternion ``q``."""
    qn = _normalised(q)
    x, y, z, _ = quat_mul(quat_mul(qn, (v[0], v[1], v[2], 0.0)), _conj(qn))
    return (x, y, z)


def quat_from_rpy(roll: float, pitch: float, yaw: float) -> Quat:
    """Quaternion of ``Rz(yaw) · Ry(pitch) · Rx(roll)`` (fixed axes X, Y, Z; radians)."""
    qx = (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))
    qy = (0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2))
    qz = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    return quat_mul(qz, quat_mul(qy, qx))


def rpy_from_quat(q: Quat | tuple[float, ...]) -> Vec:
    """Roll, pitch, yaw (radians) of a unit quaternion: the inverse of :func:`quat_from_rpy`
    (pitch in [-pi/2, pi/2])."""
    x, y, z, w = _normalised(q)
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return (roll, pitch, yaw)


def gimbal_rotation(tilt_deg: float, pan_deg: float) -> Quat:
    """The Bebop's virtual camera orientation in its mount frame (x forward, z up).

    ``tilt_deg > 0`` looks up and ``pan_deg > 0`` looks right (as bebop_autonomy's
    ``camera_control`` and ``CameraState/Orientation``; its ``joint_states`` publish
    ``-pan`` and ``-tilt`` in radians for the URDF's z and y joints): the rotation
    ``Rz(-pan) · Ry(-tilt)``.
    """
    return quat_from_rpy(0.0, -math.radians(tilt_deg), -math.radians(pan_deg))


@dataclass(frozen=True, slots=True)
class Rigid:
    """A rigid transform ``T_a_b``: the pose of frame b in frame a (metres, xyzw)."""

    translation_m: Vec = (0.0, 0.0, 0.0)
    rotation_xyzw: Quat = IDENTITY_XYZW

    @classmethod
    def from_xyz_rpy(
        cls, x: float, y: float, z: float, roll: float, pitch: float, yaw: float
    ) -> Rigid:
        """From a lever arm (metres) and fixed-axis roll, pitch, yaw (radians)."""
        return cls((float(x), float(y), float(z)), quat_from_rpy(roll, pitch, yaw))

    def compose(self, other: Rigid) -> Rigid:
        """``self ∘ other``: ``T_a_b ∘ T_b_c = T_a_c``."""
        r = quat_rotate(self.rotation_xyzw, other.translation_m)
        t = self.translation_m
        return Rigid(
            (t[0] + r[0], t[1] + r[1], t[2] + r[2]),
            _normalised(quat_mul(self.rotation_xyzw, other.rotation_xyzw)),
        )

    def inverse(self) -> Rigid:
        """``T_b_a`` of ``T_a_b``."""
        q = _conj(_normalised(self.rotation_xyzw))
        x, y, z = quat_rotate(q, self.translation_m)
        return Rigid((-x, -y, -z), q)

    @property
    def is_identity(self) -> bool:
        """Whether this is exactly the identity."""
        return self.translation_m == (0.0, 0.0, 0.0) and _normalised(self.rotation_xyzw) in (
            IDENTITY_XYZW,
            (0.0, 0.0, 0.0, -1.0),
        )

    def xyz_rpy(self) -> tuple[float, float, float, float, float, float]:
        """Lever arm (metres) and roll, pitch, yaw (radians): :meth:`from_xyz_rpy`'s input."""
        return (*self.translation_m, *rpy_from_quat(self.rotation_xyzw))


def camera_pose(
    body: Pose,
    mount: Rigid = Rigid(),  # a frozen value: one shared default is fine
    gimbal_xyzw: Quat = IDENTITY_XYZW,
) -> Pose:
    """The optical-frame camera pose of a body pose (see the module docstring).

    Args:
        body: ``T_world_body`` (x forward, y left, z up).
        mount: ``T_body_mount``: the camera's lever arm and fixed rotation.
        gimbal_xyzw: The virtual gimbal's rotation in the mount frame
            (:func:`gimbal_rotation`).
    """
    world_body = Rigid(body.position_m, body.orientation_xyzw)
    optical = world_body.compose(mount).compose(
        Rigid(rotation_xyzw=quat_mul(gimbal_xyzw, BODY_TO_OPTICAL_XYZW))
    )
    return Pose(optical.translation_m, optical.rotation_xyzw)
