"""Classification metrics as staged pure functions: check arguments → check data → compute.

Every function takes plain integer class indices (or a confusion matrix built from them)
and returns numpy values; nothing here knows about models, files or modes, so the
offline, passive and active evaluations share it. Matrix orientation everywhere: **rows
are true classes, columns predicted** (``cm[i, j]`` counts samples of class ``i``
predicted as ``j``), as in scikit-learn.

Example:
    >>> import numpy as np
    >>> cm = confusion_matrix(np.array([0, 0, 1, 2]), np.array([0, 1, 1, 2]), 3)
    >>> cm.tolist()
    [[1, 1, 0], [0, 1, 0], [0, 0, 1]]
    >>> float(accuracy(cm))
    0.75
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from avlogs.errors import EvalError

__all__ = [
    "accuracy",
    "classification_table",
    "confusion_matrix",
    "precision_recall",
    "row_normalise",
    "wilson_interval",
]


def _check_n_classes(n_classes: object) -> int:
    if isinstance(n_classes, bool) or not isinstance(n_classes, int | np.integer) or n_classes < 1:
        raise EvalError(f"n_classes must be a positive int, got {n_classes!r}.")
    return int(n_classes)


def _check_labels(values: ArrayLike, name: str, n_classes: int) -> NDArray[np.int64]:
    arr = np.asarray(values)
    if arr.ndim != 1:
        raise EvalError(f"{name} must be a 1-D array of class indices, got shape {arr.shape}.")
    if arr.size and not np.issubdtype(arr.dtype, np.integer):
        raise EvalError(
            f"{name} must hold integer class indices, got dtype {arr.dtype}; map class "
            "names to indices first."
        )
    out = arr.astype(np.int64, copy=False)
    if out.size and (out.min() < 0 or out.max() >= n_classes):
        bad = out[(out < 0) | (out >= n_classes)]
        raise EvalError(
            f"{name} has class indices outside [0, {n_classes}): e.g. {int(bad[0])}; pass "
            "the right n_classes or fix the labels."
        )
    return out


def _check_matrix(cm: ArrayLike) -> NDArray[np.int64]:
    arr = np.asarray(cm)
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1] or arr.shape[0] < 1:
        raise EvalError(
            f"A confusion matrix must be square (n_classes, n_classes), got shape {arr.shape}."
        )
    if not np.issubdtype(arr.dtype, np.integer) or (arr.size and arr.min() < 0):
        raise EvalError(
            f"A confusion matrix must hold non-negative integer counts, got dtype {arr.dtype}"
            + (f" with minimum {arr.min()}" if arr.size else "")
            + "; build it with confusion_matrix()."
        )
    return arr.astype(np.int64, copy=False)


def confusion_matrix(y_true: ArrayLike, y_pred: ArrayLike, n_classes: int) -> NDArray[np.int64]:
    """Count predictions per (true, predicted) class pair.

    Args:
        y_true: True class indices, shape (N,), integers in [0, n_classes).
        y_pred: Predicted class indices, shape (N,), integers in [0, n_classes).
        n_classes: Number of classes C.

    Returns:
        int64 counts (C, C); rows are true classes, columns predicted. Sums to N.

    Raises:
        EvalError: If ``n_classes`` is not a positive int, the arrays are not 1-D
            integer arrays of equal length, or an index is out of range.
    """
    n = _check_n_classes(n_classes)
    t = _check_labels(y_true, "y_true", n)
    p = _check_labels(y_pred, "y_pred", n)
    if t.shape != p.shape:
        raise EvalError(f"y_true and y_pred must have the same length, got {t.size} and {p.size}.")
    flat = np.bincount(t * n + p, minlength=n * n)
    return flat.reshape(n, n).astype(np.int64)


def accuracy(cm: ArrayLike) -> float:
    """Return the share of correct predictions, ``trace(cm) / cm.sum()``.

    Args:
        cm: Confusion matrix (C, C) of counts.

    Returns:
        Accuracy in [0, 1]; NaN for an empty matrix (no samples).

    Raises:
        EvalError: If ``cm`` is not a square matrix of non-negative integer counts.
    """
    m = _check_matrix(cm)
    total = int(m.sum())
    return float(np.trace(m)) / total if total else math.nan


def precision_recall(cm: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return per-class precision and recall.

    Precision of class j is ``cm[j, j] / cm[:, j].sum()`` (column: predicted as j);
    recall of class i is ``cm[i, i] / cm[i, :].sum()`` (row: truly i). A class never
    predicted has NaN precision; a class absent from the data has NaN recall (where
    scikit-learn would warn and report 0).

    Args:
        cm: Confusion matrix (C, C), rows true, columns predicted.

    Returns:
        (precision, recall), each float64 (C,).

    Raises:
        EvalError: If ``cm`` is not a square matrix of non-negative integer counts.
    """
    m = _check_matrix(cm).astype(np.float64)
    diag = np.diag(m)
    with np.errstate(invalid="ignore", divide="ignore"):
        precision = np.where(m.sum(axis=0) > 0, diag / m.sum(axis=0), np.nan)
        recall = np.where(m.sum(axis=1) > 0, diag / m.sum(axis=1), np.nan)
    return precision, recall


