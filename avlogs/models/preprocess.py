"""Turn uint8 BGR frames into the CNN's float input (shared by training and inference)."""

from __future__ import annotations

import cv2
import numpy as np
import torch
from numpy.typing import NDArray

from avlogs.errors import ModelError
from avlogs.models.config import CnnConfig
from avlogs.perception._image import describe_value, is_bgr

__all__ = ["preprocess", "to_batch_array", "to_input"]


def to_batch_array(
    images: NDArray[np.uint8], config: CnnConfig, *, resize: bool = True
) -> NDArray[np.uint8]:
    """Validate, resize and grey-convert frames, keeping uint8 NHWC.

    Args:
        images: uint8 BGR frames, (N, H, W, 3) or one frame (H, W, 3). Any H, W when
            ``resize`` is true (resized with ``cv2.INTER_AREA``); else exactly the
            config's size.
        config: The network the batch is for (size and channels).
        resize: Resize frames of another size to (height_px, width_px).

    Returns:
        uint8 array (N, height_px, width_px, in_channels); for ``in_channels == 1`` the
        grey value is OpenCV's ``COLOR_BGR2GRAY``.

    Raises:
        ModelError: If ``images`` is not uint8 with 3 channels, is empty, or (without
            ``resize``) has another size than the config's.
    """
    given = describe_value(images)
    if isinstance(images, np.ndarray) and images.ndim == 3:
        images = images[None]
    if not is_bgr(images, 4):
        raise ModelError(
            "The CNN input must be uint8 BGR frames of shape (N, H, W, 3) or (H, W, 3); got "
            f"{given}."
        )
    n, h, w, _ = images.shape
    if n == 0 or h == 0 or w == 0:
        raise ModelError(
            f"The CNN got an empty batch of shape {images.shape}; expected (N, H, W, 3) with "
            "N, H, W >= 1."
        )
    th, tw = config.height_px, config.width_px
    if (h, w) != (th, tw):
        if not resize:
            raise ModelError(
                f"The CNN was built for {tw}x{th} (WxH) frames, i.e. input (N, {th}, {tw}, 3) "
                f"NHWC; got {images.shape}. Pass resize=True or build a model for this size."
            )
        images = np.stack(
            [
                np.asarray(cv2.resize(im, (tw, th), interpolation=cv2.INTER_AREA), np.uint8)
                for im in images
            ]
        )
    if config.in_channels == 1:
        grey = [np.asarray(cv2.cvtColor(im, cv2.COLOR_BGR2GRAY), np.uint8) for im in images]
        images = np.stack(grey)[:, :, :, None]
    return np.ascontiguousarray(images)


def preprocess(
    images: NDArray[np.uint8],
    config: CnnConfig,
    *,
    resize: bool = True,
    channels_last: bool = False,
) -> torch.Tensor:
    """Convert uint8 BGR frames into the CNN's input tensor.

    The pipeline is :func:`to_batch_array` (validate, resize with ``INTER_AREA``, grey if
    ``in_channels == 1``) followed by scaling to [0, 1] (``x / 255``), channel order BGR
    as decoded by OpenCV. No mean/std normalisation: tanh after the first convolution
    works well on [0, 1] inputs and the first layer's bias absorbs the offset.

    Args:
        images: uint8 BGR frames, (N, H, W, 3) or (H, W, 3).
        config: The network the batch is for.
        resize: Resize frames of another size (else raise).
        channels_last: Return the tensor in ``torch.channels_last`` memory format (same
            values and logical NCHW shape; faster convolutions on CPU).

    Returns:
        float32 tensor (N, in_channels, height_px, width_px), values in [0, 1].

    Raises:
        ModelError: As :func:`to_batch_array`.
    """
    batch = to_batch_array(images, config, resize=resize)
    if not batch.flags.writeable:  # torch.from_numpy warns on read-only arrays
        batch = batch.copy()
    nhwc = torch.from_numpy(batch).to(torch.float32).div_(255.0)
    x = nhwc.permute(0, 3, 1, 2)  # a channels_last view of NCHW, no copy
    if channels_last:
        return x.contiguous(memory_format=torch.channels_last)
    return x.contiguous()


def to_input(images: NDArray[np.uint8], channels_last: bool = False) -> torch.Tensor:
    """Turn uint8 NHWC frames already at the input size into float NCHW in [0, 1].

    Equal to :func:`~avlogs.models.preprocess.preprocess` with ``resize=False`` (the
    frames of a :class:`FrameSet` are already resized and grey-converted).

    Args:
        images: uint8 (N, H, W, C).
        channels_last: Return ``torch.channels_last`` memory format.

    Returns:
        float32 (N, C, H, W).
    """
    arr = np.ascontiguousarray(images)
    if not arr.flags.writeable:
        arr = arr.copy()
    x = torch.from_numpy(arr).to(torch.float32).div_(255.0).permute(0, 3, 1, 2)
    return x.contiguous(
        memory_format=torch.channels_last if channels_last else torch.contiguous_format
    )
