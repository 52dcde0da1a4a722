"""How to train: :class:`TrainConfig`, :class:`AugmentConfig` and the presets.

Everything but the network's shape (:class:`~avlogs.models.config.CnnConfig`) and the data.
Each config checks its fields at construction and round-trips through JSON-ready dicts
(``config.json`` of a run folder).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Final, Literal

from avlogs.errors import ModelError
from avlogs.models.config import CnnConfig

__all__ = ["TRAIN_PRESETS", "AugmentConfig", "OptimizerName", "TrainConfig"]

#: Optimizers :func:`~avlogs.models.train.make_optimizer` builds.
OptimizerName = Literal["adam", "sgd"]


@dataclass(frozen=True, slots=True)
class AugmentConfig:
    """Training-time image augmentation (float images in [0, 1]).

    Attributes:
        enabled: Master switch.
        flip: Mirror left-right with probability 0.5.
        brightness: Multiply by a gain drawn from U(1 - b, 1 + b); 0 disables.
        contrast: Scale deviations from the image mean by U(1 - c, 1 + c); 0 disables.
        colour: Multiply each channel by its own gain from U(1 - s, 1 + s); 0 disables
            (ignored for grey input).
    """

    enabled: bool = True
    flip: bool = True
    brightness: float = 0.3
    contrast: float = 0.3
    colour: float = 0.15

    def __post_init__(self) -> None:
        for name in ("brightness", "contrast", "colour"):
            value = getattr(self, name)
            if not isinstance(value, int | float) or not 0.0 <= float(value) < 1.0:
                raise ModelError(f"AugmentConfig.{name} must be in [0, 1), got {value!r}.")

    @classmethod
    def off(cls) -> AugmentConfig:
        """Return the config with augmentation disabled."""
        return cls(enabled=False)


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """How to train (everything but the network's shape and the data).

    Attributes:
        epochs: Passes over the training frames (paper: 100).
        batch_size: Images per optimizer step.
        learning_rate: Step size (Adam default 1e-3).
        optimizer: ``"adam"`` or ``"sgd"`` (with ``momentum``).
        momentum: SGD momentum (ignored by Adam).
        weight_decay: L2 penalty coefficient.
        seed: Seed of the initial weights, the validation hold-out, shuffling and
            augmentation.
        val_fraction: Share of each class's train flights held out for validation when
            the data has no ``val`` split (see ``hold_out_flights``).
        augment: Augmentation of training batches.
        eval_batch_size: Images per forward pass when evaluating.
        channels_last: Run convolutions in NHWC memory format (faster on CPU; same math).
    """

    epochs: int = 20
    batch_size: int = 16
    learning_rate: float = 1e-3
    optimizer: OptimizerName = "adam"
    momentum: float = 0.9
    weight_decay: float = 0.0
    seed: int = 0
    val_fraction: float = 0.2
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    eval_batch_size: int = 64
    channels_last: bool = True

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "eval_batch_size"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ModelError(f"TrainConfig.{name} must be a positive int, got {value!r}.")
        if not (isinstance(self.learning_rate, int | float) and 0 < self.learning_rate < 10):
            raise ModelError(
                f"TrainConfig.learning_rate must be in (0, 10), got {self.learning_rate!r}."
            )
        if self.optimizer not in ("adam", "sgd"):
            raise ModelError(
                f"TrainConfig.optimizer must be 'adam' or 'sgd', got {self.optimizer!r}."
            )
        if not 0.0 <= self.momentum < 1.0 or self.weight_decay < 0:
            raise ModelError(
                f"TrainConfig needs 0 <= momentum < 1 and weight_decay >= 0, got "
                f"{self.momentum!r}, {self.weight_decay!r}."
            )
        if not 0.0 <= self.val_fraction < 1.0:
            raise ModelError(
                f"TrainConfig.val_fraction must be in [0, 1), got {self.val_fraction!r}."
            )
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ModelError(f"TrainConfig.seed must be an int >= 0, got {self.seed!r}.")
        if not isinstance(self.augment, AugmentConfig):
            raise ModelError(
                f"TrainConfig.augment must be an AugmentConfig, got {type(self.augment).__name__}."
            )

    def to_dict(self) -> dict[str, Any]:
        """Return the config as JSON-ready data."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Rebuild a config from :meth:`to_dict` output.

        Raises:
            ModelError: If a key is unknown or a value invalid.
        """
        try:
            aug = AugmentConfig(**data.get("augment", {}))
            return cls(**{**data, "augment": aug})
        except TypeError as err:
            raise ModelError(f"Not a TrainConfig dict ({err}); got keys {sorted(data)}.") from err


#: Training presets: (network, training) defaults for ``avlogs train --preset``. ``tiny``
#: is a seconds-long smoke run, ``demo`` a minutes-long CPU run at 60x107, ``paper`` the
#: paper's 460x856 colour input and 100 epochs.
TRAIN_PRESETS: Final[dict[str, tuple[CnnConfig, TrainConfig]]] = {
    "tiny": (CnnConfig(), TrainConfig(epochs=2, batch_size=4)),
    # 60x107 trains ~4x faster than 120x214, which buys data (40 instances per class).
    "demo": (CnnConfig(height_px=60, width_px=107), TrainConfig(epochs=20, batch_size=32)),
    "paper": (CnnConfig.paper(), TrainConfig(epochs=100, batch_size=16)),
}
