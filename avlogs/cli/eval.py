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
import json
from pathlib import Path
from typing import Any

from avlogs.cli.train import make_segmenter, resolve_device, set_threads
from avlogs.errors import ConfigError, EvalError
from avlogs.eval import evaluate_offline, save_offline
from avlogs.models import (
    default_cache_dir,
    load_checkpoint,
    load_flight_refs,
    load_frame_set,
    load_run_config,
)


def add_parser(sub: Any) -> None:
    """Register the ``eval`` verb."""
    p = sub.add_parser(
        "eval",
        help="evaluate a trained CNN (offline: held-out frames, no motion)",
        description="Evaluate a training run. --mode offline classifies the frames of a"
        " split and writes the confusion matrix (counts and row-normalised; rows are true"
        " classes), accuracy with a Wilson 95%% interval and per-class precision/recall as"
        " JSON, CSV and PNG.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("--mode", choices=["offline"], default="offline", help="evaluation mode")
    p.add_argument("--run", required=True, help="training run folder (from `avlogs train`)")
    p.add_argument("--split", choices=["test", "val", "train"], default="test", help="frames")
    p.add_argument(
        "--checkpoint", default="best", help="best, last, or a checkpoint path (.json/.safetensors)"
    )
    p.add_argument("--out", default=None, help="output folder (default RUN/eval_offline)")
    p.add_argument("--manifest", default=None, help="override the run's manifest")
    p.add_argument("--root", default=None, help="override the run's data root")
    p.add_argument("--cache-dir", default=None, help="frame cache (default: the run's)")
    p.add_argument("--batch-size", type=int, default=64, help="images per forward pass")
    p.add_argument("--device", default="auto", help="auto, cpu, cuda[:N]")
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    p.add_argument("--workers", type=int, default=1, help="flights decoded in parallel")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.add_argument("--json", action="store_true", help="print offline.json to stdout")


def run(args: argparse.Namespace) -> int:
    """Evaluate; print the accuracy line (or the JSON)."""
    set_threads(args.threads)
    device = resolve_device(args.device)
    if args.batch_size < 1:
        raise ConfigError(f"--batch-size must be >= 1, got {args.batch_size}.")
    run_dir = Path(args.run)
    cfg = load_run_config(run_dir)
    data = cfg["data"]
    ckpt_path = (
        run_dir / "checkpoints" / args.checkpoint
        if args.checkpoint in ("best", "last")
        else Path(args.checkpoint)
    )
    ckpt = load_checkpoint(ckpt_path)
    model = ckpt.build_model()
    ids = set(data["flights"].get(args.split, []))
    if not ids:
        raise EvalError(
            f"Run {run_dir} has no {args.split} flights (its splits: "
            f"{ {k: len(v) for k, v in data['flights'].items()} }); pass another --split."
        )
    refs, _, _ = load_flight_refs(
        args.manifest or data["manifest"], args.root or data["root"], tuple(data["kinds"])
    )
    missing = sorted(ids - {r.flight_id for r in refs})
    if missing:
        raise EvalError(
            f"The manifest lacks {args.split} flights {missing[:5]} the run recorded; pass the "
            "run's --manifest."
        )
    cache = args.cache_dir or data.get("cache_dir") or str(default_cache_dir())
    seg = str(data.get("segmentation", "none"))
    frames = load_frame_set(
        refs,
        ckpt.model_config,
        cache_dir=cache,
        segment=make_segmenter(seg),
        segmentation=seg,
        workers=args.workers,
        progress=not args.quiet,
    )
    subset = frames.subset([r for r in refs if r.flight_id in ids])
    result = evaluate_offline(
        model, subset, split=args.split, batch_size=args.batch_size, device=device
    )
    tags = [t for t in (args.split, ckpt.path.stem) if t not in ("test", "best")]
    default_out = "-".join(["eval_offline", *tags])
    out = Path(args.out) if args.out is not None else run_dir / default_out
    paths = save_offline(result, out, title=f"{run_dir.name} {args.split}")
    summary = result.summary()
    summary["checkpoint"] = str(ckpt.path)
    summary["epoch"] = ckpt.meta.get("epoch")
    paths["json"].write_text(json.dumps(summary, indent=1))
    if args.json:
        print(json.dumps(summary))
    else:
        low, high = result.accuracy_ci()
        print(
            f"offline accuracy {result.accuracy:.4f} (95% CI {low:.3f}–{high:.3f}) on "
            f"{result.n} {args.split} frames, checkpoint {ckpt.path.stem} (epoch "
            f"{summary['epoch']}); results in {out}"
        )
    return 0
