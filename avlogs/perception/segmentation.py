"""Background removal: keep the object, zero the floor and clutter.

The paper segmented its frames "using OpenCV built-in functions" before the CNN and the
saliency map. Three OpenCV methods are offered, all run at a reduced working scale and
upsample the mask; each foreground is cleaned by morphology, reduced to the connected
component chosen by a centre prior, and its holes filled:

* ``"border"`` (the default): a background colour model learnt from the image border.
  Hue-saturation histograms of a thin strip along each side are back-projected, and a
  pixel is foreground where its colour is not common on at least two sides (the object
  is rarely at the border, and when cut by the frame, by one side only; the table, walls
  and clutter are). Components cut by the frame edge are down-weighted in the centre
  rule. About 3 ms per 856x480 frame (mostly the resizes) and under 1 ms on the 214x120
  1/4-scale decode that training and replay segment. It fails where the object's colour
  is also the floor's, or where the object covers most of the frame.
* ``"hsv"``: saturation/value/hue thresholds; fine on a grey floor, but it keeps wooden
  tables and saturated walls.
* ``"grabcut"``: GrabCut initialised from a centred rectangle; good, but tens of ms.

``"none"`` passes the image through with an all-true mask.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal, get_args

import cv2
import numpy as np
from numpy.typing import NDArray

from avlogs.checks import check_choice, check_number
from avlogs.errors import PerceptionError
from avlogs.perception._image import check_bgr, check_mask
from avlogs.types import SEGMENTATION_METHODS

__all__ = [
    "ComponentRule",
    "Segmentation",
    "SegmentationConfig",
    "SegmentationMethod",
    "iou",
    "segment",
]

#: Background-removal algorithms.
SegmentationMethod = Literal["none", "border", "hsv", "grabcut"]
_METHODS = SEGMENTATION_METHODS
#: Morphology kernel side per method when ``kernel_px`` is None (the border mask is already
#: smoothed, and a 5-px opening erases a pen 3-4 px wide at 214x120).
_DEFAULT_KERNEL_PX = {"none": 0, "border": 3, "hsv": 5, "grabcut": 5}
#: Which connected components of the foreground to keep: all of them, the largest, or
#: the one with the best area x centre-prior score (objects are near the image centre).
ComponentRule = Literal["all", "largest", "center"]


@dataclass(frozen=True, slots=True)
class SegmentationConfig:
    """How to separate the object from the background.

    Attributes:
        method: ``"border"``, ``"hsv"``, ``"grabcut"`` or ``"none"`` (pass-through).
        work_scale: Scale factor the mask is computed at (0 < s <= 1); 0.25 turns 856x480
            into 214x120.
        min_work_px: ``"border"``: the working image's shorter side is at least this
            many pixels (never more than the input's), so that a frame already decoded
            at 1/4 scale (214x120) is not shrunk again to 54x30, too coarse for a pen.
            0 leaves ``work_scale`` alone. (``"hsv"`` and ``"grabcut"`` ignore it, so
            their masks are those of earlier versions.)
        border_frac: ``"border"``: width of the border frame the background colours are
            learnt from, as a fraction of the working image's shorter side (at least
            1 px).
        hist_bins: ``"border"``: histogram bins per channel (hue and saturation).
        border_sides: ``"border"``: a colour is background when it is common on at least
            this many of the four sides of the border (1-4). 2 keeps an object that is
            cut by one side of the frame (an edge cell of a grid scan).
        bg_max: ``"border"``: a pixel is foreground where the background likelihood of
            its colour (box-blurred over ``blur_px``), in [0, 1], is below this.
        blur_px: ``"border"``: side of the box filter applied to the background
            likelihood; 0 or 1 disables it.
        edge_weight: ``"border"``, ``keep="center"`` or ``"largest"``: the score of a
            component touching the image edge is multiplied by this (in [0, 1]), so
            clutter cut by the frame (a sheet of paper) loses to an object inside it,
            while an object cut by the frame, alone, still wins.
        s_min: ``"hsv"``: minimum saturation (0-255) of a foreground pixel.
        v_min: ``"hsv"``: minimum value/brightness (0-255) of a foreground pixel.
        v_max: ``"hsv"``: maximum value (0-255); lower it to drop specular highlights.
        hue_ranges: ``"hsv"``: OpenCV hue intervals (0-180, inclusive) a foreground pixel
            must fall in; empty means any hue. ``((0, 10), (170, 180))`` is red, as in the
            authors' code.
        kernel_px: Side of the elliptic opening/closing kernel at the working scale, in
            pixels; 0 or 1 disables morphology; None picks the method's own (3 for
            ``"border"``, 5 for ``"hsv"`` and ``"grabcut"``).
        keep: Which connected components to keep (see :data:`ComponentRule`).
        center_sigma: Width of the Gaussian centre prior used by ``keep="center"``, as a
            fraction of the image diagonal.
        fill_holes: Fill holes inside kept components (a mug's dark inside, a logo).
        min_area_frac: Components smaller than this fraction of the image are dropped.
        rect_frac: ``"grabcut"``: width/height fraction of the centred initial rectangle.
        iterations: ``"grabcut"``: number of GrabCut iterations.
    """

    method: SegmentationMethod = "border"
    work_scale: float = 0.25
    min_work_px: int = 120
    border_frac: float = 0.03
    hist_bins: int = 16
    border_sides: int = 2
    bg_max: float = 0.5
    blur_px: int = 3
    edge_weight: float = 0.1
    s_min: int = 60
    v_min: int = 40
    v_max: int = 255
    hue_ranges: tuple[tuple[int, int], ...] = ()
    kernel_px: int | None = None
    keep: ComponentRule = "center"
    center_sigma: float = 0.25
    fill_holes: bool = True
    min_area_frac: float = 0.001
    rect_frac: float = 0.8
    iterations: int = 2

    def __post_init__(self) -> None:
        e, o = PerceptionError, "SegmentationConfig."
        check_choice(e, o + "method", self.method, _METHODS)
        check_choice(e, o + "keep", self.keep, get_args(ComponentRule))
        check_choice(e, o + "fill_holes", self.fill_holes, (True, False))
        check_number(e, o + "work_scale", self.work_scale, 0.0, 1.0, low_open=True)
        for name in ("s_min", "v_min", "v_max"):
            check_number(e, o + name, getattr(self, name), 0, 255, integer=True)
        if self.v_min > self.v_max:
            raise PerceptionError(
                f"SegmentationConfig.v_min ({self.v_min}) must not exceed v_max ({self.v_max})."
            )
        if isinstance(self.hue_ranges, str) or not isinstance(self.hue_ranges, Sequence):
            raise PerceptionError(
                f"SegmentationConfig.hue_ranges must be a sequence of (low, high) OpenCV hue "
                f"intervals, got {self.hue_ranges!r}; pass () for any hue."
            )
        for i, entry in enumerate(self.hue_ranges):
            if isinstance(entry, str) or not isinstance(entry, Sequence) or len(entry) != 2:
                raise PerceptionError(
                    f"SegmentationConfig.hue_ranges[{i}] must be a (low, high) pair, got "
                    f"{entry!r}; e.g. ((0, 10), (170, 180)) for red."
                )
            for j, hue in enumerate(entry):
                check_number(e, f"{o}hue_ranges[{i}][{j}]", hue, 0, 180, integer=True)
        object.__setattr__(self, "hue_ranges", tuple((a, b) for a, b in self.hue_ranges))
        for low, high in self.hue_ranges:
            if not low <= high:
                raise PerceptionError(
                    f"SegmentationConfig.hue_ranges entries must satisfy 0 <= low <= high "
                    f"<= 180 (OpenCV hue), got {(low, high)!r}."
                )
        if self.kernel_px is not None:
            check_number(e, o + "kernel_px", self.kernel_px, 0, integer=True)
        check_number(e, o + "min_work_px", self.min_work_px, 0, integer=True)
        check_number(
            e, o + "border_frac", self.border_frac, 0.0, 0.5, low_open=True, high_open=True
        )
        check_number(e, o + "hist_bins", self.hist_bins, 2, 180, integer=True)
        check_number(e, o + "border_sides", self.border_sides, 1, 4, integer=True)
        check_number(e, o + "edge_weight", self.edge_weight, 0.0, 1.0)
        check_number(e, o + "bg_max", self.bg_max, 0.0, 1.0, low_open=True)
        check_number(e, o + "blur_px", self.blur_px, 0, integer=True)
        check_number(e, o + "center_sigma", self.center_sigma, 0.0, low_open=True)
        check_number(e, o + "min_area_frac", self.min_area_frac, 0.0, 1.0, high_open=True)
        check_number(e, o + "rect_frac", self.rect_frac, 0.0, 1.0, low_open=True)
        check_number(e, o + "iterations", self.iterations, 1, integer=True)


@dataclass(frozen=True, slots=True, eq=False)
class Segmentation:
    """The result of :func:`segment` (read-only arrays).

    Attributes:
        mask: bool array (H, W), true on the object.
        image: uint8 array (H, W, 3), the input BGR image with the background zeroed.
    """

    mask: NDArray[np.bool_]
    image: NDArray[np.uint8]


def _u8(array: object) -> NDArray[np.uint8]:
    return np.asarray(array, dtype=np.uint8)


def _foreground_hsv(small: NDArray[np.uint8], cfg: SegmentationConfig) -> NDArray[np.uint8]:
    hsv = cv2.cvtColor(small, cv2.COLOR_BGR2HSV)
    mask = _u8(cv2.inRange(hsv, (0, cfg.s_min, cfg.v_min), (180, 255, cfg.v_max)))
    if cfg.hue_ranges:
        hue = np.zeros_like(mask)
        for low, high in cfg.hue_ranges:
            hue |= _u8(cv2.inRange(hsv[:, :, 0], low, high))
        mask &= hue
    return mask


def _foreground_border(small: NDArray[np.uint8], cfg: SegmentationConfig) -> NDArray[np.uint8]:
    h, w = small.shape[:2]
    b = max(1, round(cfg.border_frac * min(h, w)))
    hsv = _u8(cv2.cvtColor(small, cv2.COLOR_BGR2HSV))
    channels, bins, ranges = [0, 1], [cfg.hist_bins, cfg.hist_bins], [0, 180, 0, 256]

    def hist(x: NDArray[np.uint8]) -> NDArray[np.float64]:
        counts = np.asarray(
            cv2.calcHist([np.ascontiguousarray(x)], channels, None, bins, ranges), np.float64
        )
        return counts / max(float(counts.sum()), 1.0)

    in_image = np.maximum(hist(hsv), 1e-12)
    # P(background | colour) up to a constant, per side: the colour's share of that side's
    # strip over its share of the whole image. A colour common in the strip but rare
    # overall (the table) scores >= 1; one absent from it (the object) scores 0. The
    # border_sides-th largest of the four is kept, so an object cut by one side of the
    # frame is not learnt as background from that side alone.
    sides = [hsv[:b], hsv[h - b :], hsv[:, :b], hsv[:, w - b :]]
    ratios = np.sort(np.stack([hist(x) / in_image for x in sides]), axis=0)
    ratio = ratios[4 - cfg.border_sides]
    likelihood = np.clip(ratio * 255.0, 0.0, 255.0).astype(np.float32)
    bg = _u8(cv2.calcBackProject([hsv], channels, likelihood, ranges, 1))
    if cfg.blur_px > 1:
        bg = _u8(cv2.blur(bg, (cfg.blur_px, cfg.blur_px)))
    return np.where(bg < cfg.bg_max * 255.0, 255, 0).astype(np.uint8)


def _work_size(w: int, h: int, cfg: SegmentationConfig) -> tuple[int, int]:
    scale = cfg.work_scale
    if cfg.method == "border" and cfg.min_work_px > 0:
        scale = min(1.0, max(scale, cfg.min_work_px / min(h, w)))
    return max(1, round(w * scale)), max(1, round(h * scale))


def _foreground_grabcut(small: NDArray[np.uint8], cfg: SegmentationConfig) -> NDArray[np.uint8]:
    h, w = small.shape[:2]
    rw, rh = max(1, round(w * cfg.rect_frac)), max(1, round(h * cfg.rect_frac))
    if rw >= w - 1 or rh >= h - 1:
        # GrabCut needs some background outside the rectangle to learn from.
        rw, rh = max(1, w - 2), max(1, h - 2)
    if w < 3 or h < 3:
        return np.full((h, w), 255, np.uint8)
    rect = ((w - rw) // 2, (h - rh) // 2, rw, rh)
    labels = np.zeros((h, w), np.uint8)
    bgd = np.zeros((1, 65), np.float64)
    fgd = np.zeros((1, 65), np.float64)
    # GrabCut seeds its GMMs with k-means; fix OpenCV's RNG so the mask is deterministic.
    cv2.setRNGSeed(0)
    try:
        cv2.grabCut(small, labels, rect, bgd, fgd, cfg.iterations, cv2.GC_INIT_WITH_RECT)
    except cv2.error:
        # A uniform image has no colours to model: everything is background.
        return np.zeros((h, w), np.uint8)
    fg = (labels == cv2.GC_FGD) | (labels == cv2.GC_PR_FGD)
    return np.where(fg, 255, 0).astype(np.uint8)


def _select_components(mask: NDArray[np.uint8], cfg: SegmentationConfig) -> NDArray[np.uint8]:
    h, w = mask.shape
    count, labels, stats, centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if count <= 1:
        return mask
    areas = stats[1:, cv2.CC_STAT_AREA].astype(np.float64)
    ok = areas >= cfg.min_area_frac * h * w
    if not ok.any():
        return np.zeros_like(mask)
    if cfg.keep == "all":
        keep = np.flatnonzero(ok) + 1
    else:
        if cfg.keep == "largest":
            score = areas
        else:
            sigma = cfg.center_sigma * float(np.hypot(h, w))
            d2 = (centroids[1:, 0] - (w - 1) / 2) ** 2 + (centroids[1:, 1] - (h - 1) / 2) ** 2
            score = areas * np.exp(-d2 / (2.0 * sigma * sigma))
        if cfg.method == "border" and cfg.edge_weight != 1.0:
            x, y = stats[1:, cv2.CC_STAT_LEFT], stats[1:, cv2.CC_STAT_TOP]
            x1 = x + stats[1:, cv2.CC_STAT_WIDTH]
            y1 = y + stats[1:, cv2.CC_STAT_HEIGHT]
            touches = (x == 0) | (y == 0) | (x1 == w) | (y1 == h)
            score = np.where(touches, score * cfg.edge_weight, score)
        score = np.where(ok, score, -1.0)
        keep = np.array([int(np.argmax(score)) + 1])
    lut = np.zeros(count, np.uint8)
    lut[keep] = 255
    return _u8(lut[np.asarray(labels, dtype=np.intp)])


def _fill_holes(mask: NDArray[np.uint8]) -> NDArray[np.uint8]:
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    filled = np.zeros_like(mask)
    cv2.drawContours(filled, contours, -1, 255, thickness=cv2.FILLED)
    return filled


def segment(image: NDArray[np.uint8], config: SegmentationConfig | None = None) -> Segmentation:
    """Remove the background of a BGR frame.

    Args:
        image: uint8 BGR image of shape (H, W, 3), e.g. a 856x480 Bebop frame.
        config: The method and its parameters; defaults to :class:`SegmentationConfig`.

    Returns:
        The object mask (H, W) and the image with the background zeroed (H, W, 3).

    Raises:
        PerceptionError: If ``image`` is not a non-empty uint8 (H, W, 3) array.
    """
    cfg = config if config is not None else SegmentationConfig()
    check_bgr(image, "segment()")
    h, w = image.shape[:2]
    if cfg.method == "none":
        mask_full = np.ones((h, w), bool)
        out = image.copy()
    else:
        sw, sh = _work_size(w, h, cfg)
        small = (
            image
            if (sw, sh) == (w, h)
            else _u8(cv2.resize(image, (sw, sh), interpolation=cv2.INTER_AREA))
        )
        if cfg.method == "border":
            mask = _foreground_border(small, cfg)
        elif cfg.method == "hsv":
            mask = _foreground_hsv(small, cfg)
        else:
            mask = _foreground_grabcut(small, cfg)
        k = _DEFAULT_KERNEL_PX[cfg.method] if cfg.kernel_px is None else cfg.kernel_px
        if k > 1:
            kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))
            mask = _u8(cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel))
            mask = _u8(cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel))
        mask = _select_components(mask, cfg)
        if cfg.fill_holes:
            mask = _fill_holes(mask)
        if (sw, sh) != (w, h):
            mask = _u8(cv2.resize(mask, (w, h), interpolation=cv2.INTER_LINEAR))
        mask_full = mask >= 128
        out = image * mask_full[:, :, None]
    mask_full.setflags(write=False)
    out.setflags(write=False)
    return Segmentation(mask=mask_full, image=out)


def iou(mask: NDArray[Any], gt: NDArray[Any]) -> float:
    """Intersection over union of a predicted and a ground-truth mask.

    Args:
        mask: Predicted mask (H, W), bool or integer (nonzero is foreground).
        gt: Ground-truth mask (H, W), same shape.

    Returns:
        |mask ∧ gt| / |mask ∨ gt| in [0, 1]; 1.0 when both masks are empty (nothing to
        find, nothing found).

    Raises:
        PerceptionError: If either mask is not 2-D bool/integer or the shapes differ.
    """
    a = check_mask(mask, "mask", "iou()")
    b = check_mask(gt, "gt", "iou()")
    if a.shape != b.shape:
        raise PerceptionError(
            f"iou(): mask shape {a.shape} differs from gt shape {b.shape}; expected equal (H, W)."
        )
    union = int(np.count_nonzero(a | b))
    if union == 0:
        return 1.0
    return int(np.count_nonzero(a & b)) / union
