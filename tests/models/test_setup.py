"""Training through the library alone (``avlogs.models``) equals ``avlogs train``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from safetensors.torch import load_file

from avlogs.cli.main import main
from avlogs.errors import ConfigError, ModelError
from avlogs.models import TrainOptions, prepare_training, run_training, train_from_manifest
from avlogs.types import Split
from tests.cli.test_train import write_dataset


@pytest.fixture(scope="module")
def manifest(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_dataset(
        tmp_path_factory.mktemp("lib-train"),
        [
            ("pen-a", "pen", Split.TRAIN, 12),
            ("pen-b", "pen", Split.TRAIN, 12),
            ("mug-a", "mug", Split.TRAIN, 12),
            ("mug-b", "mug", Split.TRAIN, 12),
            ("pen-t", "pen", Split.TEST, 4),
            ("mug-t", "mug", Split.TEST, 4),
        ],
    )


def test_library_training_equals_the_cli(manifest: Path, tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    cli_run, lib_run = tmp_path / "cli", tmp_path / "lib"
    flags = ["--preset", "tiny", "--seed", "3", "--input-size", "40x24", "--segment", "none"]
    argv = ["train", "--manifest", str(manifest), "--out", str(cli_run), *flags]
    assert main([*argv, "--cache-dir", str(cache), "--quiet"]) == 0

    options = TrainOptions(seed=3, input_size=(24, 40), segmentation="none", cache_dir=cache)
    result = train_from_manifest(lib_run, manifest, options, preset="tiny", progress=False)

    assert result.epochs_run == 2
    for name in ("best", "last"):
        a = load_file(cli_run / "checkpoints" / f"{name}.safetensors")
        b = load_file(lib_run / "checkpoints" / f"{name}.safetensors")
        assert a.keys() == b.keys()
        assert all(bool((a[k] == b[k]).all()) for k in a), name
    cfg_a = json.loads((cli_run / "config.json").read_text())
    cfg_b = json.loads((lib_run / "config.json").read_text())
    for key in ("model", "train", "dataset_key"):
        assert cfg_a[key] == cfg_b[key]
    assert cfg_a["data"]["flights"] == cfg_b["data"]["flights"]
    assert (lib_run / "curves.png").stat().st_size > 0


def test_plan_resolves_options_over_the_preset(manifest: Path, tmp_path: Path) -> None:
    plan = prepare_training(
        tmp_path / "run",
        manifest,
        TrainOptions(
            epochs=1, channels="grey", input_size="32x20", val_fraction=0.5, cache_dir=False
        ),
        preset="tiny",
        progress=False,
    )
    assert plan.train_config.epochs == 1 and plan.train_config.batch_size == 4
    assert plan.model_config.input_shape == (1, 20, 32)
    assert plan.model_config.class_names == ("pen", "mug")
    assert plan.run_info["data"]["val_source"] == "held-out"
    held = set(plan.run_info["data"]["flights"]["val"])
    assert held and not held & set(plan.run_info["data"]["flights"]["train"])
    assert run_training(plan, progress=False).epochs_run == 1


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"preset": "huge"}, ConfigError, "Training preset 'huge' is unknown"),
        ({"threads": 0}, ConfigError, "--threads must be >= 1, got 0"),
        ({"options": TrainOptions(segmentation="magic")}, ConfigError, "Segmentation 'magic'"),
        ({"options": TrainOptions(kinds=("grid-scan",))}, ModelError, "no training frames"),
    ],
)
def test_bad_set_up(manifest: Path, tmp_path: Path, kwargs: dict, error: type, match: str):
    options = kwargs.pop("options", TrainOptions(cache_dir=False))
    with pytest.raises(error, match=match):
        prepare_training(tmp_path / "run", manifest, options, progress=False, **kwargs)


def test_no_manifest_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="Pass --manifest"):
        prepare_training(tmp_path / "run", None, progress=False)
