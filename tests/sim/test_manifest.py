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
        (
            "format: avlogs-manifest/1\nflights:\n- {id: a, object: mug}\n",
            "has no 'path', 'kind', 'split', 'seed' keys; every flight needs id, path, label,",
        ),
        (
            "format: avlogs-manifest/1\nflights:\n- {id: a, path: a.mcap, label: mug,"
            " kind: free-flight, split: train, source: drone}\n",
            r"'drone' is not a valid FlightSource; .* sources \['sim', 'bebop', 'import'\]",
        ),
        (
            "format: avlogs-manifest/1\nflights:\n- {id: a, path: a.mcap, kind: free-flight,"
            " split: train, seed: 0}\n",
            "flight 'a' has no 'label' key;",
        ),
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
    assert "(optional: instance, source, seed, params, frames, sha256;" in text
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


ENTRY = "{id: a, path: a.mcap, kind: free-flight, split: train, seed: 0"


@pytest.mark.parametrize(
    "keys", ["object: mug", "label: mug", "label: mug, object: mug"], ids=["old", "new", "both"]
)
def test_label_key_and_its_old_name(tmp_path: Path, keys: str) -> None:
    """``label`` is the class key; ``object``, its old name, is still read (both: equal)."""
    path = tmp_path / "m.yaml"
    path.write_text(f"format: avlogs-manifest/1\nclasses: [mug]\nflights:\n- {ENTRY}, {keys}}}\n")
    manifest = load_manifest(path)
    assert manifest.entries[0].label == "mug"
    save_manifest(manifest, path)
    text = path.read_text()
    assert "  label: mug\n" in text and "object" not in text
    assert load_manifest(path) == manifest


def test_label_and_object_that_disagree_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(f"format: avlogs-manifest/1\nflights:\n- {ENTRY}, label: mug, object: pen}}\n")
    with pytest.raises(
        ConfigError,
        match=r"flight 'a' has label 'mug' and object 'pen'; 'object' is the old name of"
        r" 'label', so they must agree\. Keep only 'label'\.",
    ):
        load_manifest(path)


def test_seed_is_optional_only_for_flights_not_simulated(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    entry = "{id: a, path: a.mcap, label: mug, kind: grid-scan, split: test"
    for source in ("import", "bebop"):
        path.write_text(f"format: avlogs-manifest/1\nflights:\n- {entry}, source: {source}}}\n")
        (e,) = load_manifest(path).entries
        assert (e.source.value, e.seed, e.params, e.simulated) == (source, None, {}, False)
        save_manifest(load_manifest(path), path)
        text = path.read_text()
        assert f"source: {source}" in text and "seed" not in text and "params" not in text
    for tail in ("}", ", source: sim}", ", seed: null}"):
        path.write_text(f"format: avlogs-manifest/1\nflights:\n- {entry}{tail}\n")
        with pytest.raises(ConfigError, match="flight 'a' has no 'seed' key; every flight"):
            load_manifest(path)
    with pytest.raises(ConfigError, match=r"is simulated \(source 'sim'\) but has no seed"):
        ManifestEntry("a", "a.mcap", "mug", "mug-00", FlightKind.FREE_FLIGHT, Split.TRAIN)


def test_simulated_entries_are_written_as_before(tmp_path: Path) -> None:
    """A preset's entries have no ``source`` key (sim is the default) and always
    ``seed`` and ``params``; the manifest's own ``seed`` is written when set."""
    manifest = build_preset("tiny", 5)
    text = save_manifest(manifest, tmp_path / "m.yaml").read_text()
    assert "source" not in text and "\nseed: 5\n" in text
    assert text.count("  seed: ") == text.count("\n- id: ") == len(manifest.entries)
    assert all(e.simulated for e in manifest.entries)
    bare = save_manifest(replace(manifest, seed=None), tmp_path / "n.yaml").read_text()
    assert "\nseed:" not in bare and load_manifest(tmp_path / "n.yaml").seed is None


def test_simulate_refuses_a_manifest_with_imported_flights(
    tiny_dataset: tuple[Path, GenerationReport],
    tmp_path: Path,
    make_flight,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """``simulate --manifest`` refuses, before rendering anything, a flight it cannot
    regenerate; ``--only`` the simulated ones still works (here: all already present)."""
    from avlogs.types import FlightMeta, FlightSource

    src, report = tiny_dataset
    root = tmp_path / "data"
    shutil.copytree(src, root)
    meta = FlightMeta("bag-01", "mug", FlightKind.FREE_FLIGHT, FlightSource.IMPORT)
    flight = make_flight("data/real/bag-01.mcap", n=3, meta=meta)
    manifest = root / "manifest.yaml"
    argv = ["data", "add", str(flight.path), "--manifest", str(manifest), "--split", "train"]
    assert main(argv) == 0
    assert main(["data", "verify", "--manifest", str(manifest)]) == 0
    before = {p: p.read_bytes() for p in root.rglob("*") if p.is_file()}
    capsys.readouterr()
    assert main(["simulate", "--manifest", str(manifest), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: Flight 'bag-01' was not simulated (source 'import'), so")
    assert {p: p.read_bytes() for p in root.rglob("*") if p.is_file()} == before
    ids = [e.flight_id for e in report.manifest.entries]
    assert main(["simulate", "--manifest", str(manifest), "--quiet", "--only", *ids]) == 0
    assert f"skipped {len(ids)} already present" in capsys.readouterr().out
