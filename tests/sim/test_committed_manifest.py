"""The committed ``avlogs/data/manifest.yaml`` reproduces under the dataset contract:
regenerated flights are byte-identical to its sha256s or within tolerance of its
fingerprints (``manifest.fingerprints.npz``), on whatever CPU this runs."""

from __future__ import annotations

import json
from pathlib import Path

from avlogs.cli.main import main
from avlogs.io import load_manifest
from avlogs.io.contract import CHECK_FILE, fingerprints_path, load_fingerprints
from avlogs.io.manifest import embedded_manifest
from avlogs.types import FlightKind

MANIFEST = embedded_manifest()


def test_every_committed_flight_has_a_fingerprint():
    manifest = load_manifest(MANIFEST)
    prints = load_fingerprints(fingerprints_path(MANIFEST))
    assert set(prints) == {e.flight_id for e in manifest.entries}
    for e in manifest.entries:
        assert len(prints[e.flight_id].frames) == e.frames, e.flight_id


def test_committed_manifest_regenerates_under_the_contract(tmp_path: Path, capsys):  # type: ignore[no-untyped-def]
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
    check = json.loads((tmp_path / CHECK_FILE).read_text())
    with capsys.disabled():  # which of the two held here, for whoever reads the log
        print(
            f"\ncontract on this machine: {check['identical']} identical,"
            f" {check['within_tolerance']} within tolerance, max |Δ| {check['max_abs_diff']}"
        )
    for e in (free, grid):
        verdict = check["entries"][e.flight_id]
        assert verdict["result"] in ("identical", "within_tolerance"), verdict
        assert verdict["manifest_sha256"] == e.sha256
