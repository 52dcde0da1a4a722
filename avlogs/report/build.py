"""Build the report: accuracy next to the paper's numbers, confusion matrices, curves,
the threshold sweep, moves, an episode strip — as ``report.md``, a self-contained
``report.html`` (images embedded) and ``summary.json``. The numbers are gathered here;
:mod:`avlogs.report.render` formats them and renders both pages from jinja2 templates.

Intervals resample flights (grid scans for replays, free flights for the offline frames),
never episodes or frames, which are not independent (DESIGN.md section 8).
"""

from __future__ import annotations

import os
from dataclasses import asdict
from pathlib import Path
from typing import Any, Final

import numpy as np
import pandas as pd

from avlogs.checks import check_number
from avlogs.errors import AvlogsError, ReportError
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
from avlogs.io.atomic import write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.replay.results import load_results
from avlogs.report.figures import (
    plot_confusion_panels,
    plot_episode_strip,
    plot_moves,
    plot_sweep,
)
from avlogs.report.render import build_page, data_uri, render_html, render_markdown

__all__ = ["ACCURACY_COLUMNS", "PAPER_ACCURACY", "build_report", "verdict"]

#: The paper's reported accuracies (Table/Fig. 8 and 10).
PAPER_ACCURACY: Final = {"offline": 0.8432, "passive": 0.8814, "active": 0.9566}

_MODE_ORDER: Final = ("offline", "passive", "active", "random", "oracle")

