"""``avlogs eval --mode offline``: evaluate a training run's CNN on held-out frames.

Reads the run's ``config.json`` for the data (manifest, root, kinds, segmentation, the
flights of each split) and a checkpoint (``best`` by default), classifies every frame of
the chosen split (frames come from the training cache, so nothing is decoded twice) and
writes ``offline.json``, ``confusion.csv``, ``confusion_normalised.csv``,
``per_class.csv``, ``predictions.csv`` and ``confusion.png`` (rows are true classes,
columns predicted) into ``RUN/eval_offline/`` for the test split and the best
checkpoint, else ``RUN/eval_offline-SPLIT-CHECKPOINT`` (e.g. ``eval_offline-last``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from avlogs.cli._common import add_verb, flags, in_dir, in_path, integer, out_dir
from avlogs.io.jsonutil import dumps_strict


def add_parser(sub: Any) -> None:
    """Register the ``eval`` verb."""
    p = add_verb(
        sub,
        "eval",
        "evaluate a trained CNN (offline: held-out frames, no motion)",
        "Evaluate a training run. --mode offline classifies the frames of a"
        " split and writes the confusion matrix (counts and row-normalised; rows are true"
        " classes), accuracy with a Wilson 95% interval and per-class precision/recall as"
        " JSON, CSV and PNG.",
    )
    p.add_argument("--mode", choices=["offline"], default="offline", help="evaluation mode")
    p.add_argument(
        "--run", type=in_dir, required=True, help="training run folder (from `avlogs train`)"
    )
    p.add_argument("--split", choices=["test", "val", "train"], default="test", help="frames")
    p.add_argument(
        "--checkpoint", default="best", help="best, last, or a checkpoint path (.json/.safetensors)"
    )
    p.add_argument(
        "--out",
        type=out_dir,
        default=None,
        metavar="DIR",
        help="output folder (default RUN/eval_offline)",
    )
    p.add_argument("--manifest", type=in_path, default=None, help="override the run's manifest")
    p.add_argument("--root", type=in_dir, default=None, help="override the run's data root")
    p.add_argument(
        "--cache-dir", type=out_dir, default=None, help="frame cache folder (default: the run's)"
    )
    p.add_argument(
        "--batch-size", type=integer(1, 65_536), default=64, help="images per forward pass"
    )
    p.add_argument("--device", default="auto", help="auto, cpu, cuda[:N]")
    p.add_argument("--threads", type=integer(1, 256), default=1, help="torch CPU threads")
    p.add_argument("--workers", type=integer(1, 256), default=1, help="flights decoded in parallel")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.add_argument("--json", action="store_true", help="print offline.json to stdout")


def run(args: argparse.Namespace) -> int:
    """Evaluate; print the accuracy line (or the JSON)."""
    from avlogs.eval.offline import evaluate_run

    names = "split checkpoint out manifest root cache_dir batch_size device threads workers"
    result, summary, out = evaluate_run(args.run, **flags(args, names))
    if args.json:
        print(dumps_strict(summary))
    else:
        low, high = result.accuracy_ci()
        print(
            f"offline accuracy {result.accuracy:.4f} (95% CI {low:.3f}–{high:.3f}) on "
            f"{result.n} {args.split} frames, checkpoint {Path(summary['checkpoint']).stem}"
            f" (epoch {summary['epoch']}); results in {out}"
        )
    return 0
