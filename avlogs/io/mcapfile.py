"""The MCAP file under a flight log: its magic, reads bounded to the file, and what
counts as damage.

Every read of a flight log opens the file through :func:`open_reader`. What ``mcap``
raises on damaged bytes is translated into :class:`~avlogs.errors.LogFormatError`
(:class:`~avlogs.errors.LogTruncatedError` for a cut file) by :func:`mcap_errors` and
:func:`guarded`, around the calls into ``mcap`` only; any other exception is a bug and
keeps its type.
"""

from __future__ import annotations

import contextlib
import io
import os
import struct
from collections.abc import Iterator
from pathlib import Path
from typing import Final, TypeVar

import zstandard
from mcap.exceptions import McapError, RecordLengthLimitExceeded
from mcap.reader import SeekingReader
from mcap.stream_reader import CRCValidationError
from mcap.summary import Summary

from avlogs.errors import LogError, LogFormatError, LogTruncatedError
from avlogs.io import schema as s

__all__ = ["MCAP_DAMAGE", "check_file", "check_summary", "guarded", "mcap_errors", "open_reader"]

T = TypeVar("T")

#: Smallest complete MCAP file: magic, footer record (opcode, length, 20 bytes), magic.
_MIN_MCAP_BYTES: Final = 2 * len(s.MCAP_MAGIC) + 1 + 8 + 20

#: What ``mcap``'s reader raises on bytes that are not valid MCAP: its own errors
#: (``EndOfFile``, ``InvalidMagic``, ``RecordLengthLimitExceeded``, ...), a chunk whose
#: CRC fails, a record cut short inside a field (``struct.error``), a string field that
#: is not UTF-8, a record length inside a chunk too large for any buffer
#: (``OverflowError``), an id the summary does not define (``KeyError`` from its look-ups
#: of channels and schemas), and a compressed chunk that does not decompress (``lz4``
#: reports a bare ``RuntimeError``). Caught around calls into ``mcap`` only.
MCAP_DAMAGE: Final = (
    McapError,
    CRCValidationError,
    struct.error,
    UnicodeDecodeError,
    OverflowError,
    KeyError,
    zstandard.ZstdError,
    RuntimeError,
)


def check_file(path: Path) -> int:
    """Check that ``path`` looks like a complete MCAP file; return its size."""
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            head = f.read(len(s.MCAP_MAGIC))
            f.seek(max(0, size - len(s.MCAP_MAGIC)))
            tail = f.read(len(s.MCAP_MAGIC))
    except FileNotFoundError as err:
        raise LogError(f"Flight log {path} does not exist. Check the path.") from err
    except IsADirectoryError as err:
        raise LogFormatError(
            f"{path} is a directory, not a flight log; pass an .mcap file"
            " (for a ROS 2 bag folder use `avlogs import`)."
        ) from err
    except OSError as err:
        raise LogError(f"Cannot read {path}: {err.strerror}.") from err
    if size == 0:
        raise LogFormatError(f"{path} is empty (0 bytes); expected an MCAP flight log.")
    if head != s.MCAP_MAGIC:
        raise LogFormatError(
            f"{path} is not an MCAP file (starts with {head[:8]!r}, expected the MCAP magic"
            f" {s.MCAP_MAGIC!r}). Pass an .mcap flight log."
        )
    if size < _MIN_MCAP_BYTES or tail != s.MCAP_MAGIC:
        raise LogTruncatedError(
            f"{path} looks truncated: it starts as MCAP but has no footer ({size} bytes, ends"
            f" with {tail!r}). Salvage its complete chunks with"
            f" `avlogs recover {path} --out FIXED.mcap`."
        )
    return size


