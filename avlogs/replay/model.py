"""Join a trained run and the perception pipeline into a :class:`ViewPerceiver`.

The classifier must see views exactly as training saw its frames: decoded at the same
reduced scale, segmented the same way (or not at all), then resized by the model's own
preprocessing. :func:`perceiver_from_run` reads the run's ``config.json`` for that and
keys the perception cache by the checkpoint's sha256. Saliency is computed on the
segmented view (the paper's choice), with the run's segmentation or, for a run trained
on raw frames, the default ("border") background removal.
"""

from __future__ import annotations

import os

from avlogs.io.manifest import file_sha256
from avlogs.models import FastClassifier, choose_decode_scale, load_trained
from avlogs.models.checkpoint import checkpoint_paths
from avlogs.perception import PerceptionConfig, SegmentationConfig
from avlogs.replay.views import ViewPerceiver
from avlogs.types import BEBOP2_CAMERA, CameraModel

__all__ = ["perceiver_from_run"]


def perceiver_from_run(
    run_dir: str | os.PathLike[str],
    *,
    checkpoint: str = "best",
    camera: CameraModel = BEBOP2_CAMERA,
    max_regions: int = 8,
) -> ViewPerceiver:
    """Build the perceiver of a trained run (see the module docstring).

    ``camera`` sets the default decode scale; the replay re-picks it per grid from the
    grid's own frame size (:meth:`ViewPerceiver.for_frames`), as training did per flight.

    Raises:
        ModelError: The run or its checkpoint is missing or damaged, or its segmentation
            unknown.
    """
    trained = load_trained(run_dir, checkpoint)
    seg = trained.segmentation
    perception = PerceptionConfig(
        segmentation=SegmentationConfig(method="border" if seg == "none" else seg),  # type: ignore[arg-type]
        saliency_input="segmented",
        classifier_input="raw" if seg == "none" else "segmented",
    )
    mc = trained.checkpoint.model_config
    scale = choose_decode_scale((camera.height_px, camera.width_px), (mc.height_px, mc.width_px))
    weights, _, _ = checkpoint_paths(trained.checkpoint.path.with_suffix(""))
    return ViewPerceiver(
        FastClassifier(trained.model),
        perception,
        model_key=file_sha256(weights),
        decode_scale=scale,
        max_regions=max_regions,
        input_hw=(mc.height_px, mc.width_px),
    )
