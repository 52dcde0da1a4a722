"""perception and models stay independent: each imports only itself, types and errors."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "avlogs"
ALLOWED = {"avlogs.types", "avlogs.errors"}


def _avlogs_imports(path: Path) -> set[str]:
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        elif isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        else:
            continue
        found.update(n for n in names if n == "avlogs" or n.startswith("avlogs."))
    return found


@pytest.mark.parametrize("layer", ["perception", "models"])
def test_layer_imports_point_down(layer: str) -> None:
    for path in sorted((PACKAGE / layer).rglob("*.py")):
        for name in _avlogs_imports(path):
            ok = name in ALLOWED or name.startswith(f"avlogs.{layer}")
            assert ok, f"{path.relative_to(PACKAGE.parent)} imports {name}"
