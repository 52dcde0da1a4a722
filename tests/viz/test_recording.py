"""Recordings of real simulated flights and replayed episodes, verified and read back."""

from __future__ import annotations

import json
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from avlogs.errors import LogFormatError, ViewError
from avlogs.io import FlightWriter, encode_jpeg, open_flight, schema
from avlogs.types import FlightKind, FlightMeta, FlightSource, Pose
from avlogs.viz import ViewConfig, entities, log_flight, record_flights, viewer_available
from avlogs.viz import sinks as sinks_mod
from tests.viz.conftest import read_rows, read_rrd, verify

E = entities


def _one(path: Path):
    stores = read_rrd(path)
    assert len(stores) == 1
    return next(iter(stores.items()))


def test_episode_recording(episodes, tmp_path):
    ep = episodes[0]
    flight = open_flight(ep)
    n = flight.summary.topic(schema.TOPIC_IMAGE).count
    warned: list[str] = []
    res = record_flights([ep], tmp_path / "ep.rrd", warn=warned.append)
    assert warned == [] and res.out == tmp_path / "ep.rrd" and not res.spawned
    (rec,) = res.recordings
    assert (rec.frames, rec.steps, rec.perceived, rec.missing) == (n, n, n, ())
    verify(res.out)
    rid, store = _one(res.out)
    assert rid == flight.meta.flight_id == rec.recording_id
    for entity in (E.RGB, E.MASK, E.SALIENCY, E.REGIONS, E.CAMERA, E.REGION, E.STEP_CMD):
        assert store.logged_steps("/" + entity) == list(range(n)), entity
    for entity in (E.WORLD, E.OBJECT, E.GRID, E.IMAGE, E.CENTRE, E.TRAJECTORY):
        assert store.steps["/" + entity] and None in store.steps["/" + entity], entity
    # The JPEGs are passed through unchanged.
    frames = [f.data for f in flight.iter_frames(decode=False)]
    blobs = store.columns["/" + E.RGB]["EncodedImage:blob"]
    assert [bytes(b[0]) for b in blobs] == frames
    # One series per class, the threshold beside them, the decision on the last step.
    (probs,) = [m for _, _, m in flight.iter_messages([schema.TOPIC_PROBABILITIES])][:1]
    classes = probs.layout.dim[0].label.split(",")
    for name in classes:
        assert store.logged_steps("/" + E.probability_path(name)) == list(range(n)), name
    assert store.logged_steps("/" + E.THRESHOLD) == list(range(n))
    assert store.columns["/" + E.THRESHOLD]["Scalars:scalars"][-1] == [pytest.approx(0.3)]
    assert store.logged_steps("/" + E.DECISION) == [n - 1]
    texts = [t for (t,) in store.columns["/" + E.LOG]["TextLog:text"]]
    (decision,) = [m for _, _, m in flight.iter_messages([schema.TOPIC_DECISION])]
    d = json.loads(decision.data)
    assert any(t.startswith(f"decision: {d['predicted']} with p=") for t in texts)
    assert any("episode of a mug" in t and "threshold 0.3" in t for t in texts)
    # Executed moves are drawn when the step moved (others are cleared).
    exec_steps = store.logged_steps("/" + E.STEP_EXEC)
    assert exec_steps == list(range(n))


def test_many_flights_in_one_file(episodes, sim_flights, tmp_path):
    paths = [*episodes, sim_flights["mug-grid"], sim_flights["pen-free"], episodes[0]]
    lines: list[str] = []
    res = record_flights(paths, tmp_path / "new" / "all.rrd", progress=lines.append)
    verify(res.out)
    stores = read_rrd(res.out)
    ids = [r.recording_id for r in res.recordings]
    assert ids[-1] == f"{ids[0]}-2"  # the same flight twice gets a distinct id
    assert sorted(stores) == sorted(ids) and len(lines) == len(paths)
    grid = stores["mug-grid"]
    assert grid.logged_steps("/" + E.RGB) == list(range(35))
    assert "/" + E.probability_path("mug") not in grid.steps  # a grid scan has none
    assert [p.name for p in res.out.parent.iterdir()] == ["all.rrd"]  # no parts left


