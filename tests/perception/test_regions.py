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


@pytest.mark.parametrize("rule", ["components", "brightest_pixel"])
@pytest.mark.parametrize("threshold", ["mean_std", "max_fraction"])
@pytest.mark.parametrize("value", [0.0, 0.1, 0.5, 1.0, 7.0, -0.25])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_a_flat_map_has_no_region(rule: str, threshold: str, value: float, dtype: type) -> None:
    cfg = RegionConfig(rule=rule, threshold=threshold)  # type: ignore[arg-type]
    sal = np.full((120, 214), value, dtype)
    assert find_regions(sal, cfg) == ()
    assert next_region(sal, cfg, visited=[(10.0, 10.0)]) is None


def _plateau_map() -> NDArray[np.float32]:
    sal = np.full((120, 214), 0.2, np.float32)  # a noise-free floor...
    sal[40:60, 100:130] = 0.8  # ...and one noise-free plateau
    return sal


@pytest.mark.parametrize("threshold", ["mean_std", "max_fraction"])
def test_a_plateau_on_a_flat_floor_is_the_one_region(threshold: str) -> None:
    sal = _plateau_map()
    cfg = RegionConfig(threshold=threshold, ior_radius_px=30)  # type: ignore[arg-type]
    (region,) = find_regions(sal, cfg)
    assert region.bbox_px == (100, 40, 30, 20) and region.area_px == 600
    # Once it is visited, the floor that is left is no region (not the top-left pixel).
    assert next_region(sal, cfg, visited=[(region.x_px, region.y_px)]) is None


def test_brightest_pixel_on_a_plateau_and_its_floor() -> None:
    sal = _plateau_map()
    cfg = RegionConfig(rule="brightest_pixel", ior_radius_px=30)
    (region,) = find_regions(sal, cfg)
    assert (region.peak_x_px, region.peak_y_px) == (100, 40)  # first maximum, row-major
    assert next_region(sal, cfg, visited=[(114.5, 49.5)]) is None


def test_a_map_above_the_threshold_everywhere_has_no_region() -> None:
    sal = np.full((40, 60), 0.6, np.float32)
    sal[10:20, 10:20] = 1.0  # every pixel is above half the maximum: nothing stands out
    assert find_regions(sal, RegionConfig(threshold="max_fraction", max_fraction=0.5)) == ()
    (region,) = find_regions(sal, RegionConfig(threshold="max_fraction", max_fraction=0.7))
    assert region.bbox_px == (10, 10, 10, 10)


def test_connectivity() -> None:
    sal = np.zeros((10, 10), np.float32)
    sal[2, 2] = sal[3, 3] = 1.0  # diagonal neighbours
    assert len(find_regions(sal, RegionConfig(connectivity=8, k_std=1.0))) == 1
    assert len(find_regions(sal, RegionConfig(connectivity=4, k_std=1.0))) == 2


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"rule": "peak"},
            r"RegionConfig\.rule must be one of \['components', 'brightest_pixel'\], got 'peak'",
        ),
        (
            {"threshold": "otsu"},
            r"RegionConfig\.threshold must be one of \['mean_std', 'max_fraction'\], got 'otsu'",
        ),
        ({"strength": "mean"}, r"RegionConfig\.strength must be one of \['sum', 'peak'\]"),
        ({"centroid": None}, r"RegionConfig\.centroid must be one of .* got None"),
        ({"k_std": NAN}, r"RegionConfig\.k_std must be >= 0, got nan"),
        ({"k_std": INF}, r"RegionConfig\.k_std must be >= 0, got inf"),
        ({"k_std": -1.0}, r"RegionConfig\.k_std must be >= 0, got -1\.0"),
        ({"k_std": "3"}, r"RegionConfig\.k_std must be >= 0, got '3'"),
        ({"max_fraction": 0.0}, r"RegionConfig\.max_fraction must be in \(0, 1\], got 0\.0"),
        ({"max_fraction": NAN}, r"RegionConfig\.max_fraction must be in \(0, 1\], got nan"),
        ({"max_fraction": 1.5}, r"RegionConfig\.max_fraction must be in \(0, 1\], got 1\.5"),
        ({"connectivity": 6}, r"RegionConfig\.connectivity must be one of \[4, 8\], got 6"),
        ({"connectivity": 4.0}, r"RegionConfig\.connectivity must be an int, got 4\.0"),
        ({"connectivity": True}, r"RegionConfig\.connectivity must be an int, got True"),
        ({"min_area_px": 0}, r"RegionConfig\.min_area_px must be a positive int, got 0"),
        ({"min_area_px": 2.5}, r"RegionConfig\.min_area_px must be a positive int, got 2\.5"),
        ({"max_regions": 0}, r"RegionConfig\.max_regions must be a positive int, got 0"),
        ({"max_regions": 3.0}, r"RegionConfig\.max_regions must be a positive int, got 3\.0"),
        ({"ior_radius_px": -1.0}, r"RegionConfig\.ior_radius_px must be >= 0, got -1\.0"),
        ({"ior_radius_px": NAN}, r"RegionConfig\.ior_radius_px must be >= 0, got nan"),
        ({"ior_radius_px": INF}, r"RegionConfig\.ior_radius_px must be >= 0, got inf"),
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


