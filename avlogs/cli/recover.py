"""``avlogs recover BROKEN.mcap --out FIXED.mcap``: salvage a truncated or damaged log."""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from typing import TYPE_CHECKING, Any

from avlogs.cli._common import add_verb, in_path, out_file

if TYPE_CHECKING:
    from avlogs.io.recover import RecoverReport


def add_parser(sub: Any) -> None:
    """Register the ``recover`` verb."""
    p = add_verb(
        sub,
        "recover",
        "salvage the complete chunks of a truncated or damaged MCAP log",
        "Salvage every message of every complete, intact chunk of a truncated"
        " or damaged MCAP file (e.g. a flight.mcap.partial left by a crash) and rewrite a"
        " valid, indexed file. Reports messages kept per topic and where the damage starts.",
    )
    p.add_argument(
        "source", type=in_path, metavar="BROKEN", help="the damaged .mcap (or .mcap.partial)"
    )
    p.add_argument(
        "--out", type=out_file, required=True, metavar="FIXED", help="file to write (.mcap)"
    )
    p.add_argument("--no-crc", action="store_true", help="keep chunks whose CRC fails")
    p.add_argument("--json", action="store_true", help="print the report as JSON")


def _text(r: RecoverReport) -> str:
    lines = [f"recovered {r.message_count} messages from {r.source} into {r.out}"]
    if r.damage_offset is None:
        lines.append("  damage:   none found (the file was complete); rewritten as is")
    else:
        pct = 100 * r.damage_offset / max(1, r.size_bytes)
        lines.append(
            f"  damage:   starts at byte {r.damage_offset} of {r.size_bytes} ({pct:.1f}%):"
            f" {r.damage}"
        )
    lines.append(f"  chunks:   {r.chunks_kept} kept, {r.chunks_dropped} dropped")
    if r.metadata:
        lines.append(f"  metadata: {', '.join(r.metadata)}")
    width = max(len(t) for t in r.messages)
    for topic, n in r.messages.items():
        lines.append(f"    {topic:<{width}}  {n:>7}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Recover and print the report."""
    from avlogs.io.recover import recover

    report = recover(args.source, args.out, validate_crcs=not args.no_crc)
    if args.json:
        d = asdict(report)
        d["source"], d["out"] = str(report.source), str(report.out)
        print(json.dumps(d, sort_keys=True))
    else:
        print(_text(report))
    return 0
