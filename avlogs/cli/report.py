"""``avlogs report RESULTS... --out report/``: the report of replays and the offline eval."""

from __future__ import annotations

import argparse
import json
from typing import Any

from avlogs.cli._common import add_verb, in_dir, integer, out_dir

#: Fewer resamples give no usable 95% interval; more only cost time.
BOOTSTRAP_RANGE = (100, 100_000)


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
    p.add_argument(
        "results", nargs="+", type=in_dir, metavar="RESULTS", help="replay results folders"
    )
    p.add_argument("--out", type=out_dir, required=True, metavar="DIR", help="report folder")
    p.add_argument(
        "--run", type=in_dir, default=None, help="the training run folder (default: the results')"
    )
    low, high = BOOTSTRAP_RANGE
    p.add_argument(
        "--bootstrap",
        type=integer(low, high),
        default=2000,
        help=f"bootstrap resamples of the grids ({low}-{high})",
    )
    p.add_argument("--title", default="avlogs report", help="report title")
    p.add_argument("--json", action="store_true", help="print where the report is as JSON")


def run(args: argparse.Namespace) -> int:
    """Build the report; print where it is."""
    from avlogs.report import build_report

    path = build_report(
        args.results, args.out, run_dir=args.run, n_boot=args.bootstrap, title=args.title
    )
    print(json.dumps({"report": str(path)}) if args.json else f"report: {path}")
    return 0
