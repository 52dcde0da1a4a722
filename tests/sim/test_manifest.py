"""Manifest round trip, verify findings, path escapes, malformed files, the CLI."""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from avlogs.cli.main import main
from avlogs.errors import ConfigError
from avlogs.sim import (
    GenerationReport,
    ManifestEntry,
    build_preset,
    load_manifest,
    save_manifest,
    verify_manifest,
)
from avlogs.types import FlightKind, Split


def test_round_trip(tmp_path: Path) -> None:
    manifest = build_preset("demo", 3)
    path = save_manifest(manifest, tmp_path / "m.yaml")
    assert load_manifest(path) == manifest


def test_verify_reports_each_problem(
    tiny_dataset: tuple[Path, GenerationReport], tmp_path: Path
) -> None:
    src, report = tiny_dataset
    root = tmp_path / "data"
    shutil.copytree(src, root)
    m = report.manifest
    e0, e1, e2 = m.entries[0], m.entries[1], m.entries[2]
    (root / e0.path).unlink()
    with open(root / e1.path, "ab") as f:
        f.write(b"x")
    bad = replace(m, entries=(*m.entries, replace(e2, label="cup"), e2))
    found = {(p.flight_id, p.kind) for p in verify_manifest(bad, root)}
    assert (e0.flight_id, "missing") in found
    assert (e1.flight_id, "checksum") in found
    assert (e2.flight_id, "unknown-label") in found
    assert (e2.flight_id, "duplicate-id") in found
    assert verify_manifest(m, src) == []


def test_path_escape_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="escapes the data root"):
        ManifestEntry("x", "../../etc/x", "mug", "mug-00", FlightKind.FREE_FLIGHT, Split.TRAIN, 0)
    text = (
        "format: avlogs-manifest/1\nflights:\n- {id: x, path: ../../etc/x, object: mug,"
        " kind: free-flight, split: train, seed: 0}\n"
    )
    (tmp_path / "m.yaml").write_text(text)
    with pytest.raises(ConfigError, match="escapes the data root"):
        load_manifest(tmp_path / "m.yaml")


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("flights: [", "not valid YAML"),
        ("- 1\n- 2\n", "YAML mapping"),
        ("format: other\nflights: []\n", "format 'other'"),
        ("format: avlogs-manifest/1\nflights:\n- {id: a, object: mug}\n", "has no 'path', 'kind', 'split', 'seed' keys; every flight needs id, path, object,"),
        (
            "format: avlogs-manifest/1\nflights:\n- {id: a, path: a.mcap, object: mug,"
            " kind: flying, split: train, seed: 0}\n",
            "flying",
        ),
    ],
)
def test_malformed_manifest(tmp_path: Path, text: str, match: str) -> None:
    (tmp_path / "m.yaml").write_text(text)
    with pytest.raises(ConfigError, match=match):
        load_manifest(tmp_path / "m.yaml")


def test_cli_verify(
    tiny_dataset: tuple[Path, GenerationReport], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    root, _ = tiny_dataset
    assert main(["data", "verify", "--manifest", str(root / "manifest.yaml")]) == 0
    assert "OK" in capsys.readouterr().out
    copy = tmp_path / "copy"
    shutil.copytree(root, copy)
    victim = next((copy / "free").iterdir())
    victim.unlink()
    assert main(["data", "verify", "--manifest", str(copy / "manifest.yaml")]) == 1
    err = capsys.readouterr().err
    assert "missing:" in err and victim.name in err
    (tmp_path / "bad.yaml").write_text("flights: [")
    assert main(["data", "verify", "--manifest", str(tmp_path / "bad.yaml")]) == 2
    assert capsys.readouterr().err.startswith("error: ")


def test_cli_simulate_and_sheet(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sim"
    manifest = build_preset("tiny", 0)
    grid = next(e for e in manifest.entries if e.kind is FlightKind.GRID_SCAN)
    assert (
        main(
            ["simulate", "--preset", "tiny", "--out", str(out), "--quiet", "--only", grid.flight_id]
        )
        == 0
    )
    assert "simulated 1 flights" in capsys.readouterr().out
    saved = load_manifest(out / "manifest.yaml")
    assert saved.entry(grid.flight_id).sha256 is not None
    png = tmp_path / "sheet.png"
    assert main(["data", "sheet", str(out / grid.path), "--out", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["simulate", "--manifest", str(tmp_path / "none.yaml")]) == 2
    assert "argument --manifest: no such file or folder" in capsys.readouterr().err


def test_missing_key_names_only_what_is_missing(tmp_path: Path) -> None:
    """A flight missing only ``seed`` is told so; the optional keys are not "missing"."""
    path = tmp_path / "m.yaml"
    path.write_text(
        "format: avlogs-manifest/1\nflights:\n"
        "- {id: a, path: a.mcap, object: mug, kind: free-flight, split: train}\n"
    )
    with pytest.raises(ConfigError) as err:
        load_manifest(path)
    text = str(err.value)
    assert "flight 'a' has no 'seed' key; every flight needs" in text
    assert "(optional: instance, params, frames, sha256)" in text
    assert "'params'" not in text and "'frames'" not in text


def test_verify_suggests_the_real_command(
    tiny_dataset: tuple[Path, GenerationReport], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src, report = tiny_dataset
    root = tmp_path / "data"
    shutil.copytree(src, root)
    path = save_manifest(report.manifest, tmp_path / "m.yaml")
    (root / report.manifest.entries[0].path).unlink()
    assert main(["data", "verify", "--manifest", str(path), "--root", str(root)]) == 1
    err = capsys.readouterr().err
    assert f"run `avlogs simulate --manifest {path} --out {root}`" in err
    assert "MANIFEST" not in err
