"""Training set-up: from a manifest and a few options to a trained run, reproducibly.

:func:`prepare_training` resolves every setting (an explicit option, else — when
resuming — the value saved in the run's ``config.json``, else the preset), orders the
classes, builds the train/validation/test flights (validation from the ``val`` split,
else flights held out of the train split by seed), and loads the frames once (cached),
segmented as the classifier will later see views. It returns a :class:`TrainingPlan`;
:func:`run_training` sets torch up (threads; on CUDA the deterministic cuDNN flags, so a
run is reproducible and resumable there too), trains, and draws ``curves.png`` after
every epoch. :func:`train_from_manifest` does both::

    from avlogs.io.manifest import embedded_manifest
    from avlogs.models import TrainOptions, train_from_manifest
    result = train_from_manifest(
        "runs/mine", embedded_manifest(), TrainOptions(seed=1), root="runs/demo/data"
    )

``avlogs train`` is exactly this call, with its flags as :class:`TrainOptions`.
"""

from __future__ import annotations

import fnmatch
import json
import os
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
from numpy.typing import NDArray

from avlogs.errors import ConfigError, ModelError
from avlogs.models.config import CnnConfig
from avlogs.models.dataset import (
    FrameSet,
    Segmenter,
    default_cache_dir,
    hold_out_flights,
    load_flight_refs,
    load_frame_set,
)
from avlogs.models.runtime import make_deterministic, resolve_device, set_torch_threads
from avlogs.models.train import TrainResult, train
from avlogs.models.train_config import TRAIN_PRESETS, AugmentConfig, TrainConfig
from avlogs.types import SEGMENTATION_METHODS, Split

__all__ = [
    "SEGMENTATIONS",
    "TrainOptions",
    "TrainingPlan",
    "make_segmenter",
    "parse_size",
    "prepare_training",
    "run_training",
    "train_from_manifest",
    "training_summary",
]

#: Names of the segmentations training frames can get (``none``: raw frames).
SEGMENTATIONS: Final = SEGMENTATION_METHODS

#: The segmentation of training frames unless told otherwise (mean IoU 0.9 against the
#: simulator's ground-truth masks, ``benchmarks/segmentation.py``).
DEFAULT_SEGMENTATION: Final = "border"

# TrainOptions field → TrainConfig field, for the settings resolved flag > saved > preset.
_TRAIN_FIELDS: Final = {
    "epochs": "epochs",
    "batch_size": "batch_size",
    "learning_rate": "learning_rate",
    "optimizer": "optimizer",
    "momentum": "momentum",
    "weight_decay": "weight_decay",
    "seed": "seed",
    "val_fraction": "val_fraction",
}


@dataclass(frozen=True, slots=True)
class TrainOptions:
    """What a user may set; ``None`` means "the saved run's value, else the preset's".

    Attributes:
        epochs, batch_size, learning_rate, optimizer, momentum, weight_decay, seed,
            val_fraction: As :class:`~avlogs.models.train_config.TrainConfig`.
        augment: Flip/brightness/contrast/colour augmentation on or off.
        input_size: CNN input as (height, width) pixels, or ``"WxH"``.
        channels: ``"colour"`` (BGR) or ``"grey"``.
        classes: Class names in output order (default: the manifest's classes that have
            frames, in manifest order).
        segmentation: One of :data:`SEGMENTATIONS` (default ``border``).
        kinds: Flight kinds to train on (default free flights).
        train_flights: Train only on the train-split flights whose id matches this
            shell-style pattern (``fnmatch``; e.g. ``*-free*``); validation and test
            flights are unaffected (default: every train flight).
        variant: A name for the training data (e.g. ``as-flown``, ``centred``), recorded
            in ``config.json`` and carried into replay results (default ``default``).
        cache_dir: Frame cache folder (default ``~/.cache/avlogs``); ``False``: no cache.
    """

    epochs: int | None = None
    batch_size: int | None = None
    learning_rate: float | None = None
    optimizer: str | None = None
    momentum: float | None = None
    weight_decay: float | None = None
    seed: int | None = None
    val_fraction: float | None = None
    augment: bool | None = None
    input_size: tuple[int, int] | str | None = None
    channels: Literal["colour", "grey"] | None = None
    classes: tuple[str, ...] | None = None
    segmentation: str | None = None
    kinds: tuple[str, ...] | None = None
    train_flights: str | None = None
    variant: str | None = None
    cache_dir: str | os.PathLike[str] | Literal[False] | None = None


