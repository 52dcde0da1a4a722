"""Metrics over replay results tables (one row per episode), with honest intervals.

Episodes started on one grid are not independent: they share the grid's views and
often converge to the same few cells (DESIGN.md section 8), so a Wilson interval over
episodes is far too narrow. The intervals here are **cluster bootstrap** intervals:
flights (grid scans) are resampled with replacement, all episodes of a drawn flight come
along, and the statistic is recomputed (percentile interval, seeded). The comparison of
two modes is paired by flight: each bootstrap draw takes the same flights for both.

Tables have the columns of :data:`avlogs.replay.run.RESULT_COLUMNS`: ``flight``,
``label``, ``predicted``, ``correct``, ``decided``, ``moves``, ``path_px``,
``on_recorded``, ``end_reason`` … Pure functions; no files.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Final

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from avlogs.errors import EvalError
from avlogs.eval.metrics import accuracy, confusion_matrix

__all__ = [
    "REQUIRED_COLUMNS",
    "SUMMARY_COLUMNS",
    "SWEEP_COLUMNS",
    "ModeSummary",
    "cluster_bootstrap",
    "paired_difference",
    "results_confusion",
    "summarise",
    "summary_row",
    "threshold_sweep",
    "unknown_classes",
]

REQUIRED_COLUMNS: Final = ("flight", "label", "predicted", "correct", "decided", "moves")

#: Keys of :func:`summary_row`: a :class:`ModeSummary` flat, its interval as ``ci_low``
#: and ``ci_high`` (fractions), without the end-reason counts.
SUMMARY_COLUMNS: Final = (
    "mode",
    "episodes",
    "flights",
    "accuracy",
    "ci_low",
    "ci_high",
    "decided_share",
    "accuracy_decided",
    "mean_moves",
    "mean_moves_decided",
    "mean_path_px",
    "fidelity",
)

#: Columns of the table :func:`threshold_sweep` returns, one row per threshold.
SWEEP_COLUMNS: Final = (
    "threshold",
    "accuracy",
    "ci_low",
    "ci_high",
    "decided_share",
    "mean_moves",
    "mean_path_px",
    "episodes",
)


def _check_table(table: pd.DataFrame, name: str = "results") -> pd.DataFrame:
    if not isinstance(table, pd.DataFrame):
        raise EvalError(f"{name} must be a pandas DataFrame, got {type(table).__name__}.")
    missing = [c for c in REQUIRED_COLUMNS if c not in table.columns]
    if missing:
        raise EvalError(
            f"{name} lacks the columns {missing}; it has {list(table.columns)}. Pass the"
            " table written by `avlogs replay` (results.parquet)."
        )
    if table.empty:
        raise EvalError(f"{name} has no episodes; replay at least one grid first.")
    return table


def unknown_classes(table: pd.DataFrame, class_names: Sequence[str]) -> list[str]:
    """Return the labels and predictions in ``table`` that ``class_names`` lacks, sorted.

    Raises:
        KeyError: ``table`` has no ``label`` or no ``predicted`` column.
    """
    return sorted((set(table["label"]) | set(table["predicted"])) - set(class_names))


def results_confusion(table: pd.DataFrame, class_names: Sequence[str]) -> NDArray[np.int64]:
    """Confusion matrix of a results table (rows true ``label``, columns ``predicted``).

    Raises:
        EvalError: A label or prediction not among ``class_names``.
    """
    t = _check_table(table)
    index = {c: i for i, c in enumerate(class_names)}
    unknown = unknown_classes(t, class_names)
    if unknown:
        raise EvalError(
            f"Results name classes {unknown} that are not in the class list"
            f" {list(class_names)}; were they made with another model?"
        )
    y_true = t["label"].map(index).to_numpy(dtype=np.int64)
    y_pred = t["predicted"].map(index).to_numpy(dtype=np.int64)
    return confusion_matrix(y_true, y_pred, len(class_names))


def _clusters(table: pd.DataFrame) -> list[NDArray[np.int64]]:
    codes, _ = pd.factorize(table["flight"], sort=True)
    order = np.argsort(codes, kind="stable")
    bounds = np.flatnonzero(np.diff(codes[order])) + 1
    return [np.asarray(g, dtype=np.int64) for g in np.split(order, bounds)]


def cluster_bootstrap(
    table: pd.DataFrame,
    statistic: Callable[[pd.DataFrame], float],
    *,
    n_boot: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> tuple[float, float]:
    """Percentile interval of ``statistic`` with flights resampled with replacement.

    Returns:
        ``(low, high)``; with a single flight the interval collapses to the estimate
        (one grid tells nothing about grid-to-grid variation).
    """
    t = _check_table(table)
    if n_boot < 1 or not 0 < level < 1:
        raise EvalError(f"Need n_boot >= 1 and 0 < level < 1, got {n_boot}, {level}.")
    groups = _clusters(t)
    rng = np.random.default_rng(seed)
    stats = np.empty(n_boot)
    for b in range(n_boot):
        pick = rng.integers(0, len(groups), len(groups))
        rows = np.concatenate([groups[i] for i in pick])
        stats[b] = statistic(t.iloc[rows])
    alpha = (1 - level) / 2
    return float(np.quantile(stats, alpha)), float(np.quantile(stats, 1 - alpha))


def _accuracy(t: pd.DataFrame) -> float:
    return float(np.mean(t["correct"].to_numpy(dtype=bool)))


@dataclass(frozen=True, slots=True)
class ModeSummary:
    """Aggregates of one mode's episodes."""

    mode: str
    episodes: int
    flights: int
    accuracy: float
    accuracy_ci: tuple[float, float]
    decided_share: float
    accuracy_decided: float
    mean_moves: float
    mean_moves_decided: float
    mean_path_px: float
    fidelity: float
    end_reasons: dict[str, int]


