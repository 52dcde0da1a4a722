"""Controllers of one's own: load a class named by a spec, check it, name it.

A spec is ``package.module:ClassName`` (imported like ``import package.module``: the
module must be installed or on ``PYTHONPATH``) or ``path/to/file.py:ClassName`` (the
file is loaded by path; :func:`resolve_controller` stores its absolute path). The class
is called with no arguments and its instance must satisfy the
:class:`~avlogs.replay.controllers.Controller` protocol: a ``name`` (the results'
``mode``: a short name, not a built-in mode), ``reset(rng)`` and ``act(obs)``; an
optional ``stops_at_threshold`` is a bool.

:func:`resolve_controller` runs once where the experiment is set up (the command
line); it returns a :class:`ControllerSpec`, whose ``spec`` string is what a
:class:`~avlogs.replay.run.ReplayConfig` carries to the workers, which rebuild the
controller with :func:`load_controller` (a string pickles; a class may not).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any, Final, cast

from avlogs.errors import ReplayError
from avlogs.replay.controllers import Controller
from avlogs.replay.modes import MODES

__all__ = [
    "SPEC_FORMS",
    "ControllerSpec",
    "check_spec",
    "load_controller",
    "resolve_controller",
]

#: What a spec looks like, for messages.
SPEC_FORMS: Final = "package.module:ClassName or path/to/file.py:ClassName"
#: A controller's name: it becomes the results' ``mode`` and part of saved episodes'
#: file names, and ``--mode`` lists are comma lists.
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}")
_SHOWN = 200  # characters of a hostile spec shown in a message

#: Modules loaded from files: (absolute path, mtime_ns, size) → module. A worker
#: replaying many grids loads the file once.
_FILES: dict[tuple[str, int, int], ModuleType] = {}


@dataclass(frozen=True, slots=True)
class ControllerSpec:
    """A user controller, resolved.

    Attributes:
        spec: ``package.module:ClassName`` or ``/absolute/path/file.py:ClassName``.
        name: The controller's ``name``: its ``mode`` in the results table.
    """

    spec: str
    name: str


def _show(text: str) -> str:
    return repr(text if len(text) <= _SHOWN else text[:_SHOWN] + "...")


def _fail(spec: str, what: str) -> ReplayError:
    what = " ".join(part.strip() for part in what.splitlines() if part.strip())
    return ReplayError(f"Controller {_show(spec)}: {what}; expected {SPEC_FORMS}.")


def _split(spec: str) -> tuple[str, str, bool]:
    """(module or path, attribute, is a path) of ``spec``, checking its form only."""
    where, sep, attr = spec.rpartition(":")
    if not sep or not where or not attr:
        raise _fail(spec, "no ':ClassName' after the module or file")
    if not all(part.isidentifier() for part in attr.split(".")):
        raise _fail(spec, f"{attr[:_SHOWN]!r} is not a class name")
    is_path = where.endswith(".py") or "/" in where or os.sep in where
    if not is_path and not all(part.isidentifier() for part in where.split(".")):
        raise _fail(spec, f"{where[:_SHOWN]!r} is neither a module name nor a .py file")
    return where, attr, is_path


def check_spec(spec: str) -> None:
    """Check the form of ``spec`` (no import): what a config's validation can afford.

    Raises:
        ReplayError: ``spec`` is not of the form :data:`SPEC_FORMS`.
    """
    if not isinstance(spec, str):
        raise ReplayError(f"A controller spec is a string ({SPEC_FORMS}), got {spec!r}.")
    _split(spec)


def _load_file(spec: str, path: Path) -> ModuleType:
    try:
        stat = path.stat()
    except OSError as err:
        raise _fail(spec, f"cannot read {path} ({err.strerror})") from err
    if not path.is_file():
        raise _fail(spec, f"{path} is not a file")
    key = (str(path), stat.st_mtime_ns, stat.st_size)
    if key in _FILES:
        return _FILES[key]
    # A stable module name per file, registered before running it (dataclasses and
    # pickling look classes up in sys.modules).
    name = "_avlogs_controller_" + hashlib.sha1(str(path).encode()).hexdigest()[:12]
    found = importlib.util.spec_from_file_location(name, path)
    if found is None or found.loader is None:
        raise _fail(spec, f"{path} cannot be loaded as Python")
    module = importlib.util.module_from_spec(found)
    sys.modules[name] = module
    try:
        found.loader.exec_module(module)
    except Exception as err:  # the user's code: any failure is a bad spec, told as one
        sys.modules.pop(name, None)
        raise _fail(spec, f"running {path} failed ({type(err).__name__}: {err})") from err
    _FILES[key] = module
    return module


def _load_module(spec: str, name: str) -> ModuleType:
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as err:
        raise _fail(
            spec,
            f"cannot import {name!r} ({err}); install it or put its folder on PYTHONPATH,"
            " or name the file (path/to/file.py:ClassName)",
        ) from err
    except Exception as err:  # the user's code: any failure is a bad spec, told as one
        raise _fail(spec, f"importing {name!r} failed ({type(err).__name__}: {err})") from err


def _instantiate(spec: str) -> Controller:
    where, attr, is_path = _split(spec)
    module = _load_file(spec, Path(where)) if is_path else _load_module(spec, where)
    obj: Any = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise _fail(spec, f"{where[:_SHOWN]} has no {attr!r}")
        obj = getattr(obj, part)
    if not callable(obj):
        raise _fail(spec, f"{attr!r} is a {type(obj).__name__}, not a class")
    try:
        controller = obj()
    except Exception as err:  # the user's code
        raise _fail(
            spec,
            f"{attr}() failed ({type(err).__name__}: {err}); a controller class is built"
            " with no arguments",
        ) from err
    missing = [m for m in ("reset", "act") if not callable(getattr(controller, m, None))]
    if missing:
        raise _fail(
            spec,
            f"{attr} lacks the controller protocol's {' and '.join(m + '()' for m in missing)}"
            " (it needs"
            " a name, reset(rng) and act(obs); see docs/controllers.md)",
        )
    name = getattr(controller, "name", None)
    if not isinstance(name, str) or _NAME.fullmatch(name) is None:
        raise _fail(
            spec,
            f"{attr}.name is {name!r}; it needs a name of letters, digits and _.+- (at most"
            " 64, no spaces or commas), which becomes the results' mode",
        )
    stops = getattr(controller, "stops_at_threshold", True)
    if not isinstance(stops, bool):
        raise _fail(spec, f"{attr}.stops_at_threshold is {stops!r}, not True or False")
    return cast(Controller, controller)


def load_controller(spec: str) -> Controller:
    """Build a fresh controller from ``spec`` (in a worker: no name checks beyond the
    protocol's).

    Raises:
        ReplayError: The spec is malformed, does not import, names nothing callable, or
            its instance lacks the protocol.
    """
    check_spec(spec)
    return _instantiate(spec)


def resolve_controller(spec: str) -> ControllerSpec:
    """Load ``spec`` once, check it, and return it with a file's path made absolute.

    Raises:
        ReplayError: As :func:`load_controller`, or the controller's name is a built-in
            mode's.
    """
    check_spec(spec)
    where, attr, is_path = _split(spec)
    resolved = f"{Path(where).resolve()}:{attr}" if is_path else spec
    controller = _instantiate(resolved)
    if controller.name in MODES:
        raise _fail(
            spec,
            f"its name {controller.name!r} is a built-in mode's ({', '.join(MODES)}); give"
            " the class another name",
        )
    return ControllerSpec(resolved, controller.name)
