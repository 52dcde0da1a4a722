"""Pose tracks and matching a pose to a frame time (pure functions over arrays).

Matching rule (documented in ``docs/format.md``): a frame at stamp ``t`` gets

- ``nearest``: the pose whose stamp is closest to ``t``, if ``|dt| <= tolerance_ns``;
- ``interpolate`` (default): when poses exist at ``t0 <= t <= t1`` with both within
  ``tolerance_ns`` of ``t``, the linear interpolation of positions and the spherical
  linear interpolation (slerp) of orientations; otherwise the ``nearest`` rule.

A frame with no pose within tolerance gets ``None``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
import numpy.typing as npt

from avlogs.io import schema as s
from avlogs.io.stamps import check_stamp_order
from avlogs.types import Pose

__all__ = ["DEFAULT_POSE_TOLERANCE_NS", "PoseMatch", "PoseTrack", "match_pose", "slerp"]

PoseMatch = Literal["nearest", "interpolate"]

#: 100 ms: a Bebop publishes odometry at 5 Hz or more.
DEFAULT_POSE_TOLERANCE_NS: Final = s.DEFAULT_POSE_TOLERANCE_NS


@dataclass(frozen=True, slots=True)
class PoseTrack:
    """All poses of one topic, sorted by stamp.

    Attributes:
        stamps_ns: ``(N,)`` int64 header stamps, non-decreasing.
        positions_m: ``(N, 3)`` float64 positions.
        orientations_xyzw: ``(N, 4)`` float64 unit quaternions.
        topic: Topic the poses came from.
    """

    stamps_ns: npt.NDArray[np.int64]
    positions_m: npt.NDArray[np.float64]
    orientations_xyzw: npt.NDArray[np.float64]
    topic: str = ""

    def __len__(self) -> int:
        return int(self.stamps_ns.shape[0])

    def pose(self, i: int) -> Pose:
        """Return the ``i``-th pose."""
        p, q = self.positions_m[i], self.orientations_xyzw[i]
        return Pose(
            (float(p[0]), float(p[1]), float(p[2])),
            (float(q[0]), float(q[1]), float(q[2]), float(q[3])),
        )

    @classmethod
    def build(
        cls,
        stamps_ns: list[int],
        positions_m: list[tuple[float, float, float]],
        orientations_xyzw: list[tuple[float, float, float, float]],
        topic: str = "",
        source: str = "",
    ) -> PoseTrack:
        """Build a track, refusing stamps that go backwards."""
        check_stamp_order(stamps_ns, topic, source)
        stamps = np.asarray(stamps_ns, dtype=np.int64).reshape(-1)
        return cls(
            stamps_ns=stamps,
            positions_m=np.asarray(positions_m, dtype=np.float64).reshape(-1, 3),
            orientations_xyzw=np.asarray(orientations_xyzw, dtype=np.float64).reshape(-1, 4),
            topic=topic,
        )


def slerp(
    q0: npt.NDArray[np.float64], q1: npt.NDArray[np.float64], t: float
) -> npt.NDArray[np.float64]:
    """Spherical linear interpolation between unit quaternions ``q0`` and ``q1``."""
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        out = q0 + t * (q1 - q0)
    else:
        theta = math.acos(min(dot, 1.0))
        sin_theta = math.sin(theta)
        out = (math.sin((1 - t) * theta) * q0 + math.sin(t * theta) * q1) / sin_theta
    norm = float(np.linalg.norm(out))
    return out / norm if norm > 0 else q0


def match_pose(
    track: PoseTrack,
    stamp_ns: int,
    mode: PoseMatch = "interpolate",
    tolerance_ns: int = DEFAULT_POSE_TOLERANCE_NS,
) -> tuple[Pose | None, int | None]:
    """Return the pose at ``stamp_ns`` and the distance in ns to the pose(s) used.

    See the module docstring for the rule. Returns ``(None, None)`` when no pose is
    within ``tolerance_ns``.
    """
    n = len(track)
    if n == 0:
        return None, None
    stamps = track.stamps_ns
    j = int(np.searchsorted(stamps, stamp_ns, side="left"))
    # j: first index with stamps[j] >= stamp_ns
    if j < n and stamps[j] == stamp_ns:
        return track.pose(j), 0
    lo, hi = j - 1, j
    if mode == "interpolate" and lo >= 0 and hi < n:
        d0, d1 = int(stamp_ns - stamps[lo]), int(stamps[hi] - stamp_ns)
        if d0 <= tolerance_ns and d1 <= tolerance_ns:
            t = d0 / (d0 + d1)
            p = (1 - t) * track.positions_m[lo] + t * track.positions_m[hi]
            q = slerp(track.orientations_xyzw[lo], track.orientations_xyzw[hi], t)
            pose = Pose(
                (float(p[0]), float(p[1]), float(p[2])),
                (float(q[0]), float(q[1]), float(q[2]), float(q[3])),
            )
            return pose, max(d0, d1)
    best, best_dt = -1, tolerance_ns + 1
    for k in (lo, hi):
        if 0 <= k < n:
            dt = abs(int(stamps[k]) - int(stamp_ns))
            if dt < best_dt:
                best, best_dt = k, dt
    if best < 0:
        return None, None
    return track.pose(best), best_dt
