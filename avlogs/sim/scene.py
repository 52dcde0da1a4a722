"""Indoor scenes around one object instance: table, floor, walls, clutter, lights.

:func:`build_scene` is pure: (instance, scene seed, config) → MJCF text plus in-memory
texture files. Every flight draws its own scene (table texture, wall colours, clutter,
light direction and intensity), so a class is never tied to one background.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from avlogs.errors import ConfigError
from avlogs.sim.camera import mjcf_camera_attrs
from avlogs.sim.objects import ObjectInstance
from avlogs.sim.textures import (
    encode_texture,
    make_fabric,
    make_pattern,
    make_wood,
    random_colour,
)
from avlogs.types import BEBOP2_CAMERA, CameraModel

__all__ = ["CAMERA_NAME", "Scene", "SceneConfig", "build_scene"]

#: Name of the Bebop camera in every scene.
CAMERA_NAME = "bebop"


@dataclass(frozen=True, slots=True)
class SceneConfig:
    """How scenes vary from flight to flight.

    Attributes:
        clutter_min: Fewest clutter items on the table.
        clutter_max: Most clutter items on the table.
        clutter_radius_m: Clutter is placed at this (min, max) distance from the object (m).
        view_azimuth_rad: Azimuth of the camera around the object, drawn per flight;
            clutter is kept out of a 60° sector on the camera's side so it never
            occludes the object.
        pitch_rad: (min, max) downward tilt of the optical axis (rad), drawn per flight.
        light_diffuse: (min, max) diffuse intensity of the key light.
        ambient: (min, max) ambient light level.
        shadow_size_px: Shadow map size (0 turns shadows off; 1024 costs ~13 ms/frame
            here, 4096 ~50 ms).
        multisamples: Off-screen MSAA samples (0: none; 4 costs ~15 ms/frame more).
    """

    clutter_min: int = 3
    clutter_max: int = 8
    clutter_radius_m: tuple[float, float] = (0.26, 0.75)
    view_azimuth_rad: tuple[float, float] = (-math.pi, math.pi)
    pitch_rad: tuple[float, float] = (math.radians(30.0), math.radians(50.0))
    light_diffuse: tuple[float, float] = (0.45, 0.9)
    ambient: tuple[float, float] = (0.15, 0.35)
    shadow_size_px: int = 1024
    multisamples: int = 0

    def __post_init__(self) -> None:
        if not 0 <= self.clutter_min <= self.clutter_max:
            raise ConfigError(
                f"Need 0 <= clutter_min <= clutter_max, got {self.clutter_min}, {self.clutter_max}."
            )
        lo, hi = self.clutter_radius_m
        if not 0 < lo <= hi:
            raise ConfigError(f"clutter_radius_m must be 0 < min <= max, got {lo}, {hi}.")
        plo, phi = self.pitch_rad
        if not 0 < plo <= phi < math.pi / 2:
            raise ConfigError(
                f"pitch_rad must satisfy 0 < min <= max < pi/2 (camera looks down at the "
                f"table), got {plo}, {phi}."
            )
        for name in ("light_diffuse", "ambient"):
            a, b = getattr(self, name)
            if not 0 <= a <= b <= 1:
                raise ConfigError(f"{name} must be 0 <= min <= max <= 1, got {a}, {b}.")
        if self.multisamples < 0:
            raise ConfigError(f"multisamples must be >= 0, got {self.multisamples}.")
        if self.shadow_size_px < 0:
            raise ConfigError(f"shadow_size_px must be >= 0, got {self.shadow_size_px}.")


@dataclass(frozen=True, slots=True)
class Scene:
    """A built scene, ready for :class:`avlogs.sim.render.SceneRenderer`.

    Attributes:
        xml: MJCF model text.
        files: In-memory texture files (name → PNG bytes) the MJCF refers to.
        azimuth_rad: Azimuth of the camera's nominal viewpoint around the object.
        pitch_rad: Downward tilt of the nominal optical axis.
        instance: The object in the scene.
    """

    xml: str
    files: dict[str, bytes]
    azimuth_rad: float
    pitch_rad: float
    instance: ObjectInstance = field(repr=False)


def _rgb(c: tuple[float, float, float]) -> str:
    return f"{c[0]:.4f} {c[1]:.4f} {c[2]:.4f}"


def _clutter(
    rng: np.random.Generator,
    i: int,
    x: float,
    y: float,
    top_z: float,
    files: dict[str, bytes],
    assets: list[str],
) -> str:
    kind = str(rng.choice(["book", "can", "ball", "paper", "block"]))
    yaw = float(rng.uniform(0, 180))
    name = f"clutter{i}"
    if kind == "book":
        sx, sy, sz = (
            float(rng.uniform(0.12, 0.24)),
            float(rng.uniform(0.09, 0.17)),
            float(rng.uniform(0.015, 0.05)),
        )
        fname = f"{name}.png"
        files[fname] = encode_texture(make_pattern(rng, 128))
        assets.append(f'<texture name="{name}" type="cube" file="{fname}"/>')
        assets.append(f'<material name="{name}" texture="{name}"/>')
        return (
            f'<geom type="box" pos="{x:.4f} {y:.4f} {top_z + sz / 2:.4f}" euler="0 0 {yaw:.1f}" '
            f'size="{sx / 2:.4f} {sy / 2:.4f} {sz / 2:.4f}" material="{name}"/>'
        )
    if kind == "can":
        r, h = float(rng.uniform(0.025, 0.04)), float(rng.uniform(0.08, 0.14))
        return (
            f'<geom type="cylinder" pos="{x:.4f} {y:.4f} {top_z + h / 2:.4f}" '
            f'size="{r:.4f} {h / 2:.4f}" rgba="{_rgb(random_colour(rng))} 1"/>'
        )
    if kind == "ball":
        r = float(rng.uniform(0.02, 0.05))
        return (
            f'<geom type="sphere" pos="{x:.4f} {y:.4f} {top_z + r:.4f}" size="{r:.4f}" '
            f'rgba="{_rgb(random_colour(rng))} 1"/>'
        )
    if kind == "paper":
        tone = float(rng.uniform(0.8, 0.97))
        return (
            f'<geom type="box" pos="{x:.4f} {y:.4f} {top_z + 0.0005:.4f}" '
            f'euler="0 0 {yaw:.1f}" size="0.105 0.148 0.0005" '
            f'rgba="{tone:.3f} {tone:.3f} {tone * 0.97:.3f} 1"/>'
        )
    s = float(rng.uniform(0.02, 0.05))
    return (
        f'<geom type="box" pos="{x:.4f} {y:.4f} {top_z + s:.4f}" euler="0 0 {yaw:.1f}" '
        f'size="{s:.4f} {s * 0.7:.4f} {s:.4f}" rgba="{_rgb(random_colour(rng))} 1"/>'
    )


def build_scene(
    instance: ObjectInstance,
    scene_seed: int,
    camera: CameraModel = BEBOP2_CAMERA,
    config: SceneConfig | None = None,
) -> Scene:
    """Build the MJCF scene of one flight.

    Args:
        instance: The object, placed at the world origin with a random yaw.
        scene_seed: Seed of everything else (table, walls, clutter, lights, viewpoint).
        camera: Intrinsics of the rendered camera.
        config: Scene variation; defaults to :class:`SceneConfig`.

    Returns:
        The scene (MJCF, texture files, nominal viewpoint).
    """
    cfg = config if config is not None else SceneConfig()
    rng = np.random.default_rng([scene_seed, 0x5CE7E])
    files = dict(instance.files)
    assets: list[str] = [instance.assets]
    top_z = -instance.height_m / 2.0

    files["table.png"] = encode_texture(
        make_wood(rng) if rng.random() < 0.75 else make_fabric(rng, 256)
    )
    files["floor.png"] = encode_texture(make_fabric(rng))
    rep = float(rng.uniform(1.0, 2.0))
    assets.append('<texture name="table" type="2d" file="table.png"/>')
    assets.append(
        f'<material name="table" texture="table" texrepeat="{rep:.2f} {rep:.2f}" '
        f'specular="{rng.uniform(0.05, 0.4):.2f}"/>'
    )
    assets.append('<texture name="floor" type="2d" file="floor.png"/>')
    assets.append('<material name="floor" texture="floor" texrepeat="6 6" specular="0.05"/>')
    wall = random_colour(rng, sat=(0.0, 0.35), val=(0.55, 0.95))
    dims = [float(rng.uniform(0.75, 0.95)) for _ in range(3)]  # one draw per channel
    wall2 = (wall[0] * dims[0], wall[1] * dims[1], wall[2] * dims[2])
    assets.append(
        f'<texture name="wall" type="2d" builtin="gradient" rgb1="{_rgb(wall)}" '
        f'rgb2="{_rgb(wall2)}" width="64" height="64"/>'
    )
    assets.append('<material name="wall" texture="wall" specular="0.05"/>')
    files["poster.png"] = encode_texture(make_pattern(rng, 256))
    assets.append('<texture name="poster" type="2d" file="poster.png"/>')
    assets.append('<material name="poster" texture="poster"/>')

    azimuth = float(rng.uniform(*cfg.view_azimuth_rad))
    pitch = float(rng.uniform(*cfg.pitch_rad))
    yaw_obj = float(rng.uniform(0.0, 360.0))

    half_w, half_d = float(rng.uniform(0.7, 1.0)), float(rng.uniform(0.5, 0.8))
    off_x, off_y = (float(v) for v in rng.uniform(-0.15, 0.15, size=2))
    floor_z = top_z - float(rng.uniform(0.7, 0.78))
    room = float(rng.uniform(1.8, 2.8))
    geoms = [
        f'<geom name="floor" type="plane" pos="0 0 {floor_z:.4f}" size="{room:.2f} {room:.2f} '
        f'0.1" material="floor"/>',
        f'<geom name="table" type="box" pos="{off_x:.4f} {off_y:.4f} {top_z - 0.015:.4f}" '
        f'size="{half_w:.3f} {half_d:.3f} 0.015" material="table"/>',
    ]
    for k, (dx, dy) in enumerate(((1, 0), (-1, 0), (0, 1), (0, -1))):
        pos = (dx * room, dy * room, floor_z + 1.4)
        size = (0.02, room, 1.4) if dx else (room, 0.02, 1.4)
        geoms.append(
            f'<geom name="wall{k}" type="box" pos="{pos[0]:.3f} {pos[1]:.3f} '
            f'{pos[2]:.3f}" size="{size[0]:.3f} {size[1]:.3f} {size[2]:.3f}" '
            f'material="wall"/>'
        )
    pk = int(rng.integers(0, 4))
    pdx, pdy = ((1, 0), (-1, 0), (0, 1), (0, -1))[pk]
    geoms.append(
        f'<geom name="poster" type="box" pos="{pdx * (room - 0.03):.3f} '
        f'{pdy * (room - 0.03):.3f} {floor_z + 1.3:.3f}" size="{0.01 if pdx else 0.4} '
        f'{0.4 if pdx else 0.01} 0.3" material="poster"/>'
    )
    cam_dir = np.array([math.cos(azimuth), math.sin(azimuth)])
    placed: list[tuple[float, float]] = []
    n_clutter = int(rng.integers(cfg.clutter_min, cfg.clutter_max + 1))
    tries = 0
    while len(placed) < n_clutter and tries < 200:
        tries += 1
        r = float(rng.uniform(*cfg.clutter_radius_m))
        a = float(rng.uniform(-math.pi, math.pi))
        x, y = r * math.cos(a), r * math.sin(a)
        if float(np.dot(cam_dir, [math.cos(a), math.sin(a)])) > math.cos(math.radians(30)):
            continue
        if abs(x - off_x) > half_w - 0.06 or abs(y - off_y) > half_d - 0.06:
            continue
        if any(math.hypot(x - px, y - py) < 0.16 for px, py in placed):
            continue
        placed.append((x, y))
        geoms.append(_clutter(rng, len(placed), x, y, top_z, files, assets))

    light_az = float(rng.uniform(-math.pi, math.pi))
    light_el = float(rng.uniform(math.radians(35), math.radians(80)))
    ldir = (
        -math.cos(light_el) * math.cos(light_az),
        -math.cos(light_el) * math.sin(light_az),
        -math.sin(light_el),
    )
    diffuse = float(rng.uniform(*cfg.light_diffuse))
    ambient = float(rng.uniform(*cfg.ambient))
    warm = float(rng.uniform(-0.06, 0.06))
    lrgb = (diffuse * (1 + warm), diffuse, diffuse * (1 - warm))
    lpos = tuple(-2.0 * d for d in ldir)
    fill = float(rng.uniform(0.1, 0.3))
    headlight = (
        f'ambient="{ambient:.3f} {ambient:.3f} {ambient:.3f}" '
        f'diffuse="{fill:.3f} {fill:.3f} {fill:.3f}" specular="0.05 0.05 0.05"'
    )
    key_light = (
        f'directional="true" castshadow="{"true" if cfg.shadow_size_px else "false"}" '
        f'pos="{lpos[0]:.3f} {lpos[1]:.3f} {lpos[2]:.3f}" '
        f'dir="{ldir[0]:.4f} {ldir[1]:.4f} {ldir[2]:.4f}" diffuse="{_rgb(lrgb)}" '
        'specular="0.3 0.3 0.3"'
    )
    ceiling_light = (
        f'pos="{off_x:.2f} {off_y:.2f} {floor_z + 2.6:.2f}" dir="0 0 -1" '
        f'diffuse="{fill:.3f} {fill:.3f} {fill:.3f}" castshadow="false"'
    )
    camera_xml = f'pos="0 -0.5 0.3" xyaxes="1 0 0 0 0.5 0.87" {mjcf_camera_attrs(camera)}'
    xml = f"""<mujoco model="avlogs-{instance.name}">
  <statistic extent="1.5" center="0 0 0"/>
  <visual>
    <global offwidth="{camera.width_px}" offheight="{camera.height_px}"/>
    <quality shadowsize="{cfg.shadow_size_px}" offsamples="{cfg.multisamples}"/>
    <map znear="0.02" zfar="40"/>
    <headlight {headlight}/>
  </visual>
  <asset>
{chr(10).join(assets)}
  </asset>
  <worldbody>
    <light name="key" {key_light}/>
    <light name="ceiling" {ceiling_light}/>
{chr(10).join(geoms)}
    <body name="object" pos="0 0 0" euler="0 0 {yaw_obj:.2f}">
{instance.body_xml}
    </body>
    <camera name="{CAMERA_NAME}" {camera_xml}/>
  </worldbody>
</mujoco>
"""
    return Scene(xml=xml, files=files, azimuth_rad=azimuth, pitch_rad=pitch, instance=instance)
