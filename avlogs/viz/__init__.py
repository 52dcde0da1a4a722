"""Visualisation: rerun recordings of flights and replayed episodes.

rerun is imported lazily here, with an install hint when missing. Not implemented yet:
lands with the viewer issue.
"""

from __future__ import annotations

__all__: list[str] = []
