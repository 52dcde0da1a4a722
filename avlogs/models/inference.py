"""Fast inference for the paper's CNN: same outputs as the module, several times faster.

What makes it fast (measured in ``benchmarks/perception.py``):

- **Pool before tanh.** tanh is increasing, so ``maxpool(tanh(x)) == tanh(maxpool(x))``
  exactly; pooling first applies tanh to 9x fewer values.
- **channels_last** (NHWC) tensors, the layout oneDNN's CPU convolutions prefer.
- **Cache-sized work.** The first convolution's output (32 channels at almost the full
  input size) is by far the largest tensor; it is produced in micro-batches and, for
  large inputs, in bands of rows, each pooled at once, so it never leaves the cache. A
  band of pooled rows ``[r0, r1)`` reads input rows ``[pool1·r0, pool1·r1 + k1 − 1)``.
- ``torch.inference_mode`` and weights prepared once.
"""

from __future__ import annotations

import math

import numpy as np
import torch
import torch.nn.functional as F
from numpy.typing import NDArray

from avlogs.errors import ModelError
from avlogs.models.config import CnnConfig
from avlogs.models.dataset import FrameSet
from avlogs.models.network import PaperCnn, check_input
from avlogs.models.preprocess import preprocess, to_input

__all__ = ["FastClassifier", "evaluate_frames", "predict_logits"]


