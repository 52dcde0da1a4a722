"""Salvage a truncated or damaged MCAP file into a valid, indexed one.

Real logs end early (battery, crash, a copy cut short), and an interrupted
:class:`~avlogs.io.FlightWriter` leaves a ``.partial`` file. :func:`recover` walks the
file's records from the start without any index (the non-seeking way), keeps every
schema, channel and metadata record and every message of every complete chunk whose
CRC holds, skips a chunk that fails its CRC, stops at the first record that runs past
the end of the file, and rewrites what it found as a new file (atomically) with a
summary and indexes. The report says how many messages were kept per topic and where
the damage starts.

The file is streamed: one record is in memory at a time (a chunk: 1 MiB by default),
records that are not kept are skipped with a seek, and messages whose channel is not
known yet wait in a temporary file beside the output once they outgrow a few MB. So
memory stays flat however long the log is.
"""

from __future__ import annotations

import os
import stat
import struct
import tempfile
from collections import Counter
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import IO, Final

import zstandard
from mcap.data_stream import ReadDataStream
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Header, Message, Metadata, Schema
from mcap.stream_reader import breakup_chunk
from mcap.writer import CompressionType, Writer

from avlogs.errors import LogError, LogFormatError
from avlogs.io import schema as s
from avlogs.io.atomic import commit_file
from avlogs.io.writer import DEFAULT_CHUNK_SIZE_BYTES, partial_path

__all__ = ["RecoverReport", "recover"]

_REC = struct.Struct("<BQ")
_CHUNK_KINDS: dict[type, str] = {Schema: "schema", Channel: "channel", Message: "message"}

#: What parsing a damaged record raises: mcap's errors (``EndOfFile`` for a field cut
#: short), a failed CRC and bad UTF-8 (both ``ValueError``), a length too large for any
#: buffer (``OverflowError``), ``struct.error``; and for compressed chunks zstandard's
#: error and lz4's bare ``RuntimeError``.
_PARSE_ERRORS: Final = (
    McapError,
    ValueError,
    OverflowError,
    struct.error,
    zstandard.ZstdError,
    RuntimeError,
)

#: Records whose body is parsed; every other record is skipped without reading it.
_PARSED: Final = frozenset(
    {Opcode.HEADER, Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE, Opcode.METADATA, Opcode.CHUNK}
)

#: Messages waiting for their channel stay in memory up to this size, then go to disk.
_ORPHAN_SPOOL_BYTES: Final = 8 * 2**20
_ORPHAN = struct.Struct("<HIQQQ")  # channel id, sequence, log time, publish time, data size


@dataclass(frozen=True, slots=True)
class RecoverReport:
    """What :func:`recover` found and kept.

    Attributes:
        source: The damaged file.
        out: The file written.
        size_bytes: Size of the damaged file.
        complete: Whether the file ended with a valid footer (nothing was cut).
        damage_offset: Byte offset of the first damaged or cut record (None if none).
        damage: What was wrong there.
        chunks_kept: Complete chunks whose messages were kept.
        chunks_dropped: Chunks skipped (CRC mismatch, undecodable).
        messages: Topic → messages kept.
        metadata: Names of the metadata records kept.
        lost_messages: Messages of complete chunks whose channel definition was lost.
    """

    source: Path
    out: Path
    size_bytes: int
    complete: bool
    damage_offset: int | None
    damage: str
    chunks_kept: int
    chunks_dropped: int
    messages: dict[str, int] = field(default_factory=dict)
    metadata: tuple[str, ...] = ()
    lost_messages: int = 0

    @property
    def message_count(self) -> int:
        """Messages kept, all topics."""
        return sum(self.messages.values())


def _stream(data: bytes) -> ReadDataStream:
    return ReadDataStream(BytesIO(data))


