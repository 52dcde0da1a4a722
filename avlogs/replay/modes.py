"""The replay's controller modes: a leaf module, so the command line lists them cheaply.

A controller of one's own (``avlogs replay --controller SPEC``) is reported under its
``name``, which must differ from every built-in mode here (``docs/controllers.md``).
"""

from __future__ import annotations

from typing import Final, Literal

__all__ = ["MODES", "Mode"]

Mode = Literal["passive", "active", "random", "oracle", "active-plus"]
#: Every built-in controller mode of ``avlogs replay --mode``, in the report's order: the
#: paper's modes and baselines (``active`` is the paper's law), then ``active-plus``,
#: beyond the paper (stopping rules).
MODES: Final = ("passive", "active", "random", "oracle", "active-plus")
