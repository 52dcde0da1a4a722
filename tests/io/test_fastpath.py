"""The chunk fast path and the mcap reader give the same frames; CRCs are checked."""

from __future__ import annotations

import pytest

from avlogs.errors import LogFormatError
from avlogs.io import FlightWriter, open_flight
from avlogs.io.chunks import can_fast_read

from ..conftest import grid_meta


@pytest.mark.parametrize("compression", ["lz4", "zstd"])
def test_compressed_logs_take_the_mcap_path_with_equal_results(make_flight, tmp_path, compression):
    wf = make_flight(n=10)
    plain = open_flight(wf.path)
    ids = frozenset(t.channel_id for t in plain.summary.topics)
    assert can_fast_read(plain.summary.chunks, ids)
    other = tmp_path / f"{compression}.mcap"
    with FlightWriter(other, grid_meta(), compression=compression) as w:
        for topic, log_time, msg in plain.iter_messages():
            typename = plain.summary.topic(topic).msgtype
            w.add_message(topic, typename, msg, log_time)
    comp = open_flight(other)
    assert not can_fast_read(comp.summary.chunks, ids)
    a = [(f.stamp_ns, f.data, f.pose) for f in plain.iter_frames(decode=False)]
    b = [(f.stamp_ns, f.data, f.pose) for f in comp.iter_frames(decode=False)]
    assert a == b and len(a) == 10
    assert comp.frame_at(wf.stamps_ns[4]).data == wf.jpegs[4]


def test_prefetch_gives_same_frames(make_flight):
    wf = make_flight(n=9)
    f = open_flight(wf.path)
    a = [(x.index, x.data, x.pose) for x in f.iter_frames(prefetch_depth=0)]
    b = [(x.index, x.data, x.pose) for x in f.iter_frames(prefetch_depth=3)]
    assert a == b
    it = f.iter_frames(prefetch_depth=2)
    next(it)
    it.close()  # stopping early ends the reader thread


def test_corrupt_chunk_fails_crc(make_flight, tmp_path):
    wf = make_flight(n=10)
    data = bytearray(wf.path.read_bytes())
    jpeg = wf.jpegs[5]
    at = data.find(jpeg)
    assert at > 0
    data[at + len(jpeg) // 2] ^= 0xFF
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    with pytest.raises(LogFormatError, match=r"fails its CRC check.*avlogs recover"):
        list(open_flight(bad).iter_frames(decode=False))
    # Without CRC checks the flipped byte goes through unnoticed (it is JPEG payload).
    frames = list(open_flight(bad, validate_crcs=False).iter_frames(decode=False))
    assert frames[5].data != jpeg
