"""Build the report: accuracy next to the paper's numbers, confusion matrices, curves,
the threshold sweep, moves, an episode strip — as ``report.md``, a self-contained
``report.html`` (images embedded) and ``summary.json``.

Intervals resample flights (grid scans for replays, free flights for the offline frames),
never episodes or frames, which are not independent (DESIGN.md section 8).
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import re
from dataclasses import asdict
from pathlib import Path
from typing import Any, Final

import numpy as np
import pandas as pd

from avlogs.errors import AvlogsError, ReportError
from avlogs.eval.episodes import (
    cluster_bootstrap,
    paired_difference,
    results_confusion,
    summarise,
    threshold_sweep,
)
from avlogs.eval.figures import plot_training_curves
from avlogs.eval.metrics import classification_table, confusion_matrix
from avlogs.io.atomic import write_atomic
from avlogs.replay.results import load_results
from avlogs.report.figures import (
    plot_confusion_panels,
    plot_episode_strip,
    plot_moves,
    plot_sweep,
)

__all__ = ["PAPER_ACCURACY", "build_report", "verdict"]

#: The paper's reported accuracies (Table/Fig. 8 and 10).
PAPER_ACCURACY: Final = {"offline": 0.8432, "passive": 0.8814, "active": 0.9566}

_MODE_ORDER: Final = ("offline", "passive", "active", "random", "oracle")


def _offline(run: Path, class_names: list[str], n_boot: int) -> dict[str, Any] | None:
    folder = run / "eval_offline"
    if not (folder / "predictions.csv").exists():
        return None
    pred = pd.read_csv(folder / "predictions.csv")
    index = {c: i for i, c in enumerate(class_names)}
    unknown = sorted((set(pred["true"]) | set(pred["predicted"])) - set(index))
    if unknown:
        raise ReportError(
            f"The offline evaluation in {folder} names classes {unknown} that the replays do"
            f" not ({class_names}); they come from different runs."
        )
    cm = confusion_matrix(
        pred["true"].map(index).to_numpy(np.int64),
        pred["predicted"].map(index).to_numpy(np.int64),
        len(class_names),
    )
    table = pred.rename(columns={"flight_id": "flight", "true": "label"})
    table["correct"] = table["label"] == table["predicted"]
    table["decided"] = True
    table["moves"] = 0
    ci = cluster_bootstrap(table, lambda t: float(t["correct"].mean()), n_boot=n_boot)
    return {
        "confusion": cm,
        "accuracy": float(np.trace(cm) / max(1, cm.sum())),
        "ci": ci,
        "n": int(cm.sum()),
        "flights": int(table["flight"].nunique()),
    }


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


def _fmt_pct(x: float) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.1f}%"


def _fmt_num(x: float) -> str:
    return "–" if math.isnan(x) else f"{x:.2f}"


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
        ReportError: No results, results of different models, or a damaged input.
    """
    dirs = [Path(d) for d in results_dirs]
    results, cfg = _load_all(dirs)
    class_names = list(cfg["class_names"])
    run = Path(run_dir) if run_dir is not None else Path(cfg["run"])
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    main_thr = float(cfg["thresholds"][0])
    at_main = results[np.isclose(results["threshold"], main_thr)]
    modes = [m for m in _MODE_ORDER if m in set(at_main["mode"])]
    try:
        offline = _offline(run, class_names, n_boot)
    except (OSError, ValueError, KeyError) as err:
        raise ReportError(f"The offline evaluation in {run} is damaged ({err}).") from err
    rows: list[dict[str, Any]] = []
    if offline is not None:
        rows.append(
            {
                "mode": "offline",
                "accuracy": offline["accuracy"],
                "ci_low": offline["ci"][0],
                "ci_high": offline["ci"][1],
                "samples": offline["n"],
                "flights": offline["flights"],
                "decided": float("nan"),
                "mean_moves": float("nan"),
                "fidelity": float("nan"),
                "paper": PAPER_ACCURACY["offline"],
            }
        )
    summaries = {}
    for mode in modes:
        t = at_main[at_main["mode"] == mode]
        s = summarise(t, class_names, n_boot=n_boot)
        summaries[mode] = s
        rows.append(
            {
                "mode": mode,
                "accuracy": s.accuracy,
                "ci_low": s.accuracy_ci[0],
                "ci_high": s.accuracy_ci[1],
                "samples": s.episodes,
                "flights": s.flights,
                "decided": s.decided_share,
                "mean_moves": s.mean_moves,
                "fidelity": s.fidelity,
                "paper": PAPER_ACCURACY.get(mode, float("nan")),
            }
        )
    acc_table = pd.DataFrame(rows)
    comparisons = {}
    for a, b in (("active", "passive"), ("active", "random"), ("oracle", "active")):
        if a in summaries and b in summaries:
            d, ci = paired_difference(
                at_main[at_main["mode"] == a], at_main[at_main["mode"] == b], n_boot=n_boot
            )
            comparisons[f"{a} - {b}"] = {"difference": d, "ci_low": ci[0], "ci_high": ci[1]}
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
        "modes": {m: asdict(s) for m, s in summaries.items()},
        "figures": {k: v.name for k, v in figures.items()},
        "results": [str(d) for d in dirs],
    }
    md = _markdown(summary, acc_table, per_class, reasons, sweep, figures, cfg)
    _write(folder / "summary.json", json.dumps(summary, indent=1, default=_json_default))
    _write(folder / "report.md", md)
    _write(folder / "report.html", _html(md, folder, title))
    return folder / "report.html"


