"""avlogs.checks: check_number (range, type, NaN and infinity) and check_choice; the
message shape."""

from __future__ import annotations

import math

import pytest

from avlogs.checks import check_choice, check_number
from avlogs.errors import ConfigError


@pytest.mark.parametrize("value", [0, 5, 10])
def test_int_in_range(value: int) -> None:
    check_number(ConfigError, "C.n", value, 0, 10, integer=True)


@pytest.mark.parametrize(
    ("value", "low", "high", "match"),
    [
        (11, 0, 10, r"C\.n must be an int in \[0, 10\], got 11\."),
        (2.0, 0, 10, r"must be an int in \[0, 10\], got 2\.0"),
        (True, 0, 10, r"got True"),
        (0, 1, None, r"must be a positive int, got 0"),
        (-1, 0, None, r"must be an int >= 0, got -1"),
        ("3", None, None, r"must be an int, got '3'"),
    ],
)
def test_int_refused(value: object, low: int | None, high: int | None, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        check_number(ConfigError, "C.n", value, low, high, integer=True)


@pytest.mark.parametrize("value", [0.0, 0.5, 1, 1.0])
def test_real_in_closed_range(value: float) -> None:
    check_number(ConfigError, "C.x", value, 0.0, 1.0)


@pytest.mark.parametrize(
    ("value", "kwargs", "match"),
    [
        (0.0, {"low": 0.0, "high": 1.0, "low_open": True}, r"must be in \(0, 1\], got 0\.0"),
        (1.0, {"low": 0.0, "high": 1.0, "high_open": True}, r"must be in \[0, 1\), got 1\.0"),
        (math.nan, {"low": 0.0, "high": 1.0}, r"got nan"),
        (math.inf, {"low": 0.0}, r"must be >= 0, got inf"),
        (-math.inf, {}, r"must be a finite number, got -inf"),
        (False, {"low": 0.0, "high": 1.0}, r"got False"),
        (2.0, {"high": 1.0, "high_open": True}, r"must be < 1, got 2\.0"),
        (None, {"low": 0.0}, r"must be >= 0, got None"),
    ],
)
def test_real_refused(value: object, kwargs: dict, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        check_number(ConfigError, "C.x", value, **kwargs)


@pytest.mark.parametrize(
    ("value", "allowed"),
    [("a", ("a", "b")), (8, (4, 8)), (False, (True, False)), (None, (None, "x"))],
)
def test_choice_allowed(value: object, allowed: tuple[object, ...]) -> None:
    check_choice(ConfigError, "C.mode", value, allowed)


@pytest.mark.parametrize(
    ("value", "allowed", "match"),
    [
        ("c", ("a", "b"), r"^C\.mode must be one of \['a', 'b'\], got 'c'\.$"),
        (4.0, (4, 8), r"must be one of \[4, 8\], got 4\.0"),
        (True, (1, 0), r"must be one of \[1, 0\], got True"),
        (1, (True, False), r"must be one of \[True, False\], got 1"),
        (None, ("a",), r"got None"),
        (["a"], ("a",), r"got \['a'\]"),
    ],
)
def test_choice_refused(value: object, allowed: tuple[object, ...], match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        check_choice(ConfigError, "C.mode", value, allowed)
