"""Pose messages as read: the topic types that carry poses, and their rows as a track.

:class:`PoseRows` collects ``geometry_msgs/PoseStamped`` or ``nav_msgs/Odometry``
messages in log-time order and builds the :class:`~avlogs.io.poses.PoseTrack` of them;
:meth:`avlogs.io.reader.Flight.read_poses` and the viewer's single pass over a log
(:mod:`avlogs.viz.mapping`) both read poses through it, so both build the same track.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Final

from avlogs.io import schema as s
from avlogs.io.stamps import ns_from_stamp

if TYPE_CHECKING:  # numpy and the pose track load only when a track is built
    from avlogs.io.poses import PoseTrack

__all__ = ["POSE_TYPES", "PoseRows"]

#: Pose topic types that are read as poses (``Odometry`` comes from imports).
POSE_TYPES: Final = (s.TYPE_POSE_STAMPED, "nav_msgs/msg/Odometry")


@dataclass(slots=True)
class PoseRows:
    """The poses of one topic as read, in log-time order."""

    topic: str
    stamps_ns: list[int] = field(default_factory=list)
    positions_m: list[tuple[float, float, float]] = field(default_factory=list)
    orientations_xyzw: list[tuple[float, float, float, float]] = field(default_factory=list)

    def add(self, msg: Any) -> None:
        """Append the pose of a decoded ``PoseStamped`` or ``Odometry`` message."""
        # PoseStamped has .pose.position; nav_msgs/Odometry has .pose.pose.position.
        p = msg.pose.pose if hasattr(msg.pose, "pose") else msg.pose
        self.stamps_ns.append(ns_from_stamp(msg.header.stamp))
        self.positions_m.append((p.position.x, p.position.y, p.position.z))
        self.orientations_xyzw.append(
            (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w)
        )

    def track(self, source: str) -> PoseTrack:
        """The pose track of the rows; ``source`` (the log's path) names it in errors.

        Raises:
            LogFormatError: The stamps go backwards.
        """
        from avlogs.io.poses import PoseTrack

        return PoseTrack.build(
            self.stamps_ns,
            self.positions_m,
            self.orientations_xyzw,
            topic=self.topic,
            source=source,
        )
