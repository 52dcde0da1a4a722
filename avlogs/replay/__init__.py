"""Replay: view index, controllers, the step loop and the perception cache.

Starts a controller at a cell of a grid-scan flight's lattice and answers each commanded
move with the logged view where it lands (see DESIGN.md section 5). Not implemented yet:
this layer lands with the replay issue.
"""

from __future__ import annotations

__all__: list[str] = []
