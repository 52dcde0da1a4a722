"""Per-move analysis: does each move of the active camera bring a better view?

Input is a **steps table**: one row per step of each episode, with the columns of
:data:`STEP_COLUMNS` (``step`` 0 is the start view; ``p_true`` the view's probability of
the true class, ``top`` its most probable class name). A **move** *k* is the transition
from step *k* to step *k + 1* of one episode, an episode being one value of
:data:`EPISODE_KEYS` (``flight``, ``mode``, ``threshold``, ``seed``, ``starts``,
``train_seed``, ``variant``, ``episode``); the optional keys may be absent. Only
consecutive steps make a move; a gap in an episode's step numbers makes none.

:func:`move_effects` gives, per (variant, starts, mode, start ring), the share of moves
that raised or lowered ``p_true``, its mean change, and how often the view's top class
turned from right to wrong and back, with a stratified grid-bootstrap interval
(:mod:`avlogs.eval.stats`) of the improved share. :func:`hurting_moves` lists the moves
that lost the most ``p_true``. Pure functions; no files.
"""

from __future__ import annotations

from typing import Final

import numpy as np
import pandas as pd

from avlogs.errors import EvalError
from avlogs.eval.rings import GROUP_COLUMNS, check_columns, check_one_threshold, sort_groups
from avlogs.eval.stats import (
    DEFAULT_LEVEL,
    DEFAULT_N_BOOT,
    build_clusters,
    check_bootstrap_args,
    ratio_interval,
)

__all__ = [
    "EPISODE_KEYS",
    "HURTING_COLUMNS",
    "MOVE_EFFECT_COLUMNS",
    "STEP_COLUMNS",
    "hurting_moves",
    "move_effects",
]

#: Required columns of a steps table (one row per step of each episode).
STEP_COLUMNS: Final = (
    "flight",
    "label",
    "mode",
    "episode",
    "step",
    "ix",
    "iy",
    "p_true",
    "top",
    "start_ring",
)

#: Columns that name an episode, in every table of episodes or their steps (the one key
#: :mod:`avlogs.eval.fidelity` pairs on too). ``flight``, ``mode`` and ``episode`` are
#: always there; the others are optional: a table without one (an older release, or a
#: steps table, which has no ``seed``) is taken to hold a single value of it.
EPISODE_KEYS: Final = (
    "flight",
    "mode",
    "threshold",
    "seed",
    "starts",
    "train_seed",
    "variant",
    "episode",
)

#: Columns of :func:`move_effects`; shares as fractions of the group's moves.
MOVE_EFFECT_COLUMNS: Final = (
    "variant",
    "starts",
    "mode",
    "start_ring",
    "moves",
    "flights",
    "improved",
    "hurt",
    "mean_delta_p_true",
    "to_wrong",
    "to_right",
    "improved_ci_low",
    "improved_ci_high",
)

#: Columns of :func:`hurting_moves`; ``step`` is the step the move starts from.
HURTING_COLUMNS: Final = (
    "flight",
    "mode",
    "episode",
    "step",
    "from_ix",
    "from_iy",
    "to_ix",
    "to_iy",
    "p_true_before",
    "p_true_after",
    "delta_p_true",
    "start_ring",
)

_HINT = (
    "Pass the steps table of the replayed episodes (one row per step: flight, label, mode,"
    " episode, step, ix, iy, p_true, top, start_ring)."
)


