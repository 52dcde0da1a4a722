"""Save and load replay results: ``results.parquet`` + ``config.json`` in a folder."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Final

import pandas as pd

from avlogs.errors import ReplayError
from avlogs.io.atomic import atomic_path, write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.replay.run import RESULT_COLUMNS

__all__ = ["CONFIG_FILE", "RESULTS_FILE", "load_results", "save_results"]

RESULTS_FILE: Final = "results.parquet"
CONFIG_FILE: Final = "config.json"


def save_results(out: str | os.PathLike[str], table: pd.DataFrame, config: dict[str, Any]) -> Path:
    """Write the table (parquet) and the full config (strict JSON) atomically into ``out``."""
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    with atomic_path(folder / RESULTS_FILE) as tmp:
        table.to_parquet(tmp, index=False)
    text = dumps_strict(config, indent=1, sort_keys=True, default=str)
    write_atomic(folder / CONFIG_FILE, text)
    return folder


def load_results(folder: str | os.PathLike[str]) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Read a results folder written by :func:`save_results`.

    Raises:
        ReplayError: Missing or damaged files, or a table without the result columns.
    """
    f = Path(folder)
    missing = [n for n in (RESULTS_FILE, CONFIG_FILE) if not (f / n).is_file()]
    if missing:
        raise ReplayError(
            f"{f} is not a replay results folder ({', '.join(missing)} missing); pass a"
            " folder written by `avlogs replay --out`."
        )
    try:
        table = pd.read_parquet(f / RESULTS_FILE)
        config: dict[str, Any] = json.loads((f / CONFIG_FILE).read_text())
    except (OSError, ValueError) as err:
        raise ReplayError(f"Results in {f} are damaged ({type(err).__name__}: {err}).") from err
    missing = [c for c in RESULT_COLUMNS if c not in table.columns]
    if missing:
        raise ReplayError(f"{f / RESULTS_FILE} lacks the columns {missing}; rerun the replay.")
    return table, config
