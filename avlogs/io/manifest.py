"""The dataset manifest: one entry per flight, loaded, checked, saved atomically.

``avlogs/data/manifest.yaml`` (:func:`embedded_manifest`) is the committed table of
contents of the embedded dataset, shipped inside the package: for every flight its id,
path (relative to the data root), label, instance, kind, split, generator parameters and
seed, frame count and the sha256 of the file it produces. Its flights are never stored
beside it: a data root inside the package folder is refused (:func:`manifest_root`), so
nothing is written into an installed package.

Entries of simulated flights (``source: sim``, the default) carry the generator ``seed``
and ``params`` that regenerate them; flights the simulator did not make (``source:
import`` or ``bebop``, appended by :func:`~avlogs.io.manifest_add.add_flights`) carry
neither. The class key is ``label``; ``object``, its old name, is still read.
Structural problems (bad YAML, missing keys, a path that leaves the data root) raise
:class:`~avlogs.errors.ConfigError` on load; content problems (missing files, checksum
mismatches, unknown labels, duplicate ids) are listed by
:func:`~avlogs.io.manifest_verify.verify_manifest`. The schema is documented in
``docs/manifest.md``; the dataset contract (fingerprints, ``data_check.json``) in
:mod:`avlogs.io.contract`.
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
from avlogs.types import DEFAULT_CLASSES, FlightKind, FlightSource, Split

__all__ = [
    "MANIFEST_FORMAT",
    "UNKNOWN_LABEL",
    "Manifest",
    "ManifestEntry",
    "embedded_manifest",
    "file_sha256",
    "load_manifest",
    "manifest_root",
    "resolve_entry_path",
    "save_manifest",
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
