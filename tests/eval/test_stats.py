"""The stratified cluster bootstrap: against scipy, against a loop reference, its rules."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats as sps

from avlogs.errors import EvalError
from avlogs.eval.episodes import cluster_bootstrap, paired_difference, summarise, threshold_sweep
from avlogs.eval.stats import (
    bootstrap_ratio,
    bootstrap_weights,
    build_clusters,
    difference_interval,
    percentile_interval,
    ratio_draws,
    ratio_interval,
)
from avlogs.io.jsonutil import dumps_strict

CLASSES = ("pen", "box", "circle", "rectangle", "mug")


def episodes(seed: int, per_class: tuple[int, ...] = (4, 3, 1, 5, 2)) -> pd.DataFrame:
    """Flights of unequal size and skill, ``per_class[i]`` flights of class i."""
    rng = np.random.default_rng(seed)
    rows = []
    for c, n_flights in enumerate(per_class):
        for f in range(n_flights):
            skill = rng.uniform(0.2, 0.95)
            for e in range(int(rng.integers(3, 15))):
                ok = bool(rng.random() < skill)
                rows.append(
                    {
                        "flight": f"{CLASSES[c]}-{f:02d}",
                        "label": CLASSES[c],
                        "predicted": CLASSES[c] if ok else CLASSES[(c + 1) % 5],
                        "correct": ok,
                        "decided": True,
                        "moves": int(rng.integers(0, 5)),
                        "mode": "active",
                        "episode": e,
                    }
                )
    # Shuffled, so no result can lean on the row order.
    return pd.DataFrame(rows).sample(frac=1.0, random_state=seed).reset_index(drop=True)


def loop_reference(
    table: pd.DataFrame, n_boot: int, seed: int, level: float = 0.95
) -> tuple[float, float]:
    """The documented rule, written out: per stratum (sorted), all draws' picks at once;
    then per draw, the picked flights' episodes pooled and their accuracy taken."""
    rng = np.random.default_rng(seed)
    labels = table.groupby("flight")["label"].first()
    picked: list[list[str]] = [[] for _ in range(n_boot)]
    for label in sorted(labels.unique()):
        members = sorted(labels.index[labels == label])
        pos = rng.integers(0, len(members), size=(n_boot, len(members)))
        for b in range(n_boot):
            picked[b] += [members[i] for i in pos[b]]
    by_flight = {f: g["correct"].to_numpy(dtype=bool) for f, g in table.groupby("flight")}
    stats = [np.concatenate([by_flight[f] for f in p]).mean() for p in picked]
    alpha = (1 - level) / 2
    return float(np.quantile(stats, alpha)), float(np.quantile(stats, 1 - alpha))


@pytest.mark.parametrize("seed", range(3))
def test_stratified_interval_matches_a_loop_reference(seed: int):
    t = episodes(seed)
    ref = loop_reference(t, 300, seed)
    assert cluster_bootstrap(t, n_boot=300, seed=seed) == pytest.approx(ref, abs=1e-12)
    slow = cluster_bootstrap(t, lambda x: float(x["correct"].mean()), n_boot=300, seed=seed)
    assert slow == pytest.approx(ref, abs=1e-12)
    direct = bootstrap_ratio(t["flight"], t["label"], t["correct"], n_boot=300, seed=seed)
    assert direct == pytest.approx(ref, abs=1e-12)


@pytest.mark.parametrize("seed", range(2))
def test_single_stratum_matches_scipy_bootstrap(seed: int):
    # scipy resamples observations; with one (correct, count) pair per flight and
    # paired=True, its observations are the flights, as ours are.
    rng = np.random.default_rng(100 + seed)
    count = rng.integers(5, 40, 30).astype(float)
    correct = rng.binomial(count.astype(int), rng.uniform(0.3, 0.9, 30)).astype(float)
    n = 20_000

    def ratio(c: np.ndarray, k: np.ndarray, axis: int = -1) -> np.ndarray:
        return c.sum(axis=axis) / k.sum(axis=axis)

    ref = sps.bootstrap(
        (correct, count),
        ratio,
        paired=True,
        vectorized=True,
        method="percentile",
        n_resamples=n,
        confidence_level=0.95,
        rng=np.random.default_rng(seed),
    ).confidence_interval
    ids = [f"g{i:02d}" for i in range(30)]
    low, high = ratio_interval(bootstrap_weights(ids, n_boot=n, seed=seed), correct, count)
    # Monte Carlo error of a 2.5 % quantile at 20 000 draws is ~0.001 here.
    assert low == pytest.approx(ref.low, abs=0.006)
    assert high == pytest.approx(ref.high, abs=0.006)
    assert low < correct.sum() / count.sum() < high


