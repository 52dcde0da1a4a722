"""Where the report's numbers come from: every results folder's recorded config, the
environment its training run and its replays ran in, and the dataset's regeneration check.

An environment is what :func:`avlogs.io.environment.describe_environment` wrote into a
run's ``config.json`` (key ``environment``); the report keeps the part that shapes
results (CPU model, the count of CPU flags and its SIMD ones, Mesa, Python, platform,
the packages' versions, the code-path variables set) and says where the training runs'
and the replays' differ. Results of an earlier release recorded none: ``None``, shown as
*not recorded*. The regeneration check is ``data_check.json`` in the training run's data
root, written by the pipeline when it regenerated the embedded flights; without it the
report says nothing about it.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Final

from avlogs._version import __version__
from avlogs.errors import AvlogsError
from avlogs.io.contract import CHECK_FILE, load_data_check
from avlogs.report.order import order_starts
from avlogs.report.sources import Source

__all__ = [
    "SIMD_FLAGS",
    "build_provenance",
    "environment_differences",
    "environment_record",
    "load_data_checks",
]

#: CPU flags worth naming, of those the SIMD code paths of Mesa's llvmpipe, numpy,
#: OpenCV and torch pick from (x86-64, then Arm); the others are counted only.
SIMD_FLAGS: Final = (
    "sse4_1",
    "sse4_2",
    "avx",
    "avx2",
    "fma",
    "f16c",
    "avx512f",
    "avx512bw",
    "avx512vl",
    "asimd",
    "sve",
)


def environment_record(env: Any) -> dict[str, Any] | None:
    """Return the part of a recorded environment the report shows, or None without one.

    Args:
        env: A ``config.json``'s ``environment`` (anything: a missing or malformed one
            gives None).

    Returns:
        ``cpu_model``, ``cpu_flags`` (their number), ``simd`` (those of
        :data:`SIMD_FLAGS` present), ``mesa``, ``python``, ``platform``, ``packages``
        (distribution → version or None) and ``variables`` (name → value, those set).
    """
    if not isinstance(env, dict):
        return None
    flags = env.get("cpu_flags")
    present = {str(f) for f in flags} if isinstance(flags, list) else set()
    packages, variables = env.get("packages"), env.get("variables")
    return {
        "cpu_model": env.get("cpu_model"),
        "cpu_flags": len(present) if isinstance(flags, list) else None,
        "simd": [f for f in SIMD_FLAGS if f in present],
        "mesa": env.get("mesa"),
        "python": env.get("python"),
        "platform": env.get("platform"),
        "packages": {str(k): v for k, v in packages.items()} if isinstance(packages, dict) else {},
        "variables": (
            {str(k): str(v) for k, v in variables.items()} if isinstance(variables, dict) else {}
        ),
    }


def _environment_groups(sources: list[Source]) -> list[dict[str, Any]]:
    """The distinct environments, each with the training runs and results folders that
    ran in it (None: those that recorded none), training runs' first."""
    groups: dict[str, dict[str, Any]] = {}

    def add(role: str, where: Path, env: dict[str, Any] | None) -> None:
        group = groups.setdefault(
            _key(env), {"environment": env, "training_runs": [], "results": []}
        )
        if str(where) not in group[role]:
            group[role].append(str(where))

    for s in sources:
        add("training_runs", s.run, environment_record(s.run_config.get("environment")))
    for s in sources:
        add("results", s.folder, environment_record(s.config.get("environment")))
    return list(groups.values())


def _key(value: Any) -> str:
    return json.dumps(value, sort_keys=True, default=str)


def _flat(record: dict[str, Any]) -> dict[str, Any]:
    """A record's fields, a package's version as ``packages.NAME``."""
    out = {k: v for k, v in record.items() if k != "packages"}
    return out | {f"packages.{k}": v for k, v in record["packages"].items()}


def environment_differences(groups: Sequence[dict[str, Any]]) -> list[str] | None:
    """Return the fields in which the recorded environments of the training runs and the
    replays differ ([] where all agree), or None where either side recorded none."""
    trained = [g["environment"] for g in groups if g["training_runs"] and g["environment"]]
    replayed = [g["environment"] for g in groups if g["results"] and g["environment"]]
    if not trained or not replayed:
        return None
    flats = [_flat(r) for r in trained + replayed]
    keys = dict.fromkeys(k for f in flats for k in f)
    return [k for k in keys if len({_key(f.get(k)) for f in flats}) > 1]


def _data_root(run_config: dict[str, Any]) -> Path | None:
    """The training run's data root: its ``data.root``, else its manifest's root."""
    data = run_config.get("data")
    if not isinstance(data, dict):
        return None
    if isinstance(data.get("root"), str) and data["root"]:
        return Path(data["root"])
    if not (isinstance(data.get("manifest"), str) and data["manifest"]):
        return None
    from avlogs.io import load_manifest, manifest_root

    try:
        path = Path(data["manifest"])
        return manifest_root(path, load_manifest(path))
    except (AvlogsError, OSError, ValueError):  # no manifest to read (or the embedded one)
        return None


def _data_check(root: Path) -> dict[str, Any] | None:
    data = load_data_check(root)  # without the counts where absent or unreadable
    try:
        mad = data.get("max_abs_diff")
        return {
            "contract": str(data["contract"]),
            "flights": int(data["flights"]),
            "identical": int(data["identical"]),
            "within_tolerance": int(data["within_tolerance"]),
            "max_abs_diff": None if mad is None else float(mad),
            "file": str(root / CHECK_FILE),
        }
    except (KeyError, TypeError, ValueError):  # not the check's keys: nothing to say
        return None


def load_data_checks(sources: list[Source]) -> list[dict[str, Any]]:
    """Return the regeneration checks (:data:`avlogs.io.contract.CHECK_FILE`) found in the
    data roots of the sources' training runs, once each (none: an empty list)."""
    found: dict[Path, dict[str, Any]] = {}
    for s in sources:
        root = _data_root(s.run_config)
        if root is None or root in found:
            continue
        check = _data_check(root)
        if check is not None:
            found[root] = check
    return list(found.values())


def build_provenance(
    sources: list[Source], command: Sequence[str] | None, created: str
) -> dict[str, Any]:
    """Where the report's numbers come from: every results folder's recorded config, the
    environments of the training runs and the replays, and the data roots' checks."""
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
    groups = _environment_groups(sources)
    return {
        "avlogs_version": __version__,
        "created": created,
        "command": None if command is None else [str(c) for c in command],
        "train_seeds": sorted({s for f in folders for s in f["train_seeds"]}),
        "variants": sorted({v for f in folders for v in f["variants"]}),
        "starts": order_starts(st for f in folders for st in f["starts"]),
        "manifests": [{"manifest": m, "manifest_sha256": h} for m, h in sorted(manifests, key=str)],
        "environments": groups,
        "environment_differences": environment_differences(groups),
        "data_checks": load_data_checks(sources),
        "results": folders,
    }