def _moves(steps: pd.DataFrame) -> pd.DataFrame:
    """One row per move: the from-step's columns plus ``to_*`` and ``delta_p_true``."""
    t = check_columns(steps, STEP_COLUMNS, "steps", _HINT)
    check_one_threshold(t, "steps")
    p = pd.to_numeric(t["p_true"], errors="coerce").to_numpy(dtype=np.float64)
    if not np.isfinite(p).all():
        bad = t["p_true"][~np.isfinite(p)].head(3).tolist()
        raise EvalError(
            f"p_true must be a finite probability in every step, got {bad}; fill it from"
            " the view's class probabilities."
        )
    keys = [c for c in EPISODE_KEYS if c in t.columns]
    dup = t.duplicated([*keys, "step"])
    if dup.any():
        first = t.loc[dup, [*keys, "step"]].head(1).to_dict("records")[0]
        raise EvalError(
            f"The steps table has {int(dup.sum())} repeated steps (e.g. {first}); pass each"
            " step of each episode once."
        )
    episode = t.groupby(keys, sort=False, dropna=False, observed=True).ngroup().to_numpy()
    step = t["step"].to_numpy(dtype=np.int64)
    order = np.lexsort((step, episode))
    s = t.iloc[order].reset_index(drop=True)
    ep, st = episode[order], step[order]
    a = np.flatnonzero((ep[1:] == ep[:-1]) & (st[1:] == st[:-1] + 1))
    before, after = s.iloc[a].reset_index(drop=True), s.iloc[a + 1].reset_index(drop=True)
    label = before["label"].astype(str)
    top_before, top_after = before["top"].astype(str), after["top"].astype(str)
    out = before.assign(
        from_ix=before["ix"],
        from_iy=before["iy"],
        to_ix=after["ix"],
        to_iy=after["iy"],
        p_true_before=before["p_true"].astype(np.float64),
        p_true_after=after["p_true"].astype(np.float64),
        to_wrong=(top_before == label) & (top_after != label),
        to_right=(top_before != label) & (top_after == label),
    )
    return out.assign(delta_p_true=out["p_true_after"] - out["p_true_before"])


def move_effects(
    steps: pd.DataFrame,
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> pd.DataFrame:
    """What the moves did, per (variant, starts, mode, start ring).

    Args:
        steps: A steps table of one threshold (columns :data:`STEP_COLUMNS`).
        n_boot: Bootstrap draws of the interval of ``improved``.
        seed: Seed of the draws.
        level: Coverage.

    Returns:
        One row per group that made at least one move, with the columns
        :data:`MOVE_EFFECT_COLUMNS`: ``improved`` and ``hurt`` are the shares of moves
        whose next view has a higher or lower ``p_true``; ``to_wrong`` the share whose
        view's top class went from the true class to another, ``to_right`` the reverse;
        ``improved_ci_*`` resample the group's flights within their class (NaN with one
        flight). Ordered as the table first shows variant, starts and mode, then by ring.

    Raises:
        EvalError: Missing columns, no rows, several thresholds, a non-finite
            ``p_true``, a repeated step, or bad bootstrap arguments.
    """
    check_bootstrap_args(n_boot, level, seed)
    m = _moves(steps)
    keys = [c for c in (*GROUP_COLUMNS, "start_ring") if c in m.columns]
    rows = []
    for value, g in m.groupby(keys, sort=False, dropna=False, observed=True):
        delta = g["delta_p_true"].to_numpy()
        improved = (delta > 0).astype(np.float64)
        groups = build_clusters(g["flight"].to_numpy(), g["label"].to_numpy())
        low, high = ratio_interval(
            groups.weights(n_boot=n_boot, seed=seed),
            groups.sums(improved),
            groups.sums(np.ones(len(g))),
            level=level,
        )
        got = dict(zip(keys, value if isinstance(value, tuple) else (value,), strict=True))
        rows.append(
            {c: got.get(c) for c in (*GROUP_COLUMNS, "start_ring")}
            | {
                "moves": len(g),
                "flights": len(groups),
                "improved": float(improved.mean()),
                "hurt": float((delta < 0).mean()),
                "mean_delta_p_true": float(delta.mean()),
                "to_wrong": float(g["to_wrong"].mean()),
                "to_right": float(g["to_right"].mean()),
                "improved_ci_low": low,
                "improved_ci_high": high,
            }
        )
    return sort_groups(pd.DataFrame(rows, columns=list(MOVE_EFFECT_COLUMNS)), steps)


def hurting_moves(steps: pd.DataFrame, k: int = 10) -> pd.DataFrame:
    """The ``k`` moves that lowered ``p_true`` the most.

    Args:
        steps: A steps table of one threshold (columns :data:`STEP_COLUMNS`).
        k: How many moves to list at most; only moves that lowered ``p_true`` count.

    Returns:
        Up to ``k`` rows with the columns :data:`HURTING_COLUMNS`, the largest drop
        first (ties in the order of flight, mode, episode and step).

    Raises:
        EvalError: A bad ``k``, or a steps table :func:`move_effects` rejects.
    """
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise EvalError(f"k must be an integer >= 1, got {k!r}; pass e.g. 10.")
    m = _moves(steps)
    hurt = m[m["delta_p_true"] < 0]
    hurt = hurt.sort_values(
        ["delta_p_true", "flight", "mode", "episode", "step"], kind="stable"
    ).head(k)
    return hurt.loc[:, list(HURTING_COLUMNS)].reset_index(drop=True)
