"""Atomic writes: outputs get the mode a plain ``open(path, "w")`` gives them, the folder
is fsynced after the rename, and a failed write leaves nothing behind."""

from __future__ import annotations

import errno
import os
import stat
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest

from avlogs.io import FlightWriter
from avlogs.io.atomic import (
    atomic_path,
    commit_dir,
    commit_file,
    fsync_dir,
    make_temp_dir,
    new_file_mode,
    write_atomic,
)
from avlogs.types import FlightKind, FlightMeta, FlightSource

UMASKS = [0o022, 0o027]


def mode_of(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.fixture(params=UMASKS, ids=lambda u: f"umask-{u:03o}")
def umask(request: pytest.FixtureRequest) -> Iterator[int]:
    """Run the test under a umask, restoring the process's own afterwards."""
    old = os.umask(request.param)
    try:
        yield request.param
    finally:
        os.umask(old)


def test_write_atomic_gives_the_mode_of_a_plain_open(tmp_path: Path, umask: int):
    out = write_atomic(tmp_path / "report.json", "{}")
    assert out.read_text() == "{}"
    assert mode_of(out) == 0o666 & ~umask
    with open(tmp_path / "plain.json", "w") as f:  # the reference: what any tool gets
        f.write("{}")
    assert mode_of(out) == mode_of(tmp_path / "plain.json")
    assert new_file_mode(tmp_path) == 0o666 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain.json", "report.json"]


def test_atomic_path_with_a_third_party_writer(tmp_path: Path, umask: int):
    with atomic_path(tmp_path / "views.npz", ".npz") as tmp:
        np.savez(tmp, a=np.arange(3))
    assert mode_of(tmp_path / "views.npz") == 0o666 & ~umask
    with np.load(tmp_path / "views.npz") as z:
        np.testing.assert_array_equal(z["a"], np.arange(3))


def test_a_flight_log_gets_the_mode_of_a_plain_open(tmp_path: Path, umask: int):
    meta = FlightMeta("f", "pen", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(tmp_path / "f.mcap", meta) as w:
        w.add_cmd_vel(1_000, (0.0, 0.0, 0.0))
    assert mode_of(tmp_path / "f.mcap") == 0o666 & ~umask


def test_a_committed_folder_gets_the_mode_of_mkdir(tmp_path: Path, umask: int):
    target = tmp_path / "cache" / "key"
    tmp = make_temp_dir(target)
    (tmp / "index.json").write_text("{}")
    assert commit_dir(tmp, target) == target
    assert mode_of(target) == 0o777 & ~umask
    assert mode_of(target / "index.json") == 0o666 & ~umask
    assert [p.name for p in target.parent.iterdir()] == ["key"]


def test_an_existing_file_keeps_its_mode(tmp_path: Path, umask: int):
    target = tmp_path / "summary.json"
    target.write_text("old")
    target.chmod(0o640)
    write_atomic(target, "new")
    assert target.read_text() == "new" and mode_of(target) == 0o640
    target.chmod(0o4755)  # a set-id bit is not carried over, as on a rewrite in place
    write_atomic(target, "newer")
    assert mode_of(target) == 0o755


def test_commit_file_of_a_file_someone_else_created(tmp_path: Path, umask: int):
    part = tmp_path / "part.rrd"
    part.write_bytes(b"rrd")
    part.chmod(0o600)  # what tempfile.mkstemp (or a library) may have used
    commit_file(part, tmp_path / "view.rrd")
    assert mode_of(tmp_path / "view.rrd") == 0o666 & ~umask and not part.exists()


@pytest.fixture
def fsyncs(monkeypatch: pytest.MonkeyPatch) -> list[tuple[bool, int]]:
    """Record (is a folder, inode) of every fd passed to os.fsync (which still runs)."""
    calls: list[tuple[bool, int]] = []
    real = os.fsync

    def recording(fd: int) -> None:
        st = os.fstat(fd)
        calls.append((stat.S_ISDIR(st.st_mode), st.st_ino))
        real(fd)

    monkeypatch.setattr(os, "fsync", recording)
    return calls


@pytest.mark.parametrize(
    "write",
    [
        lambda p: write_atomic(p, b"data"),
        lambda p: FlightWriter(
            p, FlightMeta("f", "pen", FlightKind.FREE_FLIGHT, FlightSource.SIM)
        ).close(),
    ],
    ids=["write_atomic", "FlightWriter"],
)
def test_the_file_then_its_folder_are_fsynced(
    tmp_path: Path, fsyncs: list[tuple[bool, int]], write: Callable[[Path], object]
):
    target = tmp_path / "out" / "f.mcap"
    target.parent.mkdir()
    write(target)
    assert fsyncs == [(False, target.stat().st_ino), (True, target.parent.stat().st_ino)]


def test_fsync_dir_is_skipped_where_the_platform_cannot(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
):
    def refuse(fd: int) -> None:
        raise OSError(errno.EINVAL, "Invalid argument")

    monkeypatch.setattr(os, "fsync", refuse)
    fsync_dir(tmp_path)  # no error: some file systems cannot fsync a folder

    real_open = os.open

    def no_dir_open(path: object, flags: int, *args: object) -> int:
        if Path(str(path)) == tmp_path:
            raise PermissionError(errno.EACCES, "Permission denied")  # as on Windows
        return real_open(path, flags, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(os, "open", no_dir_open)
    fsync_dir(tmp_path)


def test_fsync_dir_reports_a_real_failure(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    def fail(fd: int) -> None:
        raise OSError(errno.EIO, "Input/output error")

    monkeypatch.setattr(os, "fsync", fail)
    with pytest.raises(OSError, match="Input/output error"):
        fsync_dir(tmp_path)


def test_a_failed_write_leaves_no_temporary_file(tmp_path: Path):
    target = tmp_path / "results.parquet"
    with pytest.raises(RuntimeError, match="boom"), atomic_path(target) as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []
    target.write_text("old")
    with pytest.raises(RuntimeError, match="boom"), atomic_path(target, ".csv") as tmp:
        tmp.write_text("half")
        raise RuntimeError("boom")
    assert [p.name for p in tmp_path.iterdir()] == ["results.parquet"]
    assert target.read_text() == "old"


def test_a_failed_rename_leaves_no_temporary_file(tmp_path: Path):
    (tmp_path / "taken").mkdir()  # a folder where the file should go: the rename fails
    with pytest.raises(IsADirectoryError):
        write_atomic(tmp_path / "taken", "data")
    assert [p.name for p in tmp_path.iterdir()] == ["taken"]
