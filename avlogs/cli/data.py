"""``avlogs data``: add flights to a manifest, check a dataset against its manifest, and
draw contact sheets of grid scans."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from avlogs.cli._common import (
    add_action,
    add_verb,
    in_dir,
    in_path,
    integer,
    name,
    out_file,
)
from avlogs.errors import ConfigError
from avlogs.io.manifest import embedded_manifest


def add_parser(sub: Any) -> None:
    """Register the ``data`` verb: ``add``, ``verify``, ``fingerprint`` and ``sheet``."""
    p = add_verb(
        sub,
        "data",
        "add flights to a manifest, verify a dataset against it, or draw a contact sheet",
        "Dataset tools: `add` appends hashed entries for flight logs (imported or any) to a"
        " manifest, creating it if missing; `verify` checks files, checksums, labels and ids"
        " against a manifest; `fingerprint` records each flight's content so that a flight"
        " regenerated on another CPU is checked within tolerance; `sheet` draws a contact"
        " sheet PNG of a grid-scan flight. The manifest schema: docs/manifest.md.",
    )
    actions = p.add_subparsers(dest="action", metavar="ACTION", parser_class=type(p))
    _add_add(actions)
    v = add_action(actions, "verify", "check a dataset against its manifest")
    v.add_argument("--manifest", default=str(embedded_manifest()), help="manifest YAML")
    v.add_argument(
        "--root",
        default=None,
        help="data root (default: the manifest's `root`, relative to its folder)",
    )
    v.add_argument("--json", action="store_true", help="print problems as JSON")
    f = add_action(
        actions,
        "fingerprint",
        "write MANIFEST.fingerprints.npz: each flight's content, checked on regeneration",
    )
    f.add_argument(
        "--manifest", type=in_path, required=True, metavar="FILE.yaml", help="manifest YAML"
    )
    f.add_argument(
        "--root",
        type=in_dir,
        default=None,
        metavar="DIR",
        help="data root holding the manifest's own files (default: the manifest's `root`)",
    )
    f.add_argument("--quiet", action="store_true", help="no progress")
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


def _add_add(actions: Any) -> None:
    a = add_action(actions, "add", "append flight logs to a manifest (created if missing)")
    a.add_argument(
        "flights",
        nargs="+",
        type=in_path,
        metavar="FLIGHT",
        help="flight logs (.mcap, e.g. from `avlogs import`) under the data root",
    )
    a.add_argument(
        "--manifest",
        type=out_file,
        required=True,
        metavar="FILE.yaml",
        help="manifest YAML file to append to (created if missing; replaced atomically)",
    )
    a.add_argument(
        "--root",
        type=in_dir,
        default=None,
        metavar="DIR",
        help="data root the entry paths are relative to (default: the manifest's `root`,"
        " relative to its folder; for a new manifest, its folder)",
    )
    a.add_argument(
        "--label",
        type=name,
        default=None,
        help="object class of the flights (default: each file's own label; required when"
        " it is 'unknown'; refused when the file names another)",
    )
    a.add_argument(
        "--instance",
        type=name,
        default=None,
        help="object instance of the flights; splits are by instance (default: each file's"
        " own instance, else its flight id)",
    )
    a.add_argument(
        "--split",
        choices=["train", "val", "test"],
        default=None,
        help="dataset split of the flights (default: each file's own; required when it has none)",
    )
    a.add_argument(
        "--id",
        dest="flight_id",
        type=name,
        default=None,
        help="flight id, for a single FLIGHT (default: the file's own flight id)",
    )
    a.add_argument(
        "--name",
        type=name,
        default=None,
        help="dataset name of a new manifest (default: the manifest file's name without .yaml)",
    )
    a.add_argument("--json", action="store_true", help="print the added entries as JSON")


def run(args: argparse.Namespace) -> int:
    """Run the chosen action; ``verify`` exits 1 when it finds problems."""
    if args.action == "add":
        return _add(args)
    if args.action == "verify":
        return _verify(args)
    if args.action == "fingerprint":
        return _fingerprint(args)
    if args.action == "sheet":
        from avlogs.sim import make_grid_sheet

        target = args.out or Path(Path(args.flight).stem + ".sheet.png")
        out = make_grid_sheet(
            args.flight, target, columns=args.columns, tile_width_px=args.tile_width
        )
        print(json.dumps({"out": str(out)}) if args.json else f"wrote {out}")
        return 0
    raise ConfigError(
        "`avlogs data` needs an action: add, verify, fingerprint or sheet (see --help)."
    )


def _add(args: argparse.Namespace) -> int:
    from avlogs.io.jsonutil import dumps_strict
    from avlogs.io.manifest_add import add_flights

    report = add_flights(
        args.manifest,
        args.flights,
        root=args.root,
        label=args.label,
        instance=args.instance,
        split=args.split,
        flight_id=args.flight_id,
        name=args.name,
    )
    for note in report.notes:
        print(f"note: {note}", file=sys.stderr)
    if args.json:
        print(
            dumps_strict(
                {
                    "manifest": str(report.path),
                    "root": str(report.root),
                    "created": report.created,
                    "added": [e.to_dict() for e in report.added],
                },
                indent=2,
            )
        )
        return 0
    for e in report.added:
        print(
            f"added {e.flight_id}: {e.kind.value} of a {e.label} ({e.instance}, {e.split.value},"
            f" {e.frames} frames) at {e.path}"
        )
    m = report.manifest
    print(
        f"{'created' if report.created else 'updated'} {report.path}: {len(m.entries)} flights,"
        f" {m.frame_count} frames, classes {', '.join(m.classes)}; data root {report.root}"
    )
    return 0


def _fingerprint(args: argparse.Namespace) -> int:
    from avlogs.io.contract import fingerprint_manifest, fingerprints_path, save_fingerprints
    from avlogs.io.manifest import load_manifest, manifest_root

    mpath = Path(args.manifest)
    manifest = load_manifest(mpath)
    root = manifest_root(mpath, manifest, args.root)
    count = [0]

    def tick(fid: str) -> None:
        count[0] += 1
        if not args.quiet:
            print(f"\r{count[0]}/{len(manifest.entries)} {fid:<40}", end="", file=sys.stderr)

    prints = fingerprint_manifest(manifest, root, tick)
    if not args.quiet:
        print(file=sys.stderr)
    out = save_fingerprints(prints, fingerprints_path(mpath))
    frames = sum(len(p.frames) for p in prints.values())
    print(f"wrote {out}: {len(prints)} flights, {frames} frames")
    return 0


def _verify(args: argparse.Namespace) -> int:
    from avlogs.io.manifest import load_manifest, manifest_root
    from avlogs.io.manifest_verify import verify_manifest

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
