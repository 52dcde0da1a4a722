"""Spectral residual saliency, bit-exact with OpenCV contrib, on plain OpenCV.

:func:`spectral_residual` reproduces ``cv2.saliency.StaticSaliencySpectralResidual``
(Hou & Zhang, CVPR 2007) from opencv-contrib step for step, so the maps are identical to
the contrib call (max abs difference 0.0, checked against committed fixtures) without
installing opencv-contrib beside opencv-python-headless. One deliberate difference: a
constant image has an all-zero map, not contrib's spurious peak at the top-left corner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import cv2
import numpy as np
from numpy.typing import NDArray

from avlogs.checks import check_choice, check_number
from avlogs.errors import PerceptionError
from avlogs.perception._image import check_image

__all__ = ["SaliencyConfig", "SaliencyMethod", "compute_saliency", "spectral_residual"]

#: Saliency algorithms. Only the spectral residual is implemented; the authors' public
#: code created OpenCV's fine-grained saliency instead (see DESIGN.md section 2).
SaliencyMethod = Literal["spectral_residual"]


@dataclass(frozen=True, slots=True)
class SaliencyConfig:
    """How to compute a saliency map.

    Attributes:
        method: The algorithm; ``"spectral_residual"`` (the paper's).
        width_px: Width of the reduced image the spectrum is computed on (contrib: 64).
        height_px: Height of the reduced image (contrib: 64).
    """

    method: SaliencyMethod = "spectral_residual"
    width_px: int = 64
    height_px: int = 64

    def __post_init__(self) -> None:
        e, o = PerceptionError, "SaliencyConfig."
        check_choice(e, o + "method", self.method, get_args(SaliencyMethod))
        for name in ("width_px", "height_px"):
            check_number(e, o + name, getattr(self, name), 4, integer=True)


def spectral_residual(
    image: NDArray[np.uint8], *, width_px: int = 64, height_px: int = 64
) -> NDArray[np.float32]:
    """Compute the spectral residual saliency map of an image.

    The steps, and the OpenCV functions doing them, are exactly those of opencv-contrib's
    ``StaticSaliencySpectralResidual::computeSaliencyImpl``: grey → resize to
    ``width_px x height_px`` (``INTER_LINEAR_EXACT``) → complex DFT in float64 →
    ``cartToPolar`` → ``log(|F| + 1)`` → 3x3 box blur (``BORDER_REFLECT_101``) →
    ``exp(logA − blur)`` → ``polarToCart`` with the original phase → unscaled inverse DFT →
    magnitude → 5x5 Gaussian blur (σ = 8) → square → multiply by 1/max → float32 → resize
    back to the input size (``INTER_LINEAR_EXACT``). Using OpenCV's own ``log``/``exp``
    and the reciprocal multiply (contrib's ``Mat / double``) is what makes it bit-exact.

    Args:
        image: ``uint8`` image, (H, W) grey or (H, W, 3) BGR.
        width_px: Width of the reduced image (contrib's ``resImWidth``, default 64).
        height_px: Height of the reduced image (contrib's ``resImHeight``, default 64).

    Returns:
        float32 map of shape (H, W), values in [0, 1] (maximum exactly 1 before the final
        upscale). An image that is constant once reduced (all black, all white, one
        colour) gives an all-zero map: nothing in it is salient. (Contrib gives a peak at
        the top-left corner there: with every frequency but the DC one at zero amplitude,
        their undefined phases are all 0 and the inverse DFT of a zero-phase spectrum is
        an impulse at pixel (0, 0).)

    Raises:
        PerceptionError: If ``image`` is not a non-empty uint8 (H, W) or (H, W, 3) array.
    """
    check_image(image, "spectral_residual()")
    grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
    small = cv2.resize(grey, (width_px, height_px), interpolation=cv2.INTER_LINEAR_EXACT)
    if small.min() == small.max():
        return np.zeros(image.shape[:2], np.float32)
    real = small.astype(np.float64)
    spectrum = cv2.dft(cv2.merge([real, np.zeros_like(real)]))
    re, im = cv2.split(spectrum)
    magnitude, angle = cv2.cartToPolar(re, im, angleInDegrees=False)
    log_amplitude = cv2.log(magnitude + 1.0)
    blurred = cv2.blur(log_amplitude, (3, 3), borderType=cv2.BORDER_REFLECT_101)
    residual = cv2.exp(log_amplitude - blurred)
    re, im = cv2.polarToCart(residual, angle, angleInDegrees=False)
    back = cv2.dft(cv2.merge([re, im]), flags=cv2.DFT_INVERSE)
    re, im = cv2.split(back)
    magnitude, _ = cv2.cartToPolar(re, im, angleInDegrees=False)
    magnitude = cv2.GaussianBlur(
        magnitude, (5, 5), sigmaX=8.0, sigmaY=0.0, borderType=cv2.BORDER_REFLECT_101
    )
    magnitude = magnitude * magnitude
    peak = float(magnitude.max())
    scaled = magnitude * (1.0 / peak) if peak > 0.0 else np.zeros_like(magnitude)
    result = cv2.resize(
        scaled.astype(np.float32),
        (image.shape[1], image.shape[0]),
        interpolation=cv2.INTER_LINEAR_EXACT,
    )
    return np.asarray(result, dtype=np.float32)


def compute_saliency(
    image: NDArray[np.uint8], config: SaliencyConfig | None = None
) -> NDArray[np.float32]:
    """Compute the saliency map chosen by ``config``.

    Args:
        image: ``uint8`` image, (H, W) grey or (H, W, 3) BGR.
        config: Which algorithm and parameters; defaults to :class:`SaliencyConfig`.

    Returns:
        float32 map of shape (H, W), values in [0, 1].

    Raises:
        PerceptionError: If ``image`` is not a non-empty uint8 (H, W) or (H, W, 3) array.
    """
    cfg = config if config is not None else SaliencyConfig()
    return spectral_residual(image, width_px=cfg.width_px, height_px=cfg.height_px)
