"""Peak memory of ``avlogs recover`` on a 300 MB flight log cut short, beside its limit.

A ~300 MB log (FlightWriter, 1 MiB chunks; frames with random JPEG-sized payloads and
poses) is cut at 97% of its size, as a crash leaves it, and recovered in a fresh
process; its peak resident set size is the figure (``VmHWM`` from ``/proc/self/status``
at exit: unlike ``ru_maxrss``, it does not inherit the high-water mark of the parent
that spawned it). Target: <= 150 MB, i.e. recover streams the file record by record
and never holds more than about one chunk of it. Also reported: the same process doing
only the imports (the floor), MB/s recovered, and ``avlogs recover`` through the CLI,
which imports every verb (torch among them) before it starts.

Run: ``.venv/bin/python benchmarks/recover.py [--quick]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

from avlogs.io import FlightWriter, open_flight
from avlogs.io.schema import TOPIC_IMAGE
from avlogs.types import FlightKind, FlightMeta, FlightSource, Pose

LIMIT_MB = 150
FRAME_BYTES = 90_000  # about one 856x480 JPEG at quality 90

#: The measured process: ``recover SRC OUT``, ``imports``, or ``cli ARGS...``.
CHILD = """
import atexit, runpy, sys

def peak():
    with open("/proc/self/status") as f:
        kib = next(int(line.split()[1]) for line in f if line.startswith("VmHWM:"))
    print(f"VmHWM {kib}", file=sys.stderr)

atexit.register(peak)
if sys.argv[1] == "cli":
    sys.argv = ["avlogs", *sys.argv[2:]]
    runpy.run_module("avlogs", run_name="__main__")
else:
    from avlogs.io.recover import recover
    if sys.argv[1] == "recover":
        recover(sys.argv[2], sys.argv[3])
"""


def write_log(path: Path, size_bytes: int, seed: int = 0) -> None:
    """A flight log of about ``size_bytes``: frames of random bytes, one pose each."""
    rng = np.random.default_rng(seed)
    pool = [rng.integers(0, 256, FRAME_BYTES + i, dtype=np.uint8).tobytes() for i in range(32)]
    meta = FlightMeta("bench-recover", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(path, meta) as w:
        for i in range(size_bytes // FRAME_BYTES):
            t = 10**18 + i * 33_333_333
            w.add_frame(t, pool[i % len(pool)])
            w.add_pose(t, Pose((0.001 * i, 0.0, -1.0)))


def peak_rss_mb(*args: str) -> tuple[float, float]:
    """Run :data:`CHILD` with ``args``; return its peak RSS (MB) and wall time (s)."""
    cmd = [sys.executable, "-c", CHILD, *args]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(f"error: {' '.join(args)} exited with status {res.returncode}")
    kib = int(res.stderr.strip().splitlines()[-1].split()[1])
    return kib / 1024, seconds


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run: a 16 MB log, 1 round")
    ap.add_argument("--size-mb", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    size_mb = 16 if args.quick else args.size_mb
    repeats = 1 if args.quick else args.repeats
    with tempfile.TemporaryDirectory() as tmp:
        full, cut = Path(tmp) / "full.mcap", Path(tmp) / "cut.mcap.partial"
        write_log(full, size_mb * 10**6)
        os.replace(full, cut)
        os.truncate(cut, int(cut.stat().st_size * 0.97))
        src_mb = cut.stat().st_size / 1e6
        out = str(Path(tmp) / "fixed.mcap")
        floor = [peak_rss_mb("imports")[0] for _ in range(repeats)]
        runs = [peak_rss_mb("recover", str(cut), out) for _ in range(repeats)]
        frames = open_flight(out).summary.topic(TOPIC_IMAGE)
        assert frames and frames.count >= 0.9 * size_mb * 10**6 // FRAME_BYTES  # it salvaged
        cli = peak_rss_mb("cli", "recover", str(cut), "--out", out)
    rss = statistics.median(r for r, _ in runs)
    rate = statistics.median(src_mb / s for _, s in runs)
    floor_mb = statistics.median(floor)
    rows = [
        Row(
            f"recover peak RSS, {src_mb:.0f} MB log cut short (MB)",
            f"{rss:.1f}",
            "",
            None,
            f"<= {LIMIT_MB} MB",
            rss <= LIMIT_MB,
        ),
        Row(
            "recover: the same process, imports only (MB); above it: recover's own",
            f"{floor_mb:.1f}",
            "",
            None,
            "report",
            None,
        ),
        Row(
            "recover speed incl. process start (MB/s of damaged log)",
            f"{rate:.0f}",
            "",
            None,
            "report",
            None,
        ),
        Row(
            "`avlogs recover` CLI peak RSS (MB; imports every verb first)",
            f"{cli[0]:.0f}",
            "",
            None,
            "report",
            None,
        ),
    ]
    print_table(rows, f"recover ({src_mb:.0f} MB cut log, median of {repeats} fresh processes)")
    write_result(
        "recover",
        rows,
        {
            "log_mb": src_mb,
            "repeats": repeats,
            "peak_rss_mb": [r for r, _ in runs],
            "seconds": [s for _, s in runs],
            "imports_only_rss_mb": floor,
            "cli_rss_mb": cli[0],
        },
    )


if __name__ == "__main__":
    main()
