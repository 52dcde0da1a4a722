"""The report's account of where its numbers come from: the environment the training run
and the replays ran in (and that they differ), the grids a replay skipped, and the check
of the regenerated embedded data; results without them still report, saying so."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest

from avlogs.io import Manifest, save_manifest
from avlogs.io.contract import CHECK_FILE, CONTRACT, Verdict, save_data_check
from avlogs.replay.results import load_results, save_results
from avlogs.report import build_report
from tests.report.conftest import machine_environment, write_run, write_run_config
from tests.report.test_build import parse_strict, reject_constant, texts

#: The replays' environment in these tests: this machine, with a code-path variable set.
VARIABLES = {"MUJOCO_GL": "egl", "LP_NATIVE_VECTOR_WIDTH": "256"}

#: A training run on another machine: another CPU (with AVX-512), Mesa and numpy.
OTHER_MACHINE = {
    "cpu_model": "Intel(R) Xeon(R) Gold 6338",
    "cpu_flags": ["avx", "avx2", "avx512f", "fma", "sse4_2"],
    "mesa": "23.2.1-1ubuntu3",
    "packages": {"numpy": "2.3.5"},
}

SKIPPED = [
    {"flight": "grid-07", "reason": "no start cell has the whole object in frame"},
    {"flight": "grid-09", "reason": "no start cell has the whole object in frame"},
]


def build(dirs: list[Path], out: Path, **kwargs: Any) -> tuple[dict[str, Any], str, str]:
    """Build the report; return its strict-JSON summary, its Markdown and its HTML text."""
    build_report(dirs, out, n_boot=20, **kwargs)
    summary = json.loads((out / "summary.json").read_text(), parse_constant=reject_constant)
    tree = parse_strict(out / "report.html")
    html = "\n".join(texts(tree, "td") + texts(tree, "p"))
    return summary, (out / "report.md").read_text(), html


def md_row(md: str, name: str) -> str:
    """The Markdown table row that starts with cell ``name``."""
    return next(line for line in md.splitlines() if line.startswith(f"| {name} |"))


def test_environment_shown_and_the_same(make_results, tmp_path: Path):
    env = machine_environment(variables=VARIABLES)
    run = write_run_config(write_run(tmp_path / "run", ("pen", "mug")), environment=env)
    folder = make_results(run=run, environment=env)
    summary, md, html = build([folder], tmp_path / "rep")
    prov = summary["provenance"]
    ((group),) = prov["environments"]  # one environment, for the run and its replays
    assert group["training_runs"] == [str(run)] and group["results"] == [str(folder)]
    record = group["environment"]
    assert record["cpu_model"] == env["cpu_model"] and record["mesa"] == env["mesa"]
    assert record["cpu_flags"] == len(env["cpu_flags"])  # counted, not listed
    assert record["packages"] == env["packages"] and record["variables"] == VARIABLES
    assert prov["environment_differences"] == []
    assert "| environment | the same for the training run and the replays (table below) |" in md
    assert md_row(md, "CPU model") == f"| CPU model | {env['cpu_model'] or '–'} |"
    assert md_row(md, "Mesa") == f"| Mesa | {env['mesa'] or '–'} |"
    for name, version in env["packages"].items():
        assert md_row(md, name) == f"| {name} | {version or 'not installed'} |"
    assert md_row(md, "variables") == "| variables | MUJOCO_GL=egl, LP_NATIVE_VECTOR_WIDTH=256 |"
    flags = md_row(md, "CPU flags")
    assert f"{len(env['cpu_flags'])} flags; SIMD:" in flags
    assert all(f in flags for f in ("avx2", "avx512f") if f in env["cpu_flags"])
    assert "MUJOCO_GL=egl" in html and "the same for the training run" in html
    assert "Environment differs" not in md


def test_environment_difference_is_said_at_the_top(make_results, tmp_path: Path):
    here = machine_environment()
    other = machine_environment(**OTHER_MACHINE)
    run = write_run_config(write_run(tmp_path / "run", ("pen", "mug")), environment=other)
    dirs = [
        make_results(run=run, environment=here, starts="near"),
        make_results(run=run, environment=here, starts="uniform"),
    ]
    summary, md, html = build(dirs, tmp_path / "rep")
    prov = summary["provenance"]
    assert [(len(g["training_runs"]), len(g["results"])) for g in prov["environments"]] == [
        (1, 0),
        (0, 2),
    ]
    differs = prov["environment_differences"]
    assert {"cpu_model", "mesa", "packages.numpy"} <= set(differs)
    assert prov["environments"][0]["environment"]["simd"] == [
        "sse4_2",
        "avx",
        "avx2",
        "fma",
        "avx512f",
    ]
    top = md.splitlines()[4]
    assert "Environment differs between the training run and the replays: CPU model" in top
    assert "Mesa" in top and "numpy" in top
    assert "| environment | training | replays |" in md  # the table's header
    assert md_row(md, "CPU model") == (
        f"| CPU model | {OTHER_MACHINE['cpu_model']} | {here['cpu_model'] or '–'} |"
    )
    assert md_row(md, "numpy") == f"| numpy | 2.3.5 | {here['packages']['numpy']} |"
    assert "5 flags; SIMD: sse4_2, avx, avx2, fma, avx512f" in md_row(md, "CPU flags")
    assert "Environment differs between the training run and the replays" in html


def test_environment_not_recorded(make_results, tmp_path: Path):
    summary, md, _ = build([make_results(legacy=True)], tmp_path / "rep")
    prov = summary["provenance"]
    assert [g["environment"] for g in prov["environments"]] == [None]
    assert prov["environment_differences"] is None and prov["data_checks"] == []
    assert "| environment | not recorded |" in md
    assert "| CPU model |" not in md and "Embedded data" not in md


def test_environment_of_one_side_only(make_results, tmp_path: Path):
    folder = make_results(environment=machine_environment())  # its run recorded none
    summary, md, _ = build([folder], tmp_path / "rep")
    assert summary["provenance"]["environment_differences"] is None
    assert "recorded for the replays only, so the two cannot be compared" in md
    assert md_row(md, "CPU model").startswith("| CPU model | not recorded | ")


def test_skipped_grids_in_summary_and_pages(make_results, tmp_path: Path):
    dirs = [
        make_results(starts="near", skipped=SKIPPED, train_seed=0),
        make_results(starts="near", skipped=SKIPPED[:1], train_seed=1, seed=1),
        make_results(starts="uniform"),
    ]
    summary, md, html = build(dirs, tmp_path / "rep")
    skipped = summary["skipped_flights"]
    assert [(r["starts"], r["flight"], r["results"]) for r in skipped] == [
        ("near", "grid-07", str(dirs[0])),
        ("near", "grid-09", str(dirs[0])),
        ("near", "grid-07", str(dirs[1])),
    ]
    assert {r["reason"] for r in skipped} == {SKIPPED[0]["reason"]}
    line = (
        "2 grids skipped with near (paper's protocol) starts, so no episode was replayed on"
        f" them: grid-07, grid-09 — {SKIPPED[0]['reason']}."
    )
    assert line in md and line in html
    # Beside the headline, before the details of the main start distribution.
    assert md.index("## Headline") < md.index(line) < md.index("## Accuracy details")
    assert "uniform starts, so" not in md  # nothing skipped there


def test_skipped_grids_of_real_replays(replayed: Path, tmp_path: Path):
    folder = tmp_path / "replay"
    shutil.copytree(replayed, folder, ignore=shutil.ignore_patterns("episodes"))
    table, config = load_results(folder)
    (grid,) = set(table["flight"])  # the one grid replayed; the skipped ones are others
    assert grid not in ("mug-grid-2", "pen-grid-0")
    reason = "no start cell qualified"
    skipped = [{"flight": "mug-grid-2", "reason": reason}, {"flight": "pen-grid-0"}, {"x": 1}]
    env = machine_environment()
    save_results(folder, table, config | {"skipped_flights": skipped, "environment": env})
    summary, md, _ = build([folder], tmp_path / "rep")
    assert [r["flight"] for r in summary["skipped_flights"]] == ["mug-grid-2", "pen-grid-0"]
    assert "2 grids skipped with uniform starts" in md
    assert f"mug-grid-2 ({reason}), pen-grid-0." in md  # a malformed item is left out
    replays = [r for r in summary["headline"] if r["mode"] != "offline"]
    assert replays and all(r["flights"] == 1 for r in replays)
    assert md_row(md, "CPU model").startswith("| CPU model | not recorded | ")


def write_check(root: Path, within: dict[str, float]) -> Path:
    """Write ``root``'s data check as the pipeline does: two flights regenerated
    identical, and those of ``within`` within tolerance with their largest |Δ|."""
    verdicts = {
        fid: Verdict(fid, "identical", "ab" * 32, "ab" * 32, 0.0) for fid in ("mug-00", "pen-00")
    } | {
        fid: Verdict(fid, "within_tolerance", "cd" * 32, "ab" * 32, mad)
        for fid, mad in within.items()
    }
    return save_data_check(root, verdicts)


@pytest.mark.parametrize(
    ("within", "spread"),
    [
        ({"mug-01": 1.0, "pen-01": 0.5}, "2 within tolerance (max |Δ| = 1)"),
        ({}, "0 within tolerance (max |Δ| = 0)"),
    ],
    ids=["within-tolerance", "identical"],
)
def test_data_check_line(make_results, tmp_path: Path, within: dict[str, float], spread: str):
    root = tmp_path / "data"
    write_check(root, within)
    run = write_run_config(write_run(tmp_path / "run", ("pen", "mug")), root=root)
    summary, md, html = build([make_results(run=run)], tmp_path / "rep")
    (found,) = summary["provenance"]["data_checks"]
    assert found == {
        "contract": CONTRACT,
        "flights": 2 + len(within),
        "identical": 2,
        "within_tolerance": len(within),
        "max_abs_diff": max(within.values(), default=0.0),
        "file": str(root / CHECK_FILE),
    }
    line = (
        f"Embedded data: {2 + len(within)} flights regenerated, 2 byte-identical, {spread};"
        f" contract: {CONTRACT}."
    )
    assert md.count(line) == 1
    assert md.index(line) < md.index("## Headline")  # at the top
    assert line in html


def test_data_check_found_through_the_manifest(make_results, tmp_path: Path):
    """A run that names only its manifest: the check is in the manifest's data root."""
    manifest = save_manifest(Manifest(entries=(), root="flights"), tmp_path / "m" / "man.yaml")
    write_check(tmp_path / "m" / "flights", {"mug-01": 2.0})
    run = write_run_config(write_run(tmp_path / "run", ("pen", "mug")), manifest=manifest)
    _, md, _ = build([make_results(run=run)], tmp_path / "rep")
    assert "Embedded data: 3 flights regenerated, 2 byte-identical, 1 within tolerance" in md


@pytest.mark.parametrize(
    "content",
    [None, "{not json", json.dumps([1, 2]), json.dumps({"contract": CONTRACT, "entries": {}})],
    ids=["absent", "not-json", "not-an-object", "no-counts"],
)
def test_no_data_check_line_without_a_good_file(make_results, tmp_path: Path, content: Any):
    root = tmp_path / "data"
    root.mkdir()
    if content is not None:
        (root / CHECK_FILE).write_text(content)
    run = write_run_config(write_run(tmp_path / "run", ("pen", "mug")), root=root)
    summary, md, _ = build([make_results(run=run)], tmp_path / "rep")
    assert summary["provenance"]["data_checks"] == []
    assert "Embedded data" not in md
