"""perceive(): the single entry point, its config serialisation and the classifier hook."""

from __future__ import annotations

import json
from collections.abc import Callable

import numpy as np
import pytest
from numpy.typing import NDArray

from avlogs.errors import PerceptionError
from avlogs.perception import (
    Classifier,
    PerceptionConfig,
    RegionConfig,
    SegmentationConfig,
    perceive,
    segment,
    spectral_residual,
)

Frame = tuple[NDArray[np.uint8], NDArray[np.bool_]]


class _MeanClassifier:
    """A stand-in classifier: probabilities from the mean colour of what it sees."""

    class_names = ("a", "b", "c")

    def __init__(self) -> None:
        self.seen: list[NDArray[np.uint8]] = []

    def predict_proba(self, images: NDArray[np.uint8]) -> NDArray[np.float32]:
        self.seen.append(images)
        m = images.reshape(images.shape[0], -1, 3).mean(axis=1).astype(np.float32) + 1.0
        return np.asarray(m / m.sum(axis=1, keepdims=True), np.float32)


class _BadClassifier(_MeanClassifier):
    def predict_proba(self, images: NDArray[np.uint8]) -> NDArray[np.float32]:
        return np.ones((1, 2), np.float32)


def test_perceive_without_classifier(make_frame: Callable[..., Frame]) -> None:
    image, gt = make_frame(center=(500, 200))
    result = perceive(image)
    seg = segment(image)
    assert np.array_equal(result.mask, seg.mask)
    assert np.array_equal(result.segmented, seg.image)
    assert np.array_equal(result.saliency, spectral_residual(seg.image))
    assert result.probabilities is None and result.class_names == ()
    top = result.top_region
    assert top is not None and gt[round(top.y_px), round(top.x_px)]
    for array in (result.mask, result.segmented, result.saliency):
        assert not array.flags.writeable


