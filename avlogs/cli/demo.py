"""``avlogs demo``: what ``make demo`` runs (the full pipeline, once it exists)."""

from __future__ import annotations

import argparse
from typing import Any


def add_parser(sub: Any) -> None:
    """Register the ``demo`` verb."""
    p = sub.add_parser(
        "demo",
        help="run the demo pipeline on the embedded default data",
        description="Run the demo pipeline (simulate → train → replay → report).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("--out", default="runs/demo", help="output folder")


def run(args: argparse.Namespace) -> int:
    """Run the demo."""
    print(
        "avlogs demo: not yet — the pipeline (simulate → train → replay → report) lands with"
        " the simulator, training, replay and report issues. Try `avlogs info FLIGHT.mcap`."
    )
    return 0
