"""A fast path for reading one channel's messages straight from uncompressed chunks.

The ``mcap`` package's seeking reader parses every record of every chunk into objects
and merges them through a heap; for camera frames that costs more than the CDR decode.
Where a log allows it — chunks uncompressed and, among those holding the channel, in
non-overlapping time order, as :class:`avlogs.io.FlightWriter` writes them — this module
walks the chunk index from the summary, reads each chunk once, checks its CRC, and
slices out the messages of the wanted channels. Within a chunk, messages are ordered by
log time (stable), so the output order equals the ``mcap`` reader's log-time order.
Anything else falls back to the ``mcap`` reader (see :meth:`avlogs.io.Flight.iter_raw`).
"""

from __future__ import annotations

import itertools
import struct
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from avlogs.errors import LogFormatError

__all__ = ["ChunkRef", "RawMessage", "can_fast_read", "iter_chunk_messages"]

_OP_CHUNK = 0x06
_OP_MESSAGE = 0x05
_U64 = struct.Struct("<Q")
_REC_HEAD = struct.Struct("<BQ")  # opcode, length
_CHUNK_HEAD = struct.Struct("<QQQI")  # start, end, uncompressed size, crc
_MSG_HEAD = struct.Struct("<HIQQ")  # channel, sequence, log time, publish time


@dataclass(frozen=True, slots=True)
class ChunkRef:
    """Where a chunk is and what it holds (from the summary's chunk index)."""

    offset: int
    length: int
    start_ns: int
    end_ns: int
    compression: str
    channel_ids: frozenset[int]


@dataclass(frozen=True, slots=True)
class RawMessage:
    """One message as stored: channel, times and CDR payload."""

    channel_id: int
    log_time_ns: int
    publish_time_ns: int
    data: bytes


def can_fast_read(chunks: tuple[ChunkRef, ...], channel_ids: frozenset[int]) -> bool:
    """Whether :func:`iter_chunk_messages` yields log-time order for ``channel_ids``."""
    mine = [c for c in chunks if c.channel_ids & channel_ids]
    if any(c.compression for c in mine):
        return False
    mine.sort(key=lambda c: c.offset)
    return all(a.end_ns <= b.start_ns for a, b in itertools.pairwise(mine))


def iter_chunk_messages(
    path: Path,
    chunks: tuple[ChunkRef, ...],
    channel_ids: frozenset[int],
    validate_crcs: bool = True,
    start_ns: int | None = None,
    end_ns: int | None = None,
    checked: set[int] | None = None,
) -> Iterator[RawMessage]:
    """Yield the messages of ``channel_ids`` from the uncompressed chunks, in log time.

    ``start_ns`` is inclusive, ``end_ns`` exclusive; chunks outside are not read.
    ``checked`` holds offsets of chunks whose CRC already passed (in an earlier pass of
    the same operation); they are not checked again, and newly checked ones are added.
    """
    lo = -1 if start_ns is None else start_ns
    hi = 2**64 if end_ns is None else end_ns
    mine = sorted(
        (c for c in chunks if c.channel_ids & channel_ids and c.end_ns >= lo and c.start_ns < hi),
        key=lambda c: c.offset,
    )
    with open(path, "rb") as f:
        for chunk in mine:
            f.seek(chunk.offset)
            raw = f.read(chunk.length)
            if len(raw) != chunk.length:
                raise LogFormatError(
                    f"{path}: chunk at byte {chunk.offset} is cut short ({len(raw)} of"
                    f" {chunk.length} bytes). Try `avlogs recover {path} --out FIXED.mcap`."
                )
            check = validate_crcs and (checked is None or chunk.offset not in checked)
            for m in _messages(memoryview(raw), chunk, channel_ids, check, path):
                if lo <= m.log_time_ns < hi:
                    yield m
            if check and checked is not None:
                checked.add(chunk.offset)


def _messages(
    buf: memoryview,
    chunk: ChunkRef,
    channel_ids: frozenset[int],
    validate_crcs: bool,
    path: Path,
) -> list[RawMessage]:
    op, _ = _REC_HEAD.unpack_from(buf, 0)
    if op != _OP_CHUNK:
        raise LogFormatError(
            f"{path}: the index points at byte {chunk.offset}, which is no chunk (opcode"
            f" {op:#x}). The file is damaged; try `avlogs recover`."
        )
    pos = _REC_HEAD.size
    _, _, size, crc = _CHUNK_HEAD.unpack_from(buf, pos)
    pos += _CHUNK_HEAD.size
    (clen,) = struct.unpack_from("<I", buf, pos)
    pos += 4 + clen
    (rlen,) = _U64.unpack_from(buf, pos)
    pos += 8
    records = buf[pos : pos + rlen]
    if validate_crcs and crc != 0 and zlib.crc32(records) != crc:
        raise LogFormatError(
            f"{path}: chunk at byte {chunk.offset} fails its CRC check (stored {crc:#010x})."
            f" The file is corrupt; try `avlogs recover {path} --out FIXED.mcap`."
        )
    out: list[RawMessage] = []
    p, end = 0, len(records)
    head, msg_head = _REC_HEAD, _MSG_HEAD
    while p < end:
        op, length = head.unpack_from(records, p)
        p += head.size
        if op == _OP_MESSAGE:
            channel, _, log_time, publish_time = msg_head.unpack_from(records, p)
            if channel in channel_ids:
                payload = records[p + msg_head.size : p + length].tobytes()
                out.append(RawMessage(channel, log_time, publish_time, payload))
        p += length
    if size and end != size:
        raise LogFormatError(f"{path}: chunk at byte {chunk.offset} has a bad size field.")
    out.sort(key=lambda m: m.log_time_ns)
    return out
