"""Offline evaluation: the CNN on held-out frames, without motion (the paper's Fig. 8C).

:func:`evaluate_offline` classifies every frame of a
:class:`~avlogs.models.dataset.FrameSet` and returns an :class:`OfflineResult` (true and
predicted indices, probabilities, class names) whose confusion matrix and per-class
table come from :mod:`avlogs.eval.metrics` and whose accuracy interval is the stratified
flight bootstrap of :mod:`avlogs.eval.stats` (frames of one flight are not independent,
DESIGN §8); :func:`save_offline` writes them as JSON, CSV and a PNG figure.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from numpy.typing import NDArray

from avlogs.errors import EvalError
from avlogs.eval.metrics import (
    accuracy,
    classification_table,
    confusion_matrix,
    row_normalise,
)
from avlogs.eval.stats import DEFAULT_LEVEL, DEFAULT_N_BOOT, bootstrap_ratio
from avlogs.io.atomic import atomic_path, write_atomic
from avlogs.io.jsonutil import dumps_strict, replace_non_finite
from avlogs.models.dataset import FrameSet
from avlogs.models.inference import predict_logits
from avlogs.models.network import PaperCnn

__all__ = ["OfflineResult", "evaluate_offline", "save_offline"]


@dataclass(frozen=True, slots=True, eq=False)
class OfflineResult:
    """Per-frame predictions of one model on one set of frames.

    Attributes:
        class_names: C class names, in index order.
        y_true: int64 (N,) true class indices.
        y_pred: int64 (N,) predicted class indices (argmax of ``proba``).
        proba: float32 (N, C) softmax probabilities.
        flight_ids: (N,) flight id of each frame.
        split: Name of the evaluated split (e.g. ``"test"``).
    """

    class_names: tuple[str, ...]
    y_true: NDArray[np.int64]
    y_pred: NDArray[np.int64]
    proba: NDArray[np.float32]
    flight_ids: tuple[str, ...]
    split: str = "test"

    @property
    def n(self) -> int:
        """Number of frames evaluated."""
        return int(self.y_true.shape[0])

    @property
    def confusion(self) -> NDArray[np.int64]:
        """Counts (C, C); rows are true classes, columns predicted."""
        return confusion_matrix(self.y_true, self.y_pred, len(self.class_names))

    @property
    def accuracy(self) -> float:
        """Share of frames classified correctly."""
        return accuracy(self.confusion)

    def accuracy_ci(
        self, *, n_boot: int = DEFAULT_N_BOOT, seed: int = 0, level: float = DEFAULT_LEVEL
    ) -> tuple[float, float]:
        """Interval of the accuracy: flights resampled within their class (DESIGN §8).

        Frames of one flight are correlated, so flights, not frames, are resampled
        (:func:`avlogs.eval.stats.bootstrap_ratio`; each flight in the stratum of its
        frames' most frequent true class, named as in ``class_names``).

        Returns:
            ``(low, high)``; ``(nan, nan)`` with frames of fewer than 2 flights (or none).

        Raises:
            EvalError: Bad bootstrap arguments.
        """
        if self.n == 0:
            return float("nan"), float("nan")
        names = np.array(self.class_names, dtype=object)
        return bootstrap_ratio(
            np.array(self.flight_ids, dtype=object),
            names[self.y_true],
            (self.y_true == self.y_pred).astype(np.float64),
            n_boot=n_boot,
            seed=seed,
            level=level,
        )

    def table(self) -> pd.DataFrame:
        """Per-class table (support, predicted, correct, precision, recall, f1)."""
        return classification_table(self.confusion, self.class_names)

    def predictions(self) -> pd.DataFrame:
        """One row per frame: flight id, true and predicted class, top probability."""
        names = np.array(self.class_names, dtype=object)
        return pd.DataFrame(
            {
                "flight_id": list(self.flight_ids),
                "true": names[self.y_true] if self.n else [],
                "predicted": names[self.y_pred] if self.n else [],
                "p_max": self.proba.max(axis=1) if self.n else [],
            }
        )

    def summary(self) -> dict[str, Any]:
        """Return JSON-ready aggregates (NaN and infinities become None)."""
        low, high = self.accuracy_ci()
        table = self.table()
        out: dict[str, Any] = replace_non_finite(
            {
                "mode": "offline",
                "split": self.split,
                "n": self.n,
                "accuracy": self.accuracy,
                "accuracy_ci95": [low, high],
                "accuracy_ci_method": (
                    f"percentile, {DEFAULT_N_BOOT} draws of flights resampled within their"
                    " class (seed 0); null with fewer than 2 flights"
                ),
                "flights": len(set(self.flight_ids)),
                "class_names": list(self.class_names),
                "confusion": self.confusion.tolist(),
                "confusion_normalised": row_normalise(self.confusion).tolist(),
                "orientation": "rows are true classes, columns predicted",
                "per_class": {
                    name: {k: table.loc[name, k] for k in table.columns} for name in table.index
                },
            }
        )
        return out


def evaluate_offline(
    model: PaperCnn,
    frames: FrameSet,
    *,
    split: str = "test",
    batch_size: int = 64,
    device: str | torch.device = "cpu",
) -> OfflineResult:
    """Classify every frame of ``frames`` with ``model``.

    Args:
        model: The trained network.
        frames: Frames at the model's input size, labelled with its class names.
        split: Name recorded in the result.
        batch_size: Images per forward pass.
        device: Where to run.

    Returns:
        The per-frame predictions.

    Raises:
        EvalError: If there are no frames, or their classes or size differ from the
            model's.
    """
    cfg = model.config
    if len(frames) == 0:
        raise EvalError(
            f"No frames to evaluate in split {split!r}; check the manifest's splits or pass "
            "another --split."
        )
    if tuple(frames.class_names) != cfg.class_names:
        raise EvalError(
            f"Frames are labelled {list(frames.class_names)} but the model predicts "
            f"{list(cfg.class_names)}; load the frames with the model's config."
        )
    c, h, w = cfg.input_shape
    if tuple(frames.images.shape[1:]) != (h, w, c):
        raise EvalError(
            f"Frames have shape {tuple(frames.images.shape)}, the model needs (N, {h}, {w}, "
            f"{c}); load them with the model's config."
        )
    logits = torch.from_numpy(
        predict_logits(model, frames.images, batch_size=batch_size, device=device)
    )
    proba = torch.softmax(logits, dim=1).numpy().astype(np.float32)
    ids = tuple(frames.flights[i].flight_id for i in frames.flight_index)
    return OfflineResult(
        class_names=cfg.class_names,
        y_true=np.asarray(frames.labels, dtype=np.int64),
        y_pred=proba.argmax(axis=1).astype(np.int64),
        proba=proba,
        flight_ids=ids,
        split=split,
    )


def save_offline(
    result: OfflineResult,
    out_dir: str | os.PathLike[str],
    *,
    title: str = "",
    extra: dict[str, Any] | None = None,
) -> dict[str, Path]:
    """Write the offline results into ``out_dir``.

    Files: ``offline.json`` (aggregates, :meth:`OfflineResult.summary`),
    ``confusion.csv`` (counts) and ``confusion_normalised.csv`` (row-normalised), both
    with true classes as rows; ``per_class.csv``; ``predictions.csv`` (one row per frame);
    ``confusion.png`` (counts and row shares).

    Args:
        result: What :func:`evaluate_offline` returned.
        out_dir: Output folder.
        title: Title of the confusion figure.
        extra: More JSON-ready fields for ``offline.json`` (e.g. the checkpoint).

    Returns:
        The written paths by name.
    """
    return _write_offline(result, Path(out_dir), {**result.summary(), **(extra or {})}, title)


def _write_offline(
    result: OfflineResult, out: Path, summary: dict[str, Any], title: str
) -> dict[str, Path]:
    """Write every file of :func:`save_offline`, each once and atomically."""
    from avlogs.eval.figures import plot_confusion

    out.mkdir(parents=True, exist_ok=True)
    names = list(result.class_names)
    paths = {
        "json": out / "offline.json",
        "confusion": out / "confusion.csv",
        "confusion_normalised": out / "confusion_normalised.csv",
        "per_class": out / "per_class.csv",
        "predictions": out / "predictions.csv",
        "figure": out / "confusion.png",
    }
    idx = pd.Index(names, name="true")
    tables = {
        "confusion": (pd.DataFrame(result.confusion, index=idx, columns=names), True),
        "confusion_normalised": (
            pd.DataFrame(row_normalise(result.confusion), index=idx, columns=names),
            True,
        ),
        "per_class": (result.table(), True),
        "predictions": (result.predictions(), False),
    }
    for name, (table, index) in tables.items():
        with atomic_path(paths[name], ".csv") as tmp:
            table.to_csv(tmp, index=index)
    write_atomic(paths["json"], dumps_strict(summary, indent=1))
    plot_confusion(result.confusion, names, paths["figure"], title=title)
    return paths


def evaluate_run(
    run_dir: str | os.PathLike[str],
    *,
    split: str = "test",
    checkpoint: str = "best",
    out: str | os.PathLike[str] | None = None,
    manifest: str | os.PathLike[str] | None = None,
    root: str | os.PathLike[str] | None = None,
    cache_dir: str | os.PathLike[str] | None = None,
    batch_size: int = 64,
    device: str = "auto",
    threads: int = 1,
    workers: int = 1,
    progress: bool = True,
) -> tuple[OfflineResult, dict[str, Any], Path]:
    """Evaluate a training run offline on the frames of one of its splits, and save it.

    The run's ``config.json`` names the data (manifest, root, kinds, segmentation, the
    flights of each split); frames come from the training cache, segmented as in
    training. Output goes to ``out``, by default ``RUN/eval_offline`` for the test split
    and the best checkpoint, else ``RUN/eval_offline-SPLIT-CHECKPOINT``.

    Returns:
        The result, the ``offline.json`` summary and the output folder.

    Raises:
        EvalError: The run has no such split, or the manifest lacks its flights.
        ModelError: The run or checkpoint is missing or damaged; bad device/threads.
    """
    from avlogs.models import (
        default_cache_dir,
        load_flight_refs,
        load_frame_set,
        load_trained,
        make_segmenter,
        resolve_device,
        set_torch_threads,
    )

    set_torch_threads(threads)
    dev = resolve_device(device)
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise EvalError(f"--batch-size must be an integer >= 1, got {batch_size!r}.")
    trained = load_trained(run_dir, checkpoint)
    run = trained.run_dir
    data = trained.config["data"]
    ids = set(data["flights"].get(split, []))
    if not ids:
        raise EvalError(
            f"Run {run} has no {split} flights (its splits: "
            f"{ {k: len(v) for k, v in data['flights'].items()} }); pass another --split."
        )
    refs, _, _ = load_flight_refs(
        manifest or data["manifest"], root or data["root"], tuple(data["kinds"])
    )
    missing = sorted(ids - {r.flight_id for r in refs})
    if missing:
        raise EvalError(
            f"The manifest lacks {split} flights {missing[:5]} the run recorded; pass the "
            "run's --manifest."
        )
    ckpt = trained.checkpoint
    frames = load_frame_set(
        refs,
        ckpt.model_config,
        cache_dir=cache_dir or data.get("cache_dir") or str(default_cache_dir()),
        segment=make_segmenter(trained.segmentation),
        segmentation=trained.segmentation,
        workers=workers,
        progress=progress,
    )
    subset = frames.subset([r for r in refs if r.flight_id in ids])
    result = evaluate_offline(trained.model, subset, split=split, batch_size=batch_size, device=dev)
    tags = [t for t in (split, ckpt.path.stem) if t not in ("test", "best")]
    folder = Path(out) if out is not None else run / "-".join(["eval_offline", *tags])
    extra = {"checkpoint": str(ckpt.path), "epoch": ckpt.meta.get("epoch")}
    summary = {**result.summary(), **extra}
    _write_offline(result, folder, summary, f"{run.name} {split}")
    return result, summary, folder
