"""Accuracy by start ring, and the spread of accuracy across training seeds.

Episodes start at different distances from a grid's centre cell; the replay labels each
start with a ring (``start_ring``: ``"0-60"``, ``"60-120"``, …, ``"240+"``, image pixels
from the centre). :func:`accuracy_by_ring` gives the accuracy of each (variant, starts,
mode, ring) with the stratified grid bootstrap of :mod:`avlogs.eval.stats`; rings are
ordered by their lower edge, not alphabetically. :func:`seed_spread` shows how much the
accuracy moves between models trained with different seeds (``train_seed``).

Both take a results table (columns of :data:`avlogs.replay.run.RESULT_COLUMNS`) of one
threshold. The optional columns ``variant``, ``starts`` and ``train_seed`` may be
absent: a missing one is one group (``None`` in the output). Pure functions; no files.
"""

from __future__ import annotations

import math
import re
from collections.abc import Hashable, Sequence
from typing import Any, Final

import numpy as np
import pandas as pd

from avlogs.errors import EvalError
from avlogs.eval.stats import (
    DEFAULT_LEVEL,
    DEFAULT_N_BOOT,
    build_clusters,
    check_bootstrap_args,
    ratio_interval,
)

__all__ = [
    "GROUP_COLUMNS",
    "RING_COLUMNS",
    "SEED_SPREAD_COLUMNS",
    "accuracy_by_ring",
    "check_columns",
    "check_one_threshold",
    "ring_lower_edge",
    "seed_spread",
    "sort_groups",
]

#: Optional columns that split a table into groups when present, outermost first.
GROUP_COLUMNS: Final = ("variant", "starts", "mode")

#: Columns of :func:`accuracy_by_ring`; accuracy and interval as fractions.
RING_COLUMNS: Final = (
    "variant",
    "starts",
    "mode",
    "start_ring",
    "episodes",
    "flights",
    "accuracy",
    "ci_low",
    "ci_high",
)

#: Columns of :func:`seed_spread`: accuracy across training seeds (sd with ddof=1).
SEED_SPREAD_COLUMNS: Final = (
    "variant",
    "starts",
    "mode",
    "seeds",
    "mean_accuracy",
    "sd_accuracy",
    "min_accuracy",
    "max_accuracy",
)

_EDGE = re.compile(r"^\s*(-?\d+(?:\.\d+)?)\s*[-+]")
_RESULTS_HINT = "Pass the results table written by `avlogs replay` (results.parquet)."


def ring_lower_edge(label: object) -> float:
    """Return the lower edge of a ring label: 0 for ``"0-60"``, 240 for ``"240+"``.

    A label without a number before ``-`` or ``+`` (or a missing one) gives ``inf``, so
    it sorts after every ring.
    """
    if isinstance(label, int | float) and not isinstance(label, bool):
        return float(label) if math.isfinite(label) else math.inf
    m = _EDGE.match(str(label))
    return float(m.group(1)) if m else math.inf


def check_columns(
    table: pd.DataFrame, required: Sequence[str], name: str, hint: str
) -> pd.DataFrame:
    """Return ``table`` if it is a non-empty DataFrame with the ``required`` columns.

    Raises:
        EvalError: Not a DataFrame, no rows, or missing columns (listed, with ``hint``).
    """
    if not isinstance(table, pd.DataFrame):
        raise EvalError(f"{name} must be a pandas DataFrame, got {type(table).__name__}. {hint}")
    missing = [c for c in required if c not in table.columns]
    if missing:
        raise EvalError(
            f"The {name} table lacks the columns {missing}; it has {list(table.columns)}. {hint}"
        )
    if table.empty:
        raise EvalError(f"The {name} table has no rows. {hint}")
    return table


def check_one_threshold(table: pd.DataFrame, name: str) -> None:
    """Raise unless ``table`` holds at most one decision threshold (pooling hides them).

    Raises:
        EvalError: A ``threshold`` column with several values.
    """
    if "threshold" in table.columns:
        values = sorted(pd.unique(table["threshold"].dropna()).tolist())
        if len(values) > 1:
            raise EvalError(
                f"The {name} table mixes the thresholds {values}; pass one threshold's rows"
                f" (e.g. table[table['threshold'] == {values[0]}])."
            )


def _check_labels(table: pd.DataFrame, class_names: Sequence[str]) -> None:
    unknown = sorted(set(table["label"].astype(str)) - {str(c) for c in class_names})
    if unknown:
        raise EvalError(
            f"Results name true classes {unknown} that are not in the class list"
            f" {list(class_names)}; were they made with another model?"
        )


def _first_seen(values: pd.Series) -> dict[Hashable, int]:
    order: dict[Hashable, int] = {}
    for v in values:
        order.setdefault(_key(v), len(order))
    return order


def _key(value: object) -> Hashable:
    # NaN != NaN, so a missing value gets one hashable stand-in.
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    return value if isinstance(value, Hashable) else str(value)


