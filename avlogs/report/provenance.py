"""Where the report's numbers come from: every results folder's recorded config (when and
how it was made, by which avlogs, from which training run, manifest, seeds, variants and
start distributions)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from avlogs._version import __version__
from avlogs.report.order import order_starts
from avlogs.report.sources import Source

__all__ = ["build_provenance"]


def build_provenance(
    sources: list[Source], command: Sequence[str] | None, created: str
) -> dict[str, Any]:
    """Where the report's numbers come from: every results folder's recorded config."""
    folders: list[dict[str, Any]] = []
    for s in sources:
        data = s.run_config.get("data", {}) if isinstance(s.run_config.get("data"), dict) else {}
        folders.append(
            {
                "folder": str(s.folder),
                "engine": ", ".join(sorted({str(e) for e in s.table["engine"]})),
                "avlogs_version": s.config.get("avlogs_version"),
                "created": s.config.get("created"),
                "command": s.config.get("command"),
                "run": str(s.run),
                "manifest": s.config.get("manifest") or data.get("manifest"),
                "manifest_sha256": s.config.get("manifest_sha256"),
                "train_seeds": sorted({int(v) for v in s.table["train_seed"] if int(v) >= 0}),
                "variants": sorted({str(v) for v in s.table["variant"]}),
                "starts": order_starts(s.table["starts"]),
            }
        )
    manifests = {(f["manifest"], f["manifest_sha256"]) for f in folders if f["manifest"]}
    return {
        "avlogs_version": __version__,
        "created": created,
        "command": None if command is None else [str(c) for c in command],
        "train_seeds": sorted({s for f in folders for s in f["train_seeds"]}),
        "variants": sorted({v for f in folders for v in f["variants"]}),
        "starts": order_starts(st for f in folders for st in f["starts"]),
        "manifests": [{"manifest": m, "manifest_sha256": h} for m, h in sorted(manifests, key=str)],
        "results": folders,
    }
