"""The paper's CNN as a plain ``torch.nn.Module`` returning logits."""

from __future__ import annotations

import torch
from torch import nn

from avlogs.errors import ModelError
from avlogs.models.config import CnnConfig

__all__ = ["PaperCnn", "build_model", "check_input", "predict_proba"]


def check_input(x: torch.Tensor, config: CnnConfig) -> None:
    """Raise unless ``x`` is a float tensor of shape (N, C, H, W) matching ``config``.

    Raises:
        ModelError: If the dtype is not floating point or the shape is not
            (N, in_channels, height_px, width_px).
    """
    c, h, w = config.input_shape
    if not x.is_floating_point():
        raise ModelError(f"The CNN needs a floating-point input tensor, got dtype {x.dtype}.")
    if x.ndim != 4 or tuple(x.shape[1:]) != (c, h, w):
        raise ModelError(
            f"The CNN was built for inputs of shape (N, {c}, {h}, {w}) (NCHW), got "
            f"{tuple(x.shape)}. Resize frames to {w}x{h} (WxH) with "
            "avlogs.models.preprocess, or build a model for this size."
        )


class PaperCnn(nn.Module):
    """Conv 32@5x5 → tanh → MaxPool 3x3 → Conv 16@3x3 → tanh → MaxPool 3x3 → FC.

    The straightforward reference module (used for training). It returns logits of shape
    (N, num_classes); apply softmax for probabilities. See
    :class:`~avlogs.models.inference.FastClassifier` for the fast inference path.
    """

    def __init__(self, config: CnnConfig) -> None:
        """Create the layers for ``config`` (PyTorch's default initialisation)."""
        super().__init__()
        self.config = config
        self.conv1 = nn.Conv2d(config.in_channels, config.conv1_channels, config.conv1_kernel)
        self.pool1 = nn.MaxPool2d(config.pool1)
        self.conv2 = nn.Conv2d(config.conv1_channels, config.conv2_channels, config.conv2_kernel)
        self.pool2 = nn.MaxPool2d(config.pool2)
        self.fc = nn.Linear(config.fc_in_features, config.num_classes)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Compute logits.

        Args:
            x: float tensor (N, C, H, W), the shape the model was built for, values as
                produced by :func:`~avlogs.models.preprocess.preprocess`.

        Returns:
            Logits (N, num_classes).

        Raises:
            ModelError: If ``x`` has another shape than (N, C, H, W) of the config.
        """
        check_input(x, self.config)
        x = self.pool1(torch.tanh(self.conv1(x)))
        x = self.pool2(torch.tanh(self.conv2(x)))
        out: torch.Tensor = self.fc(torch.flatten(x, 1))
        return out


def build_model(config: CnnConfig | None = None, *, seed: int | None = None) -> PaperCnn:
    """Build the paper's CNN.

    Args:
        config: Network shape; defaults to :class:`CnnConfig` (120x214 colour).
        seed: Seed for the initial weights; None draws from torch's global generator.
            The global generator's state is left untouched when a seed is given.

    Returns:
        A freshly initialised :class:`PaperCnn` in training mode, on the CPU, float32.
    """
    cfg = config if config is not None else CnnConfig()
    if seed is None:
        return PaperCnn(cfg)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return PaperCnn(cfg)


def predict_proba(model: nn.Module, x: torch.Tensor) -> torch.Tensor:
    """Run the module in eval mode without gradients and return softmax probabilities.

    The module's training/eval mode is restored afterwards.

    Args:
        model: A :class:`PaperCnn` (or any module returning logits (N, C)).
        x: Preprocessed float input (N, C, H, W).

    Returns:
        Probabilities (N, num_classes), rows summing to 1.

    Raises:
        ModelError: If ``x`` does not have the model's input shape.
    """
    was_training = model.training
    model.eval()
    try:
        with torch.inference_mode():
            return torch.softmax(model(x), dim=1)
    finally:
        model.train(was_training)
