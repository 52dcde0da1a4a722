"""The recomputed perception layers overlay the frame pixel for pixel."""

from __future__ import annotations

import numpy as np
import pytest

from avlogs.io import decode_image, open_flight
from avlogs.perception import perceive
from avlogs.viz import ViewConfig
from avlogs.viz.layers import build_layers


@pytest.fixture(scope="module")
def frame(sim_flights):
    flight = open_flight(sim_flights["mug-grid"])
    return flight.meta.camera, next(iter(flight.iter_frames(decode=False))).data


@pytest.mark.parametrize("scale", [2, 4])
def test_layers_are_at_frame_size(frame, scale):
    camera, data = frame
    config = ViewConfig(decode_scale=scale, max_regions=2)
    layers = build_layers(data, camera, config)
    size = (camera.height_px, camera.width_px)
    assert layers.mask.shape == size and set(np.unique(layers.mask)) <= {0, 1}
    assert decode_image(layers.saliency_jpeg).shape == (*size, 3)
    small = decode_image(data, scale=scale)
    regions = perceive(small, config.perception_config).regions[:2]
    sx = camera.width_px / small.shape[1]
    sy = camera.height_px / small.shape[0]
    assert layers.region_centres_px == tuple((r.x_px * sx, r.y_px * sy) for r in regions)
    assert len(layers.region_radii_px) == len(layers.region_labels) == len(regions)
    assert all(r >= 4.0 for r in layers.region_radii_px)
    assert [label.split()[0] for label in layers.region_labels] == [
        f"#{k + 1}" for k in range(len(regions))
    ]


def test_no_regions_kept(frame):
    camera, data = frame
    layers = build_layers(data, camera, ViewConfig(max_regions=0))
    assert layers.region_centres_px == layers.region_radii_px == layers.region_labels == ()