class FastClassifier:
    """Batched, fast CPU inference with a :class:`~avlogs.models.network.PaperCnn`.

    Takes a snapshot of the model's weights at construction (later training of the
    module is not seen; build a new classifier). Satisfies
    :class:`avlogs.perception.Classifier`.

    Example:
        >>> import numpy as np
        >>> from avlogs.models import CnnConfig, FastClassifier, build_model
        >>> clf = FastClassifier(build_model(CnnConfig(), seed=0))
        >>> frames = np.zeros((2, 480, 856, 3), np.uint8)
        >>> clf.predict_proba(frames).shape
        (2, 5)
    """

    def __init__(
        self,
        model: PaperCnn,
        *,
        micro_batch: int = 8,
        band_bytes: int = 8 << 20,
        resize: bool = True,
    ) -> None:
        """Prepare the fast path.

        Args:
            model: The network (any mode; its weights are copied, detached, float32).
            micro_batch: Images per forward chunk; small chunks keep the first layer's
                output in cache (8 measured best at 120x214 on 2 cores).
            band_bytes: Target size in bytes of one chunk's first-layer output; inputs
                whose output exceeds it are processed in bands of rows.
            resize: Resize frames of another size to the model's input (``INTER_AREA``);
                if false, such frames raise :class:`~avlogs.errors.ModelError`.

        Raises:
            ModelError: If ``model`` is not a PaperCnn or a parameter is out of range.
        """
        if not isinstance(model, PaperCnn):
            raise ModelError(
                f"FastClassifier needs a PaperCnn (from build_model), got {type(model).__name__}."
            )
        if micro_batch < 1:
            raise ModelError(f"micro_batch must be >= 1, got {micro_batch!r}.")
        if band_bytes < 1:
            raise ModelError(f"band_bytes must be >= 1, got {band_bytes!r}.")
        cfg = model.config
        self._config = cfg
        self._micro_batch = micro_batch
        self._resize = resize
        cl = torch.channels_last
        with torch.no_grad():
            self._w1 = model.conv1.weight.detach().float().clone().contiguous(memory_format=cl)
            self._b1 = (
                model.conv1.bias.detach().float().clone() if model.conv1.bias is not None else None
            )
            self._w2 = model.conv2.weight.detach().float().clone().contiguous(memory_format=cl)
            self._b2 = (
                model.conv2.bias.detach().float().clone() if model.conv2.bias is not None else None
            )
            self._wfc = model.fc.weight.detach().float().clone()
            self._bfc = (
                model.fc.bias.detach().float().clone() if model.fc.bias is not None else None
            )
        self._band_bytes = band_bytes
        w1_out = cfg.width_px - cfg.conv1_kernel + 1
        # Bytes of first-layer output per image and pooled row (float32).
        self._row_bytes = cfg.pool1 * w1_out * cfg.conv1_channels * 4

    @property
    def config(self) -> CnnConfig:
        """The network's configuration."""
        return self._config

    @property
    def class_names(self) -> tuple[str, ...]:
        """Class names, in the order of the probability columns."""
        return self._config.class_names

    def _layer1(self, x: torch.Tensor) -> torch.Tensor:
        cfg = self._config
        k, p = cfg.conv1_kernel, cfg.pool1
        pooled_rows = (x.shape[2] - k + 1) // p
        band_rows = max(1, self._band_bytes // (x.shape[0] * self._row_bytes))
        if band_rows >= pooled_rows:
            return F.max_pool2d(F.conv2d(x, self._w1, self._b1), p).tanh_()
        bands = []
        for r0 in range(0, pooled_rows, band_rows):
            r1 = min(pooled_rows, r0 + band_rows)
            band = x[:, :, p * r0 : p * r1 + k - 1, :]
            bands.append(F.max_pool2d(F.conv2d(band, self._w1, self._b1), p))
        return torch.cat(bands, dim=2).tanh_()

    def _forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self._layer1(x)
        y = F.max_pool2d(F.conv2d(y, self._w2, self._b2), self._config.pool2).tanh_()
        return F.linear(torch.flatten(y, 1), self._wfc, self._bfc)

    def logits(self, x: torch.Tensor) -> torch.Tensor:
        """Compute logits from a preprocessed float tensor.

        Args:
            x: float tensor (N, C, H, W) of the model's input shape, any memory format.

        Returns:
            Logits (N, num_classes), float32.

        Raises:
            ModelError: If ``x`` does not have the model's input shape.
        """
        check_input(x, self._config)
        with torch.inference_mode():
            x = x.to(torch.float32).contiguous(memory_format=torch.channels_last)
            chunks = [
                self._forward(x[i : i + self._micro_batch])
                for i in range(0, x.shape[0], self._micro_batch)
            ]
            return torch.cat(chunks, dim=0)

    def predict_logits(self, images: NDArray[np.uint8]) -> NDArray[np.float32]:
        """Compute logits for uint8 BGR frames.

        Args:
            images: uint8 BGR frames (N, H, W, 3) or one frame (H, W, 3); resized to the
                model's input unless the classifier was built with ``resize=False``.

        Returns:
            float32 logits (N, num_classes).

        Raises:
            ModelError: If the frames are not uint8 (N, H, W, 3), are empty, or (without
                resizing) have another size than the model's input.
        """
        x = preprocess(images, self._config, resize=self._resize, channels_last=True)
        return self.logits(x).numpy()

    def predict_proba(self, images: NDArray[np.uint8]) -> NDArray[np.float32]:
        """Compute class probabilities for uint8 BGR frames.

        Args:
            images: As :meth:`predict_logits`.

        Returns:
            float32 probabilities (N, num_classes); each row sums to 1 (softmax).

        Raises:
            ModelError: As :meth:`predict_logits`.
        """
        x = preprocess(images, self._config, resize=self._resize, channels_last=True)
        with torch.inference_mode():
            return torch.softmax(self.logits(x), dim=1).numpy()


def predict_logits(
    model: torch.nn.Module,
    images: NDArray[np.uint8],
    *,
    batch_size: int = 64,
    device: str | torch.device = "cpu",
    channels_last: bool = True,
) -> NDArray[np.float32]:
    """Compute logits for frames at the input size, in eval mode, without gradients.

    Args:
        model: A :class:`PaperCnn` (its mode is restored afterwards).
        images: uint8 (N, H, W, C) at the model's input size (e.g. ``FrameSet.images``).
        batch_size: Images per forward pass.
        device: Where to run.
        channels_last: Feed NHWC tensors.

    Returns:
        float32 logits (N, num_classes).

    Raises:
        ModelError: If the frames do not have the model's input shape.
    """
    if batch_size < 1:
        raise ModelError(f"batch_size must be >= 1, got {batch_size!r}.")
    n_out = model.config.num_classes if isinstance(model, PaperCnn) else 0
    was = model.training
    model.eval()
    out: list[NDArray[np.float32]] = []
    try:
        with torch.inference_mode():
            for i in range(0, len(images), batch_size):
                x = to_input(images[i : i + batch_size], channels_last).to(device)
                out.append(model(x).float().cpu().numpy())
    finally:
        model.train(was)
    if not out:
        return np.zeros((0, n_out), np.float32)
    return np.concatenate(out)


def evaluate_frames(
    model: torch.nn.Module,
    frames: FrameSet,
    *,
    batch_size: int = 64,
    device: str | torch.device = "cpu",
    channels_last: bool = True,
) -> tuple[float, float]:
    """Return (mean cross-entropy, accuracy) of ``model`` on ``frames``; NaNs if empty."""
    if len(frames) == 0:
        return (math.nan, math.nan)
    logits = torch.from_numpy(
        predict_logits(
            model, frames.images, batch_size=batch_size, device=device, channels_last=channels_last
        )
    )
    labels = torch.from_numpy(np.asarray(frames.labels))
    loss = float(F.cross_entropy(logits, labels).item())
    acc = float((logits.argmax(1) == labels).float().mean().item())
    return loss, acc
