"""The replay's controller modes: a leaf module, so the command line lists them cheaply."""

from __future__ import annotations

from typing import Final, Literal

__all__ = ["MODES", "Mode"]

Mode = Literal["passive", "active", "random", "oracle"]
#: Every controller mode of ``avlogs replay --mode``, in the report's order.
MODES: Final = ("passive", "active", "random", "oracle")
