"""Every benchmark script runs in ``--quick`` mode (a smoke run: nothing about speed)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
SCRIPTS = sorted(
    p for p in BENCH.glob("*.py") if not p.name.startswith("_") and p.name != "run_all.py"
)


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_benchmark_runs_quick(script: Path):
    res = subprocess.run(
        [sys.executable, str(script), "--quick"],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    assert "figure" in res.stdout  # printed its table
    result = json.loads((BENCH / "results" / f"{script.stem}.json").read_text())
    assert result["rows"] and {"figure", "ours", "peer", "ratio", "target", "met"} <= set(
        result["rows"][0]
    )
