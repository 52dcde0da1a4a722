"""Models: the paper's CNN, its configuration, preprocessing and fast inference.

:class:`CnnConfig` fixes the network's shape (input size, colour or grey, class names;
presets for the paper and the authors' code), :func:`build_model` builds the plain
:class:`PaperCnn` that returns logits (for training with cross-entropy),
:func:`preprocess` turns uint8 BGR frames into its input (shared by training and
inference), and :class:`FastClassifier` runs it several times faster with identical
results (pooling before tanh, channels_last, cache-sized chunks). This layer does not
import :mod:`avlogs.perception`; a :class:`FastClassifier` is passed to
:func:`avlogs.perception.perceive` as its classifier.
"""

from __future__ import annotations

from avlogs.models.config import CnnConfig
from avlogs.models.inference import FastClassifier
from avlogs.models.network import PaperCnn, build_model, check_input, predict_proba
from avlogs.models.preprocess import preprocess, to_batch_array

__all__ = [
    "CnnConfig",
    "FastClassifier",
    "PaperCnn",
    "build_model",
    "check_input",
    "predict_proba",
    "preprocess",
    "to_batch_array",
]
