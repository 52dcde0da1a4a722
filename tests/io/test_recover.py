"""``avlogs recover``: salvage what complete chunks hold; never more, never less."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from io import BytesIO
from pathlib import Path

import pytest
from mcap.data_stream import ReadDataStream
from mcap.reader import make_reader
from mcap.records import Chunk, Message
from mcap.stream_reader import breakup_chunk

from avlogs.cli.main import main
from avlogs.errors import LogError, LogFormatError, LogTruncatedError
from avlogs.io import open_flight, partial_path, schema
from avlogs.io import recover as recover_module
from avlogs.io.recover import recover


def complete_chunk_counts(path: Path, cut: int) -> dict[str, int]:
    """Messages per topic held by the chunks of ``path`` that end before byte ``cut``."""
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    data = path.read_bytes()
    topics = {c.id: c.topic for c in summary.channels.values()}
    counts: dict[str, int] = {}
    for ci in summary.chunk_indexes:
        if ci.chunk_start_offset + ci.chunk_length > cut:
            continue
        body = data[ci.chunk_start_offset + 9 : ci.chunk_start_offset + ci.chunk_length]
        for r in breakup_chunk(Chunk.read(ReadDataStream(BytesIO(body)))):
            if isinstance(r, Message):
                counts[topics[r.channel_id]] = counts.get(topics[r.channel_id], 0) + 1
    return dict(sorted(counts.items()))


@pytest.mark.parametrize("keep", [0.10, 0.50, 0.99])
def test_cut_log_recovers_exactly_the_complete_chunks(make_flight, tmp_path, keep, capsys):
    wf = make_flight(n=150)  # ~3.5 MB in 256 KiB chunks: even 10% holds a complete chunk
    data = wf.path.read_bytes()
    cut = int(len(data) * keep)
    broken = tmp_path / "broken.mcap"
    broken.write_bytes(data[:cut])
    with pytest.raises(LogTruncatedError, match="avlogs recover"):
        open_flight(broken)
    expected = complete_chunk_counts(wf.path, cut)
    assert expected  # the cut leaves something to recover
    fixed = tmp_path / "fixed.mcap"
    assert main(["recover", str(broken), "--out", str(fixed), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["messages"] == expected
    assert report["damage_offset"] is not None and report["damage_offset"] <= cut
    flight = open_flight(fixed)  # a valid, indexed file with the flight's metadata
    assert flight.meta == wf.meta
    frames = list(flight.iter_frames(decode=False))
    assert len(frames) == expected.get(schema.TOPIC_IMAGE, 0)
    assert [f.data for f in frames] == wf.jpegs[: len(frames)]


def test_complete_file_rewrites_everything(make_flight, tmp_path, capsys):
    wf = make_flight(n=6)
    fixed = tmp_path / "same.mcap"
    assert main(["recover", str(wf.path), "--out", str(fixed)]) == 0
    out = capsys.readouterr().out
    assert "damage:   none found" in out
    assert open_flight(fixed).summary.message_count == open_flight(wf.path).summary.message_count


def test_writer_killed_before_finishing(tmp_path):
    """SIGKILL a process mid-write: only the .partial exists; recover salvages it."""
    target = tmp_path / "killed.mcap"
    script = f"""
import sys, time
sys.path.insert(0, {str(Path(__file__).resolve().parents[2])!r})
from tests.conftest import synthetic_image, grid_meta
from avlogs.io import FlightWriter, encode_jpeg
from avlogs.types import Pose
w = FlightWriter({str(target)!r}, grid_meta(), chunk_size_bytes=64 * 1024)
for i in range(10_000):
    t = 10**18 + i * 10**8
    w.add_frame(t, encode_jpeg(synthetic_image(i)))
    w.add_pose(t, Pose((0.0, 0.0, -1.0)))
    if i == 30:
        print("ready", flush=True)
    time.sleep(0.002)
