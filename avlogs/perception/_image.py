"""Input checks shared by the perception functions (private)."""

from __future__ import annotations

from typing import Any, TypeGuard

import numpy as np
from numpy.typing import NDArray

from avlogs.errors import PerceptionError

__all__ = ["check_bgr", "check_image", "check_map", "check_mask", "describe_value", "is_bgr"]


def describe_value(value: object) -> str:
    """Say what ``value`` is, for an error message (an array's dtype and shape)."""
    if isinstance(value, np.ndarray):
        return f"array of dtype {value.dtype}, shape {value.shape}"
    return f"{type(value).__name__}"


def is_bgr(value: object, ndim: int) -> TypeGuard[NDArray[np.uint8]]:
    """Whether ``value`` is a uint8 array of ``ndim`` axes whose last holds 3 channels."""
    return (
        isinstance(value, np.ndarray)
        and value.dtype == np.uint8
        and value.ndim == ndim
        and value.shape[-1] == 3
    )


def check_bgr(image: Any, where: str) -> NDArray[np.uint8]:
    """Return ``image`` if it is a non-empty uint8 HxWx3 BGR array, else raise.

    Raises:
        PerceptionError: If ``image`` is not a non-empty ``uint8`` array of shape (H, W, 3).
    """
    if not is_bgr(image, 3):
        raise PerceptionError(
            f"{where} needs a uint8 BGR image of shape (H, W, 3); got {describe_value(image)}. "
            "Decode frames with cv2.imdecode(buf, cv2.IMREAD_COLOR)."
        )
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise PerceptionError(
            f"{where} got an empty image of shape {image.shape}; expected (H, W, 3) with H, W >= 1."
        )
    return image


def check_image(image: Any, where: str) -> NDArray[np.uint8]:
    """Return ``image`` if it is a non-empty uint8 HxW grey or HxWx3 BGR array, else raise.

    Raises:
        PerceptionError: If ``image`` is not ``uint8`` of shape (H, W) or (H, W, 3), or empty.
    """
    if (
        not isinstance(image, np.ndarray)
        or image.dtype != np.uint8
        or not (image.ndim == 2 or (image.ndim == 3 and image.shape[2] == 3))
    ):
        raise PerceptionError(
            f"{where} needs a uint8 image of shape (H, W) or (H, W, 3) BGR; got"
            f" {describe_value(image)}."
        )
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise PerceptionError(
            f"{where} got an empty image of shape {image.shape}; expected H, W >= 1."
        )
    return image


def check_map(saliency: Any, where: str) -> NDArray[np.floating[Any]]:
    """Return ``saliency`` if it is a non-empty finite float HxW array, else raise.

    Raises:
        PerceptionError: If ``saliency`` is not a 2-D float array, is empty, or is not finite.
    """
    if (
        not isinstance(saliency, np.ndarray)
        or saliency.ndim != 2
        or saliency.dtype not in (np.float32, np.float64)
    ):
        raise PerceptionError(
            f"{where} needs a float32 or float64 saliency map of shape (H, W); got "
            f"{describe_value(saliency)}."
        )
    if saliency.size == 0:
        raise PerceptionError(
            f"{where} got an empty saliency map of shape {saliency.shape}; expected H, W >= 1."
        )
    if not np.isfinite(saliency).all():
        raise PerceptionError(f"{where} got a saliency map with NaN or infinite values.")
    return saliency


def check_mask(mask: Any, name: str, where: str) -> NDArray[np.bool_]:
    """Return ``mask`` as a bool HxW array if it is a 2-D bool or integer array, else raise.

    Nonzero integer values count as foreground.

    Raises:
        PerceptionError: If ``mask`` is not a 2-D bool or integer array.
    """
    if (
        not isinstance(mask, np.ndarray)
        or mask.ndim != 2
        or not (mask.dtype == np.bool_ or np.issubdtype(mask.dtype, np.integer))
    ):
        raise PerceptionError(
            f"{where}: {name} must be a bool or integer mask of shape (H, W); got "
            f"{describe_value(mask)}."
        )
    return mask.astype(bool, copy=False)
