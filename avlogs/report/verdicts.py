"""Sentences on the paired comparisons: does a mode beat another, by how much, with what
interval (grids resampled), or is no difference shown."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from avlogs.report.order import PAPER_AND_BOUNDS

__all__ = ["verdict", "verdict_lines"]


def _sentence(a: str, b: str, c: dict[str, float]) -> str:
    d, lo, hi = 100 * c["difference"], 100 * c["ci_low"], 100 * c["ci_high"]
    name_a, name_b = a.capitalize(), b
    if np.isnan(lo) or np.isnan(hi):
        return (
            f"{name_a} vs {name_b}: {d:+.1f} points on a single grid; one grid cannot show"
            " a difference (no interval)."
        )
    span = f"{d:+.1f} points (95% CI {lo:+.1f} to {hi:+.1f}, grids resampled)"
    if lo > 0:
        return f"{name_a} beats {name_b} by {span}."
    if hi < 0:
        return f"{name_a} is worse than {name_b}: {span}."
    return f"{name_a} vs {name_b}: {span}; the interval includes 0, so no difference is shown."


def verdict(comparisons: dict[str, dict[str, float]]) -> str:
    """One honest sentence on active vs passive, from the paired flight bootstrap."""
    c = comparisons.get("active - passive")
    if c is None:
        return "Active and passive were not both replayed."
    return _sentence("active", "passive", c)


def verdict_lines(comparisons: dict[str, dict[str, float]], modes: Sequence[str]) -> list[str]:
    """The verdict on active vs passive, then each mode beyond the built-ins against
    passive and active."""
    lines = [verdict(comparisons)]
    for mode in modes:
        if mode in PAPER_AND_BOUNDS:
            continue
        for other in ("passive", "active"):
            c = comparisons.get(f"{mode} - {other}")
            if c is not None:
                lines.append(_sentence(mode, other, c))
    return lines
