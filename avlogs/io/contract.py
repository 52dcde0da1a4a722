"""The dataset contract: which of a manifest's flights regenerated identical, which within
tolerance, and the files that record it.

- ``NAME.fingerprints.npz`` beside ``NAME.yaml``: every flight's
  :class:`~avlogs.io.fingerprint.FlightFingerprint`, as seven arrays (no pickle): ``ids``
  and ``exact`` (strings, ids sorted), ``frame_counts`` and ``mask_counts`` (per flight),
  and ``frames``, ``colour``, ``masks``: the flights' rows one after the other, in the
  order of ``ids``.
- ``ROOT/data_check.json`` in a data root: the contract that held for each flight
  generated there (``identical`` or ``within_tolerance`` with its ``max_abs_diff``), the
  sha256 of the file as regenerated and the manifest's sha256. A flight regenerated
  within tolerance is accepted again on a rerun (resume, ``avlogs data verify``) only
  while its file still has that sha256 (:func:`accepted_sha`).
"""

from __future__ import annotations

import json
import os
import zipfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np

from avlogs.errors import ConfigError
from avlogs.io.atomic import atomic_path, write_atomic
from avlogs.io.fingerprint import GRID, FlightFingerprint, fingerprint_flight
from avlogs.io.manifest import Manifest, file_sha256, resolve_entry_path

__all__ = [
    "CHECK_FILE",
    "CONTRACT",
    "Verdict",
    "accepted_sha",
    "fingerprint_manifest",
    "fingerprints_path",
    "load_data_check",
    "load_fingerprints",
    "recorded_verdicts",
    "save_data_check",
    "save_fingerprints",
]

#: The file in a data root that records the contract each flight met.
CHECK_FILE: Final = "data_check.json"

#: The contract, as the report and the README state it.
CONTRACT: Final = "byte-identical, else within tolerance of the manifest's per-frame fingerprints"

Result = Literal["identical", "within_tolerance"]


@dataclass(frozen=True, slots=True)
class Verdict:
    """The contract one regenerated flight met.

    Attributes:
        flight_id: The flight.
        result: ``identical`` (same sha256) or ``within_tolerance``.
        sha256: Of the file as regenerated here.
        manifest_sha256: What the manifest says.
        max_abs_diff: Largest grey block |Δ| (0 when identical).
    """

    flight_id: str
    result: Result
    sha256: str
    manifest_sha256: str
    max_abs_diff: float


def fingerprints_path(manifest_path: str | os.PathLike[str]) -> Path:
    """``NAME.fingerprints.npz`` beside the manifest ``NAME.yaml``."""
    p = Path(manifest_path)
    return p.with_name(f"{p.stem}.fingerprints.npz")


def save_fingerprints(
    prints: Mapping[str, FlightFingerprint], path: str | os.PathLike[str]
) -> Path:
    """Write ``prints`` (flight id → fingerprint) to ``path`` atomically, ids sorted."""
    ids = sorted(prints)
    fps = [prints[i] for i in ids]

    def rows(name: str, shape: tuple[int, ...]) -> np.ndarray[Any, Any]:
        parts = [getattr(fp, name) for fp in fps]
        return np.concatenate(parts) if parts else np.zeros((0, *shape), np.uint8)

    arrays: dict[str, np.ndarray[Any, Any]] = {
        "ids": np.array(ids, dtype=str),
        "exact": np.array([fp.exact for fp in fps], dtype=str),
        "frame_counts": np.array([len(fp.frames) for fp in fps], dtype=np.int64),
        "mask_counts": np.array([len(fp.masks) for fp in fps], dtype=np.int64),
        "frames": rows("frames", GRID),
        "colour": rows("colour", (3,)),
        "masks": rows("masks", GRID),
    }
    out = Path(path)
    with atomic_path(out, suffix=".npz") as tmp:
        np.savez_compressed(tmp, allow_pickle=False, **arrays)
    return out


