"""``avlogs train`` and ``avlogs eval --mode offline`` end to end, kill/resume, bad input."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import pytest
import torch
from safetensors.torch import load_file

from avlogs.cli.main import main
from avlogs.io import FlightWriter, encode_jpeg
from avlogs.io.manifest import Manifest, ManifestEntry, load_manifest, save_manifest
from avlogs.types import FlightKind, FlightMeta, FlightSource, Split

REPO = Path(__file__).resolve().parents[2]


def _image(label: str, i: int) -> np.ndarray:
    img = np.full((240, 428, 3), 40 + (7 * i) % 50, np.uint8)
    centre = (200 + (i * 13) % 40, 120)
    if label == "pen":
        cv2.rectangle(img, (centre[0] - 90, 110), (centre[0] + 90, 130), (20, 200, 240), -1)
    else:
        cv2.circle(img, centre, 60, (200, 60, 30), -1)
    return img


def write_dataset(root: Path, flights: list[tuple[str, str, Split, int]]) -> Path:
    """Write flights (id, label, split, frames) and their manifest; return the manifest."""
    entries = []
    for fid, label, split, n in flights:
        meta = FlightMeta(fid, label, FlightKind.FREE_FLIGHT, FlightSource.SIM, split=split)
        path = root / "free" / f"{fid}.mcap"
        path.parent.mkdir(parents=True, exist_ok=True)
        with FlightWriter(path, meta) as w:
            for i in range(n):
                w.add_frame(1_000_000_000 + i * 100_000_000, encode_jpeg(_image(label, i)))
        entries.append(
            ManifestEntry(
                fid,
                f"free/{fid}.mcap",
                label,
                f"{label}-00",
                FlightKind.FREE_FLIGHT,
                split,
                0,
                frames=n,
            )
        )
    return save_manifest(
        Manifest(tuple(entries), name="synthetic", classes=("pen", "mug")), root / "manifest.yaml"
    )


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The simulator's ``tiny`` preset (seed 0), rendered once; returns its manifest."""
    out = tmp_path_factory.mktemp("tiny-sim")
    assert main(["simulate", "--preset", "tiny", "--seed", "0", "--out", str(out), "--quiet"]) == 0
    return out / "manifest.yaml"


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("synthetic")
    return write_dataset(
        root,
        [
            ("pen-a", "pen", Split.TRAIN, 40),
            ("mug-a", "mug", Split.TRAIN, 40),
            ("pen-t", "pen", Split.TEST, 6),
            ("mug-t", "mug", Split.TEST, 6),
        ],
    )


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: "), err
    return err[0]


