"""``avlogs train``: train the paper's CNN on a manifest's free-flight frames.

Flags resolve in this order: an explicit flag, else (with ``--resume``) the value saved
in the run's ``config.json``, else the ``--preset``. The run folder gets
``config.json``, ``metrics.csv``, ``curves.png`` and ``checkpoints/{best,last}.*``
(see :mod:`avlogs.models.train`).

Frames are segmented as the paper did (background removed with OpenCV) before
resizing: ``--segment border`` (the default, the border-colour model of
:func:`avlogs.perception.segment`: mean IoU 0.9 against the simulator's ground-truth
masks, ``benchmarks/segmentation.py``), ``hsv``, ``grabcut``, or ``none`` for raw frames.
The choice is saved in ``config.json`` and enters the frame cache key; ``avlogs eval``
and ``avlogs replay`` reuse it, so the classifier always sees views as it saw training
frames.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path
from typing import Any, Final

import numpy as np
from numpy.typing import NDArray

from avlogs.errors import ConfigError, ModelError
from avlogs.models import (
    TRAIN_PRESETS,
    AugmentConfig,
    FrameSet,
    default_cache_dir,
    hold_out_flights,
    load_flight_refs,
    load_frame_set,
    train,
)
from avlogs.models.dataset import Segmenter
from avlogs.types import Split

#: Flags resolved from the saved config on ``--resume`` (argparse dest → config key).
_TRAIN_FLAGS: Final = {
    "epochs": "epochs",
    "batch_size": "batch_size",
    "lr": "learning_rate",
    "optimizer": "optimizer",
    "momentum": "momentum",
    "weight_decay": "weight_decay",
    "seed": "seed",
    "val_fraction": "val_fraction",
}


def add_parser(sub: Any) -> None:
    """Register the ``train`` verb."""
    p = sub.add_parser(
        "train",
        help="train the paper's CNN on a manifest's free flights",
        description="Train the paper's CNN on the free-flight frames of a dataset manifest"
        " (train split; validation from the val split, else held-out train flights)."
        " Writes RUN/config.json, metrics.csv, curves.png and checkpoints/{best,last}."
        " Unset flags come from --preset (or, with --resume, from the saved run).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument(
        "--manifest", default=None, help="dataset manifest YAML (required unless --resume)"
    )
    p.add_argument("--root", default=None, help="data root (default: the manifest's root)")
    p.add_argument("--out", default=None, help="run folder (default runs/train-PRESET)")
    p.add_argument(
        "--preset", choices=sorted(TRAIN_PRESETS), default="demo", help="defaults for unset flags"
    )
    p.add_argument("--epochs", type=int, default=None, help="epochs (preset)")
    p.add_argument("--batch-size", type=int, default=None, help="images per step (preset)")
    p.add_argument("--lr", type=float, default=None, help="learning rate (preset: 1e-3)")
    p.add_argument("--optimizer", choices=["adam", "sgd"], default=None, help="(preset: adam)")
    p.add_argument("--momentum", type=float, default=None, help="SGD momentum (0.9)")
    p.add_argument("--weight-decay", type=float, default=None, help="L2 penalty (0)")
    p.add_argument(
        "--input-size", default=None, metavar="WxH", help="CNN input, e.g. 214x120 (preset)"
    )
    p.add_argument(
        "--channels", choices=["colour", "grey"], default=None, help="colour (BGR) or grey input"
    )
    p.add_argument(
        "--classes",
        default=None,
        help="comma-separated class names in output order (default: the manifest's classes"
        " that have frames)",
    )
    p.add_argument(
        "--seed", type=int, default=None, help="seed of weights, shuffling, augmentation (0)"
    )
    p.add_argument(
        "--val-fraction",
        type=float,
        default=None,
        help="share of each class's train flights held out when there is no val split (0.2)",
    )
    p.add_argument(
        "--augment",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="flip/brightness/contrast/colour augmentation (on)",
    )
    p.add_argument(
        "--segment",
        choices=["none", "border", "hsv", "grabcut"],
        default=None,
        help="segment frames before training with avlogs.perception (default border;"
        " none: raw frames)",
    )
    p.add_argument(
        "--kinds",
        default=None,
        help="comma-separated flight kinds to train on (free-flight)",
    )
    p.add_argument("--device", default="auto", help="auto (CUDA when available), cpu, cuda[:N]")
    p.add_argument("--workers", type=int, default=1, help="flights decoded in parallel")
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    p.add_argument("--cache-dir", default=None, help="frame cache folder (default ~/.cache/avlogs)")
    p.add_argument("--no-cache", action="store_true", help="decode frames without caching them")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


# -- shared with ``avlogs eval`` ------------------------------------------------------------


def make_segmenter(name: str) -> Segmenter | None:
    """Return the segmentation callable for ``--segment NAME`` (None for ``none``)."""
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


def set_threads(threads: int) -> None:
    """Set torch's CPU threads from ``--threads``.

    Raises:
        ConfigError: If ``threads < 1``.
    """
    import torch

    if threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {threads}.")
    torch.set_num_threads(threads)


def resolve_device(name: str) -> str:
    """Map ``--device`` to a torch device string (``auto``: CUDA when available).

    Raises:
        ConfigError: If CUDA is asked for but not available.
    """
    import torch

    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name.startswith("cuda") and not torch.cuda.is_available():
        raise ConfigError(f"--device {name}: CUDA is not available here; use --device cpu.")
    if name != "cpu" and not name.startswith("cuda"):
        raise ConfigError(f"--device {name!r} is unknown; use auto, cpu or cuda[:N].")
    return name


# -- train ----------------------------------------------------------------------------------


def _saved(out: Path) -> dict[str, Any]:
    path = out / "config.json"
    if not path.is_file():
        return {}
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except ValueError as err:
        raise ConfigError(f"{path} is not valid JSON ({err}); cannot resume.") from err
    return data


def _pick(flag: Any, saved: Any, preset: Any) -> Any:
    if flag is not None:
        return flag
    return saved if saved is not None else preset


def run(args: argparse.Namespace) -> int:
    """Train; print a summary line (or JSON)."""
    set_threads(args.threads)
    device = resolve_device(args.device)
    if device.startswith("cuda"):  # reproducible (and resumable) on GPUs too
        import torch

        torch.backends.cudnn.deterministic = True
        torch.backends.cudnn.benchmark = False
    preset_model, preset_train = TRAIN_PRESETS[args.preset]
    out = Path(args.out) if args.out is not None else Path("runs") / f"train-{args.preset}"
    saved = _saved(out) if args.resume else {}
    sdata: dict[str, Any] = saved.get("data", {})
    strain: dict[str, Any] = saved.get("train", {})
    smodel: dict[str, Any] = saved.get("model", {})

    manifest = _pick(args.manifest, sdata.get("manifest"), None)
    if manifest is None:
        raise ConfigError("Pass --manifest (the dataset's manifest.yaml) or --resume a run.")
    root = _pick(args.root, sdata.get("root"), None)
    kinds_text = _pick(args.kinds, ",".join(sdata.get("kinds", [])) or None, "free-flight")
    kinds = tuple(k.strip() for k in str(kinds_text).split(",") if k.strip())
    refs, manifest_classes, data_root = load_flight_refs(manifest, root, kinds)

    pd_train = preset_train.to_dict()
    values = {
        key: _pick(getattr(args, dest), strain.get(key), pd_train[key])
        for dest, key in _TRAIN_FLAGS.items()
    }
    augment_on = _pick(args.augment, strain.get("augment", {}).get("enabled"), True)
    augment = AugmentConfig() if augment_on else AugmentConfig.off()
    tconfig = replace(preset_train, **values, augment=augment)

    if args.input_size is not None:
        height, width = parse_size(args.input_size)
    else:
        height = int(smodel.get("height_px", preset_model.height_px))
        width = int(smodel.get("width_px", preset_model.width_px))
    channels = _pick(
        args.channels,
        {1: "grey", 3: "colour"}.get(smodel.get("in_channels", 0)),
        "grey" if preset_model.in_channels == 1 else "colour",
    )
    if args.classes is not None:
        classes = tuple(c.strip() for c in args.classes.split(",") if c.strip())
    elif smodel.get("class_names"):
        classes = tuple(smodel["class_names"])
    else:
        present = {r.label for r in refs}
        classes = tuple(c for c in manifest_classes if c in present)
        classes += tuple(sorted(present - set(classes)))
    mconfig = replace(
        preset_model,
        height_px=height,
        width_px=width,
        in_channels=1 if channels == "grey" else 3,
        class_names=classes,
    )

    train_refs = [r for r in refs if r.split == Split.TRAIN]
    if not train_refs:
        raise ModelError(
            f"Manifest {manifest} has no training frames: no {'/'.join(kinds)} flight in "
            f"the train split (it has {len(refs)} such flights in other splits). Use a "
            "manifest with train flights or pass --kinds."
        )
    val_refs = [r for r in refs if r.split == Split.VAL]
    val_source = "manifest"
    if not val_refs:
        kept, held = hold_out_flights(train_refs, tconfig.val_fraction, tconfig.seed)
        train_refs, val_refs, val_source = list(kept), list(held), "held-out"
    test_refs = [r for r in refs if r.split == Split.TEST]

    seg_name = str(_pick(args.segment, sdata.get("segmentation"), "border"))
    cache_dir: Path | None = None
    if not args.no_cache:
        cache_dir = Path(_pick(args.cache_dir, sdata.get("cache_dir"), str(default_cache_dir())))
    frames = load_frame_set(
        refs,
        mconfig,
        cache_dir=cache_dir,
        segment=make_segmenter(seg_name),
        segmentation=seg_name,
        workers=args.workers,
        progress=not args.quiet,
    )
    train_set: FrameSet = frames.subset(train_refs)
    val_set = frames.subset(val_refs) if val_refs else None
    info = {
        "preset": args.preset,
        "args": {k: v for k, v in vars(args).items() if isinstance(v, str | int | float | bool)},
        "data": {
            "manifest": str(Path(manifest).resolve()),
            "root": str(Path(data_root).resolve()),
            "kinds": list(kinds),
            "segmentation": seg_name,
            "cache_dir": None if cache_dir is None else str(cache_dir.resolve()),
            "frame_set_key": frames.key,
            "val_source": val_source,
            "flights": {
                "train": [r.flight_id for r in train_refs],
                "val": [r.flight_id for r in val_refs],
                "test": [r.flight_id for r in test_refs],
            },
        },
        "threads": args.threads,
        "workers": args.workers,
    }

    from avlogs.eval.figures import plot_training_curves

    def on_epoch(epoch: int, history: Any, run_dir: Path) -> None:
        plot_training_curves(history, run_dir / "curves.png")

    result = train(
        mconfig,
        tconfig,
        train_set,
        val_set,
        out,
        resume=args.resume,
        device=device,
        progress=not args.quiet,
        run_info=info,
        on_epoch=on_epoch,
    )
    if result.epochs_run == 0:
        plot_training_curves(result.history, out / "curves.png")
    last = result.history.iloc[-1]
    summary = {
        "run": str(out),
        "epochs": int(last["epoch"]),
        "epochs_run": result.epochs_run,
        "seconds": round(result.seconds, 3),
        "train_frames": len(train_set),
        "val_frames": 0 if val_set is None else len(val_set),
        "train_accuracy": float(last["train_accuracy"]),
        "val_accuracy": None if np.isnan(last["val_accuracy"]) else float(last["val_accuracy"]),
        "best_epoch": result.best_epoch,
        "best_accuracy": result.best_accuracy,
    }
    if args.json:
        print(json.dumps(summary))
    else:
        val = "n/a" if summary["val_accuracy"] is None else f"{summary['val_accuracy']:.4f}"
        print(
            f"trained {result.epochs_run} epochs ({summary['epochs']} total) in "
            f"{result.seconds:.1f} s on {len(train_set)} frames: train acc "
            f"{summary['train_accuracy']:.4f}, val acc {val}; best epoch {result.best_epoch}; "
            f"run {out}"
        )
    return 0
