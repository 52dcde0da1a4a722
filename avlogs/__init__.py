"""avlogs: flight logs, simulation, replay and evaluation for active visual recognition.

Flights (real Bebop recordings or simulated) are MCAP files of standard ROS 2 messages;
grid-scan flights are replayed counterfactually by controllers; the evaluator turns
episodes into confusion matrices for the offline, passive and active modes of the paper.
Layers (import direction, top to bottom): cli → report/viz → eval → replay → models →
perception/sim → io → types/executor/checks/errors (``docs/architecture.md``).
"""

from __future__ import annotations

from avlogs._version import __version__

__all__ = ["__version__"]
