"""Replay fidelity from paired tables, checked against a hand computation."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from avlogs.errors import EvalError
from avlogs.eval.fidelity import FIDELITY_COLUMNS, replay_fidelity


def _table(correct, predicted, decided, end_x, flights=("g1", "g1", "g2", "g2")):
    n = len(correct)
    return pd.DataFrame(
        {
            "flight": list(flights),
            "mode": ["active"] * n,
            "threshold": [0.9] * n,
            "episode": [0, 1, 0, 1],
            "label": ["mug"] * n,
            "correct": correct,
            "decided": decided,
            "predicted": predicted,
            "end_x_px": end_x,
            "end_y_px": [0.0] * n,
            "moves": [1] * n,
        }
    )


def test_paired_fidelity_by_hand():
    replay = _table(
        [True, True, False, True],
        ["mug", "mug", "pen", "mug"],
        [True, True, False, True],
        [0.0, 60.0, 0.0, 0.0],
    )
    flown = _table(
        [True, False, False, True],
        ["mug", "pen", "pen", "mug"],
        [True, False, False, True],
        [3.0, 50.0, 0.0, 4.0],
    )
    (rec,) = replay_fidelity(replay, flown, n_boot=500)
    assert list(rec) == list(FIDELITY_COLUMNS)
    assert rec["episodes"] == 4 and rec["flights"] == 2
    assert rec["replay_accuracy"] == 0.75 and rec["closed_loop_accuracy"] == 0.5
    assert rec["difference"] == pytest.approx(0.25)
    assert rec["same_decision"] == 0.75 and rec["same_class"] == 0.75
    assert rec["end_divergence_px"] == pytest.approx((3 + 10 + 0 + 4) / 4)
    # Grids resampled: the two grids' differences are +0.5 and 0, so the interval is in
    # [0, 0.5] and, with 2 grids, reaches both ends.
    assert rec["ci_low"] == pytest.approx(0.0) and rec["ci_high"] == pytest.approx(0.5)


def test_only_paired_episodes_count():
    replay = _table([True] * 4, ["mug"] * 4, [True] * 4, [0.0] * 4)
    flown = _table([False] * 4, ["pen"] * 4, [True] * 4, [0.0] * 4).iloc[:2]
    (rec,) = replay_fidelity(replay, flown, n_boot=50)
    assert rec["episodes"] == 2 and rec["flights"] == 1 and rec["difference"] == 1.0


def test_nothing_paired():
    replay = _table([True] * 4, ["mug"] * 4, [True] * 4, [0.0] * 4)
    flown = replay.assign(episode=np.arange(10, 14))
    with pytest.raises(EvalError, match="No episode is in both"):
        replay_fidelity(replay, flown)
