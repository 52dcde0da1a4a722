"""Replay fidelity: the same episodes under the replay and under closed-loop flight.

:func:`replay_fidelity` pairs the episodes of two results tables of the same run — one
with ``engine == "replay"``, one with ``engine == "closed-loop"`` — on (flight, mode,
threshold, episode): the same grid, controller, start cell and seeds. Per mode it gives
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

__all__ = ["FIDELITY_COLUMNS", "PAIR_KEYS", "replay_fidelity"]

#: What pairs an episode across engines.
PAIR_KEYS: Final = ("flight", "mode", "threshold", "episode")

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
        EvalError: No episode is in both tables.
    """
    keys = list(PAIR_KEYS)
    cols = [*keys, "label", "correct", "decided", "predicted", "end_x_px", "end_y_px", "moves"]
    for name, t in (("replay", replay), ("closed-loop", closed_loop)):
        missing = [c for c in cols if c not in t.columns]
        if missing:
            raise EvalError(f"The {name} results lack the columns {missing}.")
    both = replay[cols].merge(closed_loop[cols], on=keys, suffixes=("_r", "_c"))
    if both.empty:
        raise EvalError(
            "No episode is in both the replay and the closed-loop results: compare runs of"
            " the same model, grids, modes, thresholds and seed."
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
