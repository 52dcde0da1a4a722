"""active-plus: its rules on hand-made observations, its config's checks, and that with
its rules off it is the paper's law exactly (on a real grid too)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from avlogs.errors import ReplayError
from avlogs.replay.controllers import (
    ActiveConfig,
    ActiveController,
    ActivePlusConfig,
    ActivePlusController,
    Move,
    Observation,
    Stop,
)
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.run import ReplayConfig, make_controller, replay

CENTRE = (428.0, 240.0)


def obs(
    regions: list[tuple[float, float, float]],
    top: float = 0.6,
    step: int = 0,
    cell: tuple[int, int] = (0, 0),
) -> Observation:
    """A view with these regions (full-frame px) and a belief whose top is ``top``."""
    belief = np.array([top, 1.0 - top])
    return Observation(
        step=step,
        cell=cell,
        probabilities=belief.astype(np.float32),
        belief=belief,
        regions=np.array(regions, dtype=np.float64).reshape(-1, 3),
        centre_px=CENTRE,
        step_px=10.0,
        cell_px=(40.0, 40.0),
    )


def plus(**kw: object) -> ActivePlusController:
    c = ActivePlusController(ActivePlusConfig(**kw))  # type: ignore[arg-type]
    c.reset(np.random.default_rng(0))
    return c


def test_name_and_mode():
    assert ActivePlusController.name == "active-plus"
    cfg = ReplayConfig(mode="active-plus", active_plus=ActivePlusConfig(0.25, 0.1))
    c = make_controller(cfg)
    assert isinstance(c, ActivePlusController) and c.config == ActivePlusConfig(0.25, 0.1)


def test_moves_like_the_paper_towards_the_strongest_region():
    c = plus(min_relative_strength=0.5)
    assert c.act(obs([(528.0, 200.0, 10.0), (300.0, 240.0, 8.0)])) == Move(10, -4)


def test_stops_when_no_region_promises_enough():
    # The object is centred (strength 10, the strongest); the other region is weak.
    view = [(428.0, 240.0, 10.0), (700.0, 240.0, 3.0)]
    assert plus(min_relative_strength=0.5).act(obs(view)) is None
    # The paper's law leaves the centred object for the weak region.
    assert plus(min_relative_strength=0.0).act(obs(view)) == Move(10, 0)
    law = ActiveController()
    law.reset(np.random.default_rng(0))
    assert law.act(obs(view)) == Move(10, 0)
    # A region strong enough is still explored.
    assert plus(min_relative_strength=0.25).act(obs(view)) == Move(10, 0)


def test_one_means_centre_the_strongest_then_stop():
    c = plus(min_relative_strength=1.0)
    assert c.act(obs([(628.0, 240.0, 10.0), (300.0, 240.0, 9.9)])) == Move(10, 0)
    # Next view: the object centred; the 9.9 region is not as strong, so stop.
    assert c.act(obs([(428.0, 240.0, 10.0), (100.0, 240.0, 9.9)], cell=(5, 0))) is None


def test_stops_when_a_move_lost_confidence():
    c = plus(min_relative_strength=0.0, max_drop=0.2)
    view = [(600.0, 240.0, 10.0)]
    assert isinstance(c.act(obs(view, top=0.8)), Move)
    assert c.act(obs([(200.0, 240.0, 10.0)], top=0.55, step=1, cell=(4, 0))) is None
    c = plus(min_relative_strength=0.0, max_drop=0.3)
    assert isinstance(c.act(obs(view, top=0.8)), Move)
    assert isinstance(c.act(obs([(200.0, 240.0, 10.0)], top=0.55, step=1, cell=(4, 0))), Move)


def test_reset_forgets_the_last_confidence_and_targets():
    c = plus(min_relative_strength=0.0, max_drop=0.1)
    c.act(obs([(600.0, 240.0, 10.0)], top=0.9))
    c.reset(np.random.default_rng(1))
    assert c.act(obs([(600.0, 240.0, 10.0)], top=0.5)) == Move(10, 0)


def test_no_region_is_told_as_such():
    assert plus().act(obs([])) is Stop.NO_REGION


@pytest.mark.parametrize("axes", ["xy", "x"])
def test_rules_off_is_the_paper_law(axes: str):
    """Random episodes of views: the same moves, step by step, as ActiveController."""
    rng = np.random.default_rng(7)
    active = ActiveConfig(axes=axes)  # type: ignore[arg-type]
    for _ in range(50):
        a = ActiveController(active)
        p = ActivePlusController(ActivePlusConfig(0.0, None), active)
        a.reset(np.random.default_rng(0))
        p.reset(np.random.default_rng(0))
        for k in range(6):
            n = int(rng.integers(0, 4))
            regions = [
                (float(rng.uniform(0, 856)), float(rng.uniform(0, 480)), float(rng.uniform(0, 9)))
                for _ in range(n)
            ]
            regions.sort(key=lambda r: -r[2])
            o = obs(regions, top=float(rng.uniform(0.5, 1)), step=k, cell=(k, 0))
            assert a.act(o) == p.act(o)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"min_relative_strength": -0.1}, r"min_relative_strength must be in \[0, 1\], got -0.1"),
        ({"min_relative_strength": 1.5}, r"min_relative_strength must be in \[0, 1\], got 1.5"),
        ({"min_relative_strength": float("nan")}, r"min_relative_strength must be in"),
        ({"min_relative_strength": True}, r"min_relative_strength must be in"),
        ({"max_drop": -1.0}, r"max_drop must be in \[0, 1\], got -1"),
        ({"max_drop": 2}, r"max_drop must be in \[0, 1\], got 2"),
    ],
)
def test_config_is_checked(kw: dict[str, object], match: str):
    with pytest.raises(ReplayError, match=match):
        ActivePlusConfig(**kw)  # type: ignore[arg-type]


def test_on_a_real_grid_rules_off_equal_active(sim_flights, perceiver, tmp_path):
    grid = sim_flights["mug-grid"]
    base = ReplayConfig(episode=EpisodeConfig(threshold=0.99, budget=6), episodes_per_grid=8)
    cache = tmp_path / "cache"
    a, _ = replay([grid], perceiver, replace(base, mode="active"), cache_dir=cache)
    off = replace(base, mode="active-plus", active_plus=ActivePlusConfig(0.0, None))
    p, _ = replay([grid], perceiver, off, cache_dir=cache)
    assert (p["mode"] == "active-plus").all()
    assert p.drop(columns="mode").equals(a.drop(columns="mode"))
    # With its rules on it runs, stops on its own terms, and moves no more.
    on = replace(base, mode="active-plus", active_plus=ActivePlusConfig(1.0, 0.05))
    q, _ = replay([grid], perceiver, on, cache_dir=cache)
    assert len(q) == 8 and q["moves"].sum() <= a["moves"].sum()
