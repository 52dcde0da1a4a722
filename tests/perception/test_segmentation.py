"""Background removal and the IoU score."""

from __future__ import annotations

from collections.abc import Callable

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from numpy.typing import NDArray

from avlogs.errors import PerceptionError
from avlogs.perception import PerceptionConfig, SegmentationConfig, iou, segment

Frame = tuple[NDArray[np.uint8], NDArray[np.bool_]]


@pytest.mark.parametrize("method", ["border", "hsv", "grabcut"])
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


@pytest.mark.parametrize("method", ["border", "hsv"])
def test_keep_rules(make_frame: Callable[..., Frame], method: str) -> None:
    image, gt = make_frame(center=(700, 380), radius=60, clutter=True)
    everything = segment(image, SegmentationConfig(method=method, keep="all"))  # type: ignore[arg-type]
    assert everything.mask[28:52, 28:62].all() and iou(everything.mask & gt, gt) > 0.9
    largest = segment(image, SegmentationConfig(method=method, keep="largest"))  # type: ignore[arg-type]
    assert iou(largest.mask, gt) > 0.9


@pytest.mark.parametrize("method", ["border", "hsv"])
def test_fill_holes(make_frame: Callable[..., Frame], method: str) -> None:
    image, _ = make_frame()
    image[230:250, 418:438] = 128  # a grey hole in the disc
    filled = segment(image, SegmentationConfig(method=method, fill_holes=True))  # type: ignore[arg-type]
    holed = segment(image, SegmentationConfig(method=method, fill_holes=False, kernel_px=0))  # type: ignore[arg-type]
    assert filled.mask[240, 428] and not holed.mask[240, 428]


def test_hue_ranges_select_red(make_frame: Callable[..., Frame]) -> None:
    image, gt = make_frame(color=(30, 30, 220))  # red in BGR
    red = SegmentationConfig(method="hsv", hue_ranges=((0, 10), (170, 180)))
    assert iou(segment(image, red).mask, gt) > 0.9
    blue_image, _ = make_frame(color=(220, 30, 30))
    assert not segment(blue_image, red).mask.any()


def test_default_method_is_border() -> None:
    assert SegmentationConfig().method == "border"


