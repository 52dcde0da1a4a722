"""Render the report pages from jinja2 templates: ``report.md`` and ``report.html``.

The numbers are formatted once, here, into a :class:`ReportPage` of plain strings; the
two templates in ``avlogs/report/templates/`` only lay them out, so the Markdown and
the HTML page cannot disagree. The HTML template is autoescaped and embeds its images as
``data:`` URIs, so ``report.html`` is one self-contained file.
"""

from __future__ import annotations

import base64
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

import jinja2
import pandas as pd

__all__ = [
    "ReportPage",
    "Table",
    "build_page",
    "data_uri",
    "render_html",
    "render_markdown",
]

_MARKDOWN_TEMPLATE: Final = "report.md.j2"
_HTML_TEMPLATE: Final = "report.html.j2"

_ENV: Final = jinja2.Environment(
    loader=jinja2.PackageLoader("avlogs.report", "templates"),
    autoescape=jinja2.select_autoescape(enabled_extensions=("html.j2",), default=False),
    trim_blocks=True,
    lstrip_blocks=True,
    keep_trailing_newline=True,
    undefined=jinja2.StrictUndefined,
)


@dataclass(frozen=True, slots=True)
class Table:
    """A table of formatted cells: ``header`` names the columns, each row has one cell each."""

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True, slots=True)
class ReportPage:
    """Everything the report pages show, formatted (percentages, intervals, signs)."""

    title: str
    run: str
    checkpoint: str
    classes: str
    threshold: str
    n_grids: int
    accuracy: Table
    verdict: str
    comparisons: tuple[str, ...]
    per_class: Table
    reasons: Table
    sweep: Table | None
    fidelity: Table | None = None


def _fmt_pct(x: float | None) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.1f}%"


def _fmt_num(x: float) -> str:
    return "–" if math.isnan(x) else f"{x:.2f}"


def _interval(low: float, high: float) -> str:
    return f"{_fmt_pct(low)}–{_fmt_pct(high)}"


#: One column of a formatted table: its header, and how a record makes its cell.
_Column = tuple[str, Callable[[dict[str, Any]], str]]

_ACCURACY: Final[tuple[_Column, ...]] = (
    ("mode", lambda r: str(r["mode"])),
    ("accuracy", lambda r: _fmt_pct(r["accuracy"])),
    ("95% CI", lambda r: _interval(r["ci_low"], r["ci_high"])),
    ("samples", lambda r: str(r["samples"])),
    ("flights", lambda r: str(r["flights"])),
    ("decided", lambda r: _fmt_pct(r["decided"])),
    ("mean moves", lambda r: _fmt_num(r["mean_moves"])),
    ("on recorded views", lambda r: _fmt_pct(r["fidelity"])),
    ("paper", lambda r: _fmt_pct(r["paper"])),
)

_FIDELITY: Final[tuple[_Column, ...]] = (
    ("mode", lambda r: str(r["mode"])),
    ("episodes", lambda r: str(r["episodes"])),
    ("grids", lambda r: str(r["flights"])),
    ("replay", lambda r: _fmt_pct(r["replay_accuracy"])),
    ("closed loop", lambda r: _fmt_pct(r["closed_loop_accuracy"])),
    (
        "replay − closed loop (95% CI)",
        lambda r: f"{100 * r['difference']:+.1f} ({100 * r['ci_low']:+.1f} to"
        f" {100 * r['ci_high']:+.1f})",
    ),
    ("same decision", lambda r: _fmt_pct(r["same_decision"])),
    ("same class", lambda r: _fmt_pct(r["same_class"])),
    ("end divergence", lambda r: f"{r['end_divergence_px']:.1f} px"),
)

_SWEEP: Final[tuple[_Column, ...]] = (
    ("threshold", lambda r: str(r["threshold"])),
    ("accuracy", lambda r: _fmt_pct(r["accuracy"])),
    ("95% CI", lambda r: _interval(r["ci_low"], r["ci_high"])),
    ("decided", lambda r: _fmt_pct(r["decided_share"])),
    ("mean moves", lambda r: f"{r['mean_moves']:.2f}"),
)