def summarise(
    table: pd.DataFrame, class_names: Sequence[str], *, n_boot: int = 2000, seed: int = 0
) -> ModeSummary:
    """Accuracy (with a flight-bootstrap CI), decided share, moves, replay fidelity."""
    t = _check_table(table)
    acc = float(accuracy(results_confusion(t, class_names)))
    decided = t["decided"].to_numpy(dtype=bool)
    moves = t["moves"].to_numpy(dtype=float)
    path = t["path_px"].to_numpy(dtype=float) if "path_px" in t else np.zeros(len(t))
    fid = t["on_recorded"].to_numpy(dtype=bool) if "on_recorded" in t else np.ones(len(t), bool)
    reasons = t["end_reason"].value_counts().to_dict() if "end_reason" in t else {}
    modes = t["mode"].unique().tolist() if "mode" in t else ["?"]
    return ModeSummary(
        mode=",".join(str(m) for m in modes),
        episodes=len(t),
        flights=int(t["flight"].nunique()),
        accuracy=acc,
        accuracy_ci=cluster_bootstrap(t, _accuracy, n_boot=n_boot, seed=seed),
        decided_share=float(decided.mean()),
        accuracy_decided=float(t["correct"].to_numpy(dtype=bool)[decided].mean())
        if decided.any()
        else float("nan"),
        mean_moves=float(moves.mean()),
        mean_moves_decided=float(moves[decided].mean()) if decided.any() else float("nan"),
        mean_path_px=float(path.mean()),
        fidelity=float(fid.mean()),
        end_reasons={str(k): int(v) for k, v in sorted(reasons.items())},
    )


def summary_row(summary: ModeSummary) -> dict[str, str | int | float]:
    """Flatten ``summary`` into one table row, keyed by :data:`SUMMARY_COLUMNS` in order."""
    flat: dict[str, str | int | float] = {
        f.name: getattr(summary, f.name)
        for f in fields(summary)
        if f.name not in ("accuracy_ci", "end_reasons")
    }
    flat["ci_low"], flat["ci_high"] = summary.accuracy_ci
    return {c: flat[c] for c in SUMMARY_COLUMNS}


def paired_difference(
    a: pd.DataFrame, b: pd.DataFrame, *, n_boot: int = 2000, seed: int = 0, level: float = 0.95
) -> tuple[float, tuple[float, float]]:
    """Accuracy of ``a`` minus accuracy of ``b``, with a paired flight-bootstrap CI.

    Both tables must cover the same flights (e.g. active and passive replays of the
    same grids); each bootstrap draw resamples flights once for both.
    """
    ta, tb = _check_table(a, "first table"), _check_table(b, "second table")
    fa, fb = sorted(ta["flight"].unique()), sorted(tb["flight"].unique())
    if fa != fb:
        raise EvalError(
            f"The two results cover different flights ({len(fa)} vs {len(fb)}); compare"
            " replays of the same grids."
        )
    ga = ta.groupby("flight")["correct"].agg(["sum", "count"]).loc[fa].to_numpy(dtype=float)
    gb = tb.groupby("flight")["correct"].agg(["sum", "count"]).loc[fa].to_numpy(dtype=float)
    diff = ga[:, 0].sum() / ga[:, 1].sum() - gb[:, 0].sum() / gb[:, 1].sum()
    rng = np.random.default_rng(seed)
    n = len(fa)
    stats = np.empty(n_boot)
    for i in range(n_boot):
        pick = rng.integers(0, n, n)
        sa, sb = ga[pick].sum(axis=0), gb[pick].sum(axis=0)
        stats[i] = sa[0] / sa[1] - sb[0] / sb[1]
    alpha = (1 - level) / 2
    return float(diff), (float(np.quantile(stats, alpha)), float(np.quantile(stats, 1 - alpha)))


def threshold_sweep(
    tables: dict[float, pd.DataFrame], class_names: Sequence[str], *, n_boot: int = 500
) -> pd.DataFrame:
    """The speed–accuracy trade-off: one row per threshold (accuracy, CI, moves).

    Returns:
        A table with the columns :data:`SWEEP_COLUMNS`, rows sorted by threshold.

    Raises:
        EvalError: No tables, or a table :func:`summarise` rejects.
    """
    if not tables:
        raise EvalError("No replays to sweep; pass --thresholds with at least one value.")
    rows = [
        {"threshold": thr, **summary_row(summarise(tables[thr], class_names, n_boot=n_boot))}
        for thr in sorted(tables)
    ]
    return pd.DataFrame(rows, columns=list(SWEEP_COLUMNS))
