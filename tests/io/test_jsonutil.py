"""Strict JSON (RFC 8259): non-finite numbers are written null, never NaN/Infinity."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from avlogs.io.jsonutil import dumps_strict, replace_non_finite


def reject_constant(token: str) -> Any:
    raise ValueError(f"non-standard JSON token {token}")


def loads_strict(text: str) -> Any:
    """Parse as a strict RFC 8259 reader would: NaN/Infinity tokens are errors."""
    return json.loads(text, parse_constant=reject_constant)


def test_non_finite_numbers_anywhere_become_null():
    value = {
        "nan": math.nan,
        "inf": math.inf,
        "list": [1.5, -math.inf, {"deep": [np.float32("nan"), np.float64("inf")]}],
        "tuple": (np.float32(0.5), np.float16("-inf"), np.int64(3), np.bool_(True)),
        "array": np.array([[1.0, np.nan], [np.inf, 2.0]]),
        np.str_("numpy key"): np.float64(2.5),
    }
    text = dumps_strict(value, sort_keys=True)
    assert "NaN" not in text and "Infinity" not in text
    assert loads_strict(text) == {
        "nan": None,
        "inf": None,
        "list": [1.5, None, {"deep": [None, None]}],
        "tuple": [0.5, None, 3, True],
        "array": [[1.0, None], [None, 2.0]],
        "numpy key": 2.5,
    }


def test_what_default_returns_is_cleaned_too():
    class Odd:
        pass

    text = dumps_strict({"x": Odd()}, default=lambda o: {"score": math.nan})
    assert loads_strict(text) == {"x": {"score": None}}
    with pytest.raises(TypeError, match="not JSON serializable"):
        dumps_strict({"x": Odd()})


def test_finite_data_is_written_as_json_dumps_writes_it():
    value = {"b": [1, 2.5, None, "s", True], "a": {"x": -0.0, "y": 1e300}}
    for kwargs in ({}, {"indent": 1, "sort_keys": True}, {"separators": (",", ":")}):
        assert dumps_strict(value, **kwargs) == json.dumps(value, **kwargs)


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers()
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=5),
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=5), children, max_size=4)
    ),
    max_leaves=20,
)


@given(json_values)
def test_any_value_round_trips_with_nulls_for_non_finite(value: Any):
    parsed = loads_strict(dumps_strict(value))
    assert parsed == replace_non_finite(value)
