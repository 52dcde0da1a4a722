"""Pick MuJoCo's headless OpenGL backend before :mod:`mujoco` is imported.

MuJoCo reads ``MUJOCO_GL`` once, at import. When the user has not set it, we take Mesa
EGL if a probe renderer works in a subprocess (~0.5 s, once per process tree) and OSMesa
otherwise; both render bit-identical images on the
CPU (DESIGN §7). Import mujoco through
:func:`import_mujoco` so the choice happens first.
"""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
from types import ModuleType
from typing import Final

__all__ = ["GL_BACKENDS", "choose_gl_backend", "import_mujoco"]

#: Backends tried in order, each with the shared library it needs.
GL_BACKENDS: Final = (("egl", "libEGL.so.1"), ("osmesa", "libOSMesa.so.8"))

#: Creates a tiny renderer: a backend counts as working only if this exits 0.
_PROBE: Final = (
    "import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco/>'); "
    "r = mujoco.Renderer(m, 8, 8); r.render(); print('ok')"
)


def _works(name: str) -> bool:
    env = dict(os.environ, MUJOCO_GL=name)
    if name == "osmesa":
        env["PYOPENGL_PLATFORM"] = "osmesa"
    try:
        done = subprocess.run(
            [sys.executable, "-c", _PROBE], env=env, capture_output=True, timeout=60, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return False
    return done.returncode == 0 and b"ok" in done.stdout


def choose_gl_backend() -> str:
    """Set ``MUJOCO_GL`` to the first loadable headless backend unless already set.

    Returns:
        The backend name now in ``MUJOCO_GL`` (``"egl"``, ``"osmesa"``, or the user's).
    """
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        return chosen
    for name, _lib in GL_BACKENDS:
        # Probe in a subprocess: loading libEGL into this process before MuJoCo makes its
        # later gladLoadGL fail, and a loadable library may still not render. The choice
        # goes into os.environ, so spawned workers inherit it without probing again.
        if not _works(name):
            continue
        os.environ["MUJOCO_GL"] = name
        if name == "osmesa":
            os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
        return name
    os.environ["MUJOCO_GL"] = "egl"  # the render call then fails with a clear SimError
    return "egl"


def import_mujoco() -> ModuleType:
    """Choose the backend (see :func:`choose_gl_backend`), then import and return mujoco."""
    choose_gl_backend()
    return importlib.import_module("mujoco")
