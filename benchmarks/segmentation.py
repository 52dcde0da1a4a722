"""Segmentation scored against the simulator's ground-truth masks: IoU per class.

For each class, a small grid scan of an unseen instance with ground-truth masks
(``/camera/gt_mask/compressed``) is rendered; every frame is segmented by each method
and its mask compared with the truth (intersection over union; the ``none`` row is the
pass-through baseline, whose IoU is the object's share of the frame). Edge cells, where
the object is partly out of frame, are included. Each method runs with its default
:class:`SegmentationConfig` twice: on the full 856x480 frame, and on the 1/4-scale JPEG
decode (214x120) that training and replay actually segment (scored against the truth
mask area-resized to 214x120). Also the median time per frame at both sizes, one OpenCV
thread.

Run: ``.venv/bin/python benchmarks/segmentation.py [--quick]``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

from avlogs.io import decode_image, open_flight, schema
from avlogs.perception import SegmentationConfig, iou, segment
from avlogs.sim.flight_config import CaptureConfig, FlightSpec, GridScanConfig
from avlogs.sim.flights import generate_flight
from avlogs.types import DEFAULT_CLASSES, FlightKind, Split

METHODS = ("border", "hsv", "grabcut", "none")
#: Full frames, and the 1/4-scale decode used by training and replay.
SCALES = (1, 4)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    classes = DEFAULT_CLASSES[:2] if args.quick else DEFAULT_CLASSES
    extent = (60.0, 40.0) if args.quick else (240.0, 120.0)
    keys = [(m, s) for m in METHODS for s in SCALES]
    scores: dict[str, dict[str, list[float]]] = {f"{m}@1/{s}": {} for m, s in keys}
    times: dict[str, list[float]] = {f"{m}@1/{s}": [] for m, s in keys}
    configs = {m: SegmentationConfig(method=m) for m in METHODS}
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
            for scale in SCALES:
                for frame in flight.iter_frames(scale=scale):
                    gt_full = decode_image(masks[frame.log_time_ns], grey=True)
                    h, w = frame.image.shape[:2]
                    if gt_full.shape[:2] != (h, w):
                        gt_full = cv2.resize(gt_full, (w, h), interpolation=cv2.INTER_AREA)
                    gt = gt_full > 127
                    for m in METHODS:
                        key = f"{m}@1/{scale}"
                        t0 = time.perf_counter()
                        seg = segment(frame.image, configs[m])
                        times[key].append(time.perf_counter() - t0)
                        scores[key].setdefault(label, []).append(iou(seg.mask, gt))

    def mean_iou(key: str, label: str | None = None) -> float:
        vals = scores[key][label] if label else [v for vs in scores[key].values() for v in vs]
        return float(np.mean(vals))

    rows = []
    for label in classes:
        for scale in SCALES:
            ours, hsv, gc, base = (mean_iou(f"{m}@1/{scale}", label) for m in METHODS)
            rows.append(
                Row(
                    f"IoU {label} @1/{scale} (border; peer: hsv / grabcut)",
                    f"{ours:.3f}",
                    f"{hsv:.3f} / {gc:.3f}",
                    None,
                    f">= pass-through {base:.3f} + 0.05",
                    ours >= base + 0.05,
                )
            )
    for m in METHODS:
        for scale in SCALES:
            key = f"{m}@1/{scale}"
            ms = 1e3 * statistics.median(times[key])
            size = "856x480" if scale == 1 else "214x120"
            rows.append(
                Row(
                    f"{m} @1/{scale}: mean IoU, ms per {size} frame",
                    f"{mean_iou(key):.3f}",
                    f"{ms:.2f} ms",
                    None,
                    "",
                    None,
                )
            )
    print_table(rows, "segmentation vs ground-truth masks")
    write_result("segmentation", rows, {"scores": scores, "classes": list(classes)})


if __name__ == "__main__":
    main()
