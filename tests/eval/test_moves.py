"""The per-move analysis on tiny steps tables worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from avlogs.errors import EvalError
from avlogs.eval.moves import HURTING_COLUMNS, MOVE_EFFECT_COLUMNS, hurting_moves, move_effects
from avlogs.eval.stats import bootstrap_ratio


def step(flight, label, mode, episode, k, ix, p_true, top, ring, **extra):
    return {
        "flight": flight,
        "label": label,
        "mode": mode,
        "threshold": 0.9,
        "episode": episode,
        "step": k,
        "ix": ix,
        "iy": 0,
        "p_true": p_true,
        "p_top": max(p_true, 0.5),
        "top": top,
        "belief_true": p_true,
        "start_ring": ring,
        **extra,
    }


def tiny() -> pd.DataFrame:
    rows = [
        # g1, a mug, started near the centre: up and right, down and wrong, level.
        step("g1", "mug", "active", 0, 0, 0, 0.2, "pen", "0-60"),
        step("g1", "mug", "active", 0, 1, 1, 0.5, "mug", "0-60"),
        step("g1", "mug", "active", 0, 2, 2, 0.4, "pen", "0-60"),
        step("g1", "mug", "active", 0, 3, 3, 0.4, "pen", "0-60"),
        # g2, a pen, started further out: one move that loses the pen.
        step("g2", "pen", "active", 0, 0, 5, 0.6, "pen", "60-120"),
        step("g2", "pen", "active", 0, 1, 4, 0.3, "box", "60-120"),
        # Passive never moves; an episode with a gap in its steps makes no move.
        step("g1", "mug", "passive", 0, 0, 0, 0.2, "pen", "0-60"),
        step("g2", "pen", "active", 1, 0, 5, 0.9, "pen", "180-240"),
        step("g2", "pen", "active", 1, 2, 3, 0.1, "box", "180-240"),
    ]
    return pd.DataFrame(rows).sample(frac=1.0, random_state=0)  # order must not matter


def test_move_effects_by_hand():
    out = move_effects(tiny(), n_boot=100)
    assert list(out.columns) == list(MOVE_EFFECT_COLUMNS)
    assert out["start_ring"].tolist() == ["0-60", "60-120"]
    near, far = out.to_dict("records")
    assert near["mode"] == "active" and near["moves"] == 3 and near["flights"] == 1
    assert near["improved"] == pytest.approx(1 / 3) and near["hurt"] == pytest.approx(1 / 3)
    assert near["mean_delta_p_true"] == pytest.approx((0.3 - 0.1 + 0.0) / 3)
    assert near["to_right"] == pytest.approx(1 / 3) and near["to_wrong"] == pytest.approx(1 / 3)
    assert math.isnan(near["improved_ci_low"]) and math.isnan(near["improved_ci_high"])
    assert far["moves"] == 1 and far["improved"] == 0 and far["hurt"] == 1
    assert far["mean_delta_p_true"] == pytest.approx(-0.3)
    assert far["to_wrong"] == 1 and far["to_right"] == 0
    assert near["variant"] is None and near["starts"] is None


def test_hurting_moves_by_hand():
    out = hurting_moves(tiny())
    assert list(out.columns) == list(HURTING_COLUMNS)
    assert len(out) == 2  # only the moves that lost p_true
    first, second = out.to_dict("records")
    assert (first["flight"], first["step"], first["from_ix"], first["to_ix"]) == ("g2", 0, 5, 4)
    assert first["p_true_before"] == 0.6 and first["p_true_after"] == 0.3
    assert first["delta_p_true"] == pytest.approx(-0.3) and first["start_ring"] == "60-120"
    assert (second["flight"], second["step"], second["from_ix"], second["to_ix"]) == ("g1", 1, 1, 2)
    assert hurting_moves(tiny(), k=1)["flight"].tolist() == ["g2"]


def test_episodes_are_told_apart_by_every_key():
    # Same flight, mode and episode number under two training seeds: two episodes, so
    # two moves, never one from the last step of one to the first of the other.
    rows = [
        step("g1", "mug", "active", 0, k, k, p, "mug", "0-60", train_seed=s)
        for s, ps in ((0, (0.2, 0.4)), (1, (0.9, 0.8)))
        for k, p in enumerate(ps)
    ]
    (row,) = move_effects(pd.DataFrame(rows), n_boot=20).to_dict("records")
    assert row["moves"] == 2 and row["improved"] == 0.5 and row["hurt"] == 0.5


def test_improved_interval_is_the_grid_bootstrap():
    rng = np.random.default_rng(3)
    rows = [
        step(f"g{f}", ("mug", "pen")[f % 2], "active", e, k, k, float(rng.random()), "mug", "0-60")
        for f in range(8)
        for e in range(3)
        for k in range(4)
    ]
    steps = pd.DataFrame(rows)
    (row,) = move_effects(steps, n_boot=400, seed=2).to_dict("records")
    s = steps.sort_values(["flight", "episode", "step"])
    delta = s.groupby(["flight", "episode"])["p_true"].diff().dropna()
    moves = s.loc[delta.index]
    assert row["moves"] == len(delta) == 8 * 3 * 3
    assert row["improved"] == pytest.approx((delta > 0).mean())
    ci = bootstrap_ratio(moves["flight"], moves["label"], delta > 0, n_boot=400, seed=2)
    assert (row["improved_ci_low"], row["improved_ci_high"]) == pytest.approx(ci, abs=1e-12)
    assert row["improved_ci_low"] < row["improved"] < row["improved_ci_high"]


def test_errors():
    t = tiny()
    with pytest.raises(EvalError, match=r"lacks the columns \['p_true', 'top'\].*steps table"):
        move_effects(t.drop(columns=["p_true", "top"]))
    with pytest.raises(EvalError, match=r"has no rows"):
        hurting_moves(t.iloc[:0])
    with pytest.raises(EvalError, match=r"1 repeated steps"):
        move_effects(pd.concat([t, t.iloc[:1]]))
    with pytest.raises(EvalError, match=r"p_true must be a finite probability"):
        move_effects(t.assign(p_true=np.where(t["step"] == 1, np.nan, t["p_true"])))
    with pytest.raises(EvalError, match=r"mixes the thresholds"):
        move_effects(pd.concat([t, t.assign(threshold=0.5)]))
    with pytest.raises(EvalError, match=r"k must be an integer >= 1, got 0"):
        hurting_moves(t, k=0)
