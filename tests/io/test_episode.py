"""The episode codec: EpisodeLog → MCAP records → EpisodeLog is the identity."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from avlogs.errors import LogFormatError
from avlogs.io import FlightWriter, encode_jpeg, open_flight
from avlogs.io import schema as s
from avlogs.io.episode import (
    STEP_NS,
    EpisodeDecision,
    EpisodeLog,
    EpisodeStep,
    read_episode,
    write_episode,
)
from avlogs.types import FlightKind, FlightMeta, FlightSource, GridSpec, Pose

GRID = GridSpec((0.0, 0.0, -1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.02, 3, 2, 1.0)
NAMES = ("pen", "mug")


def _log(decision: EpisodeDecision | None = None) -> tuple[EpisodeLog, list[bytes]]:
    meta = FlightMeta("g-active-0000", "mug", FlightKind.EPISODE, FlightSource.SIM, grid=GRID)
    cells = [(0, 0), (2, -1), (3, -1)]
    steps = []
    for k, cell in enumerate(cells):
        last = k == len(cells) - 1
        steps.append(
            EpisodeStep(
                index=k,
                log_time_ns=5 * STEP_NS + k * STEP_NS,
                cell=cell,
                pose=Pose(GRID.cell_position_m(*cell)),
                probabilities=(0.25, 0.75) if k else (0.5, 0.5),
                region_px=None if last else (400.0 + k, 250.5),
                requested_steps=None if last else (float(2 + k), -1.0),
                executed_cells=None if last else (2 - k, -1 + k),
            )
        )
    frames = [encode_jpeg(np.full((48, 64, 3), 30 * k, np.uint8)) for k in range(len(cells))]
    config = {"mode": "active", "episode": {"threshold": 0.7, "step_px": 10.0}}
    log = EpisodeLog(meta, "g", "active", NAMES, tuple(steps), decision, config)
    return log, frames


def test_round_trip(tmp_path: Path) -> None:
    decision = EpisodeDecision(True, "mug", 0.75, "threshold", 0.7, 2)
    log, frames = _log(decision)
    path = write_episode(tmp_path / "ep.mcap", log, frames)
    back = read_episode(path)
    assert back.steps == tuple(
        EpisodeStep(
            st.index,
            st.log_time_ns,
            st.cell,
            st.pose,
            tuple(float(np.float32(v)) for v in st.probabilities),
            st.region_px,
            st.requested_steps,
            st.executed_cells,
        )
        for st in log.steps
    )
    assert back.decision == decision
    assert (back.source_flight, back.mode, back.class_names) == ("g", "active", NAMES)
    assert back.replay_config == log.replay_config
    assert back.threshold == 0.7 and back.step_px == 10.0
    assert back.cell_px == pytest.approx(
        (GRID.cell_shift_px(537.29), GRID.cell_shift_px(527.0)), rel=1e-3
    )
    flight = open_flight(path)
    assert flight.meta is not None and flight.meta.extra["end_reason"] == "threshold"
    assert [f.data for f in flight.iter_frames(decode=False)] == frames
    # The decision payload is the documented strict JSON object.
    ((_, _, msg),) = flight.iter_messages([s.TOPIC_DECISION])
    assert json.loads(msg.data)["predicted"] == "mug"


def test_nan_probability_is_null_in_json() -> None:
    d = EpisodeDecision(False, "pen", math.nan, "budget", 0.9, 10)
    assert '"probability": null' in d.to_json()
    assert math.isnan(EpisodeDecision.from_json(d.to_json()).probability)


def test_frames_must_match_steps(tmp_path: Path) -> None:
    log, frames = _log()
    with pytest.raises(LogFormatError, match="one frame per step; got 2 frames for 3 steps"):
        write_episode(tmp_path / "ep.mcap", log, frames[:2])


def test_not_an_episode(tmp_path: Path) -> None:
    meta = FlightMeta("free", "mug", FlightKind.FREE_FLIGHT, FlightSource.SIM)
    with FlightWriter(tmp_path / "f.mcap", meta) as w:
        w.add_frame(1, encode_jpeg(np.zeros((8, 8, 3), np.uint8)))
    with pytest.raises(LogFormatError, match="is not a replayed episode \\(kind: free-flight\\)"):
        read_episode(tmp_path / "f.mcap")


@pytest.mark.parametrize("text", ["{", "[]", '{"decided": true}'])
def test_bad_decision_records(text: str) -> None:
    with pytest.raises(LogFormatError, match=r"not the JSON object docs/format\.md specifies"):
        EpisodeDecision.from_json(text)
