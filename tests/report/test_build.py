"""The report from real replays: valid, self-contained HTML; Markdown with every section;
numbers that agree with the results table; every error path with its message."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import html5lib
import numpy as np
import pandas as pd
import pytest

from avlogs.errors import ReportError
from avlogs.replay.results import load_results
from avlogs.report import PAPER_ACCURACY, build_report
from avlogs.report.tables import ACCURACY_COLUMNS
from tests.report.conftest import MAIN_THRESHOLD, SWEEP_THRESHOLD, write_run

XHTML = "{http://www.w3.org/1999/xhtml}"

#: Every section of a report with an offline evaluation, curves, a sweep and episodes.
ALL_SECTIONS = [
    "## Headline: accuracy by start distribution",
    "## Accuracy details (uniform starts)",
    "## Accuracy by start ring (uniform starts)",
    "## Confusion matrices (rows true, columns predicted)",
    "## Per-class recall (uniform starts)",
    "## Why episodes ended (uniform starts)",
    "## Training curves",
    "## Threshold sweep (active, uniform starts)",
    "## Moves",
    "## An active episode (salient region circled, move as an arrow)",
    "## Provenance",
]

#: Figures of that report.
ALL_FIGURES = ("confusions", "rings", "curves", "sweep", "moves", "strip")


def parse_strict(path: Path) -> Any:
    """Parse ``path`` with html5lib's strict parser (raises on any parse error)."""
    with path.open("rb") as f:
        return html5lib.HTMLParser(strict=True).parse(f)


def headings(md: str) -> list[str]:
    return [line for line in md.splitlines() if line.startswith("#")]


def texts(tree: Any, tag: str) -> list[str]:
    return ["".join(e.itertext()) for e in tree.iter(f"{XHTML}{tag}")]


