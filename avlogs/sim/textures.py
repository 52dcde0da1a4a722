"""Procedural textures (printed patterns, wood, fabric) as RGB arrays and PNG assets.

Every function is a pure function of its random generator and arguments; the scene
builder passes the PNG bytes to MuJoCo as in-memory assets, so nothing touches disk.
"""

from __future__ import annotations

from typing import Final

import cv2
import numpy as np
import numpy.typing as npt

__all__ = [
    "PATTERNS",
    "encode_texture",
    "make_fabric",
    "make_pattern",
    "make_wood",
    "random_colour",
]

RGB = npt.NDArray[np.uint8]

#: Printed designs an object face can carry.
PATTERNS: Final = ("solid", "stripes", "checker", "dots", "rings", "label", "gradient", "text")


def random_colour(
    rng: np.random.Generator,
    *,
    sat: tuple[float, float] = (0.35, 1.0),
    val: tuple[float, float] = (0.3, 0.95),
) -> tuple[float, float, float]:
    """Draw a colour in HSV ranges and return it as RGB floats in [0, 1]."""
    h = float(rng.uniform(0.0, 360.0))
    s = float(rng.uniform(*sat))
    v = float(rng.uniform(*val))
    hsv = np.array([[[h, s, v]]], dtype=np.float32)  # float HSV: H in degrees, S, V in [0, 1]
    rgb = np.clip(cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0], 0.0, 1.0)
    return (float(rgb[0]), float(rgb[1]), float(rgb[2]))


def _u8(rgb: tuple[float, float, float]) -> tuple[int, int, int]:
    return (int(rgb[0] * 255), int(rgb[1] * 255), int(rgb[2] * 255))


