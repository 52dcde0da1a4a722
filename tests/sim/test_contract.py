"""The dataset contract, both sides on purpose (README, "The embedded dataset"):

- a renderer output perturbed by ±1 grey level on a share of pixels (what another CPU's
  rasterizer does) regenerates with another sha256 but within tolerance, and that is
  recorded, resumed and verified;
- a changed seed, a changed object size or a changed image (a brighter scene) is
  refused with the message a changed flight always had.

Real flights of the ``tiny`` preset, rendered by MuJoCo; the perturbation wraps the real
renderer in this process (``workers=1`` renders here).
"""

from __future__ import annotations

import copy
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from avlogs.cli.main import main
from avlogs.errors import SimError
from avlogs.io import file_sha256, load_manifest, save_manifest, verify_manifest
from avlogs.io.contract import (
    CHECK_FILE,
    fingerprint_manifest,
    fingerprints_path,
    load_fingerprints,
    save_fingerprints,
)
from avlogs.sim import GenerationReport, generate_dataset
from avlogs.sim import flights as sim_flights

#: Two small flights of the tiny preset: a free flight and the grid scan with masks.
IDS = ("tiny-pen-00-free0", "tiny-mug-01-grid0")


@pytest.fixture(scope="module")
def reference(
    tiny_dataset: tuple[Path, GenerationReport], tmp_path_factory: pytest.TempPathFactory
) -> Path:
    """A manifest of two tiny flights, with sha256s and fingerprints beside it."""
    root, report = tiny_dataset
    folder = tmp_path_factory.mktemp("reference")
    m = report.manifest
    sub = replace(m, entries=tuple(e for e in m.entries if e.flight_id in IDS))
    path = save_manifest(sub, folder / "manifest.yaml")
    save_fingerprints(fingerprint_manifest(sub, root), fingerprints_path(path))
    return path


def _perturbed(monkeypatch: pytest.MonkeyPatch, delta: int, share: float) -> None:
    """Renders from here on get ``delta`` grey levels added to a ``share`` of pixels
    (both signs when ``delta`` is 1: the ±1 of another rasterizer path)."""
    real = sim_flights.SceneRenderer
    rng = np.random.default_rng(7)

    def shift(rgb: np.ndarray) -> np.ndarray:
        hit = rng.random(rgb.shape[:2]) < share
        step = rng.choice([-delta, delta], size=rgb.shape[:2]) if delta == 1 else delta
        out = rgb.astype(np.int16) + np.where(hit, step, 0)[..., None]
        return np.clip(out, 0, 255).astype(np.uint8)

    class Perturbed(real):  # type: ignore[misc, valid-type]
        def render(self, pose):  # type: ignore[no-untyped-def]
            return shift(super().render(pose))

        def render_with_mask(self, pose):  # type: ignore[no-untyped-def]
            rgb, mask = super().render_with_mask(pose)
            return shift(rgb), mask

    monkeypatch.setattr(sim_flights, "SceneRenderer", Perturbed)


def _regenerate(reference: Path, root: Path, manifest=None) -> GenerationReport:  # type: ignore[no-untyped-def]
    return generate_dataset(
        manifest or load_manifest(reference),
        root,
        progress=False,
        fingerprints=load_fingerprints(fingerprints_path(reference)),
    )


def test_unchanged_regeneration_is_identical(reference: Path, tmp_path: Path):
    report = _regenerate(reference, tmp_path)
    assert {v.result for v in report.verdicts.values()} == {"identical"}
    check = json.loads((tmp_path / CHECK_FILE).read_text())
    assert (check["flights"], check["identical"], check["within_tolerance"]) == (2, 2, 0)


