"""Every bad-input path of the reader: one clear error naming the file and what to do."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap.writer import Writer

from avlogs.cli.main import main
from avlogs.errors import LogError, LogFormatError, LogTruncatedError, TopicNotFoundError
from avlogs.io import FlightWriter, open_flight, partial_path, poses
from avlogs.io.codec import msgdef, typestore
from avlogs.io.schema import (
    MCAP_MAGIC,
    TOPIC_IMAGE,
    TOPIC_POSE,
    TYPE_COMPRESSED_IMAGE,
    TYPE_STRING,
)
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


# Damage inside a file that starts and ends well: a clean LogFormatError, never a
# MemoryError, KeyError or struct.error from deep inside mcap.
def _summary(path: Path):
    with open(path, "rb") as f:
        return make_reader(f).get_summary()


def _patched(path: Path, at: int, value: bytes) -> Path:
    data = bytearray(path.read_bytes())
    data[at : at + len(value)] = value
    bad = path.with_name("damaged.mcap")
    bad.write_bytes(bytes(data))
    return bad


def _summary_record(path: Path, opcode: int) -> int:
    """Offset of the body of the first summary record with ``opcode``."""
    data = path.read_bytes()
    (pos,) = struct.unpack_from("<Q", data, len(data) - 8 - 20)  # footer: summary_start
    while data[pos] != opcode:
        pos += 9 + struct.unpack_from("<Q", data, pos + 1)[0]
    return pos + 9


def test_corrupt_chunk_fails_crc(make_flight, tmp_path):
    wf = make_flight(n=10)
    data = bytearray(wf.path.read_bytes())
    jpeg = wf.jpegs[5]
    at = data.find(jpeg)
    assert at > 0
    data[at + len(jpeg) // 2] ^= 0xFF
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    with pytest.raises(LogFormatError, match=r"bad\.mcap: a chunk fails its CRC check.*recover"):
        list(open_flight(bad).iter_frames(decode=False))
    # Without CRC checks the flipped byte goes through unnoticed (it is JPEG payload).
    frames = list(open_flight(bad, validate_crcs=False).iter_frames(decode=False))
    assert frames[5].data != jpeg


@pytest.mark.parametrize("validate_crcs", [True, False])
def test_chunk_length_field_damaged(make_flight, validate_crcs: bool):
    """A chunk claiming 2**62 bytes of records: mcap would allocate them; we stop at EOF."""
    wf = make_flight(n=10)
    chunk = _summary(wf.path).chunk_indexes[0].chunk_start_offset
    # Chunk record: opcode, length, start, end, uncompressed size, CRC, compression "", size.
    records_length_at = chunk + 9 + 8 + 8 + 8 + 4 + 4
    bad = _patched(wf.path, records_length_at, struct.pack("<Q", 2**62))
    flight = open_flight(bad, validate_crcs=validate_crcs)
    with pytest.raises(LogFormatError, match=r"damaged\.mcap.*(CRC|damaged MCAP).*avlogs recover"):
        list(flight.iter_frames(decode=False))


def test_record_inside_a_chunk_claims_2_to_the_63_bytes(make_flight):
    """Unchecked (no CRC), an inner record too long for any buffer is still damage."""
    wf = make_flight(n=3)
    chunk = _summary(wf.path).chunk_indexes[0].chunk_start_offset
    first_record = chunk + 9 + 8 + 8 + 8 + 4 + 4 + 8  # after the header, "" and the size
    bad = _patched(wf.path, first_record, struct.pack("<BQ", 0x7F, 2**63))
    flight = open_flight(bad, validate_crcs=False)
    with pytest.raises(LogFormatError, match=r"damaged MCAP file \(OverflowError: .*recover"):
        list(flight.iter_frames(decode=False))


def test_footer_points_past_the_end(make_flight):
    wf = make_flight(n=3)
    size = wf.path.stat().st_size
    bad = _patched(wf.path, size - 8 - 20, struct.pack("<Q", 2**62))  # summary_start
    with pytest.raises(LogFormatError, match=r"damaged\.mcap is a damaged MCAP file \(EndOfFile"):
        open_flight(bad)


def test_chunk_index_points_outside_the_file(make_flight):
    wf = make_flight(n=3)
    body = _summary_record(wf.path, 0x08)  # chunk index: start, end, chunk start offset, ...
    bad = _patched(wf.path, body + 16, struct.pack("<Q", 2**40))
    with pytest.raises(
        LogFormatError, match=r"chunk index points at bytes 1099511627776\.\..*outside the file"
    ):
        open_flight(bad)


def test_chunk_index_names_an_unknown_channel(make_flight):
    wf = make_flight(n=3)
    body = _summary_record(wf.path, 0x08)
    # After start, end, offset, length (8 bytes each): the map's byte length (4), then
    # channel id (2) → message index offset (8).
    bad = _patched(wf.path, body + 32 + 4, struct.pack("<H", 999))
    with pytest.raises(LogFormatError, match=r"chunk index names channels \[999\] that the summ"):
        open_flight(bad)


def test_too_short_for_a_footer(tmp_path: Path):
    p = tmp_path / "tiny.mcap"
    p.write_bytes(MCAP_MAGIC + b"\x00" * 10 + MCAP_MAGIC)
    with pytest.raises(LogTruncatedError, match=r"tiny\.mcap looks truncated.*\(26 bytes"):
        open_flight(p)


def _raw_log(path: Path, messages: list[tuple[str, str, bytes]]) -> Path:
    """A log of ``(topic, type, CDR bytes)`` messages, written as is (no encoding)."""
    with open(path, "wb") as f:
        w = Writer(f)
        w.start(profile="ros2", library="test")
        channels: dict[str, int] = {}
        for i, (topic, typename, data) in enumerate(messages):
            if topic not in channels:
                text = msgdef(typename) if typename in typestore().types else "int32 x"
                sid = w.register_schema(typename, "ros2msg", text.encode())
                channels[topic] = w.register_channel(topic, "cdr", sid)
            w.add_message(channels[topic], T0_NS + i, data, T0_NS + i)
        w.finish()
    return path


def test_cdr_that_does_not_decode(tmp_path: Path):
    p = _raw_log(tmp_path / "cdr.mcap", [(TOPIC_IMAGE, TYPE_COMPRESSED_IMAGE, b"\x00\x01\x00\x00")])
    with pytest.raises(
        LogFormatError,
        match=r"A sensor_msgs/msg/CompressedImage message in .*cdr\.mcap cannot be decoded"
        r" \(Could not deserialize.*avlogs recover",
    ):
        next(open_flight(p).iter_frames())


def test_type_the_typestore_does_not_know(tmp_path: Path):
    p = _raw_log(tmp_path / "odd.mcap", [("/odd", "acme_msgs/msg/Thing", b"\x00\x01\x00\x00")])
    with pytest.raises(
        LogFormatError, match=r"type 'acme_msgs/msg/Thing', which the ROS 2 \(Humble\) typestore"
    ):
        list(open_flight(p).iter_messages())


def test_frame_without_image_bytes(tmp_path: Path):
    meta = FlightMeta("empty-frame", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    p = tmp_path / "empty.mcap"
    with FlightWriter(p, meta) as w:
        w.add_frame(T0_NS, b"")
    flight = open_flight(p)
    with pytest.raises(LogFormatError, match=r"Frame at log time \d+ ns in .*\(0 bytes; OpenCV"):
        next(flight.iter_frames())
    with pytest.raises(LogFormatError, match=r"\(0 bytes; OpenCV"):
        flight.frame_at(T0_NS)


def test_pose_topic_of_another_type(tmp_path: Path):
    meta = FlightMeta("odd-pose", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    p = tmp_path / "pose.mcap"
    with FlightWriter(p, meta) as w:
        w.add_frame(T0_NS, b"jpeg")
        w.add_message(TOPIC_POSE, TYPE_STRING, typestore().types[TYPE_STRING](data="x"), T0_NS)
    flight = open_flight(p)
    message = r"Pose topic '/camera/pose' in .*pose\.mcap has type 'std_msgs/msg/String'"
    with pytest.raises(LogFormatError, match=message):
        flight.read_poses()
    with pytest.raises(LogFormatError, match=message):
        next(flight.iter_frames(decode=False))
    with pytest.raises(LogFormatError, match=message):
        flight.frame_at(T0_NS, decode=False)


@pytest.mark.parametrize("bug", [KeyError, IndexError, AssertionError, ValueError])
@pytest.mark.parametrize("decode", [False, True])
def test_our_own_bugs_are_not_reported_as_damage(make_flight, monkeypatch, bug, decode):
    """Only errors raised inside mcap, the CDR decoder or libjpeg mean a damaged file."""
    wf = make_flight(n=3)

    def broken(*args, **kwargs):
        raise bug("a bug in avlogs")

    monkeypatch.setattr(poses, "match_pose", broken)
    with pytest.raises(bug, match="a bug in avlogs"):
        list(open_flight(wf.path).iter_frames(decode=decode))