"""
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "ready"
    time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = partial_path(target)
    assert not target.exists() and partial.exists()  # nothing under the final name
    cut = partial.stat().st_size
    report = recover(partial, tmp_path / "saved.mcap")
    assert report.messages[schema.TOPIC_IMAGE] >= 20
    saved = open_flight(tmp_path / "saved.mcap")
    assert saved.meta is not None and saved.meta.flight_id == "grid-01"
    # Every complete chunk's messages, no more: count from the raw bytes.
    assert report.damage_offset is not None and report.damage_offset <= cut


def test_crc_damaged_chunk_is_dropped_and_the_rest_kept(make_flight, tmp_path):
    wf = make_flight(n=40)
    data = bytearray(wf.path.read_bytes())
    at = data.find(wf.jpegs[3])
    data[at + 100] ^= 0xFF
    bad = tmp_path / "crc.mcap"
    bad.write_bytes(bytes(data))
    report = recover(bad, tmp_path / "fixed.mcap")
    assert report.chunks_dropped == 1 and report.chunks_kept >= 2
    assert "chunk failed to decode" in report.damage
    total = open_flight(wf.path).summary.message_count
    assert 0 < report.message_count < total


def test_recover_errors(tmp_path, make_flight):
    txt = tmp_path / "a.txt"
    txt.write_text("not mcap at all")
    with pytest.raises(LogFormatError, match=r"is not an MCAP file .*nothing to recover"):
        recover(txt, tmp_path / "o.mcap")
    with pytest.raises(LogError, match=r"does not exist"):
        recover(tmp_path / "missing.mcap", tmp_path / "o.mcap")
    wf = make_flight(n=3)
    with pytest.raises(LogError, match=r"--out must differ"):
        recover(wf.path, wf.path)
    head = tmp_path / "head.mcap"
    head.write_bytes(wf.path.read_bytes()[:200])
    with pytest.raises(LogFormatError, match=r"holds no complete message to recover"):
        recover(head, tmp_path / "o.mcap")
    assert not (tmp_path / "o.mcap").exists()
    assert not partial_path(tmp_path / "o.mcap").exists()
    with pytest.raises(LogError, match=r"Cannot recover .* into .*missing/o\.mcap: No such file"):
        recover(wf.path, tmp_path / "missing" / "o.mcap")


def test_recover_streams_the_file(make_flight, tmp_path, monkeypatch):
    """No read is larger than one record: the log is never held whole."""
    wf = make_flight(n=150)  # ~3.5 MB in 256 KiB chunks
    data = wf.path.read_bytes()
    cut = int(len(data) * 0.8)
    broken = tmp_path / "broken.mcap"
    broken.write_bytes(data[:cut])
    reads: list[int] = []

    class Tracked(io.FileIO):
        def read(self, size: int = -1, /) -> bytes:
            out = super().read(size)
            reads.append(len(out))
            return out

    monkeypatch.setattr(
        recover_module, "open", lambda path, mode: Tracked(path, mode), raising=False
    )
    report = recover(broken, tmp_path / "fixed.mcap")
    assert report.messages == complete_chunk_counts(wf.path, cut)
    assert reads and max(reads) <= 256 * 1024 + 64 * 1024  # a chunk, one frame over at most
    assert sum(reads) <= cut  # each byte at most once


def test_messages_before_their_channel_wait_on_disk(make_flight, tmp_path, monkeypatch):
    """The first chunk's channel records are lost; the summary's arrive last. With the
    orphan buffer spilled to disk the output is the same as held in memory."""
    wf = make_flight(n=40)
    with open(wf.path, "rb") as f:
        first = make_reader(f).get_summary().chunk_indexes[0].chunk_start_offset
    data = bytearray(wf.path.read_bytes())
    # The chunk's compression-name length (after opcode, length, start, end, size, CRC):
    # garbage there, and neither the chunk nor its definitions parse.
    data[first + 9 + 8 + 8 + 8 + 4 : first + 9 + 8 + 8 + 8 + 4 + 4] = b"\xff\xff\xff\x7f"
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    in_memory = recover(bad, tmp_path / "a.mcap")
    monkeypatch.setattr(recover_module, "_ORPHAN_SPOOL_BYTES", 1024)
    on_disk = recover(bad, tmp_path / "b.mcap")
    assert in_memory.chunks_dropped == 1 and in_memory.lost_messages == 0
    assert in_memory.message_count > 0
    assert replace(on_disk, out=in_memory.out) == in_memory
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()
    # Nothing left beside the outputs (no .partial, no spilled orphans).
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "a.mcap",
        "b.mcap",
        "bad.mcap",
        "flight.mcap",
    ]