def test_perceive_with_classifier(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    clf = _MeanClassifier()
    assert isinstance(clf, Classifier)
    result = perceive(image, PerceptionConfig(), clf)
    assert result.class_names == ("a", "b", "c")
    assert result.probabilities is not None and result.probabilities.shape == (3,)
    assert float(result.probabilities.sum()) == pytest.approx(1.0)
    assert clf.seen[0].shape == (1, 480, 856, 3)
    assert np.array_equal(clf.seen[0][0], result.segmented)
    raw = PerceptionConfig(classifier_input="raw", saliency_input="raw")
    result_raw = perceive(image, raw, clf)
    assert np.array_equal(clf.seen[1][0], image)
    assert np.array_equal(result_raw.saliency, spectral_residual(image))


def test_perceive_is_deterministic(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame(seed=3)
    for cfg in (PerceptionConfig.paper(), PerceptionConfig.authors_code()):
        a, b = perceive(image, cfg), perceive(image, cfg)
        assert np.array_equal(a.saliency, b.saliency) and a.regions == b.regions


def test_authors_code_preset(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame(color=(30, 30, 220))
    result = perceive(image, PerceptionConfig.authors_code())
    assert len(result.regions) == 1 and result.regions[0].area_px == 1


def test_config_json_round_trip_and_key() -> None:
    for cfg in (
        PerceptionConfig(),
        PerceptionConfig.authors_code(),
        PerceptionConfig(regions=RegionConfig(max_regions=3), saliency_input="raw"),
    ):
        text = cfg.to_json()
        assert json.loads(text) == cfg.to_dict()
        again = PerceptionConfig.from_json(text)
        assert again == cfg and hash(again) == hash(cfg)
        assert again.key() == cfg.key() and len(cfg.key()) == 16
    assert PerceptionConfig().key() != PerceptionConfig.authors_code().key()
    # Stable across runs: pin the text of the default config's key input.
    assert PerceptionConfig().to_json().startswith('{"classifier_input":"segmented",')


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("not json", r"Not a PerceptionConfig JSON"),
        ("{}", r"Not a PerceptionConfig JSON \('segmentation'\)"),
        (
            PerceptionConfig().to_json().replace('"k_std":3.0', '"k_sd":3.0'),
            r"Not a PerceptionConfig JSON .*k_sd",
        ),
        (
            PerceptionConfig().to_json().replace('"connectivity":8', '"connectivity":5'),
            r"RegionConfig\.connectivity must be one of \[4, 8\], got 5\.",
        ),
    ],
)
def test_bad_json_raises(text: str, match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        PerceptionConfig.from_json(text)


def test_bad_config_raises() -> None:
    with pytest.raises(PerceptionError, match=r"PerceptionConfig.segmentation must be a Segment"):
        PerceptionConfig(segmentation=RegionConfig())  # type: ignore[arg-type]
    with pytest.raises(
        PerceptionError,
        match=r"PerceptionConfig\.saliency_input must be one of \['segmented', 'raw'\], got 'mask'",
    ):
        PerceptionConfig(saliency_input="mask")  # type: ignore[arg-type]
    with pytest.raises(PerceptionError, match=r"PerceptionConfig\.classifier_input .* got None"):
        PerceptionConfig(classifier_input=None)  # type: ignore[arg-type]


def test_bad_inputs_raise(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    with pytest.raises(PerceptionError, match=r"perceive\(\) needs a uint8 BGR image of shape"):
        perceive(image[:, :, 0])
    with pytest.raises(PerceptionError, match=r"perceive\(\) got an empty image"):
        perceive(image[:0])
    with pytest.raises(PerceptionError, match=r"returned shape \(1, 2\); expected \(1, 3\)"):
        perceive(image, classifier=_BadClassifier())


def test_none_segmentation(make_frame: Callable[..., Frame]) -> None:
    image, _ = make_frame()
    cfg = PerceptionConfig(segmentation=SegmentationConfig(method="none"))
    result = perceive(image, cfg)
    assert result.mask.all() and np.array_equal(result.segmented, image)


_CONFIGS = {
    "paper": PerceptionConfig.paper(),
    "authors_code": PerceptionConfig.authors_code(),
    "raw_saliency": PerceptionConfig(saliency_input="raw"),
    "hsv": PerceptionConfig(segmentation=SegmentationConfig(method="hsv")),
    "grabcut": PerceptionConfig(segmentation=SegmentationConfig(method="grabcut")),
    "no_segmentation": PerceptionConfig(segmentation=SegmentationConfig(method="none")),
    "brightest_pixel": PerceptionConfig(regions=RegionConfig(rule="brightest_pixel")),
}


def _blank(kind: str, make_frame: Callable[..., Frame]) -> NDArray[np.uint8]:
    h, w = 480, 856
    if kind == "black":
        return np.zeros((h, w, 3), np.uint8)
    if kind == "white":
        return np.full((h, w, 3), 255, np.uint8)
    if kind == "grey":
        return np.full((h, w, 3), 128, np.uint8)
    if kind == "saturated_red":
        return np.full((h, w, 3), (0, 0, 255), np.uint8)
    if kind == "saturated_green":
        return np.full((h, w, 3), (0, 255, 0), np.uint8)
    # An object so close that it covers the frame: the factory's disc, larger than it.
    colour = (30, 30, 220) if kind == "red_object_fills_frame" else (40, 60, 200)
    image, gt = make_frame(color=colour, radius=2000)
    assert gt.all()
    return image


@pytest.mark.parametrize("config", _CONFIGS.values(), ids=_CONFIGS.keys())
@pytest.mark.parametrize(
    "kind",
    [
        "black",
        "white",
        "grey",
        "saturated_red",
        "saturated_green",
        "object_fills_frame",
        "red_object_fills_frame",
    ],
)
def test_a_blank_frame_has_no_region(
    kind: str, config: PerceptionConfig, make_frame: Callable[..., Frame]
) -> None:
    result = perceive(_blank(kind, make_frame), config)
    assert result.regions == () and result.top_region is None


@pytest.mark.parametrize("config", ["authors_code", "hsv"])
def test_a_textured_object_filling_the_frame_has_no_region(config: str) -> None:
    # Noisy, so its saliency map has regions; the mask fills the frame: nothing to centre.
    rng = np.random.default_rng(0)
    noise = rng.integers(-25, 26, size=(480, 856, 3))
    image = np.clip(np.array([30, 30, 220]) + noise, 0, 255).astype(np.uint8)
    cfg = _CONFIGS[config]
    result = perceive(image, cfg)
    assert result.mask.all() and result.regions == ()
    # The same frame without segmentation does have regions: the mask rule removed them.
    assert perceive(image, _CONFIGS["no_segmentation"]).regions