class _Rewriter:
    """Copies schemas, channels, messages and metadata into a new file, renumbering."""

    def __init__(self, out: Path, header: Header | None) -> None:
        self.out = out
        self.partial = partial_path(out)
        self.file = open(self.partial, "wb")  # noqa: SIM115 - closed in finish()/abort()
        self.mode = stat.S_IMODE(os.fstat(self.file.fileno()).st_mode)  # a plain open()'s
        self.writer = Writer(
            self.file, chunk_size=DEFAULT_CHUNK_SIZE_BYTES, compression=CompressionType.NONE
        )
        profile = header.profile if header else s.PROFILE
        library = header.library if header else s.LIBRARY_NAME
        self.writer.start(profile=profile, library=f"{library} (recovered by avlogs)")
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.schema_ids: dict[int, int] = {}
        self.channel_ids: dict[int, int] = {}
        self.counts: Counter[str] = Counter()
        # Messages whose channel is not known yet, in file order (see adopt_orphans).
        self.orphans = tempfile.SpooledTemporaryFile(  # noqa: SIM115 - closed in abort()
            max_size=_ORPHAN_SPOOL_BYTES, dir=str(out.parent), prefix=f".{out.name}.orphans."
        )
        self.orphan_count = 0
        self.done = False

    def schema(self, rec: Schema) -> None:
        self.schemas.setdefault(rec.id, rec)

    def channel(self, rec: Channel) -> None:
        self.channels.setdefault(rec.id, rec)

    def _channel_id(self, old: int) -> int | None:
        if old in self.channel_ids:
            return self.channel_ids[old]
        ch = self.channels.get(old)
        if ch is None:
            return None
        sid = 0
        if ch.schema_id:
            sc = self.schemas.get(ch.schema_id)
            if sc is None:
                return None
            if sc.id not in self.schema_ids:
                self.schema_ids[sc.id] = self.writer.register_schema(sc.name, sc.encoding, sc.data)
            sid = self.schema_ids[sc.id]
        new = self.writer.register_channel(ch.topic, ch.message_encoding, sid, dict(ch.metadata))
        self.channel_ids[old] = new
        return new

    def message(self, rec: Message) -> None:
        if not self._write(rec):
            self.orphans.write(
                _ORPHAN.pack(
                    rec.channel_id, rec.sequence, rec.log_time, rec.publish_time, len(rec.data)
                )
            )
            self.orphans.write(rec.data)
            self.orphan_count += 1

    def _write(self, rec: Message) -> bool:
        cid = self._channel_id(rec.channel_id)
        if cid is None:
            return False
        self.writer.add_message(cid, rec.log_time, rec.data, rec.publish_time, rec.sequence)
        self.counts[self.channels[rec.channel_id].topic] += 1
        return True

    def metadata(self, rec: Metadata) -> None:
        self.writer.add_metadata(rec.name, dict(rec.metadata))

    def adopt_orphans(self) -> int:
        """Write the messages whose channel turned up later; return how many stay lost."""
        lost = 0
        self.orphans.seek(0)
        for _ in range(self.orphan_count):
            channel_id, sequence, log_time, publish_time, size = _ORPHAN.unpack(
                self.orphans.read(_ORPHAN.size)
            )
            data = self.orphans.read(size)
            rec = Message(channel_id, log_time, data, publish_time, sequence)
            if not self._write(rec):
                lost += 1
        self.orphans.close()
        self.orphan_count = 0
        return lost

    def finish(self) -> None:
        self.writer.finish()  # type: ignore[no-untyped-call]
        self.file.close()
        commit_file(self.partial, self.out, mode=self.mode)
        self.done = True

    def abort(self) -> None:
        """Close and remove what was written; a no-op after :meth:`finish`."""
        self.orphans.close()
        self.file.close()
        if not self.done:
            self.partial.unlink(missing_ok=True)


def recover(
    source: str | os.PathLike[str], out: str | os.PathLike[str], *, validate_crcs: bool = True
) -> RecoverReport:
    """Salvage every complete, intact chunk of ``source`` into a valid file at ``out``.

    ``out`` appears only when complete (written as ``out.partial``, then renamed); on
    any error ``out`` is untouched and no ``.partial`` is left beside it.

    Raises:
        LogError: ``source`` cannot be read, ``out`` cannot be written, or ``out`` is
            ``source``.
        LogFormatError: ``source`` is not MCAP, or holds no message at all.
    """
    src, dst = Path(source), Path(out)
    if src.resolve() == dst.resolve():
        raise LogError(f"--out must differ from the damaged file {src}; choose a new path.")
    try:
        f = open(src, "rb")  # noqa: SIM115 - closed below, after the walk
    except FileNotFoundError as err:
        raise LogError(f"{src} does not exist. Check the path.") from err
    except OSError as err:
        raise LogError(f"Cannot read {src}: {err.strerror}.") from err
    with f:
        try:
            size = os.fstat(f.fileno()).st_size
            magic = f.read(len(s.MCAP_MAGIC))
        except OSError as err:
            raise LogError(f"Cannot read {src}: {err.strerror}.") from err
        if size < len(s.MCAP_MAGIC) or magic != s.MCAP_MAGIC:
            raise LogFormatError(
                f"{src} is not an MCAP file (no MCAP magic at its start); nothing to recover."
            )
        return _walk(src, dst, f, size, validate_crcs)


def _definitions(chunk_body: bytes) -> list[Schema | Channel]:
    """Schema and channel records of a chunk, read without its CRC (best effort)."""
    try:
        records = breakup_chunk(Chunk.read(_stream(chunk_body)), validate_crc=False)
    except _PARSE_ERRORS:
        return []
    return [r for r in records if isinstance(r, Schema | Channel)]


