"""Figures of training and offline evaluation (the paper's Fig. 8A–C), as PNG files.

matplotlib with the non-interactive Agg backend, imported lazily so importing
:mod:`avlogs.eval` stays cheap.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from avlogs.errors import EvalError
from avlogs.eval.metrics import accuracy, row_normalise
from avlogs.models.curves import plot_training_curves, pyplot, save_figure

__all__ = ["draw_confusion", "plot_confusion", "plot_training_curves", "pyplot", "save_figure"]


def draw_confusion(
    ax: Any, cm: np.ndarray[Any, Any], class_names: Sequence[str], *, title: str = ""
) -> Any:
    """Draw a confusion matrix on a matplotlib axis (row shares as colour, counts in cells).

    Returns:
        The image artist (for a colour bar).
    """
    norm = row_normalise(cm)
    n = len(class_names)
    im = ax.imshow(np.nan_to_num(norm), vmin=0, vmax=1, cmap="Blues")
    counts = np.asarray(cm)
    for i in range(n):
        for j in range(n):
            share = norm[i, j]
            text = f"{counts[i, j]}\n{share:.0%}" if np.isfinite(share) else "0"
            ax.text(
                j,
                i,
                text,
                ha="center",
                va="center",
                fontsize=9,
                color="white" if np.isfinite(share) and share > 0.5 else "black",
            )
    ax.set_xticks(range(n), list(class_names), rotation=30, ha="right")
    ax.set_yticks(range(n), list(class_names))
    ax.set_xlabel("predicted")
    ax.set_ylabel("true")
    acc = accuracy(cm)
    head = f"{title} " if title else ""
    ax.set_title(f"{head}accuracy {acc:.1%} (n={int(counts.sum())})")
    return im


def plot_confusion(
    cm: np.ndarray[Any, Any],
    class_names: Sequence[str],
    path: str | os.PathLike[str],
    *,
    title: str = "",
) -> Path:
    """Plot a confusion matrix as row shares with counts in the cells (Fig. 8C).

    Rows are true classes, columns predicted; colour is the row-normalised share.

    Returns:
        The path of the written PNG.

    Raises:
        EvalError: If the matrix is malformed or the names do not match it.
    """
    norm = row_normalise(cm)
    if len(class_names) != norm.shape[0]:
        raise EvalError(
            f"{len(class_names)} class names for a {norm.shape[0]}-class confusion matrix."
        )
    plt = pyplot()
    n = len(class_names)
    fig, ax = plt.subplots(figsize=(1.2 * n + 2.5, 1.1 * n + 1.8))
    im = draw_confusion(ax, cm, class_names, title=title)
    fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="share of true class")
    fig.tight_layout()
    out = Path(path)
    save_figure(fig, out)
    plt.close(fig)
    return out
