"""Replay fidelity: the same episodes under the replay and under closed-loop flight.

:func:`replay_fidelity` pairs the episodes of two results tables of the same run — one
with ``engine == "replay"``, one with ``engine == "closed-loop"`` — on the episode key
:data:`~avlogs.eval.moves.EPISODE_KEYS` (flight, mode, threshold, seed, starts,
train_seed, variant, episode): the same grid, controller, start cell and seeds, so the
episodes of two seeds or two start distributions never meet. ``flight``, ``mode``,
``threshold`` and ``episode`` are required; an optional key that only one table has
(an older table) cannot tell episodes apart and is not used. An episode must be in each
table once: a key that leaves two rows alike is refused, never paired many to many.
Per mode it gives
the accuracy under each engine, their paired difference (replay minus closed loop) with
a 95% interval that resamples grids within their class (episodes of one grid are not
independent; :mod:`avlogs.eval.stats`, undefined with a single grid), the
share of episodes that made the same decision (decided or not) and the same final
class, and the mean distance between where the two ended on the lattice plane, in image
pixels.
"""

from __future__ import annotations

from typing import Any, Final

import numpy as np
import pandas as pd

from avlogs.errors import EvalError
from avlogs.eval.episodes import paired_difference
from avlogs.eval.moves import EPISODE_KEYS

__all__ = ["FIDELITY_COLUMNS", "replay_fidelity"]

#: The columns of :data:`EPISODE_KEYS` both tables must have; the others pair where
#: both tables have them.
_REQUIRED_KEYS: Final = ("flight", "mode", "threshold", "episode")

#: Keys of each mode's fidelity record, in report order.
FIDELITY_COLUMNS: Final = (
    "mode",
    "episodes",
    "flights",
    "replay_accuracy",
    "closed_loop_accuracy",
    "difference",
    "ci_low",
    "ci_high",
    "same_decision",
    "same_class",
    "end_divergence_px",
)


def replay_fidelity(
    replay: pd.DataFrame, closed_loop: pd.DataFrame, *, n_boot: int = 2000, seed: int = 0
) -> list[dict[str, Any]]:
    """Compare paired episodes of the two engines, per mode (see the module docstring).

    Args:
        replay: Results rows of the replay engine.
        closed_loop: Results rows of the closed-loop engine (the same run and grids).
        n_boot: Bootstrap draws of the interval.
        seed: Seed of the draws.

    Returns:
        One record per mode with the keys of :data:`FIDELITY_COLUMNS`; accuracies and
        shares as fractions; ``ci_low``/``ci_high`` NaN for a mode with one grid.

    Raises:
        EvalError: Missing columns, an episode in one table more than once (under the
            keys both tables have), or no episode in both tables.
    """
    tables = {"replay": replay, "closed-loop": closed_loop}
    keys = [
        k
        for k in EPISODE_KEYS
        if k in _REQUIRED_KEYS or all(k in t.columns for t in tables.values())
    ]
    unused = [k for k in EPISODE_KEYS if k not in keys and any(k in t for t in tables.values())]
    cols = [*keys, "label", "correct", "decided", "predicted", "end_x_px", "end_y_px", "moves"]
    for name, t in tables.items():
        missing = [c for c in cols if c not in t.columns]
        if missing:
            raise EvalError(f"The {name} results lack the columns {missing}.")
        _check_once(t, name, keys, unused)
    both = replay[cols].merge(closed_loop[cols], on=keys, suffixes=("_r", "_c"))
    if both.empty:
        raise EvalError(
            "No episode is in both the replay and the closed-loop results"
            f"{_differences(replay, closed_loop, keys)}: compare runs of the same model,"
            " grids, modes, thresholds, seed, start distribution and variant."
        )
    out: list[dict[str, Any]] = []
    for mode, g in both.groupby("mode", sort=False):
        side = {
            e: pd.DataFrame(
                {
                    "flight": g["flight"],
                    "label": g[f"label_{e}"],
                    "correct": g[f"correct_{e}"].astype(bool),
                    "decided": g[f"decided_{e}"],
                    "moves": g[f"moves_{e}"],
                    "predicted": g[f"predicted_{e}"],
                }
            )
            for e in ("r", "c")
        }
        diff, (low, high) = paired_difference(side["r"], side["c"], n_boot=n_boot, seed=seed)
        dist = np.hypot(g["end_x_px_r"] - g["end_x_px_c"], g["end_y_px_r"] - g["end_y_px_c"])
        out.append(
            {
                "mode": str(mode),
                "episodes": len(g),
                "flights": int(g["flight"].nunique()),
                "replay_accuracy": float(side["r"]["correct"].mean()),
                "closed_loop_accuracy": float(side["c"]["correct"].mean()),
                "difference": diff,
                "ci_low": low,
                "ci_high": high,
                "same_decision": float((g["decided_r"] == g["decided_c"]).mean()),
                "same_class": float((g["predicted_r"] == g["predicted_c"]).mean()),
                "end_divergence_px": float(dist.mean()),
            }
        )
    return out


def _check_once(table: pd.DataFrame, name: str, keys: list[str], unused: list[str]) -> None:
    """Raise unless each episode (a value of ``keys``) is in ``table`` at most once."""
    dup = table.duplicated(keys, keep=False)
    if not dup.any():
        return
    alike = table.loc[dup, keys].drop_duplicates()
    why = (
        f" The columns {unused} would tell them apart, but only one table has them."
        if unused
        else ""
    )
    raise EvalError(
        f"The {name} results hold {len(alike)} episodes more than once (e.g."
        f" {alike.head(1).to_dict('records')[0]}), so they cannot be paired one to one on"
        f" {keys}.{why} Pass one row per episode: both tables with the columns"
        f" {[k for k in EPISODE_KEYS if k not in _REQUIRED_KEYS]}, or one seed, start"
        " distribution, training seed and variant at a time."
    )


def _differences(a: pd.DataFrame, b: pd.DataFrame, keys: list[str]) -> str:
    """The keys whose values differ between the tables, as ``; seed: [0] vs [1]``."""
    out = []
    for k in keys:
        va, vb = (sorted(pd.unique(t[k]).tolist(), key=str) for t in (a, b))
        if va != vb:
            out.append(f"{k}: {va[:5]} vs {vb[:5]}")
    return f" (replay vs closed loop, {'; '.join(out)})" if out else ""
