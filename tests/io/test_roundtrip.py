"""Write a flight → read it back → equal; by our reader and three independent readers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory as Ros2DecoderFactory
from rosbags.highlevel import AnyReader

from avlogs.io import decode_image, make_rosbag2_folder, open_flight, schema
from avlogs.io.codec import CdrDecoderFactory
from avlogs.types import FlightKind

from ..conftest import DT_NS, T0_NS


def test_roundtrip_frames_poses_commands_metadata(make_flight):
    wf = make_flight(n=12)
    flight = open_flight(wf.path)
    assert flight.meta == wf.meta
    assert flight.meta.kind is FlightKind.GRID_SCAN
    assert flight.meta.grid == wf.meta.grid
    frames = list(flight.iter_frames())
    assert [f.stamp_ns for f in frames] == wf.stamps_ns
    assert [f.log_time_ns for f in frames] == wf.stamps_ns
    assert [f.index for f in frames] == list(range(12))
    for f, jpeg, pose in zip(frames, wf.jpegs, wf.poses, strict=True):
        assert f.data == jpeg
        assert np.array_equal(f.image, decode_image(jpeg))
        assert f.pose == pose
        assert f.pose_dt_ns == 0
    cmds = list(flight.iter_messages([schema.TOPIC_CMD_VEL, schema.TOPIC_STEP_CMD]))
    assert len(cmds) == 24
    twist = next(m for t, _, m in cmds if t == schema.TOPIC_CMD_VEL)
    assert (twist.linear.x, twist.linear.y, twist.angular.z) == (0.1, 0.0, 0.0)
    step = next(m for t, _, m in cmds if t == schema.TOPIC_STEP_CMD)
    assert (step.vector.x, step.vector.y, step.header.frame_id) == (1.0, -2.0, schema.FRAME_IMAGE)
    (info,) = [m for _, _, m in flight.iter_messages([schema.TOPIC_CAMERA_INFO])]
    assert (info.width, info.height) == (856, 480)
    assert info.k[0] == pytest.approx(flight.meta.camera.fx_px)


def test_summary_without_reading_messages(make_flight):
    wf = make_flight(n=5)
    s = open_flight(wf.path).summary
    counts = {t.topic: (t.count, t.msgtype) for t in s.topics}
    assert counts[schema.TOPIC_IMAGE] == (5, schema.TYPE_COMPRESSED_IMAGE)
    assert counts[schema.TOPIC_POSE] == (5, schema.TYPE_POSE_STAMPED)
    assert counts[schema.TOPIC_CAMERA_INFO] == (1, schema.TYPE_CAMERA_INFO)
    assert s.start_ns == T0_NS and s.end_ns == T0_NS + 4 * DT_NS
    assert s.duration_s == pytest.approx(0.4)
    assert s.profile == "ros2"


def test_chunks_bounded_and_uncompressed(make_flight):
    wf = make_flight(n=40)  # 40 frames of ~23 kB in 256 KiB chunks
    with open(wf.path, "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None
    biggest = max(len(j) for j in wf.jpegs) + 1024
    total = sum(ci.uncompressed_size for ci in summary.chunk_indexes)
    assert len(summary.chunk_indexes) >= total // (256 * 1024 + biggest) >= 3
    for ci in summary.chunk_indexes:
        assert ci.compression == ""  # JPEG is never ZSTD-compressed
        assert ci.uncompressed_size <= 256 * 1024 + biggest  # a crash loses at most a chunk


def test_frame_at_by_log_time(make_flight):
    wf = make_flight(n=12)
    flight = open_flight(wf.path)
    f = flight.frame_at(wf.stamps_ns[7])
    assert f.data == wf.jpegs[7]
    assert f.pose == wf.poses[7]


def test_frame_at_missing_time_is_clear_error(make_flight):
    from avlogs.errors import LogError

    wf = make_flight(n=3)
    with pytest.raises(
        LogError, match=r"No frame on '/camera/image/compressed' .* has log time 5 ns"
    ):
        open_flight(wf.path).frame_at(5)


@pytest.mark.parametrize("scale", [1, 2, 4, 8])
@pytest.mark.parametrize("grey", [False, True])
def test_reduced_scale_decode(make_flight, scale, grey):
    wf = make_flight(n=2)
    (f, _) = list(open_flight(wf.path).iter_frames(scale=scale, grey=grey))
    h, w = -(-480 // scale), -(-856 // scale)
    assert f.image.shape == ((h, w) if grey else (h, w, 3))


def test_mcap_reader_with_ros2_decoder_reads_everything(make_flight):
    """The mcap reader + mcap-ros2-support's own decoder (independent of rosbags)."""
    wf = make_flight(n=6)
    with open(wf.path, "rb") as f:
        reader = make_reader(f, decoder_factories=[Ros2DecoderFactory()])
        n, images = 0, []
        for _, channel, _, msg in reader.iter_decoded_messages():
            n += 1
            if channel.topic == schema.TOPIC_IMAGE:
                images.append(bytes(msg.data))
                assert msg.format == "jpeg"
            if channel.topic == schema.TOPIC_POSE:
                assert msg.pose.position.z == -1.0
        assert images == wf.jpegs
        assert n == open_flight(wf.path).summary.message_count


def test_rosbags_anyreader_reads_everything(make_flight, tmp_path: Path):
    wf = make_flight(n=6)
    bag = make_rosbag2_folder(wf.path, tmp_path / "bag")
    with AnyReader([bag]) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        assert topics[schema.TOPIC_IMAGE] == schema.TYPE_COMPRESSED_IMAGE
        images = []
        n = 0
        for conn, _, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            n += 1
            if conn.topic == schema.TOPIC_IMAGE:
                images.append(msg.data.tobytes())
        assert images == wf.jpegs
        assert n == open_flight(wf.path).summary.message_count


def test_our_codec_and_mcap_ros2_agree_on_every_message(make_flight):
    """rosbags' typestore (our codec) and mcap-ros2-support decode identical values."""
    wf = make_flight(n=3)
    ours, theirs = CdrDecoderFactory(), Ros2DecoderFactory()
    with open(wf.path, "rb") as f:
        for schema_, channel, message in make_reader(f).iter_messages():
            a = ours.decoder_for(channel.message_encoding, schema_)(message.data)
            b = theirs.decoder_for(channel.message_encoding, schema_)(message.data)
            assert a.header.stamp.sec == b.header.stamp.sec if hasattr(a, "header") else True
            if channel.topic == schema.TOPIC_POSE:
                assert a.pose.orientation.z == b.pose.orientation.z
            if channel.topic == schema.TOPIC_IMAGE:
                assert a.data.tobytes() == bytes(b.data)
