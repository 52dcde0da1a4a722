"""Entry point of ``avlogs`` and ``python -m avlogs``."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Final

from avlogs._version import __version__
from avlogs.errors import AvlogsError

__all__ = ["EXIT_ERROR", "VERBS", "build_parser", "entry", "main", "run_verb"]

#: Exit status for bad input (any :class:`AvlogsError`).
EXIT_ERROR: Final = 2

#: Verb → module under ``avlogs.cli`` implementing it.
VERBS: Final[dict[str, str]] = {
    "info": "info",
    "simulate": "simulate",
    "data": "data",
    "train": "train",
    "eval": "eval",
    "recover": "recover",
    "import": "import_",
    "grid": "grid",
    "replay": "replay",
    "report": "report",
    "pipeline": "pipeline",
    "view": "view",
}


def _verb_module(name: str) -> ModuleType:
    return importlib.import_module(f"avlogs.cli.{VERBS[name]}")


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors as one ``error:`` line and exit code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_ERROR, f"error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    """Build the parser with every verb's sub-parser."""
    parser = _Parser(
        prog="avlogs",
        description="Flight logs, simulation, replay and evaluation for active visual"
        " object recognition with a UAV.",
    )
    parser.add_argument("--version", action="version", version=f"avlogs {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", parser_class=_Parser)
    for name in VERBS:
        _verb_module(name).add_parser(sub)
    return parser


def run_verb(argv: Sequence[str]) -> None:
    """Run one verb in-process, as ``avlogs ARGV`` would (for the pipeline).

    Errors propagate as exceptions (an :class:`AvlogsError` for bad input); a non-zero
    status from the verb raises :class:`AvlogsError` naming the command.
    """
    args = build_parser().parse_args(list(argv))
    status = int(_verb_module(args.verb).run(args))
    if status != 0:
        raise AvlogsError(f"`avlogs {' '.join(argv)}` exited with status {status}.")


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``avlogs`` with ``argv``; return the exit status."""
    parser = build_parser()
    args = parser.parse_args(list(argv) if argv is not None else None)
    if args.verb is None:
        parser.print_help()
        return 0
    try:
        return int(_verb_module(args.verb).run(args))
    except AvlogsError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("error: interrupted; rerun the same command to resume.", file=sys.stderr)
        return 130


def entry() -> None:
    """Console-script entry point."""
    sys.exit(main())