def _table(frame: pd.DataFrame, columns: tuple[_Column, ...]) -> Table:
    records = [{str(k): v for k, v in r.items()} for r in frame.to_dict(orient="records")]
    return Table(
        tuple(name for name, _ in columns),
        tuple(tuple(cell(r) for _, cell in columns) for r in records),
    )


def build_page(
    summary: Mapping[str, Any],
    acc: pd.DataFrame,
    per_class: Mapping[str, pd.DataFrame],
    reasons: Mapping[str, Mapping[str, int]],
    sweep: pd.DataFrame | None,
    cfg: Mapping[str, Any],
    verdict: str,
) -> ReportPage:
    """Format the report's numbers for the templates.

    Args:
        summary: What ``summary.json`` holds (title, threshold, class names, comparisons
            with ``difference``, ``ci_low``, ``ci_high`` as fractions).
        acc: The accuracy table, one row per mode (fractions; NaN where not defined).
        per_class: Per mode, :func:`~avlogs.eval.metrics.classification_table` (rows
            classes, a ``recall`` column).
        reasons: Per mode, how many episodes ended for each reason.
        sweep: The active threshold sweep, or None where only one threshold was replayed.
        cfg: The replay config (``run``, ``checkpoint``, ``flights``).
        verdict: The sentence on active vs passive.
    """
    modes = list(per_class)
    classes = list(summary["class_names"])
    all_reasons = sorted({k for r in reasons.values() for k in r})
    comparisons = tuple(
        f"{name}: {100 * c['difference']:+.1f} points (95% CI"
        f" {100 * c['ci_low']:+.1f} to {100 * c['ci_high']:+.1f})"
        for name, c in summary["comparisons"].items()
    )
    return ReportPage(
        title=str(summary["title"]),
        run=str(cfg.get("run")),
        checkpoint=str(cfg.get("checkpoint")),
        classes=", ".join(classes),
        threshold=str(summary["threshold"]),
        n_grids=len(cfg.get("flights", [])),
        accuracy=_table(acc, _ACCURACY),
        verdict=verdict,
        comparisons=comparisons,
        per_class=Table(
            ("class", *modes),
            tuple(
                (c, *(_fmt_pct(float(per_class[m].loc[c, "recall"])) for m in modes))
                for c in classes
            ),
        ),
        reasons=Table(
            ("mode", *all_reasons),
            tuple((m, *(str(n.get(k, 0)) for k in all_reasons)) for m, n in reasons.items()),
        ),
        sweep=None if sweep is None else _table(sweep, _SWEEP),
        fidelity=(
            None
            if not summary.get("fidelity")
            else _table(pd.DataFrame(summary["fidelity"]), _FIDELITY)
        ),
    )


def data_uri(path: Path) -> str:
    """Return the PNG at ``path`` as a ``data:image/png;base64,…`` URI."""
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _render(template: str, page: ReportPage, figures: Mapping[str, str]) -> str:
    return _ENV.get_template(template).render(page=page, figures=dict(figures))


def render_markdown(page: ReportPage, figures: Mapping[str, str]) -> str:
    """Render ``report.md``.

    Args:
        page: The formatted report.
        figures: Figure key (``confusions``, ``curves``, ``sweep``, ``moves``,
            ``strip``) to the image's file name beside ``report.md``; absent keys skip
            their section.
    """
    return _render(_MARKDOWN_TEMPLATE, page, figures)


def render_html(page: ReportPage, figures: Mapping[str, str]) -> str:
    """Render the self-contained ``report.html`` (every text autoescaped).

    Args:
        page: The formatted report.
        figures: Figure key (as for :func:`render_markdown`) to the image's ``data:``
            URI (see :func:`data_uri`).
    """
    return _render(_HTML_TEMPLATE, page, figures)
