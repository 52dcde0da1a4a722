"""Salient regions on synthetic maps with known blobs."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from avlogs.errors import PerceptionError
from avlogs.perception import (
    RegionConfig,
    find_regions,
    inhibit,
    next_region,
    spectral_residual,
)


def _disc_map(
    shape: tuple[int, int], center: tuple[float, float], radius: float, value: float = 1.0
) -> NDArray[np.float32]:
    h, w = shape
    yy, xx = np.mgrid[0:h, 0:w]
    sal = np.zeros(shape, np.float32)
    sal[(xx - center[0]) ** 2 + (yy - center[1]) ** 2 <= radius**2] = value
    return sal


@settings(max_examples=40, deadline=None)
@given(
    x=st.floats(10, 200),
    y=st.floats(10, 110),
    radius=st.floats(3, 9),
    rule=st.sampled_from(["mean_std", "max_fraction"]),
    centroid=st.sampled_from(["mean", "weighted"]),
)
def test_single_disc_found_at_its_centre(
    x: float, y: float, radius: float, rule: str, centroid: str
) -> None:
    sal = _disc_map((120, 214), (x, y), radius)
    cfg = RegionConfig(threshold=rule, centroid=centroid)  # type: ignore[arg-type]
    regions = find_regions(sal, cfg)
    assert len(regions) == 1
    (region,) = regions
    assert abs(region.x_px - x) <= 1.0 and abs(region.y_px - y) <= 1.0
    assert region.area_px == int((sal > 0).sum())
    assert region.strength == pytest.approx(float(sal.sum()))


@settings(max_examples=15, deadline=None)
@given(x=st.integers(60, 790), y=st.integers(60, 420))
def test_bright_disc_in_a_frame_via_saliency(x: int, y: int) -> None:
    image = np.full((480, 856, 3), 120, np.uint8)
    cv2.circle(image, (x, y), 12, (255, 255, 255), thickness=-1)
    region = next_region(spectral_residual(image), RegionConfig(threshold="max_fraction"))
    assert region is not None
    # 64x64 spectral residual resolution: 856/64 = 13 px per cell.
    assert abs(region.x_px - x) <= 14 and abs(region.y_px - y) <= 14


def _two_blobs() -> NDArray[np.float32]:
    sal = _disc_map((120, 214), (50, 60), 10, 0.6)
    sal += _disc_map((120, 214), (160, 40), 5, 1.0)
    return sal


def test_ranking_by_sum_and_by_peak() -> None:
    sal = _two_blobs()
    by_sum = find_regions(sal, RegionConfig(strength="sum", threshold="max_fraction"))
    by_peak = find_regions(sal, RegionConfig(strength="peak", threshold="max_fraction"))
    assert [round(r.x_px) for r in by_sum] == [50, 160]
    assert [round(r.x_px) for r in by_peak] == [160, 50]
    assert by_peak[0].peak == pytest.approx(1.0) and by_peak[0].strength == pytest.approx(1.0)
    big = by_sum[0]
    assert big.bbox_px == (40, 50, 21, 21)
    assert (big.peak_x_px, big.peak_y_px) == (50, 50)  # first maximum in row-major order


def test_max_regions_and_min_area() -> None:
    sal = _two_blobs()
    assert len(find_regions(sal, RegionConfig(max_regions=1, threshold="max_fraction"))) == 1
    only_big = find_regions(sal, RegionConfig(min_area_px=100, threshold="max_fraction"))
    assert [round(r.x_px) for r in only_big] == [50]


def test_threshold_above_blob_removes_it() -> None:
    sal = _two_blobs()
    assert [
        round(r.x_px)
        for r in find_regions(sal, RegionConfig(threshold="max_fraction", max_fraction=0.7))
    ] == [160]


def test_inhibition_of_return_gives_next_region() -> None:
    sal = _two_blobs()
    cfg = RegionConfig(threshold="max_fraction", ior_radius_px=15)
    first = next_region(sal, cfg)
    assert first is not None and round(first.x_px) == 50
    second = next_region(sal, cfg, visited=[(first.x_px, first.y_px)])
    assert second is not None and round(second.x_px) == 160
    assert next_region(sal, cfg, visited=[(50, 60), (160, 40)]) is None


def test_inhibit_zeroes_a_disc() -> None:
    sal = np.ones((20, 30), np.float32)
    out = inhibit(sal, [(10.0, 5.0), (-100.0, -100.0)], 3.0)
    assert out[5, 10] == 0.0 and out[5, 13] == 0.0 and out[5, 14] == 1.0
    assert int((out == 0).sum()) == 29  # lattice points within radius 3
    assert sal.min() == 1.0  # input untouched
    assert np.array_equal(inhibit(sal, [], 5.0), sal)


def test_brightest_pixel_rule() -> None:
    sal = _two_blobs()
    sal[100, 200] = 2.0
    cfg = RegionConfig(rule="brightest_pixel", ior_radius_px=2)
    (region,) = find_regions(sal, cfg)
    assert (region.x_px, region.y_px, region.area_px) == (200.0, 100.0, 1)
    nxt = next_region(sal, cfg, visited=[(200, 100)])
    assert nxt is not None and (nxt.peak_x_px, nxt.peak_y_px) == (160, 35)
    assert find_regions(np.zeros((5, 5), np.float32), cfg) == ()


def test_flat_or_empty_maps_give_no_regions() -> None:
    assert find_regions(np.zeros((10, 10), np.float32)) == ()
    assert find_regions(np.full((10, 10), 0.5, np.float64)) == ()


def test_connectivity() -> None:
    sal = np.zeros((10, 10), np.float32)
    sal[2, 2] = sal[3, 3] = 1.0  # diagonal neighbours
    assert len(find_regions(sal, RegionConfig(connectivity=8, k_std=1.0))) == 1
    assert len(find_regions(sal, RegionConfig(connectivity=4, k_std=1.0))) == 2


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"rule": "peak"}, r"RegionConfig.rule='peak' is unknown"),
        ({"threshold": "otsu"}, r"RegionConfig.threshold='otsu' is unknown"),
        ({"strength": "mean"}, r"RegionConfig.strength='mean' is unknown"),
        ({"centroid": "median"}, r"RegionConfig.centroid='median' is unknown"),
        ({"max_fraction": 0.0}, r"max_fraction must be in \(0, 1\], got 0.0"),
        ({"connectivity": 6}, r"connectivity must be 4 or 8, got 6"),
        ({"min_area_px": 0}, r"min_area_px must be >= 1, got 0"),
        ({"max_regions": 0}, r"max_regions must be None or >= 1, got 0"),
        ({"ior_radius_px": -1.0}, r"ior_radius_px must be >= 0, got -1.0"),
    ],
)
def test_bad_config_raises(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        RegionConfig(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("saliency", "match"),
    [
        (np.zeros((4, 4), np.uint8), r"float32 or float64 saliency map .* dtype uint8"),
        (np.zeros((4, 4, 1), np.float32), r"shape \(4, 4, 1\)"),
        (np.zeros((0, 4), np.float32), r"empty saliency map of shape \(0, 4\)"),
        (np.full((2, 2), np.nan, np.float32), r"NaN or infinite"),
    ],
)
def test_bad_map_raises(saliency: NDArray[np.generic], match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        find_regions(saliency)  # type: ignore[arg-type]


def test_bad_visited_and_radius_raise() -> None:
    sal = np.zeros((4, 4), np.float32)
    with pytest.raises(PerceptionError, match=r"visited points must be \(x_px, y_px\) pairs"):
        find_regions(sal, visited=[(1.0, 2.0, 3.0)])  # type: ignore[list-item]
    with pytest.raises(PerceptionError, match=r"radius_px must be >= 0, got -2"):
        inhibit(sal, [(1, 1)], -2)
