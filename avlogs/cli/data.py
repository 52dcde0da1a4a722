"""``avlogs data``: check a dataset against its manifest; contact sheets of grid scans."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from avlogs.cli._common import add_verb
from avlogs.errors import ConfigError


def add_parser(sub: Any) -> None:
    """Register the ``data`` verb and its ``verify`` and ``sheet`` actions."""
    p = add_verb(
        sub,
        "data",
        "verify a dataset against its manifest, or draw a grid-scan contact sheet",
        "Dataset tools: `verify` checks files, checksums, labels and ids against a"
        " manifest; `sheet` draws a contact sheet PNG of a grid-scan flight.",
    )
    actions = p.add_subparsers(dest="action", metavar="ACTION", parser_class=type(p))
    v = actions.add_parser(
        "verify",
        help="check a dataset against its manifest",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    v.add_argument("--manifest", default="data/manifest.yaml", help="manifest YAML")
    v.add_argument(
        "--root",
        default=None,
        help="data root (default: the manifest's `root`, relative to its folder)",
    )
    v.add_argument("--json", action="store_true", help="print problems as JSON")
    s = actions.add_parser(
        "sheet",
        help="contact sheet PNG of a grid-scan flight",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    s.add_argument("flight", help="grid-scan .mcap")
    s.add_argument("--out", default="docs/grid_sheet.png", help="PNG to write")
    s.add_argument("--columns", type=int, default=12, help="most cells across")
    s.add_argument("--tile-width", type=int, default=150, help="tile width (px)")


def run(args: argparse.Namespace) -> int:
    """Run the chosen action; ``verify`` exits 1 when it finds problems."""
    if args.action == "verify":
        return _verify(args)
    if args.action == "sheet":
        from avlogs.sim import make_grid_sheet

        if args.columns < 1 or args.tile_width < 16:
            raise ConfigError("--columns must be >= 1 and --tile-width >= 16.")
        out = make_grid_sheet(
            args.flight, args.out, columns=args.columns, tile_width_px=args.tile_width
        )
        print(f"wrote {out}")
        return 0
    raise ConfigError("`avlogs data` needs an action: verify or sheet (see --help).")


def _verify(args: argparse.Namespace) -> int:
    import json

    from avlogs.io.manifest import load_manifest, manifest_root, verify_manifest

    mpath = Path(args.manifest)
    manifest = load_manifest(mpath)
    root = manifest_root(mpath, manifest, args.root)
    problems = verify_manifest(manifest, root)
    if args.json:
        print(
            json.dumps(
                [{"id": p.flight_id, "kind": p.kind, "message": p.message} for p in problems],
                indent=2,
            )
        )
    else:
        for p in problems:
            print(f"{p.kind}: {p.message}", file=sys.stderr)
        status = "OK" if not problems else f"{len(problems)} problem(s)"
        print(
            f"{mpath}: {len(manifest.entries)} flights, {manifest.frame_count} frames under "
            f"{root}: {status}"
        )
    return 1 if problems else 0
