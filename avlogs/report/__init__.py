"""Reports: HTML/Markdown pages and PNG figures from results tables.

Not implemented yet: lands with the evaluation and report issue.
"""

from __future__ import annotations

__all__: list[str] = []
