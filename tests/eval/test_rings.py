"""Accuracy by start ring and the spread across training seeds, checked by hand."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from avlogs.errors import EvalError
from avlogs.eval.rings import (
    RING_COLUMNS,
    SEED_SPREAD_COLUMNS,
    accuracy_by_ring,
    ring_lower_edge,
    seed_spread,
)
from avlogs.eval.stats import bootstrap_ratio

CLASSES = ("pen", "mug")
RINGS = ("0-60", "60-120", "120-180", "180-240", "240+")


def results(seed: int = 0, flights: int = 6, per: int = 20) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = [
        {
            "flight": f"g{f}",
            "label": CLASSES[f % 2],
            "correct": bool(rng.random() < 0.6),
            "mode": ("passive", "active")[e % 2],
            "start_ring": RINGS[int(rng.integers(5))],
            "threshold": 0.9,
            "episode": e,
        }
        for f in range(flights)
        for e in range(per)
    ]
    return pd.DataFrame(rows)


@pytest.mark.parametrize(
    ("label", "edge"),
    [("0-60", 0.0), ("60-120", 60.0), ("120-180", 120.0), ("240+", 240.0), ("x", math.inf)],
)
def test_ring_lower_edge(label: str, edge: float):
    assert ring_lower_edge(label) == edge


def test_rings_follow_ring_order_not_the_alphabet():
    t = results()
    out = accuracy_by_ring(t, CLASSES, n_boot=100)
    assert list(out.columns) == list(RING_COLUMNS)
    assert out["mode"].tolist() == ["passive"] * 5 + ["active"] * 5  # as the table has them
    assert out["start_ring"].tolist() == list(RINGS) * 2  # "120-180" < "60-120" as text
    assert out["variant"].isna().all() and out["starts"].isna().all()
    assert out["episodes"].sum() == len(t)


def test_ring_numbers_by_hand():
    t = pd.DataFrame(
        {
            "flight": ["a", "a", "b", "b", "a", "c"],
            "label": ["pen", "pen", "mug", "mug", "pen", "mug"],
            "correct": [True, False, True, True, False, True],
            "mode": ["active"] * 6,
            "start_ring": ["60-120", "0-60", "0-60", "60-120", "0-60", "240+"],
        }
    )
    out = accuracy_by_ring(t, CLASSES, n_boot=300, seed=4).set_index("start_ring")
    assert out.index.tolist() == ["0-60", "60-120", "240+"]
    assert out.loc["0-60", "episodes"] == 3 and out.loc["0-60", "flights"] == 2
    assert out.loc["0-60", "accuracy"] == pytest.approx(1 / 3)
    assert out.loc["60-120", "accuracy"] == 1.0
    # The interval is the stratified grid bootstrap of the group's episodes.
    g = t[t["start_ring"] == "0-60"]
    ci = bootstrap_ratio(g["flight"], g["label"], g["correct"], n_boot=300, seed=4)
    np.testing.assert_equal((out.loc["0-60", "ci_low"], out.loc["0-60", "ci_high"]), ci)
    # Flights a and b are the only ones of their classes: every draw takes both, so
    # nothing is resampled and the interval is undefined (null), not zero-width.
    assert np.isnan(ci).all()
    assert math.isnan(out.loc["240+", "ci_low"]) and math.isnan(out.loc["240+", "ci_high"])


def test_variants_and_starts_are_groups_when_present():
    t = pd.concat(
        [
            results(1).assign(variant="paper", starts="near"),
            results(2).assign(variant="paper", starts="all"),
            results(3).assign(variant="wide", starts="near"),
        ]
    )
    out = accuracy_by_ring(t, CLASSES, n_boot=50)
    assert len(out) == 3 * 2 * 5
    keys = list(dict.fromkeys(zip(out["variant"], out["starts"], strict=True)))
    assert keys == [("paper", "near"), ("paper", "all"), ("wide", "near")]


def test_seed_spread_by_hand():
    # Seed 0: 1 of 2 right, seed 1: 3 of 4, seed 2: 2 of 2 → 0.5, 0.75, 1.0.
    correct = [True, False, True, True, True, False, True, True]
    t = pd.DataFrame(
        {
            "flight": ["a", "b"] * 4,
            "label": ["pen", "mug"] * 4,
            "correct": correct,
            "mode": ["active"] * 8,
            "train_seed": [0, 0, 1, 1, 1, 1, 2, 2],
        }
    )
    (row,) = seed_spread(t, CLASSES).to_dict("records")
    assert list(row) == list(SEED_SPREAD_COLUMNS)
    assert row["seeds"] == 3 and row["mean_accuracy"] == pytest.approx(0.75)
    assert row["sd_accuracy"] == pytest.approx(0.25)  # ddof=1
    assert row["min_accuracy"] == 0.5 and row["max_accuracy"] == 1.0
    (one,) = seed_spread(t.drop(columns="train_seed"), CLASSES).to_dict("records")
    assert one["seeds"] == 1 and math.isnan(one["sd_accuracy"])
    assert one["mean_accuracy"] == one["min_accuracy"] == pytest.approx(6 / 8)


def test_seed_spread_per_mode():
    t = results(5).assign(train_seed=lambda d: d["episode"] % 4)
    out = seed_spread(t, CLASSES)
    assert out["mode"].tolist() == ["passive", "active"] and (out["seeds"] == 2).all()
    passive = t[t["mode"] == "passive"].groupby("train_seed")["correct"].mean()
    assert out.loc[0, "sd_accuracy"] == pytest.approx(passive.std(ddof=1))


def test_errors():
    t = results()
    with pytest.raises(EvalError, match=r"lacks the columns \['start_ring'\]"):
        accuracy_by_ring(t.drop(columns="start_ring"), CLASSES)
    with pytest.raises(EvalError, match=r"has no rows"):
        accuracy_by_ring(t.iloc[:0], CLASSES)
    with pytest.raises(EvalError, match=r"mixes the thresholds \[0.5, 0.9\]"):
        seed_spread(pd.concat([t, t.assign(threshold=0.5)]), CLASSES)
    with pytest.raises(EvalError, match=r"true classes \['pen'\] that are not in the class"):
        accuracy_by_ring(t, ("mug", "box"))
    with pytest.raises(EvalError, match=r"n_boot must be an integer >= 1"):
        accuracy_by_ring(t, CLASSES, n_boot=0)
    with pytest.raises(EvalError, match=r"must be a pandas DataFrame"):
        seed_spread([1, 2], CLASSES)  # type: ignore[arg-type]
