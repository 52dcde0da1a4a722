"""Salient regions: the ranked places of a saliency map worth looking at.

The paper calls "interesting object regions" the groups of high-intensity pixels of the
saliency map, and steers the camera centre to one of them. :func:`find_regions`
thresholds the map, labels its connected components and ranks them by strength; the
authors' public code instead took the single brightest pixel (``rule="brightest_pixel"``).
Inhibition of return (:func:`inhibit`, the ``visited`` argument) zeroes discs around
places already visited so that the next call returns the next region.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal, get_args

import cv2
import numpy as np
from numpy.typing import NDArray

from avlogs.checks import check_choice, check_number
from avlogs.errors import PerceptionError
from avlogs.perception._image import check_map

__all__ = [
    "CentroidRule",
    "RegionConfig",
    "RegionRule",
    "SalientRegion",
    "StrengthRule",
    "ThresholdRule",
    "find_regions",
    "inhibit",
    "next_region",
]

#: ``"components"``: thresholded connected components (the paper); ``"brightest_pixel"``:
#: the single maximum of the map (the authors' code, ``cv2.minMaxLoc``).
RegionRule = Literal["components", "brightest_pixel"]
#: ``"mean_std"``: threshold = mean + k·std of the map; ``"max_fraction"``: threshold =
#: fraction · max of the map.
ThresholdRule = Literal["mean_std", "max_fraction"]
#: A component's strength: the sum of its saliency or its peak value.
StrengthRule = Literal["sum", "peak"]
#: A component's centre: the plain mean of its pixel coordinates, or saliency-weighted.
CentroidRule = Literal["mean", "weighted"]

#: A visited place, ``(x_px, y_px)`` in map pixel coordinates.
Point = tuple[float, float]


@dataclass(frozen=True, slots=True)
class RegionConfig:
    """How to extract salient regions from a saliency map.

    Attributes:
        rule: Components or brightest pixel (see :data:`RegionRule`).
        threshold: How the component threshold is set (see :data:`ThresholdRule`). It is
            computed on the map before inhibition of return, so suppressing visited
            regions does not lower it.
        k_std: ``"mean_std"``: number of standard deviations above the mean (>= 0).
        max_fraction: ``"max_fraction"``: fraction of the maximum, in (0, 1].
        strength: How components are ranked (see :data:`StrengthRule`).
        centroid: How a component's centre is computed (see :data:`CentroidRule`).
        connectivity: Pixel connectivity of components, 4 or 8.
        min_area_px: Components smaller than this many pixels are dropped.
        max_regions: Keep at most this many regions (strongest first); None keeps all.
        ior_radius_px: Radius of the disc zeroed around each visited point, in pixels.
    """

    rule: RegionRule = "components"
    threshold: ThresholdRule = "mean_std"
    k_std: float = 3.0
    max_fraction: float = 0.5
    strength: StrengthRule = "sum"
    centroid: CentroidRule = "mean"
    connectivity: int = 8
    min_area_px: int = 1
    max_regions: int | None = None
    ior_radius_px: float = 40.0

    def __post_init__(self) -> None:
        e, o = PerceptionError, "RegionConfig."
        check_choice(e, o + "rule", self.rule, get_args(RegionRule))
        check_choice(e, o + "threshold", self.threshold, get_args(ThresholdRule))
        check_choice(e, o + "strength", self.strength, get_args(StrengthRule))
        check_choice(e, o + "centroid", self.centroid, get_args(CentroidRule))
        check_number(e, o + "k_std", self.k_std, 0.0)
        check_number(e, o + "max_fraction", self.max_fraction, 0.0, 1.0, low_open=True)
        check_number(e, o + "connectivity", self.connectivity, integer=True)
        check_choice(e, o + "connectivity", self.connectivity, (4, 8))
        check_number(e, o + "min_area_px", self.min_area_px, 1, integer=True)
        if self.max_regions is not None:
            check_number(e, o + "max_regions", self.max_regions, 1, integer=True)
        check_number(e, o + "ior_radius_px", self.ior_radius_px, 0.0)


@dataclass(frozen=True, slots=True)
class SalientRegion:
    """One salient region, in the pixel coordinates of the saliency map (x right, y down).

    Attributes:
        x_px: Column of the region's centre (sub-pixel).
        y_px: Row of the region's centre (sub-pixel).
        area_px: Number of pixels in the region.
        strength: Sum or peak of saliency over the region (as configured); ranks regions.
        peak: Maximum saliency in the region.
        peak_x_px: Column of the region's maximum (first in row-major order on ties).
        peak_y_px: Row of the region's maximum.
        bbox_px: Bounding box ``(x, y, width, height)`` in pixels.
    """

    x_px: float
    y_px: float
    area_px: int
    strength: float
    peak: float
    peak_x_px: int
    peak_y_px: int
    bbox_px: tuple[int, int, int, int]


def _check_visited(visited: Any, where: str) -> list[Point]:
    """Return ``visited`` as ``(x_px, y_px)`` float pairs if it is a sequence of them, else raise.

    Raises:
        PerceptionError: If ``visited`` is not a sequence (a NumPy ``(N, 2)`` array is one)
            of pairs of finite real numbers (bools are not numbers here); the message names
            the first bad entry.
    """
    if isinstance(visited, str | bytes) or not isinstance(visited, Sequence | np.ndarray):
        raise PerceptionError(
            f"{where}: visited must be a sequence of (x_px, y_px) points, got "
            f"{type(visited).__name__} {visited!r}. Pass e.g. [(x0, y0), (x1, y1)] or ()."
        )
    points: list[Point] = []
    for i, point in enumerate(visited):
        ok = isinstance(point, Sequence | np.ndarray) and not isinstance(point, str | bytes)
        ok = ok and len(point) == 2
        ok = ok and all(
            isinstance(v, numbers.Real) and not isinstance(v, bool | np.bool_) and math.isfinite(v)
            for v in point
        )
        if not ok:
            raise PerceptionError(
                f"{where}: visited[{i}] must be an (x_px, y_px) pair of finite numbers, got "
                f"{point!r}. Pass the centres of regions already visited, in map pixels."
            )
        points.append((float(point[0]), float(point[1])))
    return points


def inhibit(
    saliency: NDArray[np.floating[Any]], visited: Sequence[Point], radius_px: float
) -> NDArray[np.float32]:
    """Zero the saliency within ``radius_px`` of each visited point (inhibition of return).

    Args:
        saliency: Saliency map (H, W), float.
        visited: Visited points ``(x_px, y_px)`` in map pixel coordinates.
        radius_px: Disc radius in pixels; pixels at distance <= radius are zeroed.

    Returns:
        A float32 copy of the map (H, W) with the discs zeroed.

    Raises:
        PerceptionError: If the map is not a finite 2-D float array, ``visited`` is not a
            sequence of pairs of finite numbers, or the radius is negative or not finite.
    """
    out = np.array(check_map(saliency, "inhibit()"), dtype=np.float32)
    points = _check_visited(visited, "inhibit()")
    check_number(PerceptionError, "inhibit(): radius_px", radius_px, 0.0)
    h, w = out.shape
    r = float(radius_px)
    for x, y in points:
        x0, x1 = max(0, int(np.floor(x - r))), min(w, int(np.ceil(x + r)) + 1)
        y0, y1 = max(0, int(np.floor(y - r))), min(h, int(np.ceil(y + r)) + 1)
        if x0 >= x1 or y0 >= y1:
            continue
        yy, xx = np.ogrid[y0:y1, x0:x1]
        disc = (xx - x) ** 2 + (yy - y) ** 2 <= r * r
        out[y0:y1, x0:x1][disc] = 0.0
    return out


def _threshold(saliency: NDArray[np.float32], cfg: RegionConfig) -> float:
    if cfg.threshold == "mean_std":
        return float(saliency.mean(dtype=np.float64) + cfg.k_std * saliency.std(dtype=np.float64))
    return float(cfg.max_fraction * saliency.max())


def _brightest(saliency: NDArray[np.float32], floor: float) -> tuple[SalientRegion, ...]:
    flat = int(np.argmax(saliency))
    y, x = divmod(flat, saliency.shape[1])
    peak = float(saliency[y, x])
    if peak <= floor:
        return ()
    return (
        SalientRegion(
            x_px=float(x),
            y_px=float(y),
            area_px=1,
            strength=peak,
            peak=peak,
            peak_x_px=x,
            peak_y_px=y,
            bbox_px=(x, y, 1, 1),
        ),
    )


def find_regions(
    saliency: NDArray[np.floating[Any]],
    config: RegionConfig | None = None,
    visited: Sequence[Point] = (),
) -> tuple[SalientRegion, ...]:
    """Extract the salient regions of a map, strongest first.

    A pixel belongs to a region when its saliency is strictly above the threshold and
    above zero; with ``rule="brightest_pixel"``, the maximum is a region when it is
    strictly above the map's lowest value and above zero. A flat map (any constant value)
    has no region, nor does a map whose every pixel is above the threshold: nothing stands
    out, and a region at the first pixel or the map's centre would steer the camera for
    no reason. With ``visited``, discs of ``config.ior_radius_px`` around each visited
    point are zeroed first (the threshold and the lowest value still come from the
    untouched map), so the regions already explored drop out and the next ones come first.

    Args:
        saliency: Saliency map (H, W), float32 or float64, e.g. from
            :func:`~avlogs.perception.saliency.spectral_residual`.
        config: Rule, threshold and ranking; defaults to :class:`RegionConfig`.
        visited: Points ``(x_px, y_px)`` already visited, for inhibition of return.

    Returns:
        Regions sorted by decreasing strength (ties: by row, then column of the centre);
        empty if nothing stands out above the threshold.

    Raises:
        PerceptionError: If the map is not a non-empty finite 2-D float array, or
            ``visited`` is not a sequence of ``(x_px, y_px)`` pairs of finite numbers.
    """
    cfg = config if config is not None else RegionConfig()
    raw = np.asarray(check_map(saliency, "find_regions()"), dtype=np.float32)
    points = _check_visited(visited, "find_regions()")
    lowest = float(raw.min())
    if float(raw.max()) <= lowest:
        return ()
    sal = inhibit(raw, points, cfg.ior_radius_px) if points else raw
    if cfg.rule == "brightest_pixel":
        # Above the untouched map's floor, so a plateau left by inhibition is no region.
        return _brightest(sal, max(lowest, 0.0))
    level = max(_threshold(raw, cfg), 0.0)
    if bool((raw > level).all()):
        return ()
    binary = np.where(sal > level, 255, 0).astype(np.uint8)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(
        binary, connectivity=cfg.connectivity, ltype=cv2.CV_32S
    )
    if count <= 1:
        return ()
    # Work on the foreground pixels only: regions are sparse in a full-size map.
    w = sal.shape[1]
    idx = np.flatnonzero(binary)
    fl = np.asarray(labels).ravel()[idx].astype(np.intp)
    fs = sal.ravel()[idx].astype(np.float64)
    ys, xs = np.divmod(idx, w)
    weights = fs if cfg.centroid == "weighted" else np.ones_like(fs)
    wsum = np.maximum(np.bincount(fl, weights=weights, minlength=count), 1e-300)
    cx = np.bincount(fl, weights=weights * xs, minlength=count) / wsum
    cy = np.bincount(fl, weights=weights * ys, minlength=count) / wsum
    sums = np.bincount(fl, weights=fs, minlength=count)
    # Peak of each component: sort by label, then saliency descending, then row-major
    # position, and take the first entry of each label.
    order = np.lexsort((idx, -fs, fl))
    firsts = order[np.flatnonzero(np.r_[True, np.diff(fl[order]) != 0])]
    peak_at = np.zeros(count, np.int64)
    peak_at[fl[firsts]] = firsts
    regions: list[SalientRegion] = []
    for label in range(1, count):
        area = int(stats[label, cv2.CC_STAT_AREA])
        if area < cfg.min_area_px:
            continue
        k = int(peak_at[label])
        peak = float(fs[k])
        regions.append(
            SalientRegion(
                x_px=float(cx[label]),
                y_px=float(cy[label]),
                area_px=area,
                strength=float(sums[label]) if cfg.strength == "sum" else peak,
                peak=peak,
                peak_x_px=int(xs[k]),
                peak_y_px=int(ys[k]),
                bbox_px=(
                    int(stats[label, cv2.CC_STAT_LEFT]),
                    int(stats[label, cv2.CC_STAT_TOP]),
                    int(stats[label, cv2.CC_STAT_WIDTH]),
                    int(stats[label, cv2.CC_STAT_HEIGHT]),
                ),
            )
        )
    regions.sort(key=lambda r: (-r.strength, r.y_px, r.x_px))
    if cfg.max_regions is not None:
        regions = regions[: cfg.max_regions]
    return tuple(regions)


def next_region(
    saliency: NDArray[np.floating[Any]],
    config: RegionConfig | None = None,
    visited: Sequence[Point] = (),
) -> SalientRegion | None:
    """Return the strongest salient region not yet visited, or None if there is none.

    Args:
        saliency: Saliency map (H, W), float32 or float64.
        config: As for :func:`find_regions`.
        visited: Points ``(x_px, y_px)`` already visited, for inhibition of return.

    Returns:
        The first region :func:`find_regions` returns, or None.

    Raises:
        PerceptionError: As :func:`find_regions`.
    """
    regions = find_regions(saliency, config, _check_visited(visited, "next_region()"))
    return regions[0] if regions else None