def _parse(op: int, body: bytes, length: int) -> Header | Schema | Channel | Message | Metadata:
    """Parse the body of a record of kind ``op`` (one of :data:`_PARSED` but CHUNK)."""
    rec: Header | Schema | Channel | Message | Metadata  # mcap's read() is untyped
    if op == Opcode.HEADER:
        rec = Header.read(_stream(body))
    elif op == Opcode.SCHEMA:
        rec = Schema.read(_stream(body))
    elif op == Opcode.CHANNEL:
        rec = Channel.read(_stream(body))
    elif op == Opcode.MESSAGE:
        rec = Message.read(_stream(body), length)
    else:
        rec = Metadata.read(_stream(body))
    return rec


def _walk(src: Path, dst: Path, f: IO[bytes], size: int, validate_crcs: bool) -> RecoverReport:
    """Walk the records of ``f`` (positioned after the magic) and rewrite what holds."""
    rewriters: list[_Rewriter] = []
    try:
        return _walk_records(src, dst, f, size, validate_crcs, rewriters)
    except OSError as err:
        raise LogError(f"Cannot recover {src} into {dst}: {err.strerror or err}.") from err
    finally:
        for rw in rewriters:
            rw.abort()  # no-op once finished; else nothing is left under dst or beside it


def _walk_records(
    src: Path,
    dst: Path,
    f: IO[bytes],
    size: int,
    validate_crcs: bool,
    rewriters: list[_Rewriter],
) -> RecoverReport:
    pos = len(s.MCAP_MAGIC)
    header: Header | None = None
    damage_offset: int | None = None
    damage = ""
    complete = False
    in_summary = False
    kept = dropped = 0
    metadata: list[str] = []
    pending: list[tuple[str, object]] = []  # records before the header is known
    rw: _Rewriter | None = None

    def start(header: Header | None) -> _Rewriter:
        rw = _Rewriter(dst, header)
        rewriters.append(rw)
        for kind, rec in pending:
            getattr(rw, kind)(rec)
        pending.clear()
        return rw

    def sink(kind: str, rec: object) -> None:
        nonlocal rw
        if rw is None:
            pending.append((kind, rec))
            return
        getattr(rw, kind)(rec)

    while True:
        head = f.read(_REC.size) if pos + _REC.size <= size else b""
        if len(head) < _REC.size:
            if not complete:
                damage_offset, damage = pos, "the file ends inside a record header"
            break
        op, length = _REC.unpack(head)
        body_start = pos + _REC.size
        wanted = op in _PARSED and not (in_summary and op not in (Opcode.SCHEMA, Opcode.CHANNEL))
        body = f.read(length) if wanted and body_start + length <= size else b""
        if body_start + length > size or (wanted and len(body) < length):
            damage_offset = pos
            damage = (
                f"a record (opcode {op:#04x}) of {length} bytes runs past the end of the"
                f" file ({size - body_start} bytes left)"
            )
            break
        if not wanted:
            f.seek(body_start + length)
        if op == Opcode.CHUNK and wanted:
            try:
                records = breakup_chunk(Chunk.read(_stream(body)), validate_crc=validate_crcs)
            except _PARSE_ERRORS as err:
                dropped += 1
                if damage_offset is None:
                    damage_offset, damage = pos, f"a chunk failed to decode ({err})"
                # Its schema and channel records may still be sound: later chunks need them.
                for d in _definitions(body):
                    sink("schema" if isinstance(d, Schema) else "channel", d)
            else:
                kept += 1
                for r in records:
                    what = _CHUNK_KINDS.get(type(r))
                    if what:
                        sink(what, r)
        elif wanted:
            try:
                rec = _parse(op, body, length)
            except _PARSE_ERRORS as err:
                damage_offset, damage = pos, f"a record could not be parsed ({err})"
                break
            if isinstance(rec, Header):
                if rw is None:  # a second header is damage: the first one stands
                    header = rec
                    rw = start(header)
            elif isinstance(rec, Metadata):
                metadata.append(rec.name)
                sink("metadata", rec)
            else:
                sink(_CHUNK_KINDS[type(rec)], rec)
        elif op == Opcode.DATA_END:
            complete = True  # the summary follows: only its definitions are read
            in_summary = True
        elif op == Opcode.FOOTER:
            break
        pos = body_start + length
    if rw is None:
        rw = start(header)
    lost = rw.adopt_orphans()
    if not rw.counts:
        where = f" (damage at byte {damage_offset}: {damage})" if damage_offset is not None else ""
        raise LogFormatError(
            f"{src} holds no complete message to recover{where}; its first chunk is cut or damaged."
        )
    try:
        rw.finish()
    except OSError as err:
        raise LogError(f"Cannot write {dst}: {err.strerror}.") from err
    return RecoverReport(
        source=src,
        out=dst,
        size_bytes=size,
        complete=complete and damage_offset is None,
        damage_offset=damage_offset,
        damage=damage,
        chunks_kept=kept,
        chunks_dropped=dropped,
        messages=dict(sorted(rw.counts.items())),
        metadata=tuple(metadata),
        lost_messages=lost,
    )
