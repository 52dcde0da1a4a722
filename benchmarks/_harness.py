"""Shared benchmark harness: warm-up, interleaved A/B repeats, medians, one JSON per run.

This VM's speed drifts up to 3x between runs, so every ratio is taken from runs
interleaved in one process (A, B, C, A, B, C, ...), per round, and the median over
rounds is reported; absolute figures are medians with min–max.

Results go to ``benchmarks/results/`` (what ``make bench`` collects), or to the folder
named by the environment variable ``AVLOGS_BENCH_RESULTS`` (the tests use a temporary one).
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

#: Where results go unless ``AVLOGS_BENCH_RESULTS`` names another folder.
RESULTS = Path(__file__).resolve().parent / "results"
RESULTS_ENV = "AVLOGS_BENCH_RESULTS"


def results_dir() -> Path:
    """The folder results are written to (and read from by ``run_all.py``)."""
    return Path(os.environ.get(RESULTS_ENV) or RESULTS)


@dataclass
class Row:
    """One line of the printed table: a figure, ours vs the peer, and its target."""

    figure: str
    ours: str
    peer: str
    ratio: float | None
    target: str
    met: bool | None

    def cells(self) -> list[str]:
        ratio = "" if self.ratio is None else f"{self.ratio:.2f}x"
        met = "" if self.met is None else ("yes" if self.met else "NO")
        return [self.figure, self.ours, self.peer, ratio, self.target, met]


def interleave(
    cases: dict[str, Callable[[], Any]], repeats: int, warmup: int = 1
) -> dict[str, list[float]]:
    """Run each case ``warmup`` times, then ``repeats`` rounds of all cases in turn.

    The order rotates each round so no case always runs first. Returns seconds per run.
    """
    names = list(cases)
    for _ in range(warmup):
        for name in names:
            cases[name]()
    times: dict[str, list[float]] = {n: [] for n in names}
    for r in range(repeats):
        order = names[r % len(names) :] + names[: r % len(names)]
        for name in order:
            t0 = time.perf_counter()
            cases[name]()
            times[name].append(time.perf_counter() - t0)
    return times


def median(xs: list[float]) -> float:
    return float(statistics.median(xs))


def paired_ratio(num: list[float], den: list[float]) -> float:
    """Median over rounds of ``num[i] / den[i]`` (runs of the same round are paired)."""
    return median([a / b for a, b in zip(num, den, strict=True)])


def spread(xs: list[float], scale: float = 1.0) -> str:
    """``median (min–max)`` of ``scale / x`` — e.g. frames/s from seconds per run."""
    rates = sorted(scale / x for x in xs)
    return f"{median(rates):,.0f} ({rates[0]:,.0f}–{rates[-1]:,.0f})"


def machine_info() -> dict[str, Any]:
    """Cores, Python, platform and library versions that shape the numbers."""
    info: dict[str, Any] = {
        "cpus": os.cpu_count(),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
    }
    for mod in ("numpy", "cv2", "mcap", "rosbags", "torch", "mujoco", "rerun"):
        try:
            m = __import__(mod)
            info[mod] = getattr(m, "__version__", "?")
        except ImportError:
            pass
    try:
        import torch

        info["torch_threads"] = torch.get_num_threads()
    except ImportError:
        pass
    return info


def print_table(rows: list[Row], title: str) -> None:
    head = ["figure", "ours", "peer", "ratio", "target", "met"]
    body = [r.cells() for r in rows]
    widths = [max(len(x) for x in col) for col in zip(head, *body, strict=True)]
    print(f"\n{title}")
    for line in [head, ["-" * w for w in widths], *body]:
        print("  ".join(x.ljust(w) for x, w in zip(line, widths, strict=True)))


def write_result(name: str, rows: list[Row], extra: dict[str, Any]) -> Path:
    """Write ``NAME.json`` (atomically) to :func:`results_dir` with the rows, raw data, machine."""
    folder = results_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.json"
    tmp = path.with_suffix(".json.tmp")
    payload = {"benchmark": name, "machine": machine_info(), "rows": [asdict(r) for r in rows]}
    payload.update(extra)
    tmp.write_text(json.dumps(payload, indent=2, sort_keys=True))
    os.replace(tmp, path)
    return path