@pytest.mark.parametrize(
    ("visited", "match"),
    [
        (5, r"visited must be a sequence of \(x_px, y_px\) points, got int 5"),
        ("ab", r"visited must be a sequence of \(x_px, y_px\) points, got str 'ab'"),
        ({(1, 2)}, r"visited must be a sequence .* got set"),
        (
            [(1.0, 2.0, 3.0)],
            r"visited\[0\] must be an \(x_px, y_px\) pair .* got \(1\.0, 2\.0, 3\.0\)",
        ),
        (
            [(1.0, 2.0), (NAN, 0.0)],
            r"visited\[1\] must be an \(x_px, y_px\) pair .* got \(nan, 0\.0\)",
        ),
        ([(0, 0), (1, 1), (INF, 1)], r"visited\[2\] .* got \(inf, 1\)"),
        ([(1, "2")], r"visited\[0\] .* got \(1, '2'\)"),
        ([(True, 2)], r"visited\[0\] .* got \(True, 2\)"),
        ([None], r"visited\[0\] .* got None"),
        ([3.0], r"visited\[0\] .* got 3\.0"),
        (["xy"], r"visited\[0\] .* got 'xy'"),
    ],
)
def test_bad_visited_raises(visited: object, match: str) -> None:
    sal = _two_blobs()
    for where, call in [
        ("next_region", lambda: next_region(sal, visited=visited)),  # type: ignore[arg-type]
        ("find_regions", lambda: find_regions(sal, visited=visited)),  # type: ignore[arg-type]
        ("inhibit", lambda: inhibit(sal, visited, 5.0)),  # type: ignore[arg-type]
    ]:
        with pytest.raises(PerceptionError, match=rf"^{where}\(\): " + match):
            call()


def test_visited_may_be_lists_arrays_and_numpy_numbers() -> None:
    sal = _two_blobs()
    cfg = RegionConfig(threshold="max_fraction", ior_radius_px=15)
    for visited in (
        [[50, 60]],
        np.array([[50.0, 60.0]]),
        [(np.float32(50.0), np.int64(60))],
        ((50, 60),),
    ):
        region = next_region(sal, cfg, visited=visited)  # type: ignore[arg-type]
        assert region is not None and round(region.x_px) == 160


def test_bad_radius_raises() -> None:
    sal = np.zeros((4, 4), np.float32)
    with pytest.raises(PerceptionError, match=r"inhibit\(\): radius_px must be >= 0, got -2"):
        inhibit(sal, [(1, 1)], -2)
    with pytest.raises(PerceptionError, match=r"inhibit\(\): radius_px must be >= 0, got nan"):
        inhibit(sal, [(1, 1)], NAN)
