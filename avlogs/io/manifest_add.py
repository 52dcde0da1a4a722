"""Append flight logs to a manifest: one hashed entry per file, checked against the file.

:func:`add_flights` reads each flight's own metadata (label, instance, split, kind,
source) and appends an entry for it to a manifest, creating the manifest if missing.
Flights the simulator did not make (``source: import`` or ``bebop``) carry no generator
seed or parameters. The schema is documented in ``docs/manifest.md``.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path, PurePosixPath

from avlogs.errors import AvlogsError, ConfigError
from avlogs.io.manifest import (
    UNKNOWN_LABEL,
    Manifest,
    ManifestEntry,
    _in_package,
    file_sha256,
    load_manifest,
    manifest_root,
    save_manifest,
)
from avlogs.types import FlightSource, Split

__all__ = ["AddReport", "add_flights"]


@dataclass(frozen=True, slots=True)
class AddReport:
    """What :func:`add_flights` did.

    Attributes:
        manifest: The manifest as saved, with the new entries at its end.
        path: The manifest file written.
        root: The data root the new entries' paths are relative to.
        added: The new entries, in the order the flights were given.
        created: Whether the manifest file was created (it did not exist).
        notes: Things worth knowing that did not stop the addition (one line each).
    """

    manifest: Manifest
    path: Path
    root: Path
    added: tuple[ManifestEntry, ...]
    created: bool
    notes: tuple[str, ...] = ()


def _check_name(value: str, what: str, where: Path) -> str:
    """Refuse a label, instance or id that is not safe as part of a file name."""
    if (
        not value
        or value in {".", ".."}
        or any(c in value for c in "/\\\0\n")
        or value != value.strip()
    ):
        raise ConfigError(
            f"The {what} {value!r} of {where} is not a plain name (no path separators, '..'"
            f" or surrounding spaces); pass --{what.split()[-1]} NAME."
        )
    return value


def _entry_from_flight(
    path: Path,
    root: Path,
    *,
    flight_id: str | None,
    label: str | None,
    instance: str | None,
    split: Split | None,
) -> tuple[ManifestEntry, list[str]]:
    """The entry of one flight file under ``root``, and notes about it."""
    from avlogs.io import schema as s
    from avlogs.io.reader import open_flight

    try:
        flight = open_flight(path)
    except AvlogsError as err:
        why = str(err).rstrip()
        raise ConfigError(
            f"{path} is not an avlogs flight log: {why}{'' if why.endswith('.') else '.'} To"
            " add a recording, convert it first with `avlogs import SRC --out FLIGHT.mcap"
            " --label L`."
        ) from err
    meta = flight.meta
    if meta is None:
        raise ConfigError(
            f"{path} is an MCAP file without the avlogs flight metadata, so it is not an avlogs"
            f" flight log; convert it with `avlogs import {path} --out FLIGHT.mcap --label L`,"
            " then add FLIGHT.mcap."
        )
    base, file = root.resolve(), path.resolve()
    if base not in file.parents:
        raise ConfigError(
            f"{path} lies outside the data root {base}; manifest paths are relative to it."
            " Pass --root DIR with a folder that holds the flight, or move the file under"
            f" {base}."
        )
    rel = file.relative_to(base).as_posix()
    fid = _check_name(flight_id if flight_id is not None else meta.flight_id, "flight id", path)
    own = meta.label.strip()
    unlabelled = own in ("", UNKNOWN_LABEL)
    notes: list[str] = []
    if label is None:
        if unlabelled:
            raise ConfigError(
                f"{path} records no label ({meta.label!r}); pass --label with the object it shows."
            )
        label = _check_name(meta.label, "label", path)
    elif not unlabelled and _check_name(label, "label", path) != meta.label:
        raise ConfigError(
            f"--label {label!r} disagrees with {path}, whose metadata says it shows a"
            f" {meta.label!r} (what `avlogs info` and `avlogs replay` read). Pass --label"
            f" {meta.label}, or re-import the recording with the right --label."
        )
    elif unlabelled:
        notes.append(
            f"{path} itself records label {meta.label!r}; the manifest lists it as"
            f" {_check_name(label, 'label', path)!r}. Training reads the manifest; `avlogs"
            f" replay` and `avlogs info` read the file, so re-import it with --label {label}"
            " to replay it."
        )
    if split is None:
        if meta.split is Split.NONE:
            raise ConfigError(
                f"{path} records no split; pass --split train, val or test (splits are by"
                " object instance)."
            )
        split = meta.split
    inst = _check_name(instance or meta.instance or fid, "instance", path)
    seed = None
    if meta.source is FlightSource.SIM:
        if meta.seed is None:
            raise ConfigError(
                f"{path} says it was simulated (source 'sim') but records no seed, and a"
                " simulated manifest entry needs one; write it with its seed"
                " (FlightMeta.seed) or with the source it has (import or bebop)."
            )
        seed = meta.seed
    image = flight.summary.topic(s.TOPIC_IMAGE)
    if image is None or image.count == 0:
        notes.append(
            f"{path} has no camera frames (no {s.TOPIC_IMAGE} messages): training and the"
            " replay will refuse it"
        )
    entry = ManifestEntry(
        flight_id=fid,
        path=rel,
        label=label,
        instance=inst,
        kind=meta.kind,
        split=split,
        seed=seed,
        frames=image.count if image is not None else 0,
        sha256=file_sha256(file),
        source=meta.source,
    )
    return entry, notes


def _relative_root(folder: Path, root: Path) -> str | None:
    """``root`` relative to ``folder`` as a manifest ``root`` value, or None when it is
    not inside it (the manifest's ``root`` then stays ``.`` and verbs need --root)."""
    base, target = folder.resolve(), root.resolve()
    if target == base:
        return "."
    if base in target.parents:
        return target.relative_to(base).as_posix()
    return None


def add_flights(
    manifest_path: str | os.PathLike[str],
    flights: Sequence[str | os.PathLike[str]],
    *,
    root: str | os.PathLike[str] | None = None,
    label: str | None = None,
    instance: str | None = None,
    split: Split | str | None = None,
    flight_id: str | None = None,
    name: str | None = None,
) -> AddReport:
    """Append hashed entries for flight files to a manifest, creating it if missing.

    Each entry's path is the file's path relative to the data root, and its id, kind,
    source and frame count come from the file (its ``avlogs.flight`` metadata and
    summary); its sha256 is computed here. The label is ``label``, else the file's own
    (refused when the file names another one, unless it records ``unknown``); a new
    label is appended to ``classes``. Every flight is checked before anything is
    written, and the manifest is replaced atomically.

    Args:
        manifest_path: The manifest YAML (created when it does not exist).
        flights: Flight logs (``.mcap``) under the data root.
        root: Data root; None for the manifest's own (its ``root`` beside it; a new
            manifest's folder). A new manifest records it relative to its folder when it
            lies inside it.
        label: Object class of the flights; None for each file's own.
        instance: Object instance of the flights; None for each file's own, else its id.
        split: Split of the flights; None for each file's own.
        flight_id: Id of the one flight given; None for the file's own.
        name: Dataset name of a new manifest (default: the file's name without suffix).

    Returns:
        What was added and where.

    Raises:
        ConfigError: The manifest cannot be read, is the embedded one, or has another
            name than ``name``; the data root lies inside the package; ``flight_id``
            with several flights; a file that is not an avlogs flight log, lies outside
            the data root, is already listed or repeats an id; a label that disagrees
            with the file's; no label or split where the file records none; a label,
            instance or id that is not a plain name.
    """
    mpath = Path(manifest_path)
    if _in_package(mpath):
        raise ConfigError(
            f"{mpath} is inside the avlogs package (the embedded manifest defines the demo"
            " dataset and is never edited); copy it elsewhere, or pass --manifest with a"
            " file of your own."
        )
    paths = [Path(f) for f in flights]
    if not paths:
        raise ConfigError("No flights to add; pass one or more FLIGHT.mcap files.")
    if flight_id is not None and len(paths) != 1:
        raise ConfigError(
            f"--id {flight_id!r} names one flight, but {len(paths)} were given; drop --id"
            " (each flight keeps its own id) or add the flights one at a time."
        )
    created = not mpath.exists()
    notes: list[str] = []
    if created:
        where = Path(root) if root is not None else mpath.parent
        rel = _relative_root(mpath.parent, where)
        if rel is None:
            notes.append(
                f"the data root {where} is not inside {mpath.parent}, so the new manifest's"
                f" root is '.': pass --root {where} to `avlogs data verify`, `train` and"
                " `replay`"
            )
        manifest = Manifest(
            entries=(), name=name or mpath.stem, seed=None, root=rel or ".", classes=()
        )
    else:
        manifest = load_manifest(mpath)
        if name is not None and name != manifest.name:
            raise ConfigError(
                f"Manifest {mpath} is named {manifest.name!r}; --name {name!r} only names a"
                " new manifest. Drop --name, or edit the file's 'name'."
            )
    data_root = manifest_root(mpath, manifest, None if root is None else Path(root))
    own_root = mpath.parent / manifest.root
    if not created and root is not None and own_root.resolve() != data_root.resolve():
        notes.append(
            f"--root {data_root} is not the manifest's own data root ({own_root}): pass the"
            " same --root to `avlogs data verify`, `train` and `replay`"
        )
    try:
        want_split = None if split is None else Split(split)
    except ValueError as err:
        raise ConfigError(
            f"Split {split!r}: {err}; splits are {[s.value for s in Split]}."
        ) from err
    ids = {e.flight_id: e for e in manifest.entries}
    listed = {PurePosixPath(e.path): e for e in manifest.entries}  # "./a" is "a"
    added: list[ManifestEntry] = []
    new_paths: set[str] = set()
    new_ids: dict[str, Path] = {}
    for p in paths:
        entry, about = _entry_from_flight(
            p, data_root, flight_id=flight_id, label=label, instance=instance, split=want_split
        )
        if PurePosixPath(entry.path) in listed:
            raise ConfigError(
                f"{p} is already in {mpath} as {listed[PurePosixPath(entry.path)].flight_id!r}"
                f" ({entry.path}); each file is listed once."
            )
        if entry.path in new_paths:
            raise ConfigError(f"{p} is given twice; each file is listed once.")
        if entry.flight_id in ids:
            raise ConfigError(
                f"Flight id {entry.flight_id!r} of {p} is already in {mpath} (for"
                f" {ids[entry.flight_id].path}); ids must be unique. Pass --id NEW_ID for"
                " this flight."
            )
        if entry.flight_id in new_ids:
            raise ConfigError(
                f"Flight id {entry.flight_id!r} of {p} is also the id of"
                f" {new_ids[entry.flight_id]}; ids must be unique. Add one of them on its own"
                " with --id NEW_ID."
            )
        new_paths.add(entry.path)
        new_ids[entry.flight_id] = p
        added.append(entry)
        notes.extend(about)
    classes = list(manifest.classes)
    for e in added:
        if e.label not in classes:
            classes.append(e.label)
    out = replace(manifest, entries=(*manifest.entries, *added), classes=tuple(classes))
    save_manifest(out, mpath)
    return AddReport(out, mpath, data_root, tuple(added), created, tuple(notes))