def make_pattern(
    rng: np.random.Generator,
    size_px: int = 256,
    *,
    round_design: bool = False,
    kind: str | None = None,
) -> RGB:
    """Draw a printed design.

    Args:
        rng: Random generator (the only source of variation).
        size_px: Side of the square texture in pixels.
        round_design: Keep the design inside the inscribed circle (for discs).
        kind: One of :data:`PATTERNS`, or None to draw one at random.

    Returns:
        ``size_px x size_px x 3`` RGB uint8 image.
    """
    kind = kind if kind is not None else str(rng.choice(PATTERNS))
    bg = random_colour(rng, sat=(0.0, 0.9), val=(0.5, 1.0))
    fg = random_colour(rng)
    fg2 = random_colour(rng)
    img = np.empty((size_px, size_px, 3), dtype=np.uint8)
    img[:] = _u8(bg)
    n = size_px
    if kind == "stripes":
        width = int(rng.integers(8, 40))
        angle = float(rng.uniform(0, np.pi))
        yy, xx = np.mgrid[0:n, 0:n]
        band = ((xx * np.cos(angle) + yy * np.sin(angle)) // width).astype(np.int64) % 2 == 0
        img[band] = _u8(fg)
    elif kind == "checker":
        cell = int(rng.integers(16, 64))
        yy, xx = np.mgrid[0:n, 0:n]
        img[((xx // cell) + (yy // cell)) % 2 == 0] = _u8(fg)
    elif kind == "dots":
        for _ in range(int(rng.integers(5, 25))):
            c = (int(rng.integers(0, n)), int(rng.integers(0, n)))
            cv2.circle(
                img,
                c,
                int(rng.integers(6, 30)),
                _u8(fg if rng.random() < 0.6 else fg2),
                -1,
                cv2.LINE_AA,
            )
    elif kind == "rings":
        radius = n // 2 - 4
        while radius > 8:
            cv2.circle(
                img, (n // 2, n // 2), radius, _u8(fg), int(rng.integers(6, 20)), cv2.LINE_AA
            )
            radius -= int(rng.integers(20, 50))
            fg, fg2 = fg2, fg
    elif kind == "label":
        m = int(rng.integers(n // 10, n // 4))
        cv2.rectangle(img, (m, m), (n - m, n - m), _u8(fg), -1)
        cv2.rectangle(img, (m + 10, n // 2 - 12), (n - m - 10, n // 2 + 12), _u8(fg2), -1)
    elif kind == "gradient":
        t = np.linspace(0.0, 1.0, n, dtype=np.float32)[None, :, None]
        a = np.array(_u8(bg), np.float32)
        b = np.array(_u8(fg), np.float32)
        img[:] = np.clip(a * (1 - t) + b * t, 0, 255).astype(np.uint8)
    elif kind == "text":
        letters = "ABCDEFGHKMNPRSTUVWXYZ0123456789"
        for row in range(int(rng.integers(1, 4))):
            word = "".join(str(rng.choice(list(letters))) for _ in range(int(rng.integers(2, 5))))
            y = int(n * (0.35 + 0.25 * row))
            cv2.putText(
                img,
                word,
                (int(n * 0.12), y),
                cv2.FONT_HERSHEY_SIMPLEX,
                float(rng.uniform(1.2, 2.2)),
                _u8(fg),
                int(rng.integers(3, 8)),
                cv2.LINE_AA,
            )
    if round_design:
        yy, xx = np.mgrid[0:n, 0:n]
        outside = (xx - n / 2 + 0.5) ** 2 + (yy - n / 2 + 0.5) ** 2 > (n / 2 - 6) ** 2
        rim = random_colour(rng, val=(0.2, 0.9))
        ring = ((xx - n / 2 + 0.5) ** 2 + (yy - n / 2 + 0.5) ** 2 > (n / 2 - 14) ** 2) & ~outside
        img[ring] = _u8(rim)
    return img


def make_wood(rng: np.random.Generator, size_px: int = 512) -> RGB:
    """Draw wood grain (a table top) as an RGB image."""
    hue = float(rng.uniform(18.0, 42.0))  # browns, from walnut to birch
    hsv = np.array([[[hue, rng.uniform(0.3, 0.7), rng.uniform(0.3, 0.85)]]], dtype=np.float32)
    base = np.clip(cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0] * 255.0, 0, 255)
    h = float(rng.uniform(14.0, 40.0))
    yy, xx = np.mgrid[0:size_px, 0:size_px].astype(np.float32)
    warp = 6.0 * np.sin(xx / float(rng.uniform(30, 90))) + 3.0 * np.sin(xx / 11.0 + 1.3)
    grain = 0.5 + 0.5 * np.sin((yy + warp) * (2 * np.pi / h))
    noise = rng.standard_normal((size_px, size_px)).astype(np.float32)
    blurred = np.asarray(cv2.GaussianBlur(noise, (0, 0), 1.5), dtype=np.float32)
    shade = 0.88 + 0.08 * grain + 0.04 * blurred
    return np.asarray(np.clip(base[None, None, :] * shade[:, :, None], 0, 255), dtype=np.uint8)


def make_fabric(rng: np.random.Generator, size_px: int = 256) -> RGB:
    """Draw a noisy carpet/fabric texture (floors)."""
    base = np.array(_u8(random_colour(rng, sat=(0.0, 0.3), val=(0.3, 0.85))), np.float32)
    noise = rng.standard_normal((size_px, size_px)).astype(np.float32)
    blurred = np.asarray(cv2.GaussianBlur(noise, (0, 0), float(rng.uniform(0.8, 3.0))), np.float32)
    blurred /= max(float(np.abs(blurred).max()), 1e-6)
    shade = 1.0 + 0.25 * blurred
    return np.clip(base[None, None, :] * shade[:, :, None], 0, 255).astype(np.uint8)


def encode_texture(rgb: RGB) -> bytes:
    """Encode an RGB texture as PNG bytes (MuJoCo reads PNG assets as RGB)."""
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(rgb[:, :, ::-1]))
    if not ok:  # pragma: no cover - cv2 encodes any uint8 image
        raise RuntimeError("PNG encoding of a texture failed")
    return buf.tobytes()
