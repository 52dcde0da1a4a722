"""Factory fixtures: tiny datasets rendered by the real simulator and writer."""

from __future__ import annotations

from pathlib import Path

import pytest

from avlogs.sim import GenerationReport, build_preset, generate_dataset


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, GenerationReport]:
    """The ``tiny`` preset (seed 0) generated once per session in one process."""
    root = tmp_path_factory.mktemp("tiny")
    report = generate_dataset(
        build_preset("tiny", 0), root, progress=False, manifest_out=root / "manifest.yaml"
    )
    return root, report