def _json_default(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return str(value)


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


def _markdown(
    summary: dict[str, Any],
    acc: pd.DataFrame,
    per_class: dict[str, pd.DataFrame],
    reasons: dict[str, dict[str, int]],
    sweep: pd.DataFrame | None,
    figures: dict[str, Path],
    cfg: dict[str, Any],
) -> str:
    thr = summary["threshold"]
    lines = [f"# {summary['title']}", ""]
    n_grids = len(cfg.get("flights", []))
    lines.append(
        f"Model: run `{cfg.get('run')}` (checkpoint {cfg.get('checkpoint')}); classes"
        f" {', '.join(summary['class_names'])}; replay threshold {thr}; {n_grids} grid scans."
    )
    lines += ["", "## Accuracy", ""]
    lines.append(
        "| mode | accuracy | 95% CI | samples | flights | decided | mean moves | fidelity | paper |"
    )
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for r in acc.to_dict(orient="records"):
        lines.append(
            f"| {r['mode']} | {_fmt_pct(r['accuracy'])} | {_fmt_pct(r['ci_low'])}–"
            f"{_fmt_pct(r['ci_high'])} | {r['samples']} | {r['flights']} |"
            f" {_fmt_pct(r['decided'])} |"
            f" {_fmt_num(r['mean_moves'])} |"
            f" {_fmt_pct(r['fidelity'])} | {_fmt_pct(r['paper'])} |"
        )
    lines += [
        "",
        "Samples are frames (offline) or episodes (replays); intervals resample flights,"
        " since frames of one flight and episodes of one grid are not independent."
        " *Fidelity* is the share of episodes that stayed on recorded views (no clamp).",
        "",
        f"**{verdict(summary['comparisons'])}**",
        "",
    ]
    for name, c in summary["comparisons"].items():
        lines.append(
            f"- {name}: {100 * c['difference']:+.1f} points (95% CI"
            f" {100 * c['ci_low']:+.1f} to {100 * c['ci_high']:+.1f})"
        )
    if "confusions" in figures:
        lines += ["", "## Confusion matrices (rows true, columns predicted)", ""]
        lines.append(f"![confusion matrices]({figures['confusions'].name})")
    lines += ["", "## Per-class recall", ""]
    modes = list(per_class)
    lines.append("| class | " + " | ".join(modes) + " |")
    lines.append("|---|" + "---|" * len(modes))
    for c in summary["class_names"]:
        cells = [_fmt_pct(float(per_class[m].loc[c, "recall"])) for m in modes]
        lines.append(f"| {c} | " + " | ".join(cells) + " |")
    lines += ["", "## Why episodes ended", ""]
    all_reasons = sorted({k for r in reasons.values() for k in r})
    lines.append("| mode | " + " | ".join(all_reasons) + " |")
    lines.append("|---|" + "---|" * len(all_reasons))
    for m, counts in reasons.items():
        cells = [str(counts.get(k, 0)) for k in all_reasons]
        lines.append(f"| {m} | " + " | ".join(cells) + " |")
    if "curves" in figures:
        lines += ["", "## Training curves", "", f"![training curves]({figures['curves'].name})"]
    if sweep is not None:
        lines += ["", "## Threshold sweep (active)", ""]
        lines.append("| threshold | accuracy | 95% CI | decided | mean moves |")
        lines.append("|---|---|---|---|---|")
        for r in sweep.to_dict(orient="records"):
            lines.append(
                f"| {r['threshold']} | {_fmt_pct(r['accuracy'])} | {_fmt_pct(r['ci_low'])}–"
                f"{_fmt_pct(r['ci_high'])} | {_fmt_pct(r['decided_share'])} |"
                f" {r['mean_moves']:.2f} |"
            )
        lines += ["", f"![threshold sweep]({figures['sweep'].name})"]
    if "moves" in figures:
        lines += ["", "## Moves", "", f"![moves]({figures['moves'].name})"]
    if "strip" in figures:
        lines += [
            "",
            "## An active episode (salient region circled, move as an arrow)",
            "",
            f"![episode]({figures['strip'].name})",
        ]
    return "\n".join(lines) + "\n"


def _html(md: str, folder: Path, title: str) -> str:
    """A small Markdown → HTML rendering with the images embedded (no dependencies)."""
    out = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px}"
        "img{max-width:100%}</style></head><body>",
    ]
    rows: list[list[str]] = []

    def flush_table() -> None:
        if rows:
            out.append("<table>")
            for i, cells in enumerate(rows):
                tag = "th" if i == 0 else "td"
                out.append("<tr>" + "".join(f"<{tag}>{c}</{tag}>" for c in cells) + "</tr>")
            out.append("</table>")
            rows.clear()

    def inline(text: str) -> str:
        t = html.escape(text)
        t = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", t)
        t = re.sub(r"\*(.+?)\*", r"<i>\1</i>", t)
        return re.sub(r"`(.+?)`", r"<code>\1</code>", t)

    for line in md.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if not all(set(c) <= {"-"} for c in cells):
                rows.append([inline(c) for c in cells])
            continue
        flush_table()
        img = re.fullmatch(r"!\[(.*)\]\((.+)\)", line)
        if img:
            data = base64.b64encode((folder / img.group(2)).read_bytes()).decode()
            out.append(
                f"<p><img alt='{html.escape(img.group(1))}' src='data:image/png;base64,{data}'></p>"
            )
        elif line.startswith("## "):
            out.append(f"<h2>{inline(line[3:])}</h2>")
        elif line.startswith("# "):
            out.append(f"<h1>{inline(line[2:])}</h1>")
        elif line.startswith("- "):
            out.append(f"<li>{inline(line[2:])}</li>")
        elif line:
            out.append(f"<p>{inline(line)}</p>")
    flush_table()
    out.append("</body></html>")
    return "\n".join(out)
