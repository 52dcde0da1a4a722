"""Benchmark perception and the CNN: per-stage latency, fast vs plain CNN, % of matmul peak.

Run ``python benchmarks/perception.py [--quick] [--compile]``. Synthetic 856x480 frames
(noise floor, coloured discs and boxes) are JPEG-encoded in memory, so no data files are
needed. Every measurement is a median over repetitions, and the A/B comparisons (plain
module, fast path, matmul peak) are interleaved round by round so machine noise hits all
of them alike. Results go to ``benchmarks/results/perception.json``.

Stages are timed at two operating points: the default CNN input (120x214; the frame is
decoded at 1/4 scale by libjpeg, so every stage sees 214x120) and the paper's (460x856;
full 856x480 decode). The CNN's FLOPs are counted analytically
(:meth:`avlogs.models.CnnConfig.flops_per_image`, a multiply-add = 2 FLOPs).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
from numpy.typing import NDArray

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _harness

from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.perception import (
    RegionConfig,
    SegmentationConfig,
    find_regions,
    segment,
    spectral_residual,
)

RESULTS = Path(__file__).resolve().parent / "results" / "perception.json"


def make_jpegs(count: int, seed: int) -> list[bytes]:
    """Encode ``count`` synthetic 856x480 frames as JPEG (quality 90)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        img = rng.integers(90, 150, size=(480, 856, 3)).astype(np.uint8)
        img = cv2.GaussianBlur(img, (5, 5), 0)
        cx, cy = int(rng.integers(250, 600)), int(rng.integers(150, 330))
        color = tuple(int(c) for c in rng.integers(0, 256, size=3))
        cv2.circle(img, (cx, cy), int(rng.integers(60, 140)), color, thickness=-1)
        x0, y0 = int(rng.integers(0, 700)), int(rng.integers(0, 400))
        cv2.rectangle(img, (x0, y0), (x0 + 60, y0 + 40), (40, 200, 40), thickness=-1)
        ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 90])
        if not ok:
            raise RuntimeError("cv2.imencode failed on a synthetic frame")
        out.append(buf.tobytes())
    return out


def timed(fn: Callable[[], object]) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def stage_latency(
    jpegs: list[bytes], decode_flag: int, clf: FastClassifier, reps: int
) -> dict[str, float]:
    """Median per-frame milliseconds of each stage, the stages run frame by frame."""
    # The segmentation works at 1/4 of an 856-wide frame; keep that working size.
    probe = cv2.imdecode(np.frombuffer(jpegs[0], np.uint8), decode_flag)
    seg_cfg = SegmentationConfig(work_scale=min(1.0, 214 / probe.shape[1]))
    reg_cfg = RegionConfig()
    times: dict[str, list[float]] = {
        k: [] for k in ("jpeg_decode", "segment", "saliency", "regions", "cnn_fast_1")
    }
    for _ in range(reps):
        for buf in jpegs:
            arr = np.frombuffer(buf, np.uint8)
            t0 = time.perf_counter()
            frame: NDArray[np.uint8] = cv2.imdecode(arr, decode_flag)
            t1 = time.perf_counter()
            seg = segment(frame, seg_cfg)
            t2 = time.perf_counter()
            sal = spectral_residual(seg.image)
            t3 = time.perf_counter()
            find_regions(sal, reg_cfg)
            t4 = time.perf_counter()
            clf.predict_proba(seg.image)
            t5 = time.perf_counter()
            for key, dt in zip(times, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4), strict=True):
                times[key].append(dt * 1e3)
    return {k: statistics.median(v) for k, v in times.items()}


