"""Image steps to lattice cells: the one rounding rule of the replay."""

from __future__ import annotations

import math
from typing import Final

__all__ = ["cells_of_move"]


def _round_away(x: float) -> int:
    return int(math.copysign(math.floor(abs(x) + 0.5), x))


#: A lattice move in cells is snapped to this many decimals before rounding, so that
#: float noise in the cell shift (60.00000000000001 px against 60.0) cannot decide it.
_SNAP_DECIMALS: Final = 9


def cells_of_move(steps: int, step_px: float, cell_px: float) -> int:
    """Whole cells a move of ``steps`` image steps spans: ``steps * step_px / cell_px``,
    snapped to 1e-9 cells, then rounded half away from zero (3 steps of 10 px on 60-px
    cells is half a cell: one cell, in the move's direction)."""
    return _round_away(round(steps * step_px / cell_px, _SNAP_DECIMALS))
