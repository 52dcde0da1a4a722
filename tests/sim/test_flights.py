"""Flights from the tiny preset: metadata, grid spec, commands, masks, determinism."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from avlogs.errors import ConfigError
from avlogs.io import decode_image, file_sha256, open_flight, schema
from avlogs.sim import (
    FlightSpec,
    FreeFlightConfig,
    GenerationReport,
    GridScanConfig,
    build_preset,
    cell_of_pose,
    generate_dataset,
    generate_flight,
    load_manifest,
)
from avlogs.sim.flights import Sensor
from avlogs.types import BEBOP2_CAMERA, FlightKind, FlightSource, Split


def _flight(root: Path, report: GenerationReport, kind: FlightKind) -> Path:
    entry = next(e for e in report.manifest.entries if e.kind is kind)
    return root / entry.path


def test_grid_scan_metadata_and_poses(tiny_dataset: tuple[Path, GenerationReport]) -> None:
    root, report = tiny_dataset
    flight = open_flight(_flight(root, report, FlightKind.GRID_SCAN))
    meta = flight.meta
    assert meta.kind is FlightKind.GRID_SCAN and meta.source is FlightSource.SIM
    assert meta.label == "mug" and meta.split is Split.TEST and meta.instance == "mug-01"
    assert meta.camera == BEBOP2_CAMERA
    grid = meta.grid
    assert grid is not None
    assert grid.shape == (3, 3)
    # 12 paper steps of 10 px per cell: spacing = 120 * Z / fx.
    assert grid.spacing_m == pytest.approx(120 * grid.standoff_m / BEBOP2_CAMERA.fx_px)
    cells = [cell_of_pose(grid, f.pose) for f in flight.iter_frames(decode=False) if f.pose]
    assert sorted(cells) == sorted((x, y) for x in (-1, 0, 1) for y in (-1, 0, 1))
    topics = {t.topic: t.count for t in flight.summary.topics}
    assert topics[schema.TOPIC_IMAGE] == topics[schema.TOPIC_POSE] == 9
    assert topics[schema.TOPIC_STEP_CMD] == 8
    assert topics[schema.TOPIC_GT_MASK] == 9


def test_free_flight_commands_and_masks(tiny_dataset: tuple[Path, GenerationReport]) -> None:
    root, report = tiny_dataset
    flight = open_flight(_flight(root, report, FlightKind.FREE_FLIGHT))
    topics = {t.topic: t.count for t in flight.summary.topics}
    assert topics[schema.TOPIC_IMAGE] == 3
    assert topics[schema.TOPIC_CMD_VEL] == 3
    assert topics[schema.TOPIC_GT_MASK] == 3
    frames = list(flight.iter_frames())
    assert frames[0].image is not None and frames[0].image.shape == (480, 856, 3)
    masks = [
        decode_image(bytes(m.data), grey=True)
        for _, _, m in flight.iter_messages([schema.TOPIC_GT_MASK])
    ]
    # The object fills a real part of the frame (DESIGN §8: not a 60-px speck).
    area = max(int((m > 127).sum()) for m in masks)
    assert area > 2000
    cmds = [m for _, _, m in flight.iter_messages([schema.TOPIC_CMD_VEL])]
    assert any(abs(c.linear.y) > 0 for c in cmds)


def test_masks_absent_unless_asked(tmp_path: Path) -> None:
    manifest = build_preset("tiny", 0)
    entry = manifest.entries[0]
    params = dict(entry.params)
    params["capture"] = dict(params["capture"], masks=False)
    from dataclasses import replace

    plain = replace(manifest, entries=(replace(entry, params=params),))
    generate_dataset(plain, tmp_path, progress=False)
    flight = open_flight(tmp_path / entry.path)
    assert flight.summary.topic(schema.TOPIC_GT_MASK) is None


def test_same_seed_same_bytes_across_runs_and_workers(
    tiny_dataset: tuple[Path, GenerationReport], tmp_path: Path
) -> None:
    _, first = tiny_dataset
    second = generate_dataset(build_preset("tiny", 0), tmp_path, workers=2, progress=False)
    assert [e.sha256 for e in second.manifest.entries] == [e.sha256 for e in first.manifest.entries]
    other = build_preset("tiny", 1)
    assert [e.seed for e in other.entries] != [e.seed for e in first.manifest.entries]


def test_resume_skips_present_flights(tiny_dataset: tuple[Path, GenerationReport]) -> None:
    root, _ = tiny_dataset
    manifest = load_manifest(root / "manifest.yaml")
    again = generate_dataset(manifest, root, progress=False)
    assert again.generated == ()
    assert len(again.skipped) == len(manifest.entries)


def test_split_by_instance() -> None:
    manifest = build_preset("demo", 0)
    by_instance: dict[str, set[Split]] = {}
    for e in manifest.entries:
        by_instance.setdefault(e.instance, set()).add(e.split)
    assert all(len(s) == 1 for s in by_instance.values())
    grids = [e for e in manifest.entries if e.kind is FlightKind.GRID_SCAN]
    assert {e.split for e in grids} == {Split.TEST, Split.VAL}  # val grids: for tuning
    for label in ("pen", "box", "circle", "rectangle", "mug"):
        test = {e.instance for e in grids if e.label == label and e.split is Split.TEST}
        val = {e.instance for e in grids if e.label == label and e.split is Split.VAL}
        assert len(test) >= 3 and len(val) >= 1 and not test & val
    # "As flown" free flights only for train instances, with offsets covering the grids.
    flown = [e for e in manifest.entries if "-flown" in e.flight_id]
    assert flown and all(e.split is Split.TRAIN for e in flown)
    grid_extent = grids[0].params["grid"]["extent_px"]
    for e in flown:
        sigma = e.params["free"]["offset_sigma_px"]
        assert sigma[0] >= grid_extent[0] / 2 and sigma[1] >= grid_extent[1] / 2


def test_paper_preset_counts() -> None:
    manifest = build_preset("paper", 0)
    free = [e for e in manifest.entries if e.kind is FlightKind.FREE_FLIGHT]
    assert sum(e.frames for e in free) == 10_000
    assert sum(e.frames for e in free if e.split is Split.TRAIN) == 7_000
    grid = next(e for e in manifest.entries if e.kind is FlightKind.GRID_SCAN)
    assert grid.frames == 45 * 27


def test_spec_checks() -> None:
    with pytest.raises(ConfigError, match="unknown label 'cup'"):
        FlightSpec(
            "x", "cup", 0, 0, FlightKind.FREE_FLIGHT, Split.TRAIN, 0, free=FreeFlightConfig()
        )
    with pytest.raises(ConfigError, match="needs `grid`"):
        FlightSpec("x", "mug", 0, 0, FlightKind.GRID_SCAN, Split.TEST, 0, free=FreeFlightConfig())
    with pytest.raises(ConfigError, match="step_multiple"):
        GridScanConfig(step_multiple=0)
    assert np.isclose(GridScanConfig().half_cells, (22, 13)).all()


def _small_grid() -> FlightSpec:
    """A 5x3-cell grid scan (15 frames) with masks."""
    grid = GridScanConfig(step_multiple=4, extent_px=(80.0, 40.0))
    return FlightSpec("small", "mug", 0, 1, FlightKind.GRID_SCAN, Split.TEST, 2, grid=grid)


def _sensor_threads() -> list[str]:
    return [t.name for t in threading.enumerate() if t.name.startswith("avlogs-sensor")]


def test_a_frame_failing_on_the_sensor_thread_leaves_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    encode = Sensor.encode
    calls: list[int] = []

    def failing(self: Sensor, rgb: np.ndarray, noise: tuple[int, int, int] | None) -> bytes:
        calls.append(1)
        if len(calls) == 3:
            raise RuntimeError("sensor failed on frame 3")
        return encode(self, rgb, noise)

    monkeypatch.setattr(Sensor, "encode", failing)
    path = tmp_path / "small.mcap"
    with pytest.raises(RuntimeError, match="sensor failed on frame 3"):
        generate_flight(_small_grid(), path)
    assert list(tmp_path.iterdir()) == [] and _sensor_threads() == []


def test_ctrl_c_while_rendering_leaves_nothing(tmp_path: Path) -> None:
    def interrupt(count: int) -> None:
        if count == 4:
            raise KeyboardInterrupt

    path = tmp_path / "small.mcap"
    with pytest.raises(KeyboardInterrupt):
        generate_flight(_small_grid(), path, on_frame=interrupt)
    assert list(tmp_path.iterdir()) == [] and _sensor_threads() == []
    seen: list[int] = []
    digest = generate_flight(_small_grid(), path, on_frame=seen.append)
    assert seen == list(range(1, 16)) and digest == file_sha256(path)


def test_the_sensor_seed_salt_is_written_once() -> None:
    """The generator and the closed loop's renderer draw the sensor from one salt (one
    constant, imported), so they cannot drift apart."""
    import re

    from avlogs.sim import closed_loop, flights

    folder = Path(flights.__file__).parent
    literal = re.compile(r"0x[fF]11647\b")
    where = [p.name for p in sorted(folder.glob("*.py")) if literal.search(p.read_text())]
    assert where == ["flights.py"]
    assert len(literal.findall((folder / "flights.py").read_text())) == 1
    assert closed_loop.SENSOR_SALT == flights.SENSOR_SALT == 0xF11647