def cnn_throughput(
    cfg: CnnConfig, batch: int, rounds: int, mm_n: int, seed: int
) -> dict[str, float]:
    """Interleave plain module, fast path and an NxN sgemm; return medians."""
    model = build_model(cfg, seed=seed).eval()
    fast = FastClassifier(model)
    x = torch.rand(batch, *cfg.input_shape, generator=torch.Generator().manual_seed(seed))
    a = torch.rand(mm_n, mm_n)
    b = torch.rand(mm_n, mm_n)
    with torch.inference_mode():
        ref = model(x)
        max_diff = float((fast.logits(x) - ref).abs().max())
        runs: dict[str, Callable[[], object]] = {
            "plain": lambda: model(x),
            "fast": lambda: fast.logits(x),
            "matmul": lambda: a @ b,
        }
        for fn in runs.values():  # warm-up: oneDNN builds its primitives on first use
            fn()
        samples: dict[str, list[float]] = {k: [] for k in runs}
        for _ in range(rounds):
            for key, fn in runs.items():
                samples[key].append(timed(fn))
    med = {k: statistics.median(v) for k, v in samples.items()}
    flops = cfg.flops_per_image()
    peak = 2.0 * mm_n**3 / med["matmul"] / 1e9
    plain_ips, fast_ips = batch / med["plain"], batch / med["fast"]
    return {
        "batch": batch,
        "rounds": rounds,
        "gflop_per_image": flops / 1e9,
        "plain_img_s": plain_ips,
        "fast_img_s": fast_ips,
        "speedup": fast_ips / plain_ips,
        "plain_gflop_s": plain_ips * flops / 1e9,
        "fast_gflop_s": fast_ips * flops / 1e9,
        "matmul_n": mm_n,
        "matmul_peak_gflop_s": peak,
        "plain_pct_of_peak": 100.0 * plain_ips * flops / 1e9 / peak,
        "fast_pct_of_peak": 100.0 * fast_ips * flops / 1e9 / peak,
        "max_abs_logit_diff": max_diff,
    }


def compile_check(cfg: CnnConfig, batch: int, rounds: int) -> dict[str, float]:
    """Time torch.compile of the plain module: compile seconds and images/s."""
    model = build_model(cfg, seed=0).eval()
    x = torch.rand(batch, *cfg.input_shape).contiguous(memory_format=torch.channels_last)
    compiled = torch.compile(model)
    with torch.inference_mode():
        t_compile = timed(lambda: compiled(x))
        samples = [timed(lambda: compiled(x)) for _ in range(rounds)]
    return {"compile_s": t_compile, "img_s": batch / statistics.median(samples)}


