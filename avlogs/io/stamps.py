"""Message stamps without decoding messages: the fast path of ``avlogs info``.

Every message avlogs reads by topic (``CompressedImage``, ``Image``, ``PoseStamped``,
``Odometry``, ``CameraInfo``) starts with a ``std_msgs/Header``, whose first field is the
``builtin_interfaces/Time`` stamp (``int32 sec``, ``uint32 nanosec``). In plain CDR
(the ROS 2 default) those are the 8 bytes after the 4-byte encapsulation header, in the
byte order the header names, so a stamp is read without the typestore. Pure Python (no
numpy), so that describing a log starts fast.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence
from typing import Any

from avlogs.errors import LogFormatError

__all__ = ["check_stamp_order", "header_stamp_ns", "ns_from_stamp"]

_NS_PER_S = 1_000_000_000
#: Encapsulation identifiers of plain CDR: big endian, little endian.
_CDR_BE, _CDR_LE = b"\x00\x00", b"\x00\x01"
_BE, _LE = struct.Struct(">iI"), struct.Struct("<iI")


def ns_from_stamp(stamp: Any) -> int:
    """Return a ``builtin_interfaces/msg/Time`` as integer nanoseconds."""
    return int(stamp.sec) * _NS_PER_S + int(stamp.nanosec)


def header_stamp_ns(data: bytes | memoryview) -> int | None:
    """The header stamp of a CDR message that starts with a ``std_msgs/Header``, in ns.

    Returns None when the bytes are not plain CDR (another encapsulation, or too short):
    decode the message then. A nanosecond field of 10**9 or more is not a valid stamp.
    """
    head = bytes(data[:12])
    if len(head) < 12 or head[:2] not in (_CDR_BE, _CDR_LE):
        return None
    sec, nanosec = (_LE if head[:2] == _CDR_LE else _BE).unpack_from(head, 4)
    if nanosec >= _NS_PER_S:
        return None
    return int(sec) * _NS_PER_S + int(nanosec)


def check_stamp_order(stamps: Sequence[int], topic: str, source: str) -> None:
    """Refuse pose stamps that go backwards (the pose-matching rule needs them sorted).

    Raises:
        LogFormatError: naming the first backward step and how many there are.
    """
    back = [i for i in range(len(stamps) - 1) if stamps[i + 1] < stamps[i]]
    if back:
        i = back[0]
        raise LogFormatError(
            f"Pose topic {topic!r} in {source} has non-monotonic stamps: message {i + 1}"
            f" at {int(stamps[i + 1])} ns comes after {int(stamps[i])} ns"
            f" ({len(back)} backward steps). Poses must be in stamp order; re-stamp"
            " or sort the odometry before importing."
        )