#: Columns of the report's accuracy table (``summary.json``'s ``accuracy``), one row a
#: mode; fractions, NaN where a mode has no such number (offline frames never move),
#: written ``null`` in ``summary.json``.
ACCURACY_COLUMNS: Final = (
    "mode",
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

#: The accuracy table's names for columns of :func:`~avlogs.eval.episodes.summary_row`.
_FROM_SUMMARY: Final = {"episodes": "samples", "decided_share": "decided"}


def _offline(run: Path, class_names: list[str], n_boot: int) -> dict[str, Any] | None:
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
    cm = results_confusion(table, class_names)
    ci = cluster_bootstrap(table, lambda t: float(t["correct"].mean()), n_boot=n_boot)
    return {
        "confusion": cm,
        "accuracy": float(np.trace(cm) / max(1, cm.sum())),
        "ci": ci,
        "n": int(cm.sum()),
        "flights": int(table["flight"].nunique()),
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


def _load_all(results_dirs: list[Path]) -> tuple[pd.DataFrame, dict[str, Any]]:
    if not results_dirs:
        raise ReportError("No results to report; pass the folders written by `avlogs replay`.")
    tables, first = [], None
    for d in results_dirs:
        table, cfg = load_results(d)
        if first is None:
            first = cfg
        elif cfg.get("class_names") != first.get("class_names"):
            raise ReportError(
                f"Results {d} use classes {cfg.get('class_names')}, but {results_dirs[0]} use"
                f" {first.get('class_names')}; report results of one model together."
            )
        tables.append(table)
    assert first is not None
    return pd.concat(tables, ignore_index=True), first


def _accuracy_row(summary: ModeSummary, paper: float) -> dict[str, Any]:
    """The accuracy-table row of one replayed mode (extra keys drop out of the table)."""
    row = {_FROM_SUMMARY.get(k, k): v for k, v in summary_row(summary).items()}
    return row | {"paper": paper}


def build_report(
    results_dirs: list[str | os.PathLike[str]],
    out: str | os.PathLike[str],
    *,
    run_dir: str | os.PathLike[str] | None = None,
    n_boot: int = 2000,
    title: str = "avlogs report",
) -> Path:
    """Write ``out/report.md``, ``out/report.html``, ``out/summary.json`` and figures.

    Raises:
        ReportError: No results, a folder given twice, results of different models, a
            missing run folder, a bad ``n_boot``, or a damaged input. Nothing is written
            then.
    """
    check_number(ReportError, "n_boot (--bootstrap)", n_boot, 1, integer=True)
    dirs = [Path(d) for d in results_dirs]
    _check_distinct(dirs)
    if run_dir is not None and not Path(run_dir).is_dir():
        raise ReportError(f"The training run {run_dir} is not a folder; pass --run RUN_DIR.")
    results, cfg = _load_all(dirs)
    # Closed-loop episodes are compared with the replayed ones (replay fidelity); the
    # tables, confusions and sweep show the replay (or the closed loop when alone).
    engine = results["engine"] if "engine" in results else pd.Series("replay", results.index)
    flown = results[engine == "closed-loop"]
    fidelity = None
    if 0 < len(flown) < len(results):  # both engines: report the replay, compare them
        results = results[engine != "closed-loop"]
        fidelity = replay_fidelity(results, flown, n_boot=n_boot)
    class_names = list(cfg["class_names"])
    run = Path(run_dir) if run_dir is not None else Path(cfg["run"])
    folder = Path(out)
    main_thr = float(cfg["thresholds"][0])
    at_main = results[np.isclose(results["threshold"], main_thr)]
    modes = [m for m in _MODE_ORDER if m in set(at_main["mode"])]
    try:
        offline = _offline(run, class_names, n_boot)
    except (OSError, ValueError, KeyError) as err:
        raise ReportError(f"The offline evaluation in {run} is damaged ({err}).") from err
    rows: list[dict[str, Any]] = []
    if offline is not None:
        # Frames do not move or decide: those columns stay NaN.
        rows.append(
            dict(zip(("ci_low", "ci_high"), offline["ci"], strict=True))
            | {"mode": "offline", "accuracy": offline["accuracy"], "samples": offline["n"]}
            | {"flights": offline["flights"], "paper": PAPER_ACCURACY["offline"]}
        )
    summaries = {}
    for mode in modes:
        s = summarise(at_main[at_main["mode"] == mode], class_names, n_boot=n_boot)
        summaries[mode] = s
        rows.append(_accuracy_row(s, PAPER_ACCURACY.get(mode, float("nan"))))
    acc_table = pd.DataFrame(rows, columns=list(ACCURACY_COLUMNS))
    comparisons = {}
    for a, b in (("active", "passive"), ("active", "random"), ("oracle", "active")):
        if a in summaries and b in summaries:
            d, ci = paired_difference(
                at_main[at_main["mode"] == a], at_main[at_main["mode"] == b], n_boot=n_boot
            )
            comparisons[f"{a} - {b}"] = {"difference": d, "ci_low": ci[0], "ci_high": ci[1]}
    folder.mkdir(parents=True, exist_ok=True)  # every input is read and checked by now
    figures: dict[str, Path] = {}
    panels = []
    if offline is not None:
        panels.append(("offline", offline["confusion"]))
    for mode in ("passive", "active"):
        if mode in summaries:
            panels.append((mode, results_confusion(at_main[at_main["mode"] == mode], class_names)))
    if panels:
        figures["confusions"] = plot_confusion_panels(
            panels, class_names, folder / "confusions.png"
        )
    metrics_csv = run / "metrics.csv"
    if metrics_csv.exists():
        figures["curves"] = plot_training_curves(pd.read_csv(metrics_csv), folder / "curves.png")
    sweep = None
    active_all = results[results["mode"] == "active"]
    if active_all["threshold"].nunique() > 1:
        tables = {float(str(k)): g for k, g in active_all.groupby("threshold")}
        sweep = threshold_sweep(tables, class_names, n_boot=max(100, n_boot // 4))
        passive_acc = summaries["passive"].accuracy if "passive" in summaries else None
        figures["sweep"] = plot_sweep(sweep, folder / "sweep.png", passive_acc)
    if any(m != "passive" for m in modes):
        figures["moves"] = plot_moves(at_main, folder / "moves.png")
    episodes = sorted(p for d in dirs for p in (d / "episodes").glob("*-active-*.mcap"))
    if episodes:
        longest = max(episodes, key=lambda p: p.stat().st_size)
        try:
            figures["strip"] = plot_episode_strip(longest, folder / "strip.png")
        except AvlogsError as err:
            raise ReportError(f"Episode {longest} cannot be drawn: {err}") from err
    per_class = {
        mode: classification_table(
            results_confusion(at_main[at_main["mode"] == mode], class_names), class_names
        )
        for mode in modes
    }
    reasons = {mode: summaries[mode].end_reasons for mode in modes}
    summary = {
        "title": title,
        "threshold": main_thr,
        "class_names": class_names,
        "accuracy": acc_table.to_dict(orient="records"),
        "comparisons": comparisons,
        "per_class_recall": {m: t["recall"].to_dict() for m, t in per_class.items()},
        "end_reasons": reasons,
        "sweep": None if sweep is None else sweep.to_dict(orient="records"),
        "fidelity": fidelity,
        "modes": {m: asdict(s) for m, s in summaries.items()},
        "figures": {k: v.name for k, v in figures.items()},
        "results": [str(d) for d in dirs],
    }
    page = build_page(summary, acc_table, per_class, reasons, sweep, cfg, verdict(comparisons))
    # Strict JSON: the NaN of the table (a mode without such a number) is written null.
    _write(folder / "summary.json", dumps_strict(summary, indent=1, default=_json_default))
    _write(folder / "report.md", render_markdown(page, {k: v.name for k, v in figures.items()}))
    _write(folder / "report.html", render_html(page, {k: data_uri(v) for k, v in figures.items()}))
    return folder / "report.html"


def _json_default(value: Any) -> Any:
    return str(value)  # numpy values are converted by dumps_strict already


def _write(path: Path, text: str) -> None:
    write_atomic(path, text)


def verdict(comparisons: dict[str, dict[str, float]]) -> str:
    """One honest sentence on active vs passive, from the paired flight bootstrap."""
    c = comparisons.get("active - passive")
    if c is None:
        return "Active and passive were not both replayed."
    d, lo, hi = 100 * c["difference"], 100 * c["ci_low"], 100 * c["ci_high"]
    span = f"{d:+.1f} points (95% CI {lo:+.1f} to {hi:+.1f}, grids resampled)"
    if lo > 0:
        return f"Active beats passive by {span}."
    if hi < 0:
        return f"Active is worse than passive: {span}."
    return f"Active vs passive: {span}; the interval includes 0, so no difference is shown."
