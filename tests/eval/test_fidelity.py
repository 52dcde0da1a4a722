"""Replay fidelity from paired tables, checked against a hand computation."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from avlogs.errors import EvalError
from avlogs.eval.fidelity import FIDELITY_COLUMNS, replay_fidelity
from avlogs.eval.moves import EPISODE_KEYS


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


def _episodes(engine_correct, **keys):
    """Two grids (one mug, one pen) of two episodes each, ``correct`` as given, and the
    optional key columns ``keys`` (one value each) as extra columns."""
    t = _table(engine_correct, ["mug"] * 4, [True] * 4, [0.0] * 4)
    t["label"] = ["mug", "mug", "pen", "pen"]
    t["predicted"] = [
        lab if ok else "box" for lab, ok in zip(t["label"], engine_correct, strict=True)
    ]
    return t.assign(**keys)


#: The optional columns that tell episodes apart, with two values each.
OPTIONAL_KEYS = {
    "seed": (0, 1),
    "starts": ("uniform", "near"),
    "train_seed": (0, 1),
    "variant": ("default", "plus"),
}


def test_episode_key_names_every_result_column_that_tells_episodes_apart():
    from avlogs.replay.run import RESULT_COLUMNS

    must = {"flight", "mode", "threshold", "episode", *OPTIONAL_KEYS}
    assert must <= set(EPISODE_KEYS) <= set(RESULT_COLUMNS)


@pytest.mark.parametrize("key", list(OPTIONAL_KEYS))
def test_each_episode_pairs_with_its_own_twin(key: str):
    # Two values of the key in both tables: the closed loop of value a must meet the
    # replay of value a only. Replay is all right; the closed loop is right only at a.
    a, b = OPTIONAL_KEYS[key]
    replay = pd.concat([_episodes([True] * 4, **{key: a}), _episodes([True] * 4, **{key: b})])
    flown = pd.concat(
        [_episodes([True] * 4, **{key: a}), _episodes([False] * 4, **{key: b})]
    ).sample(frac=1.0, random_state=0)
    (rec,) = replay_fidelity(replay, flown, n_boot=50)
    assert rec["episodes"] == 8
    assert rec["replay_accuracy"] == 1.0 and rec["closed_loop_accuracy"] == 0.5
    assert rec["same_class"] == 0.5


def test_replay_and_closed_loop_of_other_seeds_do_not_pair():
    replay = _episodes([True] * 4, seed=0)
    flown = _episodes([True] * 4, seed=1)
    with pytest.raises(EvalError, match=r"No episode is in both.*seed.*\[0\].*\[1\]"):
        replay_fidelity(replay, flown, n_boot=50)


@pytest.mark.parametrize("repeated", ["replay", "closed-loop", "both"])
def test_an_episode_twice_in_one_table_is_refused(repeated: str):
    # Two closed-loop seeds written without their seed column (or the same folder passed
    # twice): each replay episode would meet two flown ones.
    once, twice = _episodes([True] * 4), pd.concat([_episodes([True] * 4)] * 2)
    replay = twice if repeated in ("replay", "both") else once
    flown = twice if repeated in ("closed-loop", "both") else once
    name = "replay" if repeated != "closed-loop" else "closed-loop"
    with pytest.raises(
        EvalError, match=rf"The {name} results hold 4 episodes more than once.*'g1'"
    ):
        replay_fidelity(replay, flown, n_boot=50)


def test_a_key_column_only_one_table_has_is_not_used_to_pair():
    # An older replay table without the seed column: one closed-loop seed pairs with it ...
    replay = _episodes([True] * 4)
    (rec,) = replay_fidelity(replay, _episodes([False] * 4, seed=3), n_boot=50)
    assert rec["episodes"] == 4 and rec["closed_loop_accuracy"] == 0.0
    # ... two cannot: which of them was flown like the replay is unknown.
    two = pd.concat([_episodes([False] * 4, seed=3), _episodes([True] * 4, seed=4)])
    with pytest.raises(
        EvalError, match=r"closed-loop results hold 4 episodes more than once.*seed"
    ):
        replay_fidelity(replay, two, n_boot=50)


def test_the_report_pairs_a_closed_loop_only_with_replays_of_its_seed():
    from avlogs.report.tables import fidelity_of

    replay = pd.concat([_episodes([True] * 4, seed=0), _episodes([False] * 4, seed=1)])
    flown = _episodes([False] * 4, seed=1)
    out = fidelity_of(replay, flown, n_boot=50)
    assert out is not None  # the seed-1 replays, not both seeds' (a many-to-many pairing)
    # A closed loop of a seed no replay used: nothing to pair, no section, no error.
    assert fidelity_of(_episodes([True] * 4, seed=0), flown, n_boot=50) is None
