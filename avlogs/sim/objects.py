"""The five objects as procedural MuJoCo bodies, one instance per (label, instance seed).

An instance fixes shape proportions, colours and printed textures; the same seed always
gives the same instance, so train and test can be split by instance. Each instance's
geometry is centred on the body origin (the world origin in a scene): the camera aims at
the centre of the object's bounding box.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from avlogs.errors import SimError
from avlogs.sim.textures import PATTERNS, encode_texture, make_pattern, random_colour
from avlogs.types import DEFAULT_CLASSES

__all__ = ["OBJECT_GEOM_PREFIX", "ObjectInstance", "build_instance", "instance_name"]

#: Every geom of the object is named with this prefix (segmentation masks select them).
OBJECT_GEOM_PREFIX = "obj_"


@dataclass(frozen=True, slots=True)
class ObjectInstance:
    """One procedurally generated object.

    Attributes:
        label: Class name (one of :data:`avlogs.types.DEFAULT_CLASSES`).
        name: Instance name, ``"<label>-<index:02d>"``.
        seed: Instance seed it was generated from.
        extent_m: Largest dimension of the object (m); sets the standoff for a target
            size in pixels.
        height_m: Height of the bounding box (m); the table top sits at ``-height_m/2``.
        body_xml: MJCF geoms of the body (without the ``<body>`` element).
        assets: Texture/material MJCF (``<asset>`` children).
        files: In-memory PNG files the assets refer to.
    """

    label: str
    name: str
    seed: int
    extent_m: float
    height_m: float
    body_xml: str
    assets: str
    files: dict[str, bytes] = field(default_factory=dict)


def instance_name(label: str, index: int) -> str:
    """Return the instance name ``<label>-<index:02d>``."""
    return f"{label}-{index:02d}"


def _rgba(rgb: tuple[float, float, float], a: float = 1.0) -> str:
    return f"{rgb[0]:.4f} {rgb[1]:.4f} {rgb[2]:.4f} {a:.2f}"


class _Builder:
    """Collects geoms, materials and texture files of one instance."""

    def __init__(self, name: str) -> None:
        self.name = name.replace("-", "_")
        self.geoms: list[str] = []
        self.assets: list[str] = []
        self.files: dict[str, bytes] = {}

    def texture(
        self, tag: str, image: np.ndarray, *, cube: bool = False, specular: float = 0.3
    ) -> str:
        tex = f"{self.name}_{tag}"
        fname = f"{tex}.png"
        self.files[fname] = encode_texture(image)
        kind = "cube" if cube else "2d"
        self.assets.append(f'<texture name="{tex}" type="{kind}" file="{fname}"/>')
        self.assets.append(f'<material name="{tex}" texture="{tex}" specular="{specular:.2f}"/>')
        return tex

    def material(
        self,
        tag: str,
        rgb: tuple[float, float, float],
        specular: float = 0.3,
        shininess: float = 0.3,
    ) -> str:
        mat = f"{self.name}_{tag}"
        self.assets.append(
            f'<material name="{mat}" rgba="{_rgba(rgb)}" specular="{specular:.2f}" '
            f'shininess="{shininess:.2f}"/>'
        )
        return mat

    def geom(self, attrs: str) -> None:
        self.geoms.append(f'<geom name="{OBJECT_GEOM_PREFIX}{len(self.geoms)}" {attrs}/>')


def _pen(b: _Builder, rng: np.random.Generator) -> tuple[float, float]:
    length = float(rng.uniform(0.13, 0.17))
    radius = float(rng.uniform(0.0045, 0.0065))
    cap_len = length * float(rng.uniform(0.22, 0.32))
    body = b.material("body", random_colour(rng), specular=0.6, shininess=0.6)
    cap = b.material("cap", random_colour(rng), specular=0.6, shininess=0.6)
    grip = b.material("grip", random_colour(rng, val=(0.1, 0.5)))
    metal = b.material("metal", (0.75, 0.75, 0.72), specular=0.9, shininess=0.8)
    x0, x1 = -length / 2, length / 2
    tip = length * 0.07
    b.geom(
        f'type="cylinder" fromto="{x0 + tip:.4f} 0 0 {x1 - cap_len:.4f} 0 0" '
        f'size="{radius:.4f}" material="{body}"'
    )
    if rng.random() < 0.7:
        g0 = x0 + tip
        b.geom(
            f'type="cylinder" fromto="{g0:.4f} 0 0 {g0 + length * 0.2:.4f} 0 0" '
            f'size="{radius * 1.08:.4f}" material="{grip}"'
        )
    b.geom(
        f'type="cylinder" fromto="{x1 - cap_len:.4f} 0 0 {x1:.4f} 0 0" '
        f'size="{radius * 1.15:.4f}" material="{cap}"'
    )
    b.geom(
        f'type="box" pos="{x1 - cap_len * 0.55:.4f} 0 {radius * 1.35:.4f}" '
        f'size="{cap_len * 0.4:.4f} {radius * 0.35:.4f} {radius * 0.25:.4f}" '
        f'material="{cap if rng.random() < 0.5 else metal}"'
    )
    b.geom(
        f'type="ellipsoid" pos="{x0 + tip * 0.55:.4f} 0 0" '
        f'size="{tip * 0.6:.4f} {radius * 0.8:.4f} {radius * 0.8:.4f}" material="{metal}"'
    )
    return length, 2.0 * radius * 1.6


def _box(b: _Builder, rng: np.random.Generator) -> tuple[float, float]:
    sx, sy, sz = (float(v) for v in rng.uniform(0.05, 0.12, size=3))
    sz = min(sz, 1.2 * max(sx, sy))
    image = make_pattern(
        rng, 256, kind=str(rng.choice(["label", "stripes", "text", "solid", "checker", "gradient"]))
    )
    tex = b.texture("print", image, cube=True)
    b.geom(f'type="box" size="{sx / 2:.4f} {sy / 2:.4f} {sz / 2:.4f}" material="{tex}"')
    return math.hypot(sx, sy), sz


def _circle(b: _Builder, rng: np.random.Generator) -> tuple[float, float]:
    radius = float(rng.uniform(0.05, 0.08))
    thick = float(rng.uniform(0.002, 0.006))
    tex = b.texture("print", make_pattern(rng, 256, round_design=True))
    b.geom(f'type="cylinder" size="{radius:.4f} {thick / 2:.4f}" material="{tex}"')
    return 2.0 * radius, thick


def _rectangle(b: _Builder, rng: np.random.Generator) -> tuple[float, float]:
    long_side = float(rng.uniform(0.10, 0.16))
    short_side = long_side / float(rng.uniform(1.3, 2.2))
    thick = float(rng.uniform(0.002, 0.006))
    kinds = [k for k in PATTERNS if k not in ("rings", "dots")]  # keep round prints for discs
    tex = b.texture("print", make_pattern(rng, 256, kind=str(rng.choice(kinds))))
    b.geom(
        f'type="box" size="{long_side / 2:.4f} {short_side / 2:.4f} {thick / 2:.4f}" '
        f'material="{tex}"'
    )
    return long_side, thick


def _mug(b: _Builder, rng: np.random.Generator) -> tuple[float, float]:
    radius = float(rng.uniform(0.033, 0.046))
    height = float(rng.uniform(0.08, 0.115))
    colour = random_colour(rng)
    body = b.material("body", colour, specular=0.7, shininess=0.7)
    inner = b.material("inner", tuple(0.35 * c for c in colour), specular=0.2)  # type: ignore[arg-type]
    b.geom(f'type="cylinder" size="{radius:.4f} {height / 2:.4f}" material="{body}"')
    b.geom(
        f'type="cylinder" pos="0 0 {height / 2 - 0.0005:.4f}" '
        f'size="{radius * 0.88:.4f} 0.001" material="{inner}"'
    )
    if rng.random() < 0.6:
        band = b.material("band", random_colour(rng))
        z = float(rng.uniform(-0.2, 0.2)) * height
        b.geom(
            f'type="cylinder" pos="0 0 {z:.4f}" size="{radius * 1.01:.4f} '
            f'{height * float(rng.uniform(0.08, 0.2)):.4f}" material="{band}"'
        )
    # Handle: a half ring of capsules in the x-z plane on the +x side.
    hr = height * float(rng.uniform(0.28, 0.38))
    thick = radius * float(rng.uniform(0.14, 0.22))
    n = 7
    pts = [
        (
            radius * 0.9 + hr * 0.9 * math.sin(math.pi * i / (n - 1)),
            hr * math.cos(math.pi * i / (n - 1)),
        )
        for i in range(n)
    ]
    for (xa, za), (xb, zb) in itertools.pairwise(pts):
        b.geom(
            f'type="capsule" fromto="{xa:.4f} 0 {za:.4f} {xb:.4f} 0 {zb:.4f}" '
            f'size="{thick:.4f}" material="{body}"'
        )
    return max(2 * radius + hr * 0.9 + thick, height), height


_BUILDERS = {"pen": _pen, "box": _box, "circle": _circle, "rectangle": _rectangle, "mug": _mug}


def build_instance(label: str, index: int, seed: int) -> ObjectInstance:
    """Generate instance ``index`` of class ``label`` from ``seed``.

    Args:
        label: One of :data:`avlogs.types.DEFAULT_CLASSES`.
        index: Instance number (names the instance; any int >= 0).
        seed: Instance seed; the same (label, seed) always gives the same object.

    Returns:
        The instance, its geoms centred on the origin.

    Raises:
        SimError: ``label`` is not one of the five objects.
    """
    builder_fn = _BUILDERS.get(label)
    if builder_fn is None:
        raise SimError(
            f"Unknown object label {label!r}; the simulator knows {list(DEFAULT_CLASSES)}."
        )
    rng = np.random.default_rng([seed, DEFAULT_CLASSES.index(label), 0x0B7EC7])
    name = instance_name(label, index)
    b = _Builder(name)
    extent, height = builder_fn(b, rng)
    return ObjectInstance(
        label=label,
        name=name,
        seed=seed,
        extent_m=float(extent),
        height_m=float(height),
        body_xml="\n".join(b.geoms),
        assets="\n".join(b.assets),
        files=dict(b.files),
    )