def test_tiny_train_and_offline_eval(
    tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    run = tmp_path / "run"
    cache = tmp_path / "cache"
    args = ["train", "--preset", "tiny", "--manifest", str(tiny), "--out", str(run)]
    assert main([*args, "--cache-dir", str(cache), "--quiet", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["epochs"] == 2 and summary["train_frames"] > 0
    metrics = pd.read_csv(run / "metrics.csv")
    assert metrics["epoch"].tolist() == [1, 2]
    assert {"train_loss", "train_accuracy", "val_loss", "val_accuracy"} <= set(metrics.columns)
    assert (run / "curves.png").stat().st_size > 0
    for name in ("best.safetensors", "best.json", "last.safetensors", "last.optim.safetensors"):
        assert (run / "checkpoints" / name).is_file()
    config = json.loads((run / "config.json").read_text())
    assert config["model"]["class_names"] == ["pen", "mug"] and config["train"]["epochs"] == 2
    assert config["data"]["val_source"] == "held-out"
    # What shaped the numbers: the result-shaping versions and the machine.
    env = config["environment"]
    assert env["packages"]["torch"] == torch.__version__ and env["packages"]["numpy"]
    assert env["python"] and isinstance(env["cpu_flags"], list) and "mesa" in env

    assert main(["eval", "--mode", "offline", "--run", str(run), "--quiet"]) == 0
    assert "offline accuracy" in capsys.readouterr().out
    result = json.loads((run / "eval_offline" / "offline.json").read_text())
    manifest = load_manifest(tiny)
    n_test = sum(
        e.frames
        for e in manifest.entries
        if e.split == Split.TEST and e.kind == FlightKind.FREE_FLIGHT
    )
    assert result["n"] == n_test and np.array(result["confusion"]).sum() == n_test
    assert (run / "eval_offline" / "confusion.png").is_file()
    cm = pd.read_csv(run / "eval_offline" / "confusion.csv", index_col=0)
    assert cm.to_numpy().sum() == n_test and list(cm.index) == ["pen", "mug"]
    assert (
        main(["eval", "--run", str(run), "--checkpoint", "last", "--split", "train", "--json"]) == 0
    )
    assert json.loads(capsys.readouterr().out)["split"] == "train"

    # A corrupted checkpoint: one error line.
    weights = run / "checkpoints" / "best.safetensors"
    weights.write_bytes(weights.read_bytes()[:-10])
    assert main(["eval", "--run", str(run)]) == 2
    assert "is corrupted or from another save" in _error_line(capsys)
    # No val flights in tiny (held out from one flight per class: none).
    assert main(["eval", "--run", str(run), "--split", "val", "--checkpoint", "last"]) == 2
    assert "has no val flights" in _error_line(capsys)


def _train_args(manifest: Path, out: Path, cache: Path) -> list[str]:
    return [
        "train", "--preset", "tiny", "--manifest", str(manifest), "--out", str(out),
        "--cache-dir", str(cache), "--input-size", "107x60", "--epochs", "6",
        "--batch-size", "8", "--threads", "1", "--quiet",
    ]  # fmt: skip


def test_kill_mid_epoch_then_resume_is_exact(synthetic: Path, tmp_path: Path):
    cache = tmp_path / "cache"
    assert main(_train_args(synthetic, tmp_path / "full", cache)) == 0

    cut = tmp_path / "cut"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "avlogs", *_train_args(synthetic, cut, cache)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    marker = cut / "checkpoints" / "last.json"
    deadline = time.monotonic() + 60
    while not marker.is_file() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.read() if proc.stderr else ""
    done = json.loads(marker.read_text())["meta"]["epoch"]
    assert 1 <= done < 6  # killed after the first checkpoint, before the end

    assert main([*_train_args(synthetic, cut, cache), "--resume"]) == 0
    a = load_file(tmp_path / "full" / "checkpoints" / "last.safetensors")
    b = load_file(cut / "checkpoints" / "last.safetensors")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    full = pd.read_csv(tmp_path / "full" / "metrics.csv")
    resumed = pd.read_csv(cut / "metrics.csv")
    cols = ["epoch", "train_loss", "train_accuracy"]
    pd.testing.assert_frame_equal(full[cols], resumed[cols])


def test_resume_with_a_checkpoint_of_another_architecture(
    synthetic: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
):
    cache = tmp_path / "cache"
    base = _train_args(synthetic, tmp_path / "a", cache)
    base[base.index("--epochs") + 1] = "1"
    assert main(base) == 0
    other = [*base]
    other[other.index("--out") + 1] = str(tmp_path / "b")
    other[other.index("--input-size") + 1] = "100x60"
    assert main(other) == 0
    for f in (tmp_path / "b" / "checkpoints").glob("last.*"):
        shutil.copy(f, tmp_path / "a" / "checkpoints" / f.name)
    assert main([*base, "--resume"]) == 2
    assert "is for another architecture" in _error_line(capsys)
    capsys.readouterr()
    assert main([*base]) == 2  # without --resume: refuses to overwrite
    assert "already holds a training run" in _error_line(capsys)


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["--input-size", "8x8"], r"CnnConfig input 8x8 \(HxW\) is too small"),
        (["--input-size", "abc"], r"--input-size 'abc' is not WxH"),
        (["--input-size", "2000x1000"], r"input 2000x1000 \(WxH\) does not fit .* 428x240"),
        (["--threads", "0"], r"argument --threads: expected a whole number in \[1, 256\], got 0"),
        (["--device", "tpu"], "--device 'tpu' is unknown"),
        (["--epochs", "0"], r"argument --epochs: expected a whole number in \[1, 100000\], got 0"),
        (["--lr", "nan"], r"argument --lr: expected a number in \(0, 10\], got nan"),
        (["--seed", "-1"], r"argument --seed: expected a whole number in \[0, 4294967295\]"),
        (["--classes", "pen,pen"], "argument --classes: pen is given twice"),
        (["--classes", "pen,box"], r"labels \['mug'\] are not among the model's classes"),
    ],
)
def test_bad_flags(synthetic: Path, tmp_path: Path, capsys, extra: list[str], match: str):
    args = _train_args(synthetic, tmp_path / "r", tmp_path / "cache")
    assert main([*args, *extra]) == 2
    assert re.search(match, _error_line(capsys))


def test_manifest_without_training_frames(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    manifest = write_dataset(
        tmp_path, [("pen-t", "pen", Split.TEST, 2), ("mug-t", "mug", Split.TEST, 2)]
    )
    assert (
        main(["train", "--manifest", str(manifest), "--out", str(tmp_path / "r"), "--quiet"]) == 2
    )
    assert "has no training frames" in _error_line(capsys)
    assert main(["train", "--out", str(tmp_path / "r"), "--quiet"]) == 2
    assert "Pass --manifest" in _error_line(capsys)
    assert main(["train", "--manifest", str(tmp_path / "none.yaml"), "--quiet"]) == 2
    assert "argument --manifest: no such file or folder" in _error_line(capsys)


def test_eval_bad_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    assert main(["eval", "--run", str(tmp_path / "nothing")]) == 2
    assert "argument --run: no such file or folder" in _error_line(capsys)
    assert main(["eval", "--run", str(tmp_path)]) == 2
    assert "no config.json there" in _error_line(capsys)
    (tmp_path / "config.json").write_text("{}")
    assert main(["eval", "--run", str(tmp_path)]) == 2
    assert "has no data section" in _error_line(capsys)


def test_manifest_of_one_class_is_told_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    manifest = write_dataset(
        tmp_path, [("mug-a", "mug", Split.TRAIN, 2), ("mug-b", "mug", Split.TRAIN, 2)]
    )
    out = tmp_path / "r"
    assert main(["train", "--manifest", str(manifest), "--out", str(out), "--quiet"]) == 2
    line = _error_line(capsys)
    assert "flights of 1 class (['mug']); a classifier needs at least two" in line
    assert "CnnConfig" not in line
