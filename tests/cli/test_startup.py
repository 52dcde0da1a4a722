"""The command line starts without the heavy libraries; package exports load lazily.

``avlogs --help``, ``--version`` and ``info`` must not import torch, pandas, OpenCV, Ray,
MuJoCo or rerun (each run in a fresh interpreter, so nothing is already loaded). The
times themselves are measured in ``benchmarks/startup.py``, not asserted here.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

from avlogs import _lazy

HEAVY = ("torch", "pandas", "cv2", "mujoco", "rerun", "matplotlib", "scipy", "ray")
PACKAGES = ("eval", "io", "models", "perception", "replay", "report", "sim", "viz")

CHECK = """
import importlib, json, sys
main = importlib.import_module("avlogs.cli.main")
{body}
print(json.dumps(sorted(m for m in {heavy!r} if m in sys.modules)))
"""


def _loaded_after(body: str) -> list[str]:
    code = CHECK.format(body=body, heavy=HEAVY)
    res = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    loaded: list[str] = json.loads(res.stdout.strip().splitlines()[-1])
    return loaded


def test_build_parser_loads_no_heavy_library():
    assert _loaded_after("main.build_parser()") == []


@pytest.mark.parametrize("argv", [["--help"], ["--version"], ["replay", "--help"]])
def test_help_and_version_load_no_heavy_library(argv):
    body = f"""
try:
    main.main({argv!r})
except SystemExit:
    pass
"""
    assert _loaded_after(body) == []


def test_info_loads_no_heavy_library(make_flight):
    path = make_flight(n=5).path
    body = f"assert main.main(['info', '--json', {str(path)!r}]) == 0"
    assert _loaded_after(body) == []


@pytest.mark.parametrize("name", PACKAGES)
def test_lazy_package_exports_every_name(name: str):
    """Every name of ``__all__`` is in the lazy table, resolves, and is the defining
    module's object; the table has nothing ``__all__`` lacks."""
    package = importlib.import_module(f"avlogs.{name}")
    table = _lazy.lazy_names(package.__name__, package.__file__)
    assert set(table) == set(package.__all__)
    for export in package.__all__:
        module, attr = table[export]
        value = getattr(package, export)
        if module == package.__name__:
            assert value is importlib.import_module(f"{module}.{attr}")
        else:
            assert value is getattr(importlib.import_module(module), attr)
    assert set(package.__all__) <= set(dir(package))


def test_lazy_unknown_name_is_an_attribute_error():
    import avlogs.io

    with pytest.raises(AttributeError, match=r"module 'avlogs\.io' has no attribute 'nope'"):
        avlogs.io.nope  # noqa: B018


def test_lazy_names_reads_only_the_type_checking_block(tmp_path: Path):
    init = tmp_path / "__init__.py"
    init.write_text(
        "from typing import TYPE_CHECKING\n"
        "import os\n"
        "if TYPE_CHECKING:\n"
        "    from pkg.a import x, y as z\n"
        "    from . import sub\n"
        "    from .b import w\n"
    )
    assert _lazy.lazy_names("pkg", str(init)) == {
        "x": ("pkg.a", "x"),
        "z": ("pkg.a", "y"),
        "sub": ("pkg", "sub"),
        "w": ("pkg.b", "w"),
    }


def test_submodule_import_keeps_the_export_of_the_same_name():
    """``avlogs.models.train`` is the function even after ``avlogs/models/train.py`` (the
    module of the same name) is imported, as with eager imports."""
    code = (
        "import types, avlogs.models.train, avlogs.models.preprocess\n"
        "import avlogs.models as m\n"
        "assert not isinstance(m.train, types.ModuleType) and callable(m.train)\n"
        "assert not isinstance(m.preprocess, types.ModuleType) and callable(m.preprocess)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