def test_plus_minus_one_on_a_share_of_pixels_is_within_tolerance(
    reference: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
):
    manifest = load_manifest(reference)
    _perturbed(monkeypatch, 1, 0.05)
    report = _regenerate(reference, tmp_path)
    for e in manifest.entries:
        v = report.verdicts[e.flight_id]
        assert v.result == "within_tolerance" and v.manifest_sha256 == e.sha256
        assert v.sha256 == file_sha256(tmp_path / e.path) != e.sha256
        assert 0 <= v.max_abs_diff <= 2
    check = json.loads((tmp_path / CHECK_FILE).read_text())
    assert (check["identical"], check["within_tolerance"]) == (0, 2)
    # Accepted files are the manifest's flights for verify, and a rerun resumes them.
    assert verify_manifest(manifest, tmp_path) == []
    again = _regenerate(reference, tmp_path)
    assert again.generated == () and set(again.skipped) == set(IDS)
    # A run over some of the flights (--only) keeps the others' records.
    one = replace(manifest, entries=manifest.entries[:1])
    _regenerate(reference, tmp_path, one)
    assert json.loads((tmp_path / CHECK_FILE).read_text())["within_tolerance"] == 2
    assert verify_manifest(manifest, tmp_path) == []
    # The acceptance holds for those bytes only: another file is a checksum problem.
    target = tmp_path / manifest.entries[0].path
    target.write_bytes(target.read_bytes() + b"\0")
    assert [p.kind for p in verify_manifest(manifest, tmp_path)] == ["checksum"]


def _changed(reference: Path, change) -> object:  # type: ignore[no-untyped-def]
    manifest = load_manifest(reference)
    entries = []
    for e in manifest.entries:
        params = copy.deepcopy(dict(e.params or {}))
        entries.append(change(e, params))
    return replace(manifest, entries=tuple(entries))


def test_a_changed_seed_is_refused_with_the_current_message(reference: Path, tmp_path: Path):
    changed = _changed(reference, lambda e, p: replace(e, seed=(e.seed or 0) + 1))
    with pytest.raises(SimError, match=r"regenerated with sha256 .*, the manifest says .*seed"):
        _regenerate(reference, tmp_path, changed)


def test_a_changed_object_size_is_refused_with_the_current_message(reference: Path, tmp_path: Path):
    def bigger(e, params):  # type: ignore[no-untyped-def]
        if "free" in params:
            params["free"]["target_size_px"] = [v * 1.1 for v in params["free"]["target_size_px"]]
        return replace(e, params=params)

    changed = _changed(reference, bigger)
    sub = replace(changed, entries=changed.entries[:1])  # type: ignore[attr-defined]
    with pytest.raises(SimError, match=r"regenerated with sha256 .*, the manifest says"):
        _regenerate(reference, tmp_path, sub)


def test_a_changed_image_is_refused(
    reference: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
):
    _perturbed(monkeypatch, 12, 1.0)  # a brighter scene, poses and metadata unchanged
    with pytest.raises(SimError, match=r"not within tolerance \(mean grey block \|Δ\| 1\d"):
        _regenerate(reference, tmp_path)
    assert (
        not (tmp_path / CHECK_FILE).exists()
        or json.loads((tmp_path / CHECK_FILE).read_text())["within_tolerance"] == 0
    )


def test_no_fingerprint_means_byte_identical_or_refused(
    reference: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
):
    _perturbed(monkeypatch, 1, 0.05)
    with pytest.raises(SimError, match="has no fingerprint to check it by"):
        generate_dataset(load_manifest(reference), tmp_path, progress=False)


def test_simulate_prints_which_contract_held(reference: Path, tmp_path: Path, capsys):  # type: ignore[no-untyped-def]
    args = ["simulate", "--manifest", str(reference), "--out", str(tmp_path / "d")]
    assert main([*args, "--quiet", "--only", IDS[0]]) == 0
    assert "all 1 byte-identical to the manifest" in capsys.readouterr().out
    assert main([*args, "--json", "--only", IDS[0]]) == 0
    assert json.loads(capsys.readouterr().out)["identical"] == 1


def test_data_fingerprint_refuses_files_that_are_not_the_manifests(
    reference: Path, tmp_path: Path, capsys
):  # type: ignore[no-untyped-def]
    folder = tmp_path / "m"
    folder.mkdir()
    manifest = save_manifest(load_manifest(reference), folder / "manifest.yaml")
    root = tmp_path / "d"
    assert main(["simulate", "--manifest", str(manifest), "--out", str(root), "--quiet"]) == 0
    first = load_manifest(manifest).entries[0]
    (root / first.path).write_bytes((root / first.path).read_bytes()[:-1])
    code = main(["data", "fingerprint", "--manifest", str(manifest), "--root", str(root)])
    err = capsys.readouterr().err
    assert code != 0 and err.count("error:") == 1 and first.flight_id in err
    assert not fingerprints_path(manifest).exists()
