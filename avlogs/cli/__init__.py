"""The ``avlogs`` command line: one module per verb.

Each verb module has ``add_parser(subparsers)`` (its flags, every one with a default
shown in ``--help``) and ``run(args) -> int`` (parse flags into a config, call one
function). :func:`avlogs.cli.main.main` dispatches and turns :class:`AvlogsError` into
one ``error:`` line and exit code 2.
"""

from __future__ import annotations

from avlogs.cli.main import EXIT_ERROR, main

__all__ = ["EXIT_ERROR", "main"]