@dataclass(frozen=True, slots=True, eq=False)
class TrainingPlan:
    """Everything :func:`run_training` needs, resolved.

    Attributes:
        out: The run folder.
        resume: Continue the run in ``out``.
        device: torch device string.
        threads: torch CPU threads.
        model_config: The network's shape and classes.
        train_config: Training settings.
        train_set: Training frames.
        val_set: Validation frames, or None.
        run_info: Data provenance written into ``config.json``.
    """

    out: Path
    resume: bool
    device: str
    threads: int
    model_config: CnnConfig
    train_config: TrainConfig
    train_set: FrameSet
    val_set: FrameSet | None
    run_info: dict[str, Any]


def make_segmenter(name: str) -> Segmenter | None:
    """Return the segmentation callable of ``name`` (None for ``none``).

    Raises:
        ConfigError: If the name is not one of :data:`SEGMENTATIONS`.
    """
    if name not in SEGMENTATIONS:
        raise ConfigError(f"Segmentation {name!r} is unknown; use one of {list(SEGMENTATIONS)}.")
    if name == "none":
        return None
    from avlogs.perception import SegmentationConfig, segment

    cfg = SegmentationConfig(method=name)  # type: ignore[arg-type]

    def run(image: NDArray[np.uint8]) -> NDArray[np.uint8]:
        return np.asarray(segment(image, cfg).image, np.uint8)

    return run


def parse_size(text: str) -> tuple[int, int]:
    """Parse ``WxH`` into (height, width) pixels.

    Raises:
        ConfigError: If the text is not two positive integers joined by ``x``.
    """
    parts = text.lower().split("x")
    try:
        w, h = (int(v) for v in parts)
    except ValueError:
        raise ConfigError(
            f"--input-size {text!r} is not WxH (two integers, e.g. 214x120)."
        ) from None
    if w < 1 or h < 1:
        raise ConfigError(f"--input-size {text!r} must be positive, e.g. 214x120.")
    return h, w


def _saved(out: Path) -> dict[str, Any]:
    path = out / "config.json"
    if not path.is_file():
        return {}
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except ValueError as err:
        raise ConfigError(f"{path} is not valid JSON ({err}); cannot resume.") from err
    return data


def _pick(option: Any, saved: Any, preset: Any) -> Any:
    if option is not None:
        return option
    return saved if saved is not None else preset


def _model_config(
    opts: TrainOptions, preset: CnnConfig, saved: dict[str, Any], classes: tuple[str, ...]
) -> CnnConfig:
    if opts.input_size is not None:
        size = opts.input_size
        height, width = parse_size(size) if isinstance(size, str) else size
    else:
        height = int(saved.get("height_px", preset.height_px))
        width = int(saved.get("width_px", preset.width_px))
    channels = _pick(
        opts.channels,
        {1: "grey", 3: "colour"}.get(saved.get("in_channels", 0)),
        "grey" if preset.in_channels == 1 else "colour",
    )
    return replace(
        preset,
        height_px=height,
        width_px=width,
        in_channels=1 if channels == "grey" else 3,
        class_names=classes,
    )


