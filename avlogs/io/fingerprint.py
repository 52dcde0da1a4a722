"""Content fingerprints of flight logs: how a regenerated flight is checked on another CPU.

A simulated flight regenerates byte-identical on a machine like the one that made it,
but Mesa's llvmpipe rasterizer JIT-compiles its shaders for the CPU it runs on, so a few
rendered pixels differ on another CPU (docs/sim.md, "Regeneration across machines"),
and the JPEG bytes with them. The dataset contract (README, "The embedded dataset")
is therefore: a regenerated flight is **identical** (same sha256), or **within
tolerance** of the fingerprint its manifest carries, or it is refused.

A fingerprint has two parts:

- ``exact``: sha256 over everything but pixels, in log-time order: every message's
  topic, log and publish time and, for non-image messages, the CDR bytes; for an image
  message its header stamp, frame id and format; then every metadata record, and the
  channels' topics and schema names. Poses, commands, camera info, labels, seeds and
  the generator's parameters are all in it, so another seed, object, pose or parameter
  changes it.
- per frame (camera topic, in log-time order) ``frames``: a 9 x 16 grid of grey block
  means of the JPEG decoded at 1/8 scale inside libjpeg, rows top first, and
  ``colour``: the mean B, G, R of the 1/8-scale colour decode; per ground-truth mask
  ``masks``: the same 9 x 16 block means of the full-size mask. Blocks split the image
  at ``floor(i * W / 16)`` and ``floor(j * H / 9)``; means are integer sums rounded half
  up, so a fingerprint is the same on every CPU for the same bytes.

:func:`compare_fingerprints` applies :data:`TOLERANCE`.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.errors import LogFormatError
from avlogs.io import schema as s
from avlogs.io.codec import deserialize
from avlogs.io.mcapfile import guarded, mcap_errors, open_reader

__all__ = [
    "GRID",
    "TOLERANCE",
    "ContentCheck",
    "FlightFingerprint",
    "Tolerance",
    "block_means",
    "compare_fingerprints",
    "fingerprint_flight",
]

#: Block grid of a frame's fingerprint: (rows, columns).
GRID: Final = (9, 16)

_IMAGE_TOPICS: Final = (s.TOPIC_IMAGE, s.TOPIC_GT_MASK)


@dataclass(frozen=True, slots=True)
class Tolerance:
    """How far a regenerated flight's pixels may be from its fingerprint (grey levels).

    Another CPU path of the rasterizer changes a few pixels on edges and shadow borders,
    a lot in a few blocks and nothing elsewhere; a semantic change of the images (light,
    texture, geometry) moves many blocks. So one block may move far, but few may move
    at all, and their mean over the flight must stay near 0.

    Attributes:
        block_max: Largest |Δ| of one block mean, over every frame and block.
        block_mean: Largest mean |Δ| over all blocks of all frames of the flight.
        block_share: Largest share of the flight's blocks that moved by more than
            ``moved``.
        moved: The |Δ| past which a block counts as moved for ``block_share``.
        colour_max: Largest |Δ| of a frame's mean B, G or R.
        mask_max: Largest |Δ| of one mask block mean (a mask is 0 or 255 a pixel).
    """

    block_max: int = 48
    block_mean: float = 0.25
    block_share: float = 0.02
    moved: int = 4
    colour_max: int = 2
    mask_max: int = 8


#: The dataset contract's tolerance: about three times what another CPU path of the
#: renderer did to all 480 embedded flights (docs/sim.md: block |Δ| up to 15, mean over
#: a flight up to 0.097, share moved by more than 4 up to 0.0069, colour 1, mask 1).
TOLERANCE: Final = Tolerance()


@dataclass(frozen=True, slots=True)
class FlightFingerprint:
    """The fingerprint of one flight log (see the module docstring).

    Attributes:
        exact: Hex sha256 of everything but pixels.
        frames: ``N x 9 x 16`` uint8 grey block means, one grid per camera frame.
        colour: ``N x 3`` uint8 mean B, G, R per camera frame.
        masks: ``M x 9 x 16`` uint8 block means, one grid per ground-truth mask.
    """

    exact: str
    frames: npt.NDArray[np.uint8]
    colour: npt.NDArray[np.uint8]
    masks: npt.NDArray[np.uint8]


@dataclass(frozen=True, slots=True)
class ContentCheck:
    """How a regenerated flight compares with its fingerprint.

    Attributes:
        within: It passes :data:`TOLERANCE` (or the tolerance given).
        max_abs_diff: Largest |Δ| of a grey block mean (grey levels), or None when the
            flights are not comparable (other content, other frame count).
        mean_abs_diff: Mean |Δ| over all grey blocks, or None.
        reason: Why it fails ('' when within).
    """

    within: bool
    max_abs_diff: float | None
    mean_abs_diff: float | None
    reason: str


def block_means(
    image: npt.NDArray[np.uint8], grid: tuple[int, int] = GRID
) -> npt.NDArray[np.uint8]:
    """Mean of each block of a grey ``H x W`` image on a ``rows x cols`` grid, rounded.

    Block ``(j, i)`` spans rows ``floor(j*H/rows)`` to ``floor((j+1)*H/rows)`` and
    columns likewise; each mean is an integer sum divided and rounded half up, so the
    result does not depend on the CPU.

    Raises:
        LogFormatError: The image is smaller than the grid.
    """
    rows, cols = grid
    h, w = image.shape[:2]
    if h < rows or w < cols:
        raise LogFormatError(f"An image of {w}x{h} px is smaller than the {cols}x{rows} grid.")
    ys = (np.arange(rows) * h) // rows
    xs = (np.arange(cols) * w) // cols
    sums = np.add.reduceat(np.add.reduceat(image.astype(np.int64), ys, axis=0), xs, axis=1)
    counts = np.diff(np.append(ys, h))[:, None] * np.diff(np.append(xs, w))[None, :]
    means: npt.NDArray[np.uint8] = ((2 * sums + counts) // (2 * counts)).astype(np.uint8)
    return means


def _decode(data: bytes, flags: int, where: str) -> npt.NDArray[np.uint8]:
    image = cv2.imdecode(np.frombuffer(data, np.uint8), flags)
    if image is None:
        raise LogFormatError(f"{where}: an image does not decode ({len(data)} bytes).")
    out: npt.NDArray[np.uint8] = np.asarray(image, dtype=np.uint8)
    return out


def _frame(data: bytes, where: str) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.uint8]]:
    grey = _decode(data, cv2.IMREAD_REDUCED_GRAYSCALE_8, where)
    colour = _decode(data, cv2.IMREAD_REDUCED_COLOR_8, where)
    sums = colour.reshape(-1, 3).astype(np.int64).sum(axis=0)
    n = colour.shape[0] * colour.shape[1]
    return block_means(grey), ((2 * sums + n) // (2 * n)).astype(np.uint8)


def _stack(items: list[npt.NDArray[np.uint8]], shape: tuple[int, ...]) -> npt.NDArray[np.uint8]:
    if not items:
        return np.zeros((0, *shape), np.uint8)
    return np.stack(items).astype(np.uint8)


def fingerprint_flight(path: str | os.PathLike[str]) -> FlightFingerprint:
    """Fingerprint the flight log at ``path`` (reads every message once).

    Raises:
        LogError: The file cannot be read or is not a valid MCAP flight log.
    """
    p = Path(path)
    digest = hashlib.sha256()
    frames: list[npt.NDArray[np.uint8]] = []
    colour: list[npt.NDArray[np.uint8]] = []
    masks: list[npt.NDArray[np.uint8]] = []
    f, reader = open_reader(p, validate_crcs=False)
    with f:
        for schema, channel, message in guarded(reader.iter_messages(log_time_order=True), p):
            digest.update(f"{channel.topic}\0{message.log_time}\0{message.publish_time}\0".encode())
            if channel.topic not in _IMAGE_TOPICS or schema is None:
                digest.update(message.data)
                continue
            msg = deserialize(message.data, schema.name)
            stamp = (int(msg.header.stamp.sec), int(msg.header.stamp.nanosec))
            digest.update(f"{stamp}\0{msg.header.frame_id}\0{msg.format}\0".encode())
            data = bytes(msg.data)
            where = f"{p} at {message.log_time} ns"
            if channel.topic == s.TOPIC_IMAGE:
                grid, bgr = _frame(data, where)
                frames.append(grid)
                colour.append(bgr)
            else:
                masks.append(block_means(_decode(data, cv2.IMREAD_GRAYSCALE, where)))
        with mcap_errors(p):
            records = sorted((m.name, sorted(m.metadata.items())) for m in reader.iter_metadata())
            summary = reader.get_summary()
        digest.update(repr(records).encode())
        if summary is not None:
            names = {i: sc.name for i, sc in summary.schemas.items()}
            chans = sorted((c.topic, names.get(c.schema_id, "")) for c in summary.channels.values())
            digest.update(repr(chans).encode())
    return FlightFingerprint(
        exact=digest.hexdigest(),
        frames=_stack(frames, GRID),
        colour=_stack(colour, (3,)),
        masks=_stack(masks, GRID),
    )


def _absdiff(a: npt.NDArray[np.uint8], b: npt.NDArray[np.uint8]) -> npt.NDArray[np.int16]:
    out: npt.NDArray[np.int16] = np.abs(a.astype(np.int16) - b.astype(np.int16))
    return out


def compare_fingerprints(
    want: FlightFingerprint, got: FlightFingerprint, tolerance: Tolerance = TOLERANCE
) -> ContentCheck:
    """Check ``got`` (a regenerated flight) against ``want`` (its manifest's fingerprint).

    The ``exact`` parts must be equal and the frame and mask counts too; then every
    pixel bound of ``tolerance`` must hold.
    """
    if want.exact != got.exact:
        return ContentCheck(
            False,
            None,
            None,
            "its poses, commands, timing or metadata differ (another seed, object, pose or"
            " parameter)",
        )
    for name in ("frames", "colour", "masks"):
        a, b = getattr(want, name), getattr(got, name)
        if a.shape != b.shape:
            return ContentCheck(False, None, None, f"{name}: {b.shape[0]} against {a.shape[0]}")
    grey = _absdiff(want.frames, got.frames)
    top = float(grey.max()) if grey.size else 0.0
    mean = float(grey.mean()) if grey.size else 0.0
    share = float((grey > tolerance.moved).mean()) if grey.size else 0.0
    colour = float(_absdiff(want.colour, got.colour).max()) if want.colour.size else 0.0
    mask = float(_absdiff(want.masks, got.masks).max()) if want.masks.size else 0.0
    bounds = (
        (top, tolerance.block_max, "grey block mean |Δ|"),
        (mean, tolerance.block_mean, "mean grey block |Δ|"),
        (
            share,
            tolerance.block_share,
            f"share of grey blocks moved by more than {tolerance.moved}",
        ),
        (colour, tolerance.colour_max, "colour mean |Δ|"),
        (mask, tolerance.mask_max, "mask block |Δ|"),
    )
    for value, bound, what in bounds:
        if value > bound:
            return ContentCheck(False, top, mean, f"{what} {value:g} > {bound:g}")
    return ContentCheck(True, top, mean, "")
