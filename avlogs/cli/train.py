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
from pathlib import Path
from typing import Any

from avlogs.cli._common import (
    add_verb,
    flags,
    in_dir,
    in_path,
    integer,
    name,
    name_list,
    number,
    out_dir,
    seed,
)
from avlogs.io.jsonutil import dumps_strict
from avlogs.models.train_config import TRAIN_PRESETS
from avlogs.types import SEGMENTATION_METHODS


def add_parser(sub: Any) -> None:
    """Register the ``train`` verb."""
    p = add_verb(
        sub,
        "train",
        "train the paper's CNN on a manifest's free flights",
        "Train the paper's CNN on the free-flight frames of a dataset manifest"
        " (train split; validation from the val split, else held-out train flights)."
        " Writes RUN/config.json, metrics.csv, curves.png and checkpoints/{best,last}."
        " Unset flags come from --preset (or, with --resume, from the saved run).",
    )
    p.add_argument(
        "--manifest",
        type=in_path,
        default=None,
        help="dataset manifest YAML file (required unless --resume)",
    )
    p.add_argument(
        "--root", type=in_dir, default=None, help="data root (default: the manifest's root)"
    )
    p.add_argument(
        "--out",
        type=out_dir,
        default=None,
        metavar="DIR",
        help="run folder (default runs/train-PRESET)",
    )
    p.add_argument(
        "--preset", choices=sorted(TRAIN_PRESETS), default="demo", help="defaults for unset flags"
    )
    p.add_argument("--epochs", type=integer(1, 100_000), default=None, help="epochs (preset)")
    p.add_argument(
        "--batch-size", type=integer(1, 65_536), default=None, help="images per step (preset)"
    )
    p.add_argument(
        "--lr", type=number(0, 10, low_open=True), default=None, help="learning rate (preset: 1e-3)"
    )
    p.add_argument(
        "--optimizer", choices=["adam", "sgd"], default=None, help="optimizer (preset: adam)"
    )
    p.add_argument("--momentum", type=number(0, 1), default=None, help="SGD momentum (0.9)")
    p.add_argument("--weight-decay", type=number(0, 1), default=None, help="L2 penalty (0)")
    p.add_argument(
        "--input-size", default=None, metavar="WxH", help="CNN input, e.g. 214x120 (preset)"
    )
    p.add_argument(
        "--channels", choices=["colour", "grey"], default=None, help="colour (BGR) or grey input"
    )
    p.add_argument(
        "--classes",
        type=name_list,
        default=None,
        help="comma-separated class names in output order (default: the manifest's classes"
        " that have frames)",
    )
    p.add_argument(
        "--seed", type=seed, default=None, help="seed of weights, shuffling, augmentation (0)"
    )
    p.add_argument(
        "--val-fraction",
        type=number(0, 1),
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
        choices=list(SEGMENTATION_METHODS),
        default=None,
        help="segment frames before training with avlogs.perception (default border;"
        " none: raw frames)",
    )
    p.add_argument(
        "--kinds",
        type=name_list,
        default=None,
        help="comma-separated flight kinds to train on (free-flight)",
    )
    p.add_argument(
        "--train-flights",
        type=_pattern,
        default=None,
        metavar="PATTERN",
        help="train only on the train flights whose id matches this shell pattern (e.g."
        " '*-free*'); validation and test flights are unaffected",
    )
    p.add_argument(
        "--variant",
        type=name,
        default=None,
        help="a name for the training data (e.g. centred), carried into replay results and"
        " the report's ablation; unnamed runs are 'default'",
    )
    p.add_argument("--device", default="auto", help="auto (CUDA when available), cpu, cuda[:N]")
    p.add_argument("--workers", type=integer(1, 256), default=1, help="flights decoded in parallel")
    p.add_argument("--threads", type=integer(1, 256), default=1, help="torch CPU threads")
    p.add_argument(
        "--cache-dir",
        type=out_dir,
        default=None,
        metavar="DIR",
        help="frame cache folder (default ~/.cache/avlogs)",
    )
    p.add_argument("--no-cache", action="store_true", help="decode frames without caching them")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def _pattern(text: str) -> str:
    """argparse type of ``--train-flights``: a non-empty shell pattern of flight ids."""
    if not text.strip() or any(ch in text for ch in "/\\\0"):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a pattern of flight ids; pass e.g. '*-free*' (no path separators)."
        )
    return text


def run(args: argparse.Namespace) -> int:
    """Train; print a summary line (or JSON)."""
    from avlogs.models import prepare_training, run_training, training_summary
    from avlogs.models.setup import options_from

    options = options_from(
        {**vars(args), "learning_rate": args.lr, "segmentation": args.segment}
        | {"cache_dir": False if args.no_cache else args.cache_dir}
    )
    out = Path(args.out) if args.out is not None else Path("runs") / f"train-{args.preset}"
    names = "root preset resume device threads workers"
    plan = prepare_training(out, args.manifest, options, **flags(args, names))
    result = run_training(plan, progress=not args.quiet)
    summary = training_summary(plan, result)
    if args.json:
        print(dumps_strict(summary))
    else:
        val = "n/a" if summary["val_accuracy"] is None else f"{summary['val_accuracy']:.4f}"
        print(
            f"trained {result.epochs_run} epochs ({summary['epochs']} total) in "
            f"{result.seconds:.1f} s on {summary['train_frames']} frames: train acc "
            f"{summary['train_accuracy']:.4f}, val acc {val}; best epoch {result.best_epoch}; "
            f"run {out}"
        )
    return 0
