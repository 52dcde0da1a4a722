"""The reader gives the same frames for every chunk compression and read-ahead depth.

Reads go through ``mcap``'s reader only (the home-made chunk reader is gone: it bought
about 1% on read+decode, see ``benchmarks/io_read.py``); CRCs stay checked.
"""

from __future__ import annotations

import pytest

from avlogs.io import FlightWriter, open_flight

from ..conftest import grid_meta


@pytest.mark.parametrize("compression", ["none", "lz4", "zstd"])
def test_every_compression_reads_the_same_frames(make_flight, tmp_path, compression):
    wf = make_flight(n=10)
    plain = open_flight(wf.path)
    other = tmp_path / f"{compression}.mcap"
    with FlightWriter(other, grid_meta(), compression=compression) as w:
        for topic, log_time, msg in plain.iter_messages():
            typename = plain.summary.topic(topic).msgtype
            w.add_message(topic, typename, msg, log_time)
    comp = open_flight(other)
    a = [(f.stamp_ns, f.data, f.pose) for f in plain.iter_frames(decode=False)]
    b = [(f.stamp_ns, f.data, f.pose) for f in comp.iter_frames(decode=False)]
    assert a == b and len(a) == 10
    assert [data for _, data, _ in b] == wf.jpegs
    assert comp.frame_at(wf.stamps_ns[4]).data == wf.jpegs[4]


@pytest.mark.parametrize("validate_crcs", [True, False])
def test_crc_checks_do_not_change_what_is_read(make_flight, validate_crcs):
    wf = make_flight(n=6)
    f = open_flight(wf.path, validate_crcs=validate_crcs)
    assert [x.data for x in f.iter_frames(decode=False)] == wf.jpegs
    assert [x.pose for x in f.iter_frames(decode=False)] == wf.poses


def test_prefetch_gives_same_frames(make_flight):
    wf = make_flight(n=9)
    f = open_flight(wf.path)
    a = [(x.index, x.data, x.pose) for x in f.iter_frames(prefetch_depth=0)]
    b = [(x.index, x.data, x.pose) for x in f.iter_frames(prefetch_depth=3)]
    assert a == b
    it = f.iter_frames(prefetch_depth=2)
    next(it)
    it.close()  # stopping early ends the reader thread
