"""Atomic file writes: a temporary file beside the target, fsynced, renamed, folder fsynced.

Every output of avlogs goes through here (flight logs too: :class:`~avlogs.io.FlightWriter`
writes a ``.partial`` file and hands it to :func:`commit_file`), so a crash never leaves
a half-written file under a final name, and a finished write survives a power cut: the
file's data is fsynced before the rename and its folder after it.

Outputs get the permissions a plain ``open(path, "w")`` would give them, not the 0600 of
:func:`tempfile.mkstemp`: a new file gets ``0o666`` less the umask (or what the folder's
default ACL says), and a file that already exists keeps its permission bits, as it
would when truncated and rewritten in place. Only the bits ``0o777`` are kept (the kernel
clears set-id bits on a rewrite too); the owner and extended attributes of a replaced
file are not carried over, and a symbolic link at the target is replaced, not followed.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import Final

__all__ = [
    "atomic_path",
    "commit_dir",
    "commit_file",
    "fsync_dir",
    "make_temp_dir",
    "new_file_mode",
    "write_atomic",
]

#: What ``open(path, "w")`` and ``mkdir`` ask the kernel for; it removes the umask.
_FILE_MODE: Final = 0o666
_DIR_MODE: Final = 0o777
_PERMISSION_BITS: Final = 0o777
_NAME_TRIES: Final = 100

#: ``errno`` values saying "this platform or file system cannot fsync a folder" (Windows
#: cannot open one; some file systems refuse the call). Anything else (EIO, ENOSPC) is a
#: real failure and propagates.
_NO_DIR_FSYNC: Final = frozenset(
    {errno.EINVAL, errno.EBADF, errno.EACCES, errno.EPERM, errno.EISDIR}
    | {errno.ENOTSUP, errno.EOPNOTSUPP}
)


def _temp_name(target: Path, suffix: str) -> Path:
    return target.with_name(f".{target.name}.{secrets.token_hex(4)}.tmp{suffix}")


def _create_temp_file(target: Path, suffix: str = "") -> tuple[Path, int]:
    """Create an empty, uniquely named file beside ``target``; return it and its mode.

    The file is created as ``open()`` creates one (asking for 0o666), so the kernel
    applies the umask (or the folder's default ACL) exactly as for any other new file.
    That is why nothing here reads the umask: ``os.umask`` can only be read by setting
    it, which is process-global and races with other threads creating files, and
    ``/proc/self/status`` exists only on Linux and ignores default ACLs.
    """
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
    for _ in range(_NAME_TRIES):
        tmp = _temp_name(target, suffix)
        try:
            fd = os.open(tmp, flags, _FILE_MODE)
        except FileExistsError:
            continue
        try:
            mode = stat.S_IMODE(os.fstat(fd).st_mode)
        finally:
            os.close(fd)
        return tmp, mode
    raise FileExistsError(
        errno.EEXIST, f"No free temporary name beside {target} after {_NAME_TRIES} tries"
    )


def new_file_mode(folder: str | os.PathLike[str]) -> int:
    """Return the permission bits ``open(path, "w")`` gives a new file in ``folder``.

    Found by creating (and removing) an empty file there, so the umask and any default
    ACL of the folder count, and the process umask is never touched.
    """
    probe, mode = _create_temp_file(Path(folder) / "mode-probe")
    probe.unlink(missing_ok=True)
    return mode


def _existing_mode(target: Path) -> int | None:
    try:
        st = os.stat(target)
    except OSError:
        return None
    return stat.S_IMODE(st.st_mode) & _PERMISSION_BITS if stat.S_ISREG(st.st_mode) else None


def fsync_dir(folder: str | os.PathLike[str]) -> None:
    """Flush a folder's entries (a rename into it) to disk.

    A no-op where the platform or file system cannot fsync a folder (Windows cannot
    open one); other errors (EIO, ENOSPC) propagate.
    """
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError as err:
        if err.errno in _NO_DIR_FSYNC:
            return
        raise
    try:
        os.fsync(fd)
    except OSError as err:
        if err.errno not in _NO_DIR_FSYNC:
            raise
    finally:
        os.close(fd)


def commit_file(
    tmp: str | os.PathLike[str], target: str | os.PathLike[str], *, mode: int | None = None
) -> Path:
    """Move the finished file ``tmp`` onto ``target`` durably; return ``target``.

    ``tmp`` gets its final permission bits (``target``'s own when it exists, else
    ``mode``, else :func:`new_file_mode` of its folder), is fsynced, renamed onto
    ``target`` (they must be on one file system: keep ``tmp`` beside ``target``) and the
    folder is fsynced.

    Args:
        tmp: The complete file, closed or at least flushed.
        target: Its final name.
        mode: Permission bits for a new ``target``, e.g. the mode ``tmp`` was created
            with by a plain ``open()``.
    """
    src, dst = Path(tmp), Path(target)
    final = _existing_mode(dst)
    if final is None:
        final = mode if mode is not None else new_file_mode(dst.parent)
    if stat.S_IMODE(os.stat(src).st_mode) != final:
        os.chmod(src, final)
    with open(src, "rb") as f:
        os.fsync(f.fileno())
    os.replace(src, dst)
    fsync_dir(dst.parent)
    return dst


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike[str], suffix: str = "") -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success move it onto ``target``.

    Write whatever you like to the yielded path (an empty file already exists there;
    ``suffix`` keeps an extension that a writer insists on, e.g. ``.npz`` or ``.png``).
    On success it is moved into place with :func:`commit_file` (permissions as
    ``open(target, "w")`` would leave them, data and folder fsynced). On an exception
    the temporary file is removed and ``target`` is untouched.
    """
    path = Path(target)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp, created_mode = _create_temp_file(path, suffix)
    try:
        yield tmp
        commit_file(tmp, path, mode=created_mode)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic(target: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` (bytes, or text as UTF-8) to ``target`` atomically."""
    with atomic_path(target) as tmp:
        if isinstance(data, str):
            tmp.write_text(data, encoding="utf-8")
        else:
            tmp.write_bytes(data)
    return Path(target)


def make_temp_dir(target: str | os.PathLike[str]) -> Path:
    """Create an empty, uniquely named folder beside ``target`` to fill and then commit.

    It is created as ``mkdir`` creates one (asking for 0o777, less the umask), not with
    the 0700 of :func:`tempfile.mkdtemp`, so once renamed it is as readable as any
    folder.
    """
    path = Path(target)
    path.parent.mkdir(parents=True, exist_ok=True)
    for _ in range(_NAME_TRIES):
        tmp = _temp_name(path, "")
        try:
            os.mkdir(tmp, _DIR_MODE)
        except FileExistsError:
            continue
        return tmp
    raise FileExistsError(
        errno.EEXIST, f"No free temporary name beside {path} after {_NAME_TRIES} tries"
    )


def commit_dir(tmp: str | os.PathLike[str], target: str | os.PathLike[str]) -> Path:
    """Move the finished folder ``tmp`` (from :func:`make_temp_dir`) onto ``target``.

    Every file directly in ``tmp`` and ``tmp`` itself are fsynced, then ``tmp`` is
    renamed onto ``target`` (which must be absent or an empty folder) and the parent
    folder is fsynced. Return ``target``.
    """
    src, dst = Path(tmp), Path(target)
    for entry in src.iterdir():
        if entry.is_file() and not entry.is_symlink():
            with open(entry, "rb") as f:
                os.fsync(f.fileno())
    fsync_dir(src)
    os.replace(src, dst)
    fsync_dir(dst.parent)
    return dst
