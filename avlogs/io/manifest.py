"""The dataset manifest: one entry per flight, loaded, checked, saved atomically.

``avlogs/data/manifest.yaml`` (:func:`embedded_manifest`) is the committed table of
contents of the embedded dataset, shipped inside the package: for every flight its id,
path (relative to the data root), object, instance, kind, split, generator parameters and
seed, frame count and the sha256 of the file it produces. Its flights are never stored
beside it: a data root inside the package folder is refused (:func:`manifest_root`), so
nothing is written into an installed package.
Structural problems (bad YAML, missing keys, a path that leaves the data root) raise
:class:`~avlogs.errors.ConfigError` on load; content problems (missing files, checksum
mismatches, unknown labels, duplicate ids) are listed by :func:`verify_manifest`.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path, PurePosixPath
from typing import Any, Final

import yaml

from avlogs.errors import ConfigError
from avlogs.io.atomic import write_atomic
from avlogs.types import DEFAULT_CLASSES, FlightKind, Split

__all__ = [
    "MANIFEST_FORMAT",
    "Manifest",
    "ManifestEntry",
    "Problem",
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

#: Keys every flight entry must have, and those it may have.
_REQUIRED_KEYS: Final = ("id", "path", "object", "kind", "split", "seed")
_OPTIONAL_KEYS: Final = ("instance", "params", "frames", "sha256")


@dataclass(frozen=True, slots=True)
class ManifestEntry:
    """One flight of a dataset.

    Attributes:
        flight_id: Unique id of the flight (its metadata ``flight_id``).
        path: POSIX path of the file relative to the data root (no ``..``, not absolute).
        label: Object class.
        instance: Instance name (``label-NN``).
        kind: Flight kind.
        split: Dataset split (by instance).
        seed: Generator seed of the flight.
        params: Generator parameters (plain YAML data).
        frames: Number of camera frames.
        sha256: Hex sha256 of the file, or None when not generated yet.
    """

    flight_id: str
    path: str
    label: str
    instance: str
    kind: FlightKind
    split: Split
    seed: int
    params: dict[str, Any] = field(default_factory=dict)
    frames: int = 0
    sha256: str | None = None

    def __post_init__(self) -> None:
        _check_relative(self.path, self.flight_id)

    def to_dict(self) -> dict[str, Any]:
        """Return the YAML mapping of this entry."""
        return {
            "id": self.flight_id,
            "path": self.path,
            "object": self.label,
            "instance": self.instance,
            "kind": self.kind.value,
            "split": self.split.value,
            "seed": self.seed,
            "params": self.params,
            "frames": self.frames,
            "sha256": self.sha256,
        }


@dataclass(frozen=True, slots=True)
class Manifest:
    """A dataset: its entries plus how it was made.

    Attributes:
        entries: Flights, in generation order.
        name: Dataset name (the preset, or a user name).
        seed: Dataset seed the entries' seeds were derived from.
        root: Data root relative to the manifest's folder (``"."``: beside it).
        classes: Labels of the dataset, in class-index order.
    """

    entries: tuple[ManifestEntry, ...]
    name: str = ""
    seed: int = 0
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
        """Return the YAML mapping of the manifest."""
        return {
            "format": MANIFEST_FORMAT,
            "name": self.name,
            "seed": self.seed,
            "root": self.root,
            "classes": list(self.classes),
            "flights": [e.to_dict() for e in self.entries],
        }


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


def manifest_root(manifest_path: Path, manifest: Manifest, root: str | Path | None = None) -> Path:
    """Return the data root: ``root`` if given, else the manifest's ``root`` beside it.

    Raises:
        ConfigError: The data root would lie inside the avlogs package folder (the
            embedded manifest without an explicit ``root``): flights are never kept there.
    """
    base = Path(root) if root is not None else manifest_path.parent / manifest.root
    package = _package_dir()
    resolved = base.resolve()
    if resolved == package or package in resolved.parents:
        raise ConfigError(
            f"The data root {resolved} of manifest {manifest_path} lies inside the avlogs"
            " package; flights are never kept there. Name a folder of your own: --out DIR"
            " for `avlogs simulate`, --root DIR for the other verbs (e.g. runs/demo/data"
            " after `avlogs pipeline --preset demo --out runs/demo`)."
        )
    return base


def _need(d: dict[str, Any], key: str, where: str, source: Path) -> Any:
    missing = [k for k in _REQUIRED_KEYS if k not in d]
    if key in missing:
        keys = ", ".join(repr(k) for k in missing)
        raise ConfigError(
            f"{source}: {where} has no {keys} key{'s' if len(missing) > 1 else ''}; every"
            f" flight needs {', '.join(_REQUIRED_KEYS)} (optional: {', '.join(_OPTIONAL_KEYS)})."
        )
    return d[key]


def _entry(d: Any, i: int, source: Path) -> ManifestEntry:
    where = f"flight #{i + 1}"
    if not isinstance(d, dict):
        raise ConfigError(f"{source}: {where} is a {type(d).__name__}, expected a mapping.")
    fid = str(_need(d, "id", where, source))
    where = f"flight {fid!r}"
    raw_kind, raw_split = _need(d, "kind", where, source), _need(d, "split", where, source)
    try:
        kind = FlightKind(raw_kind)
        split = Split(raw_split)
    except ValueError as err:
        raise ConfigError(
            f"{source}: {where}: {err}; kinds {[k.value for k in FlightKind]}, "
            f"splits {[s.value for s in Split]}."
        ) from err
    params = d.get("params") or {}
    if not isinstance(params, dict):
        raise ConfigError(f"{source}: {where}: params must be a mapping, got {params!r}.")
    sha = d.get("sha256")
    try:
        return ManifestEntry(
            flight_id=fid,
            path=str(_need(d, "path", where, source)),
            label=str(_need(d, "object", where, source)),
            instance=str(d.get("instance", "")),
            kind=kind,
            split=split,
            seed=int(_need(d, "seed", where, source)),
            params=params,
            frames=int(d.get("frames", 0)),
            sha256=None if sha is None else str(sha),
        )
    except (TypeError, ValueError) as err:
        if isinstance(err, ConfigError):
            raise
        raise ConfigError(f"{source}: {where}: bad value ({err}).") from err


def load_manifest(path: str | os.PathLike[str]) -> Manifest:
    """Load and structurally check a manifest file.

    Raises:
        ConfigError: Missing file, bad YAML, wrong format, missing keys, or a path that
            would leave the data root.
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
    try:
        return Manifest(
            entries=entries,
            name=str(data.get("name", "")),
            seed=int(data.get("seed", 0)),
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


def save_manifest(manifest: Manifest, path: str | os.PathLike[str]) -> Path:
    """Write ``manifest`` as YAML atomically (temporary file, then ``os.replace``)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.safe_dump(manifest.to_dict(), sort_keys=False, default_flow_style=None, width=100)
    return write_atomic(target, text)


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
            problems.append(
                Problem(
                    e.flight_id,
                    "missing",
                    f"{e.flight_id}: file {file} is missing; run `avlogs simulate"
                    f" --manifest {manifest_path or 'MANIFEST.yaml'} --out {base}` to"
                    " generate it.",
                )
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
