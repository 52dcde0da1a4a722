"""Checks of config fields, shared by every layer's ``__post_init__``.

:func:`check_number` and :func:`check_choice` raise the caller's error class with one
message shape: ``Owner.field must be <what>, got <value>.`` Numbers are refused when they
are bools, NaN or infinite; integers (``integer=True``) when they are not ``int``; a
choice when it is not one of the allowed values, of the same type (``4.0`` is not the
int ``4``, ``True`` is not ``1``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

__all__ = ["check_choice", "check_number"]


def _describe_range(
    integer: bool, low: float | None, high: float | None, low_open: bool, high_open: bool
) -> str:
    kind = "an int " if integer else ""
    if low is not None and high is not None:
        return f"{kind}in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    if integer and low == 1 and not low_open:
        return "a positive int"
    if low is not None:
        return f"{kind}{'>' if low_open else '>='} {low:g}"
    if high is not None:
        return f"{kind}{'<' if high_open else '<='} {high:g}"
    return "an int" if integer else "a finite number"


def check_number(
    error: type[Exception],
    field: str,
    value: Any,
    low: float | None = None,
    high: float | None = None,
    *,
    integer: bool = False,
    low_open: bool = False,
    high_open: bool = False,
) -> None:
    """Raise ``error`` unless ``value`` is a finite number in the range.

    Args:
        error: The error class to raise (the caller's layer's).
        field: ``Owner.field``, as the message names it.
        value: The value to check.
        low, high: Bounds, inclusive unless ``low_open``/``high_open``; None: unbounded.
        integer: Require an ``int`` (bools are never numbers here).
    """
    ok = isinstance(value, int if integer else int | float) and not isinstance(value, bool)
    ok = ok and math.isfinite(value)
    if ok and low is not None:
        ok = value > low if low_open else value >= low
    if ok and high is not None:
        ok = value < high if high_open else value <= high
    if not ok:
        what = _describe_range(integer, low, high, low_open, high_open)
        raise error(f"{field} must be {what}, got {value!r}.")


def _same_kind(value: Any, allowed: Any) -> bool:
    if isinstance(value, bool) != isinstance(allowed, bool):
        return False
    return isinstance(value, type(allowed)) and bool(value == allowed)


def check_choice(error: type[Exception], field: str, value: Any, allowed: Sequence[Any]) -> None:
    """Raise ``error`` unless ``value`` is one of ``allowed`` (a ``Literal`` field's values).

    Args:
        error: The error class to raise (the caller's layer's).
        field: ``Owner.field``, as the message names it.
        value: The value to check.
        allowed: The allowed values, e.g. ``typing.get_args`` of the field's ``Literal``.
    """
    if not any(_same_kind(value, a) for a in allowed):
        raise error(f"{field} must be one of {list(allowed)!r}, got {value!r}.")
