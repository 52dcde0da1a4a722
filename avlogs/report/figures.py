"""Figures of the report: confusion panels, threshold sweep, moves, an episode strip."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Final

import cv2
import numpy as np
import pandas as pd

from avlogs.errors import ReportError
from avlogs.eval.figures import draw_confusion, pyplot, save_figure
from avlogs.io import decode_image, open_flight
from avlogs.io.atomic import atomic_path
from avlogs.io.episode import EpisodeLog, EpisodeStep, read_episode

__all__ = ["plot_confusion_panels", "plot_episode_strip", "plot_moves", "plot_sweep"]

#: The episode strip shows each view decoded at 1/2 size.
_STRIP_SCALE: Final = 2


def plot_confusion_panels(
    panels: Sequence[tuple[str, np.ndarray[Any, Any]]],
    class_names: Sequence[str],
    path: str | os.PathLike[str],
) -> Path:
    """Confusion matrices side by side (e.g. offline, passive, active; the paper's
    Fig. 8C and 10), rows true, columns predicted, colour the row share."""
    if not panels:
        raise ReportError("No confusion matrices to draw.")
    plt = pyplot()
    n = len(class_names)
    fig, axes = plt.subplots(1, len(panels), figsize=(len(panels) * (1.1 * n + 1.6), 1.1 * n + 2))
    axes = np.atleast_1d(axes)
    im = None
    for ax, (title, cm) in zip(axes, panels, strict=True):
        im = draw_confusion(ax, cm, class_names, title=title)
    fig.colorbar(im, ax=list(axes), fraction=0.02, pad=0.02, label="share of true class")
    out = Path(path)
    save_figure(fig, out)
    plt.close(fig)
    return out


def plot_sweep(
    sweep: pd.DataFrame, path: str | os.PathLike[str], passive_accuracy: float | None = None
) -> Path:
    """Accuracy (with flight-bootstrap CI) and mean moves against the threshold."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    thr = sweep["threshold"].to_numpy()
    acc = sweep["accuracy"].to_numpy()
    ax.fill_between(thr, sweep["ci_low"], sweep["ci_high"], alpha=0.2, color="C0")
    ax.plot(thr, acc, "o-", color="C0", label="active accuracy")
    if passive_accuracy is not None:
        ax.axhline(passive_accuracy, color="C2", ls="--", label="passive accuracy")
    ax.set_xlabel("decision threshold")
    ax.set_ylabel("accuracy")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(thr, sweep["mean_moves"], "s:", color="C1", label="mean moves")
    ax2.set_ylabel("mean moves per episode", color="C1")
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="lower right")
    ax.set_title("Speed–accuracy trade-off (active)")
    return _finish(plt, fig, path)


def plot_moves(results: pd.DataFrame, path: str | os.PathLike[str]) -> Path:
    """Histogram of moves per episode, one series per moving mode."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    top = int(results["moves"].max()) if len(results) else 0
    bins = np.arange(-0.5, top + 1.5)
    for mode, group in results.groupby("mode", sort=False):
        if mode == "passive":
            continue
        ax.hist(group["moves"], bins=bins, alpha=0.5, label=str(mode), density=True)
    ax.set_xlabel("moves in the episode")
    ax.set_ylabel("share of episodes")
    ax.legend()
    ax.grid(alpha=0.3)
    ax.set_title("Distribution of moves")
    return _finish(plt, fig, path)


def plot_episode_strip(
    episode_path: str | os.PathLike[str], path: str | os.PathLike[str], max_steps: int = 6
) -> Path:
    """The views of one saved episode in a row, the salient region circled, the move as
    an arrow and the top probability written (like the paper's Fig. 9).

    Each view is decoded at 1/2 scale; the arrow is the step's requested move
    (``requested_steps`` x the episode's ``step_px``) at that scale.

    Raises:
        ReportError: The episode has no frames.
        LogFormatError: The log is not a replayed episode (from :func:`read_episode`).
    """
    flight = open_flight(episode_path)
    episode = read_episode(flight)
    views = zip(episode.steps[:max_steps], flight.iter_frames(decode=False), strict=False)
    tiles = [_strip_tile(episode, step, frame.data) for step, frame in views]
    if not tiles:
        raise ReportError(f"Episode {episode_path} has no frames to draw.")
    strip = np.concatenate(tiles, axis=1)
    out = Path(path)
    with atomic_path(out, ".png") as tmp:
        cv2.imwrite(str(tmp), strip)
    return out


def _strip_tile(episode: EpisodeLog, step: EpisodeStep, data: bytes) -> np.ndarray[Any, Any]:
    """One step's view at 1/:data:`_STRIP_SCALE` with its region, move and top class."""
    img = decode_image(data, scale=_STRIP_SCALE).copy()
    if step.region_px is not None:
        x, y = step.region_px
        cv2.circle(img, (round(x / _STRIP_SCALE), round(y / _STRIP_SCALE)), 28, (0, 255, 255), 2)
    if step.requested_steps is not None:
        dx, dy = (v * episode.step_px / _STRIP_SCALE for v in step.requested_steps)
        c = (img.shape[1] // 2, img.shape[0] // 2)
        tip = (round(c[0] + dx), round(c[1] + dy))
        cv2.arrowedLine(img, c, tip, (0, 0, 255), 2, tipLength=0.2)
    if step.probabilities:
        k = int(np.argmax(step.probabilities))
        name = episode.class_names[k] if k < len(episode.class_names) else f"class_{k}"
        text = f"step {step.index}: {name} {step.probabilities[k]:.2f}"
        (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.6, 1)
        cv2.rectangle(img, (0, 0), (w + 16, h + 16), (0, 0, 0), -1)
        cv2.putText(img, text, (8, h + 8), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1)
    return img


def _finish(plt: Any, fig: Any, path: str | os.PathLike[str]) -> Path:
    """Lay out, save (atomically) and close a figure; return its path."""
    fig.tight_layout()
    out = Path(path)
    save_figure(fig, out)
    plt.close(fig)
    return out
