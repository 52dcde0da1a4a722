"""What every verb's parser shares: how a verb is registered."""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_verb"]


def add_verb(sub: Any, name: str, summary: str, description: str) -> argparse.ArgumentParser:
    """Register verb ``name`` (one line for ``avlogs --help``, a paragraph for its own)."""
    parser: argparse.ArgumentParser = sub.add_parser(
        name,
        help=summary,
        description=description,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    return parser
