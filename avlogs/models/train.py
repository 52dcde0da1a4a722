"""The training loop: seeded, resumable, with per-epoch metrics and checkpoints.

:func:`train` fits a :class:`~avlogs.models.network.PaperCnn` on a
:class:`~avlogs.models.dataset.FrameSet` with cross-entropy and Adam or SGD, and keeps
a run folder (:mod:`avlogs.models.run_folder`). Settings are
:class:`~avlogs.models.train_config.TrainConfig`; batches are augmented by
:func:`~avlogs.models.augment.augment_batch`; resolving a run from a manifest and
options is :mod:`avlogs.models.setup`.

**Determinism.** All randomness is derived from ``TrainConfig.seed``: the initial
weights from ``seed`` itself, and for epoch ``e`` (1-based) one ``torch.Generator``
seeded with :func:`epoch_seed` (``seed``, ``e``) that draws the shuffle and then the
augmentation of each batch in order. No global RNG is used, so the only state a resume
needs is the weights, the optimizer state and the history, all in ``last.*``: resuming
at an epoch boundary gives bit-identical weights to an uninterrupted run (same machine,
same torch build and thread count); a run killed mid-epoch resumes from its last
completed epoch.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
import torch.nn.functional as F
from torch import nn
from tqdm import tqdm

from avlogs._version import __version__
from avlogs.errors import ModelError
from avlogs.io.environment import describe_environment
from avlogs.models.augment import augment_batch
from avlogs.models.checkpoint import (
    checkpoint_paths,
    load_checkpoint,
    optimizer_state_from_tensors,
    save_checkpoint,
)
from avlogs.models.config import CnnConfig
from avlogs.models.dataset import FrameSet
from avlogs.models.inference import evaluate_frames
from avlogs.models.network import PaperCnn, build_model
from avlogs.models.preprocess import to_input
from avlogs.models.run_folder import check_resume, history_frame, write_metrics, write_run_config
from avlogs.models.train_config import TrainConfig

__all__ = ["EpochCallback", "TrainResult", "epoch_seed", "make_optimizer", "train"]


#: Called after each epoch with (epoch, history so far as a DataFrame, run folder).
EpochCallback = Callable[[int, pd.DataFrame, Path], None]


@dataclass(frozen=True, slots=True, eq=False)
class TrainResult:
    """What :func:`train` did.

    Attributes:
        run_dir: The run folder.
        history: One row per epoch, columns :data:`METRIC_COLUMNS`.
        best_epoch: Epoch of ``checkpoints/best`` (1-based).
        best_accuracy: Its validation accuracy (train accuracy without validation).
        epochs_run: Epochs trained in this call (0 when resuming a finished run).
        seconds: Wall time of this call (s).
    """

    run_dir: Path
    history: pd.DataFrame
    best_epoch: int
    best_accuracy: float
    epochs_run: int
    seconds: float


def epoch_seed(seed: int, epoch: int) -> int:
    """Return the 63-bit seed of epoch ``epoch``'s generator (SeedSequence of both)."""
    state = np.random.SeedSequence([seed, epoch]).generate_state(2, dtype=np.uint32)
    return int((int(state[0]) << 31) ^ int(state[1]))


def make_optimizer(model: nn.Module, config: TrainConfig) -> torch.optim.Optimizer:
    """Build the optimizer ``config`` names over ``model``'s parameters."""
    params = list(model.parameters())
    if config.optimizer == "adam":
        return torch.optim.Adam(
            params, lr=config.learning_rate, weight_decay=config.weight_decay, foreach=False
        )
    return torch.optim.SGD(
        params,
        lr=config.learning_rate,
        momentum=config.momentum,
        weight_decay=config.weight_decay,
        foreach=False,
    )


def _check_frames(frames: FrameSet, config: CnnConfig, what: str) -> None:
    c, h, w = config.input_shape
    if frames.images.ndim != 4 or tuple(frames.images.shape[1:]) != (h, w, c):
        raise ModelError(
            f"The {what} frames have shape {tuple(frames.images.shape)} but the CNN needs "
            f"(N, {h}, {w}, {c}) NHWC; load them with load_frame_set for this config."
        )
    if tuple(frames.class_names) != tuple(config.class_names):
        raise ModelError(
            f"The {what} frames are labelled with classes {list(frames.class_names)}, the "
            f"model has {list(config.class_names)}; load them with the model's config."
        )


