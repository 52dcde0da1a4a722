"""The training curves of a run folder (``curves.png``; the paper's Fig. 8A–B).

matplotlib with the non-interactive Agg backend, imported lazily so importing
:mod:`avlogs.models` stays free of it.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from avlogs.errors import ModelError
from avlogs.io.atomic import atomic_path

__all__ = ["plot_training_curves", "pyplot", "save_figure"]


def pyplot() -> Any:
    """Return matplotlib.pyplot on the headless Agg backend."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: Any, path: Path) -> None:
    """Save a figure as PNG atomically."""
    with atomic_path(path, ".png") as tmp:
        fig.savefig(tmp, dpi=110)


def plot_training_curves(history: pd.DataFrame, path: str | os.PathLike[str]) -> Path:
    """Plot accuracy (left, Fig. 8A) and loss (right, Fig. 8B) per epoch, train and val.

    Args:
        history: One row per epoch with columns ``epoch``, ``train_accuracy``,
            ``val_accuracy``, ``train_loss``, ``val_loss`` (``metrics.csv``).
        path: PNG file to write (atomically).

    Returns:
        The path.

    Raises:
        ModelError: If a column is missing.
    """
    need = ["epoch", "train_accuracy", "val_accuracy", "train_loss", "val_loss"]
    missing = [c for c in need if c not in history.columns]
    if missing:
        raise ModelError(f"Training history lacks columns {missing}; it has {list(history)}.")
    plt = pyplot()
    fig, (ax_acc, ax_loss) = plt.subplots(1, 2, figsize=(10, 4))
    ep = history["epoch"].to_numpy()
    for ax, metric, label in ((ax_acc, "accuracy", "Accuracy"), (ax_loss, "loss", "Loss")):
        ax.plot(ep, history[f"train_{metric}"].to_numpy(), "o-", label="train", ms=3)
        val = history[f"val_{metric}"].to_numpy(dtype=float)
        if np.isfinite(val).any():
            ax.plot(ep, val, "s-", label="validation", ms=3)
        ax.set_xlabel("epoch")
        ax.set_ylabel(label if metric == "accuracy" else "cross-entropy (nats)")
        ax.set_title(label)
        ax.grid(alpha=0.3)
        ax.legend()
    ax_acc.set_ylim(0, 1.02)
    fig.tight_layout()
    out = Path(path)
    save_figure(fig, out)
    plt.close(fig)
    return out
