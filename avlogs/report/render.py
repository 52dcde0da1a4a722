"""Render the report pages from jinja2 templates: ``report.md`` and ``report.html``.

The numbers are formatted once, here, into a :class:`ReportPage` of plain strings; the
two templates in ``avlogs/report/templates/`` only lay them out, so the Markdown and
the HTML page cannot disagree. The HTML template is autoescaped and embeds its images as
``data:`` URIs, so ``report.html`` is one self-contained file.
"""

from __future__ import annotations

import base64
import math
import shlex
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

import jinja2
import pandas as pd

from avlogs.eval.rings import ring_lower_edge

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
    """Everything the report pages show, formatted (percentages, intervals, signs).

    Optional sections are None (or empty) where the results cannot give them: ``rings``
    without start rings, ``moves`` and ``hurting`` without ``steps.parquet``,
    ``ablation`` with one training-data variant, ``seeds_note`` with one seed.
    """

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
    provenance_line: str = ""
    provenance: Table | None = None
    provenance_results: Table | None = None
    headline: Table | None = None
    paper_caveat: str = ""
    verdicts: tuple[tuple[str, tuple[str, ...]], ...] = ()
    seeds_note: str = ""
    main_starts: str = ""
    rings: Table | None = None
    rings_starts: str = ""
    moves: Table | None = None
    flips: str = ""
    hurting: Table | None = None
    ablation: Table | None = None
    sweep_starts: str = ""


def _fmt_pct(x: float | None) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.1f}%"


def _fmt_num(x: float) -> str:
    return "–" if math.isnan(x) else f"{x:.2f}"


def _interval(low: float, high: float) -> str:
    """``38.0%–58.4%``, or ``–`` where the interval is undefined (one grid)."""
    if any(v is None or math.isnan(v) for v in (low, high)):
        return "–"
    return f"{_fmt_pct(low)}–{_fmt_pct(high)}"


def _points(c: Mapping[str, Any], unit: str = "") -> str:
    """A difference in points with its interval: ``+14.7 (95% CI +7.7 to +22.0)``."""
    d, lo, hi = (_num(c[k]) for k in ("difference", "ci_low", "ci_high"))
    if math.isnan(lo) or math.isnan(hi):
        return f"{100 * d:+.1f}{unit} (no interval: one grid)"
    return f"{100 * d:+.1f}{unit} (95% CI {100 * lo:+.1f} to {100 * hi:+.1f})"


#: One column of a formatted table: its header, and how a record makes its cell.
_Column = tuple[str, Callable[[dict[str, Any]], str]]