def train(
    model_config: CnnConfig,
    config: TrainConfig,
    train_set: FrameSet,
    val_set: FrameSet | None,
    run_dir: str | os.PathLike[str],
    *,
    resume: bool = False,
    device: str | torch.device = "cpu",
    progress: bool = True,
    run_info: dict[str, Any] | None = None,
    on_epoch: EpochCallback | None = None,
) -> TrainResult:
    """Train the paper's CNN and keep a run folder (see the module docstring).

    Args:
        model_config: The network's shape and class names.
        config: Training settings.
        train_set: Training frames (at the network's input size).
        val_set: Validation frames, or None (then ``best`` follows train accuracy).
        run_dir: Run folder, created if needed.
        resume: Continue from ``checkpoints/last`` (a fresh start if there is none yet).
        device: torch device, e.g. ``"cpu"`` or ``"cuda"``.
        progress: Show a tqdm bar on stderr with the running loss and accuracy.
        run_info: Extra JSON-ready data for ``config.json`` (data source, environment).
        on_epoch: Called after each epoch's files are written (e.g. to plot curves).

    Returns:
        The history and the best epoch.

    Raises:
        ModelError: If there are no training frames, the frames do not fit the model,
            the run folder already holds a run (without ``resume``), or a resumed run's
            config or checkpoint does not match.
    """
    t_start = time.perf_counter()
    run = Path(run_dir)
    if len(train_set) == 0:
        raise ModelError(
            "There are no training frames: the train split has no free-flight frames. "
            "Check the manifest's splits (or --kinds)."
        )
    _check_frames(train_set, model_config, "training")
    if val_set is not None and len(val_set) == 0:
        val_set = None
    if val_set is not None:
        _check_frames(val_set, model_config, "validation")
    last_stem = run / "checkpoints" / "last"
    has_last = checkpoint_paths(last_stem)[2].is_file()
    if has_last and not resume:
        raise ModelError(
            f"{run} already holds a training run (checkpoints/last.json); pass --resume to "
            "continue it or choose another --out."
        )
    if resume:
        check_resume(run, model_config, config)
    model = build_model(model_config, seed=config.seed)
    history: list[dict[str, float]] = []
    best_epoch, best_acc = 0, -math.inf
    start = 1
    if resume and has_last:
        ckpt = load_checkpoint(last_stem, expected=model_config, with_optimizer=True)
        if ckpt.meta.get("dataset_key") != train_set.key:
            raise ModelError(
                f"Cannot resume {run}: its checkpoint was trained on frames "
                f"{ckpt.meta.get('dataset_key')!r}, these are {train_set.key!r} (the data or "
                "its preprocessing changed). Use the same data or a new --out."
            )
        model.load_state_dict(ckpt.state_dict, strict=True)
        history = [_history_row(r) for r in ckpt.meta["history"]]
        best_epoch = int(ckpt.meta["best_epoch"])
        best_acc = _number(ckpt.meta["best_accuracy"], -math.inf)
        start = int(ckpt.meta["epoch"]) + 1
    # Written once the resumed state is known to fit, so a refused resume changes nothing.
    (run / "checkpoints").mkdir(parents=True, exist_ok=True)
    record: dict[str, Any] = {
        "avlogs_version": __version__,
        "torch_version": torch.__version__,
        "torch_threads": torch.get_num_threads(),
        "device": str(device),
        "environment": describe_environment(),
        **(run_info or {}),
        "model": model_config.to_dict(),
        "train": config.to_dict(),
        "frames": {"train": len(train_set), "val": 0 if val_set is None else len(val_set)},
        "dataset_key": train_set.key,
    }
    write_run_config(run, record)

    if config.channels_last:
        model.to(memory_format=torch.channels_last)  # type: ignore[call-overload]
    model.to(device)
    optimizer = make_optimizer(model, config)
    if resume and has_last:
        info = ckpt.meta["_optimizer"]
        optimizer.load_state_dict(optimizer_state_from_tensors(ckpt.optimizer_tensors, info))

    n = len(train_set)
    images, labels = train_set.images, torch.from_numpy(np.asarray(train_set.labels))
    steps = math.ceil(n / config.batch_size)
    epochs_run = 0
    for epoch in range(start, config.epochs + 1):
        t0 = time.perf_counter()
        gen = torch.Generator().manual_seed(epoch_seed(config.seed, epoch))
        order = torch.randperm(n, generator=gen)
        model.train()
        loss_sum, correct = 0.0, 0
        bar = tqdm(
            total=steps,
            desc=f"epoch {epoch}/{config.epochs}",
            file=sys.stderr,
            disable=not progress,
            leave=False,
            unit="batch",
        )
        seen = 0
        for b in range(steps):
            idx = order[b * config.batch_size : (b + 1) * config.batch_size].numpy()
            x = to_input(images[idx], config.channels_last)
            x = augment_batch(x, config.augment, gen).to(device)
            y = labels[idx].to(device)
            optimizer.zero_grad(set_to_none=True)
            logits = model(x)
            loss = F.cross_entropy(logits, y)
            loss.backward()  # type: ignore[no-untyped-call]
            optimizer.step()
            bs = int(y.shape[0])
            seen += bs
            loss_sum += float(loss.item()) * bs
            correct += int((logits.detach().argmax(1) == y).sum().item())
            bar.update(1)
            bar.set_postfix(loss=f"{loss_sum / seen:.3f}", acc=f"{correct / seen:.3f}")
        bar.close()
        train_seconds = time.perf_counter() - t0
        val_loss, val_acc = (math.nan, math.nan)
        if val_set is not None:
            val_loss, val_acc = evaluate_frames(
                model,
                val_set,
                batch_size=config.eval_batch_size,
                device=device,
                channels_last=config.channels_last,
            )
        row = {
            "epoch": epoch,
            "train_loss": loss_sum / n,
            "train_accuracy": correct / n,
            "val_loss": val_loss,
            "val_accuracy": val_acc,
            "learning_rate": float(optimizer.param_groups[0]["lr"]),
            "seconds": time.perf_counter() - t0,
            "images_per_s": n / train_seconds if train_seconds > 0 else math.nan,
        }
        history.append(row)
        score = val_acc if val_set is not None else correct / n
        meta = {
            "train_config": config.to_dict(),
            "class_names": list(model_config.class_names),
            "dataset_key": train_set.key,
            "epoch": epoch,
            "history": history,
        }
        if score > best_acc:
            best_epoch, best_acc = epoch, score
            save_checkpoint(
                run / "checkpoints" / "best",
                _cpu_copy(model),
                meta={**meta, "best_epoch": best_epoch, "best_accuracy": best_acc},
            )
        save_checkpoint(
            last_stem,
            _cpu_copy(model),
            optimizer=optimizer,
            meta={**meta, "best_epoch": best_epoch, "best_accuracy": best_acc},
        )
        write_metrics(run, history)
        epochs_run += 1
        if progress:
            tqdm.write(
                f"epoch {epoch}/{config.epochs}: train loss {row['train_loss']:.4f} acc "
                f"{row['train_accuracy']:.4f} | val loss {val_loss:.4f} acc {val_acc:.4f} | "
                f"{row['images_per_s']:.0f} img/s",
                file=sys.stderr,
            )
        if on_epoch is not None:
            on_epoch(epoch, history_frame(history), run)
    if not history:
        raise ModelError(f"{run} has no completed epoch to report; train with --epochs >= 1.")
    if epochs_run == 0:
        write_metrics(run, history)
    return TrainResult(
        run_dir=run,
        history=history_frame(history),
        best_epoch=best_epoch,
        best_accuracy=best_acc,
        epochs_run=epochs_run,
        seconds=time.perf_counter() - t_start,
    )


def _number(value: Any, missing: float = math.nan) -> float:
    """A float of a checkpoint's JSON, where null stands for a non-finite number."""
    return missing if value is None else float(value)


def _history_row(row: dict[str, Any]) -> dict[str, float]:
    """A history row as saved in a checkpoint, its nulls (NaN: no validation) back to NaN."""
    return {k: (int(v) if k == "epoch" else _number(v)) for k, v in row.items()}


def _cpu_copy(model: PaperCnn) -> PaperCnn:
    """Return ``model`` itself on the CPU, or a CPU copy of a model on another device."""
    if all(p.device.type == "cpu" for p in model.parameters()):
        return model
    copy = build_model(model.config, seed=0)
    copy.load_state_dict({k: v.detach().cpu() for k, v in model.state_dict().items()})
    return copy
