"""The rendered camera reproduces the Bebop 2 intrinsics exactly."""

from __future__ import annotations

import numpy as np
import pytest

from avlogs.errors import SimError
from avlogs.sim import SceneRenderer, look_at_rotation, pose_from_rotation, project_point
from avlogs.sim.camera import rotation_from_pose
from avlogs.sim.objects import ObjectInstance
from avlogs.sim.scene import Scene, build_scene
from avlogs.types import BEBOP2_CAMERA


def _dot_scene() -> Scene:
    # A small sphere at the origin; height_m puts the table well below it (no occlusion).
    inst = ObjectInstance(
        label="circle",
        name="dot",
        seed=0,
        extent_m=0.01,
        height_m=0.2,
        body_xml='<geom name="obj_0" type="sphere" size="0.008" rgba="1 1 1 1"/>',
        assets="",
    )
    return build_scene(inst, 0)


@pytest.mark.parametrize("target", [(0.0, 0.0, 0.0), (0.06, 0.0, 0.03), (-0.1, 0.0, -0.04)])
def test_projection_matches_intrinsics(target: tuple[float, float, float]) -> None:
    eye = np.array([0.0, -0.6, 0.0])
    pose = pose_from_rotation(eye, look_at_rotation(eye, target))
    with SceneRenderer(_dot_scene(), BEBOP2_CAMERA) as r:
        _, mask = r.render_with_mask(pose)
    ys, xs = np.nonzero(mask)
    u, v = project_point(BEBOP2_CAMERA, pose, (0.0, 0.0, 0.0))
    # A sphere's image centroid sits a hair off the projected centre (perspective): < 0.3 px.
    assert abs(xs.mean() - u) < 0.3
    assert abs(ys.mean() - v) < 0.3


def test_pose_quaternion_round_trip() -> None:
    eye = np.array([0.3, -0.2, 0.25])
    rot = look_at_rotation(eye, [0.0, 0.0, 0.0], roll_rad=0.1)
    back = rotation_from_pose(pose_from_rotation(eye, rot))
    np.testing.assert_allclose(back, rot, atol=1e-9)
    assert rot[:, 2] @ (-eye / np.linalg.norm(eye)) == pytest.approx(1.0)


def test_look_straight_down_refused() -> None:
    with pytest.raises(SimError, match="straight down"):
        look_at_rotation([0.0, 0.0, 1.0], [0.0, 0.0, 0.0])
