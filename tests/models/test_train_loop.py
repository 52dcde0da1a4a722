"""The training loop: determinism, exact resume, augmentation, run-folder rules, errors."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
import torch
from safetensors.torch import load_file

from avlogs.errors import ModelError
from avlogs.models import (
    METRIC_COLUMNS,
    AugmentConfig,
    CnnConfig,
    FlightRef,
    FrameSet,
    TrainConfig,
    to_input,
    train,
)
from avlogs.models.augment import augment_batch
from avlogs.models.preprocess import preprocess
from avlogs.models.train import epoch_seed

CFG = CnnConfig(height_px=30, width_px=40, class_names=("pen", "mug"))
TC = TrainConfig(epochs=3, batch_size=4)


def frames(n: int = 16, key: str = "k", config: CnnConfig = CFG) -> FrameSet:
    rng = np.random.default_rng(0)
    c, h, w = config.input_shape
    labels = np.arange(n, dtype=np.int64) % 2
    images = rng.integers(0, 60, (n, h, w, c), dtype=np.uint8)
    images[labels == 1, :, : w // 2] += 150  # learnable: mugs are bright on the left
    return FrameSet(
        images,
        labels,
        np.zeros(n, np.int32),
        (FlightRef("a", Path("a"), "pen"),),
        config.class_names,
        key,
    )


def weights(run: Path, name: str = "last") -> dict[str, torch.Tensor]:
    return load_file(run / "checkpoints" / f"{name}.safetensors")


def test_run_folder_and_exact_resume(tmp_path: Path):
    fs, val = frames(), frames(8)
    full = train(CFG, TC, fs, val, tmp_path / "full", progress=False)
    assert full.epochs_run == 3 and list(full.history.columns) == list(METRIC_COLUMNS)
    metrics = pd.read_csv(tmp_path / "full" / "metrics.csv")
    assert metrics["epoch"].tolist() == [1, 2, 3]
    cfg = json.loads((tmp_path / "full" / "config.json").read_text())
    assert cfg["model"] == CFG.to_dict() and cfg["train"] == TC.to_dict()
    for name in ("best", "last"):
        assert (tmp_path / "full" / "checkpoints" / f"{name}.json").is_file()
    best = json.loads((tmp_path / "full" / "checkpoints" / "best.json").read_text())
    assert best["meta"]["epoch"] == full.best_epoch
    assert full.history["val_accuracy"].max() == pytest.approx(full.best_accuracy)

    # Stop after epoch 1, resume to 3: same weights, same optimizer, same history.
    train(CFG, replace(TC, epochs=1), fs, val, tmp_path / "cut", progress=False)
    resumed = train(CFG, TC, fs, val, tmp_path / "cut", resume=True, progress=False)
    assert resumed.epochs_run == 2
    a, b = weights(tmp_path / "full"), weights(tmp_path / "cut")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    cols = ["train_loss", "train_accuracy", "val_loss", "val_accuracy"]
    pd.testing.assert_frame_equal(full.history[cols], resumed.history[cols])
    # Resuming a finished run trains nothing.
    assert train(CFG, TC, fs, val, tmp_path / "cut", resume=True, progress=False).epochs_run == 0


def test_seed_changes_weights_and_no_val_uses_train_accuracy(tmp_path: Path):
    r0 = train(CFG, replace(TC, epochs=1), frames(), None, tmp_path / "s0", progress=False)
    train(CFG, replace(TC, epochs=1, seed=1), frames(), None, tmp_path / "s1", progress=False)
    assert not torch.equal(
        weights(tmp_path / "s0")["fc.weight"], weights(tmp_path / "s1")["fc.weight"]
    )
    assert np.isnan(r0.history["val_accuracy"][0])
    assert r0.best_accuracy == r0.history["train_accuracy"][0]


def reject_constant(token: str) -> Any:
    raise ValueError(f"non-standard JSON token {token}")


def test_checkpoint_json_is_strict_and_its_nulls_resume_as_nan(tmp_path: Path):
    # No validation set: val_loss and val_accuracy are NaN in every history row.
    full = train(CFG, replace(TC, epochs=2), frames(), None, tmp_path / "full", progress=False)
    train(CFG, replace(TC, epochs=1), frames(), None, tmp_path / "cut", progress=False)
    for name in ("best", "last"):
        text = (tmp_path / "cut" / "checkpoints" / f"{name}.json").read_text()
        record = json.loads(text, parse_constant=reject_constant)  # no NaN/Infinity tokens
        row = record["meta"]["history"][0]
        assert row["val_loss"] is None and row["val_accuracy"] is None
    config = (tmp_path / "cut" / "config.json").read_text()
    json.loads(config, parse_constant=reject_constant)
    resumed = train(
        CFG, replace(TC, epochs=2), frames(), None, tmp_path / "cut", resume=True, progress=False
    )
    assert resumed.epochs_run == 1 and resumed.best_accuracy == full.best_accuracy
    cols = ["epoch", "train_loss", "train_accuracy", "val_loss", "val_accuracy"]
    pd.testing.assert_frame_equal(full.history[cols], resumed.history[cols])
    assert resumed.history["val_accuracy"].isna().all()
    metrics = pd.read_csv(tmp_path / "cut" / "metrics.csv")
    assert metrics["val_loss"].isna().all() and metrics["epoch"].tolist() == [1, 2]


def test_augment_is_seeded_and_bounded():
    x = to_input(frames().images[:6])
    a = augment_batch(x, AugmentConfig(), torch.Generator().manual_seed(5))
    b = augment_batch(x, AugmentConfig(), torch.Generator().manual_seed(5))
    assert torch.equal(a, b) and not torch.equal(a, x)
    assert a.shape == x.shape and float(a.min()) >= 0.0 and float(a.max()) <= 1.0
    assert augment_batch(x, AugmentConfig.off(), torch.Generator()) is x
    flip_only = AugmentConfig(brightness=0, contrast=0, colour=0)
    f = augment_batch(x, flip_only, torch.Generator().manual_seed(0))
    assert all(torch.equal(f[i], x[i]) or torch.equal(f[i], x[i].flip(2)) for i in range(6))
    assert epoch_seed(0, 1) != epoch_seed(0, 2) != epoch_seed(1, 1)


def test_to_input_matches_preprocess():
    imgs = frames().images[:3]
    assert torch.equal(to_input(imgs), preprocess(np.ascontiguousarray(imgs), CFG, resize=False))


def test_config_round_trip_and_errors():
    tc = TrainConfig(optimizer="sgd", augment=AugmentConfig(flip=False))
    assert TrainConfig.from_dict(json.loads(json.dumps(tc.to_dict()))) == tc
    with pytest.raises(ModelError, match="Not a TrainConfig dict"):
        TrainConfig.from_dict({"bogus": 1})
    for kwargs, match in [
        ({"epochs": 0}, "epochs must be a positive int, got 0"),
        ({"batch_size": True}, "batch_size must be a positive int"),
        ({"learning_rate": 0.0}, r"learning_rate must be in \(0, 10\), got 0.0"),
        ({"optimizer": "rmsprop"}, "optimizer must be 'adam' or 'sgd', got 'rmsprop'"),
        ({"momentum": 1.0}, "0 <= momentum < 1"),
        ({"val_fraction": 1.5}, r"val_fraction must be in \[0, 1\), got 1.5"),
        ({"seed": -1}, "seed must be an int >= 0, got -1"),
        ({"augment": True}, "augment must be an AugmentConfig, got bool"),
    ]:
        with pytest.raises(ModelError, match=match):
            TrainConfig(**kwargs)
    with pytest.raises(ModelError, match=r"AugmentConfig.brightness must be in \[0, 1\), got 1.5"):
        AugmentConfig(brightness=1.5)


def test_train_errors(tmp_path: Path):
    fs = frames()
    with pytest.raises(ModelError, match="There are no training frames"):
        train(CFG, TC, fs.subset([]), None, tmp_path / "e", progress=False)
    big = CnnConfig(height_px=40, width_px=40, class_names=CFG.class_names)
    with pytest.raises(ModelError, match=r"training frames have shape \(16, 30, 40, 3\)"):
        train(big, TC, fs, None, tmp_path / "e", progress=False)
    other = CnnConfig(height_px=30, width_px=40, class_names=("a", "b"))
    with pytest.raises(ModelError, match=r"labelled with classes \['pen', 'mug'\]"):
        train(other, TC, fs, None, tmp_path / "e", progress=False)
    one = replace(TC, epochs=1)
    train(CFG, one, fs, None, tmp_path / "r", progress=False)
    with pytest.raises(ModelError, match=r"already holds a training run.*--resume"):
        train(CFG, one, fs, None, tmp_path / "r", progress=False)
    with pytest.raises(ModelError, match=r"training settings differ.*'batch_size': \(4, 8\)"):
        train(
            CFG, replace(one, batch_size=8), fs, None, tmp_path / "r", resume=True, progress=False
        )
    small = CnnConfig(height_px=30, width_px=41, class_names=CFG.class_names)
    with pytest.raises(ModelError, match="it trained the architecture"):
        train(small, one, frames(config=small), None, tmp_path / "r", resume=True, progress=False)
    with pytest.raises(ModelError, match="trained on frames 'k', these are 'other'"):
        train(CFG, TC, frames(key="other"), None, tmp_path / "r", resume=True, progress=False)
