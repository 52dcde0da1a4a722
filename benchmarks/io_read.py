"""Frames/s of reading + decoding a 1,000-frame 856x480 flight log, beside its peers.

(a) a bare ``cv2.imdecode`` loop over the same JPEG bytes held in memory (the limit:
decoding dominates); (b) rosbags' ``AnyReader`` + deserialise + decode on the same
file. Targets: ours >= 0.9x (a) and >= 1.0x (b). Also the reduced-scale path (1/2 size
decoded inside libjpeg) against a bare reduced-scale loop.

Run: ``.venv/bin/python benchmarks/io_read.py [--quick]``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import cv2
import numpy as np
from rosbags.highlevel import AnyReader

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, paired_ratio, print_table, spread, write_result

from avlogs.io import FlightWriter, encode_jpeg, make_rosbag2_folder, open_flight
from avlogs.io.schema import TOPIC_IMAGE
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
                "rosbags": rosbags_any,
                "bare_half": bare_half,
                "ours_half": ours_half,
            },
            repeats=repeats,
        )
    r_a = 1 / paired_ratio(t["ours"], t["bare"])
    r_b = 1 / paired_ratio(t["ours"], t["rosbags"])
    r_h = 1 / paired_ratio(t["ours_half"], t["bare_half"])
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
            "io read+decode at 1/2 scale vs bare 1/2-scale imdecode",
            spread(t["ours_half"], n),
            spread(t["bare_half"], n),
            r_h,
            ">= 0.90x",
            r_h >= 0.9,
        ),
    ]
    print_table(rows, f"io_read ({n} frames, {repeats} interleaved rounds, medians)")
    write_result("io_read", rows, {"frames": n, "repeats": repeats, "seconds": t})


if __name__ == "__main__":
    main()
