"""Lazy access to the optional rerun SDK and its bundled command-line tool."""

from __future__ import annotations

import importlib
import os
import shutil
import sys
from pathlib import Path
from typing import Any, Final

from avlogs.errors import ViewError

__all__ = ["INSTALL_HINT", "import_rerun", "rerun_cli"]

#: How to get the SDK the viewer needs.
INSTALL_HINT: Final = (
    "Install it with `pip install 'rerun-sdk>=0.41,<0.42'` (a dependency of avlogs; reinstalling"
    " avlogs brings it back)."
)


def import_rerun() -> tuple[Any, Any]:
    """Import ``rerun`` and ``rerun.blueprint`` on first use.

    Returns:
        The ``rerun`` module and its ``blueprint`` submodule.

    Raises:
        ViewError: The rerun SDK is not installed (or fails to import).
    """
    try:
        rr = importlib.import_module("rerun")
        rrb = importlib.import_module("rerun.blueprint")
    except ImportError as err:
        raise ViewError(
            f"The rerun SDK is needed to write recordings but cannot be imported ({err})."
            f" {INSTALL_HINT}"
        ) from err
    return rr, rrb


def rerun_cli() -> Path:
    """Find the ``rerun`` executable shipped with the SDK (beside Python, else on PATH).

    Raises:
        ViewError: No ``rerun`` executable is found.
    """
    exe = "rerun.exe" if os.name == "nt" else "rerun"
    beside = Path(sys.executable).parent / exe
    if beside.is_file():
        return beside
    found = shutil.which(exe)
    if found:
        return Path(found)
    raise ViewError(
        f"The `rerun` command-line tool is not beside {sys.executable} nor on PATH; it is"
        f" needed to merge several recordings into one file. {INSTALL_HINT}"
    )
