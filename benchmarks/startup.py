"""Start-up time of the command line: ``avlogs --help``, ``--version`` and ``info FLIGHT``.

Each command runs as a fresh process (the console script of this environment), the
cases interleaved round by round; the figure is the median wall time. Target: <= 0.3 s
each (the verbs import torch, pandas, OpenCV, MuJoCo and rerun only inside ``run()``).
The floor beside it is a bare interpreter start (``python -c pass``), the time no
command can beat. ``info`` reads a 300-frame flight with poses (its header stamps and
pose coverage).

Run: ``.venv/bin/python benchmarks/startup.py [--quick]``.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, median, print_table, write_result

from avlogs.io import FlightWriter
from avlogs.types import FlightKind, FlightMeta, FlightSource, Pose

TARGET_S = 0.3


def write_flight(path: Path, frames: int = 300) -> None:
    meta = FlightMeta("bench-startup", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(path, meta) as w:
        for i in range(frames):
            t = 10**18 + i * 33_333_333
            w.add_frame(t, bytes(2000 + i))
            w.add_pose(t, Pose((0.001 * i, 0.0, -1.0)))


def command() -> list[str]:
    """The installed console script beside this interpreter, else ``python -m avlogs``."""
    script = Path(sys.executable).with_name("avlogs")
    found = script if script.exists() else shutil.which("avlogs")
    return [str(found)] if found else [sys.executable, "-m", "avlogs"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="3 rounds instead of 21")
    args = ap.parse_args()
    repeats = 3 if args.quick else 21
    avlogs = command()
    with tempfile.TemporaryDirectory() as tmp:
        flight = Path(tmp) / "flight.mcap"
        write_flight(flight)

        def run(*argv: str) -> None:
            subprocess.run([*argv], check=True, stdout=subprocess.DEVNULL)

        cases = {
            "floor": lambda: run(sys.executable, "-c", "pass"),
            "--help": lambda: run(*avlogs, "--help"),
            "--version": lambda: run(*avlogs, "--version"),
            "info": lambda: run(*avlogs, "info", str(flight)),
        }
        times = interleave(cases, repeats)
    floor = median(times["floor"])
    rows = []
    for name in ("--help", "--version", "info"):
        t = median(times[name])
        rows.append(
            Row(
                f"`avlogs {name}{' FLIGHT' if name == 'info' else ''}` start-up (median s)",
                f"{t:.3f}",
                f"{floor:.3f} (bare python)",
                t / floor,
                f"<= {TARGET_S} s",
                t <= TARGET_S,
            )
        )
    print_table(rows, f"Start-up, median of {repeats} runs each ({' '.join(avlogs)})")
    write_result("startup", rows, {"seconds": times, "command": avlogs})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
