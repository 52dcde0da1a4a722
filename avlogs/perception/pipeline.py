"""The one perception entry point: segment, saliency, regions, class probabilities.

:func:`perceive` is a pure function of (image, config, classifier). The classifier is any
object with the :class:`Classifier` protocol (``avlogs.models.FastClassifier`` is one), so
this layer does not import :mod:`avlogs.models`; both sit on the same level of the import
graph and only the caller (replay, training, viewer) joins them. The config serialises
to stable JSON and a short :meth:`PerceptionConfig.key` so perception can be cached per
view, keyed by config (and, separately, by model).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field
from typing import Any, Literal, Protocol, get_args, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from avlogs.checks import check_choice
from avlogs.errors import PerceptionError
from avlogs.perception._image import check_bgr
from avlogs.perception.regions import RegionConfig, SalientRegion, find_regions
from avlogs.perception.saliency import SaliencyConfig, compute_saliency
from avlogs.perception.segmentation import SegmentationConfig, segment

__all__ = [
    "PERCEPTION_VERSION",
    "Classifier",
    "Perception",
    "PerceptionConfig",
    "PerceptionInput",
    "perceive",
]

#: Bumped whenever an algorithm changes its output for the same config; part of
#: :meth:`PerceptionConfig.key` so stale cache entries are never reused.
PERCEPTION_VERSION = 2

#: Which image a stage reads: the segmented frame (the paper) or the raw frame.
PerceptionInput = Literal["segmented", "raw"]


@runtime_checkable
class Classifier(Protocol):
    """What :func:`perceive` needs from a classifier (e.g. ``avlogs.models.FastClassifier``)."""

    @property
    def class_names(self) -> tuple[str, ...]:
        """Class names, in the order of the probability columns."""
        ...

    def predict_proba(self, images: NDArray[np.uint8]) -> NDArray[np.float32]:
        """Map uint8 BGR images (N, H, W, 3) to class probabilities (N, C), rows sum to 1."""
        ...


@dataclass(frozen=True, slots=True)
class PerceptionConfig:
    """Everything that decides what :func:`perceive` returns for an image.

    Attributes:
        segmentation: Background removal (``method="none"`` to pass through).
        saliency: Saliency algorithm.
        regions: Salient-region extraction.
        saliency_input: Image the saliency map is computed on; the paper used the
            segmented frame ("the same input images as the CNN").
        classifier_input: Image the classifier sees; the paper trained on segmented frames.
    """

    segmentation: SegmentationConfig = field(default_factory=SegmentationConfig)
    saliency: SaliencyConfig = field(default_factory=SaliencyConfig)
    regions: RegionConfig = field(default_factory=RegionConfig)
    saliency_input: PerceptionInput = "segmented"
    classifier_input: PerceptionInput = "segmented"

    def __post_init__(self) -> None:
        parts = (
            ("segmentation", SegmentationConfig),
            ("saliency", SaliencyConfig),
            ("regions", RegionConfig),
        )
        for name, kind in parts:
            if not isinstance(getattr(self, name), kind):
                raise PerceptionError(
                    f"PerceptionConfig.{name} must be a {kind.__name__}, got "
                    f"{type(getattr(self, name)).__name__}."
                )
        inputs = get_args(PerceptionInput)
        for name in ("saliency_input", "classifier_input"):
            check_choice(PerceptionError, f"PerceptionConfig.{name}", getattr(self, name), inputs)

    @classmethod
    def paper(cls) -> PerceptionConfig:
        """Return the paper's setup: segmentation, spectral residual, component regions."""
        return cls()

    @classmethod
    def authors_code(cls) -> PerceptionConfig:
        """Return the setup of the authors' public code: red HSV mask, brightest pixel.

        (Their code built OpenCV's fine-grained saliency; the spectral residual stands in.)
        """
        return cls(
            segmentation=SegmentationConfig(
                method="hsv", hue_ranges=((0, 10), (170, 180)), keep="all", fill_holes=False
            ),
            regions=RegionConfig(rule="brightest_pixel"),
        )

    def to_dict(self) -> dict[str, Any]:
        """Return the config as plain JSON-ready data (nested dicts, lists, scalars)."""
        data: dict[str, Any] = json.loads(json.dumps(asdict(self)))  # tuples become lists
        return data

    def to_json(self) -> str:
        """Serialise to canonical JSON (sorted keys, no whitespace): equal configs, equal text."""
        return json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))

    @classmethod
    def from_json(cls, text: str) -> PerceptionConfig:
        """Parse the JSON written by :meth:`to_json`.

        Raises:
            PerceptionError: If the text is not such JSON or a value is invalid.
        """
        try:
            data = json.loads(text)
            seg = dict(data["segmentation"])
            seg["hue_ranges"] = tuple(tuple(r) for r in seg.get("hue_ranges", ()))
            return cls(
                segmentation=SegmentationConfig(**seg),
                saliency=SaliencyConfig(**data["saliency"]),
                regions=RegionConfig(**data["regions"]),
                saliency_input=data["saliency_input"],
                classifier_input=data["classifier_input"],
            )
        except (ValueError, KeyError, TypeError) as err:
            if isinstance(err, PerceptionError):
                raise
            raise PerceptionError(
                f"Not a PerceptionConfig JSON ({err}); expected the output of "
                "PerceptionConfig.to_json()."
            ) from err

    def key(self) -> str:
        """Return a 16-hex-digit cache key of this config and :data:`PERCEPTION_VERSION`."""
        text = f"v{PERCEPTION_VERSION}:{self.to_json()}"
        return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True, slots=True, eq=False)