class _LogFile(io.BufferedReader):
    """A log opened for ``mcap``, whose reads and seeks stop at the end of the file.

    Lengths and offsets in a damaged file can be anything up to 2**64; passed to the OS
    as they are, they fail far from the damage (``MemoryError`` allocating a read buffer,
    ``OverflowError``, ``OSError`` seeking). Clamped to the file, they run into its end,
    which ``mcap`` reports as damage (``EndOfFile``, ``struct.error``).
    """

    def __init__(self, path: Path) -> None:
        super().__init__(io.FileIO(path, "rb"))
        self._size = os.fstat(self.fileno()).st_size

    def read(self, size: int | None = -1, /) -> bytes:
        if size is None or size < 0 or size > self._size:
            size = self._size
        return super().read(size)

    def seek(self, offset: int, whence: int = os.SEEK_SET, /) -> int:
        if whence == os.SEEK_CUR:
            offset, whence = self.tell() + offset, os.SEEK_SET
        elif whence == os.SEEK_END:
            offset, whence = self._size + offset, os.SEEK_SET
        return super().seek(min(max(offset, 0), self._size), whence)


def open_reader(path: Path, validate_crcs: bool) -> tuple[_LogFile, SeekingReader]:
    """Open ``path`` and an ``mcap`` reader on it (which checks the magic)."""
    try:
        f = _LogFile(path)
    except OSError as err:
        raise LogError(f"Cannot read {path}: {err.strerror}.") from err
    try:
        with mcap_errors(path):
            return f, SeekingReader(f, validate_crcs=validate_crcs)
    except BaseException:
        f.close()
        raise


def _translate(err: Exception, path: Path) -> LogError:
    if isinstance(err, OSError):
        return LogError(f"Cannot read {path}: {err.strerror or err}.")
    if isinstance(err, RecordLengthLimitExceeded):
        return LogTruncatedError(
            f"{path} looks truncated or corrupt ({type(err).__name__}: {err}). Salvage it with"
            f" `avlogs recover {path} --out FIXED.mcap`."
        )
    if isinstance(err, CRCValidationError):
        return LogFormatError(
            f"{path}: a chunk fails its CRC check ({err}). The file is corrupt; try"
            f" `avlogs recover {path} --out FIXED.mcap`, which keeps the intact chunks."
        )
    return LogFormatError(
        f"{path} is a damaged MCAP file ({type(err).__name__}: {err}). Try"
        f" `avlogs recover {path} --out FIXED.mcap`."
    )


@contextlib.contextmanager
def mcap_errors(path: Path) -> Iterator[None]:
    """Translate what ``mcap`` raises on a damaged file (or a failing disk) in the block."""
    try:
        yield
    except (*MCAP_DAMAGE, OSError) as err:
        raise _translate(err, path) from err


def guarded(items: Iterator[T], path: Path) -> Iterator[T]:
    """Yield from ``mcap``'s iterator ``items``, translating what it raises on damage.

    Only the step into ``mcap`` (``next``) is guarded: an exception raised by whoever
    consumes the items is not caught here.
    """
    while True:
        try:
            item = next(items)
        except StopIteration:
            return
        except (*MCAP_DAMAGE, OSError) as err:
            raise _translate(err, path) from err
        yield item


def check_summary(path: Path, summary: Summary, size: int) -> None:
    """Refuse a summary whose chunk index points outside the file or at unknown ids."""
    for channel in summary.channels.values():
        if channel.schema_id and channel.schema_id not in summary.schemas:
            raise LogFormatError(
                f"{path}: channel {channel.id} ({channel.topic!r}) names schema"
                f" {channel.schema_id}, which the summary does not define (it has"
                f" {sorted(summary.schemas)}). The summary is damaged; rewrite the file with"
                f" `avlogs recover {path} --out FIXED.mcap`."
            )
    for ci in summary.chunk_indexes:
        end = ci.chunk_start_offset + ci.chunk_length
        if ci.chunk_start_offset < len(s.MCAP_MAGIC) or end > size:
            raise LogFormatError(
                f"{path}: its chunk index points at bytes {ci.chunk_start_offset}..{end}, outside"
                f" the file ({size} bytes). The summary is damaged; rewrite the file with"
                f" `avlogs recover {path} --out FIXED.mcap`."
            )
        unknown = sorted(set(ci.message_index_offsets) - set(summary.channels))
        if unknown:
            raise LogFormatError(
                f"{path}: its chunk index names channels {unknown} that the summary does not"
                f" define (it has {sorted(summary.channels)}). The summary is damaged; rewrite"
                f" the file with `avlogs recover {path} --out FIXED.mcap`."
            )