def prepare_training(
    out: str | os.PathLike[str],
    manifest: str | os.PathLike[str] | None = None,
    options: TrainOptions | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    preset: str = "demo",
    resume: bool = False,
    device: str = "auto",
    threads: int = 1,
    workers: int = 1,
    progress: bool = True,
) -> TrainingPlan:
    """Resolve a training run and load its frames (see the module docstring).

    Args:
        out: Run folder.
        manifest: Dataset manifest (with ``resume``, default: the saved run's).
        options: Settings; unset ones come from the saved run, else ``preset``.
        root: Data root (default: the manifest's).
        preset: A key of :data:`~avlogs.models.train_config.TRAIN_PRESETS`.
        resume: Continue the run in ``out``.
        device: ``auto``, ``cpu`` or ``cuda[:N]``.
        threads: torch CPU threads.
        workers: Flights decoded in parallel.
        progress: Show progress on stderr.

    Raises:
        ConfigError: A bad option, no manifest, an unknown preset or device.
        ModelError: No training flights.
    """
    opts = options if options is not None else TrainOptions()
    if preset not in TRAIN_PRESETS:
        raise ConfigError(
            f"Training preset {preset!r} is unknown; use one of {sorted(TRAIN_PRESETS)}."
        )
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {threads!r}.")
    dev = resolve_device(device)
    preset_model, preset_train = TRAIN_PRESETS[preset]
    run = Path(out)
    saved = _saved(run) if resume else {}
    sdata: dict[str, Any] = saved.get("data", {})
    strain: dict[str, Any] = saved.get("train", {})
    smodel: dict[str, Any] = saved.get("model", {})

    manifest_path = _pick(manifest, sdata.get("manifest"), None)
    if manifest_path is None and resume:
        raise ConfigError(
            f"{run} is not a training run to resume (it has no config.json); pass --out of a"
            " run made by `avlogs train`, or --manifest to start a new run there."
        )
    if manifest_path is None:
        raise ConfigError("Pass --manifest (the dataset's manifest.yaml) or --resume a run.")
    data_root = _pick(root, sdata.get("root"), None)
    kinds = tuple(_pick(opts.kinds, tuple(sdata.get("kinds", ())) or None, ("free-flight",)))
    refs, manifest_classes, data_root = load_flight_refs(manifest_path, data_root, kinds)

    values = {
        key: _pick(getattr(opts, name), strain.get(key), getattr(preset_train, key))
        for name, key in _TRAIN_FIELDS.items()
    }
    augment_on = _pick(opts.augment, strain.get("augment", {}).get("enabled"), True)
    augment = AugmentConfig() if augment_on else AugmentConfig.off()
    tconfig = replace(preset_train, **values, augment=augment)

    train_refs = [r for r in refs if r.split == Split.TRAIN]
    pattern = _pick(opts.train_flights, sdata.get("train_flights"), None)
    if pattern is not None and train_refs:
        picked = [r for r in train_refs if fnmatch.fnmatchcase(r.flight_id, pattern)]
        if not picked:
            raise ConfigError(
                f"--train-flights {pattern!r} matches none of the {len(train_refs)} train"
                f" flights (e.g. {train_refs[0].flight_id!r}); pass a shell pattern of ids."
            )
        train_refs = picked
        refs = tuple(r for r in refs if r.split != Split.TRAIN or r in picked)
    variant = str(_pick(opts.variant, sdata.get("variant"), "default"))
    if not train_refs:
        raise ModelError(
            f"Manifest {manifest_path} has no training frames: no {'/'.join(kinds)} flight"
            f" in the train split (it has {len(refs)} such flights in other splits). Use a"
            " manifest with train flights or pass --kinds."
        )
    if opts.classes is not None:
        classes = tuple(opts.classes)
    elif smodel.get("class_names"):
        classes = tuple(smodel["class_names"])
    else:
        present = {r.label for r in refs}
        classes = tuple(c for c in manifest_classes if c in present)
        classes += tuple(sorted(present - set(classes)))
        if len(classes) < 2:
            raise ConfigError(
                f"Manifest {manifest_path} has {'/'.join(kinds)} flights of"
                f" {len(classes)} class{'' if len(classes) == 1 else 'es'} ({list(classes)});"
                " a classifier needs at least two. Add flights of another class (`avlogs"
                " data add`), or pass --classes with two or more names."
            )
    mconfig = _model_config(opts, preset_model, smodel, classes)

    val_refs = [r for r in refs if r.split == Split.VAL]
    val_source = "manifest"
    if not val_refs:
        kept, held = hold_out_flights(train_refs, tconfig.val_fraction, tconfig.seed)
        train_refs, val_refs, val_source = list(kept), list(held), "held-out"
    test_refs = [r for r in refs if r.split == Split.TEST]

    seg = str(_pick(opts.segmentation, sdata.get("segmentation"), DEFAULT_SEGMENTATION))
    segmenter = make_segmenter(seg)
    cache_dir: Path | None = None
    if opts.cache_dir is not False:
        cache_dir = Path(_pick(opts.cache_dir, sdata.get("cache_dir"), str(default_cache_dir())))
    frames = load_frame_set(
        refs,
        mconfig,
        cache_dir=cache_dir,
        segment=segmenter,
        segmentation=seg,
        workers=workers,
        progress=progress,
    )
    options_record = {
        k: v for k, v in asdict(opts).items() if isinstance(v, str | int | float | bool)
    }
    info = {
        "preset": preset,
        "options": options_record,
        "data": {
            "manifest": str(Path(manifest_path).resolve()),
            "root": str(Path(data_root).resolve()),
            "kinds": list(kinds),
            "train_flights": pattern,
            "variant": variant,
            "segmentation": seg,
            "cache_dir": None if cache_dir is None else str(cache_dir.resolve()),
            "frame_set_key": frames.key,
            "val_source": val_source,
            "flights": {
                "train": [r.flight_id for r in train_refs],
                "val": [r.flight_id for r in val_refs],
                "test": [r.flight_id for r in test_refs],
            },
        },
        "threads": threads,
        "workers": workers,
    }
    return TrainingPlan(
        out=run,
        resume=resume,
        device=dev,
        threads=threads,
        model_config=mconfig,
        train_config=tconfig,
        train_set=frames.subset(train_refs),
        val_set=frames.subset(val_refs) if val_refs else None,
        run_info=info,
    )