def _load_average() -> float | None:
    try:
        return float(Path("/proc/loadavg").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a short run (< 20 s)")
    parser.add_argument("--compile", action="store_true", help="also time torch.compile")
    parser.add_argument("--seed", type=int, default=0, help="seed of frames and weights")
    parser.add_argument("--out", type=Path, default=RESULTS, help="results JSON path")
    parser.add_argument(
        "--cv-threads",
        type=int,
        default=1,
        help="cv2.setNumThreads for the run (default 1: OpenCV's pool contends with torch's)",
    )
    parser.add_argument(
        "--torch-threads",
        type=int,
        default=0,
        help="torch.set_num_threads for the run; 0 keeps torch's default (one per core). "
        "On a loaded machine 1 is far faster: OpenMP barriers stall when cores are shared.",
    )
    args = parser.parse_args(argv)
    if args.torch_threads > 0:
        torch.set_num_threads(args.torch_threads)
    cv_default_threads = cv2.getNumThreads()
    cv2.setNumThreads(args.cv_threads)

    q = args.quick
    jpegs = make_jpegs(4 if q else 12, args.seed)
    points = {
        "default": (CnnConfig(), cv2.IMREAD_REDUCED_COLOR_4, 16, 5 if q else 15, 3 if q else 5),
        "paper": (CnnConfig.paper(), cv2.IMREAD_COLOR, 2 if q else 4, 3 if q else 5, 1 if q else 2),
    }
    results: dict[str, Any] = {
        "machine": {
            "python": platform.python_version(),
            "torch": torch.__version__,
            "opencv": cv2.__version__,
            "torch_threads": torch.get_num_threads(),
            "cv2_threads": cv2.getNumThreads(),
            "cv2_default_threads": cv_default_threads,
            "cpu": platform.processor() or platform.machine(),
        },
        "quick": q,
        "load_average_1min_at_start": _load_average(),
        "points": {},
    }
    for name, (cfg, flag, batch, rounds, reps) in points.items():
        clf = FastClassifier(build_model(cfg, seed=args.seed))
        lat = stage_latency(jpegs, flag, clf, reps)
        thr = cnn_throughput(cfg, batch, rounds, 1024 if q else 2048, args.seed)
        results["points"][name] = {
            "cnn_input_hw": [cfg.height_px, cfg.width_px],
            "frame_hw": list(cv2.imdecode(np.frombuffer(jpegs[0], np.uint8), flag).shape[:2]),
            "latency_ms": lat,
            "cnn": thr,
        }
    if args.compile:
        results["torch_compile_default"] = compile_check(CnnConfig(), 16, 5)

    print_table(results)
    rows = summary_rows(results)
    results["rows"] = [asdict(r) for r in rows]
    _harness.print_table(rows, "perception summary")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")
    return 0


def summary_rows(results: dict[str, Any]) -> list[_harness.Row]:
    """The figures `make bench` collects, with the issue's targets."""
    rows = []
    for name, p in results["points"].items():
        c = p["cnn"]
        hw = "x".join(str(v) for v in p["cnn_input_hw"])
        rows.append(
            _harness.Row(
                f"CNN fast path vs plain module at {hw} (img/s)",
                f"{c['fast_img_s']:.1f}",
                f"{c['plain_img_s']:.1f}",
                c["speedup"],
                ">= 2.00x" if name == "default" else "",
                c["speedup"] >= 2.0 if name == "default" else None,
            )
        )
        rows.append(
            _harness.Row(
                f"CNN fast path at {hw}: GFLOP/s vs matmul peak",
                f"{c['fast_gflop_s']:.1f}",
                f"{c['matmul_peak_gflop_s']:.1f}",
                c["fast_pct_of_peak"] / 100,
                ">= 0.40x" if name == "default" else "",
                c["fast_pct_of_peak"] >= 40 if name == "default" else None,
            )
        )
    return rows


def print_table(results: dict[str, Any]) -> None:
    points = results["points"]
    names = list(points)
    m = results["machine"]
    print(
        f"torch {m['torch']} ({m['torch_threads']} threads), OpenCV {m['opencv']} "
        f"({m['cv2_threads']} threads), load average at start "
        f"{results['load_average_1min_at_start']}"
    )
    print("Per-frame latency, median ms (stages run frame by frame)")
    header = f"{'stage':<28}" + "".join(f"{n:>22}" for n in names)
    print(header)
    print(
        f"{'  frame HxW / CNN input HxW':<28}"
        + "".join(
            f"{'{}x{} / {}x{}'.format(*points[n]['frame_hw'], *points[n]['cnn_input_hw']):>22}"
            for n in names
        )
    )
    labels = {
        "jpeg_decode": "JPEG decode",
        "segment": "segment (hsv)",
        "saliency": "saliency (spectral res.)",
        "regions": "salient regions",
        "cnn_fast_1": "CNN fast, 1 frame",
    }
    for key, label in labels.items():
        print(f"{label:<28}" + "".join(f"{points[n]['latency_ms'][key]:>22.3f}" for n in names))
    print("\nCNN throughput, batch, medians of interleaved rounds")
    rows = [
        ("batch", "batch", "{:.0f}"),
        ("GFLOP / image", "gflop_per_image", "{:.3f}"),
        ("plain module, img/s", "plain_img_s", "{:.1f}"),
        ("fast path, img/s", "fast_img_s", "{:.1f}"),
        ("speed-up fast / plain", "speedup", "{:.2f}x"),
        ("plain GFLOP/s", "plain_gflop_s", "{:.1f}"),
        ("fast GFLOP/s", "fast_gflop_s", "{:.1f}"),
        ("matmul peak GFLOP/s", "matmul_peak_gflop_s", "{:.1f}"),
        ("plain % of matmul peak", "plain_pct_of_peak", "{:.1f}%"),
        ("fast % of matmul peak", "fast_pct_of_peak", "{:.1f}%"),
        ("max |logit diff|", "max_abs_logit_diff", "{:.1e}"),
    ]
    print(header)
    for label, key, fmt in rows:
        print(f"{label:<28}" + "".join(f"{fmt.format(points[n]['cnn'][key]):>22}" for n in names))
    if "torch_compile_default" in results:
        tc = results["torch_compile_default"]
        print(
            f"\ntorch.compile (default size, batch 16): compile {tc['compile_s']:.1f} s, "
            f"{tc['img_s']:.1f} img/s"
        )


if __name__ == "__main__":
    sys.exit(main())
