"""Strict JSON (RFC 8259) for every JSON file avlogs writes: non-finite numbers are null.

Python's :func:`json.dumps` writes NaN and ±infinity as the bare tokens ``NaN``,
``Infinity`` and ``-Infinity``, which RFC 8259 does not allow and which strict parsers
(JavaScript's ``JSON.parse``, serde_json, Go's ``encoding/json``) reject.
:func:`dumps_strict` writes them as ``null`` instead, as the episode codec's decision
record always has; readers turn ``null`` back into NaN where a number is expected (and
still read the old tokens, which :func:`json.loads` accepts).
"""

from __future__ import annotations

import functools
import json
import math
import sys
from collections.abc import Callable
from typing import Any

__all__ = ["dumps_strict", "replace_non_finite"]


def replace_non_finite(value: Any) -> Any:
    """Return ``value`` with every NaN or infinite float replaced by None, recursively.

    Walks dicts, lists and tuples (tuples become lists, as JSON has them); numpy scalars
    become Python numbers (``np.float32(nan)`` becomes None) and numpy arrays nested
    lists; numpy scalar keys become Python ones. Anything else is returned unchanged.
    """
    if isinstance(value, float):  # np.float64 is a float too
        return float(value) if math.isfinite(value) else None
    if isinstance(value, dict):
        return {_key(k): replace_non_finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [replace_non_finite(v) for v in value]
    np = sys.modules.get("numpy")  # no numpy values exist unless numpy is loaded
    if np is not None and isinstance(value, np.ndarray):
        return replace_non_finite(value.tolist())
    if np is not None and isinstance(value, np.generic):
        return replace_non_finite(value.item())
    return value


def _key(key: Any) -> Any:
    np = sys.modules.get("numpy")
    return key.item() if np is not None and isinstance(key, np.generic) else key


def _cleaned(default: Callable[[Any], Any], obj: Any) -> Any:
    return replace_non_finite(default(obj))


def dumps_strict(obj: Any, *, default: Callable[[Any], Any] | None = None, **kwargs: Any) -> str:
    """Serialise ``obj`` as strict JSON: :func:`json.dumps` with non-finite floats as null.

    Args:
        obj: What to write (see :func:`replace_non_finite` for what is converted).
        default: As for :func:`json.dumps`; what it returns is cleaned the same way.
        **kwargs: Other :func:`json.dumps` options (``indent``, ``sort_keys``, ...);
            ``allow_nan`` is always False.

    Raises:
        TypeError: An object neither JSON nor ``default`` can serialise.
        RecursionError: A circular reference.
    """
    hook = None if default is None else functools.partial(_cleaned, default)
    return json.dumps(replace_non_finite(obj), default=hook, allow_nan=False, **kwargs)
