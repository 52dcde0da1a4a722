"""Frames/s of reading + decoding a 1,000-frame 856x480 flight log, beside its peers.

(a) a bare ``cv2.imdecode`` loop over the same JPEG bytes held in memory (the limit:
decoding dominates); (b) rosbags' ``AnyReader`` + deserialise + decode on the same
file; (c) a hand-rolled chunk reader (below: it walks the chunk index, checks each
chunk's CRC and slices the messages out of the raw bytes, as the deleted
``avlogs.io.chunks`` fast path did), with the same CDR decoding, pose matching,
read-ahead and JPEG decoding as ours. Targets: ours >= 0.9x (a) and >= 1.0x (b). (c) is
the rule for keeping a home-made read path beside ``mcap``'s reader: it must buy >= 10%
on read+decode, so ours (``mcap``'s reader) >= 0.91x (c) means it is not worth its code.
Also the reduced-scale path (1/2 size decoded inside libjpeg) against a bare
reduced-scale loop, and raw reads (no JPEG decoding) of ours against (c), reported.

Run: ``.venv/bin/python benchmarks/io_read.py [--quick]``.
"""

from __future__ import annotations

import argparse
import struct
import sys
import tempfile
import zlib
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
from mcap.reader import SeekingReader
from rosbags.highlevel import AnyReader

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, paired_ratio, print_table, spread, write_result

from avlogs.io import (
    FlightWriter,
    PoseTrack,
    decode_image,
    encode_jpeg,
    make_rosbag2_folder,
    match_pose,
    open_flight,
)
from avlogs.io.codec import deserialize
from avlogs.io.messages import ns_from_stamp
from avlogs.io.prefetch import prefetch
from avlogs.io.reader import Frame
from avlogs.io.schema import TOPIC_IMAGE, TOPIC_POSE, TYPE_COMPRESSED_IMAGE, TYPE_POSE_STAMPED
from avlogs.types import FlightKind, FlightMeta, FlightSource, Pose


