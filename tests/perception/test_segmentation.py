"""Background removal and the IoU score."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from numpy.typing import NDArray

from avlogs.errors import PerceptionError
from avlogs.perception import SegmentationConfig, iou, segment

Frame = tuple[NDArray[np.uint8], NDArray[np.bool_]]


@pytest.mark.parametrize("method", ["hsv", "grabcut"])
def test_object_kept_background_removed(make_frame: Callable[..., Frame], method: str) -> None:
    image, gt = make_frame(clutter=True)
    result = segment(image, SegmentationConfig(method=method))  # type: ignore[arg-type]
    assert result.mask.shape == gt.shape and result.mask.dtype == np.bool_
    assert iou(result.mask, gt) > 0.9
    assert not result.mask[20:60, 20:70].any()  # the clutter far from the centre
    assert np.array_equal(result.image[~result.mask], np.zeros((int((~result.mask).sum()), 3)))
    assert np.array_equal(result.image[result.mask], image[result.mask])


def test_none_passes_through(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    result = segment(image, SegmentationConfig(method="none"))
    assert result.mask.all()
    assert np.array_equal(result.image, image)
    assert result.image is not image


def test_outputs_are_read_only(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    result = segment(image)
    assert not result.mask.flags.writeable and not result.image.flags.writeable


def test_keep_rules(make_frame: Callable[..., Frame]) -> None:
    image, gt = make_frame(center=(700, 380), radius=60, clutter=True)
    everything = segment(image, SegmentationConfig(keep="all"))
    assert everything.mask[28:52, 28:62].all() and iou(everything.mask & gt, gt) > 0.9
    largest = segment(image, SegmentationConfig(keep="largest"))
    assert iou(largest.mask, gt) > 0.9


def test_fill_holes(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    image[230:250, 418:438] = 128  # a grey hole in the disc
    filled = segment(image, SegmentationConfig(fill_holes=True))
    holed = segment(image, SegmentationConfig(fill_holes=False, kernel_px=0))
    assert filled.mask[240, 428] and not holed.mask[240, 428]


def test_hue_ranges_select_red(make_frame: Callable[..., Frame]) -> None:
    image, gt = make_frame(color=(30, 30, 220))  # red in BGR
    red = SegmentationConfig(hue_ranges=((0, 10), (170, 180)))
    assert iou(segment(image, red).mask, gt) > 0.9
    blue_image, _ = make_frame(color=(220, 30, 30))
    assert not segment(blue_image, red).mask.any()


def test_uniform_image_gives_empty_mask() -> None:
    image = np.full((48, 64, 3), 128, np.uint8)
    for method in ("hsv", "grabcut"):
        result = segment(image, SegmentationConfig(method=method))
        assert not result.mask.any()


def test_full_scale_and_tiny_images() -> None:
    rng = np.random.default_rng(0)
    tiny = rng.integers(0, 256, size=(2, 3, 3)).astype(np.uint8)
    for method in ("none", "hsv", "grabcut"):
        cfg = SegmentationConfig(method=method, work_scale=1.0)
        assert segment(tiny, cfg).mask.shape == (2, 3)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"method": "otsu"}, r"Unknown segmentation method 'otsu'"),
        ({"keep": "biggest"}, r"Unknown component rule keep='biggest'"),
        ({"work_scale": 0.0}, r"work_scale must be in \(0, 1\], got 0.0"),
        ({"s_min": 300}, r"s_min must be an int in \[0, 255\], got 300"),
        ({"v_min": 200, "v_max": 100}, r"v_min \(200\) must not exceed v_max \(100\)"),
        ({"hue_ranges": ((10, 5),)}, r"hue_ranges entries .* got \(10, 5\)"),
        ({"kernel_px": -1}, r"kernel_px must be >= 0, got -1"),
        ({"center_sigma": 0.0}, r"center_sigma must be > 0"),
        ({"min_area_frac": 1.0}, r"min_area_frac must be in \[0, 1\)"),
        ({"rect_frac": 1.5}, r"rect_frac must be in \(0, 1\]"),
        ({"iterations": 0}, r"iterations must be >= 1, got 0"),
    ],
)
def test_bad_config_raises(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        SegmentationConfig(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("image", "match"),
    [
        (
            np.zeros((10, 10), np.uint8),
            r"uint8 BGR image of shape \(H, W, 3\); got array .* \(10, 10\)",
        ),
        (np.zeros((10, 10, 3), np.float64), r"got array of dtype float64"),
        (np.zeros((0, 5, 3), np.uint8), r"empty image of shape \(0, 5, 3\)"),
    ],
)
def test_bad_image_raises(image: NDArray[np.generic], match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        segment(image)  # type: ignore[arg-type]


def _iou_reference(a: NDArray[np.bool_], b: NDArray[np.bool_]) -> float:
    pa = {tuple(p) for p in np.argwhere(a)}
    pb = {tuple(p) for p in np.argwhere(b)}
    return 1.0 if not (pa | pb) else len(pa & pb) / len(pa | pb)


@settings(max_examples=60, deadline=None)
@given(
    st.tuples(st.integers(1, 12), st.integers(1, 12)).flatmap(
        lambda shape: st.tuples(arrays(np.bool_, shape), arrays(np.bool_, shape))
    )
)
def test_iou_matches_set_reference(pair: tuple[NDArray[np.bool_], NDArray[np.bool_]]) -> None:
    a, b = pair
    assert iou(a, b) == pytest.approx(_iou_reference(a, b))
    assert iou(a, b) == iou(b, a)
    assert iou(a, a) == 1.0


def test_iou_values() -> None:
    a = np.zeros((4, 4), bool)
    b = a.copy()
    assert iou(a, b) == 1.0  # both empty
    a[0, :2] = True
    b[0, 1:3] = True
    assert iou(a, b) == pytest.approx(1 / 3)
    assert iou(a.astype(np.uint8) * 255, b.astype(np.int32)) == pytest.approx(1 / 3)


def test_iou_errors() -> None:
    with pytest.raises(
        PerceptionError, match=r"mask shape \(2, 2\) differs from gt shape \(3, 3\)"
    ):
        iou(np.zeros((2, 2), bool), np.zeros((3, 3), bool))
    with pytest.raises(PerceptionError, match=r"gt must be a bool or integer mask .* float32"):
        iou(np.zeros((2, 2), bool), np.zeros((2, 2), np.float32))
    with pytest.raises(PerceptionError, match=r"mask must be a bool or integer mask .*\(2, 2, 1\)"):
        iou(np.zeros((2, 2, 1), bool), np.zeros((2, 2), bool))
