"""Training frames: flights → uint8 arrays at the CNN's input size, cached once on disk.

A :class:`FlightRef` names one flight (path, label, split); :func:`load_frame_set`
decodes every camera frame of a list of them through :mod:`avlogs.io` at the largest
libjpeg reduced scale (1/2/4/8) whose output still covers the CNN input, resizes with
``INTER_AREA`` (and converts to grey) exactly as :func:`~avlogs.models.preprocess` does,
and returns a :class:`FrameSet` of uint8 NHWC images plus integer labels. The arrays are
cached in a folder named by a key over (flight contents, preprocessing), written
atomically (a temporary folder, its files fsynced, then renamed), and memory-mapped on later loads,
so no epoch and no later run decodes JPEG again.

Segmentation is a plain callable (uint8 BGR (H, W, 3) → uint8 BGR (H, W, 3)) passed in
by the caller, with a name that enters the cache key (this module takes any callable;
:func:`avlogs.models.setup.make_segmenter` builds the one a named method means). It is
applied to the frame as decoded (at the reduced scale), before resizing; None (the
default) trains on raw frames.

:func:`load_flight_refs` turns a manifest's entries of some kinds (free flights by
default) into :class:`FlightRef` values; everything else takes plain refs, so frames
can come from any list of flights.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np
from numpy.typing import NDArray

from avlogs.errors import AvlogsError, ConfigError, ModelError
from avlogs.io import decode_image, open_flight, schema
from avlogs.io.atomic import commit_dir, make_temp_dir
from avlogs.io.images import DECODE_SCALES
from avlogs.io.jsonutil import dumps_strict
from avlogs.io.manifest import file_sha256, load_manifest, manifest_root, resolve_entry_path
from avlogs.models.config import CnnConfig
from avlogs.models.preprocess import to_batch_array
from avlogs.types import FlightKind, Split

__all__ = [
    "CACHE_VERSION",
    "FlightRef",
    "FrameSet",
    "Segmenter",
    "choose_decode_scale",
    "default_cache_dir",
    "frame_set_key",
    "hold_out_flights",
    "load_flight_refs",
    "load_frame_set",
]

#: Bumped whenever the cached arrays of the same key would change.
CACHE_VERSION: Final = 1

#: A segmentation hook: uint8 BGR (H, W, 3) in, uint8 BGR (H, W, 3) out, background zeroed.
Segmenter = Callable[[NDArray[np.uint8]], NDArray[np.uint8]]


@dataclass(frozen=True, slots=True)
class FlightRef:
    """One flight of a dataset, as the training code needs it.

    Attributes:
        flight_id: Unique id of the flight.
        path: The ``.mcap`` file.
        label: Object class of every frame of the flight.
        split: Dataset split (by instance).
        instance: Object instance name (``label-NN``); informational.
        sha256: Hex sha256 of the file (from the manifest), or None to hash it here. The
            cache key is built from it, so a stale value reuses stale arrays.
    """

    flight_id: str
    path: Path
    label: str
    split: Split = Split.TRAIN
    instance: str = ""
    sha256: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "path", Path(self.path))
        object.__setattr__(self, "split", Split(self.split))
        if not self.flight_id:
            raise ModelError(f"FlightRef needs a non-empty flight_id (path {self.path}).")


@dataclass(frozen=True, slots=True, eq=False)
class FrameSet:
    """Decoded frames of several flights at one input size.

    Attributes:
        images: uint8 (N, H, W, C) frames, BGR for C = 3 (possibly memory-mapped,
            read-only).
        labels: int64 (N,) class indices into ``class_names``.
        flight_index: int32 (N,) index into ``flights`` of each frame's flight.
        flights: The flights, in the order given to :func:`load_frame_set`.
        class_names: Class names, in label-index order.
        key: Cache key of the arrays (see :func:`frame_set_key`).
    """

    images: NDArray[np.uint8]
    labels: NDArray[np.int64]
    flight_index: NDArray[np.int32]
    flights: tuple[FlightRef, ...]
    class_names: tuple[str, ...]
    key: str

    def __len__(self) -> int:
        return int(self.labels.shape[0])

    def subset(self, flights: Sequence[FlightRef]) -> FrameSet:
        """Return the frames of ``flights`` (a subset of :attr:`flights`), in frame order.

        Raises:
            ModelError: If a flight is not part of this set.
        """
        pos = {f.flight_id: i for i, f in enumerate(self.flights)}
        missing = [f.flight_id for f in flights if f.flight_id not in pos]
        if missing:
            raise ModelError(f"Flights {missing} are not in this frame set; load them first.")
        wanted = np.array([pos[f.flight_id] for f in flights], dtype=np.int32)
        mask = np.isin(self.flight_index, wanted)
        remap = np.full(len(self.flights), -1, dtype=np.int32)
        remap[wanted] = np.arange(len(wanted), dtype=np.int32)
        return FrameSet(
            images=self.images[mask],
            labels=self.labels[mask],
            flight_index=remap[self.flight_index[mask]],
            flights=tuple(self.flights[i] for i in wanted),
            class_names=self.class_names,
            key=self.key,
        )

    def split(self, split: Split | str) -> FrameSet:
        """Return the frames of the flights of one split."""
        s = Split(split)
        return self.subset([f for f in self.flights if f.split == s])

    def class_counts(self) -> dict[str, int]:
        """Return frames per class name (every class, zeros included)."""
        counts = np.bincount(self.labels, minlength=len(self.class_names))
        return {name: int(c) for name, c in zip(self.class_names, counts, strict=True)}


def default_cache_dir() -> Path:
    """Return ``$AVLOGS_CACHE``, else ``$XDG_CACHE_HOME/avlogs``, else ``~/.cache/avlogs``."""
    if os.environ.get("AVLOGS_CACHE"):
        return Path(os.environ["AVLOGS_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "avlogs"


def choose_decode_scale(frame_hw: tuple[int, int], input_hw: tuple[int, int]) -> int:
    """Return the largest libjpeg scale whose decoded size still covers the input.

    Args:
        frame_hw: Full frame size (H, W) in pixels.
        input_hw: CNN input size (H, W) in pixels.

    Returns:
        1, 2, 4 or 8: ``ceil(H / s) >= input H`` and ``ceil(W / s) >= input W``.
    """
    (fh, fw), (ih, iw) = frame_hw, input_hw
    best = 1
    for s in DECODE_SCALES:
        if -(-fh // s) >= ih and -(-fw // s) >= iw:
            best = s
    return best


def load_flight_refs(
    manifest_path: str | os.PathLike[str],
    root: str | os.PathLike[str] | None = None,
    kinds: Sequence[str] = (FlightKind.FREE_FLIGHT.value,),
) -> tuple[tuple[FlightRef, ...], tuple[str, ...], Path]:
    """Load a manifest and return its flights of ``kinds``, its classes and its data root.

    Args:
        manifest_path: The manifest YAML.
        root: Data root; None for the manifest's own (its ``root`` beside it).
        kinds: Flight kinds to keep (``free-flight``, ``grid-scan``, ``episode``).

    Returns:
        (flights in manifest order, the manifest's class names, the data root).

    Raises:
        ConfigError: If the manifest cannot be loaded or a kind is unknown.
        ModelError: If a listed flight file is missing.
    """
    path = Path(manifest_path)
    manifest = load_manifest(path)
    data_root = manifest_root(path, manifest, None if root is None else Path(root))
    try:
        wanted = {FlightKind(k) for k in kinds}
    except ValueError as err:
        raise ConfigError(
            f"Flight kinds {list(kinds)}: {err}; kinds are {[k.value for k in FlightKind]}."
        ) from err
    refs = []
    for e in manifest.entries:
        if e.kind not in wanted:
            continue
        file = resolve_entry_path(data_root, e)
        if not file.is_file():
            raise ModelError(
                f"Flight {e.flight_id!r} of {path} is missing at {file}; generate it with "
                f"`avlogs simulate --manifest {path}` or pass the right --root."
            )
        refs.append(FlightRef(e.flight_id, file, e.label, e.split, e.instance, e.sha256))
    return tuple(refs), tuple(manifest.classes), data_root


def frame_set_key(
    flights: Sequence[FlightRef], config: CnnConfig, segmentation: str = "none"
) -> str:
    """Return the 24-hex-digit cache key of a frame set.

    The key covers every flight's id, label and file sha256 (hashing files that have
    none), the input size and channels, the class order, the segmentation name and
    :data:`CACHE_VERSION`; not paths, so a moved dataset keeps its cache.
    """
    rows = [
        [f.flight_id, f.label, f.sha256 if f.sha256 is not None else file_sha256(f.path)]
        for f in flights
    ]
    payload = {
        "version": CACHE_VERSION,
        "input": [config.height_px, config.width_px, config.in_channels],
        "classes": list(config.class_names),
        "segmentation": segmentation,
        "flights": rows,
    }
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def hold_out_flights(
    flights: Sequence[FlightRef], fraction: float, seed: int
) -> tuple[tuple[FlightRef, ...], tuple[FlightRef, ...]]:
    """Split training flights into (train, validation) by whole flights, per class.

    For each class, ``floor(fraction * n)`` of its n flights (chosen with
    ``numpy.random.default_rng(seed)``, classes in sorted order) go to validation, but
    at least one flight of each class stays in training; so a class with one flight
    keeps it. Frames of one flight never land on both sides.

    Args:
        flights: Flights of the train split.
        fraction: Share of each class's flights to hold out, 0 <= fraction < 1.
        seed: Seed of the choice.

    Returns:
        (train, validation) flights, each in the input order.

    Raises:
        ModelError: If ``fraction`` is outside [0, 1).
    """
    if not 0.0 <= fraction < 1.0:
        raise ModelError(f"Validation fraction must be in [0, 1), got {fraction!r}.")
    rng = np.random.default_rng(seed)
    held: set[str] = set()
    for label in sorted({f.label for f in flights}):
        ids = [f.flight_id for f in flights if f.label == label]
        k = min(int(fraction * len(ids)), len(ids) - 1)
        if k > 0:
            held.update(ids[i] for i in rng.choice(len(ids), size=k, replace=False))
    train = tuple(f for f in flights if f.flight_id not in held)
    val = tuple(f for f in flights if f.flight_id in held)
    return train, val


def _decode_flight(
    ref: FlightRef, config: CnnConfig, segment: Segmenter | None
) -> NDArray[np.uint8]:
    try:
        flight = open_flight(ref.path)
        frames = flight.summary.topic(schema.TOPIC_IMAGE)
        if frames is None or frames.count == 0:
            holds = [f"{t.topic} ({t.count})" for t in flight.summary.topics if t.count]
            raise ModelError(
                f"Training flight {ref.flight_id!r} ({ref.path}) has no camera frames (no"
                f" messages on {schema.TOPIC_IMAGE}; it holds {holds or 'no messages'}); training"
                " needs frames. Leave it out of the training flights."
            )
        raws = [fr.data for fr in flight.iter_frames(decode=False, pose_topic=None)]
    except ModelError:
        raise
    except AvlogsError as err:
        raise ModelError(f"Cannot read training flight {ref.flight_id!r}: {err}") from err
    c, h, w = config.input_shape
    if not raws:
        return np.zeros((0, h, w, c), np.uint8)
    first = decode_image(raws[0])
    fh, fw = first.shape[:2]
    if fh < h or fw < w:
        raise ModelError(
            f"The CNN input {w}x{h} (WxH) does not fit the frames of {ref.flight_id!r}, which "
            f"are {fw}x{fh}; pass an --input-size of at most {fw}x{fh}."
        )
    scale = choose_decode_scale((fh, fw), (h, w))
    out = np.empty((len(raws), h, w, c), np.uint8)
    for i, data in enumerate(raws):
        image = decode_image(data, scale=scale)
        if segment is not None:
            image = segment(image)
        out[i] = to_batch_array(image, config)[0]
    return out


def _load_cache(folder: Path, flights: tuple[FlightRef, ...], config: CnnConfig) -> FrameSet | None:
    try:
        index = json.loads((folder / "index.json").read_text())
        images = np.load(folder / "images.npy", mmap_mode="r")
        labels = np.load(folder / "labels.npy")
        flight_index = np.load(folder / "flight_index.npy")
    except (OSError, ValueError):
        return None  # absent or damaged: rebuild
    if index.get("flights") != [f.flight_id for f in flights] or len(labels) != len(images):
        return None
    return FrameSet(
        images=images,
        labels=labels.astype(np.int64),
        flight_index=flight_index.astype(np.int32),
        flights=flights,
        class_names=config.class_names,
        key=str(index["key"]),
    )


def _save_cache(folder: Path, fs: FrameSet) -> None:
    # A folder as mkdir makes one (not mkdtemp's 0700), so a shared cache is shared.
    tmp = make_temp_dir(folder)
    try:
        np.save(tmp / "images.npy", np.ascontiguousarray(fs.images))
        np.save(tmp / "labels.npy", fs.labels)
        np.save(tmp / "flight_index.npy", fs.flight_index)
        index = {
            "key": fs.key,
            "version": CACHE_VERSION,
            "flights": [f.flight_id for f in fs.flights],
            "class_names": list(fs.class_names),
            "shape": list(fs.images.shape),
        }
        (tmp / "index.json").write_text(dumps_strict(index, indent=1))
        if folder.exists():  # a damaged or concurrent copy: ours replaces it
            shutil.rmtree(folder, ignore_errors=True)
        commit_dir(tmp, folder)  # files and folders fsynced: no torn cache after a crash
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        if not folder.exists():
            raise


def load_frame_set(
    flights: Sequence[FlightRef],
    config: CnnConfig,
    *,
    cache_dir: str | os.PathLike[str] | None = None,
    segment: Segmenter | None = None,
    segmentation: str = "none",
    workers: int = 1,
    progress: bool = False,
) -> FrameSet:
    """Decode (or load from the cache) every camera frame of ``flights``.

    Args:
        flights: The flights; their order fixes the frame order.
        config: The network: input size, channels and class names (labels are indices
            into ``config.class_names``).
        cache_dir: Folder of frame caches; None disables caching.
        segment: Segmentation applied to each decoded frame (see :data:`Segmenter`).
        segmentation: Name of ``segment`` for the cache key (``"none"`` without one).
        workers: Flights decoded in parallel (threads; libjpeg releases the GIL).
        progress: Print one line per decoded flight to stderr.

    Returns:
        The frames, uint8 (N, height_px, width_px, in_channels).

    Raises:
        ModelError: If there are no flights, a label is not one of the config's classes,
            ids repeat, a flight cannot be read, or the input is larger than the frames.
    """
    refs = tuple(flights)
    if not refs:
        raise ModelError("No flights to load frames from; check the manifest's splits and kinds.")
    if segment is not None and segmentation == "none":
        raise ModelError("Pass a segmentation name for the cache key along with segment.")
    if workers < 1:
        raise ModelError(f"workers must be >= 1, got {workers!r}.")
    ids = [f.flight_id for f in refs]
    if len(set(ids)) != len(ids):
        dup = sorted({i for i in ids if ids.count(i) > 1})
        raise ModelError(f"Flight ids repeat: {dup}; each flight may appear once.")
    unknown = sorted({f.label for f in refs} - set(config.class_names))
    if unknown:
        raise ModelError(
            f"Flight labels {unknown} are not among the model's classes "
            f"{list(config.class_names)}; pass --classes with every label."
        )
    key = frame_set_key(refs, config, segmentation)
    folder = Path(cache_dir) / f"frames-{key}" if cache_dir is not None else None
    if folder is not None:
        cached = _load_cache(folder, refs, config)
        if cached is not None:
            return cached

    def work(ref: FlightRef) -> NDArray[np.uint8]:
        arr = _decode_flight(ref, config, segment)
        if progress:
            print(f"decoded {ref.flight_id}: {len(arr)} frames", file=sys.stderr)
        return arr

    if workers == 1:
        parts = [work(r) for r in refs]
    else:
        with ThreadPoolExecutor(workers) as pool:
            parts = list(pool.map(work, refs))
    label_of = {name: i for i, name in enumerate(config.class_names)}
    c, h, w = config.input_shape
    images = np.concatenate(parts) if parts else np.zeros((0, h, w, c), np.uint8)
    labels = np.concatenate(
        [np.full(len(p), label_of[r.label], np.int64) for p, r in zip(parts, refs, strict=True)]
    )
    flight_index = np.concatenate([np.full(len(p), i, np.int32) for i, p in enumerate(parts)])
    fs = FrameSet(images, labels, flight_index, refs, config.class_names, key)
    if folder is not None:
        _save_cache(folder, fs)
        # Hand back the memory-mapped copy: the decoded arrays can be freed at once.
        cached = _load_cache(folder, refs, config)
        if cached is not None:
            return cached
    return fs
