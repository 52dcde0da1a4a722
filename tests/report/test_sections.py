"""The report's sections built from several small results tables: near and uniform starts
side by side, accuracy by start ring, the per-move analysis, the training-data ablation,
the spread over training seeds, provenance, and modes beyond the built-ins; and a
results folder of an earlier release (none of the new columns) still reports."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from avlogs.eval.moves import hurting_moves, move_effects
from avlogs.replay.results import load_results, load_steps
from avlogs.report import build_report
from avlogs.report.order import PAPER_CAVEAT, order_modes, order_rings, order_starts
from avlogs.report.tables import ABLATION_COLUMNS, HEADLINE_COLUMNS
from tests.report.conftest import RINGS, write_run
from tests.report.test_build import headings, parse_strict, reject_constant, texts


def build(dirs: list[Path], out: Path, **kwargs: Any) -> tuple[dict[str, Any], str]:
    """Build the report; return its strict-JSON summary and its Markdown."""
    build_report(dirs, out, n_boot=50, **kwargs)
    summary = json.loads((out / "summary.json").read_text(), parse_constant=reject_constant)
    parse_strict(out / "report.html")  # valid HTML whatever the sections
    return summary, (out / "report.md").read_text()


def rows_of(summary: dict[str, Any], key: str, **match: Any) -> list[dict[str, Any]]:
    return [r for r in summary[key] if all(r[k] == v for k, v in match.items())]


def test_orders():
    assert order_modes(["zz", "random", "active-plus", "active", "passive", "offline"]) == [
        "offline",
        "passive",
        "active",
        "active-plus",
        "random",
        "zz",
    ]
    assert order_starts(["ring:0-60", "uniform", "near"]) == ["near", "uniform", "ring:0-60"]
    assert order_rings(["240+", "60-120", "0-60", "180-240", "120-180"]) == list(RINGS)


def test_headline_has_near_and_uniform_side_by_side(make_results, tmp_path: Path):
    run = write_run(tmp_path / "run", ("pen", "mug"))
    near = make_results(starts="near", seed=1, run=run, p_correct=0.9, flights=4)
    uniform = make_results(starts="uniform", seed=2, run=run, p_correct=0.3, flights=4)
    summary, md = build([uniform, near], tmp_path / "rep")
    assert summary["main_starts"] == "near"  # the paper's protocol comes first
    assert [r["starts"] for r in summary["headline"]] == ["near"] * 3 + ["uniform"] * 3
    assert all(list(r) == list(HEADLINE_COLUMNS) for r in summary["headline"])
    for folder, starts in ((near, "near"), (uniform, "uniform")):
        table, _ = load_results(folder)
        for mode in ("passive", "active"):
            (row,) = rows_of(summary, "headline", starts=starts, mode=mode)
            t = table[table["mode"] == mode]
            assert row["accuracy"] == pytest.approx(t["correct"].mean())
            assert row["ci_low"] <= row["accuracy"] <= row["ci_high"]
            assert (row["samples"], row["flights"], row["seeds"]) == (len(t), 4, 1)
            assert row["seed_sd"] is None  # one seed: no spread (NaN, null in JSON)
        (off,) = rows_of(summary, "headline", starts=starts, mode="offline")
        assert off["accuracy"] == pytest.approx(4 / 6) and off["paper"] == 0.8432
    # Verdicts per start distribution, each from its own paired comparison.
    assert list(summary["verdicts"]) == ["near", "uniform"]
    for starts in ("near", "uniform"):
        c = summary["comparisons_by_starts"][starts]["active - passive"]
        line = summary["verdicts"][starts][0]
        assert f"{100 * c['difference']:+.1f} points" in line
    assert summary["comparisons"] == summary["comparisons_by_starts"]["near"]
    assert [r["starts"] for r in summary["accuracy"]] == ["frames", "near", "near"]
    header = md.split("## Headline: accuracy by start distribution\n\n")[1].splitlines()[0]
    assert header == (
        "| mode | near (paper's protocol): accuracy (95% CI) | uniform: accuracy (95% CI)"
        " | paper | caveat |"
    )
    assert f"| 95.7% | {PAPER_CAVEAT} |" in md  # the caveat right beside the paper's number
    assert "**near (paper's protocol) starts:** Active" in md
    assert "**uniform starts:** Active" in md


def test_seed_spread_beside_the_pooled_interval(make_results, tmp_path: Path):
    dirs = [make_results(train_seed=s, seed=s, starts="near") for s in (0, 1, 2)]
    summary, md = build(dirs, tmp_path / "rep")
    assert summary["seeds"] == [0, 1, 2]
    tables = [load_results(d)[0] for d in dirs]
    for mode in ("passive", "active"):
        per_seed = [t.loc[t["mode"] == mode, "correct"].mean() for t in tables]
        (row,) = rows_of(summary, "headline", starts="near", mode=mode)
        pooled = pd.concat(tables)
        assert row["accuracy"] == pytest.approx(
            pooled.loc[pooled["mode"] == mode, "correct"].mean()
        )
        assert row["seeds"] == 3
        assert row["seed_mean"] == pytest.approx(np.mean(per_seed))
        assert row["seed_sd"] == pytest.approx(np.std(per_seed, ddof=1))
        assert (row["seed_min"], row["seed_max"]) == pytest.approx((min(per_seed), max(per_seed)))
    assert "near: seeds mean ± sd (min–max)" in md
    assert "3 training seeds (0, 1, 2)" in md
    assert ", 3 seeds |" in md


def test_accuracy_by_ring_table_and_figure(make_results, tmp_path: Path):
    near = make_results(starts="near", seed=1)
    uniform = make_results(starts="uniform", seed=2, modes=("passive", "active", "oracle"))
    summary, md = build([near, uniform], tmp_path / "rep")
    assert summary["rings_starts"] == "uniform"  # uniform starts cover every ring
    table, _ = load_results(uniform)
    rings = summary["rings"]
    assert [(r["mode"], r["start_ring"]) for r in rings] == [
        (m, ring) for m in ("passive", "active", "oracle") for ring in RINGS
    ]
    for r in rings:
        t = table[(table["mode"] == r["mode"]) & (table["start_ring"] == r["start_ring"])]
        assert r["accuracy"] == pytest.approx(t["correct"].mean())
        assert r["episodes"] == len(t) and r["flights"] == 2
    assert "| mode | 0-60 px | 60-120 px | 120-180 px | 180-240 px | 240+ px |" in md
    assert summary["figures"]["rings"] == "rings.png"
    assert (tmp_path / "rep" / "rings.png").is_file()


def test_per_move_table_and_the_moves_that_hurt(make_results, tmp_path: Path):
    folder = make_results(modes=("passive", "active", "random"), steps=True, episodes=8)
    summary, md = build([folder], tmp_path / "rep")
    steps = load_steps(folder)
    assert steps is not None
    expected = move_effects(steps, n_boot=50, seed=0)
    got = pd.DataFrame(summary["move_effects"])
    assert got["mode"].tolist() == sorted(got["mode"], key=["active", "random"].index)
    merged = got.merge(expected, on=["mode", "start_ring"], suffixes=("", "_ref"))
    assert len(merged) == len(expected) > 0
    for col in ("moves", "improved", "hurt", "to_wrong", "to_right"):
        np.testing.assert_allclose(merged[col], merged[f"{col}_ref"])
    worst = hurting_moves(steps, 5)
    assert [r["delta_p_true"] for r in summary["hurting_moves"]] == pytest.approx(
        worst["delta_p_true"].tolist()
    )
    assert "## Per-move analysis" in headings(md) and "### The moves that hurt most" in md
    # The share of right → wrong flips per mode, over all its moves.
    active = got[got["mode"] == "active"]
    share = (active["to_wrong"] * active["moves"]).sum() / active["moves"].sum()
    assert f"active {100 * share:.1f}% right → wrong" in md


def test_ablation_table_per_variant(make_results, tmp_path: Path):
    run = write_run(tmp_path / "run", ("pen", "mug"))
    dirs = [
        make_results(variant=v, starts=st, seed=i, run=run)
        for i, (v, st) in enumerate(
            [
                ("default", "near"),
                ("default", "uniform"),
                ("centred", "near"),
                ("centred", "uniform"),
            ]
        )
    ]
    summary, md = build(dirs, tmp_path / "rep")
    assert summary["main_variant"] == "default"
    ablation = summary["ablation"]
    assert all(list(r) == list(ABLATION_COLUMNS) for r in ablation)
    keys = [(r["variant"], r["mode"], r["starts"]) for r in ablation]
    assert keys == [
        (v, m, st)
        for v in ("default", "centred")
        for m, st in [
            ("offline", "frames"),
            ("passive", "near"),
            ("passive", "uniform"),
            ("active", "near"),
            ("active", "uniform"),
        ]
    ]
    table, _ = load_results(dirs[3])  # centred, uniform
    (row,) = rows_of(summary, "ablation", variant="centred", mode="active", starts="uniform")
    assert row["accuracy"] == pytest.approx(table.loc[table["mode"] == "active", "correct"].mean())
    # The headline shows the default variant only.
    (head,) = rows_of(summary, "headline", starts="near", mode="active")
    t0, _ = load_results(dirs[0])
    assert head["accuracy"] == pytest.approx(t0.loc[t0["mode"] == "active", "correct"].mean())
    assert (
        "| variant | training seeds | offline | passive, near starts | passive, uniform starts |"
        " active, near starts | active, uniform starts |"
    ) in md


def test_provenance_in_summary_and_pages(make_results, tmp_path: Path):
    dirs = [make_results(starts="near", train_seed=3), make_results(starts="uniform", train_seed=4)]
    command = ["avlogs", "report", "a b", "--out", "rep"]
    summary, md = build(dirs, tmp_path / "rep", command=command, created="2025-02-03T04:05:06Z")
    prov = summary["provenance"]
    assert prov["created"] == summary["created"] == "2025-02-03T04:05:06Z"
    assert prov["command"] == command and prov["avlogs_version"] == summary["avlogs_version"]
    assert prov["train_seeds"] == [3, 4] and prov["starts"] == ["near", "uniform"]
    assert prov["manifests"] == [{"manifest": "data/manifest.yaml", "manifest_sha256": "ab" * 32}]
    assert [f["folder"] for f in prov["results"]] == [str(d) for d in dirs]
    first = prov["results"][0]
    assert first["command"] == ["avlogs", "replay", "--starts", "near"]
    assert (first["created"], first["train_seeds"], first["starts"]) == (
        "2025-01-02T03:04:05+00:00",
        [3],
        ["near"],
    )
    assert "| report command | avlogs report 'a b' --out rep |" in md
    assert f"data/manifest.yaml (sha256 {'ab' * 32})" in md.splitlines()[4]  # at the top
    assert headings(md)[-1] == "## Provenance"  # and in full at the bottom


def test_modes_beyond_the_builtins(make_results, tmp_path: Path):
    modes = ("zz-user", "active-plus", "oracle", "active", "passive")
    summary, md = build([make_results(modes=modes)], tmp_path / "rep")
    order = ["passive", "active", "active-plus", "oracle", "zz-user"]
    assert summary["modes_present"] == order
    assert [r["mode"] for r in summary["accuracy"]] == order
    comparisons = summary["comparisons"]
    for mode in ("active-plus", "zz-user"):
        for other in ("passive", "active"):
            assert f"{mode} - {other}" in comparisons
    verdicts = summary["verdicts"]["uniform"]
    assert len(verdicts) == 5 and verdicts[1].startswith("Active-plus ")
    assert verdicts[2].startswith("Active-plus ") and " active" in verdicts[2]
    assert "| active-plus | uniform |" in md
    tree = parse_strict(tmp_path / "rep" / "report.html")
    assert any("Active-plus" in t for t in texts(tree, "p"))


def test_a_folder_of_an_earlier_release_still_reports(make_results, tmp_path: Path):
    folder = make_results(legacy=True)
    summary, md = build([folder], tmp_path / "rep")
    assert summary["main_starts"] == "uniform" and summary["rings"] is None
    assert summary["seeds"] == [] and summary["ablation"] is None
    assert summary["move_effects"] is None and summary["hurting_moves"] is None
    assert [r["mode"] for r in summary["headline"]] == ["passive", "active"]
    prov = summary["provenance"]["results"][0]
    assert prov["created"] is None and prov["command"] is None
    assert "## Accuracy by start ring" not in md and "## Per-move analysis" not in md
    assert "training seeds not recorded" in md


def test_sweep_row_at_the_main_threshold_is_the_main_tables(make_results, tmp_path: Path):
    """One bootstrap: the sweep's row at the main threshold resamples the same grids with
    the same draws as the accuracy table, so both print the same interval."""
    from avlogs.replay.results import save_results

    folder = make_results(modes=("passive", "active"), flights=6, episodes=8, seed=3)
    table, config = load_results(folder)
    other = table[table["mode"] == "active"].assign(threshold=0.5)
    config["sweep"] = [0.5]
    save_results(folder, pd.concat([table, other], ignore_index=True), config)
    summary, _ = build([folder], tmp_path / "rep")
    main = {r["mode"]: r for r in summary["accuracy"]}["active"]
    row = next(r for r in summary["sweep"] if r["threshold"] == main_threshold(summary))
    assert (row["ci_low"], row["ci_high"]) == (main["ci_low"], main["ci_high"])
    assert main["ci_low"] < main["ci_high"]  # a real interval, not a degenerate one


def main_threshold(summary: dict[str, Any]) -> float:
    return float(summary["threshold"])


def test_ablation_compares_the_seeds_every_variant_has(make_results, tmp_path: Path):
    """Three seeds of the default training views against one of the centred: the
    ablation compares seed 0 with seed 0, not three seeds pooled with one."""
    run = write_run(tmp_path / "run", ("pen", "mug"))
    dirs = [make_results(train_seed=s, seed=s, run=run, p_correct=0.2 + 0.3 * s) for s in (0, 1, 2)]
    dirs.append(make_results(variant="centred", train_seed=0, seed=7, run=run))
    summary, _md = build(dirs, tmp_path / "rep")
    (row,) = rows_of(summary, "ablation", variant="default", mode="passive", starts="uniform")
    t0, _ = load_results(dirs[0])
    assert row["seeds"] == [0]
    assert row["accuracy"] == pytest.approx(t0.loc[t0["mode"] == "passive", "correct"].mean())
    (head,) = rows_of(summary, "headline", starts="uniform", mode="passive")
    assert head["seeds"] == 3  # the headline still pools the default's three seeds
