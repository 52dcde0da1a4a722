"""Models: the paper's CNN, its configuration, preprocessing and fast inference.

:class:`CnnConfig` fixes the network's shape (input size, colour or grey, class names;
presets for the paper and the authors' code), :func:`build_model` builds the plain
:class:`PaperCnn` that returns logits (for training with cross-entropy),
:func:`preprocess` turns uint8 BGR frames into its input (shared by training and
inference), and :class:`FastClassifier` runs it several times faster with identical
results (pooling before tanh, channels_last, cache-sized chunks). This layer does not
import :mod:`avlogs.perception`; a :class:`FastClassifier` is passed to
:func:`avlogs.perception.perceive` as its classifier. Training: :func:`load_frame_set`
decodes flights (:class:`FlightRef`) once into a cached :class:`FrameSet`, :func:`train`
runs the seeded, resumable loop (:class:`TrainConfig`, :class:`AugmentConfig`,
:data:`TRAIN_PRESETS`) and keeps safetensors checkpoints (:func:`save_checkpoint`,
:func:`load_checkpoint`, :func:`load_model`) that load without unpickling.
"""

from __future__ import annotations

from avlogs.models.checkpoint import Checkpoint, load_checkpoint, load_model, save_checkpoint
from avlogs.models.config import CnnConfig
from avlogs.models.dataset import (
    FlightRef,
    FrameSet,
    choose_decode_scale,
    default_cache_dir,
    hold_out_flights,
    load_flight_refs,
    load_frame_set,
)
from avlogs.models.inference import FastClassifier
from avlogs.models.network import PaperCnn, build_model, check_input, predict_proba
from avlogs.models.preprocess import preprocess, to_batch_array
from avlogs.models.train import (
    TRAIN_PRESETS,
    AugmentConfig,
    TrainConfig,
    TrainResult,
    evaluate_frames,
    load_run_config,
    predict_logits,
    train,
)

__all__ = [
    "TRAIN_PRESETS",
    "AugmentConfig",
    "Checkpoint",
    "CnnConfig",
    "FastClassifier",
    "FlightRef",
    "FrameSet",
    "PaperCnn",
    "TrainConfig",
    "TrainResult",
    "build_model",
    "check_input",
    "choose_decode_scale",
    "default_cache_dir",
    "evaluate_frames",
    "hold_out_flights",
    "load_checkpoint",
    "load_flight_refs",
    "load_frame_set",
    "load_model",
    "load_run_config",
    "predict_logits",
    "predict_proba",
    "preprocess",
    "save_checkpoint",
    "to_batch_array",
    "train",
]
