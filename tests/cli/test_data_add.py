"""``avlogs data add``: hashed entries for imported (or any) flights, then ``data verify``.

Real flight logs written by the real writer (the ``make_flight`` fixture), with the
metadata ``avlogs import`` gives a recording: source ``import``, label ``unknown``, no
split, no seed. Every refusal leaves the manifest byte-identical and no file behind.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from pathlib import Path

import pytest
from mcap.writer import Writer

from avlogs.cli.main import main
from avlogs.io.manifest import embedded_manifest, file_sha256, load_manifest
from avlogs.models.dataset import load_flight_refs
from avlogs.types import FlightKind, FlightMeta, FlightSource, Split
from tests.conftest import WrittenFlight, grid_meta

MakeFlight = Callable[..., WrittenFlight]


def imported_meta(flight_id: str, label: str = "unknown") -> FlightMeta:
    """What ``avlogs import`` records for a recording (no split, no seed)."""
    return FlightMeta(
        flight_id, label, FlightKind.FREE_FLIGHT, FlightSource.IMPORT, generator="avlogs import"
    )


@pytest.fixture
def bags(make_flight: MakeFlight) -> list[WrittenFlight]:
    """Two imported free flights under ``tmp_path/data``: 4 and 6 frames."""
    return [
        make_flight("data/bag-01.mcap", n=4, meta=imported_meta("bag-01")),
        make_flight("data/sub/bag-02.mcap", n=6, meta=imported_meta("bag-02")),
    ]


def add(*argv: object) -> int:
    return main(["data", "add", *map(str, argv)])


def files_under(folder: Path) -> dict[Path, bytes]:
    return {p: p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_add_then_verify(
    bags: list[WrittenFlight], tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    manifest = tmp_path / "data" / "bebop.yaml"
    flights = [b.path for b in bags]
    assert add(*flights, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    out, err = capsys.readouterr()
    assert "added bag-01: free-flight of a mug (bag-01, train, 4 frames) at bag-01.mcap" in out
    assert f"created {manifest}: 2 flights, 10 frames, classes mug" in out
    assert "itself records label 'unknown'; the manifest lists it as 'mug'" in err

    m = load_manifest(manifest)
    assert (m.name, m.root, m.classes, m.seed) == ("bebop", ".", ("mug",), None)
    for e, b in zip(m.entries, bags, strict=True):
        assert e.flight_id == b.meta.flight_id and e.instance == b.meta.flight_id
        assert e.path == b.path.relative_to(tmp_path / "data").as_posix()
        assert e.sha256 == file_sha256(b.path) and e.frames == len(b.stamps_ns)
        assert e.kind is FlightKind.FREE_FLIGHT and e.source is FlightSource.IMPORT
        assert (e.label, e.split, e.seed, e.params) == ("mug", Split.TRAIN, None, {})
    text = manifest.read_text()
    assert "format: avlogs-manifest/1" in text and "source: import" in text
    assert "seed" not in text and "params" not in text and "object" not in text

    assert main(["data", "verify", "--manifest", str(manifest)]) == 0
    assert "2 flights, 10 frames" in capsys.readouterr().out


def test_json_prints_the_added_entries(
    bags: list[WrittenFlight], tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    manifest = tmp_path / "data" / "m.yaml"
    argv = ["--manifest", manifest, "--label", "box", "--split", "val", "--json"]
    assert add(bags[0].path, *argv, "--id", "mine", "--instance", "box-07") == 0
    got = json.loads(capsys.readouterr().out)
    assert got["created"] is True and got["manifest"] == str(manifest)
    assert got["added"] == [
        {
            "id": "mine",
            "path": "bag-01.mcap",
            "label": "box",
            "instance": "box-07",
            "kind": "free-flight",
            "source": "import",
            "split": "val",
            "frames": 4,
            "sha256": file_sha256(bags[0].path),
        }
    ]
    assert add(bags[1].path, "--manifest", manifest, "--label", "pen", "--split", "test") == 0
    m = load_manifest(manifest)
    assert m.classes == ("box", "pen") and [e.flight_id for e in m.entries] == ["mine", "bag-02"]


def test_seedless_entries_feed_training(bags: list[WrittenFlight], tmp_path: Path):
    manifest = tmp_path / "data" / "m.yaml"
    assert add(bags[0].path, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    assert add(bags[1].path, "--manifest", manifest, "--label", "pen", "--split", "test") == 0
    refs, classes, root = load_flight_refs(manifest)
    assert classes == ("mug", "pen") and root == tmp_path / "data"
    assert [(r.flight_id, r.label, r.split, r.instance) for r in refs] == [
        ("bag-01", "mug", Split.TRAIN, "bag-01"),
        ("bag-02", "pen", Split.TEST, "bag-02"),
    ]
    assert [r.path for r in refs] == [b.path.resolve() for b in bags]
    assert refs[0].sha256 == file_sha256(bags[0].path)
    assert load_flight_refs(manifest, kinds=("grid-scan",))[0] == ()


def test_simulate_refuses_flights_it_cannot_regenerate(
    bags: list[WrittenFlight], tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    manifest = tmp_path / "data" / "m.yaml"
    assert add(bags[0].path, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    before = files_under(tmp_path)
    capsys.readouterr()
    assert main(["simulate", "--manifest", str(manifest), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: Flight 'bag-01' was not simulated (source 'import'), so")
    assert "cannot regenerate it" in err and "--only ID" in err
    assert files_under(tmp_path) == before


def test_label_and_split_from_the_flight(
    make_flight: MakeFlight, tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    """A simulated grid scan records its label, instance, split and seed; an added
    entry keeps them (and its source, sim), but no params: it cannot be regenerated."""
    grid = make_flight("data/grid.mcap", n=5, meta=grid_meta("grid-01"))
    manifest = tmp_path / "data" / "m.yaml"
    assert add(grid.path, "--manifest", manifest) == 0
    (e,) = load_manifest(manifest).entries
    assert (e.label, e.instance, e.split, e.kind) == ("mug", "mug-03", Split.TEST, grid.meta.kind)
    assert (e.source, e.seed, e.params, e.frames) == (FlightSource.SIM, 7, {}, 5)
    assert "source" not in manifest.read_text()
    assert main(["data", "verify", "--manifest", str(manifest)]) == 0
    capsys.readouterr()
    assert main(["simulate", "--manifest", str(manifest), "--quiet"]) == 2
    assert "has no generator params in its manifest" in capsys.readouterr().err
    # --label agreeing with the file's own is fine; --split overrides the file's.
    other = make_flight("data/grid2.mcap", n=2, meta=grid_meta("grid-02"))
    assert add(other.path, "--manifest", manifest, "--label", "mug", "--split", "val") == 0
    assert load_manifest(manifest).entry("grid-02").split is Split.VAL


def test_root_of_a_new_manifest(
    bags: list[WrittenFlight],
    make_flight: MakeFlight,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
):
    inside = tmp_path / "m.yaml"
    argv = ["--label", "mug", "--split", "train", "--root", tmp_path / "data"]
    assert add(bags[0].path, "--manifest", inside, *argv) == 0
    assert load_manifest(inside).root == "data" and load_manifest(inside).entries[0].path == (
        "bag-01.mcap"
    )
    assert main(["data", "verify", "--manifest", str(inside)]) == 0
    # An existing manifest's own root is used without --root.
    assert add(bags[1].path, "--manifest", inside, "--label", "mug", "--split", "train") == 0
    assert load_manifest(inside).entries[1].path == "sub/bag-02.mcap"

    third = make_flight("data/sub/bag-03.mcap", n=2, meta=imported_meta("bag-03"))
    capsys.readouterr()
    sub = ["--root", tmp_path / "data" / "sub"]
    assert add(third.path, "--manifest", inside, "--label", "mug", "--split", "val", *sub) == 0
    assert "is not the manifest's own data root" in capsys.readouterr().err
    assert load_manifest(inside).entries[2].path == "bag-03.mcap"

    elsewhere = tmp_path / "manifests" / "m.yaml"
    capsys.readouterr()
    assert add(bags[0].path, "--manifest", elsewhere, *argv) == 0
    assert "so the new manifest's root is '.': pass --root" in capsys.readouterr().err
    assert load_manifest(elsewhere).root == "."
    root = ["--root", str(tmp_path / "data")]
    assert main(["data", "verify", "--manifest", str(elsewhere), *root]) == 0


def test_old_manifest_with_object_gets_label(bags: list[WrittenFlight], tmp_path: Path):
    manifest = tmp_path / "data" / "old.yaml"
    manifest.write_text(
        "format: avlogs-manifest/1\nname: old\nroot: .\nclasses: [pen]\nflights:\n"
        "- {id: old-1, path: old.mcap, object: pen, kind: free-flight, split: train, seed: 3}\n"
    )
    assert add(bags[0].path, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    m = load_manifest(manifest)
    assert [e.label for e in m.entries] == ["pen", "mug"] and m.classes == ("pen", "mug")
    assert m.entries[0].seed == 3 and m.entries[0].source is FlightSource.SIM
    assert "object" not in manifest.read_text() and "label: pen" in manifest.read_text()


def _no_metadata_mcap(path: Path) -> Path:
    """A valid MCAP file from another tool: no ``avlogs.flight`` record."""
    with open(path, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="other")
        w.finish()
    return path


REFUSALS: dict[str, tuple[Callable[[Path, list[WrittenFlight]], list[object]], str]] = {
    "missing file": (
        lambda d, b: [d / "nope.mcap", "--split", "train", "--label", "mug"],
        r"argument FLIGHT: no such file or folder: '.*nope\.mcap'",
    ),
    "not a flight log": (
        lambda d, b: [d / "notes.mcap", "--split", "train", "--label", "mug"],
        r"notes\.mcap is not an avlogs flight log: .*notes\.mcap is not an MCAP file .* Pass an"
        r" \.mcap flight log\. To add a recording, convert it first with `avlogs import SRC",
    ),
    "mcap without avlogs metadata": (
        lambda d, b: [d / "other.mcap", "--split", "train", "--label", "mug"],
        r"other\.mcap is an MCAP file without the avlogs flight metadata, so it is not an"
        r" avlogs flight log; convert it with `avlogs import",
    ),
    "a folder": (
        lambda d, b: [d / "sub", "--split", "train", "--label", "mug"],
        r"sub is not an avlogs flight log: .*sub is a directory, not a flight log",
    ),
    "duplicate id": (
        lambda d, b: [b[1].path, "--id", "bag-01", "--split", "train", "--label", "mug"],
        r"Flight id 'bag-01' of .*bag-02\.mcap is already in .*m\.yaml \(for bag-01\.mcap\);"
        r" ids must be unique\. Pass --id NEW_ID",
    ),
    "duplicate id among the flights": (
        lambda d, b: [b[1].path, b[1].path, "--split", "train", "--label", "mug"],
        r"bag-02\.mcap is given twice; each file is listed once",
    ),
    "file already listed": (
        lambda d, b: [b[0].path, "--id", "again", "--split", "train", "--label", "mug"],
        r"bag-01\.mcap is already in .*m\.yaml as 'bag-01' \(bag-01\.mcap\); each file is",
    ),
    "outside the root": (
        lambda d, b: [d.parent / "stray.mcap", "--split", "train", "--label", "mug"],
        r"stray\.mcap lies outside the data root .*data; manifest paths are relative to it\."
        r" Pass --root DIR with a folder that holds the flight, or move the file under",
    ),
    "bad split": (
        lambda d, b: [b[1].path, "--split", "holdout", "--label", "mug"],
        r"argument --split: invalid choice: 'holdout'",
    ),
    "no split": (
        lambda d, b: [b[1].path, "--label", "mug"],
        r"bag-02\.mcap records no split; pass --split train, val or test",
    ),
    "label with a path separator": (
        lambda d, b: [b[1].path, "--split", "train", "--label", "mugs/big"],
        r"argument --label: expected a name without path separators",
    ),
    "instance with a path separator": (
        lambda d, b: [b[1].path, "--split", "train", "--label", "mug", "--instance", "../x"],
        r"argument --instance: expected a name without path separators",
    ),
    "no label": (
        lambda d, b: [b[1].path, "--split", "train"],
        r"bag-02\.mcap records no label \('unknown'\); pass --label",
    ),
    "label disagrees with the file": (
        lambda d, b: [d / "pen.mcap", "--split", "train", "--label", "mug"],
        r"--label 'mug' disagrees with .*pen\.mcap, whose metadata says it shows a 'pen'",
    ),
    "a file label that is not a name": (
        lambda d, b: [d / "weird.mcap", "--split", "train"],
        r"The label 'big/mug' of .*weird\.mcap is not a plain name \(no path separators",
    ),
    "--id with two flights": (
        lambda d, b: [b[1].path, d / "pen.mcap", "--id", "x", "--split", "train"],
        r"--id 'x' names one flight, but 2 were given",
    ),
    "a new --name for an existing manifest": (
        lambda d, b: [b[1].path, "--split", "train", "--label", "mug", "--name", "other"],
        r"Manifest .*m\.yaml is named 'm'; --name 'other' only names a new manifest",
    ),
}


@pytest.mark.parametrize("case", sorted(REFUSALS))
def test_refusals_leave_the_manifest_as_it_was(
    case: str,
    bags: list[WrittenFlight],
    make_flight: MakeFlight,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
):
    data = tmp_path / "data"
    manifest = data / "m.yaml"
    assert add(bags[0].path, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    (data / "notes.mcap").write_text("not a flight\n")
    _no_metadata_mcap(data / "other.mcap")
    make_flight("stray.mcap", n=1, meta=imported_meta("stray"))
    make_flight("data/pen.mcap", n=1, meta=imported_meta("pen-1", label="pen"))
    make_flight("data/weird.mcap", n=1, meta=imported_meta("weird", label="big/mug"))
    before = files_under(tmp_path)
    capsys.readouterr()
    argv, match = REFUSALS[case]
    assert add(*argv(data, bags), "--manifest", manifest) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.startswith("error: ") and err.count("\n") == 1
    assert re.search(match, err), err
    assert files_under(tmp_path) == before  # the manifest byte-identical, nothing new


def test_refusal_creates_no_manifest(bags: list[WrittenFlight], tmp_path: Path):
    manifest = tmp_path / "data" / "new" / "m.yaml"
    argv = ["--manifest", manifest, "--split", "train"]  # no label: the file has none
    assert add(bags[0].path, *argv) == 2
    assert not manifest.parent.exists()


def test_the_embedded_manifest_is_never_edited(
    bags: list[WrittenFlight], tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    path = embedded_manifest()
    before = path.read_bytes()
    argv = ["--root", tmp_path / "data", "--label", "mug", "--split", "train"]
    assert add(bags[0].path, "--manifest", path, *argv) == 2
    err = capsys.readouterr().err
    assert "is inside the avlogs package (the embedded manifest defines the demo" in err
    assert path.read_bytes() == before


def test_a_flight_without_frames_is_added_with_a_note(
    make_flight: MakeFlight, tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    empty = make_flight("data/empty.mcap", n=0, meta=imported_meta("empty"))
    manifest = tmp_path / "data" / "m.yaml"
    assert add(empty.path, "--manifest", manifest, "--label", "mug", "--split", "train") == 0
    err = capsys.readouterr().err
    assert "note: " in err and "has no camera frames (no /camera/image/compressed" in err
    assert err.count("note: ") == 2  # and the one about the file's own label
    assert load_manifest(manifest).entries[0].frames == 0