def make_frames(n: int, seed: int = 0) -> list[bytes]:
    """JPEG frames that look like a camera: smooth scene, texture, sensor noise."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:480, 0:856].astype(np.float32)
    out = []
    for i in range(n):
        base = np.stack([xx / 856 * 200, yy / 480 * 180, (xx + yy + 7 * i) % 255], -1)
        img = base + rng.normal(0, 6, base.shape)
        img = np.clip(img, 0, 255).astype(np.uint8)
        cv2.rectangle(img, (300 + i % 50, 150), (560 + i % 50, 380), (40, 40, 200), -1)
        out.append(encode_jpeg(img, 90))
    return out


def write_log(path: Path, jpegs: list[bytes]) -> None:
    meta = FlightMeta("bench", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(path, meta) as w:
        for i, j in enumerate(jpegs):
            t = 10**18 + i * 33_333_333
            w.add_frame(t, j)
            w.add_pose(t, Pose((0.001 * i, 0.0, -1.0)))


# The hand-rolled chunk reader (c): uncompressed chunks only, as FlightWriter writes them.
_REC = struct.Struct("<BQ")  # opcode, record length
_CHUNK = struct.Struct("<QQQI")  # start, end, uncompressed size, CRC
_MSG = struct.Struct("<HIQQ")  # channel, sequence, log time, publish time


def _sliced(path: Path, offsets: list[tuple[int, int]], channel: int, crc: bool) -> Iterator[bytes]:
    """Payloads of ``channel`` from the chunks at ``offsets``, in log-time order."""
    with open(path, "rb") as f:
        for offset, length in offsets:
            f.seek(offset)
            buf = memoryview(f.read(length))
            pos = _REC.size + _CHUNK.size
            _, _, _, stored = _CHUNK.unpack_from(buf, _REC.size)
            (clen,) = struct.unpack_from("<I", buf, pos)
            pos += 4 + clen + 8
            records = buf[pos:]
            if crc and stored and zlib.crc32(records) != stored:
                raise ValueError(f"chunk at byte {offset} fails its CRC check")
            out: list[tuple[int, bytes]] = []
            p = 0
            while p < len(records):
                op, n = _REC.unpack_from(records, p)
                p += _REC.size
                if op == 0x05:
                    ch, _, log_time, _ = _MSG.unpack_from(records, p)
                    if ch == channel:
                        out.append((log_time, records[p + _MSG.size : p + n].tobytes()))
                p += n
            out.sort(key=lambda m: m[0])
            yield from (data for _, data in out)


def sliced_frames(path: Path, decode: bool = True, scale: int = 1) -> Iterator[Frame]:
    """Frames with matched poses read by (c): a pose pass, then an image pass."""
    with open(path, "rb") as f:
        summary = SeekingReader(f).get_summary()
    assert summary is not None
    ids = {ch.topic: ch.id for ch in summary.channels.values()}
    offsets = sorted((c.chunk_start_offset, c.chunk_length) for c in summary.chunk_indexes)
    stamps: list[int] = []
    positions: list[tuple[float, float, float]] = []
    quats: list[tuple[float, float, float, float]] = []
    for data in _sliced(path, offsets, ids[TOPIC_POSE], crc=True):
        msg = deserialize(data, TYPE_POSE_STAMPED)
        p, q = msg.pose.position, msg.pose.orientation
        stamps.append(ns_from_stamp(msg.header.stamp))
        positions.append((p.x, p.y, p.z))
        quats.append((q.x, q.y, q.z, q.w))
    track = PoseTrack.build(stamps, positions, quats, topic=TOPIC_POSE)

    def frames() -> Iterator[Frame]:
        # The pose pass checked every CRC already (the deleted path skipped them here too).
        for i, data in enumerate(_sliced(path, offsets, ids[TOPIC_IMAGE], crc=False)):
            msg = deserialize(data, TYPE_COMPRESSED_IMAGE)
            stamp_ns = ns_from_stamp(msg.header.stamp)
            pose, dt = match_pose(track, stamp_ns)
            yield Frame(i, 0, stamp_ns, msg.data.tobytes(), None, pose, dt)

    if not decode:
        yield from frames()
        return
    for frame in prefetch(frames(), 8):
        yield replace(frame, image=decode_image(frame.data, scale=scale))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run: 60 frames, 1 round")
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    n = 60 if args.quick else args.frames
    repeats = 1 if args.quick else args.repeats
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.mcap"
        jpegs = make_frames(n)
        write_log(path, jpegs)
        bag = make_rosbag2_folder(path, Path(tmp) / "bag")
        flight = open_flight(path)
        mine = [(f.stamp_ns, f.data, f.pose) for f in flight.iter_frames(decode=False)]
        theirs = [(f.stamp_ns, f.data, f.pose) for f in sliced_frames(path, decode=False)]
        assert mine == theirs and len(mine) == n  # (c) reads the same frames

        def bare() -> None:
            for j in jpegs:
                cv2.imdecode(np.frombuffer(j, np.uint8), cv2.IMREAD_COLOR)

        def bare_half() -> None:
            for j in jpegs:
                cv2.imdecode(np.frombuffer(j, np.uint8), cv2.IMREAD_REDUCED_COLOR_2)

        def ours() -> None:
            k = sum(1 for _ in flight.iter_frames())
            assert k == n

        def ours_half() -> None:
            k = sum(1 for _ in flight.iter_frames(scale=2))
            assert k == n

        def ours_raw() -> None:
            k = sum(1 for _ in flight.iter_frames(decode=False))
            assert k == n

        def sliced() -> None:
            k = sum(1 for _ in sliced_frames(path))
            assert k == n

        def sliced_raw() -> None:
            k = sum(1 for _ in sliced_frames(path, decode=False))
            assert k == n

        def rosbags_any() -> None:
            k = 0
            with AnyReader([bag]) as reader:
                conns = [c for c in reader.connections if c.topic == TOPIC_IMAGE]
                for conn, _, raw in reader.messages(connections=conns):
                    msg = reader.deserialize(raw, conn.msgtype)
                    cv2.imdecode(msg.data, cv2.IMREAD_COLOR)
                    k += 1
            assert k == n

        t = interleave(
            {
                "bare": bare,
                "ours": ours,
                "sliced": sliced,
                "rosbags": rosbags_any,
                "bare_half": bare_half,
                "ours_half": ours_half,
                "ours_raw": ours_raw,
                "sliced_raw": sliced_raw,
            },
            repeats=repeats,
        )
    r_a = 1 / paired_ratio(t["ours"], t["bare"])
    r_b = 1 / paired_ratio(t["ours"], t["rosbags"])
    r_c = 1 / paired_ratio(t["ours"], t["sliced"])
    r_h = 1 / paired_ratio(t["ours_half"], t["bare_half"])
    r_r = 1 / paired_ratio(t["ours_raw"], t["sliced_raw"])
    rows = [
        Row(
            f"io read+decode {n}x856x480 (frames/s) vs bare imdecode",
            spread(t["ours"], n),
            spread(t["bare"], n),
            r_a,
            ">= 0.90x",
            r_a >= 0.9,
        ),
        Row(
            "io read+decode vs rosbags AnyReader+deser+decode",
            spread(t["ours"], n),
            spread(t["rosbags"], n),
            r_b,
            ">= 1.00x",
            r_b >= 1.0,
        ),
        Row(
            "io read+decode (mcap reader) vs hand-rolled chunk reader + decode",
            spread(t["ours"], n),
            spread(t["sliced"], n),
            r_c,
            ">= 0.91x (it buys < 10%)",
            r_c >= 1 / 1.1,
        ),
        Row(
            "io read+decode at 1/2 scale vs bare 1/2-scale imdecode",
            spread(t["ours_half"], n),
            spread(t["bare_half"], n),
            r_h,
            ">= 0.90x",
            r_h >= 0.9,
        ),
        Row(
            "io read only, no JPEG decode (mcap reader) vs hand-rolled chunk reader",
            spread(t["ours_raw"], n),
            spread(t["sliced_raw"], n),
            r_r,
            "report",
            None,
        ),
    ]
    print_table(rows, f"io_read ({n} frames, {repeats} interleaved rounds, medians)")
    write_result("io_read", rows, {"frames": n, "repeats": repeats, "seconds": t})


if __name__ == "__main__":
    main()
