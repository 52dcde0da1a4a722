"""Perception: pure functions from a BGR frame to what the controller needs.

Background removal (:func:`segment`, with :func:`iou` to score masks), spectral residual
saliency bit-exact with OpenCV contrib on plain OpenCV (:func:`spectral_residual`),
ranked salient regions with inhibition of return (:func:`find_regions`,
:func:`next_region`), and the single entry :func:`perceive` that runs them all and, given
any :class:`Classifier`, the CNN. Nothing here does I/O or imports :mod:`avlogs.models`;
everything is a function of its arguments, so results can be cached per view keyed by
:meth:`PerceptionConfig.key`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from avlogs._lazy import attach

if TYPE_CHECKING:
    from avlogs.perception.pipeline import (
        PERCEPTION_VERSION,
        Classifier,
        Perception,
        PerceptionConfig,
        PerceptionInput,
        perceive,
    )
    from avlogs.perception.regions import (
        CentroidRule,
        RegionConfig,
        RegionRule,
        SalientRegion,
        StrengthRule,
        ThresholdRule,
        find_regions,
        inhibit,
        next_region,
    )
    from avlogs.perception.saliency import (
        SaliencyConfig,
        SaliencyMethod,
        compute_saliency,
        spectral_residual,
    )
    from avlogs.perception.segmentation import (
        ComponentRule,
        Segmentation,
        SegmentationConfig,
        SegmentationMethod,
        iou,
        segment,
    )

__all__ = [
    "PERCEPTION_VERSION",
    "CentroidRule",
    "Classifier",
    "ComponentRule",
    "Perception",
    "PerceptionConfig",
    "PerceptionInput",
    "RegionConfig",
    "RegionRule",
    "SaliencyConfig",
    "SaliencyMethod",
    "SalientRegion",
    "Segmentation",
    "SegmentationConfig",
    "SegmentationMethod",
    "StrengthRule",
    "ThresholdRule",
    "compute_saliency",
    "find_regions",
    "inhibit",
    "iou",
    "next_region",
    "perceive",
    "segment",
    "spectral_residual",
]

__getattr__, __dir__ = attach(__name__, __file__)
