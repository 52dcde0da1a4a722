"""``python -m avlogs``: the same as the ``avlogs`` console script."""

from __future__ import annotations

from avlogs.cli.main import entry

if __name__ == "__main__":
    entry()
