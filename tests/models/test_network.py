"""The plain module and preprocessing."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import torch

from avlogs.errors import ModelError
from avlogs.models import CnnConfig, build_model, predict_proba, preprocess, to_batch_array


def test_layers_match_the_paper() -> None:
    model = build_model(CnnConfig())
    assert model.conv1.in_channels == 3 and model.conv1.out_channels == 32
    assert model.conv1.kernel_size == (5, 5)
    assert model.conv2.out_channels == 16 and model.conv2.kernel_size == (3, 3)
    assert model.pool1.kernel_size == 3 and model.pool2.kernel_size == 3
    assert model.fc.in_features == 4224 and model.fc.out_features == 5


def test_forward_shape_and_probabilities() -> None:
    cfg = CnnConfig.authors_code()
    model = build_model(cfg, seed=0)
    x = torch.rand(3, *cfg.input_shape)
    assert model(x).shape == (3, 5)
    p = predict_proba(model, x)
    assert torch.allclose(p.sum(dim=1), torch.ones(3))
    assert model.training  # mode restored


def test_seed_is_deterministic_and_leaves_global_rng() -> None:
    state = torch.random.get_rng_state()
    a = build_model(CnnConfig(), seed=7)
    b = build_model(CnnConfig(), seed=7)
    assert torch.equal(torch.random.get_rng_state(), state)
    for pa, pb in zip(a.parameters(), b.parameters(), strict=True):
        assert torch.equal(pa, pb)
    c = build_model(CnnConfig(), seed=8)
    assert not torch.equal(a.conv1.weight, c.conv1.weight)


def test_wrong_input_shape_raises() -> None:
    model = build_model(CnnConfig())
    with pytest.raises(
        ModelError, match=r"built for inputs of shape \(N, 3, 120, 214\) .* got \(1, 3, 460, 856\)"
    ):
        model(torch.rand(1, 3, 460, 856))
    with pytest.raises(ModelError, match=r"\(N, 3, 120, 214\) \(NCHW\), got \(1, 1, 120, 214\)"):
        model(torch.rand(1, 1, 120, 214))
    with pytest.raises(ModelError, match=r"got \(3, 120, 214\)"):
        model(torch.rand(3, 120, 214))
    with pytest.raises(ModelError, match=r"floating-point input tensor, got dtype torch.uint8"):
        model(torch.zeros(1, 3, 120, 214, dtype=torch.uint8))


def test_preprocess_scales_and_orders_channels() -> None:
    cfg = CnnConfig(height_px=20, width_px=30)
    frames = np.zeros((2, 20, 30, 3), np.uint8)
    frames[..., 0], frames[..., 1], frames[..., 2] = 0, 51, 255
    x = preprocess(frames, cfg)
    assert x.shape == (2, 3, 20, 30) and x.dtype == torch.float32
    assert x.is_contiguous()
    assert torch.allclose(x[:, 1], torch.full((2, 20, 30), 0.2))
    assert float(x[:, 2].min()) == 1.0 and float(x[:, 0].max()) == 0.0
    x_cl = preprocess(frames, cfg, channels_last=True)
    assert x_cl.is_contiguous(memory_format=torch.channels_last) and torch.equal(x_cl, x)


def test_preprocess_resizes_and_converts_to_grey() -> None:
    rng = np.random.default_rng(0)
    frame = rng.integers(0, 256, size=(480, 856, 3)).astype(np.uint8)
    cfg = CnnConfig.authors_code()
    batch = to_batch_array(frame, cfg)
    expected = cv2.cvtColor(
        cv2.resize(frame, (128, 71), interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2GRAY
    )
    assert batch.shape == (1, 71, 128, 1) and np.array_equal(batch[0, :, :, 0], expected)
    x = preprocess(frame, cfg)
    assert x.shape == (1, 1, 71, 128)
    assert torch.allclose(x[0, 0], torch.from_numpy(expected).float() / 255)


@pytest.mark.parametrize(
    ("images", "match"),
    [
        (np.zeros((1, 120, 214, 3), np.float32), r"uint8 BGR frames .* dtype float32"),
        (
            np.zeros((1, 120, 214), np.uint8),
            r"\(N, H, W, 3\) or \(H, W, 3\); got array .* \(1, 120, 214\)",
        ),
        (np.zeros((120, 214, 1), np.uint8), r"got array of dtype uint8, shape \(120, 214, 1\)"),
        (np.zeros((0, 120, 214, 3), np.uint8), r"empty batch of shape \(0, 120, 214, 3\)"),
        ("frame", r"got str"),
    ],
)
def test_preprocess_bad_input_raises(images: object, match: str) -> None:
    with pytest.raises(ModelError, match=match):
        preprocess(images, CnnConfig())  # type: ignore[arg-type]


def test_preprocess_without_resize_checks_size() -> None:
    frames = np.zeros((1, 480, 856, 3), np.uint8)
    with pytest.raises(
        ModelError, match=r"built for 214x120 \(WxH\) frames, i.e. input \(N, 120, 214, 3\)"
    ):
        preprocess(frames, CnnConfig(), resize=False)
