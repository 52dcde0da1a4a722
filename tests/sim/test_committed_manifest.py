"""The committed ``avlogs/data/manifest.yaml`` reproduces: regenerated flights match its sha256s."""

from __future__ import annotations

from pathlib import Path

from avlogs.cli.main import main
from avlogs.io import file_sha256, load_manifest
from avlogs.io.manifest import embedded_manifest
from avlogs.types import FlightKind

MANIFEST = embedded_manifest()


def test_committed_manifest_regenerates_byte_identical(tmp_path: Path):
    manifest = load_manifest(MANIFEST)
    assert manifest.name == "demo" and len(manifest.entries) > 100
    free = min(
        (e for e in manifest.entries if e.kind is FlightKind.FREE_FLIGHT), key=lambda e: e.frames
    )
    grid = min(
        (e for e in manifest.entries if e.kind is FlightKind.GRID_SCAN), key=lambda e: e.frames
    )
    args = ["simulate", "--manifest", str(MANIFEST), "--out", str(tmp_path), "--quiet"]
    assert main([*args, "--only", free.flight_id, grid.flight_id]) == 0
    for e in (free, grid):
        assert file_sha256(tmp_path / e.path) == e.sha256, e.flight_id