@pytest.fixture(scope="module")
def report(replayed: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("built")
    html = build_report([replayed], out, n_boot=100, title="A <b>tiny</b> & real report")
    assert html == out / "report.html"
    return out


def test_html_is_valid_and_self_contained(report: Path):
    tree = parse_strict(report / "report.html")
    summary = json.loads((report / "summary.json").read_text())
    images = [e.get("src") for e in tree.iter(f"{XHTML}img")]
    assert len(images) == len(summary["figures"]) == len(ALL_FIGURES)
    assert all(src.startswith("data:image/png;base64,") for src in images)
    assert not [e for e in tree.iter() if e.get("href")]  # nothing to fetch
    # List items sit in a list; tables have a head and a body.
    parents = {child: parent for parent in tree.iter() for child in parent}
    items = list(tree.iter(f"{XHTML}li"))
    assert len(items) == len(summary["comparisons"]) == 3
    assert all(parents[li].tag == f"{XHTML}ul" for li in items)
    tables = list(tree.iter(f"{XHTML}table"))
    # headline, details, rings, recall, end reasons, sweep, provenance and its folders
    assert len(tables) == 8
    assert all(len(t.findall(f"{XHTML}thead/{XHTML}tr/{XHTML}th")) > 1 for t in tables)


def test_html_escapes_text(report: Path):
    tree = parse_strict(report / "report.html")
    assert texts(tree, "title") == texts(tree, "h1") == ["A <b>tiny</b> & real report"]
    assert not list(tree.find(f".//{XHTML}h1"))  # the title's tags stayed text
    raw = (report / "report.html").read_text()
    assert "A &lt;b&gt;tiny&lt;/b&gt; &amp; real report" in raw


def test_markdown_has_every_section_and_the_html_the_same(report: Path):
    md = (report / "report.md").read_text()
    assert headings(md) == ["# A <b>tiny</b> & real report", *ALL_SECTIONS]
    tree = parse_strict(report / "report.html")
    assert texts(tree, "h2") == [h.removeprefix("## ") for h in ALL_SECTIONS]
    for name in ALL_FIGURES:
        assert f"]({name}.png)" in md and (report / f"{name}.png").is_file()
    assert "\n\n\n" not in md and md.endswith("|\n")


def test_numbers_agree_with_the_results(replayed: Path, report: Path):
    table, _ = load_results(replayed)
    at_main = table[np.isclose(table["threshold"], MAIN_THRESHOLD)]
    summary = json.loads((report / "summary.json").read_text())
    rows = {r["mode"]: r for r in summary["accuracy"]}
    assert list(rows) == ["offline", "passive", "active", "random", "oracle"]
    assert all(list(r) == list(ACCURACY_COLUMNS) for r in rows.values())
    assert rows["offline"]["accuracy"] == pytest.approx(4 / 6)
    assert (rows["offline"]["samples"], rows["offline"]["flights"]) == (6, 2)
    assert rows["offline"]["mean_moves"] is None  # NaN in the table, null in strict JSON
    md = (report / "report.md").read_text()
    for mode in ("passive", "active", "random", "oracle"):
        t = at_main[at_main["mode"] == mode]
        r = rows[mode]
        assert r["accuracy"] == pytest.approx(t["correct"].mean())
        assert r["samples"] == len(t) == 4 and r["flights"] == 1
        assert r["decided"] == pytest.approx(t["decided"].mean())
        assert r["mean_moves"] == pytest.approx(t["moves"].mean())
        assert r["paper"] == PAPER_ACCURACY.get(mode)  # None where the paper has none
        assert f"| {mode} | uniform | {100 * r['accuracy']:.1f}% |" in md
        assert summary["end_reasons"][mode] == t["end_reason"].value_counts().to_dict()
    assert [r["threshold"] for r in summary["sweep"]] == [SWEEP_THRESHOLD, MAIN_THRESHOLD]
    assert summary["sweep"][1]["accuracy"] == pytest.approx(rows["active"]["accuracy"])


def reject_constant(token: str) -> Any:
    raise ValueError(f"summary.json holds the non-standard JSON token {token}")


def test_summary_json_is_strict_json(report: Path):
    text = (report / "summary.json").read_text()
    summary = json.loads(text, parse_constant=reject_constant)  # no NaN/Infinity tokens
    offline = next(r for r in summary["accuracy"] if r["mode"] == "offline")
    assert offline["decided"] is None and offline["mean_moves"] is None
    assert [p.name for p in report.iterdir() if p.name.startswith(".")] == []  # no temp files


def test_report_of_tables_escapes_and_skips_absent_sections(make_results, tmp_path: Path):
    results = make_results(modes=("passive",))
    build_report([results], tmp_path / "rep", n_boot=50, title="passive <only>")
    md = (tmp_path / "rep" / "report.md").read_text()
    assert headings(md) == [
        "# passive <only>",
        "## Headline: accuracy by start distribution",
        "## Accuracy details (uniform starts)",
        "## Accuracy by start ring (uniform starts)",
        "## Confusion matrices (rows true, columns predicted)",
        "## Per-class recall (uniform starts)",
        "## Why episodes ended (uniform starts)",
        "## Provenance",
    ]
    assert "**Active and passive were not both replayed.**" in md
    tree = parse_strict(tmp_path / "rep" / "report.html")
    assert texts(tree, "h1") == ["passive <only>"] and not list(tree.iter(f"{XHTML}ul"))
    table, _ = load_results(results)
    summary = json.loads((tmp_path / "rep" / "summary.json").read_text())
    assert summary["accuracy"][0]["accuracy"] == pytest.approx(table["correct"].mean())


def test_errors(make_results, tmp_path: Path):
    with pytest.raises(ReportError, match=r"No results to report; pass the folders"):
        build_report([], tmp_path / "rep")
    a = make_results(seed=0)
    b = make_results(seed=1, class_names=("box", "circle"))
    with pytest.raises(ReportError, match=r"use classes \['box', 'circle'\], but .* use"):
        build_report([a, b], tmp_path / "rep")
    run = write_run(tmp_path / "run", ("pen", "box"))
    with pytest.raises(ReportError, match=r"names classes \['box'\] that the replays do not"):
        build_report([a], tmp_path / "rep", run_dir=run)
    (run / "eval_offline" / "predictions.csv").write_text("flight_id,true\nf0,pen\n")
    with pytest.raises(ReportError, match=r"The offline evaluation in .* is damaged"):
        build_report([a], tmp_path / "rep", run_dir=run)


def test_episode_that_cannot_be_drawn(replayed: Path, tmp_path: Path):
    copy = tmp_path / "replay"
    shutil.copytree(replayed, copy, ignore=shutil.ignore_patterns("episodes"))
    (copy / "episodes").mkdir()
    (copy / "episodes" / "g-active-0000.mcap").write_bytes(b"not an mcap")
    with pytest.raises(ReportError, match=r"Episode .*g-active-0000.mcap cannot be drawn"):
        build_report([copy], tmp_path / "rep", n_boot=20)


def test_accuracy_table_columns_are_the_constant(make_results, tmp_path: Path):
    build_report([make_results()], tmp_path / "rep", n_boot=20)
    summary = json.loads((tmp_path / "rep" / "summary.json").read_text())
    frame = pd.DataFrame(summary["accuracy"])
    assert list(frame.columns) == list(ACCURACY_COLUMNS)
    assert frame["mode"].tolist() == ["passive", "active"]