def test_no_perception_every_n(sim_flights, tmp_path):
    cfg = ViewConfig(perception=False, every=4)
    res = record_flights([sim_flights["mug-grid"]], tmp_path / "g.rrd", cfg)
    verify(res.out)
    _, store = _one(res.out)
    assert store.logged_steps("/" + E.RGB) == list(range(0, 35, 4))
    assert res.recordings[0].steps == math.ceil(35 / 4) and res.recordings[0].perceived == 0
    assert "/" + E.MASK not in store.steps or store.logged_steps("/" + E.MASK) == []
    assert "/" + E.SALIENCY not in store.steps


def _bare_episode(src: Path, path: Path) -> Path:
    """An episode that kept only its images and poses (no perception topics)."""
    flight = open_flight(src)
    with FlightWriter(path, flight.meta) as w:
        for f in flight.iter_frames(decode=False):
            w.add_frame(f.log_time_ns, f.data)
            w.add_pose(f.log_time_ns, f.pose or Pose((0.0, 0.0, 0.0)))
    return path


def test_episode_without_perception_data(episodes, tmp_path):
    bare = _bare_episode(episodes[0], tmp_path / "bare.mcap")
    warned: list[str] = []
    res = record_flights([bare], tmp_path / "bare.rrd", warn=warned.append)
    verify(res.out)
    (text,) = warned
    assert "bare.mcap is an episode without perception data: it lacks" in text
    assert "/avlogs/probabilities (class probabilities)" in text and "(decision)" in text
    assert res.recordings[0].missing == (text,) and res.warnings == (text,)
    _, store = _one(res.out)
    n = open_flight(bare).summary.topic(schema.TOPIC_IMAGE).count
    assert store.logged_steps("/" + E.RGB) == list(range(n))  # images still there
    log = store.columns["/" + E.LOG]
    assert [text] in log["TextLog:text"]
    assert log["TextLog:level"][log["TextLog:text"].index([text])] == ["WARN"]


def test_flight_without_poses_is_shown_with_a_note(tmp_path, episodes):
    flight = open_flight(episodes[0])
    path = tmp_path / "nopose.mcap"
    meta = FlightMeta("nopose", "mug", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(path, meta) as w:
        for f in flight.iter_frames(decode=False):
            w.add_frame(f.log_time_ns, f.data)
    warned: list[str] = []
    res = record_flights([path], tmp_path / "n.rrd", warn=warned.append)
    verify(res.out)
    assert warned == ["nopose.mcap has no poses on '/camera/pose'; the 3D view shows no camera"]


def test_not_a_flight(tmp_path):
    bad = tmp_path / "notes.mcap"
    bad.write_text("hello")
    with pytest.raises(LogFormatError, match=r"notes\.mcap is not an MCAP file"):
        record_flights([bad], tmp_path / "x.rrd")
    assert not (tmp_path / "x.rrd").exists()


def test_flight_without_frames(tmp_path):
    path = tmp_path / "poses.mcap"
    with FlightWriter(path, FlightMeta("p", "mug", FlightKind.FREE_FLIGHT, FlightSource.SIM)) as w:
        w.add_pose(1, Pose((0.0, 0.0, 1.0)))
    with pytest.raises(ViewError, match=r"poses\.mcap has no camera frames: topic "):
        record_flights([path], tmp_path / "x.rrd")
    with pytest.raises(ViewError, match=r"has type 'geometry_msgs/msg/PoseStamped'; expected"):
        record_flights([path], tmp_path / "x.rrd", ViewConfig(image_topic=schema.TOPIC_POSE))


def test_flight_with_zero_frames(tmp_path, episodes):
    flight = open_flight(episodes[0])
    # The summary of a log whose image channel holds no messages.
    topics = tuple(
        replace(t, count=0) if t.topic == schema.TOPIC_IMAGE else t for t in flight.summary.topics
    )
    zero = replace(flight, summary=replace(flight.summary, topics=topics))
    with pytest.raises(
        ViewError, match=r"has no frames on '/camera/image/compressed' \(0 messages"
    ):
        log_flight(None, zero)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"every": 0}, r"every must be >= 1 \(log every N-th frame\), got 0"),
        ({"decode_scale": 3}, r"decode_scale must be one of \(1, 2, 4, 8\), got 3"),
        ({"max_regions": -1}, r"max_regions must be >= 0, got -1"),
        ({"saliency_quality": 0}, r"saliency_quality must be a JPEG quality in 1\.\.100, got 0"),
        ({"application_id": ""}, r"application_id must be a non-empty name"),
    ],
)
def test_bad_config(kwargs, match):
    with pytest.raises(ViewError, match=match):
        ViewConfig(**kwargs)


