"""Spectral residual saliency: bit-exact against opencv-contrib reference maps."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from avlogs.errors import PerceptionError
from avlogs.perception import SaliencyConfig, compute_saliency, spectral_residual

FIXTURES = Path(__file__).resolve().parents[2] / ".." / "shared" / "fixtures" / "saliency"
MANIFEST = FIXTURES / "manifest.json"
NAMES = ["ref1_disc", "ref2_gradient_box", "ref3_noise_blobs"]


def _manifest() -> dict[str, dict[str, object]]:
    if not MANIFEST.is_file():
        pytest.skip(
            f"saliency fixtures not found at {FIXTURES.resolve()} (expected shared/ beside "
            "the repository root)"
        )
    files: dict[str, dict[str, object]] = json.loads(MANIFEST.read_text())["files"]
    return files


@pytest.mark.parametrize("name", NAMES)
def test_bit_exact_against_contrib(name: str) -> None:
    entry = _manifest()[name]
    image = np.asarray(
        cv2.imread(str(FIXTURES / str(entry["input_png"])), cv2.IMREAD_COLOR), np.uint8
    )
    reference = np.load(FIXTURES / str(entry["saliency_npy"]))
    result = spectral_residual(image)
    assert result.dtype == np.float32
    assert list(result.shape) == entry["shape"]
    assert float(np.abs(result - reference).max()) == 0.0
    digest = hashlib.sha256(np.ascontiguousarray(result).tobytes()).hexdigest()
    assert digest == entry["sha256_float32_bytes"]
    assert np.array_equal(compute_saliency(image, SaliencyConfig()), result)


def test_grey_input_equals_bgr_input() -> None:
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, size=(60, 90, 3)).astype(np.uint8)
    grey = np.asarray(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), np.uint8)
    assert np.array_equal(spectral_residual(image), spectral_residual(grey))


def test_range_and_shape_on_odd_sizes() -> None:
    rng = np.random.default_rng(2)
    image = rng.integers(0, 256, size=(7, 333, 3)).astype(np.uint8)
    result = spectral_residual(image)
    assert result.shape == (7, 333)
    assert float(result.min()) >= 0.0 and float(result.max()) <= 1.0


def test_custom_reduced_size() -> None:
    rng = np.random.default_rng(3)
    image = rng.integers(0, 256, size=(120, 214, 3)).astype(np.uint8)
    result = compute_saliency(image, SaliencyConfig(width_px=32, height_px=32))
    assert result.shape == (120, 214)
    assert not np.array_equal(result, spectral_residual(image))


@pytest.mark.parametrize(
    ("image", "match"),
    [
        (np.zeros((10, 10, 3), np.float32), r"uint8 image of shape \(H, W\) or \(H, W, 3\)"),
        (np.zeros((10, 10, 4), np.uint8), r"got array of dtype uint8, shape \(10, 10, 4\)"),
        (np.zeros((0, 10), np.uint8), r"empty image of shape \(0, 10\)"),
        ([[1, 2], [3, 4]], r"got list"),
    ],
)
def test_bad_image_raises(image: object, match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        spectral_residual(image)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"method": "fine"},
            r"SaliencyConfig\.method must be one of \['spectral_residual'\], got 'fine'",
        ),
        ({"width_px": 2}, r"SaliencyConfig\.width_px must be an int >= 4, got 2"),
        ({"height_px": 64.0}, r"SaliencyConfig\.height_px must be an int >= 4, got 64\.0"),
        ({"width_px": float("nan")}, r"SaliencyConfig\.width_px must be an int >= 4, got nan"),
        ({"height_px": True}, r"SaliencyConfig\.height_px must be an int >= 4, got True"),
    ],
)
def test_bad_config_raises(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(PerceptionError, match=match):
        SaliencyConfig(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "image",
    [
        np.zeros((480, 856, 3), np.uint8),
        np.full((480, 856, 3), 255, np.uint8),
        np.full((120, 214, 3), (0, 255, 0), np.uint8),
        np.full((37, 53), 128, np.uint8),
    ],
    ids=["black", "white", "green", "grey-odd-size"],
)
def test_a_constant_image_has_an_all_zero_map(image: np.ndarray) -> None:
    # Contrib gives an impulse at pixel (0, 0) here (zero-phase spectrum): a fake region.
    result = spectral_residual(image)
    assert result.dtype == np.float32 and result.shape == image.shape[:2]
    assert not result.any()
