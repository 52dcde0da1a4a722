"""FastClassifier gives the plain module's outputs."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from avlogs.errors import ModelError
from avlogs.models import CnnConfig, FastClassifier, build_model, predict_proba, preprocess
from avlogs.perception import Classifier

CONFIGS = {
    "default": CnnConfig(),
    "authors-grey": CnnConfig.authors_code(),
    "odd-size": CnnConfig(height_px=53, width_px=41, class_names=("x", "y", "z")),
}


@pytest.mark.parametrize("name", list(CONFIGS))
@pytest.mark.parametrize(
    ("micro_batch", "band_bytes"), [(8, 8 << 20), (1, 1), (3, 40_000), (64, 1 << 30)]
)
def test_fast_equals_plain(name: str, micro_batch: int, band_bytes: int) -> None:
    cfg = CONFIGS[name]
    seed = list(CONFIGS).index(name) * 100 + micro_batch
    model = build_model(cfg, seed=seed)
    with torch.no_grad():  # random weights beyond the default init's range, too
        for p in model.parameters():
            p.mul_(3.0)
    fast = FastClassifier(model, micro_batch=micro_batch, band_bytes=band_bytes)
    gen = torch.Generator().manual_seed(seed)
    x = torch.rand(11, *cfg.input_shape, generator=gen)
    model.eval()
    with torch.no_grad():
        expected = model(x)
    torch.testing.assert_close(fast.logits(x), expected, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(
        fast.logits(x.contiguous(memory_format=torch.channels_last)), expected, atol=1e-5, rtol=1e-5
    )


def test_fast_equals_plain_at_paper_size() -> None:
    cfg = CnnConfig.paper()
    model = build_model(cfg, seed=1).eval()
    x = torch.rand(2, *cfg.input_shape, generator=torch.Generator().manual_seed(1))
    with torch.no_grad():
        expected = model(x)
    torch.testing.assert_close(FastClassifier(model).logits(x), expected, atol=1e-5, rtol=1e-5)


def test_predict_proba_from_uint8_frames() -> None:
    cfg = CnnConfig()
    model = build_model(cfg, seed=2)
    clf = FastClassifier(model)
    assert isinstance(clf, Classifier)
    assert clf.class_names == cfg.class_names and clf.config is cfg
    rng = np.random.default_rng(2)
    frames = rng.integers(0, 256, size=(3, 480, 856, 3)).astype(np.uint8)
    proba = clf.predict_proba(frames)
    assert proba.shape == (3, 5) and proba.dtype == np.float32
    np.testing.assert_allclose(proba.sum(axis=1), 1.0, rtol=1e-6)
    expected = predict_proba(model, preprocess(frames, cfg)).numpy()
    np.testing.assert_allclose(proba, expected, atol=1e-6)
    np.testing.assert_allclose(clf.predict_logits(frames[0]), clf.predict_logits(frames[:1]))
    assert model.training  # untouched


def test_wrong_size_raises_naming_expected_shape() -> None:
    clf = FastClassifier(build_model(CnnConfig()), resize=False)
    with pytest.raises(
        ModelError, match=r"built for 214x120 \(WxH\) frames, i.e. input \(N, 120, 214, 3\)"
    ):
        clf.predict_proba(np.zeros((1, 480, 856, 3), np.uint8))
    with pytest.raises(
        ModelError, match=r"inputs of shape \(N, 3, 120, 214\) \(NCHW\), got \(2, 3, 60, 107\)"
    ):
        clf.logits(torch.rand(2, 3, 60, 107))
    with pytest.raises(ModelError, match=r"uint8 BGR frames .* dtype float64"):
        clf.predict_proba(np.zeros((1, 120, 214, 3)))  # type: ignore[arg-type]
    with pytest.raises(
        ModelError, match=r"\(N, H, W, 3\) or \(H, W, 3\); got array .* \(1, 120, 214, 4\)"
    ):
        clf.predict_proba(np.zeros((1, 120, 214, 4), np.uint8))
    with pytest.raises(ModelError, match=r"empty batch"):
        clf.predict_proba(np.zeros((0, 120, 214, 3), np.uint8))


def test_bad_arguments_raise() -> None:
    with pytest.raises(ModelError, match=r"needs a PaperCnn \(from build_model\), got Linear"):
        FastClassifier(torch.nn.Linear(2, 2))  # type: ignore[arg-type]
    model = build_model(CnnConfig())
    with pytest.raises(ModelError, match=r"micro_batch must be >= 1, got 0"):
        FastClassifier(model, micro_batch=0)
    with pytest.raises(ModelError, match=r"band_bytes must be >= 1, got 0"):
        FastClassifier(model, band_bytes=0)


def test_snapshot_of_weights() -> None:
    model = build_model(CnnConfig(), seed=3)
    clf = FastClassifier(model)
    x = torch.rand(1, *CnnConfig().input_shape)
    before = clf.logits(x)
    with torch.no_grad():
        model.fc.bias.add_(1.0)
    torch.testing.assert_close(clf.logits(x), before)
