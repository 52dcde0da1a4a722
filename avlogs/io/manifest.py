"""The dataset manifest: one entry per flight, loaded, checked, saved atomically.

``avlogs/data/manifest.yaml`` (:func:`embedded_manifest`) is the committed table of
contents of the embedded dataset, shipped inside the package: for every flight its id,
path (relative to the data root), label, instance, kind, split, generator parameters and
seed, frame count and the sha256 of the file it produces. Its flights are never stored
beside it: a data root inside the package folder is refused (:func:`manifest_root`), so
nothing is written into an installed package.

Entries of simulated flights (``source: sim``, the default) carry the generator ``seed``
and ``params`` that regenerate them; flights the simulator did not make (``source:
import`` or ``bebop``, appended by :func:`add_flights`) carry neither. The class key is
``label``; ``object``, its old name, is still read.
Structural problems (bad YAML, missing keys, a path that leaves the data root) raise
:class:`~avlogs.errors.ConfigError` on load; content problems (missing files, checksum
mismatches, unknown labels, duplicate ids) are listed by :func:`verify_manifest`. The
schema is documented in ``docs/manifest.md``.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path, PurePosixPath
from typing import Any, Final

import yaml

from avlogs.errors import AvlogsError, ConfigError
from avlogs.io.atomic import write_atomic
from avlogs.types import DEFAULT_CLASSES, FlightKind, FlightSource, Split

__all__ = [
    "MANIFEST_FORMAT",
    "UNKNOWN_LABEL",
    "AddReport",
    "Manifest",
    "ManifestEntry",
    "Problem",
    "add_flights",
    "embedded_manifest",
    "file_sha256",
    "load_manifest",
    "manifest_root",
    "resolve_entry_path",
    "save_manifest",
    "verify_manifest",
]

#: Value of the manifest's ``format`` key.
MANIFEST_FORMAT: Final = "avlogs-manifest/1"

#: The label ``avlogs import`` records when it is not told one.
UNKNOWN_LABEL: Final = "unknown"

#: Keys every flight entry must have (``seed`` too unless its ``source`` is not ``sim``),
#: and those it may have.
_REQUIRED_KEYS: Final = ("id", "path", "label", "kind", "split")
_OPTIONAL_KEYS: Final = ("instance", "source", "seed", "params", "frames", "sha256")
#: The old name of ``label``, still read.
_LABEL_ALIAS: Final = "object"


@dataclass(frozen=True, slots=True)
class ManifestEntry:
    """One flight of a dataset.

    Attributes:
        flight_id: Unique id of the flight (its metadata ``flight_id``).
        path: POSIX path of the file relative to the data root (no ``..``, not absolute).
        label: Object class.
        instance: Instance name (``label-NN``); splits are by instance.
        kind: Flight kind.
        split: Dataset split (by instance).
        seed: Generator seed of a simulated flight; None for a flight the simulator did
            not make (required when ``source`` is ``sim``).
        params: Generator parameters (plain YAML data); empty for flights not simulated.
        frames: Number of camera frames.
        sha256: Hex sha256 of the file, or None when not generated yet.
        source: Where the flight came from (its metadata ``source``).

    Raises:
        ConfigError: The path leaves the data root, or a simulated entry has no seed.
    """

    flight_id: str
    path: str
    label: str
    instance: str
    kind: FlightKind
    split: Split
    seed: int | None = None
    params: dict[str, Any] = field(default_factory=dict)
    frames: int = 0
    sha256: str | None = None
    source: FlightSource = FlightSource.SIM

    def __post_init__(self) -> None:
        _check_relative(self.path, self.flight_id)
        if self.source is FlightSource.SIM and self.seed is None:
            raise ConfigError(
                f"Flight {self.flight_id!r} is simulated (source 'sim') but has no seed; a"
                " simulated flight needs its generator seed. For a flight the simulator did"
                " not make, set its source ('import' or 'bebop')."
            )

    @property
    def simulated(self) -> bool:
        """Whether the manifest can regenerate this flight (``source: sim``, with params)."""
        return self.source is FlightSource.SIM and self.seed is not None and bool(self.params)

    def to_dict(self) -> dict[str, Any]:
        """Return the YAML mapping of this entry (``source`` only when not ``sim``;
        ``seed`` and ``params`` always for simulated flights, else only when set)."""
        sim = self.source is FlightSource.SIM
        out: dict[str, Any] = {
            "id": self.flight_id,
            "path": self.path,
            "label": self.label,
            "instance": self.instance,
            "kind": self.kind.value,
        }
        if not sim:
            out["source"] = self.source.value
        out["split"] = self.split.value
        if sim or self.seed is not None:
            out["seed"] = self.seed
        if sim or self.params:
            out["params"] = self.params
        out["frames"] = self.frames
        out["sha256"] = self.sha256
        return out


@dataclass(frozen=True, slots=True)
class Manifest:
    """A dataset: its entries plus how it was made.

    Attributes:
        entries: Flights, in generation order.
        name: Dataset name (the preset, or a user name).
        seed: Dataset seed the entries' seeds were derived from (presets); None when
            the dataset was not generated from one.
        root: Data root relative to the manifest's folder (``"."``: beside it).
        classes: Labels of the dataset, in class-index order.
    """

    entries: tuple[ManifestEntry, ...]
    name: str = ""
    seed: int | None = None
    root: str = "."
    classes: tuple[str, ...] = DEFAULT_CLASSES

    def __post_init__(self) -> None:
        if self.root != ".":
            _check_relative(self.root, "<root>", allow_dot=True)

    def entry(self, flight_id: str) -> ManifestEntry:
        """Return the entry with id ``flight_id``.

        Raises:
            ConfigError: No such entry.
        """
        for e in self.entries:
            if e.flight_id == flight_id:
                return e
        raise ConfigError(f"No flight {flight_id!r} in manifest {self.name!r}.")

    @property
    def frame_count(self) -> int:
        """Total camera frames of all entries."""
        return sum(e.frames for e in self.entries)

    def to_dict(self) -> dict[str, Any]:
        """Return the YAML mapping of the manifest (``seed`` only when set)."""
        out: dict[str, Any] = {"format": MANIFEST_FORMAT, "name": self.name}
        if self.seed is not None:
            out["seed"] = self.seed
        out["root"] = self.root
        out["classes"] = list(self.classes)
        out["flights"] = [e.to_dict() for e in self.entries]
        return out


@dataclass(frozen=True, slots=True)
class Problem:
    """One finding of :func:`verify_manifest`.

    Attributes:
        flight_id: The entry concerned.
        kind: ``missing``, ``checksum``, ``unknown-label``, ``duplicate-id`` or ``unhashed``.
        message: What is wrong and what to do.
    """

    flight_id: str
    kind: str
    message: str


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


def file_sha256(path: str | os.PathLike[str]) -> str:
    """Return the hex sha256 of a file."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _check_relative(path: str, flight_id: str, allow_dot: bool = False) -> None:
    p = PurePosixPath(path)
    if (
        not path
        or "\\" in path
        or p.is_absolute()
        or ".." in p.parts
        or (not allow_dot and path in (".", ""))
    ):
        raise ConfigError(
            f"Manifest path {path!r} of {flight_id!r} escapes the data root; paths must be "
            "relative, with '/' separators and no '..' (e.g. 'grid/mug-06.mcap')."
        )


