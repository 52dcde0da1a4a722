"""What every verb's parser shares: how a verb is registered."""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_verb", "flags"]


def add_verb(sub: Any, name: str, summary: str, description: str) -> argparse.ArgumentParser:
    """Register verb ``name`` (one line for ``avlogs --help``, a paragraph for its own)."""
    parser: argparse.ArgumentParser = sub.add_parser(
        name,
        help=summary,
        description=description,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    return parser


def flags(args: argparse.Namespace, names: str) -> dict[str, Any]:
    """The parsed values of the space-separated flag ``names`` (argparse dests), as
    keyword arguments for the library call a verb makes; ``progress`` is ``not quiet``."""
    out = {name: getattr(args, name) for name in names.split()}
    if hasattr(args, "quiet"):
        out["progress"] = not args.quiet
    return out