def test_weights_keep_every_stratum_size():
    ids = ["a", "b", "c", "d", "e", "f"]
    strata = ["x", "x", "y", "y", "y", "z"]
    w = bootstrap_weights(ids, strata, n_boot=500, seed=3)
    assert w.shape == (500, 6) and w.dtype == np.int64 and (w >= 0).all()
    assert (w[:, :2].sum(axis=1) == 2).all() and (w[:, 2:5].sum(axis=1) == 3).all()
    assert (w[:, 5] == 1).all()  # a stratum of one flight takes it every time
    assert w[:, :5].std(axis=0).min() > 0


def test_weights_are_deterministic_and_order_free():
    ids = np.array(["g3", "g1", "g2", "g0", "g4"], dtype=object)
    strata = np.array(["mug", "pen", "mug", "pen", "mug"], dtype=object)
    w = bootstrap_weights(ids, strata, n_boot=200, seed=7)
    np.testing.assert_array_equal(w, bootstrap_weights(ids, strata, n_boot=200, seed=7))
    perm = np.array([4, 2, 0, 3, 1])
    np.testing.assert_array_equal(
        bootstrap_weights(ids[perm], strata[perm], n_boot=200, seed=7), w[:, perm]
    )
    assert not np.array_equal(w, bootstrap_weights(ids, strata, n_boot=200, seed=8))


def test_intervals_do_not_depend_on_row_order():
    t = episodes(4)
    shuffled = t.sample(frac=1.0, random_state=99)
    assert cluster_bootstrap(t, n_boot=400) == cluster_bootstrap(shuffled, n_boot=400)


def test_sweep_row_repeats_the_main_table_interval_exactly():
    main, other = episodes(5), episodes(6)
    s = summarise(main, CLASSES, n_boot=700, seed=2)
    sweep = threshold_sweep({0.9: main.sample(frac=1.0), 0.5: other}, CLASSES, n_boot=700, seed=2)
    row = sweep[sweep["threshold"] == 0.9].iloc[0]
    assert (row["ci_low"], row["ci_high"]) == s.accuracy_ci
    assert math.isfinite(s.accuracy_ci[0]) and s.accuracy_ci[0] < s.accuracy_ci[1]


def test_one_flight_is_undefined_and_null_in_json():
    t = episodes(0)
    one = t[t["flight"] == t["flight"].iloc[0]]
    assert all(math.isnan(v) for v in cluster_bootstrap(one, n_boot=50))
    assert all(math.isnan(v) for v in cluster_bootstrap(one, lambda x: 0.5, n_boot=50))
    s = summarise(one, CLASSES, n_boot=50)
    assert all(math.isnan(v) for v in s.accuracy_ci)
    d, ci = paired_difference(one, one, n_boot=50)
    assert d == 0 and all(math.isnan(v) for v in ci)
    out = json.loads(dumps_strict({"accuracy_ci95": list(s.accuracy_ci)}))
    assert out == {"accuracy_ci95": [None, None]}
    assert all(math.isnan(v) for v in bootstrap_ratio(["g"] * 3, None, [1, 0, 1]))


#: Statistics an interval is asked of: the default (accuracy, vectorised) and custom ones.
STATISTICS = {
    "default": None,
    "accuracy": lambda x: float(x["correct"].mean()),
    "mean moves": lambda x: float(x["moves"].mean()),
    "constant": lambda x: 0.5,
}


@pytest.mark.parametrize("statistic", list(STATISTICS), ids=list(STATISTICS))
@pytest.mark.parametrize("per_class", [(1,), (1, 1), (1, 1, 1, 1, 1)])
def test_no_interval_without_a_class_of_two_flights(statistic: str, per_class: tuple[int, ...]):
    # One flight per class: every draw is the data itself, whatever the statistic.
    t = episodes(3, per_class)
    assert t["flight"].nunique() == len(per_class)
    ci = cluster_bootstrap(t, STATISTICS[statistic], n_boot=60, seed=1)
    assert all(math.isnan(v) for v in ci), ci
    out = json.loads(dumps_strict({"ci": list(ci)}))
    assert out == {"ci": [None, None]}


@pytest.mark.parametrize("statistic", ["default", "accuracy", "mean moves"])
def test_an_interval_once_one_class_has_two_flights(statistic: str):
    t = episodes(3, (2, 1))
    low, high = cluster_bootstrap(t, STATISTICS[statistic], n_boot=200, seed=1)
    assert math.isfinite(low) and math.isfinite(high) and low <= high