_ACCURACY: Final[tuple[_Column, ...]] = (
    ("mode", lambda r: str(r["mode"])),
    ("starts", lambda r: str(r["starts"])),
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
    ("replay − closed loop (points)", _points),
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


def _ci_cell(acc: Any, low: Any, high: Any, n: Any = None) -> str:
    """``48.5% (38.0%–58.4%)``; the interval left out where it is NaN (one grid)."""
    text = _fmt_pct(_num(acc))
    if not (math.isnan(_num(low)) or math.isnan(_num(high))):
        text += f" ({_interval(_num(low), _num(high))})"
    return text if n is None else f"{text}, n={n}"


def _num(value: Any) -> float:
    return float("nan") if value is None else float(value)


def _starts_name(starts: str) -> str:
    return f"{starts} (paper's protocol)" if starts == "near" else str(starts)


def _unique(values: Any) -> list[Any]:
    return list(dict.fromkeys(values))


def _headline(summary: Mapping[str, Any]) -> tuple[Table | None, str]:
    """The headline table (rows modes, per start distribution its accuracy, CI and
    seed spread; the paper's number and its caveat) and the note on seeds."""
    records = list(summary.get("headline") or [])
    if not records:
        return None, ""
    starts = _unique(r["starts"] for r in records)
    modes = _unique(
        m for m in ("offline", *summary.get("modes_present", ())) for r in records if r["mode"] == m
    )
    cell = {(r["starts"], r["mode"]): r for r in records}
    many = {st: any((r["seeds"] or 0) > 1 for r in records if r["starts"] == st) for st in starts}
    header: list[str] = ["mode"]
    for st in starts:
        header.append(f"{_starts_name(st)}: accuracy (95% CI)")
        if many[st]:
            header.append(f"{st}: seeds mean ± sd (min–max)")
    header += ["paper", "caveat"]
    rows = []
    for mode in modes:
        row = [mode]
        for st in starts:
            r = cell.get((st, mode))
            row.append("–" if r is None else _ci_cell(r["accuracy"], r["ci_low"], r["ci_high"]))
            if many[st]:
                row.append("–" if r is None else _seed_cell(r))
        paper = next(_num(r["paper"]) for r in records if r["mode"] == mode)
        row += [_fmt_pct(paper), "" if math.isnan(paper) else str(summary["paper_caveat"])]
        rows.append(tuple(row))
    seeds = list(summary.get("seeds") or [])
    note = ""
    if any(many.values()):
        note = (
            f"{len(seeds)} training seeds ({', '.join(str(s) for s in seeds)}): the accuracy"
            " pools their episodes, with the 95% interval of grids resampled; beside it the"
            " mean ± sd (and min–max) of the seeds' own accuracies, which says how much"
            " another training run would move the number."
        )
    return Table(tuple(header), tuple(rows)), note


def _seed_cell(r: Mapping[str, Any]) -> str:
    if (r["seeds"] or 0) < 2:
        return "–"
    mean, sd = _num(r["seed_mean"]), _num(r["seed_sd"])
    return (
        f"{_fmt_pct(mean)} ± {100 * sd:.1f} ({_interval(_num(r['seed_min']), _num(r['seed_max']))})"
        f", {r['seeds']} seeds"
    )


def _rings(records: list[dict[str, Any]] | None) -> Table | None:
    if not records:
        return None
    rings = sorted(_unique(r["start_ring"] for r in records), key=lambda x: (ring_lower_edge(x), x))
    modes = _unique(r["mode"] for r in records)
    cell = {(r["mode"], r["start_ring"]): r for r in records}
    return Table(
        ("mode", *(f"{ring} px" for ring in rings)),
        tuple(
            (
                m,
                *(
                    "–"
                    if (r := cell.get((m, ring))) is None
                    else _ci_cell(r["accuracy"], r["ci_low"], r["ci_high"], r["episodes"])
                    for ring in rings
                ),
            )
            for m in modes
        ),
    )


_MOVES: Final[tuple[_Column, ...]] = (
    ("mode", lambda r: str(r["mode"])),
    ("start ring", lambda r: f"{r['start_ring']} px"),
    ("moves", lambda r: str(r["moves"])),
    ("grids", lambda r: str(r["flights"])),
    (
        "raised p(true) (95% CI)",
        lambda r: _ci_cell(r["improved"], r["improved_ci_low"], r["improved_ci_high"]),
    ),
    ("lowered p(true)", lambda r: _fmt_pct(_num(r["hurt"]))),
    ("mean Δ p(true)", lambda r: f"{_num(r['mean_delta_p_true']):+.3f}"),
    ("top class right → wrong", lambda r: _fmt_pct(_num(r["to_wrong"]))),
    ("wrong → right", lambda r: _fmt_pct(_num(r["to_right"]))),
)

_HURTING: Final[tuple[_Column, ...]] = (
    ("grid", lambda r: str(r["flight"])),
    ("mode", lambda r: str(r["mode"])),
    ("episode", lambda r: str(r["episode"])),
    ("step", lambda r: str(r["step"])),
    (
        "cell from → to",
        lambda r: f"({r['from_ix']}, {r['from_iy']}) → ({r['to_ix']}, {r['to_iy']})",
    ),
    (
        "p(true) before → after",
        lambda r: f"{_num(r['p_true_before']):.2f} → {_num(r['p_true_after']):.2f}",
    ),
    ("Δ p(true)", lambda r: f"{_num(r['delta_p_true']):+.2f}"),
    ("start ring", lambda r: f"{r['start_ring']} px"),
)


def _flips(records: list[dict[str, Any]] | None) -> str:
    """Per mode, the share of all its moves that turned the top class right → wrong."""
    if not records:
        return ""
    parts = []
    for mode in _unique(r["mode"] for r in records):
        rs = [r for r in records if r["mode"] == mode]
        n = sum(int(r["moves"]) for r in rs)
        wrong = sum(_num(r["to_wrong"]) * int(r["moves"]) for r in rs)
        right = sum(_num(r["to_right"]) * int(r["moves"]) for r in rs)
        if n:
            parts.append(
                f"{mode} {_fmt_pct(wrong / n)} right → wrong, {_fmt_pct(right / n)} wrong →"
                f" right (of {n} moves)"
            )
    return "; ".join(parts)


def _ablation(records: list[dict[str, Any]] | None) -> Table | None:
    if not records:
        return None
    variants = _unique(r["variant"] for r in records)
    columns = _unique((r["mode"], r["starts"]) for r in records)
    cell = {(r["variant"], r["mode"], r["starts"]): r for r in records}
    seeds = {r["variant"]: r.get("seeds") for r in records}
    return Table(
        (
            "variant",
            "training seeds",
            *(m if st == "frames" else f"{m}, {st} starts" for m, st in columns),
        ),
        tuple(
            (
                v or "(unnamed)",
                ", ".join(str(x) for x in (seeds.get(v) or ())) or "all",
                *(
                    "–"
                    if (r := cell.get((v, m, st))) is None
                    else _ci_cell(r["accuracy"], r["ci_low"], r["ci_high"])
                    for m, st in columns
                ),
            )
            for v in variants
        ),
    )


def _command(value: Any) -> str:
    return shlex.join(str(v) for v in value) if isinstance(value, list) else "–"


def _provenance(summary: Mapping[str, Any]) -> tuple[str, Table | None, Table | None]:
    """The line at the top, the table of what made the report, and of each folder."""
    prov = summary.get("provenance")
    if not prov:
        return "", None, None
    seeds = ", ".join(str(s) for s in prov["train_seeds"]) or "not recorded"
    manifests = (
        "; ".join(
            f"{m['manifest']} (sha256 {m['manifest_sha256'] or 'not recorded'})"
            for m in prov["manifests"]
        )
        or "not recorded"
    )
    starts = ", ".join(prov["starts"])
    variants = ", ".join(v or "(unnamed)" for v in prov["variants"])
    line = (
        f"avlogs {prov['avlogs_version']}, report made {prov['created']}; training"
        f" seeds {seeds}; training-data variants {variants}; start distributions {starts};"
        f" manifest {manifests}."
    )
    about = Table(
        ("item", "value"),
        (
            ("avlogs version", str(prov["avlogs_version"])),
            ("report made", str(prov["created"])),
            ("report command", _command(prov["command"])),
            ("training seeds", seeds),
            ("training-data variants", variants),
            ("start distributions", starts),
            ("manifest", manifests),
        ),
    )
    folders = Table(
        ("results", "engine", "starts", "seeds", "variant", "made", "avlogs", "command"),
        tuple(
            (
                str(f["folder"]),
                str(f["engine"]),
                ", ".join(f["starts"]),
                ", ".join(str(s) for s in f["train_seeds"]) or "–",
                ", ".join(v or "(unnamed)" for v in f["variants"]),
                str(f["created"] or "–"),
                str(f["avlogs_version"] or "–"),
                _command(f["command"]),
            )
            for f in prov["results"]
        ),
    )
    return line, about, folders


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
        summary: What ``summary.json`` holds (title, threshold, class names, headline,
            verdicts per start distribution, comparisons with ``difference``,
            ``ci_low``, ``ci_high`` as fractions, rings, move effects, ablation,
            provenance); sections it lacks are left out.
        acc: The accuracy table of the main start distribution, one row per mode
            (fractions; NaN where not defined).
        per_class: Per mode, :func:`~avlogs.eval.metrics.classification_table` (rows
            classes, a ``recall`` column).
        reasons: Per mode, how many episodes ended for each reason.
        sweep: The active threshold sweep, or None where only one threshold was replayed.
        cfg: The replay config (``run``, ``checkpoint``, ``flights``).
        verdict: The sentence on active vs passive (main start distribution).
    """
    modes = list(per_class)
    classes = list(summary["class_names"])
    all_reasons = sorted({k for r in reasons.values() for k in r})
    comparisons = tuple(
        f"{name}: {_points(c, ' points')}" for name, c in summary["comparisons"].items()
    )
    headline, seeds_note = _headline(summary)
    line, about, folders = _provenance(summary)
    verdicts = tuple(
        (_starts_name(st), tuple(lines)) for st, lines in (summary.get("verdicts") or {}).items()
    )
    moves = summary.get("move_effects")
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
        provenance_line=line,
        provenance=about,
        provenance_results=folders,
        headline=headline,
        paper_caveat=str(summary.get("paper_caveat", "")),
        verdicts=verdicts,
        seeds_note=seeds_note,
        main_starts=str(summary.get("main_starts", "")),
        rings=_rings(summary.get("rings")),
        rings_starts=str(summary.get("rings_starts") or ""),
        moves=None if not moves else _table(pd.DataFrame(moves), _MOVES),
        flips=_flips(moves),
        hurting=(
            None
            if not summary.get("hurting_moves")
            else _table(pd.DataFrame(summary["hurting_moves"]), _HURTING)
        ),
        ablation=_ablation(summary.get("ablation")),
        sweep_starts=str(summary.get("sweep_starts") or ""),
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
