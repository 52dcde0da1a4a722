"""``avlogs report RESULTS... --out report/``: the report of replays and the offline eval."""

from __future__ import annotations

import argparse
from typing import Any

from avlogs.cli._common import add_verb
from avlogs.report import build_report


def add_parser(sub: Any) -> None:
    """Register the ``report`` verb."""
    p = add_verb(
        sub,
        "report",
        "write report.md / report.html with figures from replay results",
        "Build the report from replay results folders (written by `avlogs"
        " replay --out`) and the run's offline evaluation: accuracy with grid-resampled"
        " intervals next to the paper's numbers, confusion matrices, training curves,"
        " threshold sweep, moves, an example episode.",
    )
    p.add_argument("results", nargs="+", metavar="RESULTS", help="replay results folders")
    p.add_argument("--out", required=True, help="report folder")
    p.add_argument("--run", default=None, help="the training run (default: the results')")
    p.add_argument("--bootstrap", type=int, default=2000, help="bootstrap resamples")
    p.add_argument("--title", default="avlogs report", help="report title")


def run(args: argparse.Namespace) -> int:
    """Build the report; print where it is."""
    path = build_report(
        args.results, args.out, run_dir=args.run, n_boot=args.bootstrap, title=args.title
    )
    print(f"report: {path}")
    return 0
