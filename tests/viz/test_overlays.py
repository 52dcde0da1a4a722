"""What is drawn beside the frames comes from the episode codec's typed values."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from avlogs.errors import LogFormatError
from avlogs.io import FlightWriter, open_flight, schema
from avlogs.io import messages as m
from avlogs.io.episode import EpisodeLog, read_episode, write_episode
from avlogs.viz import ViewConfig, entities, record_flights
from avlogs.viz.overlays import Overlays
from tests.viz.conftest import read_rows, verify

E = entities
NO_LAYERS = ViewConfig(perception=False)


def _frames(path: Path) -> list[bytes]:
    return [f.data for f in open_flight(path).iter_frames(decode=False)]


def _rewrite(src: Path, dst: Path, **changes: object) -> tuple[Path, EpisodeLog]:
    """``src`` written again through the codec with some fields of its episode changed."""
    episode = replace(read_episode(src), **changes)  # type: ignore[arg-type]
    return write_episode(dst, episode, _frames(src)), episode


def test_moves_are_steps_times_step_px_and_cells_times_cell_px(episodes, tmp_path):
    src = read_episode(episodes[0])
    config = {**src.replay_config, "episode": {**src.replay_config["episode"], "step_px": 7.0}}
    path, episode = _rewrite(episodes[0], tmp_path / "ep7.mcap", replay_config=config)
    assert episode.step_px == 7.0 and episode.cell_px is not None
    res = record_flights([path], tmp_path / "ep7.rrd", NO_LAYERS)
    verify(res.out)
    cmd = read_rows(res.out, "/" + E.STEP_CMD, "Arrows2D:vectors")
    want = [(s.index, s.requested_steps) for s in episode.steps if s.requested_steps]
    assert [step for step, _ in cmd] == [k for k, _ in want]
    for (_, [vector]), (_, (x, y)) in zip(cmd, want, strict=True):
        assert vector == pytest.approx([7.0 * x, 7.0 * y])
    labels = read_rows(res.out, "/" + E.STEP_CMD, "Arrows2D:labels")
    x, y = want[0][1]
    assert labels[0][1] == [f"cmd {x:+g},{y:+g} steps"]
    executed = read_rows(res.out, "/" + E.STEP_EXEC, "Arrows2D:vectors")
    (px, py) = episode.cell_px
    for step, [vector] in executed:
        ix, iy = episode.steps[step].executed_cells or (0, 0)
        assert vector == pytest.approx([ix * px, iy * py], rel=1e-6)
    assert len(executed) == len(want)
    # The last step moved nowhere: its arrows are cleared, not left standing.
    cleared = read_rows(res.out, "/" + E.STEP_CMD, "Clear:is_recursive")
    assert [step for step, _ in cleared] == [episode.steps[-1].index]


def test_region_and_probabilities_from_the_steps(episodes, tmp_path):
    episode = read_episode(episodes[0])
    res = record_flights([episodes[0]], tmp_path / "ep.rrd", NO_LAYERS)
    regions = read_rows(res.out, "/" + E.REGION, "Points2D:positions")
    want = [(s.index, s.region_px) for s in episode.steps if s.region_px]
    assert [step for step, _ in regions] == [k for k, _ in want]
    for (_, [xy]), (_, region) in zip(regions, want, strict=True):
        assert xy == pytest.approx(list(region))
    for k, name in enumerate(episode.class_names):
        series = read_rows(res.out, "/" + E.probability_path(name), "Scalars:scalars")
        want_p = [s.probabilities[k] for s in episode.steps]
        assert [v for _, [v] in series] == pytest.approx(want_p)
    threshold = read_rows(res.out, "/" + E.THRESHOLD, "Scalars:scalars")
    assert [v for _, [v] in threshold] == [pytest.approx(episode.threshold)] * len(episode.steps)


def test_a_nan_decision_is_written_without_a_marker(episodes, tmp_path):
    src = read_episode(episodes[0])
    assert src.decision is not None
    decision = replace(src.decision, probability=math.nan)
    path, _ = _rewrite(episodes[0], tmp_path / "nan.mcap", decision=decision)
    res = record_flights([path], tmp_path / "nan.rrd", NO_LAYERS)
    verify(res.out)
    assert read_rows(res.out, "/" + E.DECISION, "Scalars:scalars") == []
    texts = [t for _, [t] in read_rows(res.out, "/" + E.LOG, "TextLog:text")]
    assert any(t.startswith(f"decision: {decision.predicted} with p=nan (") for t in texts)


def test_a_malformed_episode_fails_before_anything_is_written(episodes, tmp_path):
    flight = open_flight(episodes[0])
    bad = tmp_path / "bad.mcap"
    with FlightWriter(bad, flight.meta) as w:
        for f in flight.iter_frames(decode=False):
            w.add_frame(f.log_time_ns, f.data)
        w.add_message(schema.TOPIC_DECISION, schema.TYPE_STRING, m.build_string("oops"), 1)
    out = tmp_path / "out" / "x.rrd"
    with pytest.raises(LogFormatError, match=r"Episode decision record 'oops' is not the JSON"):
        record_flights([episodes[0], bad], out, NO_LAYERS)
    assert not out.parent.exists()


def test_grid_scan_step_commands_at_ten_px(sim_flights, tmp_path):
    grid = open_flight(sim_flights["mug-grid"])
    overlays = Overlays.of_flight(grid)
    commands = [msg.vector for _, _, msg in grid.iter_messages([schema.TOPIC_STEP_CMD])]
    assert len(overlays.steps) == len(commands) > 0 and overlays.drawn() == (E.STEP_CMD,)
    res = record_flights([grid.path], tmp_path / "g.rrd", NO_LAYERS)
    drawn = read_rows(res.out, "/" + E.STEP_CMD, "Arrows2D:vectors")
    assert [v for _, [v] in drawn] == [pytest.approx([10 * c.x, 10 * c.y]) for c in commands]
    assert not read_rows(res.out, "/" + E.STEP_EXEC, "Arrows2D:vectors")


def test_flight_without_step_commands_draws_nothing(sim_flights):
    overlays = Overlays.of_flight(open_flight(sim_flights["pen-free"]))
    assert overlays == Overlays() and overlays.drawn() == ()
