"""Episode metrics: checked against scikit-learn and a naive reference, plus properties."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn.metrics import confusion_matrix as sk_confusion

from avlogs.errors import EvalError
from avlogs.eval.episodes import (
    SUMMARY_COLUMNS,
    SWEEP_COLUMNS,
    cluster_bootstrap,
    paired_difference,
    results_confusion,
    summarise,
    summary_row,
    threshold_sweep,
)

CLASSES = ("pen", "box", "circle", "rectangle", "mug")


def random_table(seed: int, flights: int = 6, per: int = 20) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    for f in range(flights):
        label = CLASSES[f % 5]
        for e in range(per):
            pred = label if rng.random() < 0.6 else CLASSES[int(rng.integers(5))]
            rows.append(
                {
                    "flight": f"g{f:02d}",
                    "label": label,
                    "predicted": pred,
                    "correct": pred == label,
                    "decided": bool(rng.random() < 0.5),
                    "moves": int(rng.integers(0, 6)),
                    "path_px": float(rng.random() * 100),
                    "on_recorded": bool(rng.random() < 0.9),
                    "end_reason": "threshold",
                    "mode": "active",
                    "episode": e,
                }
            )
    return pd.DataFrame(rows)


@pytest.mark.parametrize("seed", range(5))
def test_confusion_matches_sklearn(seed):
    t = random_table(seed)
    ours = results_confusion(t, CLASSES)
    ref = sk_confusion(t["label"], t["predicted"], labels=list(CLASSES))
    assert (ours == ref).all()


def naive_bootstrap(t: pd.DataFrame, n_boot: int, seed: int) -> tuple[float, float]:
    # Stratified by class: per class (sorted), all draws' picks of its flights at once.
    rng = np.random.default_rng(seed)
    samples: list[list[pd.DataFrame]] = [[] for _ in range(n_boot)]
    for label in sorted(t["label"].unique()):
        flights = sorted(t.loc[t["label"] == label, "flight"].unique())
        pick = rng.integers(0, len(flights), size=(n_boot, len(flights)))
        for b in range(n_boot):
            samples[b] += [t[t["flight"] == flights[i]] for i in pick[b]]
    stats = [pd.concat(parts)["correct"].mean() for parts in samples]
    return float(np.quantile(stats, 0.025)), float(np.quantile(stats, 0.975))


@pytest.mark.parametrize("seed", range(3))
def test_cluster_bootstrap_matches_naive_reference(seed):
    t = random_table(seed, flights=12)
    ref = naive_bootstrap(t, 200, seed)
    ours = cluster_bootstrap(t, lambda x: float(x["correct"].mean()), n_boot=200, seed=seed)
    assert ours == pytest.approx(ref)
    assert cluster_bootstrap(t, n_boot=200, seed=seed) == pytest.approx(ref)


def test_bootstrap_is_wider_than_episode_wilson_when_grids_differ():
    # Three grids all right, three all wrong: the episodes are 50 % correct, but the
    # grid-to-grid spread is huge, and the interval must show it. (One class, so the
    # stratified bootstrap resamples all six grids together.)
    from avlogs.eval.metrics import wilson_interval

    t = random_table(0, flights=6, per=50).assign(label="mug")
    t["correct"] = t["flight"].isin(["g00", "g01", "g02"])
    lo, hi = cluster_bootstrap(t, n_boot=500)
    wlo, whi = wilson_interval(int(t["correct"].sum()), len(t))
    assert hi - lo > 3 * (whi - wlo)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000), st.integers(1, 8))
def test_summary_properties(seed, flights):
    t = random_table(seed, flights=flights, per=7)
    s = summarise(t, CLASSES, n_boot=100)
    assert s.episodes == len(t) and s.flights == flights
    assert s.accuracy == pytest.approx(t["correct"].mean())
    assert 0 <= s.decided_share <= 1 and 0 <= s.fidelity <= 1
    # One grid per class says nothing about grid-to-grid variation: undefined.
    strata = t.groupby("flight")["label"].agg(lambda v: sorted(v.mode())[0])
    if strata.value_counts().max() < 2:
        assert np.isnan(s.accuracy_ci).all()
    else:
        assert s.accuracy_ci[0] <= s.accuracy_ci[1]
    assert results_confusion(t, CLASSES).sum() == len(t)


def test_paired_difference_with_itself_is_zero():
    t = random_table(3)
    d, (lo, hi) = paired_difference(t, t, n_boot=200)
    assert d == 0 and lo == 0 and hi == 0


def test_paired_difference_sign():
    a = random_table(4)
    b = a.copy()
    b["correct"] = False
    d, (lo, _) = paired_difference(a, b, n_boot=200)
    assert d == pytest.approx(a["correct"].mean()) and lo > 0


def test_sweep_rows_sorted():
    tables = {0.9: random_table(1), 0.5: random_table(2)}
    sw = threshold_sweep(tables, CLASSES, n_boot=50)
    assert sw["threshold"].tolist() == [0.5, 0.9]
    assert list(sw.columns) == list(SWEEP_COLUMNS)
    row = sw.iloc[0].to_dict()
    flat = summary_row(summarise(tables[0.5], CLASSES, n_boot=50))
    assert {c: row[c] for c in SWEEP_COLUMNS[1:]} == {c: flat[c] for c in SWEEP_COLUMNS[1:]}


def test_summary_row_is_the_summary_flat():
    s = summarise(random_table(5), CLASSES, n_boot=50)
    row = summary_row(s)
    assert list(row) == list(SUMMARY_COLUMNS)
    assert (row["ci_low"], row["ci_high"]) == s.accuracy_ci
    assert row["episodes"] == s.episodes and row["decided_share"] == s.decided_share


def test_errors():
    t = random_table(0)
    with pytest.raises(EvalError, match=r"lacks the columns \['moves'\]"):
        summarise(t.drop(columns=["moves"]), CLASSES)
    with pytest.raises(EvalError, match=r"has no episodes"):
        summarise(t.iloc[:0], CLASSES)
    with pytest.raises(
        EvalError, match=r"classes \['circle', 'mug', 'rectangle'\] that are not in the class list"
    ):
        results_confusion(t[t["label"] == "mug"], ("pen", "box"))
    with pytest.raises(EvalError, match=r"cover different flights"):
        paired_difference(t, t[t["flight"] != "g00"])
    with pytest.raises(EvalError, match=r"No replays to sweep"):
        threshold_sweep({}, CLASSES)
