"""Read the report's inputs: results folders with their training runs' configs, and the
runs' offline evaluations.

:func:`load_sources` loads each results folder written by ``avlogs replay`` into a
:class:`Source`: its table with the provenance columns (start distribution, training
seed, variant, start ring, engine, run) filled from the configs where an earlier release
left them out, its config, its steps and its run's ``config.json``. :func:`load_offline`
reads a run's offline frames as a results table, :func:`skipped_flights` the grids a
replay skipped.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from avlogs.errors import ReportError
from avlogs.eval.episodes import unknown_classes
from avlogs.replay.results import load_results, load_steps

__all__ = [
    "Source",
    "check_distinct",
    "load_offline",
    "load_sources",
    "read_json",
    "skipped_flights",
]


@dataclass(frozen=True, slots=True)
class Source:
    """One results folder: its table (with the provenance columns filled), config, steps."""

    folder: Path
    table: pd.DataFrame
    config: dict[str, Any]
    steps: pd.DataFrame | None
    run: Path
    run_config: dict[str, Any]


def read_json(path: Path) -> dict[str, Any]:
    """Return the JSON object in ``path``; ``{}`` where it is absent, unreadable or not
    an object."""
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _fill(table: pd.DataFrame, column: str, value: Any) -> None:
    """Give ``table`` the column, or fill its missing/blank cells, with ``value``."""
    if column not in table.columns:
        table[column] = value
        return
    blank = table[column].isna()
    if table[column].dtype == object:
        blank |= table[column].astype(str).eq("")
    if column == "train_seed":
        blank |= table[column].eq(-1)
    if blank.any():
        table.loc[blank, column] = value


def _train_seed(cfg: dict[str, Any], run_cfg: dict[str, Any]) -> int:
    for value in (cfg.get("train_seed"), run_cfg.get("train", {}).get("seed")):
        if isinstance(value, int) and not isinstance(value, bool) and value >= 0:
            return value
    return -1


def _starts_of(cfg: dict[str, Any]) -> str:
    """The start distribution a results folder used (``uniform`` before it was chosen)."""
    if isinstance(cfg.get("starts"), str) and cfg["starts"]:
        return str(cfg["starts"])
    replays = cfg.get("replay")
    if isinstance(replays, list) and replays and isinstance(replays[0], dict):
        return str(replays[0].get("starts") or "uniform")
    return "uniform"


def _load_source(folder: Path, run_dir: Path | None) -> Source:
    table, cfg = load_results(folder)
    run = run_dir if run_dir is not None else Path(str(cfg.get("run", folder / "no-run")))
    run_cfg = read_json(run / "config.json")
    table = table.copy()
    _fill(table, "starts", _starts_of(cfg))
    _fill(table, "train_seed", _train_seed(cfg, run_cfg))
    _fill(table, "variant", str(cfg.get("variant") or run_cfg.get("data", {}).get("variant") or ""))
    _fill(table, "start_ring", "")
    if "engine" not in table.columns:
        table["engine"] = "replay"
    table["train_seed"] = table["train_seed"].astype(int)
    table["run"] = str(run)
    return Source(folder, table, cfg, load_steps(folder), run, run_cfg)


def load_offline(run: Path, class_names: list[str]) -> pd.DataFrame | None:
    """The run's offline frames as a results table (a row a frame), or None without."""
    folder = run / "eval_offline"
    if not (folder / "predictions.csv").exists():
        return None
    pred = pd.read_csv(folder / "predictions.csv")
    # The frames as a results table: a row a frame, each decided where it was taken.
    table = pred.rename(columns={"flight_id": "flight", "true": "label"})
    unknown = unknown_classes(table, class_names)
    if unknown:
        raise ReportError(
            f"The offline evaluation in {folder} names classes {unknown} that the replays do"
            f" not ({class_names}); they come from different runs."
        )
    table["correct"] = table["label"] == table["predicted"]
    table["decided"] = True
    table["moves"] = 0
    return table


def check_distinct(dirs: list[Path]) -> None:
    """Refuse a results folder given twice (its episodes would count twice).

    Raises:
        ReportError: Two of ``dirs`` are the same folder.
    """
    seen: dict[Path, Path] = {}
    for folder in dirs:
        key = folder.resolve()
        if key in seen:
            raise ReportError(
                f"Results folder {folder} is given twice (also as {seen[key]}); pass each"
                " folder once, or its episodes would count twice."
            )
        seen[key] = folder


def load_sources(dirs: list[Path], run_dir: Path | None) -> list[Source]:
    """Load every results folder, each with its training run (``run_dir``, else the one
    its config names).

    Raises:
        ReportError: No folders, or folders of models trained on other classes.
        ReplayError: A folder without results, or with damaged ones.
    """
    if not dirs:
        raise ReportError("No results to report; pass the folders written by `avlogs replay`.")
    sources = [_load_source(d, run_dir) for d in dirs]
    first = sources[0].config
    for s in sources[1:]:
        if s.config.get("class_names") != first.get("class_names"):
            raise ReportError(
                f"Results {s.folder} use classes {s.config.get('class_names')}, but"
                f" {dirs[0]} use {first.get('class_names')}; report results of one model"
                " (or of models trained on the same classes) together."
            )
    return sources


def skipped_flights(sources: list[Source]) -> list[dict[str, str]]:
    """Return the grids each results folder skipped, as its ``config.json`` lists them
    (``skipped_flights``: a grid on which no start cell qualified), one row a folder and
    grid with its start distribution and the reason; malformed items are left out."""
    rows: list[dict[str, str]] = []
    for s in sources:
        items = s.config.get("skipped_flights")
        for item in items if isinstance(items, list) else ():
            if isinstance(item, dict) and item.get("flight") not in (None, ""):
                rows.append(
                    {
                        "starts": _starts_of(s.config),
                        "flight": str(item["flight"]),
                        "reason": str(item.get("reason") or ""),
                        "results": str(s.folder),
                    }
                )
    return rows
