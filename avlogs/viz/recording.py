"""Write flights, grid scans and replayed episodes as rerun recordings.

:func:`record_flights` is the one entry point (``avlogs view`` and, later, ``avlogs
replay --save-episodes`` and ``avlogs pipeline`` call it): every flight becomes one
recording (same application id, same blueprint), all of them in one ``.rrd`` file, and/or
streamed to a spawned viewer. :func:`log_flight` logs one flight into a recording stream
the caller owns. What is logged where is in :mod:`avlogs.viz.entities` and
``docs/viewer.md``. Perception layers (mask, saliency, regions) are recomputed at
1/``decode_scale`` size and upscaled to the frame size so they overlay it pixel for pixel.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import cv2
import numpy as np
import numpy.typing as npt

from avlogs.errors import ViewError
from avlogs.io import Flight, decode_image, encode_jpeg, open_flight
from avlogs.io import schema as s
from avlogs.perception import PerceptionConfig, perceive
from avlogs.types import BEBOP2_CAMERA, CameraModel, FlightKind
from avlogs.viz import entities as e
from avlogs.viz._rerun import import_rerun, rerun_cli

__all__ = [
    "EPISODE_TOPICS",
    "FlightRecording",
    "ViewConfig",
    "ViewResult",
    "log_flight",
    "record_flights",
    "viewer_available",
]

#: Topics a replayed episode should have, and what the recording lacks without each.
EPISODE_TOPICS: Final[dict[str, str]] = {
    s.TOPIC_PROBABILITIES: "class probabilities",
    s.TOPIC_SALIENT_REGION: "salient regions",
    s.TOPIC_STEP_CMD: "commanded moves",
    s.TOPIC_STEP_EXEC: "executed moves",
    s.TOPIC_DECISION: "decision",
}
_AUX_TOPICS: Final = tuple(EPISODE_TOPICS)
_DECODE_SCALES: Final = (1, 2, 4, 8)
#: Frames sent per ``send_columns`` call (bounds the memory held for one send).
_BATCH_FRAMES: Final = 64
_OBJECT_COLOUR: Final = (255, 64, 160)
_CMD_COLOUR: Final = (255, 200, 0)
_EXEC_COLOUR: Final = (0, 220, 120)
_REGION_COLOUR: Final = (255, 80, 40)
_REGIONS_COLOUR: Final = (80, 160, 255)
_PALETTE: Final = (
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
)


@dataclass(frozen=True, slots=True)
class ViewConfig:
    """What a recording shows and where it goes.

    Attributes:
        perception: Recompute the segmentation mask, saliency map and salient regions of
            each logged frame (``--no-perception`` turns it off).
        every: Log every N-th frame (1: all); the step timeline keeps frame indices.
        decode_scale: Perception decodes the JPEG at 1/scale (1, 2, 4, 8) inside libjpeg,
            as the replay does; its maps are upscaled to the frame size.
        perception_config: Perception stages (defaults to the paper's).
        max_regions: Recomputed salient regions drawn per frame, strongest first.
        saliency_quality: JPEG quality of the colour-mapped saliency layer (1..100).
        image_topic: ``CompressedImage`` topic of the camera frames.
        pose_topic: Camera pose topic.
        spawn: Stream to a viewer started here (falls back to the file when none can).
        application_id: rerun application id (recordings of one id share the layout).
    """

    perception: bool = True
    every: int = 1
    decode_scale: int = 4
    perception_config: PerceptionConfig = field(default_factory=PerceptionConfig)
    max_regions: int = 3
    saliency_quality: int = 80
    image_topic: str = s.TOPIC_IMAGE
    pose_topic: str = s.TOPIC_POSE
    spawn: bool = False
    application_id: str = "avlogs"

    def __post_init__(self) -> None:
        if self.every < 1:
            raise ViewError(f"every must be >= 1 (log every N-th frame), got {self.every}.")
        if self.decode_scale not in _DECODE_SCALES:
            raise ViewError(
                f"decode_scale must be one of {_DECODE_SCALES}, got {self.decode_scale}."
            )
        if self.max_regions < 0:
            raise ViewError(f"max_regions must be >= 0, got {self.max_regions}.")
        if not 1 <= self.saliency_quality <= 100:
            raise ViewError(
                f"saliency_quality must be a JPEG quality in 1..100, got {self.saliency_quality}."
            )
        if not self.application_id:
            raise ViewError("application_id must be a non-empty name, got ''.")


@dataclass(frozen=True, slots=True)
class FlightRecording:
    """What one flight's recording holds.

    Attributes:
        flight: Path of the flight log.
        recording_id: rerun recording id (the flight id, made unique in one file).
        frames: Frames on the image topic.
        steps: Frames logged (every ``every``-th).
        perceived: Frames with recomputed perception layers.
        missing: What the recording lacks and why (one sentence each).
    """

    flight: Path
    recording_id: str
    frames: int
    steps: int
    perceived: int
    missing: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class ViewResult:
    """The outcome of :func:`record_flights`.

    Attributes:
        out: The ``.rrd`` file written, or ``None`` when only streamed to a viewer.
        spawned: Whether a viewer was started.
        recordings: One entry per flight, in input order.
        warnings: Everything reported through ``warn`` (also in each recording's log).
    """

    out: Path | None
    spawned: bool
    recordings: tuple[FlightRecording, ...]
    warnings: tuple[str, ...] = ()


def viewer_available() -> tuple[bool, str]:
    """Say whether a native rerun viewer can start here, and if not, why."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        return False, "no display: neither DISPLAY nor WAYLAND_DISPLAY is set"
    try:
        rerun_cli()
    except ViewError:
        return False, "the `rerun` viewer executable is not installed"
    return True, ""


def _check_flight(flight: Flight, config: ViewConfig) -> None:
    info = flight.summary.topic(config.image_topic)
    if info is None:
        have = [t.topic for t in flight.summary.topics]
        raise ViewError(
            f"{flight.path} has no camera frames: topic {config.image_topic!r} is not in it;"
            f" it has {have}. Pass --image-topic, or a flight log written by avlogs."
        )
    if info.msgtype != s.TYPE_COMPRESSED_IMAGE:
        raise ViewError(
            f"Topic {config.image_topic!r} in {flight.path} has type {info.msgtype!r};"
            f" expected {s.TYPE_COMPRESSED_IMAGE!r}. Pass --image-topic with a topic of that"
            " type, or convert the log with `avlogs import`."
        )
    if info.count == 0:
        raise ViewError(
            f"{flight.path} has no frames on {config.image_topic!r} (0 messages); nothing to"
            " show. Pass a flight that recorded camera frames."
        )


def _check_out(out: Path) -> None:
    if out.suffix != ".rrd":
        raise ViewError(
            f"Output {out} must end in .rrd (a rerun recording file), got suffix"
            f" {out.suffix!r}. Pass --out FILE.rrd."
        )
    if out.is_dir():
        raise ViewError(f"Output {out} is a directory; pass a file name like {out}/view.rrd.")


def record_flights(
    paths: Sequence[str | os.PathLike[str]],
    out: str | os.PathLike[str] | None,
    config: ViewConfig | None = None,
    *,
    progress: Callable[[str], None] | None = None,
    warn: Callable[[str], None] | None = None,
) -> ViewResult:
    """Write flights (flights, grid scans, replayed episodes) as one rerun recording each.

    Every flight is checked before anything is written. All recordings go to ``out``
    (one ``.rrd`` file, written atomically; several recordings are merged with the
    ``rerun rrd merge`` tool shipped with the SDK) and, with ``config.spawn``, to a viewer.

    Args:
        paths: Flight logs (``.mcap``), e.g. the episodes ``avlogs replay`` saved.
        out: Output ``.rrd`` file, or ``None`` to stream to a viewer only.
        config: What to show; defaults to :class:`ViewConfig`.
        progress: Called with one line per flight recorded.
        warn: Called with each warning (what a recording lacks, a viewer that cannot
            start); the same text is logged in the recording.

    Returns:
        Where the recordings went and what each holds.

    Raises:
        ViewError: No paths, a bad output name, a flight without camera frames, the rerun
            SDK missing, ``spawn`` with no viewer and no ``out``, or a failed merge.
        LogError: A path that is not a readable flight log (from :mod:`avlogs.io`).
    """
    cfg = config if config is not None else ViewConfig()
    if not paths:
        raise ViewError("No flights to view; pass one or more flight logs (.mcap).")
    target = Path(out) if out is not None else None
    if target is not None:
        _check_out(target)
    flights = [open_flight(p) for p in paths]
    for flight in flights:
        _check_flight(flight, cfg)
    notes: list[str] = []

    def note(text: str) -> None:
        notes.append(text)
        if warn is not None:
            warn(text)

    spawn = cfg.spawn
    if spawn:
        ok, why = viewer_available()
        if not ok and target is None:
            raise ViewError(
                f"Cannot spawn a rerun viewer here ({why}). Save the recording with"
                " --out FILE.rrd and open it with `rerun FILE.rrd` where there is a display."
            )
        if not ok:
            note(f"cannot spawn a rerun viewer ({why}); saving to {target} only")
            spawn = False
    if not spawn and target is None:
        raise ViewError("Nothing to write to: pass an output file (--out FILE.rrd) or --spawn.")
    rr, rrb = import_rerun()

    recordings: list[FlightRecording] = []
    used_ids: set[str] = set()
    tmpdir: Path | None = None
    if target is not None:
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            tmpdir = Path(tempfile.mkdtemp(prefix=".avlogs-view-", dir=target.parent))
        except OSError as err:
            raise ViewError(
                f"Cannot write a recording in {target.parent}: {err.strerror}. Pass --out in a"
                " writable directory."
            ) from err
    try:
        parts: list[Path] = []
        for k, flight in enumerate(flights):
            rid = _unique_id(_flight_id(flight), used_ids)
            rec = rr.RecordingStream(cfg.application_id, recording_id=rid)
            blueprint = e.build_blueprint(rrb, rid)
            part = tmpdir / f"{k:05d}.rrd" if tmpdir is not None else None
            if spawn:
                rec.spawn(connect=False)
                sinks = [rr.GrpcSink()] + ([rr.FileSink(str(part))] if part else [])
                rec.set_sinks(*sinks, default_blueprint=blueprint)
            else:
                assert part is not None
                rec.save(str(part), default_blueprint=blueprint)
            rec.send_recording_name(rid)
            try:
                result = log_flight(rec, flight, cfg, recording_id=rid, warn=note)
            finally:
                rec.flush()
                rec.disconnect()
            recordings.append(result)
            if part is not None:
                parts.append(part)
            if progress is not None:
                progress(
                    f"{flight.path}: {result.steps} of {result.frames} frames as recording"
                    f" {rid!r} ({result.perceived} with perception layers)"
                )
        if target is not None:
            _finish(parts, target, tmpdir)
    finally:
        if tmpdir is not None:
            shutil.rmtree(tmpdir, ignore_errors=True)
    return ViewResult(target, spawn, tuple(recordings), tuple(notes))


def _finish(parts: list[Path], target: Path, tmpdir: Path | None) -> None:
    """Move one part into place, or merge several into ``target`` (atomically)."""
    assert tmpdir is not None
    if len(parts) == 1:
        os.replace(parts[0], target)
        return
    merged = tmpdir / "merged.rrd"
    cmd = [str(rerun_cli()), "rrd", "merge", *map(str, parts), "-o", str(merged)]
    res = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if res.returncode != 0 or not merged.is_file():
        tail = (res.stderr or res.stdout).strip().splitlines()[-3:]
        raise ViewError(
            f"Merging {len(parts)} recordings into {target} failed (rerun rrd merge exit"
            f" {res.returncode}: {' | '.join(tail)}). View fewer flights per file."
        )
    os.replace(merged, target)


def _flight_id(flight: Flight) -> str:
    return flight.meta.flight_id if flight.meta else flight.path.stem


def _unique_id(name: str, used: set[str]) -> str:
    rid, n = name, 1
    while rid in used:
        n += 1
        rid = f"{name}-{n}"
    used.add(rid)
    return rid


def _media_type(data: bytes) -> str:
    return "image/png" if data[:4] == b"\x89PNG" else "image/jpeg"


def _threshold(flight: Flight) -> float | None:
    """The episode's decision threshold from its replay config, if it says."""
    meta = flight.meta
    text = meta.extra.get("replay_config") if meta else None
    if not text:
        return None
    try:
        value = json.loads(text)["episode"]["threshold"]
        return float(value)
    except (ValueError, KeyError, TypeError):
        return None


class _Logger:
    """Logs one flight's messages into a recording stream (state of one pass)."""

    def __init__(
        self, rr: Any, rec: Any, flight: Flight, config: ViewConfig, camera: CameraModel
    ) -> None:
        self.rr = rr
        self.rec = rec
        self.flight = flight
        self.config = config
        self.camera = camera
        grid = flight.meta.grid if flight.meta else None
        self.cell_px = camera.fx_px * grid.spacing_m / grid.standoff_m if grid else None
        self.step_px = 10.0
        self.threshold = _threshold(flight)
        if flight.meta and "replay_config" in flight.meta.extra:
            try:
                ep = json.loads(flight.meta.extra["replay_config"])["episode"]
                self.step_px = float(ep.get("step_px", 10.0))
            except (ValueError, KeyError, TypeError):
                pass
        self.class_paths: dict[str, str] = {}
        self.batch: list[tuple[int, int, bytes, Any]] = []

    # -- time ------------------------------------------------------------------------
    def at(self, step: int, log_time_ns: int) -> None:
        self.rec.set_time(e.TIMELINE_STEP, sequence=step)
        self.rec.set_time(e.TIMELINE_TIME, timestamp=np.datetime64(int(log_time_ns), "ns"))

    # -- static scene ----------------------------------------------------------------
    def log_static(self) -> None:
        rr, rec, cam = self.rr, self.rec, self.camera
        meta = self.flight.meta
        rec.log(e.WORLD, rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        grid = meta.grid if meta else None
        size_m = 0.1 * grid.standoff_m if grid else 0.02
        label = meta.label if meta and meta.label else "object"
        rec.log(
            e.OBJECT,
            rr.Points3D([[0.0, 0.0, 0.0]], radii=[size_m], colors=[_OBJECT_COLOUR], labels=[label]),
            static=True,
        )
        if grid is not None:
            cells = [
                grid.cell_position_m(ix, iy)
                for iy in range(-grid.half_y, grid.half_y + 1)
                for ix in range(-grid.half_x, grid.half_x + 1)
            ]
            rec.log(
                e.GRID,
                rr.Points3D(cells, radii=[0.12 * grid.spacing_m], colors=[(150, 150, 150)]),
                static=True,
            )
        plane_m = 0.3 * grid.standoff_m if grid else 0.1
        rec.log(
            e.IMAGE,
            rr.Pinhole(
                image_from_camera=[[cam.fx_px, 0, cam.cx_px], [0, cam.fy_px, cam.cy_px], [0, 0, 1]],
                resolution=[cam.width_px, cam.height_px],
                camera_xyz=rr.ViewCoordinates.RDF,
                image_plane_distance=plane_m,
            ),
            static=True,
        )
        rec.log(
            e.CENTRE,
            rr.Points2D(
                [[cam.cx_px, cam.cy_px]], radii=[5.0], colors=[(255, 255, 255)], labels=["centre"]
            ),
            static=True,
        )
        rec.log(
            e.MASK,
            rr.AnnotationContext(
                [
                    rr.AnnotationInfo(id=0, label="background", color=(0, 0, 0, 0)),
                    rr.AnnotationInfo(id=1, label="object", color=(*_OBJECT_COLOUR, 255)),
                ]
            ),
            static=True,
        )
        rec.log(
            e.THRESHOLD,
            rr.SeriesLines(names=["threshold"], colors=[(128, 128, 128)], widths=[1.5]),
            static=True,
        )
        rec.log(
            e.DECISION,
            rr.SeriesPoints(
                names=["decision"], colors=[(0, 0, 0)], markers=["diamond"], marker_sizes=[8.0]
            ),
            static=True,
        )

    def describe(self, frames: int) -> None:
        meta = self.flight.meta
        if meta is None:
            text = f"{self.flight.path.name}: not an avlogs flight; {frames} frames"
        else:
            text = f"{meta.flight_id}: {meta.kind.value} of a {meta.label or 'unlabelled'}"
            if meta.instance:
                text += f" ({meta.instance})"
            text += f", {frames} frames, source {meta.source.value}"
            if meta.kind is FlightKind.EPISODE:
                mode = meta.extra.get("mode", "?")
                text += f"; {mode} replay of {meta.extra.get('source_flight', '?')}"
                if self.threshold is not None:
                    text += f", threshold {self.threshold:g}"
        self.rec.log(e.LOG, self.rr.TextLog(text, level="INFO"))

    def warn(self, text: str) -> None:
        self.rec.log(e.LOG, self.rr.TextLog(text, level="WARN"))

    # -- per frame -------------------------------------------------------------------
    def add_frame(self, step: int, log_time_ns: int, data: bytes, pose: Any) -> None:
        """Queue a frame (and its camera pose) for the next columnar send."""
        self.batch.append((step, log_time_ns, data, pose))
        if len(self.batch) >= _BATCH_FRAMES:
            self.send_frames()

    def send_frames(self) -> None:
        """Send the queued frames and poses as columns (far cheaper than a log per row)."""
        if not self.batch:
            return
        rr, rec = self.rr, self.rec
        steps = [b[0] for b in self.batch]
        times = np.array([b[1] for b in self.batch], dtype="datetime64[ns]")
        indexes = [
            rr.TimeColumn(e.TIMELINE_STEP, sequence=steps),
            rr.TimeColumn(e.TIMELINE_TIME, timestamp=times),
        ]
        k = len(self.batch)
        rec.send_columns(
            e.RGB,
            indexes=indexes,
            columns=rr.EncodedImage.columns(
                blob=[b[2] for b in self.batch],
                media_type=[_media_type(b[2]) for b in self.batch],
                draw_order=np.full(k, -20.0, dtype=np.float32),
            ),
        )
        posed = [b for b in self.batch if b[3] is not None]
        if posed:
            rec.send_columns(
                e.CAMERA,
                indexes=[
                    rr.TimeColumn(e.TIMELINE_STEP, sequence=[b[0] for b in posed]),
                    rr.TimeColumn(
                        e.TIMELINE_TIME,
                        timestamp=np.array([b[1] for b in posed], dtype="datetime64[ns]"),
                    ),
                ],
                columns=rr.Transform3D.columns(
                    translation=np.array([b[3].position_m for b in posed], dtype=np.float64),
                    quaternion=np.array([b[3].orientation_xyzw for b in posed], dtype=np.float64),
                ),
            )
        self.batch.clear()

    def log_perception(self, data: bytes) -> None:
        rr, cam, cfg = self.rr, self.camera, self.config
        small = decode_image(data, scale=cfg.decode_scale)
        p = perceive(small, cfg.perception_config)
        size = (cam.width_px, cam.height_px)
        sx = cam.width_px / small.shape[1]
        sy = cam.height_px / small.shape[0]
        mask = cv2.resize(p.mask.astype(np.uint8), size, interpolation=cv2.INTER_NEAREST)
        self.rec.log(e.MASK, rr.SegmentationImage(mask, opacity=0.45, draw_order=-10.0))
        sal: npt.NDArray[np.uint8] = np.clip(p.saliency * 255.0 + 0.5, 0, 255).astype(np.uint8)
        heat = cv2.applyColorMap(
            cv2.resize(sal, size, interpolation=cv2.INTER_LINEAR), cv2.COLORMAP_TURBO
        )
        self.rec.log(
            e.SALIENCY,
            rr.EncodedImage(
                contents=encode_jpeg(np.asarray(heat, dtype=np.uint8), cfg.saliency_quality),
                media_type="image/jpeg",
                opacity=0.5,
                draw_order=-15.0,
            ),
        )
        regions = p.regions[: cfg.max_regions]
        self.rec.log(
            e.REGIONS,
            rr.Points2D(
                [[r.x_px * sx, r.y_px * sy] for r in regions] or np.zeros((0, 2)),
                radii=[max(4.0, math.sqrt(r.area_px / math.pi) * sx) for r in regions],
                colors=[_REGIONS_COLOUR] * len(regions),
                labels=[f"#{k + 1} {r.strength:.3g}" for k, r in enumerate(regions)],
            ),
        )

    # -- episode topics --------------------------------------------------------------
    def log_aux(self, topic: str, msg: Any) -> None:
        rr, rec, cam = self.rr, self.rec, self.camera
        centre = [cam.cx_px, cam.cy_px]
        if topic == s.TOPIC_PROBABILITIES:
            values = [float(v) for v in msg.data]
            label = msg.layout.dim[0].label if len(msg.layout.dim) else ""
            names = label.split(",") if label else []
            if len(names) != len(values):
                names = [f"class_{k}" for k in range(len(values))]
            for k, (name, value) in enumerate(zip(names, values, strict=True)):
                path = self.class_paths.get(name)
                if path is None:
                    path = self.class_paths[name] = e.probability_path(name)
                    colour = _PALETTE[k % len(_PALETTE)]
                    rec.log(path, rr.SeriesLines(names=[name], colors=[colour]), static=True)
                rec.log(path, rr.Scalars(value))
            if self.threshold is not None:
                rec.log(e.THRESHOLD, rr.Scalars(self.threshold))
        elif topic == s.TOPIC_SALIENT_REGION:
            rec.log(
                e.REGION,
                rr.Points2D(
                    [[msg.point.x, msg.point.y]],
                    radii=[12.0],
                    colors=[_REGION_COLOUR],
                    labels=["salient region"],
                ),
            )
        elif topic == s.TOPIC_STEP_CMD:
            vx, vy = msg.vector.x * self.step_px, msg.vector.y * self.step_px
            rec.log(
                e.STEP_CMD,
                rr.Arrows2D(
                    vectors=[[vx, vy]],
                    origins=[centre],
                    colors=[_CMD_COLOUR],
                    labels=[f"cmd {msg.vector.x:+g},{msg.vector.y:+g} steps"],
                ),
            )
        elif topic == s.TOPIC_STEP_EXEC and self.cell_px is not None:
            vx, vy = msg.vector.x * self.cell_px, msg.vector.y * self.cell_px
            rec.log(
                e.STEP_EXEC,
                rr.Arrows2D(
                    vectors=[[vx, vy]],
                    origins=[centre],
                    colors=[_EXEC_COLOUR],
                    labels=[f"exec {msg.vector.x:+g},{msg.vector.y:+g} cells"],
                ),
            )
        elif topic == s.TOPIC_DECISION:
            self.log_decision(str(msg.data))

    def log_decision(self, text: str) -> None:
        rr = self.rr
        try:
            d = json.loads(text)
            prob = float(d["probability"])
            verdict = "decided" if d.get("decided") else "not decided"
            line = (
                f"decision: {d['predicted']} with p={prob:.3f} ({verdict}; end:"
                f" {d.get('end_reason', '?')}, {d.get('moves', '?')} moves, threshold"
                f" {d.get('threshold', '?')})"
            )
        except (ValueError, KeyError, TypeError):
            self.rec.log(e.LOG, rr.TextLog(f"decision (unparsed): {text}", level="WARN"))
            return
        self.rec.log(e.DECISION, rr.Scalars(prob))
        self.rec.log(e.LOG, rr.TextLog(line, level="INFO"))

    def clear(self, path: str) -> None:
        self.rec.log(path, self.rr.Clear(recursive=False))


def _missing(flight: Flight, config: ViewConfig) -> list[str]:
    """Sentences saying what the flight lacks for a full recording."""
    have = {t.topic for t in flight.summary.topics if t.count > 0}
    out: list[str] = []
    name = flight.path.name
    meta = flight.meta
    if meta is None:
        out.append(
            f"{name} has no avlogs metadata: no label, grid or camera model; using the Bebop 2"
            " camera model"
        )
    if meta is not None and meta.kind is FlightKind.EPISODE:
        lacks = [f"{t} ({what})" for t, what in EPISODE_TOPICS.items() if t not in have]
        if lacks:
            out.append(
                f"{name} is an episode without perception data: it lacks {', '.join(lacks)};"
                " the recording shows its images and poses only"
                + (", with recomputed perception layers" if config.perception else "")
            )
        if s.TOPIC_STEP_EXEC in have and (meta.grid is None):
            out.append(f"{name} has no grid spec; executed moves cannot be drawn in pixels")
    if config.pose_topic not in have:
        out.append(f"{name} has no poses on {config.pose_topic!r}; the 3D view shows no camera")
    return out


def log_flight(
    rec: Any,
    flight: Flight,
    config: ViewConfig | None = None,
    *,
    recording_id: str | None = None,
    warn: Callable[[str], None] | None = None,
) -> FlightRecording:
    """Log one flight into a rerun recording stream the caller set up (sinks, blueprint).

    Args:
        rec: A ``rerun.RecordingStream``.
        flight: The opened flight log.
        config: What to show; defaults to :class:`ViewConfig`.
        recording_id: Reported in the result (default: the flight id).
        warn: Called with each sentence about what the recording lacks.

    Returns:
        What was logged.

    Raises:
        ViewError: The flight has no camera frames on ``config.image_topic``, or the
            rerun SDK is missing.
    """
    cfg = config if config is not None else ViewConfig()
    _check_flight(flight, cfg)
    rr, _ = import_rerun()
    camera = flight.meta.camera if flight.meta else BEBOP2_CAMERA
    lg = _Logger(rr, rec, flight, cfg, camera)
    info = flight.summary.topic(cfg.image_topic)
    frames_total = info.count if info else 0
    missing = _missing(flight, cfg)
    first_ns = flight.summary.start_ns
    lg.at(0, first_ns)
    lg.log_static()
    lg.describe(frames_total)
    for text in missing:
        lg.warn(text)
        if warn is not None:
            warn(text)

    aux_topics = [t for t in _AUX_TOPICS if flight.summary.topic(t) is not None]
    aux = list(flight.iter_messages(aux_topics)) if aux_topics else []
    per_step = {s.TOPIC_SALIENT_REGION: e.REGION, s.TOPIC_STEP_CMD: e.STEP_CMD}
    if lg.cell_px is not None:
        per_step[s.TOPIC_STEP_EXEC] = e.STEP_EXEC
    cleared = [p for t, p in per_step.items() if t in aux_topics]
    j = 0

    def flush(until_ns: float, step: int, complete: bool) -> None:
        nonlocal j
        seen: set[str] = set()
        while j < len(aux) and aux[j][1] < until_ns:
            topic, t_ns, msg = aux[j]
            lg.at(step, t_ns)
            lg.log_aux(topic, msg)
            seen.add(per_step.get(topic, ""))
            j += 1
        if complete:  # a step without a region or move: don't keep showing the last one
            for path in cleared:
                if path not in seen:
                    lg.clear(path)

    positions: list[tuple[float, float, float]] = []
    steps = perceived = 0
    last = (0, first_ns)
    pose_topic = cfg.pose_topic if flight.summary.topic(cfg.pose_topic) else None
    for frame in flight.iter_frames(
        image_topic=cfg.image_topic, pose_topic=pose_topic, decode=False
    ):
        i = frame.index
        if i > 0:
            lg.at(*last)
            flush(frame.log_time_ns, last[0], complete=True)
        else:
            flush(frame.log_time_ns, 0, complete=False)
        last = (i, frame.log_time_ns)
        if frame.pose is not None:
            positions.append(frame.pose.position_m)
        if i % cfg.every:
            continue
        lg.add_frame(i, frame.log_time_ns, frame.data, frame.pose)
        steps += 1
        if cfg.perception:
            lg.at(i, frame.log_time_ns)
            lg.log_perception(frame.data)
            perceived += 1
    lg.send_frames()
    lg.at(*last)
    flush(math.inf, last[0], complete=True)
    if positions:
        rec.log(
            e.TRAJECTORY,
            rr.LineStrips3D([positions], colors=[(255, 200, 0)], radii=[0.0015]),
            static=True,
        )
    return FlightRecording(
        flight=flight.path,
        recording_id=recording_id or _flight_id(flight),
        frames=frames_total,
        steps=steps,
        perceived=perceived,
        missing=tuple(missing),
    )
