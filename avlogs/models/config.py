"""Configuration of the paper's CNN: input size, channels, layer sizes, class names."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from avlogs.checks import check_number
from avlogs.errors import ModelError
from avlogs.types import DEFAULT_CLASSES

__all__ = ["CnnConfig"]


def _conv_pool(size: int, kernel: int, pool: int) -> int:
    # Valid convolution (no padding), then max-pool with stride = pool size, floor mode.
    return (size - kernel + 1) // pool


@dataclass(frozen=True, slots=True)
class CnnConfig:
    """Shape of the paper's CNN (Conv 32@5x5 → tanh → MaxPool 3x3 → Conv 16@3x3 → tanh →
    MaxPool 3x3 → flatten → fully connected → softmax).

    Convolutions are unpadded ("valid") with stride 1; pooling windows have stride equal
    to their size. The fully connected layer's input size follows from the input size,
    so a model only accepts the input size it was built for.

    Attributes:
        height_px: Input image height in pixels (paper: 460; default 120 trains on a CPU
            and equals a 480-row frame decoded at 1/4 scale).
        width_px: Input image width in pixels (paper: 856; default 214 = 856 / 4).
        in_channels: 3 for colour (BGR, the paper), 1 for grey (the authors' code).
        class_names: Output classes, in the order of the logits.
        conv1_channels: Filters of the first convolution (paper: 32).
        conv1_kernel: Kernel side of the first convolution (paper: 5).
        pool1: Window side (and stride) of the first max-pool (paper: 3).
        conv2_channels: Filters of the second convolution (paper: 16).
        conv2_kernel: Kernel side of the second convolution (paper: 3).
        pool2: Window side (and stride) of the second max-pool (paper: 3).
    """

    height_px: int = 120
    width_px: int = 214
    in_channels: int = 3
    class_names: tuple[str, ...] = DEFAULT_CLASSES
    conv1_channels: int = 32
    conv1_kernel: int = 5
    pool1: int = 3
    conv2_channels: int = 16
    conv2_kernel: int = 3
    pool2: int = 3

    def __post_init__(self) -> None:
        object.__setattr__(self, "class_names", tuple(self.class_names))
        ints = (
            "height_px",
            "width_px",
            "conv1_channels",
            "conv1_kernel",
            "pool1",
            "conv2_channels",
            "conv2_kernel",
            "pool2",
        )
        for name in ints:
            check_number(ModelError, f"CnnConfig.{name}", getattr(self, name), 1, integer=True)
        if self.in_channels not in (1, 3):
            raise ModelError(
                f"CnnConfig.in_channels must be 3 (colour) or 1 (grey), got {self.in_channels!r}."
            )
        if len(self.class_names) < 2 or len(set(self.class_names)) != len(self.class_names):
            raise ModelError(
                f"CnnConfig.class_names must be at least 2 distinct names, got "
                f"{list(self.class_names)!r}."
            )
        fh, fw = self.feature_hw
        if fh < 1 or fw < 1:
            raise ModelError(
                f"CnnConfig input {self.height_px}x{self.width_px} (HxW) is too small for "
                f"the layers: the second pooling output would be {fh}x{fw}. Use at least "
                f"{self.min_size_px}x{self.min_size_px}."
            )

    @classmethod
    def paper(cls) -> CnnConfig:
        """Return the paper's network: 460x856 colour input, the five default classes."""
        return cls(height_px=460, width_px=856)

    @classmethod
    def authors_code(cls) -> CnnConfig:
        """Return the authors' public code's network: 71x128 grey, their class order."""
        return cls(
            height_px=71,
            width_px=128,
            in_channels=1,
            class_names=("box", "circle", "cup", "pen", "rectangle"),
        )

    @property
    def num_classes(self) -> int:
        """Number of output classes."""
        return len(self.class_names)

    @property
    def input_shape(self) -> tuple[int, int, int]:
        """Input tensor shape per image, (C, H, W)."""
        return (self.in_channels, self.height_px, self.width_px)

    @property
    def feature_hw(self) -> tuple[int, int]:
        """Spatial size (H, W) of the second pooling output."""
        h = _conv_pool(
            _conv_pool(self.height_px, self.conv1_kernel, self.pool1), self.conv2_kernel, self.pool2
        )
        w = _conv_pool(
            _conv_pool(self.width_px, self.conv1_kernel, self.pool1), self.conv2_kernel, self.pool2
        )
        return (h, w)

    @property
    def min_size_px(self) -> int:
        """Smallest input side the layers accept, in pixels."""
        return (self.conv2_kernel - 1 + self.pool2) * self.pool1 + self.conv1_kernel - 1

    @property
    def fc_in_features(self) -> int:
        """Input features of the fully connected layer (conv2_channels x H' x W')."""
        fh, fw = self.feature_hw
        return self.conv2_channels * fh * fw

    def flops_per_image(self) -> int:
        """Multiply-adds x 2 of one forward pass (convolutions and FC; pooling excluded).

        Returns:
            Floating-point operations per image, counting a multiply-add as 2.
        """
        h1 = self.height_px - self.conv1_kernel + 1
        w1 = self.width_px - self.conv1_kernel + 1
        c1 = 2 * h1 * w1 * self.conv1_channels * self.in_channels * self.conv1_kernel**2
        h2 = h1 // self.pool1 - self.conv2_kernel + 1
        w2 = w1 // self.pool1 - self.conv2_kernel + 1
        c2 = 2 * h2 * w2 * self.conv2_channels * self.conv1_channels * self.conv2_kernel**2
        fc = 2 * self.fc_in_features * self.num_classes
        return c1 + c2 + fc

    def to_dict(self) -> dict[str, Any]:
        """Return the config as JSON-ready data."""
        data = asdict(self)
        data["class_names"] = list(self.class_names)
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> CnnConfig:
        """Rebuild a config from :meth:`to_dict` output.

        Raises:
            ModelError: If a key is unknown or a value invalid.
        """
        try:
            return cls(**{**data, "class_names": tuple(data.get("class_names", DEFAULT_CLASSES))})
        except TypeError as err:
            raise ModelError(f"Not a CnnConfig dict ({err}); got keys {sorted(data)}.") from err
