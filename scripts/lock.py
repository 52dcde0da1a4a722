"""Re-resolve ``requirements.lock`` from pyproject.toml's ranges and ``requirements.in``.

Runs pip-tools' ``pip-compile`` (with hashes, runtime + ``[dev]`` + ``[ray]``, pip and
setuptools included) into a temporary file, then writes the lock with one line a
package (``name==version --hash=... # via ...``), so a re-lock's diff shows one changed
line per changed package. pip reads either form.

Run: ``make lock`` (it makes the pinned pip-tools environment this needs).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEADER = """\
# avlogs' locked environment: the exact version and hashes of every package that
# `make test`, `make demo`, `make bench`, `make install-check` and CI install
# (runtime, [dev], [ray]; CPython 3.11 on x86-64 Linux, torch's CPU build).
# Made by `make lock` (scripts/lock.py, pip-tools' pip-compile) from pyproject.toml's
# ranges and requirements.in. Do not edit: re-lock, run `make test` and `make demo`,
# commit both (docs/upgrading.md).
"""


def one_line_a_package(text: str) -> list[str]:
    """Join pip-compile's continued lines: each requirement with its hashes and its
    ``# via`` comment on one line; drop pip-compile's own comment header."""
    out: list[str] = []
    current: list[str] = []
    for raw in text.splitlines():
        line = raw.strip()
        if not line:
            continue
        if raw.startswith((" ", "\t")) and current:
            if line.startswith("#"):  # the "# via" annotation of the requirement above
                current.append("  " + line)
            else:
                current.append(" " + line.rstrip("\\").strip())
            continue
        if current:
            out.append("".join(current))
            current = []
        if line.startswith("#"):
            continue
        current = [line.rstrip("\\").strip()]
    if current:
        out.append("".join(current))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--pip-compile", default="pip-compile", help="the pip-compile to run")
    ap.add_argument("--out", type=Path, default=ROOT / "requirements.lock")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "raw.txt"
        cmd = [
            args.pip_compile,
            "--quiet",
            "--generate-hashes",
            "--allow-unsafe",
            "--strip-extras",
            "--extra=dev",
            "--extra=ray",
            "--annotation-style=line",
            "--no-emit-index-url",
            "--no-emit-find-links",
            "--no-header",
            f"--output-file={raw}",
            "pyproject.toml",
            "requirements.in",
        ]
        done = subprocess.run(cmd, cwd=ROOT, check=False)
        if done.returncode != 0:
            print(f"error: pip-compile failed (exit {done.returncode})", file=sys.stderr)
            return done.returncode
        lines = one_line_a_package(raw.read_text())
    tmp_out = args.out.with_suffix(".tmp")
    tmp_out.write_text(HEADER + "\n".join(lines) + "\n")
    tmp_out.replace(args.out)
    print(f"wrote {args.out.name}: {len(lines)} packages")
    return 0


if __name__ == "__main__":
    sys.exit(main())