class Perception:
    """What :func:`perceive` found in one frame (arrays are read-only).

    Attributes:
        mask: bool (H, W), true on the object (all true with segmentation ``"none"``).
        segmented: uint8 (H, W, 3) BGR, the frame with the background zeroed.
        saliency: float32 (H, W) in [0, 1].
        regions: Salient regions, strongest first, in frame pixel coordinates; empty when
            there is nothing to look at (see :func:`perceive`).
        probabilities: float32 (C,) class probabilities, or None without a classifier.
        class_names: Names of the probability entries; empty without a classifier.
    """

    mask: NDArray[np.bool_]
    segmented: NDArray[np.uint8]
    saliency: NDArray[np.float32]
    regions: tuple[SalientRegion, ...]
    probabilities: NDArray[np.float32] | None = None
    class_names: tuple[str, ...] = ()

    @property
    def top_region(self) -> SalientRegion | None:
        """The strongest region, or None when there is none."""
        return self.regions[0] if self.regions else None


def perceive(
    image: NDArray[np.uint8],
    config: PerceptionConfig | None = None,
    classifier: Classifier | None = None,
) -> Perception:
    """Run the whole perception of one frame.

    Args:
        image: uint8 BGR frame (H, W, 3), e.g. 856x480 from the Bebop camera.
        config: Stage parameters; defaults to :meth:`PerceptionConfig.paper`.
        classifier: Optional classifier; it receives a batch of one image (1, H, W, 3)
            (segmented or raw, per ``config.classifier_input``) and does its own resizing.

    Returns:
        Mask, segmented frame, saliency map, ranked regions and, with a classifier, its
        class probabilities. There is no region when the segmentation (any method but
        ``"none"``) finds nothing or a mask that fills the frame, nor when nothing in the
        saliency map stands out (:func:`~avlogs.perception.regions.find_regions`).

    Raises:
        PerceptionError: If ``image`` is not a non-empty uint8 (H, W, 3) array, or the
            classifier returns something other than one row of C probabilities.
    """
    cfg = config if config is not None else PerceptionConfig()
    check_bgr(image, "perceive()")
    seg = segment(image, cfg.segmentation)
    sal_src = seg.image if cfg.saliency_input == "segmented" else image
    saliency = compute_saliency(sal_src, cfg.saliency)
    saliency.setflags(write=False)
    # With segmentation on, the mask says whether there is an object to look at: none when
    # nothing was segmented, nor when it fills the frame (nothing to bring to the centre).
    no_object = cfg.segmentation.method != "none" and (not seg.mask.any() or seg.mask.all())
    regions = () if no_object else find_regions(saliency, cfg.regions)
    probabilities: NDArray[np.float32] | None = None
    names: tuple[str, ...] = ()
    if classifier is not None:
        cls_src = seg.image if cfg.classifier_input == "segmented" else image
        names = tuple(classifier.class_names)
        out = np.asarray(classifier.predict_proba(cls_src[None]), dtype=np.float32)
        if out.shape != (1, len(names)):
            raise PerceptionError(
                f"perceive(): the classifier returned shape {out.shape}; expected "
                f"(1, {len(names)}) for its classes {list(names)}."
            )
        probabilities = out[0].copy()
        probabilities.setflags(write=False)
    return Perception(
        mask=seg.mask,
        segmented=seg.image,
        saliency=saliency,
        regions=regions,
        probabilities=probabilities,
        class_names=names,
    )
