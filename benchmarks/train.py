"""Benchmark the training loop: images/s of ``avlogs.models.train`` vs a bare torch loop.

Run ``python benchmarks/train.py [--quick] [--threads N]``. Both sides train the same
:class:`~avlogs.models.PaperCnn` (default 120x214 colour input) with Adam on the same
batch size, one epoch over the same synthetic frames, interleaved round by round
(``_harness.interleave``):

- **ours**: :func:`avlogs.models.train` on a :class:`~avlogs.models.FrameSet` of uint8
  frames, i.e. uint8 → float conversion, seeded shuffling and augmentation, the forward
  and backward pass (channels_last), running metrics, the per-epoch checkpoint
  (safetensors + optimizer state + JSON) and ``metrics.csv``;
- **peer**: a bare ``for x, y in batches: zero_grad; cross_entropy(model(x), y).backward();
  step()`` over float tensors prepared beforehand (NCHW, contiguous), no augmentation,
  no files.

The peer runs once in plain NCHW and once in channels_last (what our loop uses), so the
table separates what the memory format buys from what our bookkeeping costs. The ratio
is ours / peer in images/s (higher is better). Results go to ``benchmarks/results/train.json``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _harness

from avlogs.models import (
    AugmentConfig,
    CnnConfig,
    FlightRef,
    FrameSet,
    TrainConfig,
    build_model,
    train,
)


def make_frames(n: int, config: CnnConfig, seed: int) -> FrameSet:
    rng = np.random.default_rng(seed)
    c, h, w = config.input_shape
    images = rng.integers(0, 256, (n, h, w, c), dtype=np.uint8)
    labels = rng.integers(0, config.num_classes, n).astype(np.int64)
    refs = (FlightRef("bench", Path("bench.mcap"), config.class_names[0]),)
    return FrameSet(images, labels, np.zeros(n, np.int32), refs, config.class_names, "bench")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="a short smoke run (< 30 s)")
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads (1)")
    parser.add_argument("--images", type=int, default=None, help="images per epoch")
    parser.add_argument("--batch-size", type=int, default=16, help="images per step")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    config = CnnConfig()
    n = args.images or (32 if args.quick else 256)
    repeats = 2 if args.quick else 5
    frames = make_frames(n, config, seed=0)
    tmp = Path(tempfile.mkdtemp(prefix="avlogs-bench-train-"))
    runs = iter(range(10_000))

    def ours(augment: bool) -> None:
        tc = TrainConfig(
            epochs=1,
            batch_size=args.batch_size,
            augment=AugmentConfig() if augment else AugmentConfig.off(),
        )
        train(config, tc, frames, None, tmp / f"run{next(runs)}", progress=False)

    x_all = (
        torch.from_numpy(frames.images.copy()).float().div_(255).permute(0, 3, 1, 2).contiguous()
    )
    y_all = torch.from_numpy(frames.labels)

    x_cl = x_all.contiguous(memory_format=torch.channels_last)

    def bare(channels_last: bool) -> None:
        model = build_model(config, seed=0)
        x = x_cl if channels_last else x_all
        if channels_last:
            model.to(memory_format=torch.channels_last)  # type: ignore[call-overload]
        opt = torch.optim.Adam(model.parameters(), lr=1e-3)
        for i in range(0, n, args.batch_size):
            opt.zero_grad(set_to_none=True)
            b = slice(i, i + args.batch_size)
            F.cross_entropy(model(x[b]), y_all[b]).backward()
            opt.step()

    times = _harness.interleave(
        {
            "ours": lambda: ours(True),
            "ours_noaug": lambda: ours(False),
            "bare": lambda: bare(False),
            "bare_cl": lambda: bare(True),
        },
        repeats=repeats,
        warmup=1,
    )
    cases = (
        ("ours", "bare_cl", "aug on, vs bare channels_last", ">= 0.80x (bookkeeping <= 20 %)", 0.8),
        ("ours_noaug", "bare_cl", "aug off, vs bare channels_last", ">= 0.85x", 0.85),
        ("ours", "bare", "aug on, vs bare NCHW (plain torch)", ">= 1.00x", 1.0),
    )
    rows = []
    for mine, peer, label, target, goal in cases:
        ratio = _harness.paired_ratio(times[peer], times[mine])  # rate ours / rate peer
        rows.append(
            _harness.Row(
                figure=f"train img/s 120x214 b{args.batch_size}, {label}",
                ours=_harness.spread(times[mine], n),
                peer=_harness.spread(times[peer], n),
                ratio=ratio,
                target=target,
                met=ratio >= goal,
            )
        )
    _harness.print_table(
        rows, f"training loop vs bare torch ({n} images/epoch, {args.threads} threads)"
    )
    path = _harness.write_result(
        "train",
        rows,
        {
            "quick": args.quick,
            "images": n,
            "batch_size": args.batch_size,
            "threads": args.threads,
            "seconds": times,
        },
    )
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
