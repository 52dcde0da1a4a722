"""The view index: which logged frame shows the view from which lattice cell.

A grid-scan flight logs frames with camera poses; :func:`build_view_index` snaps each
pose onto the flight's :class:`~avlogs.types.GridSpec` lattice. Real odometry drifts, so
a pose is accepted when it lies within ``tolerance`` (a fraction of the spacing) of a
cell centre in the lattice plane and off the plane; others are reported as unmatched.
Cells with no frame are holes; cells with more frames than ``frames_per_cell`` are
reported as duplicates (all their frames are kept, in log-time order). The index is a
saved artefact (JSON beside the flight) keyed by the flight file's sha256.
"""

from __future__ import annotations

import contextlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from avlogs.errors import ReplayError
from avlogs.io import Flight
from avlogs.io import schema as s
from avlogs.io.atomic import write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.io.manifest import file_sha256
from avlogs.types import FlightKind, GridSpec

__all__ = [
    "INDEX_VERSION",
    "ViewIndex",
    "build_view_index",
    "index_path",
    "load_or_build_view_index",
]

INDEX_VERSION = 1

Cell = tuple[int, int]


@dataclass(frozen=True, slots=True)
class ViewIndex:
    """Lattice cell → logged frames (their log times), for one grid-scan flight.

    Attributes:
        flight_sha256: Checksum of the flight file the index was built from.
        flight_id: The flight's id.
        label: The object class of the flight (ground truth).
        grid: The lattice.
        views: Cell ``(ix, iy)`` → log times (ns) of its frames, in log-time order.
        unmatched: Log times of frames whose pose fits no cell (or has no pose).
        tolerance: Snap tolerance, as a fraction of the spacing.
    """

    flight_sha256: str
    flight_id: str
    label: str
    grid: GridSpec
    views: dict[Cell, tuple[int, ...]]
    unmatched: tuple[int, ...] = ()
    tolerance: float = 0.3
    instance: str = ""
    meta: dict[str, str] = field(default_factory=dict)

    @property
    def holes(self) -> tuple[Cell, ...]:
        """Cells of the lattice with no frame."""
        g = self.grid
        return tuple(
            (ix, iy)
            for iy in range(-g.half_y, g.half_y + 1)
            for ix in range(-g.half_x, g.half_x + 1)
            if (ix, iy) not in self.views
        )

    @property
    def duplicates(self) -> tuple[Cell, ...]:
        """Cells with more frames than the grid's ``frames_per_cell``."""
        n = self.grid.frames_per_cell
        return tuple(sorted(c for c, v in self.views.items() if len(v) > n))

    @property
    def cells(self) -> tuple[Cell, ...]:
        """Cells that have at least one frame, sorted (iy, then ix)."""
        return tuple(sorted(self.views, key=lambda c: (c[1], c[0])))

    def in_grid(self, cell: Cell) -> bool:
        """Whether ``cell`` lies inside the lattice bounds."""
        return abs(cell[0]) <= self.grid.half_x and abs(cell[1]) <= self.grid.half_y

    def to_json(self) -> str:
        """Serialise (the saved artefact; strict JSON)."""
        return dumps_strict(
            {
                "version": INDEX_VERSION,
                "flight_sha256": self.flight_sha256,
                "flight_id": self.flight_id,
                "label": self.label,
                "instance": self.instance,
                "grid": json.loads(self.grid.to_json()),
                "tolerance": self.tolerance,
                "views": [[ix, iy, list(ts)] for (ix, iy), ts in sorted(self.views.items())],
                "unmatched": list(self.unmatched),
            },
            sort_keys=True,
        )

    @classmethod
    def from_json(cls, text: str) -> ViewIndex:
        """Parse :meth:`to_json` output."""
        d: dict[str, Any] = json.loads(text)
        if d.get("version") != INDEX_VERSION:
            raise ReplayError(f"View index version {d.get('version')!r} is not {INDEX_VERSION}.")
        return cls(
            flight_sha256=d["flight_sha256"],
            flight_id=d["flight_id"],
            label=d["label"],
            instance=d.get("instance", ""),
            grid=GridSpec.from_json(json.dumps(d["grid"])),
            views={(int(ix), int(iy)): tuple(int(t) for t in ts) for ix, iy, ts in d["views"]},
            unmatched=tuple(int(t) for t in d["unmatched"]),
            tolerance=float(d["tolerance"]),
        )


def _grid_of(flight: Flight) -> GridSpec:
    meta = flight.meta
    if meta is None or meta.kind is not FlightKind.GRID_SCAN or meta.grid is None:
        kind = meta.kind.value if meta else "not an avlogs flight"
        raise ReplayError(
            f"{flight.path} is not a grid scan (kind: {kind}); replay needs a grid-scan"
            " flight (`avlogs simulate` writes them; `avlogs info` shows a flight's kind)."
        )
    return meta.grid


