"""From your own bags to a report (docs/own-data.md), through the real CLI.

Real ROS 1 / ROS 2 (sqlite3 and mcap storage) bags written with rosbags' writers
(:mod:`tests.io.bagkit`), holding frames of the five objects rendered by the simulator
with a camera of our own (214x120, not the Bebop's) in every encoding a user meets
(``rgb8``, ``bgr8``, ``mono8``, ``bayer_rggb8``, JPEG ``CompressedImage``); intrinsics
from ``CameraInfo``, an ``--intrinsics`` YAML file, or none at all; body poses from
``/bebop/odom``, ``/tf`` (``--tf-frames``) and a camera mounted off the body origin
(``--camera-extrinsics``); Bebop states with lowercase constants beside them. Each is
imported, checked with ``avlogs info``, added to a manifest (``data add``, ``data
verify``); a tiny CNN is trained and evaluated offline; a drifting free flight with
unknown intrinsics is binned onto a lattice (``avlogs grid --fx``), added as a test grid
scan and replayed passive and active; the report counts the episodes. A states-only bag
imports its commands only.

The path runs once per module (:func:`own_data`); the tests read what it wrote.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pandas as pd
import pytest

from avlogs.cli.main import main
from avlogs.io import open_flight, schema
from avlogs.io.manifest import load_manifest
from avlogs.io.transforms import BODY_TO_OPTICAL_XYZW, Rigid
from avlogs.sim import (
    SceneConfig,
    SceneRenderer,
    build_instance,
    build_scene,
    look_at_rotation,
    pose_from_rotation,
)
from avlogs.types import CameraModel, FlightKind, FlightSource, Pose

from .io.bagkit import DT, FLYING_STATE, FLYING_STATE_DEF, T0, BagWriter

#: Our own camera: 214x120 pinhole, the CNN's default input size (so training decodes
#: frames at full size), not the Bebop's 856x480.
CAMERA = CameraModel(214, 120, 150.0, 148.0, 107.0, 60.0, (0.0,) * 5, "plumb_bob")
K = (CAMERA.fx_px, 0.0, CAMERA.cx_px, 0.0, CAMERA.fy_px, CAMERA.cy_px, 0.0, 0.0, 1.0)
#: The object's largest dimension in the frame (px): it sets each flight's standoff.
TARGET_PX = 80.0
#: The rectangle's camera mount: 5 cm forward, 2 cm up, looking 0.2 rad down.
MOUNT = (0.05, 0.0, 0.02, 0.0, 0.2, 0.0)
STATES = "/bebop/states/ardrone3/PilotingState/FlyingStateChanged"
COMPRESSED = "/bebop/image_raw/compressed"
#: The mount an import records without --camera-extrinsics or /tf_static.
NO_MOUNT = "none (the camera at the body origin, looking along body x)"
CALIB = f"""image_width: {CAMERA.width_px}
image_height: {CAMERA.height_px}
camera_name: own_cam
camera_matrix:
  rows: 3
  cols: 3
  data: {list(K)}
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
"""


@dataclass(frozen=True)
class Bag:
    """One recording: what the bag holds and how it is imported.

    Attributes:
        name: Flight id (the bag's name).
        label, split: The object and the dataset split given to ``data add``.
        kind: ``ros1``, ``sqlite3`` or ``mcap`` (:data:`tests.io.bagkit.KINDS`).
        encoding: A raw ``sensor_msgs/Image`` encoding, or ``jpeg`` (``CompressedImage``).
        image_topic: Where the frames are.
        poses: ``odom`` (``/bebop/odom``) or ``tf`` (``/tf``, ``odom -> base_link``).
        camera: ``info`` (``CameraInfo`` beside the image topic), ``yaml``
            (``--intrinsics``) or ``none`` (unknown intrinsics).
        mount: Lever arm and roll-pitch-yaw of the camera in the body, or None (identity).
        frames: Frames in the flight.
        drift: A drifting lateral sweep in front of the object (for ``avlogs grid``)
            instead of views around it.
        flags: Extra ``avlogs import`` flags.
    """

    name: str
    label: str
    split: str
    kind: str
    encoding: str
    image_topic: str = "/bebop/image_raw"
    poses: str = "odom"
    camera: str = "info"
    mount: tuple[float, ...] | None = None
    frames: int = 6
    drift: bool = False
    flags: tuple[str, ...] = ()


BAGS = (
    Bag("pen-01", "pen", "train", "ros1", "rgb8"),
    Bag(
        "box-01",
        "box",
        "train",
        "sqlite3",
        "bgr8",
        image_topic="/drone/cam/image_raw",
        poses="tf",
        flags=("--tf-frames", "odom", "base_link"),
    ),
    Bag("circle-01", "circle", "train", "mcap", "mono8", camera="yaml"),
    Bag(
        "rectangle-01",
        "rectangle",
        "train",
        "ros1",
        "bayer_rggb8",
        mount=MOUNT,
        flags=("--camera-extrinsics", ",".join(f"{v:g}" for v in MOUNT)),
    ),
    Bag("mug-01", "mug", "train", "sqlite3", "jpeg", image_topic=COMPRESSED),
    Bag("pen-02", "pen", "val", "mcap", "jpeg", image_topic=COMPRESSED, frames=3),
    Bag("box-02", "box", "val", "ros1", "rgb8", frames=3),
    Bag("circle-02", "circle", "val", "sqlite3", "bgr8", frames=3),
    Bag("rectangle-02", "rectangle", "val", "mcap", "rgb8", frames=3),
    Bag("mug-02", "mug", "val", "ros1", "bayer_rggb8", frames=3),
    # A real flight in front of a test mug: no calibration, odometry drifting over a
    # 5x3 patch of 20-px cells with one corner never visited.
    Bag("mug-03", "mug", "test", "mcap", "rgb8", camera="none", frames=25, drift=True),
)
#: The lattice of the drifting flight: 2 paper steps of 10 px per cell.
STEP_MULTIPLE = 2
EPISODES = 6


# -- rendering and bag writing --------------------------------------------------------------


def mosaic(rgb: np.ndarray, pattern: str) -> np.ndarray:
    """The Bayer mosaic of an RGB image; ``pattern`` names the 2x2 cell row by row."""
    out = np.empty(rgb.shape[:2], np.uint8)
    channel = {"r": 0, "g": 1, "b": 2}
    for (dy, dx), c in zip(((0, 0), (0, 1), (1, 0), (1, 1)), pattern, strict=True):
        out[dy::2, dx::2] = rgb[dy::2, dx::2, channel[c]]
    return out


def raw_image(rgb: np.ndarray, encoding: str) -> tuple[np.ndarray, int]:
    """The message data of an ``H x W x 3`` RGB frame in ``encoding``, and its step."""
    w = rgb.shape[1]
    if encoding == "rgb8":
        return rgb, 3 * w
    if encoding == "bgr8":
        return rgb[:, :, ::-1], 3 * w
    if encoding == "mono8":
        return cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY), w
    assert encoding.startswith("bayer_")
    return mosaic(rgb, encoding[6:10]), w


def standoff_m(extent_m: float) -> float:
    """The distance at which the object's largest dimension spans :data:`TARGET_PX`."""
    return CAMERA.fx_px * extent_m / TARGET_PX


def camera_poses(bag: Bag, extent_m: float, azimuth: float, pitch: float) -> list[Pose]:
    """The true optical-frame camera pose of every frame (world: the object at 0)."""
    rng = np.random.default_rng([len(bag.name), bag.frames, int(bag.drift)])
    z = standoff_m(extent_m)
    ahead = np.array(
        [math.cos(pitch) * math.cos(azimuth), math.cos(pitch) * math.sin(azimuth), math.sin(pitch)]
    )
    eye0 = z * ahead
    if not bag.drift:  # hover around the object, looking near it
        poses = []
        for _ in range(bag.frames):
            eye = eye0 * rng.uniform(0.9, 1.1) + rng.normal(0.0, 0.04 * z, 3)
            target = rng.normal(0.0, 0.08 * extent_m, 3)
            poses.append(pose_from_rotation(eye, look_at_rotation(eye, target)))
        return poses
    rot = look_at_rotation(eye0, np.zeros(3))
    u, v, n = rot[:, 0], rot[:, 1], rot[:, 2]
    cell = STEP_MULTIPLE * 10.0 * z / CAMERA.fx_px
    path = [
        (a, b)
        for b in (-1.0, 0.0, 1.0)
        for a in np.linspace(-2.2, 2.2, 9) * (1 if b != 0 else -1)
        if not (a > 1.5 and b > 0.5)  # a corner the UAV never reached: a hole
    ]
    assert len(path) == bag.frames
    poses = []
    for a, b in path:
        da, db = rng.normal(0.0, 0.12, 2)
        eye = eye0 + cell * ((a + da) * u + (b + db) * v) + rng.normal(0.0, 0.01 * z) * n
        poses.append(pose_from_rotation(eye, rot))
    return poses


def body_pose(camera: Pose, mount: tuple[float, ...] | None) -> Pose:
    """The body pose (x forward, y left, z up) whose camera is at ``camera``:
    ``T_world_body = T_world_optical ∘ (T_body_mount ∘ B2O)⁻¹`` (docs/format.md)."""
    m = Rigid.from_xyz_rpy(*mount) if mount else Rigid()
    optical_in_body = m.compose(Rigid(rotation_xyzw=BODY_TO_OPTICAL_XYZW))
    b = Rigid(camera.position_m, camera.orientation_xyzw).compose(optical_in_body.inverse())
    return Pose(b.translation_m, b.rotation_xyzw)


@dataclass
class Recording:
    """A bag written for the test and the truth it was made from."""

    bag: Bag
    source: Path
    images_rgb: list[np.ndarray]
    poses: list[Pose]
    standoff_m: float


def record(bag: Bag, index: int, folder: Path) -> Recording:
    """Render ``bag``'s frames in a scene of its own and write them as a real bag."""
    instance = build_instance(bag.label, index, 100 + index)
    scene = build_scene(instance, 200 + index, CAMERA, SceneConfig(shadow_size_px=256))
    poses = camera_poses(bag, instance.extent_m, scene.azimuth_rad, scene.pitch_rad)
    with SceneRenderer(scene, CAMERA) as renderer:
        images = [renderer.render(p) for p in poses]
    w, h = CAMERA.width_px, CAMERA.height_px
    with BagWriter(bag.kind, folder, bag.name) as w_:
        if bag.encoding == "jpeg":
            img = w_.conn(bag.image_topic, "sensor_msgs/msg/CompressedImage")
        else:
            img = w_.conn(bag.image_topic, "sensor_msgs/msg/Image")
        if bag.poses == "odom":
            pose_conn = w_.conn("/bebop/odom", "nav_msgs/msg/Odometry")
        else:
            pose_conn = w_.conn("/tf", "tf2_msgs/msg/TFMessage")
        info = None
        if bag.camera == "info":
            info_topic = bag.image_topic.rsplit("/", 1)[0] + "/camera_info"
            if bag.image_topic.startswith("/bebop/"):
                info_topic = "/bebop/camera_info"
            info = w_.conn(info_topic, "sensor_msgs/msg/CameraInfo")
        cmd = w_.conn("/bebop/cmd_vel", "geometry_msgs/msg/Twist")
        states = w_.conn(STATES, FLYING_STATE, raw_def=FLYING_STATE_DEF)
        for i, (rgb, pose) in enumerate(zip(images, poses, strict=True)):
            t = T0 + i * DT
            if bag.encoding == "jpeg":
                ok, buf = cv2.imencode(".jpg", rgb[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, 95])
                assert ok
                w_.write(img, t, w_.compressed(t, buf.tobytes()))
            else:
                data, step = raw_image(rgb, bag.encoding)
                w_.write(img, t, w_.image(t, data, bag.encoding, w, h, step))
            body = body_pose(pose, bag.mount)
            if bag.poses == "odom":
                w_.write(pose_conn, t, w_.odom(t, body.position_m, body.orientation_xyzw))
            else:  # the body's transform among others of the tree
                w_.write(
                    pose_conn,
                    t,
                    w_.tf(
                        (t, "map", "odom", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
                        (t, "odom", "base_link", body.position_m, body.orientation_xyzw),
                    ),
                )
            if info is not None:
                w_.write(info, t, w_.camera_info(t, w, h, K, (0.0,) * 5))
            w_.write(cmd, t, w_.twist((0.1, 0.0, 0.0)))
            w_.write(states, t, w_.raw_state())
    return Recording(bag, w_.source, images, poses, standoff_m(instance.extent_m))


def states_only(folder: Path) -> Path:
    """What bebop_autonomy records without the camera: commands, events and states."""
    with BagWriter("mcap", folder, "states") as bag:
        cmd = bag.conn("/bebop/cmd_vel", "geometry_msgs/msg/Twist")
        takeoff = bag.conn("/bebop/takeoff", "std_msgs/msg/Empty")
        land = bag.conn("/bebop/land", "std_msgs/msg/Empty")
        states = bag.conn(STATES, FLYING_STATE, raw_def=FLYING_STATE_DEF)
        bag.write(takeoff, T0, bag.empty())
        for i in range(4):
            bag.write(cmd, T0 + i * DT, bag.twist((0.0, 0.1 * i, 0.0)))
            bag.write(states, T0 + i * DT, bag.raw_state())
        bag.write(land, T0 + 4 * DT, bag.empty())
    return bag.source


# -- the path -------------------------------------------------------------------------------


@dataclass
class OwnData:
    """Everything the path wrote and printed."""

    tmp: Path
    recordings: dict[str, Recording]
    imports: dict[str, dict[str, Any]] = field(default_factory=dict)
    infos: dict[str, dict[str, Any]] = field(default_factory=dict)
    out: dict[str, str] = field(default_factory=dict)
    err: dict[str, str] = field(default_factory=dict)


def cli(data: OwnData, step: str, *args: str | Path) -> str:
    """Run ``avlogs ARGS`` in this process; require exit 0; keep and return stdout.

    A string argument is split on spaces (``"--preset tiny"``); a path is one argument.
    """
    argv = [a for arg in args for a in (arg.split() if isinstance(arg, str) else [str(arg)])]
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    assert code == 0, f"avlogs {' '.join(argv)} exited {code}:\n{err.getvalue()}"
    data.out[step], data.err[step] = out.getvalue(), err.getvalue()
    return out.getvalue()


@pytest.fixture(scope="module")
def own_data(tmp_path_factory: pytest.TempPathFactory) -> OwnData:
    """Run docs/own-data.md's path once: bags → import → info → manifest → train → eval →
    grid → manifest → replay → report."""
    tmp = tmp_path_factory.mktemp("own-data")
    bags, real = tmp / "bags", tmp / "data" / "real"
    real.mkdir(parents=True)
    calib = tmp / "own_cam.yaml"
    calib.write_text(CALIB)
    recs = {b.name: record(b, i + 1, bags) for i, b in enumerate(BAGS)}
    data = OwnData(tmp, recs)

    for name, rec in recs.items():
        bag, out = rec.bag, real / f"{name}.mcap"
        flags: list[str | Path] = [" ".join(bag.flags)]
        if bag.camera == "yaml":
            flags += ["--intrinsics", calib]
        flags.append(f"--id {name} --label {bag.label} --json")
        report = cli(data, f"import {name}", "import", rec.source, "--out", out, *flags)
        data.imports[name] = json.loads(report)
        data.infos[name] = json.loads(cli(data, f"info {name}", "info --json", out))
    cli(data, "info text", "info", real / "mug-03.mcap")
    states = tmp / "data" / "states.mcap"
    data.imports["states"] = json.loads(
        cli(data, "import states", "import", states_only(bags), "--out", states, "--json")
    )

    manifest, root = tmp / "own.yaml", tmp / "data"
    into = ("--manifest", manifest, "--root", root)
    for split in ("train", "val", "test"):
        for name, rec in recs.items():
            if rec.bag.split == split:
                given = f"--label {rec.bag.label} --instance {name} --split {split}"
                cli(data, f"add {name}", "data add", real / f"{name}.mcap", *into, given)
    cli(data, "verify", "data verify", *into)

    run = tmp / "runs" / "own"
    tiny = "--preset tiny --threads 1 --quiet --json"
    cli(data, "train", "train", *into, "--out", run, "--cache-dir", tmp / "cache", tiny)
    cli(data, "eval", "eval --mode offline --quiet --json --run", run)

    grid = real / "mug-03-grid.mcap"
    fx = f"--fx {CAMERA.fx_px} --fy {CAMERA.fy_px}"  # the flight's intrinsics are unknown
    lattice = f"--standoff-m {recs['mug-03'].standoff_m:.4f} --step-multiple {STEP_MULTIPLE}"
    cli(data, "grid", "grid", real / "mug-03.mcap", "--out", grid, lattice, fx, "--json")
    test = "--id mug-03-grid --instance mug-03 --split test"
    cli(data, "add grid", "data add", grid, *into, test)
    cli(data, "verify 2", "data verify", *into)

    replay = f"--mode passive,active --episodes-per-grid {EPISODES} --tolerance 0.5 --quiet --json"
    results = tmp / "results"
    cli(data, "replay", "replay --run", run, *into, "--out", results / "own", replay)
    by_file = ("--flights", grid, "--out", results / "flights")
    cli(data, "replay flights", "replay --run", run, *by_file, replay)
    cli(data, "report", "report", results / "own", "--out", tmp / "report", "--bootstrap 100")
    return data


# -- what it wrote --------------------------------------------------------------------------


def _frames_bgr(path: Path) -> list[np.ndarray]:
    return [f.image for f in open_flight(path).iter_frames(pose_topic=None)]


def test_import_keeps_frames_poses_and_cameras(own_data: OwnData) -> None:
    """Every bag becomes a flight with its own frames, camera and camera poses."""
    root = own_data.tmp / "data" / "real"
    for name, rec in own_data.recordings.items():
        bag, report, info = rec.bag, own_data.imports[name], own_data.infos[name]
        n = bag.frames
        assert report["format"] == ("rosbag1" if bag.kind == "ros1" else "rosbag2")
        assert report["imported"][schema.TOPIC_IMAGE] == n
        assert report["imported"][schema.TOPIC_POSE] == n
        assert report["imported"][schema.TOPIC_CMD_VEL] == n
        assert [s[0] for s in report["skipped"]] == [STATES]  # lowercase constants: skipped
        assert (info["flight_id"], info["label"], info["source"]) == (name, bag.label, "import")
        assert (info["kind"], info["frames"], info["pose_coverage"]) == ("free-flight", n, 1.0)
        flight = open_flight(root / f"{name}.mcap")
        meta = flight.meta
        assert meta is not None and meta.source is FlightSource.IMPORT
        assert meta.extra["source_format"] == report["format"]
        assert meta.extra["source_file"] == rec.source.name
        camera = meta.camera
        if bag.camera == "none":
            assert camera == CameraModel.unknown(CAMERA.width_px, CAMERA.height_px)
            assert report["camera"].startswith("unknown intrinsics (no CameraInfo")
            assert flight.summary.topic(schema.TOPIC_CAMERA_INFO) is None
        else:
            assert camera == CAMERA, name
            origin = "intrinsics file own_cam.yaml" if bag.camera == "yaml" else "CameraInfo on"
            assert report["camera"].startswith(origin)
        mount = json.loads(meta.extra["camera_mount"])
        assert mount["source"] == ("--camera-extrinsics" if bag.mount else NO_MOUNT)
        assert mount["xyz_rpy"] == pytest.approx(bag.mount or (0.0,) * 6, abs=1e-9)
        # The recorded camera pose is the one the frame was rendered from.
        track = flight.read_poses()
        for i, want in enumerate(rec.poses):
            assert tuple(track.positions_m[i]) == pytest.approx(want.position_m, abs=1e-9)
            q, w = track.orientations_xyzw[i], np.asarray(want.orientation_xyzw)
            assert abs(float(q @ w)) == pytest.approx(1.0, abs=1e-9), name
        # The frames are the rendered ones, whatever the encoding (JPEG 95, demosaicing).
        for got, rgb in zip(_frames_bgr(root / f"{name}.mcap"), rec.images_rgb, strict=True):
            want = rgb[:, :, ::-1].astype(int)
            if bag.encoding == "mono8":
                want = np.repeat(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)[:, :, None], 3, 2)
            assert got.shape == (CAMERA.height_px, CAMERA.width_px, 3)
            assert np.abs(got.astype(int) - want).mean() < 6.0, (name, bag.encoding)
    text = own_data.out["info text"]
    assert "camera:        214x120, intrinsics unknown (no calibration in the log)" in text
    states = own_data.imports["states"]
    assert states["imported"] == {
        schema.TOPIC_CMD_VEL: 4,
        schema.TOPIC_LAND: 1,
        schema.TOPIC_TAKEOFF: 1,
    }
    assert states["skipped"] == [[STATES, FLYING_STATE, 4, "not an imported topic"]]


def test_from_bags_to_a_report(own_data: OwnData) -> None:
    """The manifest, the run, the offline eval, the grid, the replays and the report."""
    tmp = own_data.tmp
    manifest = load_manifest(tmp / "own.yaml")
    assert manifest.root == "data"  # --root inside the manifest's folder: kept relative
    assert manifest.classes == ("pen", "box", "circle", "rectangle", "mug")
    by_id = {e.flight_id: e for e in manifest.entries}
    assert list(by_id) == [b.name for b in BAGS] + ["mug-03-grid"]
    for b in BAGS:
        e = by_id[b.name]
        assert (e.label, e.instance, e.split.value, e.kind) == (
            b.label,
            b.name,
            b.split,
            FlightKind.FREE_FLIGHT,
        )
        assert (e.source, e.seed, e.params, e.frames) == (FlightSource.IMPORT, None, {}, b.frames)
        assert e.sha256 and e.path == f"real/{b.name}.mcap"
    grid_entry = by_id["mug-03-grid"]
    assert (grid_entry.kind, grid_entry.split.value, grid_entry.instance, grid_entry.label) == (
        FlightKind.GRID_SCAN,
        "test",
        "mug-03",
        "mug",
    )
    n_frames = sum(b.frames for b in BAGS)
    assert own_data.out["verify"].endswith(
        f"{len(BAGS)} flights, {n_frames} frames under {tmp / 'data'}: OK\n"
    )
    assert own_data.out["verify 2"].strip().endswith(": OK")

    summary = json.loads(own_data.out["train"])
    train_frames = sum(b.frames for b in BAGS if b.split == "train")
    val_frames = sum(b.frames for b in BAGS if b.split == "val")
    assert (summary["epochs"], summary["train_frames"]) == (2, train_frames)
    assert summary["val_frames"] == val_frames
    config = json.loads((tmp / "runs" / "own" / "config.json").read_text())
    assert config["model"]["class_names"] == list(manifest.classes)
    assert config["data"]["val_source"] == "manifest"
    assert config["data"]["flights"]["test"] == ["mug-03"]  # free flights only: not the grid
    offline = json.loads(own_data.out["eval"])
    assert offline["n"] == BAGS[-1].frames and offline["split"] == "test"

    rec = json.loads(own_data.out["grid"])
    g = rec["grid"]
    z = own_data.recordings["mug-03"].standoff_m
    assert g["spacing_m"] == pytest.approx(STEP_MULTIPLE * 10 * z / CAMERA.fx_px, rel=1e-3)
    assert rec["cells_with_views"] + rec["holes"] == rec["cells"]
    assert rec["holes"] > 0 and rec["duplicates"] > 0 and rec["unmatched_frames"] == 0
    assert (rec["fx_px"], rec["fy_px"]) == (CAMERA.fx_px, CAMERA.fy_px)
    gridded = open_flight(tmp / "data" / "real" / "mug-03-grid.mcap").meta
    assert gridded is not None and gridded.kind is FlightKind.GRID_SCAN
    assert (gridded.label, gridded.extra["binned_from"]) == ("mug", "mug-03")
    # --fx on unknown intrinsics: the principal point is the image centre.
    assert gridded.camera == CameraModel(214, 120, CAMERA.fx_px, CAMERA.fy_px, 107.0, 60.0)

    replay = json.loads(own_data.out["replay"])
    rows = {r["mode"]: r for r in replay["summary"]}
    assert set(rows) == {"passive", "active"}
    assert all(r["episodes"] == EPISODES for r in rows.values())
    assert rows["passive"]["moves"] == 0
    table = pd.read_parquet(tmp / "results" / "own" / "results.parquet")
    assert len(table) == 2 * EPISODES and set(table["label"]) == {"mug"}
    # The same grid named with --flights gives the same episodes.
    by_file = pd.read_parquet(tmp / "results" / "flights" / "results.parquet")
    pd.testing.assert_frame_equal(table, by_file)

    assert own_data.out["report"].strip() == f"report: {tmp / 'report' / 'report.html'}"
    report = json.loads((tmp / "report" / "summary.json").read_text())
    acc = {r["mode"]: r for r in report["accuracy"]}
    assert list(acc) == ["offline", "passive", "active"]
    assert acc["offline"]["samples"] == BAGS[-1].frames
    assert acc["passive"]["samples"] == acc["active"]["samples"] == EPISODES
    assert acc["passive"]["flights"] == acc["active"]["flights"] == 1
    assert report["class_names"] == list(manifest.classes)
    assert "active - passive" in report["comparisons"]
    assert (tmp / "report" / "report.md").stat().st_size > 0


def test_replay_decodes_views_as_training_did(own_data: OwnData) -> None:
    config = json.loads((own_data.tmp / "results" / "own" / "config.json").read_text())
    # 214x120 frames and a 214x120 CNN input: decoded at full size, as in training (an
    # 856x480 frame would be decoded at 1/4).
    assert set(config["decode_scales"].values()) == {1}
