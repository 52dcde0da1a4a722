"""``avlogs replay`` as a whole: the results folder's ``config.json`` names the grids a
start distribution skipped (``skipped_flights``, one stderr line each unless
``--quiet``) and the environment the replay ran in (``environment``)."""

from __future__ import annotations

import json
from importlib import metadata
from pathlib import Path

import pandas as pd

from avlogs.cli.main import main
from avlogs.models import CnnConfig, build_model
from avlogs.models.checkpoint import save_checkpoint
from avlogs.models.run_folder import write_run_config


def _tiny_run(root: Path) -> Path:
    """A run folder as ``avlogs train`` leaves it, with a random CNN (seed 0)."""
    run = root / "run"
    save_checkpoint(run / "checkpoints" / "best", build_model(CnnConfig(), seed=0))
    write_run_config(run, {"data": {"flights": {}, "segmentation": "none"}})
    return run


def _argv(run: Path, out: Path, *flights: Path) -> list[str]:
    argv = ["replay", "--run", str(run), "--flights", *map(str, flights), "--out", str(out)]
    return [*argv, "--mode", "passive,active", "--threshold", "0.9,0.99", "--budget", "2"]


def test_skipped_grids_are_named_in_config_and_on_stderr(
    small_masked_grid, huge_grid, tmp_path, capsys
):
    run, out = _tiny_run(tmp_path), tmp_path / "near"
    argv = [*_argv(run, out, huge_grid, small_masked_grid), "--starts", "near"]
    assert main([*argv, "--episodes-per-grid", "3", "--cache-dir", str(tmp_path / "c")]) == 0
    err = capsys.readouterr().err.splitlines()
    said = [line for line in err if line.startswith("skipped")]
    assert len(said) == 1, err  # once per grid, not per mode and threshold
    assert said[0].startswith("skipped box-grid-huge: no cell holds the whole object")
    config = json.loads((out / "config.json").read_text())
    assert [s["flight"] for s in config["skipped_flights"]] == ["box-grid-huge"]
    assert config["skipped_flights"][0]["reason"] in said[0]
    assert set(pd.read_parquet(out / "results.parquet")["flight"]) == {"box-grid-small"}
    # --quiet: no line, the same record.
    quiet = tmp_path / "quiet"
    argv = [*_argv(run, quiet, huge_grid, small_masked_grid), "--starts", "near", "--quiet"]
    assert main([*argv, "--episodes-per-grid", "3", "--cache-dir", str(tmp_path / "c")]) == 0
    assert capsys.readouterr().err == ""
    again = json.loads((quiet / "config.json").read_text())
    assert again["skipped_flights"] == config["skipped_flights"]


def test_every_grid_skipped_is_one_error_line(huge_grid, tmp_path, capsys):
    run, out = _tiny_run(tmp_path), tmp_path / "near"
    argv = [*_argv(run, out, huge_grid), "--starts", "near", "--episodes-per-grid", "2"]
    assert main([*argv, "--quiet"]) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: Every grid was skipped"), err


def test_config_records_the_environment(small_masked_grid, tmp_path):
    run, out = _tiny_run(tmp_path), tmp_path / "uniform"
    argv = [*_argv(run, out, small_masked_grid), "--episodes-per-grid", "1", "--quiet"]
    assert main(argv) == 0
    config = json.loads((out / "config.json").read_text())
    env = config["environment"]
    assert env["packages"]["numpy"] == metadata.version("numpy")
    assert env["packages"]["torch"] == metadata.version("torch")
    assert {"python", "cpu_model", "cpu_flags", "mesa", "variables"} <= set(env)
    assert config["skipped_flights"] == []
