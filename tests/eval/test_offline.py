"""Offline evaluation on a synthetic frame set: predictions, written files, errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from avlogs.errors import EvalError
from avlogs.eval import OfflineResult, evaluate_offline, save_offline
from avlogs.models import CnnConfig, FlightRef, FrameSet, build_model

CFG = CnnConfig(height_px=30, width_px=40, class_names=("pen", "box", "mug"))


def frame_set(n: int = 12, config: CnnConfig = CFG) -> FrameSet:
    rng = np.random.default_rng(0)
    c, h, w = config.input_shape
    flights = (FlightRef("f0", Path("f0.mcap"), "pen"), FlightRef("f1", Path("f1.mcap"), "box"))
    return FrameSet(
        images=rng.integers(0, 256, (n, h, w, c), dtype=np.uint8),
        labels=np.arange(n, dtype=np.int64) % config.num_classes,
        flight_index=(np.arange(n) % 2).astype(np.int32),
        flights=flights,
        class_names=config.class_names,
        key="k",
    )


def test_evaluate_and_save(tmp_path: Path):
    fs = frame_set()
    res = evaluate_offline(build_model(CFG, seed=1), fs)
    assert res.n == 12 and res.confusion.sum() == 12
    assert res.accuracy == pytest.approx(float(np.mean(res.y_true == res.y_pred)))
    np.testing.assert_allclose(res.proba.sum(axis=1), 1.0, rtol=1e-5)
    assert res.flight_ids[:2] == ("f0", "f1")
    paths = save_offline(res, tmp_path / "out")
    assert all(p.is_file() for p in paths.values())
    summary = json.loads(paths["json"].read_text())
    assert summary["n"] == 12 and np.array(summary["confusion"]).sum() == 12
    assert summary["orientation"] == "rows are true classes, columns predicted"
    cm = pd.read_csv(paths["confusion"], index_col=0)
    assert list(cm.index) == ["pen", "box", "mug"] and cm.to_numpy().sum() == 12
    np.testing.assert_array_equal(cm.to_numpy(), res.confusion)
    per_class = pd.read_csv(paths["per_class"], index_col=0)
    assert per_class["support"].tolist() == [4, 4, 4]
    assert len(pd.read_csv(paths["predictions"])) == 12


def test_undefined_metrics_are_null_in_strict_json(tmp_path: Path):
    # No frame is a mug and none is predicted one: its precision and recall are NaN.
    res = OfflineResult(
        class_names=CFG.class_names,
        y_true=np.array([0, 0, 1, 1], np.int64),
        y_pred=np.array([0, 1, 1, 1], np.int64),
        proba=np.eye(3, dtype=np.float32)[[0, 1, 1, 1]],
        flight_ids=("f0", "f0", "f1", "f1"),
    )
    paths = save_offline(res, tmp_path / "out", extra={"epoch": 2, "loss": float("inf")})

    def reject(token: str) -> None:
        raise ValueError(f"offline.json holds the non-standard JSON token {token}")

    summary = json.loads(paths["json"].read_text(), parse_constant=reject)
    assert summary["per_class"]["mug"]["recall"] is None
    assert summary["per_class"]["pen"]["recall"] == pytest.approx(0.5)
    assert summary["epoch"] == 2 and summary["loss"] is None
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == sorted(
        p.name for p in paths.values()
    )  # each file once, no temporary left


def test_errors():
    model = build_model(CFG, seed=0)
    with pytest.raises(EvalError, match="No frames to evaluate in split 'test'"):
        evaluate_offline(model, frame_set().subset([]))
    other = CnnConfig(height_px=30, width_px=40, class_names=("a", "b", "c"))
    with pytest.raises(EvalError, match=r"Frames are labelled \['a', 'b', 'c'\]"):
        evaluate_offline(model, frame_set(config=other))
    small = CnnConfig(height_px=31, width_px=40, class_names=CFG.class_names)
    with pytest.raises(EvalError, match=r"the model needs \(N, 30, 40, 3\)"):
        evaluate_offline(model, frame_set(config=small))


def _result(flight_ids: tuple[str, ...], seed: int = 0) -> OfflineResult:
    rng = np.random.default_rng(seed)
    n = len(flight_ids)
    by_flight = {f: i % 3 for i, f in enumerate(sorted(set(flight_ids)))}
    y_true = np.array([by_flight[f] for f in flight_ids], np.int64)
    y_pred = np.where(rng.random(n) < 0.7, y_true, (y_true + 1) % 3).astype(np.int64)
    return OfflineResult(
        class_names=CFG.class_names,
        y_true=y_true,
        y_pred=y_pred,
        proba=np.eye(3, dtype=np.float32)[y_pred],
        flight_ids=flight_ids,
    )


def test_offline_interval_is_the_stratified_flight_bootstrap(tmp_path: Path):
    from avlogs.eval.episodes import cluster_bootstrap
    from avlogs.eval.metrics import wilson_interval

    ids = tuple(f"f{i % 9}" for i in range(180))
    res = _result(ids)
    paths = save_offline(res, tmp_path / "out")
    summary = json.loads(paths["json"].read_text())
    assert summary["flights"] == 9
    low, high = summary["accuracy_ci95"]
    assert (low, high) != pytest.approx(wilson_interval(int(np.trace(res.confusion)), res.n))
    # The same number as the report's flight bootstrap of predictions.csv.
    table = pd.read_csv(paths["predictions"]).rename(
        columns={"flight_id": "flight", "true": "label"}
    )
    table = table.assign(correct=table["label"] == table["predicted"], decided=True, moves=0)
    assert [low, high] == pytest.approx(list(cluster_bootstrap(table)), abs=1e-12)
    assert low < res.accuracy < high


def test_offline_interval_of_one_flight_is_null(tmp_path: Path):
    res = _result(("f0",) * 12)
    assert all(np.isnan(res.accuracy_ci()))
    paths = save_offline(res, tmp_path / "out")
    assert json.loads(paths["json"].read_text())["accuracy_ci95"] == [None, None]
