"""Choose the settings of ``active-plus`` on validation grids, never on test grids.

:func:`choose_on_validation` replays ``active-plus`` with each candidate
:class:`~avlogs.replay.controllers.ActivePlusConfig` over the given validation grid
scans (with :func:`avlogs.replay.run.replay`, so episodes are exactly those of
``avlogs replay``: same start cells, seeds and engine) and keeps the candidate with the
highest validation accuracy; ties go to fewer mean moves, then to the earlier
candidate. The threshold, budget and everything else come from ``base`` and are not
tuned: every mode is compared at the same threshold.

A grid whose metadata says it belongs to the test split is refused. The candidates by
default (:data:`DEFAULT_CANDIDATES`) include the paper's law (``min_relative_strength=0``,
``max_drop=None``), so the choice is never worse than ``active`` on validation.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, Final

import pandas as pd

from avlogs.errors import ReplayError
from avlogs.executor import Executor
from avlogs.io import open_flight
from avlogs.replay.controllers import ActivePlusConfig
from avlogs.replay.run import ReplayConfig, prepare_caches, replay
from avlogs.replay.views import ViewPerceiver
from avlogs.types import Split

__all__ = ["DEFAULT_CANDIDATES", "TUNED_MODE", "TuneResult", "choose_on_validation"]

#: The mode whose settings are tuned.
TUNED_MODE: Final = "active-plus"

#: The declared grid: strength fractions × drop rules (15 candidates), the paper's law
#: first.
DEFAULT_CANDIDATES: Final = tuple(
    ActivePlusConfig(min_relative_strength=s, max_drop=d)
    for s in (0.0, 0.25, 0.5, 0.75, 1.0)
    for d in (None, 0.2, 0.1)
)

#: Columns of :attr:`TuneResult.table`, one row per candidate.
TABLE_COLUMNS: Final = (
    "candidate",
    "min_relative_strength",
    "max_drop",
    "episodes",
    "accuracy",
    "decided",
    "mean_moves",
    "chosen",
)


@dataclass(frozen=True, slots=True, eq=False)
class TuneResult:
    """The chosen setting and every candidate's validation scores.

    Attributes:
        chosen: The chosen setting.
        table: One row per candidate (columns :data:`TABLE_COLUMNS`), in candidate order.
        flights: The validation grids replayed.
        base: The replay settings shared by every candidate (mode ``active-plus``).
    """

    chosen: ActivePlusConfig
    table: pd.DataFrame
    flights: tuple[str, ...]
    base: ReplayConfig

    def apply(self, config: ReplayConfig) -> ReplayConfig:
        """``config`` with the chosen ``active-plus`` setting."""
        return replace(config, active_plus=self.chosen)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready, for ``tuning.json``."""
        return {
            "mode": TUNED_MODE,
            "rule": "highest validation accuracy; ties: fewer mean moves, then earlier",
            "chosen": asdict(self.chosen),
            "candidates": [
                {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in r.items()}
                for r in self.table.to_dict(orient="records")
            ],
            "flights": list(self.flights),
            "threshold": self.base.episode.threshold,
            "replay": asdict(self.base),
        }


def choose_on_validation(
    flights: Sequence[str | os.PathLike[str]],
    perceiver: ViewPerceiver,
    base: ReplayConfig,
    candidates: Sequence[ActivePlusConfig] | None = None,
    *,
    cache_dir: Path | None = None,
    workers: int | Executor = 1,
    progress: Callable[[str], None] | None = None,
) -> TuneResult:
    """Replay ``active-plus`` with every candidate on validation grids; pick the best.

    Args:
        flights: Validation grid scans (a manifest's ``val`` grids).
        perceiver: The trained run's perceiver.
        base: Replay settings (threshold, budget, starts, episodes, seed, ...); its mode
            and ``active_plus`` are replaced per candidate.
        candidates: Settings to try, distinct; default :data:`DEFAULT_CANDIDATES`.
        cache_dir: Perception cache (shared with the test replay: it is per grid).
        workers: Processes or an executor for the cache build.
        progress: Called with one line per candidate.

    Raises:
        ReplayError: No candidates or a repeated one, a test-split grid, or what
            :func:`~avlogs.replay.run.replay` refuses.
    """
    cands = tuple(DEFAULT_CANDIDATES if candidates is None else candidates)
    if not cands:
        raise ReplayError("No active-plus candidates to choose from; pass at least one.")
    repeated = [c for i, c in enumerate(cands) if c in cands[:i]]
    if repeated:
        raise ReplayError(f"Candidate {repeated[0]} is given twice; candidates are distinct.")
    if not flights:
        raise ReplayError("No validation grid scans to choose active-plus settings on.")
    for path in flights:
        meta = open_flight(path).meta
        if meta is not None and meta.split is Split.TEST:
            raise ReplayError(
                f"{path} is a test grid ({meta.flight_id}); settings are chosen on validation"
                " grids only. Pass the manifest's val grid scans."
            )
    cfg = replace(base, mode=TUNED_MODE, controller=None)
    in_process = cfg.cache and cfg.engine == "replay"
    if in_process:  # build each grid's cache once; the candidates' replays are look-ups
        prepare_caches(
            flights, perceiver, tolerance=cfg.tolerance, cache_dir=cache_dir, workers=workers
        )
    rows: list[dict[str, Any]] = []
    for i, cand in enumerate(cands):
        table, _ = replay(
            flights,
            perceiver,
            replace(cfg, active_plus=cand),
            cache_dir=cache_dir,
            workers=1 if in_process else workers,
        )
        rows.append(
            {
                "candidate": i,
                "min_relative_strength": cand.min_relative_strength,
                "max_drop": cand.max_drop,
                "episodes": len(table),
                "accuracy": float(table["correct"].mean()),
                "decided": float(table["decided"].mean()),
                "mean_moves": float(table["moves"].mean()),
                "chosen": False,
            }
        )
        if progress is not None:
            r = rows[-1]
            progress(
                f"tune: active-plus {cand} accuracy {r['accuracy']:.3f},"
                f" moves {r['mean_moves']:.2f}"
            )
    best = min(range(len(rows)), key=lambda k: (-rows[k]["accuracy"], rows[k]["mean_moves"], k))
    rows[best]["chosen"] = True
    frame = pd.DataFrame(rows, columns=list(TABLE_COLUMNS))
    return TuneResult(cands[best], frame, tuple(str(f) for f in flights), cfg)
