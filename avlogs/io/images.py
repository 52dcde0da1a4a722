"""Encode and decode camera images (JPEG/PNG bytes ↔ uint8 arrays)."""

from __future__ import annotations

from typing import Final

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.errors import LogFormatError

__all__ = ["DECODE_SCALES", "decode_image", "encode_jpeg", "encode_png"]

#: Reduced-scale decodes libjpeg does internally (1 = full size).
DECODE_SCALES: Final = (1, 2, 4, 8)

_COLOR_FLAGS: Final = {
    1: cv2.IMREAD_COLOR,
    2: cv2.IMREAD_REDUCED_COLOR_2,
    4: cv2.IMREAD_REDUCED_COLOR_4,
    8: cv2.IMREAD_REDUCED_COLOR_8,
}
_GREY_FLAGS: Final = {
    1: cv2.IMREAD_GRAYSCALE,
    2: cv2.IMREAD_REDUCED_GRAYSCALE_2,
    4: cv2.IMREAD_REDUCED_GRAYSCALE_4,
    8: cv2.IMREAD_REDUCED_GRAYSCALE_8,
}


def decode_image(
    data: bytes | npt.NDArray[np.uint8], scale: int = 1, grey: bool = False
) -> npt.NDArray[np.uint8]:
    """Decode JPEG/PNG bytes, optionally at 1/``scale`` size inside libjpeg.

    Args:
        data: Encoded image bytes.
        scale: 1, 2, 4 or 8; the output is ``ceil(H/scale) x ceil(W/scale)``.
        grey: Decode to one channel.

    Returns:
        ``HxWx3`` BGR (or ``HxW`` grey) uint8 array.
    """
    flags = _GREY_FLAGS if grey else _COLOR_FLAGS
    if scale not in flags:
        raise LogFormatError(f"Decode scale must be one of {DECODE_SCALES}, got {scale}.")
    buf = np.frombuffer(data, dtype=np.uint8) if isinstance(data, bytes | bytearray) else data
    image = cv2.imdecode(buf, flags[scale])
    if image is None:
        raise LogFormatError(
            f"Image bytes could not be decoded ({len(buf)} bytes, starting {bytes(buf[:4])!r});"
            " expected JPEG or PNG."
        )
    return np.asarray(image, dtype=np.uint8)


def encode_jpeg(image: npt.NDArray[np.uint8], quality: int = 90) -> bytes:
    """Encode a BGR or grey uint8 image as baseline JPEG."""
    ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise LogFormatError(f"JPEG encoding failed for an image of shape {image.shape}.")
    return buf.tobytes()


def encode_png(image: npt.NDArray[np.uint8]) -> bytes:
    """Encode a uint8 image (e.g. a mask) losslessly as PNG."""
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise LogFormatError(f"PNG encoding failed for an image of shape {image.shape}.")
    return buf.tobytes()
