"""The training loop: seeded, resumable, with per-epoch metrics and checkpoints.

:func:`train` fits a :class:`~avlogs.models.network.PaperCnn` on a
:class:`~avlogs.models.dataset.FrameSet` with cross-entropy and Adam or SGD, and keeps
a run folder::

    RUN/config.json                 the full config (model, training, data, environment)
    RUN/metrics.csv                 one row per epoch (see METRIC_COLUMNS)
    RUN/checkpoints/last.*          after every epoch, with optimizer state (resume)
    RUN/checkpoints/best.*          the epoch with the best validation accuracy

**Determinism.** All randomness is derived from ``TrainConfig.seed``: the initial
weights from ``seed`` itself, and for epoch ``e`` (1-based) one ``torch.Generator``
seeded with :func:`epoch_seed` (``seed``, ``e``) that draws the shuffle and then the
augmentation of each batch in order. No global RNG is used, so the only state a resume
needs is the weights, the optimizer state and the history, all in ``last.*``: resuming
at an epoch boundary gives bit-identical weights to an uninterrupted run (same machine,
same torch build and thread count); a run killed mid-epoch resumes from its last
completed epoch.

**Augmentation** (DESIGN §8: colour, brightness and flips are what made the prototype
generalise to unseen instances), on by default, per image: horizontal flip with
probability 0.5, brightness gain, contrast around the image mean, per-channel colour gain,
clipped to [0, 1]. Random numbers are drawn in the same order whichever parts are on.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
import pandas as pd
import torch
import torch.nn.functional as F
from numpy.typing import NDArray
from torch import nn
from tqdm import tqdm

from avlogs._version import __version__
from avlogs.errors import ModelError
from avlogs.io.atomic import write_atomic
from avlogs.models.checkpoint import (
    checkpoint_paths,
    load_checkpoint,
    optimizer_state_from_tensors,
    save_checkpoint,
)
from avlogs.models.config import CnnConfig
from avlogs.models.dataset import FrameSet
from avlogs.models.network import PaperCnn, build_model

__all__ = [
    "METRIC_COLUMNS",
    "TRAIN_PRESETS",
    "AugmentConfig",
    "EpochCallback",
    "OptimizerName",
    "TrainConfig",
    "TrainResult",
    "augment_batch",
    "epoch_seed",
    "evaluate_frames",
    "load_run_config",
    "make_optimizer",
    "predict_logits",
    "to_input",
    "train",
]

#: Optimizers :func:`make_optimizer` builds.
OptimizerName = Literal["adam", "sgd"]

#: Columns of ``metrics.csv``, in order. Loss is mean cross-entropy (nats per image);
#: ``train_*`` are averaged over the epoch's (augmented) batches, ``val_*`` computed after
#: the epoch without augmentation (NaN without a validation set).
METRIC_COLUMNS: Final = (
    "epoch",
    "train_loss",
    "train_accuracy",
    "val_loss",
    "val_accuracy",
    "learning_rate",
    "seconds",
    "images_per_s",
)

_RUN_CONFIG: Final = "config.json"
_METRICS: Final = "metrics.csv"


@dataclass(frozen=True, slots=True)
class AugmentConfig:
    """Training-time image augmentation (float images in [0, 1]).

    Attributes:
        enabled: Master switch.
        flip: Mirror left-right with probability 0.5.
        brightness: Multiply by a gain drawn from U(1 - b, 1 + b); 0 disables.
        contrast: Scale deviations from the image mean by U(1 - c, 1 + c); 0 disables.
        colour: Multiply each channel by its own gain from U(1 - s, 1 + s); 0 disables
            (ignored for grey input).
    """

    enabled: bool = True
    flip: bool = True
    brightness: float = 0.3
    contrast: float = 0.3
    colour: float = 0.15

    def __post_init__(self) -> None:
        for name in ("brightness", "contrast", "colour"):
            value = getattr(self, name)
            if not isinstance(value, int | float) or not 0.0 <= float(value) < 1.0:
                raise ModelError(f"AugmentConfig.{name} must be in [0, 1), got {value!r}.")

    @classmethod
    def off(cls) -> AugmentConfig:
        """Return the config with augmentation disabled."""
        return cls(enabled=False)


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """How to train (everything but the network's shape and the data).

    Attributes:
        epochs: Passes over the training frames (paper: 100).
        batch_size: Images per optimizer step.
        learning_rate: Step size (Adam default 1e-3).
        optimizer: ``"adam"`` or ``"sgd"`` (with ``momentum``).
        momentum: SGD momentum (ignored by Adam).
        weight_decay: L2 penalty coefficient.
        seed: Seed of the initial weights, the validation hold-out, shuffling and
            augmentation.
        val_fraction: Share of each class's train flights held out for validation when
            the data has no ``val`` split (see ``hold_out_flights``).
        augment: Augmentation of training batches.
        eval_batch_size: Images per forward pass when evaluating.
        channels_last: Run convolutions in NHWC memory format (faster on CPU; same math).
    """

    epochs: int = 20
    batch_size: int = 16
    learning_rate: float = 1e-3
    optimizer: OptimizerName = "adam"
    momentum: float = 0.9
    weight_decay: float = 0.0
    seed: int = 0
    val_fraction: float = 0.2
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    eval_batch_size: int = 64
    channels_last: bool = True

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "eval_batch_size"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ModelError(f"TrainConfig.{name} must be a positive int, got {value!r}.")
        if not (isinstance(self.learning_rate, int | float) and 0 < self.learning_rate < 10):
            raise ModelError(
                f"TrainConfig.learning_rate must be in (0, 10), got {self.learning_rate!r}."
            )
        if self.optimizer not in ("adam", "sgd"):
            raise ModelError(
                f"TrainConfig.optimizer must be 'adam' or 'sgd', got {self.optimizer!r}."
            )
        if not 0.0 <= self.momentum < 1.0 or self.weight_decay < 0:
            raise ModelError(
                f"TrainConfig needs 0 <= momentum < 1 and weight_decay >= 0, got "
                f"{self.momentum!r}, {self.weight_decay!r}."
            )
        if not 0.0 <= self.val_fraction < 1.0:
            raise ModelError(
                f"TrainConfig.val_fraction must be in [0, 1), got {self.val_fraction!r}."
            )
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ModelError(f"TrainConfig.seed must be an int >= 0, got {self.seed!r}.")
        if not isinstance(self.augment, AugmentConfig):
            raise ModelError(
                f"TrainConfig.augment must be an AugmentConfig, got {type(self.augment).__name__}."
            )

    def to_dict(self) -> dict[str, Any]:
        """Return the config as JSON-ready data."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Rebuild a config from :meth:`to_dict` output.

        Raises:
            ModelError: If a key is unknown or a value invalid.
        """
        try:
            aug = AugmentConfig(**data.get("augment", {}))
            return cls(**{**data, "augment": aug})
        except TypeError as err:
            raise ModelError(f"Not a TrainConfig dict ({err}); got keys {sorted(data)}.") from err


#: Training presets: (network, training) defaults for ``avlogs train --preset``. ``tiny``
#: is a seconds-long smoke run, ``demo`` a minutes-long CPU run at 60x107, ``paper`` the
#: paper's 460x856 colour input and 100 epochs.
TRAIN_PRESETS: Final[dict[str, tuple[CnnConfig, TrainConfig]]] = {
    "tiny": (CnnConfig(), TrainConfig(epochs=2, batch_size=4)),
    # 60x107 trains ~4x faster than 120x214, which buys data (40 instances per class).
    "demo": (CnnConfig(height_px=60, width_px=107), TrainConfig(epochs=20, batch_size=32)),
    "paper": (CnnConfig.paper(), TrainConfig(epochs=100, batch_size=16)),
}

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


def to_input(images: NDArray[np.uint8], channels_last: bool = False) -> torch.Tensor:
    """Turn uint8 NHWC frames already at the input size into float NCHW in [0, 1].

    Equal to :func:`~avlogs.models.preprocess.preprocess` with ``resize=False`` (the
    frames of a :class:`FrameSet` are already resized and grey-converted).

    Args:
        images: uint8 (N, H, W, C).
        channels_last: Return ``torch.channels_last`` memory format.

    Returns:
        float32 (N, C, H, W).
    """
    arr = np.ascontiguousarray(images)
    if not arr.flags.writeable:
        arr = arr.copy()
    x = torch.from_numpy(arr).to(torch.float32).div_(255.0).permute(0, 3, 1, 2)
    return x.contiguous(
        memory_format=torch.channels_last if channels_last else torch.contiguous_format
    )


def augment_batch(
    x: torch.Tensor, config: AugmentConfig, generator: torch.Generator
) -> torch.Tensor:
    """Augment a float batch (N, C, H, W) in [0, 1] (see :class:`AugmentConfig`).

    Draws, in this order and always (so the stream does not depend on which parts are
    on): N flip coins, N brightness gains, N contrast gains, N x C colour gains.

    Returns:
        A new tensor, same shape and memory format, values in [0, 1]; ``x`` itself when
        augmentation is disabled (nothing drawn).
    """
    if not config.enabled:
        return x
    n, c = x.shape[0], x.shape[1]
    flip = torch.rand(n, generator=generator) < 0.5
    bright = 1.0 + (torch.rand(n, generator=generator) * 2 - 1) * config.brightness
    contr = 1.0 + (torch.rand(n, generator=generator) * 2 - 1) * config.contrast
    colour = 1.0 + (torch.rand(n, c, generator=generator) * 2 - 1) * config.colour
    out = x
    if config.flip and bool(flip.any()):
        out = torch.where(flip.view(n, 1, 1, 1), out.flip(3), out)
    if config.contrast > 0:
        mean = out.mean(dim=(1, 2, 3), keepdim=True)
        out = (out - mean) * contr.view(n, 1, 1, 1) + mean
    gain = bright.view(n, 1) * (colour if (config.colour > 0 and c > 1) else torch.ones(n, c))
    out = out * gain.view(n, c, 1, 1).to(out.dtype)
    return out.clamp_(0.0, 1.0)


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


def predict_logits(
    model: nn.Module,
    images: NDArray[np.uint8],
    *,
    batch_size: int = 64,
    device: str | torch.device = "cpu",
    channels_last: bool = True,
) -> NDArray[np.float32]:
    """Compute logits for frames at the input size, in eval mode, without gradients.

    Args:
        model: A :class:`PaperCnn` (its mode is restored afterwards).
        images: uint8 (N, H, W, C) at the model's input size (e.g. ``FrameSet.images``).
        batch_size: Images per forward pass.
        device: Where to run.
        channels_last: Feed NHWC tensors.

    Returns:
        float32 logits (N, num_classes).

    Raises:
        ModelError: If the frames do not have the model's input shape.
    """
    if batch_size < 1:
        raise ModelError(f"batch_size must be >= 1, got {batch_size!r}.")
    n_out = model.config.num_classes if isinstance(model, PaperCnn) else 0
    was = model.training
    model.eval()
    out: list[NDArray[np.float32]] = []
    try:
        with torch.inference_mode():
            for i in range(0, len(images), batch_size):
                x = to_input(images[i : i + batch_size], channels_last).to(device)
                out.append(model(x).float().cpu().numpy())
    finally:
        model.train(was)
    if not out:
        return np.zeros((0, n_out), np.float32)
    return np.concatenate(out)


def evaluate_frames(
    model: nn.Module,
    frames: FrameSet,
    *,
    batch_size: int = 64,
    device: str | torch.device = "cpu",
    channels_last: bool = True,
) -> tuple[float, float]:
    """Return (mean cross-entropy, accuracy) of ``model`` on ``frames``; NaNs if empty."""
    if len(frames) == 0:
        return (math.nan, math.nan)
    logits = torch.from_numpy(
        predict_logits(
            model, frames.images, batch_size=batch_size, device=device, channels_last=channels_last
        )
    )
    labels = torch.from_numpy(np.asarray(frames.labels))
    loss = float(F.cross_entropy(logits, labels).item())
    acc = float((logits.argmax(1) == labels).float().mean().item())
    return loss, acc


def load_run_config(run_dir: str | os.PathLike[str]) -> dict[str, Any]:
    """Read the ``config.json`` that :func:`train` wrote in a run folder.

    Raises:
        ModelError: No such file, invalid JSON, or not written by ``avlogs train`` (no
            ``data`` section naming the flights of each split).
    """
    run = Path(run_dir)
    path = run / _RUN_CONFIG
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise ModelError(
            f"--run {run}: no {path.name} there ({err.strerror}); pass a folder made by "
            "`avlogs train`."
        ) from err
    except ValueError as err:
        raise ModelError(f"{path} is not valid JSON ({err}); the run folder is damaged.") from err
    if not isinstance(data, dict) or "flights" not in data.get("data", {}):
        raise ModelError(f"{path} has no data section; it was not written by `avlogs train`.")
    return data


def _write_text_atomic(path: Path, text: str) -> None:
    write_atomic(path, text)


def _history_frame(rows: list[dict[str, float]]) -> pd.DataFrame:
    df = pd.DataFrame(rows, columns=list(METRIC_COLUMNS))
    return df.astype({"epoch": "int64"})


def _write_metrics(run_dir: Path, rows: list[dict[str, float]]) -> None:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(METRIC_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    _write_text_atomic(run_dir / _METRICS, buf.getvalue())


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


def _resume_state(
    run_dir: Path, model_config: CnnConfig, config: TrainConfig
) -> dict[str, Any] | None:
    """Check a resumed run's saved config against this one; return its config record."""
    path = run_dir / _RUN_CONFIG
    if not path.is_file():
        return None
    try:
        saved = json.loads(path.read_text(encoding="utf-8"))
        old_model = CnnConfig.from_dict(saved["model"])
        old_train = TrainConfig.from_dict(saved["train"])
    except (ValueError, KeyError, TypeError) as err:
        raise ModelError(f"{path} is not a readable run config ({err}); cannot resume.") from err
    if old_model != model_config:
        raise ModelError(
            f"Cannot resume {run_dir}: it trained the architecture {old_model.to_dict()}, "
            f"this run asks for {model_config.to_dict()}. Use the same flags or a new --out."
        )
    if replace(old_train, epochs=config.epochs) != config:
        a, b = old_train.to_dict(), config.to_dict()
        diff = {k: (a[k], b[k]) for k in a if k != "epochs" and a[k] != b[k]}
        raise ModelError(
            f"Cannot resume {run_dir}: training settings differ (saved, now): {diff}. Only "
            "--epochs may change on --resume; use the same flags or a new --out."
        )
    return dict(saved)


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
        _resume_state(run, model_config, config)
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
        history = [dict(r) for r in ckpt.meta["history"]]
        best_epoch = int(ckpt.meta["best_epoch"])
        best_acc = float(ckpt.meta["best_accuracy"])
        start = int(ckpt.meta["epoch"]) + 1
    # Written once the resumed state is known to fit, so a refused resume changes nothing.
    (run / "checkpoints").mkdir(parents=True, exist_ok=True)
    record: dict[str, Any] = {
        "avlogs_version": __version__,
        "torch_version": torch.__version__,
        "torch_threads": torch.get_num_threads(),
        "device": str(device),
        **(run_info or {}),
        "model": model_config.to_dict(),
        "train": config.to_dict(),
        "frames": {"train": len(train_set), "val": 0 if val_set is None else len(val_set)},
        "dataset_key": train_set.key,
    }
    _write_text_atomic(run / _RUN_CONFIG, json.dumps(record, indent=1, sort_keys=True))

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
        _write_metrics(run, history)
        epochs_run += 1
        if progress:
            tqdm.write(
                f"epoch {epoch}/{config.epochs}: train loss {row['train_loss']:.4f} acc "
                f"{row['train_accuracy']:.4f} | val loss {val_loss:.4f} acc {val_acc:.4f} | "
                f"{row['images_per_s']:.0f} img/s",
                file=sys.stderr,
            )
        if on_epoch is not None:
            on_epoch(epoch, _history_frame(history), run)
    if not history:
        raise ModelError(f"{run} has no completed epoch to report; train with --epochs >= 1.")
    if epochs_run == 0:
        _write_metrics(run, history)
    return TrainResult(
        run_dir=run,
        history=_history_frame(history),
        best_epoch=best_epoch,
        best_accuracy=best_acc,
        epochs_run=epochs_run,
        seconds=time.perf_counter() - t_start,
    )


def _cpu_copy(model: PaperCnn) -> PaperCnn:
    """Return ``model`` itself on the CPU, or a CPU copy of a model on another device."""
    if all(p.device.type == "cpu" for p in model.parameters()):
        return model
    copy = build_model(model.config, seed=0)
    copy.load_state_dict({k: v.detach().cpu() for k, v in model.state_dict().items()})
    return copy
