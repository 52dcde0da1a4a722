"""Raw ``sensor_msgs/Image`` frames as uint8 arrays: the encodings avlogs imports.

Colour encodings become BGR, mono ones stay grey, Bayer mosaics are demosaiced; 16-bit
samples become 8-bit by their high byte. ``docs/format.md`` ("Importing a log") has the
table of encodings and rules.
"""

from __future__ import annotations

from typing import Any, Final

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.errors import LogFormatError

__all__ = ["RAW_ENCODINGS", "raw_to_image"]

#: Raw image encodings and their (channels, bytes per channel).
_RAW: Final[dict[str, tuple[int, int]]] = {
    "mono8": (1, 1),
    "mono16": (1, 2),
    "rgb8": (3, 1),
    "bgr8": (3, 1),
    "rgba8": (4, 1),
    "bgra8": (4, 1),
    **{
        f"bayer_{p}{bits}": (1, bits // 8)
        for bits in (8, 16)
        for p in ("rggb", "bggr", "gbrg", "grbg")
    },
}
#: ``sensor_msgs/Image`` encodings the importer converts (others are refused).
RAW_ENCODINGS: Final = tuple(_RAW)
#: OpenCV's demosaicing codes of the ROS Bayer patterns (OpenCV names a pattern by the
#: pixels (1, 1) and (1, 2): ROS ``rggb`` is OpenCV ``BayerBG``; checked in the tests).
_BAYER: Final = {
    "rggb": cv2.COLOR_BayerBG2BGR,
    "bggr": cv2.COLOR_BayerRG2BGR,
    "gbrg": cv2.COLOR_BayerGR2BGR,
    "grbg": cv2.COLOR_BayerGB2BGR,
}
_TO_BGR: Final = {
    "rgb8": cv2.COLOR_RGB2BGR,
    "rgba8": cv2.COLOR_RGBA2BGR,
    "bgra8": cv2.COLOR_BGRA2BGR,
}


def raw_to_image(msg: Any, where: str = "a sensor_msgs/Image") -> npt.NDArray[np.uint8]:
    """Convert a raw ``sensor_msgs/Image`` to a BGR (``HxWx3``) or grey (``HxW``) array.

    Colour encodings become BGR; ``mono8`` and ``mono16`` stay grey; Bayer patterns are
    demosaiced (bilinear) to BGR. 16-bit values become 8-bit by their high byte,
    ``v8 = v16 >> 8`` (``floor(v16 / 256)``: 0..65535 maps linearly onto 0..255).
    ``step`` (bytes per row, padding included) and ``is_bigendian`` (16-bit data) are
    honoured.

    Raises:
        LogFormatError: An encoding not in :data:`RAW_ENCODINGS`, a bad size, or a
            ``step`` or data length that does not fit ``width``/``height``.
    """
    enc = str(msg.encoding).strip().lower()
    if enc not in _RAW:
        raise LogFormatError(
            f"{where} has raw image encoding {str(msg.encoding)!r}, which is not supported;"
            f" the importer converts {list(RAW_ENCODINGS)}."
        )
    channels, depth = _RAW[enc]
    h, w = int(msg.height), int(msg.width)
    row = w * channels * depth
    step = int(msg.step) or row
    data = np.asarray(msg.data, dtype=np.uint8).reshape(-1)
    if h <= 0 or w <= 0 or step < row or data.size < step * (h - 1) + row:
        raise LogFormatError(
            f"{where} ({enc}) is {w}x{h} with step {int(msg.step)} and {data.size} bytes of"
            f" data; it needs step >= {row} and at least step * (height - 1) + {row} bytes."
        )
    if data.size < step * h:  # the last row's padding may be left out
        data = np.concatenate([data, np.zeros(step * h - data.size, np.uint8)])
    rows = data[: step * h].reshape(h, step)[:, :row]
    if depth == 2:
        big = bool(msg.is_bigendian)
        values = np.ascontiguousarray(rows).view(">u2" if big else "<u2")
        pixels = (values >> 8).astype(np.uint8)
    else:
        pixels = np.ascontiguousarray(rows)
    if channels == 1:
        grey = pixels.reshape(h, w)
        if enc.startswith("bayer_"):
            return _u8(cv2.cvtColor(grey, _BAYER[enc[6:10]]))
        return _u8(grey)
    img = pixels.reshape(h, w, channels)
    if enc in _TO_BGR:
        return _u8(cv2.cvtColor(img, _TO_BGR[enc]))
    return _u8(img)


def _u8(array: object) -> npt.NDArray[np.uint8]:
    out: npt.NDArray[np.uint8] = np.asarray(array, dtype=np.uint8)
    return out
