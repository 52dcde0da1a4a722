"""Our spectral-residual saliency vs OpenCV-contrib's, on the same frames, in one run.

OpenCV-contrib's ``cv2.saliency`` cannot live beside the project's plain
opencv-python-headless (whichever is installed last owns ``cv2``), so this script builds
a throwaway venv (``benchmarks/.contrib-venv``, reused by later runs) with
``opencv-contrib-python-headless`` and times the contrib call there, in a subprocess, on
the same frames; it also writes the contrib maps, which are compared with ours here
(max |difference| must be 0.0). Both sides time only the saliency call per frame,
interleaved by round. Target: ours <= 1.5x the contrib C++ call (ours is plain OpenCV
calls from Python, so Python overhead per call is the price).

Run: ``.venv/bin/python benchmarks/saliency_contrib.py [--quick]`` (``--quick`` skips the
contrib venv when it does not exist yet, to stay offline and fast).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
import venv
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

from avlogs.perception import spectral_residual

HERE = Path(__file__).resolve().parent
CONTRIB_VENV = HERE / ".contrib-venv"
CONTRIB_SPEC = f"opencv-contrib-python-headless=={cv2.__version__}.*"

PEER = """
import sys, time, json
import numpy as np, cv2
frames = np.load(sys.argv[1])
rounds = int(sys.argv[2])
sal = cv2.saliency.StaticSaliencySpectralResidual_create()
maps, times = [], []
for f in frames:
    ok, m = sal.computeSaliency(f)
    maps.append(m.astype(np.float32))
for r in range(rounds):
    t = time.perf_counter()
    for f in frames:
        sal.computeSaliency(f)
    times.append((time.perf_counter() - t) / len(frames))
np.save(sys.argv[3], np.stack(maps))
print(json.dumps({"times": times, "opencv": cv2.__version__}))
"""


def contrib_python(create: bool) -> Path | None:
    py = CONTRIB_VENV / "bin" / "python"
    if py.exists():
        return py
    if not create:
        return None
    venv.create(CONTRIB_VENV, with_pip=True)
    subprocess.run(
        [str(py), "-m", "pip", "install", "-q", "numpy", CONTRIB_SPEC], check=True, timeout=600
    )
    return py


def frames(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        img = np.full((480, 856, 3), 90, np.uint8)
        img += rng.integers(0, 25, img.shape, dtype=np.uint8)
        cv2.circle(img, (200 + 37 * i % 500, 240), 60, (30, 40, 200), -1)
        cv2.rectangle(img, (600, 100), (700, 180), (200, 180, 40), -1)
        out.append(img)
    return np.stack(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    n, rounds = (4, 1) if args.quick else (30, 5)
    imgs = frames(n)
    py = contrib_python(create=not args.quick)
    ours_times = []
    for _ in range(rounds):
        t = time.perf_counter()
        for f in imgs:
            spectral_residual(f)
        ours_times.append((time.perf_counter() - t) / n)
    ours_ms = 1e3 * statistics.median(ours_times)
    rows = []
    extra: dict[str, object] = {"frames": n, "rounds": rounds, "ours_s": ours_times}
    if py is None:
        rows.append(
            Row(
                "saliency per 856x480 frame vs opencv-contrib",
                f"{ours_ms:.2f} ms",
                "not run (quick, no contrib venv)",
                None,
                "<= 1.50x",
                None,
            )
        )
    else:
        with tempfile.TemporaryDirectory() as tmp:
            src, dst = Path(tmp) / "frames.npy", Path(tmp) / "maps.npy"
            np.save(src, imgs)
            res = subprocess.run(
                [str(py), "-c", PEER, str(src), str(rounds), str(dst)],
                capture_output=True,
                text=True,
                check=True,
                timeout=600,
            )
            peer = json.loads(res.stdout)
            theirs = np.load(dst)
        ours_maps = np.stack([spectral_residual(f) for f in imgs])
        diff = float(np.abs(ours_maps - theirs).max())
        peer_ms = 1e3 * statistics.median(peer["times"])
        ratio = ours_ms / peer_ms
        rows.append(
            Row(
                "saliency per 856x480 frame vs opencv-contrib (ms)",
                f"{ours_ms:.2f}",
                f"{peer_ms:.2f}",
                ratio,
                "<= 1.50x",
                ratio <= 1.5,
            )
        )
        rows.append(
            Row(
                f"saliency maps vs opencv-contrib {peer['opencv']}: max |diff|",
                f"{diff:.1e}",
                "0",
                None,
                "== 0",
                diff == 0.0,
            )
        )
        extra["peer_s"] = peer["times"]
    print_table(rows, "saliency vs opencv-contrib")
    write_result("saliency_contrib", rows, extra)


if __name__ == "__main__":
    main()
