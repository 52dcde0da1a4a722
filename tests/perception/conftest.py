"""Factory fixtures: synthetic frames with known objects."""

from __future__ import annotations

from collections.abc import Callable

import cv2
import numpy as np
import pytest
from numpy.typing import NDArray

Frame = tuple[NDArray[np.uint8], NDArray[np.bool_]]


@pytest.fixture
def make_frame() -> Callable[..., Frame]:
    """Return a factory of 856x480 BGR frames: a coloured disc on a grey, noisy floor."""

    def _make(
        center: tuple[int, int] = (428, 240),
        radius: int = 80,
        color: tuple[int, int, int] = (40, 60, 200),
        clutter: bool = False,
        seed: int = 0,
    ) -> Frame:
        rng = np.random.default_rng(seed)
        image = rng.integers(100, 140, size=(480, 856, 3)).astype(np.uint8)
        if clutter:
            # A small saturated object far from the centre: must be removed.
            cv2.rectangle(image, (20, 20), (70, 60), (200, 40, 40), thickness=-1)
        gt = np.zeros((480, 856), np.uint8)
        cv2.circle(gt, center, radius, 1, thickness=-1)
        image[gt.astype(bool)] = color
        return image, gt.astype(bool)

    return _make
