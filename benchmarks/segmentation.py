"""Segmentation scored against the simulator's ground-truth masks: IoU per class.

For each class, a small grid scan of an unseen instance with ground-truth masks
(``/camera/gt_mask/compressed``) is rendered; every frame is segmented by each method
and its mask compared with the truth (intersection over union; the ``none`` row is the
pass-through baseline, whose IoU is the object's share of the frame). Edge cells, where
the object is partly out of frame, are included. Also the time per frame.

Run: ``.venv/bin/python benchmarks/segmentation.py [--quick]``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

from avlogs.io import decode_image, open_flight, schema
from avlogs.perception import SegmentationConfig, iou, segment
from avlogs.sim.flights import CaptureConfig, FlightSpec, GridScanConfig, generate_flight
from avlogs.types import DEFAULT_CLASSES, FlightKind, Split

METHODS = ("hsv", "grabcut", "none")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    classes = DEFAULT_CLASSES[:2] if args.quick else DEFAULT_CLASSES
    extent = (60.0, 40.0) if args.quick else (240.0, 120.0)
    scores: dict[str, dict[str, list[float]]] = {m: {} for m in METHODS}
    times: dict[str, list[float]] = {m: [] for m in METHODS}
    with tempfile.TemporaryDirectory() as tmp:
        for k, label in enumerate(classes):
            spec = FlightSpec(
                f"seg-{label}",
                label,
                90 + k,
                1000 + k,
                FlightKind.GRID_SCAN,
                Split.TEST,
                7 + k,
                grid=GridScanConfig(step_multiple=6, extent_px=extent),
                capture=CaptureConfig(masks=True),
            )
            path = Path(tmp) / f"{label}.mcap"
            generate_flight(spec, path)
            flight = open_flight(path)
            masks = {
                t: m.data.tobytes() for _, t, m in flight.iter_messages([schema.TOPIC_GT_MASK])
            }
            for frame in flight.iter_frames(scale=1):
                gt = decode_image(masks[frame.log_time_ns], grey=True) > 127
                for m in METHODS:
                    t0 = time.perf_counter()
                    seg = segment(frame.image, SegmentationConfig(method=m))
                    times[m].append(time.perf_counter() - t0)
                    scores[m].setdefault(label, []).append(iou(seg.mask, gt))
    rows = []
    for label in classes:
        hsv, gc, base = (float(np.mean(scores[m][label])) for m in METHODS)
        rows.append(
            Row(
                f"segmentation IoU, {label} (hsv; peer: grabcut)",
                f"{hsv:.3f}",
                f"{gc:.3f}",
                None,
                f">= pass-through {base:.3f} + 0.05",
                hsv >= base + 0.05,
            )
        )
    for m in METHODS:
        ms = 1e3 * statistics.median(times[m])
        mean = float(np.mean([v for vals in scores[m].values() for v in vals]))
        rows.append(
            Row(
                f"segmentation {m}: mean IoU, ms per 856x480 frame",
                f"{mean:.3f}",
                f"{ms:.1f} ms",
                None,
                "",
                None,
            )
        )
    print_table(rows, "segmentation vs ground-truth masks")
    write_result("segmentation", rows, {"scores": scores, "classes": list(classes)})


if __name__ == "__main__":
    main()
