"""``avlogs info`` on simulated flights shows label, kind, grid spec and counts."""

from __future__ import annotations

import json

from avlogs.cli.main import main
from avlogs.io import load_manifest


def test_info_on_generated_flights(tiny_dataset, capsys):
    root, _ = tiny_dataset
    manifest = load_manifest(root / "manifest.yaml")
    grid = next(e for e in manifest.entries if e.kind.value == "grid-scan")
    free = next(e for e in manifest.entries if e.kind.value == "free-flight")
    assert main(["info", str(root / grid.path), str(root / free.path)]) == 0
    out = capsys.readouterr().out
    assert f"label:         {grid.label}" in out and "kind:          grid-scan" in out
    assert "grid:          3x3 cells (9)" in out
    assert "kind:          free-flight" in out and "/cmd_vel" in out
    assert main(["info", "--json", str(root / grid.path)]) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["frames"] == grid.frames and rec["pose_coverage"] == 1.0
    assert rec["grid"]["cells"] == 9 and rec["generator"]["seed"] == grid.seed
    counts = {t["topic"]: t["count"] for t in rec["topics"]}
    assert counts["/camera/gt_mask/compressed"] == grid.frames
