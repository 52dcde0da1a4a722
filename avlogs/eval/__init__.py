"""Evaluation: metrics as pure functions over results tables.

Confusion matrices, accuracy, per-class precision/recall and confidence intervals for
the offline, passive and active modes. Not implemented yet: lands with the evaluation
issue.
"""

from __future__ import annotations

__all__: list[str] = []
