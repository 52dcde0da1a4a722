"""Perception layers of a recording, recomputed from the logged frame.

:func:`build_layers` runs :func:`avlogs.perception.perceive` on the JPEG decoded at
1/``decode_scale`` size (as the replay does) and brings its outputs back to the frame
size, so they overlay the frame pixel for pixel: the mask upscaled nearest, the saliency
map upscaled linearly and colour-mapped (turbo), the region centres and radii scaled the
same way. :func:`log_layers` logs them on their own entities (:mod:`avlogs.viz.entities`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Final

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.io import decode_image, encode_jpeg
from avlogs.perception import perceive
from avlogs.types import CameraModel
from avlogs.viz import entities as e
from avlogs.viz.config import ViewConfig

__all__ = ["OBJECT_COLOUR", "PerceptionLayers", "build_layers", "log_layers", "log_mask_classes"]

#: Colour of the object: its point in the 3D scene and its class in the mask.
OBJECT_COLOUR: Final = (255, 64, 160)
_REGIONS_COLOUR: Final = (80, 160, 255)


@dataclass(frozen=True, slots=True)
class PerceptionLayers:
    """One frame's recomputed perception, at the frame's size.

    Attributes:
        mask: ``HxW`` uint8 segmentation, 1 = object, 0 = background.
        saliency_jpeg: The saliency map colour-mapped (turbo) and JPEG-encoded, ``HxW``.
        region_centres_px: Centre (x, y) of each salient region kept, strongest first,
            in frame pixels.
        region_radii_px: Radius of each region's circle (of its area, at least 4 px).
        region_labels: ``#k strength`` of each region.
    """

    mask: npt.NDArray[np.uint8]
    saliency_jpeg: bytes
    region_centres_px: tuple[tuple[float, float], ...]
    region_radii_px: tuple[float, ...]
    region_labels: tuple[str, ...]


def build_layers(data: bytes, camera: CameraModel, config: ViewConfig) -> PerceptionLayers:
    """Recompute one frame's mask, saliency and regions, scaled to the frame.

    Args:
        data: The frame's encoded image (JPEG/PNG) as logged.
        camera: Camera model; its ``width_px`` x ``height_px`` is the frame size.
        config: Decode scale, perception stages, regions kept and the saliency's quality.

    Returns:
        The layers at ``camera.height_px`` x ``camera.width_px``.
    """
    small = decode_image(data, scale=config.decode_scale)
    p = perceive(small, config.perception_config)
    size = (camera.width_px, camera.height_px)
    sx = camera.width_px / small.shape[1]
    sy = camera.height_px / small.shape[0]
    mask = cv2.resize(p.mask.astype(np.uint8), size, interpolation=cv2.INTER_NEAREST)
    sal: npt.NDArray[np.uint8] = np.clip(p.saliency * 255.0 + 0.5, 0, 255).astype(np.uint8)
    heat = cv2.applyColorMap(
        cv2.resize(sal, size, interpolation=cv2.INTER_LINEAR), cv2.COLORMAP_TURBO
    )
    regions = p.regions[: config.max_regions]
    return PerceptionLayers(
        mask=np.asarray(mask, dtype=np.uint8),
        saliency_jpeg=encode_jpeg(np.asarray(heat, dtype=np.uint8), config.saliency_quality),
        region_centres_px=tuple((r.x_px * sx, r.y_px * sy) for r in regions),
        region_radii_px=tuple(max(4.0, math.sqrt(r.area_px / math.pi) * sx) for r in regions),
        region_labels=tuple(f"#{k + 1} {r.strength:.3g}" for k, r in enumerate(regions)),
    )


def log_layers(rr: Any, rec: Any, layers: PerceptionLayers) -> None:
    """Log one frame's layers at the stream's current time.

    Args:
        rr: The ``rerun`` module.
        rec: The ``rerun.RecordingStream``.
        layers: From :func:`build_layers`.
    """
    rec.log(e.MASK, rr.SegmentationImage(layers.mask, opacity=0.45, draw_order=-10.0))
    rec.log(
        e.SALIENCY,
        rr.EncodedImage(
            contents=layers.saliency_jpeg,
            media_type="image/jpeg",
            opacity=0.5,
            draw_order=-15.0,
        ),
    )
    n = len(layers.region_labels)
    rec.log(
        e.REGIONS,
        rr.Points2D(
            [list(c) for c in layers.region_centres_px] or np.zeros((0, 2)),
            radii=list(layers.region_radii_px),
            colors=[_REGIONS_COLOUR] * n,
            labels=list(layers.region_labels),
        ),
    )


def log_mask_classes(rr: Any, rec: Any) -> None:
    """Log the mask's class names and colours (static: background clear, object pink)."""
    rec.log(
        e.MASK,
        rr.AnnotationContext(
            [
                rr.AnnotationInfo(id=0, label="background", color=(0, 0, 0, 0)),
                rr.AnnotationInfo(id=1, label="object", color=(*OBJECT_COLOUR, 255)),
            ]
        ),
        static=True,
    )
