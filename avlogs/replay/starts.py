"""Start distributions: where on a grid an episode starts, and the start ring it counts in.

A replay experiment draws each episode's start cell uniformly from a set of candidate
cells; which set is part of the experiment (``avlogs replay --starts``):

- ``uniform``: every recorded cell of the grid (up to ±360 x ±180 px off centre on the
  demo grids, where most of the object can be out of frame);
- ``near``: the paper's "random initial locations close to the object": the cells where
  the **whole object is in frame**, from the simulator's ground truth: the object's
  ground-truth mask at the cell reaches no pixel within :data:`BORDER_PX` of the frame's
  edge, and keeps at least :data:`NEAR_SHARE` of its area at the centre cell (so it is
  not hidden behind clutter). Grids without ground-truth masks (imported real flights)
  cannot say where the object is: ``near`` refuses them and names the ring form instead;
- ``ring:R1-R2``: the cells whose image offset from the centre cell is between R1 and R2
  pixels in the larger of the two axes (Chebyshev distance, ``R1 < max(|x|, |y|) <= R2``,
  and ``0 <= ...`` when R1 is 0, as the start rings count an offset on an edge), e.g.
  ``ring:0-120``.

Every episode is also labelled with its **start ring**, the band of the same Chebyshev
distance it starts in (:data:`RING_EDGES_PX`: ``0-60``, ``60-120``, ``120-180``,
``180-240``, ``240+``; an offset on an edge counts in the inner ring), so any result can
be broken down by how far off centre it started.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Final

from avlogs.errors import ReplayError

if TYPE_CHECKING:
    from avlogs.io import Flight
    from avlogs.replay.index import Cell, ViewIndex

__all__ = [
    "BORDER_PX",
    "NEAR_SHARE",
    "RING_EDGES_PX",
    "ObjectViews",
    "StartSpec",
    "candidate_cells",
    "object_views",
    "parse_starts",
    "ring_label",
    "ring_labels",
]

#: ``near``: the object's mask area at a start cell, as a share of its area at the centre
#: cell, is at least this (besides touching no border pixel): it is not hidden.
NEAR_SHARE: Final = 0.5

#: Upper edges of the start rings, in image pixels of Chebyshev distance from the centre
#: cell; the last ring is open (``240+``).
RING_EDGES_PX: Final = (60.0, 120.0, 180.0, 240.0)

#: Offsets within this many pixels of a ring edge count as on it (cell shifts are
#: ``fx * spacing / Z``, a float that may miss 60.0 by rounding).
_EDGE_TOL_PX: Final = 0.5

_RING_RE: Final = re.compile(r"^ring:(\d+(?:\.\d+)?)-(\d+(?:\.\d+)?)$")


@dataclass(frozen=True, slots=True)
class StartSpec:
    """A parsed start distribution.

    Attributes:
        kind: ``uniform``, ``near`` or ``ring``.
        r_min_px: Ring only: the smallest Chebyshev offset from the centre cell (px).
        r_max_px: Ring only: the largest (px).
    """

    kind: str
    r_min_px: float = 0.0
    r_max_px: float = math.inf

    def __str__(self) -> str:
        if self.kind != "ring":
            return self.kind
        return f"ring:{self.r_min_px:g}-{self.r_max_px:g}"


def parse_starts(text: str) -> StartSpec:
    """Parse ``uniform``, ``near`` or ``ring:R1-R2`` (pixels, ``0 <= R1 <= R2``).

    Raises:
        ReplayError: Anything else, with the accepted forms.
    """
    if text in ("uniform", "near"):
        return StartSpec(text)
    m = _RING_RE.match(text) if isinstance(text, str) else None
    if m is None:
        raise ReplayError(
            f"--starts {text!r} is not a start distribution; use uniform, near or"
            " ring:R1-R2 (image pixels off the grid centre, e.g. ring:0-120)."
        )
    lo, hi = float(m.group(1)), float(m.group(2))
    if lo > hi:
        raise ReplayError(f"--starts {text!r}: the ring's inner radius {lo:g} exceeds {hi:g}.")
    return StartSpec("ring", lo, hi)


def ring_label(x_px: float, y_px: float) -> str:
    """The start ring of an image offset ``(x_px, y_px)`` from the centre cell."""
    d = max(abs(x_px), abs(y_px))
    lo = 0.0
    for edge in RING_EDGES_PX:
        if d <= edge + _EDGE_TOL_PX:
            return f"{lo:g}-{edge:g}"
        lo = edge
    return f"{lo:g}+"


def ring_labels() -> tuple[str, ...]:
    """Every ring label, innermost first."""
    lows = (0.0, *RING_EDGES_PX)
    inner = tuple(f"{a:g}-{b:g}" for a, b in zip(lows, RING_EDGES_PX, strict=False))
    return (*inner, f"{RING_EDGES_PX[-1]:g}+")


@dataclass(frozen=True, slots=True)
class ObjectViews:
    """What the simulator's ground truth says about the object at each recorded cell.

    Attributes:
        share: Cell → the object's mask area at the cell's first view, as a share of its
            area at the centre cell's (the ``start_share`` column; perspective can make
            it exceed 1 off centre).
        in_frame: Cell → whether the whole object is in frame there: its mask touches no
            pixel within :data:`BORDER_PX` of the frame's edge, and it keeps at least
            :data:`NEAR_SHARE` of its centre area (not hidden behind clutter).
    """

    share: dict[Cell, float]
    in_frame: dict[Cell, bool]


#: A mask pixel this close to the frame's edge means the object leaves the frame.
BORDER_PX: Final = 2


@lru_cache(maxsize=256)
def _mask_stats(path: str, size: int, mtime_ns: int) -> dict[int, tuple[float, bool]] | None:
    """Log time → (object pixels, whether they reach the frame's border) of every mask."""
    # Imported here: parsing --starts (the CLI) must not load OpenCV.
    import cv2
    import numpy as np

    from avlogs.io import open_flight, schema

    flight = open_flight(path)
    if flight.summary.topic(schema.TOPIC_GT_MASK) is None:
        return None
    stats: dict[int, tuple[float, bool]] = {}
    b = BORDER_PX
    for _topic, t_ns, msg in flight.iter_messages([schema.TOPIC_GT_MASK]):
        raw = np.frombuffer(bytes(msg.data), np.uint8)
        mask = cv2.imdecode(raw, cv2.IMREAD_GRAYSCALE)
        if mask is None:
            continue
        on = mask > 127
        edge = bool(on[:b].any() or on[-b:].any() or on[:, :b].any() or on[:, -b:].any())
        stats[int(t_ns)] = (float(np.count_nonzero(on)), edge)
    return stats


def object_views(flight: Flight, index: ViewIndex) -> ObjectViews | None:
    """The object's ground truth at every recorded cell; ``None`` when the grid has no
    ground-truth masks (an imported real flight), no centre view, or no object at the
    centre (then nothing is known about where the object is)."""
    path = Path(flight.path)
    st = path.stat()
    stats = _mask_stats(str(path.resolve()), st.st_size, st.st_mtime_ns)
    centre = index.views.get((0, 0))
    if not stats or not centre or stats.get(centre[0], (0.0, False))[0] <= 0:
        return None
    ref = stats[centre[0]][0]
    share, in_frame = {}, {}
    for c, ts in index.views.items():
        area, edge = stats.get(ts[0], (0.0, True))
        share[c] = area / ref
        in_frame[c] = not edge and area / ref >= NEAR_SHARE
    return ObjectViews(share, in_frame)


def candidate_cells(
    index: ViewIndex,
    spec: StartSpec,
    cell_px: tuple[float, float],
    truth: ObjectViews | None,
    cells: Iterable[Cell] | None = None,
) -> list[Cell]:
    """The recorded cells a start may be drawn from, in the index's order.

    Args:
        cell_px: Image shift between neighbouring cells along x and y (px).
        truth: :func:`object_views` of the grid (needed by ``near``).
        cells: Restrict to these cells (default: every recorded cell).

    Raises:
        ReplayError: ``near`` on a grid without ground truth of the object.
    """
    pool = list(index.cells if cells is None else cells)
    if spec.kind == "uniform":
        return pool
    if spec.kind == "near":
        if truth is None:
            raise ReplayError(
                f"--starts near needs the simulator's ground-truth object masks, with the"
                f" object at the centre cell; {index.flight_id} has none (an imported or"
                " maskless grid, or no centre view); pass --starts ring:0-120 (or another"
                " ring) to start near the grid centre."
            )
        return [c for c in pool if truth.in_frame.get(c, False)]
    px, py = cell_px
    lo, hi = spec.r_min_px, spec.r_max_px + _EDGE_TOL_PX
    # As the start rings: an offset on R1 (> 0) belongs to the ring inside it.
    return [
        c
        for c in pool
        if (lo <= 0 or max(abs(c[0] * px), abs(c[1] * py)) > lo + _EDGE_TOL_PX)
        and max(abs(c[0] * px), abs(c[1] * py)) <= hi
    ]
