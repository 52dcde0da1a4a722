"""Image steps to lattice cells: the one rounding rule of the replay (and the one snap
that both engines use).

A cell shift is ``fx * spacing / Z`` px, a float a few ulps off its true value
(60.00000000000001 px for 60), so a move's length in cells, or one step's share of a
cell, can miss an exact value (a half, a whole) by about 1e-16 of itself. Both engines
snap it to :data:`SNAP_DECIMALS` decimals of a cell first: 1e-12 cells absorbs that noise
for any move that can stay on a lattice (it would take a quotient of ~1,000 cells for
the noise to reach 5e-13), and is fine enough that the closed loop, which multiplies a
step's snapped share by the steps it flies, stays within 1e-9 cells of the commanded
pose after 1,000 steps (its places are told apart at 1e-6 cells).
"""

from __future__ import annotations

import math
from typing import Final

__all__ = ["SNAP_DECIMALS", "cells_of_move", "snap_cells"]

#: Lattice quantities in cells are snapped to this many decimals (1e-12 cells).
SNAP_DECIMALS: Final = 12


def _round_away(x: float) -> int:
    return int(math.copysign(math.floor(abs(x) + 0.5), x))


def snap_cells(cells: float) -> float:
    """A length in lattice cells snapped to 1e-12 cells (:data:`SNAP_DECIMALS`), so that
    float noise in the cell shift cannot decide a rounding or move a flown place."""
    return round(cells, SNAP_DECIMALS)


def cells_of_move(steps: int, step_px: float, cell_px: float) -> int:
    """Whole cells a move of ``steps`` image steps spans: ``steps * step_px / cell_px``,
    snapped to 1e-12 cells, then rounded half away from zero (3 steps of 10 px on 60-px
    cells is half a cell: one cell, in the move's direction)."""
    return _round_away(snap_cells(steps * step_px / cell_px))
