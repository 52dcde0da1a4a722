"""CnnConfig: presets, derived sizes, checks."""

from __future__ import annotations

import pytest

from avlogs.errors import ModelError
from avlogs.models import CnnConfig
from avlogs.types import DEFAULT_CLASSES


def test_defaults_and_presets() -> None:
    cfg = CnnConfig()
    assert (cfg.height_px, cfg.width_px, cfg.in_channels) == (120, 214, 3)
    assert cfg.class_names == DEFAULT_CLASSES and cfg.num_classes == 5
    assert cfg.feature_hw == (12, 22) and cfg.fc_in_features == 16 * 12 * 22
    paper = CnnConfig.paper()
    assert paper.input_shape == (3, 460, 856)
    assert paper.feature_hw == (50, 94)
    code = CnnConfig.authors_code()
    assert code.input_shape == (1, 71, 128)
    assert code.class_names == ("box", "circle", "cup", "pen", "rectangle")


def test_flops_analytic() -> None:
    cfg = CnnConfig()
    conv1 = 2 * 116 * 210 * 32 * 3 * 25
    conv2 = 2 * 36 * 68 * 16 * 32 * 9
    fc = 2 * 4224 * 5
    assert cfg.flops_per_image() == conv1 + conv2 + fc


def test_smallest_size() -> None:
    side = CnnConfig().min_size_px
    assert CnnConfig(height_px=side, width_px=side).feature_hw == (1, 1)
    with pytest.raises(ModelError, match=rf"input {side - 1}x{side} \(HxW\) is too small"):
        CnnConfig(height_px=side - 1, width_px=side)


def test_dict_round_trip() -> None:
    for cfg in (CnnConfig(), CnnConfig.paper(), CnnConfig.authors_code()):
        assert CnnConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(ModelError, match=r"Not a CnnConfig dict .*'depth'"):
        CnnConfig.from_dict({"depth": 3})


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"height_px": 0}, r"CnnConfig.height_px must be a positive int, got 0"),
        ({"width_px": 10.5}, r"CnnConfig.width_px must be a positive int, got 10.5"),
        ({"conv1_kernel": True}, r"CnnConfig.conv1_kernel must be a positive int, got True"),
        ({"in_channels": 4}, r"in_channels must be 3 \(colour\) or 1 \(grey\), got 4"),
        ({"class_names": ("a",)}, r"class_names must be at least 2 distinct names"),
        ({"class_names": ("a", "a")}, r"class_names must be at least 2 distinct names"),
    ],
)
def test_bad_config_raises(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(ModelError, match=match):
        CnnConfig(**kwargs)  # type: ignore[arg-type]
