"""Metrics against scikit-learn on seeded inputs, property tests, and every error path."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn import metrics as skm

from avlogs.errors import EvalError
from avlogs.eval import (
    accuracy,
    classification_table,
    confusion_matrix,
    precision_recall,
    row_normalise,
    wilson_interval,
)


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("n_classes", [2, 5])
def test_against_sklearn(seed: int, n_classes: int):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 300))
    y_true = rng.integers(0, n_classes, n)
    y_pred = np.where(rng.random(n) < 0.6, y_true, rng.integers(0, n_classes, n))
    labels = list(range(n_classes))
    cm = confusion_matrix(y_true, y_pred, n_classes)
    np.testing.assert_array_equal(cm, skm.confusion_matrix(y_true, y_pred, labels=labels))
    assert accuracy(cm) == pytest.approx(skm.accuracy_score(y_true, y_pred))
    precision, recall = precision_recall(cm)
    sk_p = skm.precision_score(y_true, y_pred, labels=labels, average=None, zero_division=np.nan)
    sk_r = skm.recall_score(y_true, y_pred, labels=labels, average=None, zero_division=np.nan)
    np.testing.assert_allclose(precision, sk_p, equal_nan=True)
    np.testing.assert_allclose(recall, sk_r, equal_nan=True)
    np.testing.assert_allclose(
        row_normalise(cm),
        skm.confusion_matrix(y_true, y_pred, labels=labels, normalize="true"),
        equal_nan=True,
    )


@settings(max_examples=60, deadline=None)
@given(
    st.integers(1, 6).flatmap(
        lambda c: st.tuples(
            st.just(c),
            st.lists(st.tuples(st.integers(0, c - 1), st.integers(0, c - 1)), max_size=80),
        )
    )
)
def test_properties(case: tuple[int, list[tuple[int, int]]]):
    c, pairs = case
    y_true = np.array([t for t, _ in pairs], dtype=np.int64)
    y_pred = np.array([p for _, p in pairs], dtype=np.int64)
    cm = confusion_matrix(y_true, y_pred, c)
    n = len(pairs)
    assert cm.shape == (c, c) and cm.sum() == n
    np.testing.assert_array_equal(cm.sum(axis=1), np.bincount(y_true, minlength=c))
    if n:
        assert accuracy(cm) == pytest.approx(np.trace(cm) / n)
        assert accuracy(cm) == pytest.approx(float(np.mean(y_true == y_pred)))
        low, high = wilson_interval(int(np.trace(cm)), n)
        assert 0.0 <= low <= accuracy(cm) <= high <= 1.0
    else:
        assert math.isnan(accuracy(cm))
    norm = row_normalise(cm)
    present = cm.sum(axis=1) > 0
    np.testing.assert_allclose(norm[present].sum(axis=1), 1.0)
    assert np.isnan(norm[~present]).all()
    _, recall = precision_recall(cm)
    np.testing.assert_allclose(np.diag(norm)[present], recall[present])


@pytest.mark.parametrize(("k", "n"), [(84, 100), (1, 7), (2996, 3000), (50, 51)])
def test_wilson_bounds_solve_the_score_equation(k: int, n: int):
    # Wilson's bounds are the roots p of (k/n - p)^2 = z^2 p (1 - p) / n.
    z = 1.959963984540054
    for p in wilson_interval(k, n):
        assert (k / n - p) ** 2 == pytest.approx(z * z * p * (1 - p) / n, rel=1e-9, abs=1e-15)
    low, high = wilson_interval(84, 100)
    assert low == pytest.approx(0.7558, abs=1e-4) and high == pytest.approx(0.8991, abs=1e-4)


def test_wilson_edges():
    assert wilson_interval(0, 10)[0] == 0.0 and wilson_interval(10, 10)[1] == 1.0
    assert all(math.isnan(v) for v in wilson_interval(0, 0))


def test_classification_table():
    cm = confusion_matrix([0, 0, 1, 1, 2], [0, 1, 1, 1, 1], 3)
    table = classification_table(cm, ["pen", "box", "mug"])
    assert list(table.index) == ["pen", "box", "mug"]
    assert table.loc["box", "support"] == 2 and table.loc["box", "predicted"] == 4
    assert table.loc["pen", "precision"] == 1.0 and table.loc["pen", "recall"] == 0.5
    assert math.isnan(table.loc["mug", "precision"])
    assert table.loc["box", "f1"] == pytest.approx(2 * 0.5 * 1.0 / 1.5)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: confusion_matrix([0], [0], 0), "n_classes must be a positive int, got 0"),
        (lambda: confusion_matrix([0], [0], True), "n_classes must be a positive int"),
        (lambda: confusion_matrix([[0]], [0], 2), r"y_true must be a 1-D array.*\(1, 1\)"),
        (lambda: confusion_matrix([0.5], [0], 2), "y_true must hold integer class indices"),
        (
            lambda: confusion_matrix([0, 3], [0, 1], 2),
            r"y_true has class indices outside \[0, 2\): e.g. 3",
        ),
        (lambda: confusion_matrix([0], [-1], 2), "y_pred has class indices outside"),
        (lambda: confusion_matrix([0, 1], [0], 2), "same length, got 2 and 1"),
        (lambda: accuracy(np.ones((2, 3), int)), r"must be square.*\(2, 3\)"),
        (lambda: accuracy(np.full((2, 2), 0.5)), "non-negative integer counts, got dtype float64"),
        (lambda: precision_recall(-np.ones((2, 2), int)), "with minimum -1"),
        (lambda: row_normalise(np.zeros(3, int)), "must be square"),
        (lambda: wilson_interval(5, 3), "0 <= successes <= n, got successes=5, n=3"),
        (lambda: wilson_interval(1, 3, z=0.0), "z must be > 0"),
        (lambda: wilson_interval(True, 3), "must be ints"),
        (lambda: classification_table(np.eye(2, dtype=int), ["a"]), "1 names but the matrix has 2"),
    ],
)
def test_errors(call, match: str):
    with pytest.raises(EvalError, match=match):
        call()