def build_view_index(
    flight: Flight, *, tolerance: float = 0.3, flight_sha256: str | None = None
) -> ViewIndex:
    """Snap every frame of a grid-scan flight onto its lattice.

    Args:
        flight: A grid-scan flight (its metadata holds the grid spec).
        tolerance: Largest distance from a cell centre, in units of the spacing, in the
            lattice plane (and off it, unless the grid's ``depth_tolerance_m`` is larger),
            for a frame to count as that cell's view.
        flight_sha256: The file's checksum if already known (else it is computed).

    Raises:
        ReplayError: Not a grid scan, a bad tolerance, or no frame fits any cell.
    """
    if not 0 < tolerance <= 0.5:
        raise ReplayError(
            f"Snap tolerance must be in (0, 0.5] of the spacing, got {tolerance}; 0.5 snaps"
            " every pose in the plane to its nearest cell."
        )
    grid = _grid_of(flight)  # raises ReplayError for a flight without metadata
    assert flight.meta is not None  # internal: checked by _grid_of; narrows the type only
    image = flight.summary.topic(s.TOPIC_IMAGE)
    if image is None or image.count == 0:
        raise ReplayError(
            f"Grid scan {flight.meta.flight_id!r} ({flight.path}) has no camera frames (no"
            f" messages on {s.TOPIC_IMAGE}); a replay answers moves with logged views. Replay"
            " a grid scan with frames."
        )
    o = np.asarray(grid.origin_m)
    u = np.asarray(grid.u_axis) / np.linalg.norm(grid.u_axis)
    v = np.asarray(grid.v_axis) / np.linalg.norm(grid.v_axis)
    n = np.cross(u, v)
    views: dict[Cell, list[int]] = {}
    unmatched: list[int] = []
    for frame in flight.iter_frames(decode=False):
        if frame.pose is None:
            unmatched.append(frame.log_time_ns)
            continue
        d = (np.asarray(frame.pose.position_m) - o) / grid.spacing_m
        a, b, off = float(d @ u), float(d @ v), float(d @ n)
        ix, iy = round(a), round(b)
        depth_ok = abs(off) <= max(tolerance, grid.depth_tolerance_m / grid.spacing_m)
        fits = abs(a - ix) <= tolerance and abs(b - iy) <= tolerance and depth_ok
        if fits and abs(ix) <= grid.half_x and abs(iy) <= grid.half_y:
            views.setdefault((ix, iy), []).append(frame.log_time_ns)
        else:
            unmatched.append(frame.log_time_ns)
    if not views:
        raise ReplayError(
            f"No frame of {flight.path} fits its grid ({len(unmatched)} frames unmatched at"
            f" tolerance {tolerance}); the grid spec does not match the poses, or the flight"
            " has no poses. Check with `avlogs info`."
        )
    return ViewIndex(
        flight_sha256=flight_sha256 or file_sha256(flight.path),
        flight_id=flight.meta.flight_id,
        label=flight.meta.label,
        instance=flight.meta.instance,
        grid=grid,
        views={c: tuple(ts) for c, ts in views.items()},
        unmatched=tuple(unmatched),
        tolerance=tolerance,
    )


def index_path(flight_path: Path) -> Path:
    """Where the view index of a flight is saved: beside it."""
    return flight_path.with_name(flight_path.name + ".viewindex.json")


#: sha256 of the flight files hashed in this process, keyed by what identifies a file's
#: content (a replay opens each grid once per mode and threshold: a 4,717-cell grid's
#: 320 MB cost 250 ms a time to hash again).
_SHA_MEMO: dict[tuple[str, int, int, int, int], str] = {}


def _flight_sha256(path: Path) -> str:
    st = path.stat()
    key = (str(path.resolve()), st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns)
    sha = _SHA_MEMO.get(key)
    if sha is None:
        sha = _SHA_MEMO[key] = file_sha256(path)
    return sha


def load_or_build_view_index(
    flight: Flight, *, tolerance: float = 0.3, flight_sha256: str | None = None
) -> ViewIndex:
    """Reload the saved index when the flight's checksum and tolerance match; else build
    it and save it (atomically) beside the flight. A read-only folder skips the save."""
    sha = flight_sha256 or _flight_sha256(flight.path)
    path = index_path(flight.path)
    if path.exists():
        try:
            idx = ViewIndex.from_json(path.read_text())
            if idx.flight_sha256 == sha and idx.tolerance == tolerance:
                return idx
        except (ValueError, KeyError, TypeError, ReplayError):
            pass  # stale or damaged: rebuilt below
    idx = build_view_index(flight, tolerance=tolerance, flight_sha256=sha)
    with contextlib.suppress(OSError):  # a read-only folder: keep the index in memory
        write_atomic(path, idx.to_json())
    return idx
