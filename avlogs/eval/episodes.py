"""Metrics over replay results tables (one row per episode), with honest intervals.

Episodes started on one grid are not independent: they share the grid's views and
often converge to the same few cells (DESIGN.md section 8), so a Wilson interval over
episodes is far too narrow. The intervals here come from :mod:`avlogs.eval.stats`: a
**cluster bootstrap** stratified by class, in which flights (grid scans) are resampled
with replacement within each true class, all episodes of a drawn flight come along, and
the accuracy is recomputed (percentile interval, seeded). The draws depend only on the
flights, their classes, ``n_boot`` and ``seed``, so :func:`summarise` and
:func:`threshold_sweep` give the same interval for the same episodes. The comparison of
two modes is paired by flight: each draw takes the same flights for both. With a
single flight the interval is undefined, ``(nan, nan)``.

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
from avlogs.eval.stats import (
    DEFAULT_LEVEL,
    DEFAULT_N_BOOT,
    Clusters,
    build_clusters,
    check_bootstrap_args,
    difference_interval,
    percentile_interval,
    ratio_interval,
    resampled_clusters,
)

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


def _clusters(table: pd.DataFrame) -> Clusters:
    """Flights of ``table`` as clusters, each in the stratum of its true class."""
    return build_clusters(table["flight"].to_numpy(), table["label"].to_numpy())


def _correct(table: pd.DataFrame) -> NDArray[np.float64]:
    return table["correct"].to_numpy(dtype=bool).astype(np.float64)


def cluster_bootstrap(
    table: pd.DataFrame,
    statistic: Callable[[pd.DataFrame], float] | None = None,
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> tuple[float, float]:
    """Percentile interval of a statistic, flights resampled within their true class.

    Args:
        table: Results rows (one per episode, or one per frame with ``flight`` and
            ``label``).
        statistic: ``None`` for the accuracy (share of ``correct`` rows), computed for
            all draws at once; any other function of a table is recomputed on each
            draw's rows (slow; the same draws).
        n_boot: Number of draws.
        seed: Seed of the draws.
        level: Coverage.

    Returns:
        ``(low, high)``; ``(nan, nan)``, for every ``statistic``, unless some class has
        at least two flights (one flight per class tells nothing about grid-to-grid
        variation: every draw is the data itself).

    Raises:
        EvalError: A table without the results columns or rows, or bad bootstrap
            arguments.
    """
    t = _check_table(table)
    check_bootstrap_args(n_boot, level, seed)
    groups = _clusters(t)
    weights = groups.weights(n_boot=n_boot, seed=seed)
    if statistic is None:
        num, den = groups.sums(_correct(t)), groups.sums(np.ones(len(t)))
        return ratio_interval(weights, num, den, level=level)
    resampled = resampled_clusters(weights)  # the rule of the default statistic too
    if resampled < 2:
        return float("nan"), float("nan")
    order = np.argsort(groups.codes, kind="stable")
    rows_of = np.split(order, np.cumsum(np.bincount(groups.codes, minlength=len(groups)))[:-1])
    stats = np.empty(n_boot)
    for b in range(n_boot):  # an arbitrary statistic needs its rows; accuracy does not
        picked = np.repeat(np.arange(len(groups)), weights[b])
        stats[b] = statistic(t.iloc[np.concatenate([rows_of[i] for i in picked])])
    return percentile_interval(stats, level=level, n_clusters=resampled)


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
    table: pd.DataFrame,
    class_names: Sequence[str],
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> ModeSummary:
    """Accuracy (with a flight-bootstrap CI), decided share, moves, replay fidelity.

    The interval is :func:`cluster_bootstrap`'s for the accuracy (flights resampled
    within their class; ``(nan, nan)`` with one flight).

    Raises:
        EvalError: A table without the results columns or rows, a class not among
            ``class_names``, or bad bootstrap arguments.
    """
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
        accuracy_ci=cluster_bootstrap(t, n_boot=n_boot, seed=seed, level=level),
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
    a: pd.DataFrame,
    b: pd.DataFrame,
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> tuple[float, tuple[float, float]]:
    """Accuracy of ``a`` minus accuracy of ``b``, with a paired flight-bootstrap CI.

    Both tables must cover the same flights (e.g. active and passive replays of the
    same grids); each draw resamples flights (within their class) once for both.

    Returns:
        The difference and its interval; ``(nan, nan)`` with a single flight.

    Raises:
        EvalError: A table :func:`summarise` would reject, tables over different
            flights, or bad bootstrap arguments.
    """
    ta, tb = _check_table(a, "first table"), _check_table(b, "second table")
    check_bootstrap_args(n_boot, level, seed)
    fa, fb = sorted(ta["flight"].unique()), sorted(tb["flight"].unique())
    if fa != fb:
        raise EvalError(
            f"The two results cover different flights ({len(fa)} vs {len(fb)}); compare"
            " replays of the same grids."
        )
    groups = _clusters(pd.concat([ta[["flight", "label"]], tb[["flight", "label"]]]))
    n_a = len(ta)
    in_a = np.arange(len(groups.codes)) < n_a
    ones = np.ones(len(groups.codes))
    correct = np.concatenate([_correct(ta), _correct(tb)])
    sa = (groups.sums(correct * in_a), groups.sums(ones * in_a))
    sb = (groups.sums(correct * ~in_a), groups.sums(ones * ~in_a))
    diff = float(sa[0].sum() / sa[1].sum() - sb[0].sum() / sb[1].sum())
    weights = groups.weights(n_boot=n_boot, seed=seed)
    return diff, difference_interval(weights, sa, sb, level=level)


def threshold_sweep(
    tables: dict[float, pd.DataFrame],
    class_names: Sequence[str],
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> pd.DataFrame:
    """The speed–accuracy trade-off: one row per threshold (accuracy, CI, moves).

    Each row is :func:`summarise` of that threshold's table with the same ``n_boot``,
    ``seed`` and ``level``, so the row at the main threshold repeats the main table's
    interval exactly when it is given the same arguments.

    Returns:
        A table with the columns :data:`SWEEP_COLUMNS`, rows sorted by threshold.

    Raises:
        EvalError: No tables, or a table :func:`summarise` rejects.
    """
    if not tables:
        raise EvalError("No replays to sweep; pass --thresholds with at least one value.")
    rows = [
        {
            "threshold": thr,
            **summary_row(
                summarise(tables[thr], class_names, n_boot=n_boot, seed=seed, level=level)
            ),
        }
        for thr in sorted(tables)
    ]
    return pd.DataFrame(rows, columns=list(SWEEP_COLUMNS))