def run_training(plan: TrainingPlan, *, progress: bool = True) -> TrainResult:
    """Train the plan: torch threads and determinism set, ``curves.png`` after each epoch.

    Raises:
        ModelError: As :func:`~avlogs.models.train.train`.
    """
    from avlogs.models.curves import plot_training_curves

    set_torch_threads(plan.threads)
    make_deterministic(plan.device)

    def on_epoch(epoch: int, history: Any, run_dir: Path) -> None:
        plot_training_curves(history, run_dir / "curves.png")

    result = train(
        plan.model_config,
        plan.train_config,
        plan.train_set,
        plan.val_set,
        plan.out,
        resume=plan.resume,
        device=plan.device,
        progress=progress,
        run_info=plan.run_info,
        on_epoch=on_epoch,
    )
    if result.epochs_run == 0:
        plot_training_curves(result.history, plan.out / "curves.png")
    return result


def train_from_manifest(
    out: str | os.PathLike[str],
    manifest: str | os.PathLike[str] | None = None,
    options: TrainOptions | None = None,
    **kwargs: Any,
) -> TrainResult:
    """:func:`prepare_training` then :func:`run_training` (keyword arguments go to the
    former; ``progress`` to both)."""
    plan = prepare_training(out, manifest, options, **kwargs)
    return run_training(plan, progress=bool(kwargs.get("progress", True)))


def training_summary(plan: TrainingPlan, result: TrainResult) -> dict[str, Any]:
    """A JSON-ready summary of a finished training call (what ``avlogs train`` prints)."""
    last = result.history.iloc[-1]
    val = float(last["val_accuracy"])
    return {
        "run": str(plan.out),
        "epochs": int(last["epoch"]),
        "epochs_run": result.epochs_run,
        "seconds": round(result.seconds, 3),
        "train_frames": len(plan.train_set),
        "val_frames": 0 if plan.val_set is None else len(plan.val_set),
        "train_accuracy": float(last["train_accuracy"]),
        "val_accuracy": None if np.isnan(val) else val,
        "best_epoch": result.best_epoch,
        "best_accuracy": result.best_accuracy,
    }


def options_from(values: dict[str, Any]) -> TrainOptions:
    """Build :class:`TrainOptions` from a mapping, ignoring keys it does not have."""
    names = {f.name for f in fields(TrainOptions)}
    return TrainOptions(**{k: v for k, v in values.items() if k in names})
