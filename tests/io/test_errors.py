"""Every bad-input path of the reader: one clear error naming the file and what to do."""

from __future__ import annotations

from pathlib import Path

import pytest

from avlogs.cli.main import main
from avlogs.errors import LogError, LogFormatError, LogTruncatedError, TopicNotFoundError
from avlogs.io import FlightWriter, open_flight, partial_path
from avlogs.types import FlightKind, FlightMeta, FlightSource

from ..conftest import T0_NS


def test_not_mcap(tmp_path: Path):
    p = tmp_path / "notes.mcap"
    p.write_text("hello, this is text\n")
    with pytest.raises(LogFormatError, match=r"is not an MCAP file \(starts with b'hello, t'"):
        open_flight(p)


def test_empty(tmp_path: Path):
    p = tmp_path / "empty.mcap"
    p.write_bytes(b"")
    with pytest.raises(LogFormatError, match=r"is empty \(0 bytes\); expected an MCAP flight log"):
        open_flight(p)


def test_missing_file(tmp_path: Path):
    with pytest.raises(LogError, match=r"does not exist"):
        open_flight(tmp_path / "nope.mcap")


def test_directory(tmp_path: Path):
    with pytest.raises(LogFormatError, match=r"is a directory, not a flight log"):
        open_flight(tmp_path)


@pytest.mark.parametrize("keep", [0.3, 0.7, 0.999])
def test_truncated_suggests_recover(make_flight, keep: float):
    wf = make_flight(n=10)
    data = wf.path.read_bytes()
    cut = wf.path.with_name("cut.mcap")
    cut.write_bytes(data[: int(len(data) * keep)])
    with pytest.raises(LogTruncatedError, match=r"looks truncated.*avlogs recover .*cut\.mcap"):
        open_flight(cut)


def test_missing_image_topic_lists_topics(tmp_path: Path):
    meta = FlightMeta("poses-only", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    p = tmp_path / "poses.mcap"
    with FlightWriter(p, meta) as w:
        w.add_cmd_vel(T0_NS, (0.0, 0.1, 0.0))
    flight = open_flight(p)
    with pytest.raises(
        TopicNotFoundError,
        match=r"Topic '/camera/image/compressed' not in .*poses\.mcap; it has \['/cmd_vel'\]\."
        r" Pass --image-topic\.",
    ):
        next(flight.iter_frames())


def test_pose_stamps_going_backwards(make_flight):
    stamps = [T0_NS, T0_NS + 10, T0_NS + 5, T0_NS + 20]
    wf = make_flight(n=4, pose_stamps_ns=stamps)
    with pytest.raises(
        LogFormatError, match=r"non-monotonic stamps: message 2 at \d+ ns comes after"
    ):
        next(open_flight(wf.path).iter_frames())


def test_writer_is_atomic_on_error(tmp_path: Path):
    meta = FlightMeta("f", "pen", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    p = tmp_path / "f.mcap"
    with pytest.raises(RuntimeError, match="boom"), FlightWriter(p, meta) as w:
        w.add_cmd_vel(T0_NS, (0.0, 0.0, 0.0))
        assert partial_path(p).exists() and not p.exists()
        raise RuntimeError("boom")
    assert not p.exists() and not partial_path(p).exists()


# The same errors through the CLI: one `error:` line, exit code 2, no traceback.
@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", "is empty (0 bytes)"),
        (b"PK\x03\x04 zip file", "is not an MCAP file"),
        (b"\x89MCAP0\r\n\x01\x02\x03", "looks truncated"),
    ],
)
def test_cli_errors_are_one_line(tmp_path: Path, capsys, content: bytes, message: str):
    p = tmp_path / "bad.mcap"
    p.write_bytes(content)
    assert main(["info", str(p)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_cli_missing_topic(make_flight, capsys):
    wf = make_flight(n=2)
    assert main(["info", str(wf.path), "--image-topic", "/bebop/image_raw"]) == 0
    out = capsys.readouterr().out
    assert "frames:        0" in out
