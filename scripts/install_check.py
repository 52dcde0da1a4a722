"""Install avlogs as a user would, into a fresh virtual environment, and run the pipeline.

Steps, each timed: create a virtual environment in a temporary folder; install exactly
the lock file (``--lock requirements.lock``: ``pip install --require-hashes --no-deps``);
``pip install --no-deps .`` (not editable) of a copy of the files a clone of this
checkout has (git's tracked and not-ignored files, so no ``build/`` or ``.venv/`` leaks
in); ``pip check`` (the lock satisfies pyproject.toml's dependencies); check that ``avlogs`` is
imported from that environment; then ``avlogs pipeline --preset tiny --out DIR`` in a
folder outside the checkout. Exits 0 when the report was written. The simulator's Mesa
libraries must be installed (``make sysdeps``).

Run: ``make install-check`` (or ``python3 scripts/install_check.py [--keep | --work DIR]``).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _step(name: str, cmd: list[str], cwd: Path, env: dict[str, str], times: dict[str, float]):
    print(f"== {name}: {' '.join(cmd)}", flush=True)
    t0 = time.monotonic()
    res = subprocess.run(cmd, cwd=cwd, env=env, check=False)
    times[name] = time.monotonic() - t0
    print(f"   ({times[name]:.0f} s)", flush=True)
    if res.returncode != 0:
        raise SystemExit(f"error: {name} failed with exit status {res.returncode}")


def copy_clone(dest: Path) -> Path:
    """Copy the files a clone of this checkout would have (plus new, not-ignored ones)."""
    listed = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        check=True,
    ).stdout.decode()
    for rel in filter(None, listed.split("\0")):
        src = ROOT / rel
        if src.is_file():  # a tracked file deleted in the work tree is not copied
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    return dest


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument(
        "--lock", type=Path, default=ROOT / "requirements.lock", help="the lock file to install"
    )
    ap.add_argument("--python", default=sys.executable, help="interpreter for the venv")
    ap.add_argument(
        "--work", type=Path, default=None, help="folder to work in, kept (default: a temporary one)"
    )
    ap.add_argument("--keep", action="store_true", help="keep the temporary work folder")
    args = ap.parse_args()
    work = Path(args.work or tempfile.mkdtemp(prefix="avlogs-install-")).resolve()
    work.mkdir(parents=True, exist_ok=True)
    venv, elsewhere = work / "venv", work / "elsewhere"
    elsewhere.mkdir(exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    python = str(venv / "bin" / "python")
    times: dict[str, float] = {}
    t0 = time.monotonic()
    try:
        src = copy_clone(work / "src")
        _step("venv", [args.python, "-m", "venv", str(venv)], work, env, times)
        lock = ["--require-hashes", "--no-deps", "-r", str(args.lock.resolve())]
        _step("lock", [python, "-m", "pip", "install", "-q", *lock], work, env, times)
        own = ["--no-deps", "--no-build-isolation", "."]
        _step("install", [python, "-m", "pip", "install", "-q", *own], src, env, times)
        _step("check", [python, "-m", "pip", "check"], src, env, times)
        probe = (
            "import sys, avlogs; from avlogs.io.manifest import embedded_manifest;"
            f" assert avlogs.__file__.startswith({str(venv)!r}), avlogs.__file__;"
            " assert embedded_manifest().is_file(); print(avlogs.__file__)"
        )
        _step("import", [python, "-c", probe], elsewhere, env, times)
        out = elsewhere / "tiny"
        pipeline = [str(venv / "bin" / "avlogs"), "pipeline", "--preset", "tiny"]
        _step("pipeline", [*pipeline, "--out", str(out), "--quiet"], elsewhere, env, times)
        page = out / "report" / "report.html"
        if not page.is_file():
            raise SystemExit(f"error: the pipeline finished but {page} is missing")
        done = "the lock and `pip install --no-deps .` into a fresh venv"
        print(f"OK: {done}; the tiny pipeline wrote {page}")
    finally:
        total = time.monotonic() - t0
        print("times: " + ", ".join(f"{k} {v:.0f} s" for k, v in times.items()), flush=True)
        print(f"total {total:.0f} s; work folder {work}", flush=True)
        if args.work is None and not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
