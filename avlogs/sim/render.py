"""Render a scene from a camera pose with MuJoCo, headless (EGL, OSMesa fallback).

A :class:`SceneRenderer` owns one MuJoCo model, data and OpenGL context; build one per
process (contexts cannot cross processes). The camera is placed by writing its world
pose into ``MjData`` directly, so no physics step runs and a pose renders exactly.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from avlogs.errors import SimError
from avlogs.sim._gl import import_mujoco
from avlogs.sim.camera import rotation_from_pose
from avlogs.sim.objects import OBJECT_GEOM_PREFIX
from avlogs.sim.scene import CAMERA_NAME, Scene
from avlogs.types import CameraModel, Pose

__all__ = ["SceneRenderer"]

# Through _gl, so MUJOCO_GL is chosen before MuJoCo is imported (an import sorter must not
# be able to reorder this).
mujoco = import_mujoco()

#: MuJoCo's camera axes relative to the optical ones (y up, looking along -z).
_OPTICAL_TO_MJ = np.diag([1.0, -1.0, -1.0])


class SceneRenderer:
    """Render RGB frames (and optional object masks) of one scene.

    Args:
        scene: The scene from :func:`avlogs.sim.scene.build_scene`.
        camera: Intrinsics; the image is ``camera.height_px x camera.width_px``.

    Raises:
        SimError: The MJCF does not compile or no OpenGL context can be created.
    """

    def __init__(self, scene: Scene, camera: CameraModel) -> None:
        try:
            self.model = mujoco.MjModel.from_xml_string(scene.xml, assets=scene.files)
        except ValueError as err:
            raise SimError(f"Scene for {scene.instance.name} does not compile: {err}") from err
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        self.camera = camera
        self._cam_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, CAMERA_NAME)
        try:
            self._renderer = mujoco.Renderer(self.model, camera.height_px, camera.width_px)
        except Exception as err:  # mujoco raises several types for a missing GL
            raise SimError(
                f"Cannot create a headless OpenGL context ({type(err).__name__}: {err}). "
                "Install Mesa (`bash scripts/sysdeps.sh`) or set MUJOCO_GL=egl|osmesa."
            ) from err
        ids = [
            i
            for i in range(self.model.ngeom)
            if (mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, i) or "").startswith(
                OBJECT_GEOM_PREFIX
            )
        ]
        self._object_geoms = np.array(sorted(ids), dtype=np.int32)

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def close(self) -> None:
        """Free the OpenGL context."""
        self._renderer.close()

    def _place(self, pose: Pose) -> None:
        rot = rotation_from_pose(pose) @ _OPTICAL_TO_MJ
        self.data.cam_xpos[self._cam_id] = pose.position_m
        self.data.cam_xmat[self._cam_id] = rot.reshape(-1)
        self._renderer.update_scene(self.data, camera=self._cam_id)

    def render(self, pose: Pose) -> npt.NDArray[np.uint8]:
        """Render the RGB view from ``pose``.

        Returns:
            ``H x W x 3`` RGB uint8 image, row 0 at the top.
        """
        self._place(pose)
        return np.asarray(self._renderer.render(), dtype=np.uint8)

    def render_with_mask(self, pose: Pose) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.uint8]]:
        """Render the RGB view and the object's ground-truth mask from ``pose``.

        Returns:
            ``(rgb, mask)``: ``H x W x 3`` RGB and ``H x W`` uint8 mask, 255 on the object.
        """
        self._place(pose)
        rgb = np.asarray(self._renderer.render(), dtype=np.uint8).copy()
        self._renderer.enable_segmentation_rendering()
        try:
            seg = self._renderer.render()
        finally:
            self._renderer.disable_segmentation_rendering()
        geom = seg[:, :, 0]
        is_geom = seg[:, :, 1] == int(mujoco.mjtObj.mjOBJ_GEOM)
        mask = (np.isin(geom, self._object_geoms) & is_geom).astype(np.uint8) * 255
        return rgb, mask
