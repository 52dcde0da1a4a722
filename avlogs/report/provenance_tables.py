"""Format the provenance for the page: the line at the top, and the tables at the end of
what made the report, of each results folder and of the environments they ran in."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from avlogs.report.cells import Table, command_text

__all__ = ["provenance_tables"]


def provenance_tables(summary: Mapping[str, Any]) -> tuple[str, Table | None, Table | None]:
    """The line at the top, the table of what made the report, and of each folder."""
    prov = summary.get("provenance")
    if not prov:
        return "", None, None
    seeds = ", ".join(str(s) for s in prov["train_seeds"]) or "not recorded"
    manifests = (
        "; ".join(
            f"{m['manifest']} (sha256 {m['manifest_sha256'] or 'not recorded'})"
            for m in prov["manifests"]
        )
        or "not recorded"
    )
    starts = ", ".join(prov["starts"])
    variants = ", ".join(v or "(unnamed)" for v in prov["variants"])
    line = (
        f"avlogs {prov['avlogs_version']}, report made {prov['created']}; training"
        f" seeds {seeds}; training-data variants {variants}; start distributions {starts};"
        f" manifest {manifests}."
    )
    about = Table(
        ("item", "value"),
        (
            ("avlogs version", str(prov["avlogs_version"])),
            ("report made", str(prov["created"])),
            ("report command", command_text(prov["command"])),
            ("training seeds", seeds),
            ("training-data variants", variants),
            ("start distributions", starts),
            ("manifest", manifests),
        ),
    )
    folders = Table(
        ("results", "engine", "starts", "seeds", "variant", "made", "avlogs", "command"),
        tuple(
            (
                str(f["folder"]),
                str(f["engine"]),
                ", ".join(f["starts"]),
                ", ".join(str(s) for s in f["train_seeds"]) or "–",
                ", ".join(v or "(unnamed)" for v in f["variants"]),
                str(f["created"] or "–"),
                str(f["avlogs_version"] or "–"),
                command_text(f["command"]),
            )
            for f in prov["results"]
        ),
    )
    return line, about, folders
