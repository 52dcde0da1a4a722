"""Lazy re-exports for package ``__init__`` files (PEP 562).

A package's ``__init__`` lists what it re-exports as ordinary imports inside an
``if TYPE_CHECKING:`` block (so type checkers and readers see them as they are) and ends
with::

    __getattr__, __dir__ = attach(__name__, __file__)

:func:`attach` reads those imports from the file's syntax tree and imports the module
that defines a name only when the name is first used, so ``import avlogs.io`` costs
nothing and ``avlogs --version`` does not load torch, pandas or OpenCV. The same idea as
scientific Python's ``lazy_loader`` (SPEC 1), without the dependency.
"""

from __future__ import annotations

import ast
import importlib
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

__all__ = ["attach", "lazy_names"]


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def lazy_names(package: str, init_file: str) -> dict[str, tuple[str, str]]:
    """Return ``name → (module, attribute)`` for the imports under ``if TYPE_CHECKING:``.

    Relative imports are resolved against ``package``. ``from package import sub``
    (a sub-module of the package itself) maps to ``(package, "sub")``.
    """
    tree = ast.parse(Path(init_file).read_text(encoding="utf-8"), filename=init_file)
    table: dict[str, tuple[str, str]] = {}
    for node in tree.body:
        if not (isinstance(node, ast.If) and _is_type_checking(node.test)):
            continue
        for stmt in node.body:
            if not isinstance(stmt, ast.ImportFrom):
                continue
            module = stmt.module or ""
            if stmt.level:
                base = package.split(".")[: len(package.split(".")) - stmt.level + 1]
                module = ".".join([*base, module] if module else base)
            for alias in stmt.names:
                table[alias.asname or alias.name] = (module, alias.name)
    return table


def attach(package: str, init_file: str) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """Return the module ``__getattr__`` and ``__dir__`` that import names on first use.

    A name that is also the name of a sub-module (``avlogs.models.train``, the function
    of the module ``avlogs/models/train.py``) stays the function: importing a sub-module
    sets the package attribute of its name, which would otherwise shadow it.
    """
    table = lazy_names(package, init_file)
    clashes = {n: attr for n, (mod, attr) in table.items() if mod == f"{package}.{n}"}
    if clashes:
        sys.modules[package].__class__ = _keeping(clashes)

    def __getattr__(name: str) -> object:
        try:
            module, attr = table[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        if module == package:  # a sub-module of the package itself
            value: object = importlib.import_module(f"{package}.{attr}")
        else:
            value = getattr(importlib.import_module(module), attr)
        setattr(sys.modules[package], name, value)  # later lookups skip __getattr__
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(table))

    return __getattr__, __dir__


def _keeping(clashes: dict[str, str]) -> type[ModuleType]:
    """A module class whose sub-module attributes named in ``clashes`` stay the exports."""

    class _Package(ModuleType):
        def __setattr__(self, name: str, value: object) -> None:
            if (
                name in clashes
                and isinstance(value, ModuleType)
                and value.__name__ == f"{self.__name__}.{name}"
            ):
                value = getattr(value, clashes[name])
            super().__setattr__(name, value)

    return _Package
