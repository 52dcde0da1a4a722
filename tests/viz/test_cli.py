"""``avlogs view``: exit codes, output lines, flags reaching the config."""

from __future__ import annotations

import sys

from avlogs.cli.main import EXIT_ERROR, main
from tests.viz.conftest import read_rrd, verify


def test_view_writes_a_recording(episodes, capsys, tmp_path):
    out = tmp_path / "v.rrd"
    assert main(["view", *map(str, episodes), "--out", str(out)]) == 0
    cap = capsys.readouterr()
    assert f"wrote {out}: 2 recording(s)," in cap.out
    assert cap.err.count("with perception layers") == 2  # one progress line per flight
    verify(out)
    assert len(read_rrd(out)) == 2


def test_view_quiet_no_perception_every(sim_flights, capsys, tmp_path):
    out = tmp_path / "g.rrd"
    args = ["view", str(sim_flights["mug-grid"]), "--out", str(out), "--quiet"]
    assert main([*args, "--no-perception", "--every", "10"]) == 0
    cap = capsys.readouterr()
    assert cap.out == "" and cap.err == ""
    (store,) = read_rrd(out).values()
    assert store.logged_steps("/world/camera/image/rgb") == [0, 10, 20, 30]
    assert "/world/camera/image/saliency" not in store.steps


def test_view_errors(episodes, capsys, tmp_path, monkeypatch):
    ep = str(episodes[0])
    assert main(["view", ep]) == EXIT_ERROR
    assert "error: Nothing to write to: pass an output file (--out FILE.rrd)" in (
        capsys.readouterr().err
    )
    assert main(["view", ep, "--out", str(tmp_path / "x.rrd"), "--every", "0"]) == EXIT_ERROR
    err = capsys.readouterr().err
    assert "error: argument --every: expected a whole number in [1, 1000000], got 0" in err
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"not mcap")
    assert main(["view", str(bad), "--out", str(tmp_path / "x.rrd")]) == EXIT_ERROR
    assert "is not an MCAP file" in capsys.readouterr().err
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", ep, "--spawn"]) == EXIT_ERROR
    assert "error: Cannot spawn a rerun viewer here (no display" in capsys.readouterr().err
    out = tmp_path / "fallback.rrd"
    assert main(["view", ep, "--spawn", "--out", str(out), "--quiet"]) == 0
    assert "warning: cannot spawn a rerun viewer" in capsys.readouterr().err
    verify(out)


def test_view_help(capsys):
    try:
        main(["view", "--help"])
    except SystemExit as ex:
        assert ex.code == 0
    text = capsys.readouterr().out
    for flag in ("--out", "--spawn", "--no-perception", "--every", "--quiet"):
        assert flag in text


def test_view_of_a_flight_with_unknown_intrinsics(tmp_path, capsys):
    """An imported flight whose log had no CameraInfo: no camera_info message is written,
    and its recording has no pinhole (nothing to place the image with), only 2D frames."""
    from avlogs.io import FlightWriter, encode_jpeg, open_flight
    from avlogs.io.schema import TOPIC_CAMERA_INFO
    from avlogs.types import CameraModel, FlightKind, FlightMeta, FlightSource, Pose
    from tests.conftest import synthetic_image
    from tests.viz.conftest import read_rows

    camera = CameraModel.unknown(214, 120)
    meta = FlightMeta("odd-cam", "mug", FlightKind.FREE_FLIGHT, FlightSource.IMPORT, camera=camera)
    path = tmp_path / "odd.mcap"
    with FlightWriter(path, meta) as w:
        for i in range(3):
            t = 10**18 + i * 10**8
            w.add_frame(t, encode_jpeg(synthetic_image(i, 120, 214)))
            w.add_pose(t, Pose((0.01 * i, 0.0, -1.0)))
    flight = open_flight(path)
    assert flight.summary.topic(TOPIC_CAMERA_INFO) is None
    assert flight.meta is not None and not flight.meta.camera.intrinsics_known
    out = tmp_path / "odd.rrd"
    assert main(["view", str(path), "--out", str(out), "--quiet"]) == 0
    verify(out)
    (store,) = read_rrd(out).values()
    assert store.logged_steps("/world/camera/image/rgb") == [0, 1, 2]
    assert not read_rows(out, "/world/camera/image", "Pinhole:image_from_camera")
