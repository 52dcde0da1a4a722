"""Build the report: accuracy under near and uniform starts next to the paper's numbers,
accuracy by start ring, what each move did, the training-data ablation, the seed spread,
confusion matrices, curves, the threshold sweep, moves, an episode strip, and where it
all came from — as ``report.md``, a self-contained ``report.html`` (images embedded) and
``summary.json``. The numbers are gathered here; :mod:`avlogs.report.render` formats
them and renders both pages from jinja2 templates.

Intervals resample flights (grid scans for replays, free flights for the offline frames),
never episodes or frames, which are not independent (DESIGN.md section 8).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Final

import numpy as np
import pandas as pd

from avlogs._version import __version__
from avlogs.checks import check_number
from avlogs.errors import AvlogsError, EvalError, ReportError
from avlogs.eval.episodes import (
    ModeSummary,
    cluster_bootstrap,
    paired_difference,
    results_confusion,
    summarise,
    summary_row,
    threshold_sweep,
    unknown_classes,
)
from avlogs.eval.fidelity import replay_fidelity
from avlogs.eval.figures import plot_training_curves
from avlogs.eval.metrics import classification_table
from avlogs.eval.moves import hurting_moves, move_effects
from avlogs.eval.rings import accuracy_by_ring, ring_lower_edge, seed_spread
from avlogs.io.atomic import write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.replay.results import load_results, load_steps
from avlogs.report.figures import (
    plot_confusion_panels,
    plot_episode_strip,
    plot_moves,
    plot_rings,
    plot_sweep,
)
from avlogs.report.render import build_page, data_uri, render_html, render_markdown

__all__ = [
    "ABLATION_COLUMNS",
    "ACCURACY_COLUMNS",
    "BUILTIN_MODES",
    "HEADLINE_COLUMNS",
    "PAPER_ACCURACY",
    "PAPER_CAVEAT",
    "build_report",
    "order_modes",
    "order_rings",
    "order_starts",
    "verdict",
]

#: The paper's reported accuracies (Table/Fig. 8 and 10).
PAPER_ACCURACY: Final = {"offline": 0.8432, "passive": 0.8814, "active": 0.9566}

#: Why the paper's numbers are not a target to match (printed beside them).
PAPER_CAVEAT: Final = "other data, other camera (a real Bebop, the paper's own 5 objects)"

#: Modes avlogs ships, in the report's order; any other mode (a user's controller, an
#: improved one) follows them, sorted by name.
BUILTIN_MODES: Final = ("offline", "passive", "active", "active-plus", "random", "oracle")
#: The paper's modes and the bounds; every other mode (active-plus, a user's controller)
#: is compared with passive and active, its confusion matrix shown.
_PAPER_AND_BOUNDS: Final = ("offline", "passive", "active", "random", "oracle")

#: Start distributions in the report's order: ``near`` is the paper's protocol (the
#: whole object in frame at the start), then ``uniform``, then any other, sorted.
_STARTS_ORDER: Final = ("near", "uniform")

#: Names of the default training-data variant, preferred as the report's main variant
#: (``""``: results of an earlier release, which do not say).
_DEFAULT_VARIANTS: Final = ("default", "as-flown", "")

#: Columns of the report's accuracy table (``summary.json``'s ``accuracy``), one row a
#: mode, of the main start distribution; fractions, NaN where a mode has no such number
#: (offline frames never move), written ``null`` in ``summary.json``.
ACCURACY_COLUMNS: Final = (
    "mode",
    "starts",
    "accuracy",
    "ci_low",
    "ci_high",
    "samples",
    "flights",
    "decided",
    "mean_moves",
    "fidelity",
    "paper",
)

#: Columns of the headline (``summary.json``'s ``headline``), one row per start
#: distribution and mode: pooled accuracy with the grid-resampled interval, and with
#: several training seeds their number, mean, sd, min and max of per-seed accuracy
#: (NaN with one seed).
HEADLINE_COLUMNS: Final = (
    "starts",
    "mode",
    "accuracy",
    "ci_low",
    "ci_high",
    "samples",
    "flights",
    "seeds",
    "seed_mean",
    "seed_sd",
    "seed_min",
    "seed_max",
    "paper",
)

#: Columns of the ablation (``summary.json``'s ``ablation``), one row per variant, mode
#: and start distribution (``starts`` is ``frames`` for the offline evaluation).
ABLATION_COLUMNS: Final = (
    "variant",
    "mode",
    "starts",
    "seeds",
    "accuracy",
    "ci_low",
    "ci_high",
    "samples",
    "flights",
)

#: The accuracy table's names for columns of :func:`~avlogs.eval.episodes.summary_row`.
_FROM_SUMMARY: Final = {"episodes": "samples", "decided_share": "decided"}

#: How many of the moves that hurt most the report lists.
_HURTING_MOVES: Final = 5


def order_modes(modes: Iterable[str]) -> list[str]:
    """Return ``modes`` once each: the built-ins in :data:`BUILTIN_MODES` order, then the
    others sorted."""
    present = {str(m) for m in modes}
    return [m for m in BUILTIN_MODES if m in present] + sorted(present - set(BUILTIN_MODES))


def order_starts(starts: Iterable[str]) -> list[str]:
    """Return the start distributions once each: ``near``, ``uniform``, then the others
    sorted."""
    present = {str(s) for s in starts}
    return [s for s in _STARTS_ORDER if s in present] + sorted(present - set(_STARTS_ORDER))


def order_rings(rings: Iterable[str]) -> list[str]:
    """Return ring labels (``0-60`` … ``240+``) once each, by the number before ``-``/``+``
    (labels without one last, sorted)."""

    return sorted({str(r) for r in rings if str(r)}, key=lambda r: (ring_lower_edge(r), r))


@dataclass(frozen=True, slots=True)
class _Source:
    """One results folder: its table (with the provenance columns filled), config, steps."""

    folder: Path
    table: pd.DataFrame
    config: dict[str, Any]
    steps: pd.DataFrame | None
    run: Path
    run_config: dict[str, Any]


def _read_json(path: Path) -> dict[str, Any]:
    import json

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


def _load_source(folder: Path, run_dir: Path | None) -> _Source:
    table, cfg = load_results(folder)
    run = run_dir if run_dir is not None else Path(str(cfg.get("run", folder / "no-run")))
    run_cfg = _read_json(run / "config.json")
    table = table.copy()
    _fill(table, "starts", _starts_of(cfg))
    _fill(table, "train_seed", _train_seed(cfg, run_cfg))
    _fill(table, "variant", str(cfg.get("variant") or run_cfg.get("data", {}).get("variant") or ""))
    _fill(table, "start_ring", "")
    if "engine" not in table.columns:
        table["engine"] = "replay"
    table["train_seed"] = table["train_seed"].astype(int)
    table["run"] = str(run)
    return _Source(folder, table, cfg, load_steps(folder), run, run_cfg)


def _offline(run: Path, class_names: list[str]) -> pd.DataFrame | None:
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


def _offline_stats(
    tables: list[pd.DataFrame], class_names: list[str], n_boot: int
) -> dict[str, Any]:
    """Pooled accuracy (flight-bootstrap CI) and confusion of the offline frames of runs."""
    table = pd.concat(tables, ignore_index=True)
    cm = results_confusion(table, class_names)
    ci = cluster_bootstrap(table, n_boot=n_boot)
    per_run = [float(t["correct"].mean()) for t in tables]
    return {
        "confusion": cm,
        "accuracy": float(np.trace(cm) / max(1, cm.sum())),
        "ci": ci,
        "n": int(cm.sum()),
        "flights": int(table["flight"].nunique()),
        "per_run": per_run,
    }


def _check_distinct(dirs: list[Path]) -> None:
    seen: dict[Path, Path] = {}
    for folder in dirs:
        key = folder.resolve()
        if key in seen:
            raise ReportError(
                f"Results folder {folder} is given twice (also as {seen[key]}); pass each"
                " folder once, or its episodes would count twice."
            )
        seen[key] = folder


def _load_all(dirs: list[Path], run_dir: Path | None) -> list[_Source]:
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


def _accuracy_row(summary: ModeSummary, paper: float, starts: str) -> dict[str, Any]:
    """The accuracy-table row of one replayed mode (extra keys drop out of the table)."""
    row = {_FROM_SUMMARY.get(k, k): v for k, v in summary_row(summary).items()}
    return row | {"paper": paper, "starts": starts}


def _pairs(modes: Sequence[str]) -> list[tuple[str, str]]:
    """The paired comparisons to make among ``modes``: the paper's, then each mode
    beyond the built-ins against passive and active."""
    pairs = [("active", "passive"), ("active", "random"), ("oracle", "active")]
    pairs += [(m, b) for m in modes if m not in _PAPER_AND_BOUNDS for b in ("passive", "active")]
    return [(a, b) for a, b in pairs if a in modes and b in modes]


def _compare(table: pd.DataFrame, modes: Sequence[str], n_boot: int) -> dict[str, dict[str, float]]:
    out = {}
    for a, b in _pairs(modes):
        try:
            d, ci = paired_difference(
                table[table["mode"] == a], table[table["mode"] == b], n_boot=n_boot
            )
        except EvalError:  # not the same grids: no paired comparison to make
            continue
        out[f"{a} - {b}"] = {"difference": d, "ci_low": ci[0], "ci_high": ci[1]}
    return out


def _seed_stats(values: Sequence[float]) -> dict[str, float | int]:
    arr = np.asarray(values, dtype=float)
    many = len(arr) > 1
    nan = float("nan")
    return {
        "seeds": len(arr),
        "seed_mean": float(arr.mean()) if many else nan,
        "seed_sd": float(arr.std(ddof=1)) if many else nan,
        "seed_min": float(arr.min()) if many else nan,
        "seed_max": float(arr.max()) if many else nan,
    }


def _main_variant(variants: Sequence[str]) -> str:
    for name in _DEFAULT_VARIANTS:
        if name in variants:
            return name
    return sorted(variants)[0]


def _records(frame: pd.DataFrame | None) -> list[dict[str, Any]] | None:
    if frame is None or frame.empty:
        return None
    return [{str(k): v for k, v in r.items()} for r in frame.to_dict(orient="records")]


def _provenance(
    sources: list[_Source], command: Sequence[str] | None, created: str
) -> dict[str, Any]:
    """Where the report's numbers come from: every results folder's recorded config."""
    folders: list[dict[str, Any]] = []
    for s in sources:
        data = s.run_config.get("data", {}) if isinstance(s.run_config.get("data"), dict) else {}
        folders.append(
            {
                "folder": str(s.folder),
                "engine": ", ".join(sorted({str(e) for e in s.table["engine"]})),
                "avlogs_version": s.config.get("avlogs_version"),
                "created": s.config.get("created"),
                "command": s.config.get("command"),
                "run": str(s.run),
                "manifest": s.config.get("manifest") or data.get("manifest"),
                "manifest_sha256": s.config.get("manifest_sha256"),
                "train_seeds": sorted({int(v) for v in s.table["train_seed"] if int(v) >= 0}),
                "variants": sorted({str(v) for v in s.table["variant"]}),
                "starts": order_starts(s.table["starts"]),
            }
        )
    manifests = {(f["manifest"], f["manifest_sha256"]) for f in folders if f["manifest"]}
    return {
        "avlogs_version": __version__,
        "created": created,
        "command": None if command is None else [str(c) for c in command],
        "train_seeds": sorted({s for f in folders for s in f["train_seeds"]}),
        "variants": sorted({v for f in folders for v in f["variants"]}),
        "starts": order_starts(st for f in folders for st in f["starts"]),
        "manifests": [{"manifest": m, "manifest_sha256": h} for m, h in sorted(manifests, key=str)],
        "results": folders,
    }


def build_report(
    results_dirs: list[str | os.PathLike[str]],
    out: str | os.PathLike[str],
    *,
    run_dir: str | os.PathLike[str] | None = None,
    n_boot: int = 2000,
    title: str = "avlogs report",
    command: Sequence[str] | None = None,
    created: str | None = None,
) -> Path:
    """Write ``out/report.md``, ``out/report.html``, ``out/summary.json`` and figures.

    Args:
        results_dirs: Results folders of ``avlogs replay`` (several: training seeds,
            start distributions, training-data variants, a closed-loop folder).
        out: The report folder (created).
        run_dir: The training run of every folder (default: each folder's own).
        n_boot: Bootstrap resamples of the grids.
        title: The pages' title.
        command: The command line that made the report (provenance).
        created: When, as ISO 8601 (default: now, UTC).

    Raises:
        ReportError: No results, a folder given twice, results of different classes, a
            missing run folder, a bad ``n_boot``, or a damaged input. Nothing is written
            then.
    """
    check_number(ReportError, "n_boot (--bootstrap)", n_boot, 1, integer=True)
    dirs = [Path(d) for d in results_dirs]
    _check_distinct(dirs)
    if run_dir is not None and not Path(run_dir).is_dir():
        raise ReportError(f"The training run {run_dir} is not a folder; pass --run RUN_DIR.")
    sources = _load_all(dirs, None if run_dir is None else Path(run_dir))
    cfg = sources[0].config
    created = created or datetime.now(UTC).isoformat(timespec="seconds")
    results = pd.concat([s.table for s in sources], ignore_index=True)
    class_names = list(cfg["class_names"])
    main_thr = float(cfg["thresholds"][0])
    # Closed-loop episodes are compared with the replayed ones (replay fidelity); the
    # tables, confusions and sweep show the replay (or the closed loop when alone).
    flown = results[results["engine"] == "closed-loop"]
    fidelity = None
    if 0 < len(flown) < len(results):  # both engines: report the replay, compare them
        results = results[results["engine"] != "closed-loop"]
        fidelity = _fidelity(results, flown, n_boot)
    variants = sorted({str(v) for v in results["variant"]})
    main_variant = _main_variant(variants)
    at_main = results[np.isclose(results["threshold"], main_thr)]
    main = at_main[at_main["variant"] == main_variant]
    starts_list = order_starts(main["starts"])
    primary = starts_list[0]
    modes = order_modes(main["mode"])
    offline_tables: dict[str, pd.DataFrame] = {}
    for run in dict.fromkeys(s.run for s in sources):
        try:
            found = _offline(run, class_names)
        except (OSError, ValueError, KeyError) as err:
            raise ReportError(f"The offline evaluation in {run} is damaged ({err}).") from err
        if found is not None:
            offline_tables[str(run)] = found

    def offline_of(variant: str, seeds: set[int] | None = None) -> dict[str, Any] | None:
        sel = results[results["variant"] == variant]
        if seeds is not None:
            sel = sel[sel["train_seed"].isin(seeds)]
        runs = sorted(set(sel["run"]))
        tables = [offline_tables[r] for r in runs if r in offline_tables]
        return _offline_stats(tables, class_names, n_boot) if tables else None

    offline = offline_of(main_variant)
    # The headline: every mode under every start distribution, pooled over seeds.
    headline: list[dict[str, Any]] = []
    summaries: dict[str, dict[str, ModeSummary]] = {}
    spread = _seed_spread(main, class_names)
    for starts in starts_list:
        if offline is not None:
            headline.append(
                {"starts": starts, "mode": "offline", "accuracy": offline["accuracy"]}
                | dict(zip(("ci_low", "ci_high"), offline["ci"], strict=True))
                | {"samples": offline["n"], "flights": offline["flights"]}
                | _seed_stats(offline["per_run"])
                | {"paper": PAPER_ACCURACY["offline"]}
            )
        here = main[main["starts"] == starts]
        summaries[starts] = {}
        for mode in order_modes(here["mode"]):
            s = summarise(here[here["mode"] == mode], class_names, n_boot=n_boot)
            summaries[starts][mode] = s
            per_seed = spread.get((starts, mode))
            headline.append(
                {"starts": starts, "mode": mode, "accuracy": s.accuracy}
                | dict(zip(("ci_low", "ci_high"), s.accuracy_ci, strict=True))
                | {"samples": s.episodes, "flights": s.flights}
                | (per_seed or _seed_stats([s.accuracy]))
                | {"paper": PAPER_ACCURACY.get(mode, float("nan"))}
            )
    headline_table = pd.DataFrame(headline, columns=list(HEADLINE_COLUMNS))
    rows: list[dict[str, Any]] = []
    if offline is not None:
        # Frames do not move or decide: those columns stay NaN.
        rows.append(
            dict(zip(("ci_low", "ci_high"), offline["ci"], strict=True))
            | {"mode": "offline", "starts": "frames", "accuracy": offline["accuracy"]}
            | {"samples": offline["n"], "flights": offline["flights"]}
            | {"paper": PAPER_ACCURACY["offline"]}
        )
    for mode, s in summaries[primary].items():
        rows.append(_accuracy_row(s, PAPER_ACCURACY.get(mode, float("nan")), primary))
    acc_table = pd.DataFrame(rows, columns=list(ACCURACY_COLUMNS))
    by_starts = {
        starts: _compare(main[main["starts"] == starts], list(summaries[starts]), n_boot)
        for starts in starts_list
    }
    verdicts = {
        starts: _verdicts(by_starts[starts], list(summaries[starts])) for starts in starts_list
    }
    seeds = sorted({int(v) for v in main["train_seed"] if int(v) >= 0})
    rings = _rings(main, class_names, n_boot)
    ring_starts = _ring_starts(main)
    steps = _steps(sources, main_variant, main_thr)
    effects, hurting = _move_effects(steps, n_boot)
    ablation = _ablation(at_main, variants, offline_of, class_names, n_boot)

    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)  # every input is read and checked by now
    figures: dict[str, Path] = {}
    at_primary = main[main["starts"] == primary]
    panels = []
    if offline is not None:
        panels.append(("offline (frames)", offline["confusion"]))
    for mode in modes:
        shown = mode in ("passive", "active") or mode not in _PAPER_AND_BOUNDS
        if shown and mode in summaries[primary]:
            cm = results_confusion(at_primary[at_primary["mode"] == mode], class_names)
            panels.append((f"{mode} ({primary} starts)", cm))
    if panels:
        figures["confusions"] = plot_confusion_panels(
            panels, class_names, folder / "confusions.png"
        )
    if rings is not None:
        figures["rings"] = plot_rings(rings, folder / "rings.png", ring_starts)
    metrics_csv = sources[0].run / "metrics.csv"
    if metrics_csv.exists():
        figures["curves"] = plot_training_curves(pd.read_csv(metrics_csv), folder / "curves.png")
    sweep = None
    active_main = results[(results["mode"] == "active") & (results["variant"] == main_variant)]
    # The sweep of the main start distribution, else of one that was swept.
    swept = [
        st
        for st in starts_list
        if active_main.loc[active_main["starts"] == st, "threshold"].nunique() > 1
    ]
    sweep_starts = primary if primary in swept or not swept else swept[0]
    active_all = active_main[active_main["starts"] == sweep_starts]
    if active_all["threshold"].nunique() > 1:
        tables = {float(str(k)): g for k, g in active_all.groupby("threshold")}
        sweep = threshold_sweep(tables, class_names, n_boot=n_boot)  # the main table's draws
        passive = summaries[sweep_starts].get("passive")
        figures["sweep"] = plot_sweep(
            sweep, folder / "sweep.png", None if passive is None else passive.accuracy
        )
    if any(m != "passive" for m in summaries[primary]):
        figures["moves"] = plot_moves(at_primary, folder / "moves.png", order_modes)
    episodes = sorted(p for d in dirs for p in (d / "episodes").glob("*-active-[0-9]*.mcap"))
    if episodes:
        longest = max(episodes, key=lambda p: p.stat().st_size)
        try:
            figures["strip"] = plot_episode_strip(longest, folder / "strip.png")
        except AvlogsError as err:
            raise ReportError(f"Episode {longest} cannot be drawn: {err}") from err
    per_class = {
        mode: classification_table(
            results_confusion(at_primary[at_primary["mode"] == mode], class_names), class_names
        )
        for mode in summaries[primary]
    }
    reasons = {mode: s.end_reasons for mode, s in summaries[primary].items()}
    summary = {
        "title": title,
        "created": created,
        "avlogs_version": __version__,
        "threshold": main_thr,
        "class_names": class_names,
        "main_variant": main_variant,
        "main_starts": primary,
        "modes_present": modes,
        "provenance": _provenance(sources, command, created),
        "headline": headline_table.to_dict(orient="records"),
        "paper_caveat": PAPER_CAVEAT,
        "seeds": seeds,
        "verdicts": verdicts,
        "accuracy": acc_table.to_dict(orient="records"),
        "comparisons": by_starts[primary],
        "comparisons_by_starts": by_starts,
        "rings": _records(rings),
        "rings_starts": ring_starts,
        "move_effects": _records(effects),
        "hurting_moves": _records(hurting),
        "ablation": ablation,
        "per_class_recall": {m: t["recall"].to_dict() for m, t in per_class.items()},
        "end_reasons": reasons,
        "sweep": None if sweep is None else sweep.to_dict(orient="records"),
        "sweep_starts": None if sweep is None else sweep_starts,
        "fidelity": fidelity,
        "modes": {m: asdict(s) for m, s in summaries[primary].items()},
        "figures": {k: v.name for k, v in figures.items()},
        "results": [str(d) for d in dirs],
    }
    page = build_page(
        summary, acc_table, per_class, reasons, sweep, cfg, verdict(by_starts[primary])
    )
    # Strict JSON: the NaN of the table (a mode without such a number) is written null.
    _write(folder / "summary.json", dumps_strict(summary, indent=1, default=_json_default))
    _write(folder / "report.md", render_markdown(page, {k: v.name for k, v in figures.items()}))
    _write(folder / "report.html", render_html(page, {k: data_uri(v) for k, v in figures.items()}))
    return folder / "report.html"


def _fidelity(results: pd.DataFrame, flown: pd.DataFrame, n_boot: int) -> Any:
    """Replay against closed loop, on the replays made like the closed loop (its start
    distribution, training seed and variant), which are the ones it pairs with."""
    keys = [k for k in ("starts", "train_seed", "variant") if k in flown.columns]
    like = flown[keys].drop_duplicates()
    replay = results.merge(like, on=keys) if keys else results
    if replay.empty:  # no replay made like the closed loop: nothing to pair it with
        return None
    return replay_fidelity(replay, flown, n_boot=n_boot)


def _seed_spread(
    table: pd.DataFrame, class_names: list[str]
) -> dict[tuple[str, str], dict[str, float | int]]:
    """Per (starts, mode), the spread of per-seed accuracy (empty with one seed)."""
    if table["train_seed"].nunique() < 2:
        return {}
    frame = seed_spread(table, class_names)
    return {
        (str(r["starts"]), str(r["mode"])): {
            "seeds": int(r["seeds"]),
            "seed_mean": float(r["mean_accuracy"]),
            "seed_sd": float(r["sd_accuracy"]),
            "seed_min": float(r["min_accuracy"]),
            "seed_max": float(r["max_accuracy"]),
        }
        for r in frame.to_dict(orient="records")
    }


def _ring_starts(table: pd.DataFrame) -> str:
    """The start distribution the ring breakdown uses: uniform covers every ring."""
    present = order_starts(table["starts"])
    return "uniform" if "uniform" in present else present[0]


def _rings(table: pd.DataFrame, class_names: list[str], n_boot: int) -> pd.DataFrame | None:
    """Accuracy by start ring of every mode, or None where no ring is recorded."""
    pick = table[(table["starts"] == _ring_starts(table)) & (table["start_ring"].astype(str) != "")]
    if pick.empty:
        return None
    frame = accuracy_by_ring(pick, class_names, n_boot=n_boot, seed=0)
    order = {m: i for i, m in enumerate(order_modes(frame["mode"]))}
    rings = {r: i for i, r in enumerate(order_rings(frame["start_ring"]))}
    frame = frame.assign(_m=frame["mode"].map(order), _r=frame["start_ring"].map(rings))
    return frame.sort_values(["_m", "_r"]).drop(columns=["_m", "_r"]).reset_index(drop=True)


def _steps(sources: list[_Source], variant: str, threshold: float) -> pd.DataFrame | None:
    """The replays' steps of the main variant at the main threshold, uniform starts
    where there are any (they cover every ring)."""
    tables = [s.steps for s in sources if s.steps is not None and len(s.steps)]
    if not tables:
        return None
    steps = pd.concat(tables, ignore_index=True)
    if "variant" in steps.columns:
        steps = steps[steps["variant"].astype(str) == variant]
    steps = steps[np.isclose(steps["threshold"].astype(float), threshold)]
    if "starts" in steps.columns and (steps["starts"] == "uniform").any():
        steps = steps[steps["starts"] == "uniform"]
    return steps if len(steps) else None


def _move_effects(
    steps: pd.DataFrame | None, n_boot: int
) -> tuple[pd.DataFrame | None, pd.DataFrame | None]:
    if steps is None:
        return None, None
    effects = move_effects(steps, n_boot=n_boot, seed=0)
    if effects.empty:
        return None, None
    order = {m: i for i, m in enumerate(order_modes(effects["mode"]))}
    rings = {r: i for i, r in enumerate(order_rings(effects["start_ring"]))}
    effects = effects.assign(_m=effects["mode"].map(order), _r=effects["start_ring"].map(rings))
    effects = effects.sort_values(["_m", "_r"]).drop(columns=["_m", "_r"])
    return effects.reset_index(drop=True), hurting_moves(steps, _HURTING_MOVES)


def _ablation(
    at_main: pd.DataFrame,
    variants: list[str],
    offline_of: Any,
    class_names: list[str],
    n_boot: int,
) -> list[dict[str, Any]] | None:
    """Offline, passive and active per training-data variant (None with one variant), on
    the training seeds every variant has, so a variant's number is not another seed's."""
    if len(variants) < 2:
        return None
    rows: list[dict[str, Any]] = []
    ordered = [_main_variant(variants)] + [v for v in variants if v != _main_variant(variants)]
    seed_sets = [set(at_main.loc[at_main["variant"] == v, "train_seed"]) for v in ordered]
    shared = set.intersection(*seed_sets) or None  # none shared: each variant's own seeds
    seeds = sorted(shared) if shared else None
    for variant in ordered:
        off = offline_of(variant, shared)
        if off is not None:
            rows.append(
                {"variant": variant, "mode": "offline", "starts": "frames", "seeds": seeds}
                | {"accuracy": off["accuracy"], "ci_low": off["ci"][0], "ci_high": off["ci"][1]}
                | {"samples": off["n"], "flights": off["flights"]}
            )
        here = at_main[at_main["variant"] == variant]
        if shared:
            here = here[here["train_seed"].isin(shared)]
        for mode in ("passive", "active"):
            for starts in order_starts(here["starts"]):
                t = here[(here["mode"] == mode) & (here["starts"] == starts)]
                if t.empty:
                    continue
                s = summarise(t, class_names, n_boot=n_boot)
                rows.append(
                    {"variant": variant, "mode": mode, "starts": starts, "seeds": seeds}
                    | {"accuracy": s.accuracy, "ci_low": s.accuracy_ci[0]}
                    | {"ci_high": s.accuracy_ci[1], "samples": s.episodes, "flights": s.flights}
                )
    return rows


def _json_default(value: Any) -> Any:
    return str(value)  # numpy values are converted by dumps_strict already


def _write(path: Path, text: str) -> None:
    write_atomic(path, text)


def _sentence(a: str, b: str, c: dict[str, float]) -> str:
    d, lo, hi = 100 * c["difference"], 100 * c["ci_low"], 100 * c["ci_high"]
    name_a, name_b = a.capitalize(), b
    if np.isnan(lo) or np.isnan(hi):
        return (
            f"{name_a} vs {name_b}: {d:+.1f} points on a single grid; one grid cannot show"
            " a difference (no interval)."
        )
    span = f"{d:+.1f} points (95% CI {lo:+.1f} to {hi:+.1f}, grids resampled)"
    if lo > 0:
        return f"{name_a} beats {name_b} by {span}."
    if hi < 0:
        return f"{name_a} is worse than {name_b}: {span}."
    return f"{name_a} vs {name_b}: {span}; the interval includes 0, so no difference is shown."


def verdict(comparisons: dict[str, dict[str, float]]) -> str:
    """One honest sentence on active vs passive, from the paired flight bootstrap."""
    c = comparisons.get("active - passive")
    if c is None:
        return "Active and passive were not both replayed."
    return _sentence("active", "passive", c)


def _verdicts(comparisons: dict[str, dict[str, float]], modes: Sequence[str]) -> list[str]:
    """The verdict on active vs passive, then each mode beyond the built-ins against
    passive and active."""
    lines = [verdict(comparisons)]
    for mode in modes:
        if mode in _PAPER_AND_BOUNDS:
            continue
        for other in ("passive", "active"):
            c = comparisons.get(f"{mode} - {other}")
            if c is not None:
                lines.append(_sentence(mode, other, c))
    return lines
