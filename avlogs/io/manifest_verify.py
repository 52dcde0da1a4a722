"""Check a dataset against its manifest: files, checksums, labels and ids.

A file whose sha256 is not the manifest's is still the manifest's flight when the data
root's ``data_check.json`` records it as regenerated within tolerance of its fingerprint
with that very sha256 (the dataset contract, :mod:`avlogs.io.contract`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from avlogs.io.contract import accepted_sha, load_data_check, recorded_verdicts
from avlogs.io.manifest import Manifest, file_sha256, resolve_entry_path
from avlogs.types import FlightSource

__all__ = ["Problem", "verify_manifest"]


@dataclass(frozen=True, slots=True)
class Problem:
    """One finding of :func:`verify_manifest`.

    Attributes:
        flight_id: The entry concerned.
        kind: ``missing``, ``checksum`` (neither the manifest's sha256 nor one accepted
            within tolerance in ``data_check.json``), ``unknown-label``,
            ``duplicate-id`` or ``unhashed``.
        message: What is wrong and what to do.
    """

    flight_id: str
    kind: str
    message: str


def verify_manifest(
    manifest: Manifest,
    root: str | os.PathLike[str],
    manifest_path: str | os.PathLike[str] | None = None,
) -> list[Problem]:
    """Check every entry against the files under ``root``.

    Args:
        manifest: The manifest.
        root: Data root the entry paths are relative to.
        manifest_path: Where the manifest was read from, for the command a problem
            suggests (a placeholder when not given).

    Returns:
        Problems found, in entry order (empty when all is well).

    Raises:
        ConfigError: An entry's path resolves outside ``root``.
    """
    base = Path(root)
    accepted = recorded_verdicts(load_data_check(base))
    problems: list[Problem] = []
    seen: set[str] = set()
    known = set(manifest.classes)
    for e in manifest.entries:
        if e.flight_id in seen:
            problems.append(
                Problem(
                    e.flight_id, "duplicate-id", f"{e.flight_id}: duplicate id; ids must be unique."
                )
            )
        seen.add(e.flight_id)
        if e.label not in known:
            problems.append(
                Problem(
                    e.flight_id,
                    "unknown-label",
                    f"{e.flight_id}: unknown label {e.label!r}; expected one of {sorted(known)}.",
                )
            )
        file = resolve_entry_path(base, e)
        if not file.is_file():
            if e.source is FlightSource.SIM:
                todo = (
                    f"run `avlogs simulate --manifest {manifest_path or 'MANIFEST.yaml'}"
                    f" --out {base}` to generate it."
                )
            else:
                todo = (
                    f"it was not simulated (source {e.source.value!r}), so it cannot be"
                    " regenerated: restore the file, or pass the --root that holds it."
                )
            problems.append(
                Problem(e.flight_id, "missing", f"{e.flight_id}: file {file} is missing; {todo}")
            )
            continue
        if e.sha256 is None:
            problems.append(
                Problem(
                    e.flight_id,
                    "unhashed",
                    f"{e.flight_id}: the manifest has no sha256 for {file}.",
                )
            )
            continue
        actual = file_sha256(file)
        if actual != e.sha256 and actual != accepted_sha(accepted, e.flight_id, e.sha256):
            problems.append(
                Problem(
                    e.flight_id,
                    "checksum",
                    f"{e.flight_id}: sha256 of {file} is {actual[:16]}…, the "
                    f"manifest says {e.sha256[:16]}…; regenerate or delete it.",
                )
            )
    return problems
