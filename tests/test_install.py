"""Installed from its wheel (not editable), in another folder, the package has all it reads.

The wheel is built from a copy of the sources (so the build leaves nothing in the
checkout) and installed with ``pip install --no-deps --target``; a subprocess with that
folder first on ``sys.path`` finds the embedded manifest and the report templates there,
regenerates a flight of the embedded manifest, and runs ``avlogs pipeline --preset tiny``
with the installed console script. ``scripts/install_check.py`` does the same in a fresh
virtual environment, dependencies included.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from avlogs.io.manifest import embedded_manifest, load_manifest
from avlogs.types import FlightKind

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "avlogs"

#: Run in the installed copy: where it imports from and what it finds (printed as JSON).
PROBE = """
import json, sys
from importlib import resources
import avlogs
from avlogs.cli.stages import DEMO_MANIFEST
from avlogs.io.manifest import embedded_manifest, load_manifest
from avlogs.report.render import _ENV
m = load_manifest(embedded_manifest())
print(json.dumps({
    "package": avlogs.__file__,
    "manifest": str(embedded_manifest()),
    "demo_manifest": str(DEMO_MANIFEST),
    "flights": len(m.entries),
    "templates": sorted(_ENV.list_templates()),
    "typed": resources.files("avlogs").joinpath("py.typed").is_file(),
}))
"""


def _files(folder: Path) -> set[str]:
    return {
        p.relative_to(folder).as_posix()
        for p in folder.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts
    }


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    src = tmp_path_factory.mktemp("src")
    shutil.copytree(PACKAGE, src / "avlogs", ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    out = tmp_path_factory.mktemp("wheel")
    cmd = [sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "--no-build-isolation"]
    res = subprocess.run(
        [*cmd, "-q", "-w", str(out)], capture_output=True, text=True, timeout=300, check=False
    )
    assert res.returncode == 0, res.stderr[-3000:]
    (whl,) = out.glob("avlogs-*.whl")
    return whl


@pytest.fixture(scope="module")
def installed(wheel: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    target = tmp_path_factory.mktemp("site")
    cmd = [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target)]
    res = subprocess.run(
        [*cmd, str(wheel)], capture_output=True, text=True, timeout=300, check=False
    )
    assert res.returncode == 0, res.stderr[-3000:]
    return target


def _env(target: Path) -> dict[str, str]:
    # PYTHONPATH comes before site-packages, where the checkout's editable install is.
    return {**os.environ, "PYTHONPATH": str(target)}


def test_wheel_carries_every_data_file(wheel: Path):
    names = set(zipfile.ZipFile(wheel).namelist())
    data = {f"avlogs/{n}" for n in _files(PACKAGE) if not n.endswith((".py", ".pyc"))}
    assert {"avlogs/data/manifest.yaml", "avlogs/py.typed"} <= data
    assert data <= names, sorted(data - names)
    sources = {f"avlogs/{n}" for n in _files(PACKAGE) if n.endswith(".py")}
    assert sources <= names, sorted(sources - names)


def test_installed_copy_finds_manifest_and_templates(installed: Path, tmp_path: Path):
    res = subprocess.run(
        [sys.executable, "-c", PROBE],
        cwd=tmp_path,
        env=_env(installed),
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    found = json.loads(res.stdout)
    package = installed / "avlogs"
    assert Path(found["package"]).parent == package  # not the checkout's editable copy
    assert Path(found["manifest"]) == package / "data" / "manifest.yaml"
    assert found["demo_manifest"] == found["manifest"]
    assert found["flights"] == len(load_manifest(embedded_manifest()).entries)
    assert found["templates"] == ["report.html.j2", "report.md.j2"]
    assert found["typed"]


def test_installed_pipeline_runs_from_another_folder(installed: Path, tmp_path: Path):
    before = _files(installed / "avlogs")
    avlogs = [str(installed / "bin" / "avlogs")]
    run = {"cwd": tmp_path, "env": _env(installed), "capture_output": True, "text": True}
    # The demo's first stage, from the installed manifest: one flight, its sha256 checked.
    manifest = installed / "avlogs" / "data" / "manifest.yaml"
    free = min(
        (e for e in load_manifest(manifest).entries if e.kind is FlightKind.FREE_FLIGHT),
        key=lambda e: e.frames,
    )
    sim = [*avlogs, "simulate", "--manifest", str(manifest), "--out", "flights", "--quiet"]
    res = subprocess.run([*sim, "--only", free.flight_id], timeout=300, check=False, **run)
    assert res.returncode == 0, res.stderr[-3000:]
    assert (tmp_path / "flights" / free.path).is_file()
    # Without --out its data root would be inside the package: refused, nothing written.
    sim_here = [*avlogs, "simulate", "--manifest", str(manifest), "--only", free.flight_id]
    res = subprocess.run(sim_here, timeout=120, check=False, **run)
    assert res.returncode == 2 and "lies inside the avlogs package" in res.stderr
    pipeline = [*avlogs, "pipeline", "--preset", "tiny", "--out", "tiny", "--workers", "1"]
    res = subprocess.run([*pipeline, "--quiet"], timeout=600, check=False, **run)
    assert res.returncode == 0, res.stderr[-3000:]
    report = tmp_path / "tiny" / "report"
    assert (report / "report.html").is_file() and (report / "report.md").is_file()
    assert _files(installed / "avlogs") == before