def resolve_entry_path(root: Path, entry: ManifestEntry) -> Path:
    """Return the file of ``entry`` under ``root``, refusing any escape (also via symlinks).

    Raises:
        ConfigError: The resolved path lies outside ``root``.
    """
    base = root.resolve()
    target = (base / entry.path).resolve()
    if target != base and base not in target.parents:
        raise ConfigError(
            f"Manifest path {entry.path!r} of {entry.flight_id!r} resolves to {target}, "
            f"outside the data root {base}."
        )
    return target


def embedded_manifest() -> Path:
    """Return the file of the embedded dataset's manifest, shipped inside the package.

    Its flights are not stored beside it: regenerate them into a folder of your own
    (``avlogs simulate --manifest PATH --out DIR``) and pass that folder as the data root.
    """
    return Path(str(resources.files("avlogs") / "data" / "manifest.yaml"))


def _package_dir() -> Path:
    return Path(str(resources.files("avlogs"))).resolve()


def _in_package(path: Path) -> bool:
    package, resolved = _package_dir(), path.resolve()
    return resolved == package or package in resolved.parents


def manifest_root(manifest_path: Path, manifest: Manifest, root: str | Path | None = None) -> Path:
    """Return the data root: ``root`` if given, else the manifest's ``root`` beside it.

    Raises:
        ConfigError: The data root would lie inside the avlogs package folder (the
            embedded manifest without an explicit ``root``): flights are never kept there.
    """
    base = Path(root) if root is not None else manifest_path.parent / manifest.root
    if _in_package(base):
        raise ConfigError(
            f"The data root {base.resolve()} of manifest {manifest_path} lies inside the avlogs"
            " package; flights are never kept there. Name a folder of your own: --out DIR"
            " for `avlogs simulate`, --root DIR for the other verbs (e.g. runs/demo/data"
            " after `avlogs pipeline --preset demo --out runs/demo`)."
        )
    return base


def _missing_keys(d: dict[str, Any]) -> list[str]:
    """Required keys ``d`` lacks (``object`` stands in for ``label``; ``seed`` counts
    only for simulated flights, and a null seed is no seed)."""
    missing = [k for k in _REQUIRED_KEYS if k not in d and not (k == "label" and _LABEL_ALIAS in d)]
    if d.get("seed") is None and d.get("source", FlightSource.SIM.value) == FlightSource.SIM:
        missing.append("seed")
    return missing


