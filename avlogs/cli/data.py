"""``avlogs data``: check a dataset against its manifest; contact sheets of grid scans."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from avlogs.cli._common import add_action, add_verb, in_path, integer, out_file
from avlogs.errors import ConfigError
from avlogs.io.manifest import embedded_manifest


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
    v = add_action(actions, "verify", "check a dataset against its manifest")
    v.add_argument("--manifest", default=str(embedded_manifest()), help="manifest YAML")
    v.add_argument(
        "--root",
        default=None,
        help="data root (default: the manifest's `root`, relative to its folder)",
    )
    v.add_argument("--json", action="store_true", help="print problems as JSON")
    s = add_action(actions, "sheet", "contact sheet PNG of a grid-scan flight")
    s.add_argument("flight", type=in_path, metavar="FLIGHT", help="grid-scan flight (.mcap)")
    s.add_argument(
        "--out",
        type=out_file,
        default=None,
        metavar="FILE.png",
        help="PNG file to write (default: FLIGHT's name with .sheet.png, in this folder)",
    )
    s.add_argument("--columns", type=integer(1, 200), default=12, help="most cells across")
    s.add_argument(
        "--tile-width", type=integer(16, 1024), default=150, help="tile width (16-1024 px)"
    )
    s.add_argument("--json", action="store_true", help="print what was written as JSON")


def run(args: argparse.Namespace) -> int:
    """Run the chosen action; ``verify`` exits 1 when it finds problems."""
    if args.action == "verify":
        return _verify(args)
    if args.action == "sheet":
        from avlogs.sim import make_grid_sheet

        target = args.out or Path(Path(args.flight).stem + ".sheet.png")
        out = make_grid_sheet(
            args.flight, target, columns=args.columns, tile_width_px=args.tile_width
        )
        print(json.dumps({"out": str(out)}) if args.json else f"wrote {out}")
        return 0
    raise ConfigError("`avlogs data` needs an action: verify or sheet (see --help).")


def _verify(args: argparse.Namespace) -> int:
    from avlogs.io.manifest import load_manifest, manifest_root, verify_manifest

    mpath = Path(args.manifest)
    manifest = load_manifest(mpath)
    root = manifest_root(mpath, manifest, args.root)
    problems = verify_manifest(manifest, root, mpath)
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