def _table_scene(
    size: tuple[int, int] = (480, 856), center: tuple[int, int] | None = None, seed: int = 0
) -> Frame:
    """A green object on a saturated, grained orange table with a wall and white paper."""
    h, w = size
    rng = np.random.default_rng(seed)
    rows = np.arange(h, dtype=np.float64)[:, None]
    cols = np.arange(w, dtype=np.float64)[None, :]
    grain = 18.0 * np.sin(cols / w * 40.0 + 3.0 * np.sin(rows / h * 9.0))
    image = np.empty((h, w, 3), np.float64)
    image[:, :, 0] = 70 + 0.5 * grain  # B
    image[:, :, 1] = 140 + grain  # G
    image[:, :, 2] = 210 + grain  # R: an orange, saturated wooden table
    image += rng.normal(0.0, 6.0, size=(h, w, 1))
    image[: h // 10] = (90, 90, 95)  # a grey wall along the top
    image = np.clip(image, 0, 255).astype(np.uint8)
    # White paper touching the right border (clutter that hsv also rejects, by saturation).
    paper = np.array([[w, h // 5], [w - w // 5, h // 3], [w - w // 8, h // 2], [w, h // 2]])
    cv2.fillPoly(image, [paper.astype(np.int32)], (235, 235, 235))
    gt = np.zeros((h, w), np.uint8)
    cx, cy = center if center is not None else (w // 2, h // 2)
    cv2.ellipse(gt, (cx, cy), (w // 12, h // 8), 30.0, 0.0, 360.0, 1, thickness=-1)
    image[gt.astype(bool)] = (60, 170, 40)  # green
    return image, gt.astype(bool)


@pytest.mark.parametrize("size", [(480, 856), (120, 214)])
def test_border_beats_hsv_on_a_saturated_table(size: tuple[int, int]) -> None:
    image, gt = _table_scene(size)
    border = iou(segment(image, SegmentationConfig(method="border")).mask, gt)
    hsv = iou(segment(image, SegmentationConfig(method="hsv")).mask, gt)
    assert border > 0.9
    assert hsv < 0.5  # the table is as saturated as the object


@pytest.mark.parametrize("cx", [790, 820])
def test_border_finds_an_object_partly_out_of_frame(cx: int) -> None:
    image, gt = _table_scene(center=(cx, 300))  # cut by the right border
    assert iou(segment(image).mask, gt) > 0.85
    # Pooling all four sides learns the object's colour as background and loses it.
    assert iou(segment(image, SegmentationConfig(border_sides=1)).mask, gt) < 0.5


def test_edge_weight_prefers_the_object_to_clutter_cut_by_the_frame() -> None:
    image, gt = _table_scene(size=(120, 214), center=(107, 75))
    # Grey-blue clutter sheet, bigger than the object and cut by the left side.
    cv2.rectangle(image, (0, 30), (60, 100), (160, 120, 90), thickness=-1)
    assert iou(segment(image).mask, gt) > 0.8
    assert iou(segment(image, SegmentationConfig(edge_weight=1.0)).mask, gt) < 0.5


def test_border_is_deterministic_and_config_round_trips() -> None:
    image, _ = _table_scene(size=(120, 214))
    assert np.array_equal(segment(image).mask, segment(image).mask)
    cfg = PerceptionConfig(segmentation=SegmentationConfig(kernel_px=None, border_sides=3))
    assert PerceptionConfig.from_json(cfg.to_json()).segmentation == cfg.segmentation


def test_border_keeps_thin_objects_on_a_quarter_scale_decode() -> None:
    image = np.full((120, 214, 3), (70, 140, 210), np.uint8)
    image[:] += np.random.default_rng(1).integers(0, 12, size=(120, 214, 1)).astype(np.uint8)
    gt = np.zeros((120, 214), np.uint8)
    cv2.line(gt, (80, 40), (130, 85), 1, thickness=4)  # a pen, 4 px wide
    image[gt.astype(bool)] = (60, 170, 40)
    # min_work_px keeps the 214x120 decode at full size; work_scale alone gives 54x30.
    kept = iou(segment(image).mask, gt.astype(bool))
    coarse = iou(segment(image, SegmentationConfig(min_work_px=0)).mask, gt.astype(bool))
    assert kept > 0.7 and kept > coarse + 0.1


def test_uniform_image_gives_empty_mask() -> None:
    image = np.full((48, 64, 3), 128, np.uint8)
    for method in ("border", "hsv", "grabcut"):
        result = segment(image, SegmentationConfig(method=method))
        assert not result.mask.any()


def test_full_scale_and_tiny_images() -> None:
    rng = np.random.default_rng(0)
    tiny = rng.integers(0, 256, size=(2, 3, 3)).astype(np.uint8)
    for method in ("none", "border", "hsv", "grabcut"):
        cfg = SegmentationConfig(method=method, work_scale=1.0)
        assert segment(tiny, cfg).mask.shape == (2, 3)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"method": "otsu"},
            r"SegmentationConfig\.method must be one of \['none', 'border', 'hsv', 'grabcut'\],"
            r" got 'otsu'",
        ),
        (
            {"keep": "biggest"},
            r"SegmentationConfig\.keep must be one of \['all', 'largest', 'center'\],"
            r" got 'biggest'",
        ),
        (
            {"fill_holes": 1},
            r"SegmentationConfig\.fill_holes must be one of \[True, False\], got 1",
        ),
        ({"hue_ranges": None}, r"SegmentationConfig\.hue_ranges must be a sequence .* got None"),
        ({"hue_ranges": ((0, 10, 20),)}, r"SegmentationConfig\.hue_ranges\[0\] must be a \(low"),
        ({"hue_ranges": ("ab",)}, r"SegmentationConfig\.hue_ranges\[0\] must be a \(low"),
        (
            {"hue_ranges": ((0, 10), (170, float("nan")))},
            r"SegmentationConfig\.hue_ranges\[1\]\[1\] must be an int in \[0, 180\], got nan",
        ),
        (
            {"hue_ranges": ((0.5, 10),)},
            r"SegmentationConfig\.hue_ranges\[0\]\[0\] must be an int in \[0, 180\], got 0\.5",
        ),
        (
            {"hue_ranges": ((170, 181),)},
            r"SegmentationConfig\.hue_ranges\[0\]\[1\] must be an int in \[0, 180\], got 181",
        ),
        (
            {"s_min": float("nan")},
            r"SegmentationConfig\.s_min must be an int in \[0, 255\], got nan",
        ),
        ({"v_max": 200.0}, r"SegmentationConfig\.v_max must be an int in \[0, 255\], got 200\.0"),
        ({"blur_px": True}, r"SegmentationConfig\.blur_px must be an int >= 0, got True"),
        ({"rect_frac": float("nan")}, r"SegmentationConfig\.rect_frac must be in \(0, 1\]"),
        ({"work_scale": float("inf")}, r"SegmentationConfig\.work_scale must be in \(0, 1\]"),
        ({"work_scale": 0.0}, r"work_scale must be in \(0, 1\], got 0.0"),
        ({"s_min": 300}, r"s_min must be an int in \[0, 255\], got 300"),
        ({"v_min": 200, "v_max": 100}, r"v_min \(200\) must not exceed v_max \(100\)"),
        ({"hue_ranges": ((10, 5),)}, r"hue_ranges entries .* got \(10, 5\)"),
        ({"kernel_px": -1}, r"kernel_px must be an int >= 0, got -1"),
        ({"min_work_px": -1}, r"min_work_px must be an int >= 0, got -1"),
        ({"min_work_px": 1.5}, r"min_work_px must be an int >= 0, got 1.5"),
        ({"border_frac": 0.0}, r"border_frac must be in \(0, 0.5\), got 0.0"),
        ({"border_frac": 0.5}, r"border_frac must be in \(0, 0.5\), got 0.5"),
        ({"hist_bins": 1}, r"hist_bins must be an int in \[2, 180\], got 1"),
        ({"hist_bins": 256}, r"hist_bins must be an int in \[2, 180\], got 256"),
        ({"bg_max": 0.0}, r"bg_max must be in \(0, 1\], got 0.0"),
        ({"bg_max": 1.5}, r"bg_max must be in \(0, 1\], got 1.5"),
        ({"blur_px": -2}, r"blur_px must be an int >= 0, got -2"),
        ({"border_sides": 0}, r"border_sides must be an int in \[1, 4\], got 0"),
        ({"border_sides": 5}, r"border_sides must be an int in \[1, 4\], got 5"),
        ({"edge_weight": -0.1}, r"edge_weight must be in \[0, 1\], got -0.1"),
        ({"edge_weight": 2.0}, r"edge_weight must be in \[0, 1\], got 2.0"),
        ({"center_sigma": 0.0}, r"center_sigma must be > 0"),
        ({"min_area_frac": 1.0}, r"min_area_frac must be in \[0, 1\)"),
        ({"rect_frac": 1.5}, r"rect_frac must be in \(0, 1\]"),
        ({"iterations": 0}, r"iterations must be a positive int, got 0"),
        ({"iterations": 1.5}, r"iterations must be a positive int, got 1.5"),
        ({"kernel_px": 3.5}, r"kernel_px must be an int >= 0, got 3.5"),
        ({"center_sigma": float("nan")}, r"center_sigma must be > 0, got nan"),
        ({"bg_max": float("inf")}, r"bg_max must be in \(0, 1\], got inf"),
        ({"work_scale": True}, r"work_scale must be in \(0, 1\], got True"),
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