def sort_groups(rows: pd.DataFrame, source: pd.DataFrame) -> pd.DataFrame:
    """Order per-group ``rows`` as ``source`` first shows variant, starts and mode, rings by edge.

    Args:
        rows: One row per group, with the columns of :data:`GROUP_COLUMNS` (and
            ``start_ring`` if it has one).
        source: The table the groups came from.

    Returns:
        ``rows`` sorted, with a fresh index.
    """
    keys: list[tuple[Any, ...]] = []
    orders = {c: _first_seen(source[c]) if c in source else {} for c in GROUP_COLUMNS}
    for _, r in rows.iterrows():
        k: list[Any] = [orders[c].get(_key(r[c]), 0) for c in GROUP_COLUMNS]
        if "start_ring" in rows.columns:
            k += [ring_lower_edge(r["start_ring"]), str(r["start_ring"])]
        keys.append(tuple(k))
    order = sorted(range(len(rows)), key=keys.__getitem__)
    return rows.iloc[order].reset_index(drop=True)


def _group_values(keys: list[str], value: object) -> dict[str, object]:
    values = value if isinstance(value, tuple) else (value,)
    got = dict(zip(keys, values, strict=True))
    return {c: got.get(c) for c in (*GROUP_COLUMNS, "start_ring")}


def accuracy_by_ring(
    results: pd.DataFrame,
    class_names: Sequence[str],
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> pd.DataFrame:
    """Accuracy of each (variant, starts, mode, start ring), with a grid-bootstrap CI.

    Args:
        results: Results rows of one threshold with ``flight``, ``label``, ``correct``,
            ``mode`` and ``start_ring`` (``variant`` and ``starts`` optional).
        class_names: The model's classes; every ``label`` must be one of them.
        n_boot: Bootstrap draws of each interval.
        seed: Seed of the draws.
        level: Coverage.

    Returns:
        One row per group with the columns :data:`RING_COLUMNS`, ordered by variant,
        starts and mode as the table first shows them, then by the ring's lower edge.
        The interval resamples the group's flights within their class; NaN for a group
        with one flight.

    Raises:
        EvalError: Missing columns, no rows, several thresholds, an unknown label, or
            bad bootstrap arguments.
    """
    t = check_columns(
        results, ("flight", "label", "correct", "mode", "start_ring"), "results", _RESULTS_HINT
    )
    check_bootstrap_args(n_boot, level, seed)
    check_one_threshold(t, "results")
    _check_labels(t, class_names)
    keys = [c for c in (*GROUP_COLUMNS, "start_ring") if c in t.columns]
    rows = []
    for value, g in t.groupby(keys, sort=False, dropna=False, observed=True):
        groups = build_clusters(g["flight"].to_numpy(), g["label"].to_numpy())
        correct = g["correct"].to_numpy(dtype=bool).astype(np.float64)
        num, den = groups.sums(correct), groups.sums(np.ones(len(g)))
        low, high = ratio_interval(groups.weights(n_boot=n_boot, seed=seed), num, den, level=level)
        rows.append(
            _group_values(keys, value)
            | {
                "episodes": len(g),
                "flights": len(groups),
                "accuracy": float(correct.mean()),
                "ci_low": low,
                "ci_high": high,
            }
        )
    return sort_groups(pd.DataFrame(rows, columns=list(RING_COLUMNS)), t)


def seed_spread(results: pd.DataFrame, class_names: Sequence[str]) -> pd.DataFrame:
    """Accuracy across training seeds, per (variant, starts, mode).

    Each seed's accuracy is the share of correct episodes of that ``train_seed`` in the
    group; the row gives their number, mean, standard deviation (ddof=1), minimum and
    maximum. Without a ``train_seed`` column, or with one seed, each group has one seed
    and a NaN standard deviation.

    Args:
        results: Results rows of one threshold with ``flight``, ``label``, ``correct``
            and ``mode`` (``train_seed``, ``variant`` and ``starts`` optional).
        class_names: The model's classes; every ``label`` must be one of them.

    Returns:
        One row per group with the columns :data:`SEED_SPREAD_COLUMNS`, ordered as the
        table first shows variant, starts and mode.

    Raises:
        EvalError: Missing columns, no rows, several thresholds or an unknown label.
    """
    t = check_columns(results, ("flight", "label", "correct", "mode"), "results", _RESULTS_HINT)
    check_one_threshold(t, "results")
    _check_labels(t, class_names)
    keys = [c for c in GROUP_COLUMNS if c in t.columns]
    seeds = t["train_seed"] if "train_seed" in t.columns else pd.Series(0, index=t.index)
    correct = t["correct"].astype(bool).astype(np.float64)
    rows = []
    for value, g in correct.groupby([t[k] for k in keys], sort=False, dropna=False):
        per_seed = g.groupby(seeds.loc[g.index], dropna=False).mean().to_numpy()
        rows.append(
            _group_values(keys, value)
            | {
                "seeds": len(per_seed),
                "mean_accuracy": float(per_seed.mean()),
                "sd_accuracy": float(per_seed.std(ddof=1)) if len(per_seed) > 1 else math.nan,
                "min_accuracy": float(per_seed.min()),
                "max_accuracy": float(per_seed.max()),
            }
        )
    return sort_groups(pd.DataFrame(rows, columns=list(SEED_SPREAD_COLUMNS)), t)