def test_paired_difference_uses_one_set_of_draws():
    a = episodes(7)
    b = a.assign(correct=~a["correct"].astype(bool))
    d, (low, high) = paired_difference(a, b, n_boot=400, seed=1)
    # acc(b) = 1 - acc(a) in every draw, so the difference is 2 acc(a) - 1 draw by draw.
    lo_a, hi_a = cluster_bootstrap(a, n_boot=400, seed=1)
    assert d == pytest.approx(2 * a["correct"].mean() - 1)
    assert (low, high) == pytest.approx((2 * lo_a - 1, 2 * hi_a - 1), abs=1e-12)
    w = bootstrap_weights(["x", "y", "z"], n_boot=50)
    same = difference_interval(w, ([1, 2, 3], [4, 4, 4]), ([1, 2, 3], [4, 4, 4]))
    assert same == (0.0, 0.0)


def test_clusters_take_their_most_frequent_stratum():
    g = build_clusters(["f2", "f1", "f1", "f1", "f2"], ["mug", "pen", "box", "pen", "box"])
    assert g.ids.tolist() == ["f1", "f2"]
    assert g.strata.tolist() == ["pen", "box"]  # f2: one each, ties to the first sorted
    assert g.sums([1, 2, 3, 4, 5]).tolist() == [9.0, 6.0]


def test_zero_denominator_draws_are_left_out():
    w = np.array([[2, 0], [1, 1], [0, 2]])
    draws = ratio_draws(w, [0.0, 1.0], [0.0, 2.0])
    assert math.isnan(draws[0]) and draws[1] == 0.5 and draws[2] == 0.5
    assert percentile_interval(draws, n_clusters=2) == (0.5, 0.5)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.integers(1, 12), st.integers(1, 4))
def test_interval_properties(seed: int, flights: int, classes: int):
    rng = np.random.default_rng(seed)
    ids = [f"g{i}" for i in range(flights)]
    strata = [f"c{i % classes}" for i in range(flights)]
    den = rng.integers(1, 10, flights).astype(float)
    num = rng.binomial(den.astype(int), 0.6).astype(float)
    w = bootstrap_weights(ids, strata, n_boot=200, seed=seed)
    low, high = ratio_interval(w, num, den)
    if flights <= classes:  # one flight per class at most: nothing is resampled
        assert math.isnan(low) and math.isnan(high)
    else:
        # A pooled ratio of any resample lies between the flights' own ratios.
        assert (num / den).min() - 1e-12 <= low <= high <= (num / den).max() + 1e-12


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: bootstrap_weights(["a", "b", "a"]), r"distinct, but \['a'\] repeat"),
        (lambda: bootstrap_weights(["a", "b"], ["x"]), "Got 1 strata for 2 clusters"),
        (lambda: bootstrap_weights(["a"], n_boot=0), "n_boot must be an integer >= 1, got 0"),
        (lambda: bootstrap_weights(["a"], seed=-1), "seed must be an integer >= 0, got -1"),
        (lambda: bootstrap_ratio(["a"], None, [1], level=1.5), r"level must be .* got 1.5"),
        (lambda: bootstrap_ratio([], None, []), "No rows to cluster"),
        (lambda: build_clusters(["a", None]), "1 rows have no cluster"),
        (lambda: build_clusters(["a", "b"], ["x"]), "Got 1 strata for 2 rows"),
        (lambda: build_clusters(["a", "b"]).sums([1.0]), "Got 1 values for 2 rows"),
        (
            lambda: ratio_draws(np.ones((3, 2), np.int64), [1.0], [1.0]),
            "Weights cover 2 clusters",
        ),
    ],
)
def test_errors(call, message):
    with pytest.raises(EvalError, match=message):
        call()


def test_one_cluster_per_stratum_gives_no_interval():
    """One flight per class: every stratified draw is the data itself, so there is no
    variation to resample and the interval is undefined, not zero-width."""
    from avlogs.eval.stats import bootstrap_ratio

    clusters = ["a"] * 10 + ["b"] * 10
    strata = ["x"] * 10 + ["y"] * 10
    values = np.r_[np.ones(6), np.zeros(4), np.ones(6), np.zeros(4)]
    low, high = bootstrap_ratio(clusters, strata, values, n_boot=200)
    assert np.isnan(low) and np.isnan(high)
    # With a second flight in one class the draws vary again.
    low, high = bootstrap_ratio([*clusters, "c", "c"], [*strata, "x", "x"], [*values, 0, 0])
    assert low < high
