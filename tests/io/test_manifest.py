"""The embedded manifest: found inside the package, and never given a data root there."""

from __future__ import annotations

from pathlib import Path

import pytest

import avlogs
from avlogs.cli.main import main
from avlogs.errors import ConfigError
from avlogs.io.manifest import embedded_manifest, load_manifest, manifest_root, save_manifest

PACKAGE = Path(avlogs.__file__).resolve().parent


def test_embedded_manifest_is_the_packaged_demo_dataset():
    path = embedded_manifest()
    assert path == PACKAGE / "data" / "manifest.yaml" and path.is_file()
    manifest = load_manifest(path)
    assert manifest.name == "demo" and len(manifest.entries) == 480


def test_no_data_root_inside_the_package(tmp_path: Path):
    path = embedded_manifest()
    manifest = load_manifest(path)
    with pytest.raises(ConfigError, match=r"data/flights of manifest .* lies inside the avlogs"):
        manifest_root(path, manifest)
    with pytest.raises(ConfigError, match="Name a folder of your own: --out DIR"):
        manifest_root(tmp_path / "m.yaml", manifest, PACKAGE / "report")
    with pytest.raises(ConfigError, match="lies inside the avlogs package"):
        manifest_root(tmp_path / "m.yaml", manifest, PACKAGE)
    assert manifest_root(path, manifest, tmp_path) == tmp_path
    assert manifest_root(tmp_path / "m.yaml", manifest) == tmp_path / "flights"


def test_cli_verify_embedded_needs_a_root(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    assert main(["data", "verify"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: The data root ") and "--root DIR" in err
    assert main(["data", "verify", "--root", str(tmp_path)]) == 1
    assert "480 flights" in capsys.readouterr().out


def test_embedded_manifest_uses_label_and_round_trips_byte_identically(tmp_path: Path):
    """The class key is ``label`` (not its old name ``object``), and saving the loaded
    manifest writes the committed file exactly (the demo's sha256s are part of it)."""
    path = embedded_manifest()
    text = path.read_text()
    assert text.count("\n  label: ") == 480 and "object" not in text
    assert save_manifest(load_manifest(path), tmp_path / "m.yaml").read_text() == text