def row_normalise(cm: ArrayLike) -> NDArray[np.float64]:
    """Divide each row by its sum (rows of absent classes become all NaN).

    Args:
        cm: Confusion matrix (C, C), rows true, columns predicted.

    Returns:
        float64 (C, C); each row of a present class sums to 1 and its diagonal is the
        class's recall.

    Raises:
        EvalError: If ``cm`` is not a square matrix of non-negative integer counts.
    """
    m = _check_matrix(cm).astype(np.float64)
    sums = m.sum(axis=1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(sums > 0, m / sums, np.nan)


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Return the Wilson score interval of a binomial proportion (default 95 %).

    Assumes independent trials; for episodes that share a grid scan, resample grids
    instead (DESIGN §8).

    Args:
        successes: Number of successes k, 0 <= k <= n.
        n: Number of trials.
        z: Standard-normal quantile (1.96 for 95 %).

    Returns:
        (low, high) within [0, 1]; (NaN, NaN) when ``n == 0``.

    Raises:
        EvalError: If the counts are negative, ``successes > n`` or ``z <= 0``.
    """
    if isinstance(successes, bool) or isinstance(n, bool):
        raise EvalError(f"successes and n must be ints, got {successes!r}, {n!r}.")
    if n < 0 or successes < 0 or successes > n:
        raise EvalError(f"Need 0 <= successes <= n, got successes={successes}, n={n}.")
    if not z > 0:
        raise EvalError(f"z must be > 0 (1.96 for a 95 % interval), got {z!r}.")
    if n == 0:
        return (math.nan, math.nan)
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    # The bounds are exactly 0 at k = 0 and 1 at k = n; rounding would leave ~1e-17.
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == n else min(1.0, centre + half)
    return (low, high)


def classification_table(cm: ArrayLike, class_names: Sequence[str]) -> pd.DataFrame:
    """Return the per-class results table of a confusion matrix.

    Args:
        cm: Confusion matrix (C, C), rows true, columns predicted.
        class_names: C class names, in index order.

    Returns:
        DataFrame indexed by class name with columns ``support`` (true count),
        ``predicted`` (predicted count), ``correct``, ``precision``, ``recall``, ``f1``.

    Raises:
        EvalError: If ``cm`` is malformed or ``class_names`` does not have C names.
    """
    m = _check_matrix(cm)
    names = list(class_names)
    if len(names) != m.shape[0]:
        raise EvalError(
            f"class_names has {len(names)} names but the matrix has {m.shape[0]} classes."
        )
    precision, recall = precision_recall(m)
    with np.errstate(invalid="ignore", divide="ignore"):
        f1 = 2 * precision * recall / (precision + recall)
    data: dict[str, Any] = {
        "support": m.sum(axis=1),
        "predicted": m.sum(axis=0),
        "correct": np.diag(m),
        "precision": precision,
        "recall": recall,
        "f1": f1,
    }
    table = pd.DataFrame(data, index=pd.Index(names, name="class"))
    return table
