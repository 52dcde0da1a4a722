"""Every benchmark script runs in ``--quick`` mode (a smoke run: nothing about speed).

Results go to a temporary folder (``AVLOGS_BENCH_RESULTS``), never over
``benchmarks/results/``, which holds the output of ``make bench``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
SCRIPTS = sorted(
    p for p in BENCH.glob("*.py") if not p.name.startswith("_") and p.name != "run_all.py"
)
#: Scripts that take their output path as an option instead of from the harness.
OUT_OPTION = {"perception": "--out"}


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_benchmark_runs_quick(script: Path, tmp_path: Path):
    out = tmp_path / "results"
    result = out / f"{script.stem}.json"
    extra = [OUT_OPTION[script.stem], str(result)] if script.stem in OUT_OPTION else []
    theirs = BENCH / "results" / f"{script.stem}.json"
    before = theirs.stat().st_mtime_ns if theirs.exists() else None
    res = subprocess.run(
        [sys.executable, str(script), "--quick", *extra],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        env={**os.environ, "AVLOGS_BENCH_RESULTS": str(out)},
    )
    assert res.returncode == 0, res.stderr[-2000:]
    assert "figure" in res.stdout  # printed its table
    rows = json.loads(result.read_text())["rows"]
    assert rows and {"figure", "ours", "peer", "ratio", "target", "met"} <= set(rows[0])
    after = theirs.stat().st_mtime_ns if theirs.exists() else None
    assert after == before  # `make bench`'s result is untouched
