"""Seconds to write a rerun recording of a 1,000-frame 856x480 flight, beside a bare loop.

Peer: a bare rerun loop (``set_time`` + ``EncodedImage`` per frame, ``save`` to a file)
over the same frames read from the same log with ``Flight.iter_frames(decode=False)``.
Ours: ``avlogs.viz.record_flights`` (frames, poses, camera pose per frame, static scene,
blueprint). Target: ours with perception layers off <= 1.2x that loop. Also reported:
the bare loop over JPEG bytes already in memory (no file read at all: a lower bound), and
the cost with perception layers on (mask, saliency, regions recomputed at 1/4 scale).

Run: ``.venv/bin/python benchmarks/view.py [--quick]``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("RERUN_ANALYTICS", "0")

import cv2
import numpy as np
import rerun as rr

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, median, paired_ratio, print_table, write_result
from io_read import write_log  # the same log layout as the I/O benchmark

from avlogs.io import encode_jpeg, open_flight
from avlogs.viz import ViewConfig, record_flights


def make_frames(n: int, distinct: int = 40, seed: int = 0) -> list[bytes]:
    """Camera-like JPEGs (smooth scene, noise, a coloured object), ``distinct`` reused."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:480, 0:856].astype(np.float32)
    pool = []
    for i in range(min(n, distinct)):
        base = np.stack([xx / 856 * 200, yy / 480 * 180, (xx + yy + 7 * i) % 255], -1)
        img = np.clip(base + rng.normal(0, 6, base.shape), 0, 255).astype(np.uint8)
        cv2.rectangle(img, (300 + i, 150), (560 + i, 380), (40, 40, 200), -1)
        pool.append(encode_jpeg(img, 90))
    return [pool[i % len(pool)] for i in range(n)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run: 60 frames, 1 round")
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    n = 60 if args.quick else args.frames
    repeats = 1 if args.quick else args.repeats
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        path = root / "bench.mcap"
        jpegs = make_frames(n)
        write_log(path, jpegs)
        flight = open_flight(path)

        def bare() -> None:
            rec = rr.RecordingStream("bench", recording_id="bare")
            rec.save(str(root / "bare.rrd"))
            for i, j in enumerate(jpegs):
                rec.set_time("step", sequence=i)
                rec.log("image", rr.EncodedImage(contents=j, media_type="image/jpeg"))
            rec.flush()
            rec.disconnect()

        def bare_read() -> None:
            rec = rr.RecordingStream("bench", recording_id="bare-read")
            rec.save(str(root / "bare-read.rrd"))
            for f in flight.iter_frames(decode=False, pose_topic=None):
                rec.set_time("step", sequence=f.index)
                rec.log("image", rr.EncodedImage(contents=f.data, media_type="image/jpeg"))
            rec.flush()
            rec.disconnect()

        def ours() -> None:
            res = record_flights([path], root / "ours.rrd", ViewConfig(perception=False))
            assert res.recordings[0].steps == n

        def ours_perception() -> None:
            res = record_flights([path], root / "ours-p.rrd", ViewConfig())
            assert res.recordings[0].perceived == n

        t = interleave(
            {
                "bare": bare,
                "bare_read": bare_read,
                "ours": ours,
                "ours_perception": ours_perception,
            },
            repeats=repeats,
        )
        sizes = {
            name: (root / f"{name}.rrd").stat().st_size
            for name in ("bare", "bare-read", "ours", "ours-p")
        }

    def ms(xs: list[float]) -> str:
        per = sorted(1000 * x / n for x in xs)
        return f"{median(per):.2f} ({per[0]:.2f}–{per[-1]:.2f}) ms/frame"

    r = paired_ratio(t["ours"], t["bare"])
    r_read = paired_ratio(t["ours"], t["bare_read"])
    r_p = paired_ratio(t["ours_perception"], t["bare_read"])
    rows = [
        Row(
            f"view {n}x856x480, perception off vs bare EncodedImage loop reading the same log",
            ms(t["ours"]),
            ms(t["bare_read"]),
            r_read,
            "<= 1.20x",
            r_read <= 1.2,
        ),
        Row(
            "view, perception off vs bare loop over JPEGs already in memory (no file read)",
            ms(t["ours"]),
            ms(t["bare"]),
            r,
            "report",
            None,
        ),
        Row(
            "view, perception layers on (1/4 scale) vs bare loop reading the same log",
            ms(t["ours_perception"]),
            ms(t["bare_read"]),
            r_p,
            "report",
            None,
        ),
    ]
    print_table(rows, f"view ({n} frames, {repeats} interleaved rounds, medians)")
    print("file sizes (MB): " + ", ".join(f"{k} {v / 1e6:.1f}" for k, v in sizes.items()))
    write_result(
        "view", rows, {"frames": n, "repeats": repeats, "seconds": t, "sizes_bytes": sizes}
    )


if __name__ == "__main__":
    main()