def _entry(d: Any, i: int, source: Path) -> ManifestEntry:
    if not isinstance(d, dict):
        raise ConfigError(f"{source}: flight #{i + 1} is a {type(d).__name__}, expected a mapping.")
    where = f"flight {str(d['id'])!r}" if "id" in d else f"flight #{i + 1}"
    missing = _missing_keys(d)
    if missing:
        keys = ", ".join(repr(k) for k in missing)
        raise ConfigError(
            f"{source}: {where} has no {keys} key{'s' if len(missing) > 1 else ''}; every"
            f" flight needs {', '.join(_REQUIRED_KEYS)}, and seed unless its source is not"
            f" sim (optional: {', '.join(_OPTIONAL_KEYS)}; '{_LABEL_ALIAS}' is read as"
            " 'label')."
        )
    if "label" in d and _LABEL_ALIAS in d and str(d["label"]) != str(d[_LABEL_ALIAS]):
        raise ConfigError(
            f"{source}: {where} has label {d['label']!r} and {_LABEL_ALIAS} "
            f"{d[_LABEL_ALIAS]!r}; '{_LABEL_ALIAS}' is the old name of 'label', so they must"
            " agree. Keep only 'label'."
        )
    try:
        kind = FlightKind(d["kind"])
        split = Split(d["split"])
        origin = FlightSource(d.get("source", FlightSource.SIM.value))
    except ValueError as err:
        raise ConfigError(
            f"{source}: {where}: {err}; kinds {[k.value for k in FlightKind]}, "
            f"splits {[s.value for s in Split]}, sources {[s.value for s in FlightSource]}."
        ) from err
    params = d.get("params") or {}
    if not isinstance(params, dict):
        raise ConfigError(f"{source}: {where}: params must be a mapping, got {params!r}.")
    sha = d.get("sha256")
    seed = d.get("seed")
    try:
        return ManifestEntry(
            flight_id=str(d["id"]),
            path=str(d["path"]),
            label=str(d["label"] if "label" in d else d[_LABEL_ALIAS]),
            instance=str(d.get("instance", "")),
            kind=kind,
            split=split,
            seed=None if seed is None else int(seed),
            params=params,
            frames=int(d.get("frames", 0)),
            sha256=None if sha is None else str(sha),
            source=origin,
        )
    except (TypeError, ValueError) as err:
        if isinstance(err, ConfigError):
            raise
        raise ConfigError(f"{source}: {where}: bad value ({err}).") from err


def load_manifest(path: str | os.PathLike[str]) -> Manifest:
    """Load and structurally check a manifest file.

    Raises:
        ConfigError: Missing file, bad YAML, wrong format, missing keys, ``label`` and
            ``object`` that disagree, or a path that would leave the data root.
    """
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigError(f"Cannot read manifest {source}: {err.strerror}.") from err
    except UnicodeDecodeError as err:
        raise ConfigError(
            f"Manifest {source} is not UTF-8 text (byte {err.start}); expected a YAML file."
        ) from err
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise ConfigError(f"Manifest {source} is not valid YAML: {err}".replace("\n", " ")) from err
    if not isinstance(data, dict):
        raise ConfigError(f"Manifest {source} must be a YAML mapping with a 'flights' list.")
    fmt = data.get("format")
    if fmt != MANIFEST_FORMAT:
        raise ConfigError(f"Manifest {source} has format {fmt!r}; expected {MANIFEST_FORMAT!r}.")
    flights = data.get("flights")
    if not isinstance(flights, list):
        raise ConfigError(
            f"Manifest {source} needs a 'flights' list, got {type(flights).__name__}."
        )
    entries = tuple(_entry(d, i, source) for i, d in enumerate(flights))
    classes = data.get("classes") or list(DEFAULT_CLASSES)
    seed = data.get("seed")
    try:
        return Manifest(
            entries=entries,
            name=str(data.get("name", "")),
            seed=None if seed is None else int(seed),
            root=str(data.get("root", ".")),
            classes=tuple(str(c) for c in classes),
        )
    except (TypeError, ValueError) as err:
        if isinstance(err, ConfigError):
            raise
        raise ConfigError(
            f"Manifest {source} has a malformed 'seed', 'root' or 'classes' ({err}); see"
            f" {embedded_manifest()} for the layout."
        ) from err


class _Dumper(yaml.SafeDumper):
    """Block mappings always (one key a line, also for an entry without ``params``);
    lists of scalars stay on one line (``default_flow_style=None``)."""


def _block_mapping(dumper: yaml.SafeDumper, data: dict[Any, Any]) -> yaml.MappingNode:
    return dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=False)


_Dumper.add_representer(dict, _block_mapping)


def save_manifest(manifest: Manifest, path: str | os.PathLike[str]) -> Path:
    """Write ``manifest`` as YAML atomically (temporary file, then ``os.replace``)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.dump(
        manifest.to_dict(),
        Dumper=_Dumper,
        sort_keys=False,
        default_flow_style=None,
        width=100,
        allow_unicode=False,
    )
    return write_atomic(target, text)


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
        if actual != e.sha256:
            problems.append(
                Problem(
                    e.flight_id,
                    "checksum",
                    f"{e.flight_id}: sha256 of {file} is {actual[:16]}…, the "
                    f"manifest says {e.sha256[:16]}…; regenerate or delete it.",
                )
            )
    return problems