def load_fingerprints(path: str | os.PathLike[str]) -> dict[str, FlightFingerprint]:
    """Read a fingerprints file ({} when there is none).

    Raises:
        ConfigError: The file is not a fingerprints file.
    """
    p = Path(path)
    if not p.is_file():
        return {}
    todo = "delete it and make it again with `avlogs data fingerprint --manifest MANIFEST`."
    try:
        with np.load(p, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
        ids = [str(i) for i in arrays["ids"]]
        exact = [str(e) for e in arrays["exact"]]
        counts = arrays["frame_counts"].astype(np.int64), arrays["mask_counts"].astype(np.int64)
        frames, colour, masks = (arrays[k].astype(np.uint8) for k in ("frames", "colour", "masks"))
    except (OSError, ValueError, KeyError, AttributeError, zipfile.BadZipFile, EOFError) as err:
        raise ConfigError(f"{p} is not a fingerprints file ({err}); {todo}") from err
    n = len(ids)
    sizes_ok = len(exact) == len(counts[0]) == len(counts[1]) == n
    rows_ok = int(counts[0].sum()) == len(frames) == len(colour)
    if not (sizes_ok and rows_ok and int(counts[1].sum()) == len(masks)):
        raise ConfigError(f"{p}: its arrays do not add up (a damaged file); {todo}")
    f_at = np.concatenate([[0], np.cumsum(counts[0])])
    m_at = np.concatenate([[0], np.cumsum(counts[1])])
    return {
        fid: FlightFingerprint(
            exact=exact[k],
            frames=frames[f_at[k] : f_at[k + 1]],
            colour=colour[f_at[k] : f_at[k + 1]],
            masks=masks[m_at[k] : m_at[k + 1]],
        )
        for k, fid in enumerate(ids)
    }


def load_data_check(root: str | os.PathLike[str]) -> dict[str, Any]:
    """The data root's ``data_check.json`` (an empty record when absent or unreadable)."""
    p = Path(root) / CHECK_FILE
    try:
        data = json.loads(p.read_text())
    except (OSError, ValueError):
        return {"contract": CONTRACT, "entries": {}}
    if not isinstance(data, dict) or not isinstance(data.get("entries"), dict):
        return {"contract": CONTRACT, "entries": {}}
    return data


def accepted_sha(
    verdicts: Mapping[str, Verdict], flight_id: str, manifest_sha256: str | None
) -> str | None:
    """The sha256 a flight's file was accepted with against ``manifest_sha256``, if any,
    from the verdicts :func:`recorded_verdicts` read."""
    verdict = verdicts.get(flight_id)
    if verdict is None or manifest_sha256 is None or verdict.manifest_sha256 != manifest_sha256:
        return None
    return verdict.sha256


def save_data_check(root: str | os.PathLike[str], verdicts: Mapping[str, Verdict]) -> Path:
    """Write ``ROOT/data_check.json`` (atomically): the contract, the counts, the largest
    |Δ| and one record per flight, ids sorted."""
    entries = {
        fid: {
            "result": v.result,
            "sha256": v.sha256,
            "manifest_sha256": v.manifest_sha256,
            "max_abs_diff": v.max_abs_diff,
        }
        for fid, v in sorted(verdicts.items())
    }
    results = [v.result for v in verdicts.values()]
    record = {
        "contract": CONTRACT,
        "flights": len(entries),
        "identical": results.count("identical"),
        "within_tolerance": results.count("within_tolerance"),
        "max_abs_diff": max((v.max_abs_diff for v in verdicts.values()), default=None),
        "entries": entries,
    }
    return write_atomic(Path(root) / CHECK_FILE, json.dumps(record, indent=1) + "\n")


def recorded_verdicts(check: Mapping[str, Any]) -> dict[str, Verdict]:
    """The verdicts a ``data_check.json`` record holds (malformed entries left out)."""
    out: dict[str, Verdict] = {}
    for fid, rec in check.get("entries", {}).items():
        try:
            result = rec["result"]
            if result not in ("identical", "within_tolerance"):
                continue
            out[fid] = Verdict(
                fid,
                result,
                str(rec["sha256"]),
                str(rec["manifest_sha256"]),
                float(rec["max_abs_diff"]),
            )
        except (KeyError, TypeError, ValueError):
            continue
    return out


def fingerprint_manifest(
    manifest: Manifest,
    root: str | os.PathLike[str],
    on_flight: Callable[[str], None] | None = None,
) -> dict[str, FlightFingerprint]:
    """Fingerprint every flight of ``manifest`` with a sha256, from its file under ``root``.

    Raises:
        ConfigError: A file is missing or is not the one its manifest entry names (other
            sha256): a fingerprint must describe the manifest's own bytes.
    """
    base = Path(root)
    out: dict[str, FlightFingerprint] = {}
    for e in manifest.entries:
        if e.sha256 is None:
            continue
        file = resolve_entry_path(base, e)
        if not file.is_file():
            raise ConfigError(
                f"{e.flight_id}: {file} is missing; generate the flights first (`avlogs"
                f" simulate --manifest MANIFEST --out {base}`) or pass the --root that holds"
                " them."
            )
        have = file_sha256(file)
        if have != e.sha256:
            raise ConfigError(
                f"{e.flight_id}: {file} has sha256 {have[:16]}…, the manifest says"
                f" {e.sha256[:16]}…; fingerprint only the manifest's own files (regenerate"
                " them where they are byte-identical)."
            )
        out[e.flight_id] = fingerprint_flight(file)
        if on_flight is not None:
            on_flight(e.flight_id)
    return out
