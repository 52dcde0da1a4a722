"""Models: the paper's CNN, its configuration, preprocessing, inference and training.

:class:`CnnConfig` fixes the network's shape (input size, colour or grey, class names;
presets for the paper and the authors' code), :func:`build_model` builds the plain
:class:`PaperCnn` that returns logits (for training with cross-entropy),
:func:`preprocess` turns uint8 BGR frames into its input (shared by training and
inference), and :class:`FastClassifier` runs it several times faster with identical
results (pooling before tanh, channels_last, cache-sized chunks); :func:`predict_logits`
batches the plain module. Training: :func:`prepare_training` resolves a run from a
manifest and :class:`TrainOptions` (over a preset of :data:`TRAIN_PRESETS`) into a
:class:`TrainingPlan` with its frames loaded once into a cached :class:`FrameSet`;
:func:`run_training` runs the seeded, resumable loop :func:`train` (:class:`TrainConfig`,
:class:`AugmentConfig`) with the same determinism as ``avlogs train``, keeping a run
folder with safetensors checkpoints that load without unpickling
(:func:`load_checkpoint`, :func:`load_trained`). The segmentation of training frames
comes from :mod:`avlogs.perception`, the one layer below this one besides io.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from avlogs._lazy import attach

if TYPE_CHECKING:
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
    from avlogs.models.inference import FastClassifier, evaluate_frames, predict_logits
    from avlogs.models.network import PaperCnn, build_model, check_input, predict_proba
    from avlogs.models.preprocess import preprocess, to_batch_array, to_input
    from avlogs.models.run_folder import (
        METRIC_COLUMNS,
        TrainedRun,
        load_run_config,
        load_trained,
        resolve_checkpoint,
    )
    from avlogs.models.runtime import resolve_device, set_torch_threads
    from avlogs.models.setup import (
        SEGMENTATIONS,
        TrainingPlan,
        TrainOptions,
        make_segmenter,
        prepare_training,
        run_training,
        train_from_manifest,
        training_summary,
    )
    from avlogs.models.train import TrainResult, train
    from avlogs.models.train_config import TRAIN_PRESETS, AugmentConfig, TrainConfig

__all__ = [
    "METRIC_COLUMNS",
    "SEGMENTATIONS",
    "TRAIN_PRESETS",
    "AugmentConfig",
    "Checkpoint",
    "CnnConfig",
    "FastClassifier",
    "FlightRef",
    "FrameSet",
    "PaperCnn",
    "TrainConfig",
    "TrainOptions",
    "TrainResult",
    "TrainedRun",
    "TrainingPlan",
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
    "load_trained",
    "make_segmenter",
    "predict_logits",
    "predict_proba",
    "prepare_training",
    "preprocess",
    "resolve_checkpoint",
    "resolve_device",
    "run_training",
    "save_checkpoint",
    "set_torch_threads",
    "to_batch_array",
    "to_input",
    "train",
    "train_from_manifest",
    "training_summary",
]

__getattr__, __dir__ = attach(__name__, __file__)
