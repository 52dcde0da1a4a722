"""Camera calibration files: the ROS ``camera_calibration`` YAML format as a CameraModel.

The format is what ``cameracalibrator.py`` and ``camera_info_manager`` write (e.g.
bebop_autonomy's ``bebop2_camera_calib.yaml``)::

    image_width: 856
    image_height: 480
    camera_name: bebop_front          # optional
    camera_matrix: {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
    distortion_model: plumb_bob       # optional (plumb_bob), or rational_polynomial, equidistant
    distortion_coefficients: {rows: 1, cols: 5, data: [k1, k2, p1, p2, k3]}   # optional
    rectification_matrix: {rows: 3, cols: 3, data: [...]}                   # optional
    projection_matrix: {rows: 3, cols: 4, data: [...]}                      # optional

The file is parsed with ``yaml.safe_load`` and every field is checked: a bad file is
refused with the key, the value and what was expected.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Final

from avlogs.errors import LogError, LogFormatError
from avlogs.types import CameraModel

__all__ = ["DISTORTION_MODELS", "camera_from_yaml", "load_camera_yaml"]

#: Distortion models of ``sensor_msgs/CameraInfo`` and how many coefficients each has
#: (``None``: any number).
DISTORTION_MODELS: Final[dict[str, int | None]] = {
    "plumb_bob": 5,
    "rational_polynomial": 8,
    "equidistant": 4,
}

_MATRICES: Final = {
    "camera_matrix": (3, 3),
    "rectification_matrix": (3, 3),
    "projection_matrix": (3, 4),
}


def load_camera_yaml(path: str | os.PathLike[str]) -> CameraModel:
    """Read a ROS ``camera_calibration`` YAML file (see the module docstring).

    Raises:
        LogError: The file does not exist or cannot be read.
        LogFormatError: Not YAML, or a missing or bad field.
    """
    import yaml  # only for this: `avlogs --help` loads no YAML parser

    p = Path(path)
    if p.is_dir():
        raise LogError(f"Intrinsics {p} is a folder; pass a camera_calibration YAML file.")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise LogFormatError(f"Intrinsics file {p} is not UTF-8 text ({err.reason}).") from err
    except OSError as err:
        raise LogError(f"Cannot read intrinsics file {p}: {err.strerror}.") from err
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise LogFormatError(
            f"Intrinsics file {p} is not valid YAML ({type(err).__name__}: {err})."
        ) from err
    return camera_from_yaml(data, str(p))


def camera_from_yaml(data: Any, source: str = "the intrinsics") -> CameraModel:
    """Check a parsed ``camera_calibration`` mapping and return its :class:`CameraModel`.

    Raises:
        LogFormatError: A missing or bad field (the message names it).
    """
    if not isinstance(data, dict):
        raise LogFormatError(
            f"{source} is not a camera_calibration YAML mapping (got {type(data).__name__});"
            " expected image_width, image_height, camera_matrix, distortion_model,"
            " distortion_coefficients (as cameracalibrator.py writes them)."
        )
    width = _size(data, "image_width", source)
    height = _size(data, "image_height", source)
    mats = {key: _matrix(data, key, shape, source) for key, shape in _MATRICES.items()}
    k = mats["camera_matrix"]
    if k is None:
        raise LogFormatError(
            f"{source} has no camera_matrix; expected camera_matrix: {{rows: 3, cols: 3,"
            " data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}."
        )
    fx, skew, cx, z0, fy, cy, z1, z2, one = k
    if not (fx > 0 and fy > 0):
        raise LogFormatError(
            f"camera_matrix of {source} has fx {fx:g}, fy {fy:g}; focal lengths must be"
            " positive (all zeros means the camera was never calibrated)."
        )
    if skew != 0 or (z0, z1, z2, one) != (0, 0, 0, 1):
        raise LogFormatError(
            f"camera_matrix of {source} is {list(k)}; expected [fx, 0, cx, 0, fy, cy, 0, 0, 1]"
            " (no skew)."
        )
    model = data.get("distortion_model", "plumb_bob")
    if not isinstance(model, str) or model not in DISTORTION_MODELS:
        raise LogFormatError(
            f"distortion_model of {source} is {model!r}; expected one of"
            f" {sorted(DISTORTION_MODELS)}."
        )
    coeffs = _distortion(data, source)
    want = DISTORTION_MODELS[model]
    if coeffs is None:
        coeffs = (0.0,) * (want or 0)
    elif want is not None and len(coeffs) != want:
        raise LogFormatError(
            f"distortion_coefficients of {source} has {len(coeffs)} values; the {model}"
            f" model has {want}."
        )
    return CameraModel(
        width_px=width,
        height_px=height,
        fx_px=fx,
        fy_px=fy,
        cx_px=cx,
        cy_px=cy,
        distortion=coeffs,
        distortion_model=model,
    )


def _size(data: dict[Any, Any], key: str, source: str) -> int:
    value = data.get(key)
    if isinstance(value, bool) or not isinstance(value, int) or not 0 < value <= 100_000:
        raise LogFormatError(
            f"{key} of {source} is {value!r}; expected a whole number of pixels in [1, 100000]."
        )
    return value


def _numbers(value: Any, what: str, source: str) -> tuple[float, ...]:
    if not isinstance(value, list) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in value
    ):
        raise LogFormatError(f"{what} of {source} is {value!r}; expected a list of finite numbers.")
    return tuple(float(v) for v in value)


def _matrix(
    data: dict[Any, Any], key: str, shape: tuple[int, int], source: str
) -> tuple[float, ...] | None:
    value = data.get(key)
    if value is None:
        return None
    rows, cols = shape
    if not isinstance(value, dict) or (value.get("rows"), value.get("cols")) != shape:
        raise LogFormatError(
            f"{key} of {source} is {value!r}; expected {{rows: {rows}, cols: {cols}, data:"
            f" [{rows * cols} numbers]}}."
        )
    numbers = _numbers(value.get("data"), f"{key}.data", source)
    if len(numbers) != rows * cols:
        raise LogFormatError(
            f"{key}.data of {source} has {len(numbers)} values; a {rows}x{cols} matrix has"
            f" {rows * cols}."
        )
    return numbers


def _distortion(data: dict[Any, Any], source: str) -> tuple[float, ...] | None:
    value = data.get("distortion_coefficients")
    if value is None:
        return None
    if (
        not isinstance(value, dict)
        or value.get("rows") != 1
        or not isinstance(value.get("cols"), int)
    ):
        raise LogFormatError(
            f"distortion_coefficients of {source} is {value!r}; expected {{rows: 1, cols: N,"
            " data: [N numbers]}."
        )
    numbers = _numbers(value.get("data"), "distortion_coefficients.data", source)
    if len(numbers) != value["cols"]:
        raise LogFormatError(
            f"distortion_coefficients.data of {source} has {len(numbers)} values but cols"
            f" is {value['cols']}."
        )
    return numbers