def test_bad_outputs(episodes, tmp_path):
    with pytest.raises(ViewError, match=r"No flights to view"):
        record_flights([], tmp_path / "x.rrd")
    with pytest.raises(ViewError, match=r"x\.mp4 must end in \.rrd .* got suffix '\.mp4'"):
        record_flights(episodes, tmp_path / "x.mp4")
    (tmp_path / "d.rrd").mkdir()
    with pytest.raises(ViewError, match=r"d\.rrd is a directory"):
        record_flights(episodes, tmp_path / "d.rrd")
    (tmp_path / "file").write_text("")
    with pytest.raises(
        ViewError, match=r"Cannot write a recording in .*file: File exists\. Pass --out"
    ):
        record_flights(episodes, tmp_path / "file" / "x.rrd")
    with pytest.raises(ViewError, match=r"Nothing to write to: pass an output file"):
        record_flights(episodes, None)


def test_rerun_missing(episodes, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "rerun", None)
    monkeypatch.setitem(sys.modules, "rerun.blueprint", None)
    with pytest.raises(ViewError, match=r"rerun SDK is needed .* `pip install 'rerun-sdk"):
        record_flights(episodes[:1], tmp_path / "x.rrd")
    assert not (tmp_path / "x.rrd").exists()


def test_spawn_without_display(episodes, tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert viewer_available() == (False, "no display: neither DISPLAY nor WAYLAND_DISPLAY is set")
    cfg = ViewConfig(spawn=True, perception=False)
    with pytest.raises(ViewError, match=r"Cannot spawn a rerun viewer here \(no display"):
        record_flights(episodes[:1], None, cfg)
    warned: list[str] = []
    res = record_flights(episodes[:1], tmp_path / "s.rrd", cfg, warn=warned.append)
    assert not res.spawned and res.out.is_file()
    assert warned == [
        "cannot spawn a rerun viewer (no display: neither DISPLAY nor WAYLAND_DISPLAY is set);"
        f" saving to {tmp_path / 's.rrd'} only"
    ]
    verify(res.out)


def test_spawn_streams_and_saves(episodes, tmp_path, monkeypatch):
    import rerun as rr

    spawned: list[bool] = []
    stream = tmp_path / "grpc.rrd"  # stands in for the viewer's gRPC connection
    monkeypatch.setattr(sinks_mod, "viewer_available", lambda: (True, ""))
    monkeypatch.setattr(rr.RecordingStream, "spawn", lambda self, **kw: spawned.append(True))
    monkeypatch.setattr(rr, "GrpcSink", lambda: rr.FileSink(str(stream)))
    cfg = ViewConfig(spawn=True, perception=False)
    res = record_flights(episodes[:1], tmp_path / "both.rrd", cfg)
    assert res.spawned and spawned == [True]
    verify(res.out)
    verify(stream)
    res = record_flights(episodes[:1], None, cfg)
    assert res.spawned and res.out is None


def test_no_viewer_executable(monkeypatch, tmp_path):
    monkeypatch.setattr(sys, "executable", str(tmp_path / "python"))
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.setenv("DISPLAY", ":0")
    with pytest.raises(ViewError, match=r"`rerun` command-line tool is not beside"):
        sinks_mod.rerun_cli()
    assert viewer_available() == (False, "the `rerun` viewer executable is not installed")


def test_failed_merge(episodes, tmp_path, monkeypatch):
    monkeypatch.setattr(sinks_mod, "rerun_cli", lambda: Path("/bin/false"))
    cfg = ViewConfig(perception=False)
    with pytest.raises(ViewError, match=r"Merging 2 recordings into .*all\.rrd failed"):
        record_flights(episodes, tmp_path / "all.rrd", cfg)
    assert list(tmp_path.iterdir()) == []


def test_an_episode_without_moves_is_not_missing_perception_data(sim_flights, tmp_path):
    """A passive episode has probabilities and a decision but no moves: nothing to warn."""
    from avlogs.models import CnnConfig, FastClassifier, build_model
    from avlogs.perception import PerceptionConfig
    from avlogs.replay.engine import EpisodeConfig
    from avlogs.replay.episodes import save_episode
    from avlogs.replay.index import build_view_index
    from avlogs.replay.run import ReplayConfig, replay
    from avlogs.replay.views import ViewPerceiver

    cfg = ReplayConfig(mode="passive", episode=EpisodeConfig(threshold=0.3), episodes_per_grid=2)
    perceiver = ViewPerceiver(
        FastClassifier(build_model(CnnConfig(), seed=0)), PerceptionConfig(), "random-seed-0"
    )
    flight = open_flight(sim_flights["mug-grid"])
    _, grids = replay([flight.path], perceiver, cfg, cache_dir=tmp_path / "cache")
    ep = grids[0].episodes[0]
    assert ep.moves == 0
    path = save_episode(
        tmp_path / "passive.mcap",
        flight,
        build_view_index(flight),
        ep,
        perceiver.class_names,
        cfg,
        0,
    )
    warned: list[str] = []
    res = record_flights([path], tmp_path / "passive.rrd", warn=warned.append)
    verify(res.out)
    assert not any("without perception data" in w for w in warned), warned
    assert res.recordings[0].missing == ()


_JPEG = encode_jpeg(np.full((48, 64, 3), 128, dtype=np.uint8))


def _posed_flight(path: Path, backwards: bool = False) -> Path:
    """Frames with poses a few ms off their stamps, logged late, with a gap of frames that
    have no pose within tolerance (interpolated, nearest and no pose all occur)."""
    from avlogs.io.messages import build_pose_stamped

    meta = FlightMeta("posed", "box", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    period = 33_333_333
    with FlightWriter(path, meta) as w:
        late: list[tuple[int, Pose]] = []
        for i in range(24):
            t = 10**18 + i * period
            w.add_frame(t, _JPEG)
            if i % 3 != 2 and not 10 <= i <= 15:
                z = 0.1 * i / math.sqrt(1 + 0.01 * i * i)
                late.append((t + 5_000_000, Pose((0.01 * i, 0.002 * i, -1.0), (0.0, 0.0, z, 1.0))))
            if len(late) >= 3:  # logged after later frames
                if backwards:
                    late.reverse()
                for stamp, pose in late:
                    w.add_message(
                        schema.TOPIC_POSE,
                        schema.TYPE_POSE_STAMPED,
                        build_pose_stamped(stamp, pose),
                        t + 1,
                    )
                late = []
    return path


def test_camera_poses_are_the_readers_matched_poses(tmp_path):
    """One pass reads frames and poses; the poses logged are iter_frames' matched poses."""

    path = _posed_flight(tmp_path / "posed.mcap")
    frames = list(open_flight(path).iter_frames(decode=False))
    assert any(f.pose is None for f in frames)  # some have no pose within tolerance
    assert any(f.pose_dt_ns not in (None, 0) for f in frames)  # some interpolated
    res = record_flights([path], tmp_path / "p.rrd", ViewConfig(perception=False, every=2))
    verify(res.out)
    posed = [f for f in frames if f.pose is not None]
    logged = [f for f in posed if f.index % 2 == 0]
    rows = read_rows(res.out, "/" + E.CAMERA, "Transform3D:translation")
    assert [step for step, _ in rows] == [f.index for f in logged]
    f32 = np.float32
    assert [v for _, (v,) in rows] == [list(f32(f.pose.position_m)) for f in logged]
    rows = read_rows(res.out, "/" + E.CAMERA, "Transform3D:quaternion")
    assert [v for _, (v,) in rows] == [list(f32(f.pose.orientation_xyzw)) for f in logged]
    ((_, (strip,)),) = read_rows(res.out, "/" + E.TRAJECTORY, "LineStrips3D:strips")
    assert strip == [list(f32(f.pose.position_m)) for f in posed]


def test_bad_pose_topics(tmp_path):
    path = _posed_flight(tmp_path / "back.mcap", backwards=True)
    with pytest.raises(LogFormatError, match=r"Pose topic '/camera/pose' in .*back\.mcap has non"):
        record_flights([path], tmp_path / "x.rrd")
    cfg = ViewConfig(pose_topic=schema.TOPIC_IMAGE, perception=False)
    with pytest.raises(
        LogFormatError,
        match=r"Pose topic '/camera/image/compressed' in .*back\.mcap has type 'sensor_msgs/msg/"
        r"CompressedImage'; expected one of \['geometry_msgs/msg/PoseStamped', 'nav_msgs/msg/"
        r"Odometry'\]\. Pass --pose-topic",
    ):
        record_flights([path], tmp_path / "x.rrd", cfg)
    assert not (tmp_path / "x.rrd").exists()
