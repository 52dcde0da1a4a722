"""Render the view at any camera position of a simulated grid's plane (closed loop).

:class:`ViewRenderer` rebuilds a grid scan's scene from its :class:`FlightSpec` (the same
object instance, scene, lighting and sensor model as when it was simulated) and renders
the view at logged-cell coordinates ``(xc, yc)`` — floats, so any position of the plane
— with the grid's orientation. At integer coordinates the pose is the logged view's
exactly. The sensor's JPEG quality and noise level are the grid's; its noise pattern is
drawn from a seed of (flight seed, position), so a view is a function of its position.
"""

from __future__ import annotations

from typing import Final

import numpy as np

from avlogs.sim.camera import pose_from_rotation
from avlogs.sim.flight_config import FlightSpec
from avlogs.sim.flights import SENSOR_SALT, Sensor
from avlogs.sim.objects import build_instance
from avlogs.sim.render import SceneRenderer
from avlogs.sim.scene import build_scene
from avlogs.types import CameraModel, GridSpec

__all__ = ["ViewRenderer"]

#: Salt of the per-view sensor-noise seed (the sensor itself is the generator's,
#: drawn from :data:`~avlogs.sim.flights.SENSOR_SALT`).
_VIEW_SALT: Final = 0xC105ED
#: Positions are keyed to a micro-cell for the noise seed.
_KEY_SCALE: Final = 1_000_000
_KEY_OFFSET: Final = 1 << 40


class ViewRenderer:
    """Renders JPEG views of one simulated grid's scene.

    Args:
        spec: The grid's flight spec (from its manifest entry, ``spec_from_entry``).
        grid: The grid's lattice (from its flight log's metadata).
        camera: The camera of the flight.
    """

    def __init__(self, spec: FlightSpec, grid: GridSpec, camera: CameraModel) -> None:
        instance = build_instance(spec.label, spec.instance_index, spec.instance_seed)
        scene = build_scene(instance, spec.seed, camera, spec.scene)
        self.spec = spec
        self.grid = grid
        # The generator's sensor: JPEG quality and noise level drawn as when simulated.
        self.sensor = Sensor(camera, spec.capture, np.random.default_rng([spec.seed, SENSOR_SALT]))
        self.renderer = SceneRenderer(scene, camera)
        g = grid
        self.rotation = np.stack([g.u_axis, g.v_axis, np.cross(g.u_axis, g.v_axis)], axis=1)

    def render_jpeg(self, xc: float, yc: float) -> bytes:
        """The JPEG the camera takes at logged-cell coordinates ``(xc, yc)``."""
        pose = pose_from_rotation(np.asarray(self.grid.cell_position_m(xc, yc)), self.rotation)
        rgb = self.renderer.render(pose)
        key = [round(v * _KEY_SCALE) + _KEY_OFFSET for v in (xc, yc)]
        self.sensor.rng = np.random.default_rng([self.spec.seed, _VIEW_SALT, *key])
        return self.sensor.frame(rgb)

    def close(self) -> None:
        """Free the OpenGL context."""
        self.renderer.close()
