"""Messages that say what is wrong: one line, the value, what to do — and nothing written.

The flag checks themselves are fuzzed in ``test_cli_fuzz.py``; these are the cases whose
old message pointed the wrong way.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from avlogs.cli.main import main
from avlogs.errors import ReportError
from avlogs.report import build_report


def _error(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    return lines[0]


def _tree(root: Path) -> set[Path]:
    return set(root.rglob("*"))


def test_resume_of_a_folder_that_is_no_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    other = tmp_path / "not-a-run"
    other.mkdir()
    assert main(["train", "--resume", "--out", str(other), "--quiet"]) == 2
    line = _error(capsys)
    assert f"{other} is not a training run to resume (it has no config.json)" in line
    assert "Pass --manifest" not in line
    assert _tree(tmp_path) == {other}


def test_bag_yaml_error_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "metadata.yaml").write_text("rosbag2_bagfile_information:\n  version: [1,\n  x: }\n")
    out = tmp_path / "flight.mcap"
    assert main(["import", str(bag), "--out", str(out)]) == 2
    assert "cannot be read as a rosbag2" in _error(capsys)
    assert not out.exists() and not out.with_name("flight.mcap.partial").exists()


def test_report_bootstrap_zero_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    results = tmp_path / "results"
    results.mkdir()
    out = tmp_path / "report"
    assert main(["report", str(results), "--out", str(out), "--bootstrap", "0"]) == 2
    line = _error(capsys)
    assert "argument --bootstrap: expected a whole number in [100, 100000], got 0" in line
    assert "damaged" not in line
    assert not out.exists()
    with pytest.raises(ReportError, match=r"n_boot \(--bootstrap\) must be a positive int"):
        build_report([results], out, n_boot=0)
    assert not out.exists()


def test_report_refuses_a_missing_run_and_a_folder_twice(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    results = tmp_path / "results"
    results.mkdir()
    out = tmp_path / "report"
    assert main(["report", str(results), "--out", str(out), "--run", str(tmp_path / "no")]) == 2
    assert "argument --run: no such file or folder" in _error(capsys)
    twice = [str(results), str(tmp_path / "." / "results")]
    assert main(["report", *twice, "--out", str(out)]) == 2
    assert "is given twice" in _error(capsys)
    with pytest.raises(ReportError, match="is given twice"):
        build_report([results, results], out)
    with pytest.raises(ReportError, match="is not a folder; pass --run"):
        build_report([results], out, run_dir=tmp_path / "no")
    assert not out.exists()


def test_an_os_error_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    """What the checks cannot foresee (here a folder that turns into a file between the
    check and the write is simulated by a flight path that is a folder) is one line."""
    folder = tmp_path / "x.mcap"
    folder.mkdir()
    assert main(["info", str(folder)]) == 2
    assert "Traceback" not in _error(capsys)
