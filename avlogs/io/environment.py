"""What a run ran on: the versions and the machine that shape its numbers.

Rendered pixels depend on Mesa's llvmpipe and the CPU features its JIT uses (docs/sim.md,
"Regeneration across machines"); training and inference on torch and numpy; decoding on
OpenCV. :func:`describe_environment` collects these once per process, and every run
writes them into its ``config.json`` (key ``environment``) and the report's provenance.
Nothing here fails: a fact that cannot be read is ``None``.
"""

from __future__ import annotations

import functools
import os
import platform
import shutil
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any, Final

__all__ = ["RESULT_PACKAGES", "describe_environment"]

#: Installed distributions whose versions shape results (import name is not asked for:
#: the distribution's own version is what the lock file pins).
RESULT_PACKAGES: Final = (
    "torch",
    "numpy",
    "opencv-python-headless",
    "mujoco",
    "pandas",
    "pyarrow",
    "mcap",
    "rosbags",
)

#: Environment variables that change the renderer's or the math libraries' code path.
_PATH_VARIABLES: Final = (
    "MUJOCO_GL",
    "GALLIUM_DRIVER",
    "GALLIUM_NOSSE",
    "GALLIUM_OVERRIDE_CPU_CAPS",
    "LP_NATIVE_VECTOR_WIDTH",
    "LIBGL_ALWAYS_SOFTWARE",
    "NPY_DISABLE_CPU_FEATURES",
    "OPENCV_CPU_DISABLE",
    "OPENBLAS_CORETYPE",
    "OMP_NUM_THREADS",
)

#: Debian/Ubuntu packages that carry the Mesa driver MuJoCo renders with.
_MESA_PACKAGES: Final = ("libgl1-mesa-dri", "libegl-mesa0", "libosmesa6")


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _cpu(cpuinfo: str) -> tuple[str | None, list[str]]:
    model: str | None = None
    flags: list[str] = []
    for line in cpuinfo.splitlines():
        key, _, value = line.partition(":")
        key = key.strip()
        if key == "model name" and model is None:
            model = value.strip()
        elif key in ("flags", "Features") and not flags:
            flags = sorted(value.split())
        if model is not None and flags:
            break
    return model, flags


def _mesa_version() -> str | None:
    """Mesa's version from the system's package database, where there is one."""
    query = shutil.which("dpkg-query")
    if query is None:
        return None
    for package in _MESA_PACKAGES:
        try:
            done = subprocess.run(
                [query, "-W", "-f=${Version}", package],
                capture_output=True,
                text=True,
                timeout=10,
                check=False,
            )
        except (OSError, subprocess.SubprocessError):
            return None
        if done.returncode == 0 and done.stdout.strip():
            return done.stdout.strip()
    return None


@functools.cache
def _describe() -> dict[str, Any]:
    try:
        cpuinfo = Path("/proc/cpuinfo").read_text(errors="replace")
    except OSError:
        cpuinfo = ""
    model, flags = _cpu(cpuinfo)
    return {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "cpu_model": model or platform.processor() or None,
        "cpu_flags": flags,
        "cpu_count": os.cpu_count(),
        "mesa": _mesa_version(),
        "packages": {name: _version(name) for name in RESULT_PACKAGES},
        "variables": {k: os.environ[k] for k in _PATH_VARIABLES if k in os.environ},
    }


def describe_environment() -> dict[str, Any]:
    """The machine and the result-shaping versions, JSON-ready (a fresh copy per call).

    Returns:
        ``python``, ``platform``, ``machine``, ``cpu_model``, ``cpu_flags`` (sorted list),
        ``cpu_count``, ``mesa`` (the Mesa package's version, ``None`` where no package
        database tells), ``packages`` (distribution → version or ``None`` when not
        installed, for :data:`RESULT_PACKAGES`) and ``variables`` (the set environment
        variables among those that change a renderer's or math library's code path).
    """
    info = _describe()
    return {
        **info,
        "cpu_flags": list(info["cpu_flags"]),
        "packages": dict(info["packages"]),
        "variables": dict(info["variables"]),
    }
