"""Controllers: given what the camera sees, where to move next (or stop).

Every controller has the same small protocol: :meth:`Controller.reset` at the start of
an episode, then :meth:`Controller.act` on each :class:`Observation`, returning a
:class:`Move` in image steps (Δstep = 10 px in the paper), ``None`` to stop, or a
:class:`Stop` that says why it stops when the reason is not a plain stop (the view has
no salient region, :attr:`Stop.NO_REGION`). The episode loop (:mod:`avlogs.replay.engine`)
owns the threshold test, the budget, the grid edges and revisits, so controllers stay
short.

The paper's control law (Eq. 6–7): with ``Sr`` the salient region's centre and ``Ic``
the image centre, ``D = Sr − Ic`` and ``nSteps = floor(D / Δstep)`` per axis (towards
zero, so the sign is kept), capped per move; the camera moves by ``nSteps`` steps
towards the region, which brings it to the image centre. That is ``active``, unchanged.

``active-plus`` (:class:`ActivePlusController`, beyond the paper) is the same law with
two stopping rules, neither of which uses the ground truth: it steers only to regions
that promise enough (at least a fraction of the view's strongest region), and it may
stop when a move made the view less confident. Its settings are chosen on validation
grids (:mod:`avlogs.replay.tune`). ``docs/controllers.md`` documents the protocol for
controllers of one's own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from avlogs.checks import check_choice, check_number
from avlogs.errors import ReplayError
from avlogs.replay.lattice import cells_of_move

__all__ = [
    "ActiveConfig",
    "ActiveController",
    "ActivePlusConfig",
    "ActivePlusController",
    "Controller",
    "Move",
    "Observation",
    "OracleController",
    "PassiveController",
    "RandomController",
    "Stop",
]

Cell = tuple[int, int]
Axes = Literal["xy", "x"]


@dataclass(frozen=True, slots=True)
class Move:
    """A commanded camera move, in image steps (x right, y down)."""

    steps_x: int
    steps_y: int

    @property
    def is_zero(self) -> bool:
        return self.steps_x == 0 and self.steps_y == 0


class Stop(StrEnum):
    """Why a controller stops, when it is not a plain stop (``None``).

    The value is the episode's end reason (one of ``engine.END_REASONS``).
    ``NO_REGION``: the view has no salient region to move towards (a blank frame,
    nothing segmented, or an object filling the frame).
    """

    NO_REGION = "no_region"


@dataclass(frozen=True, slots=True, eq=False)
class Observation:
    """What a controller sees at one step.

    Attributes:
        step: 0 at the start cell.
        cell: Current lattice cell.
        probabilities: float32 ``(C,)`` of the current view.
        belief: float ``(C,)`` the episode decides on (fused over views, or the view's).
        regions: ``(K, 3)`` salient regions ``(x_px, y_px, strength)`` of the view
            (K = 0 when it has none).
        centre_px: Image centre ``Ic`` (the principal point).
        step_px: One step in image pixels (10 in the paper).
        cell_px: Image shift between neighbouring cells along image x and y, in pixels
            (``fx · spacing / Z``, ``fy · spacing / Z``).
        position_px: The camera's position on the lattice plane in image pixels from the
            grid's centre (default ``cell · cell_px``; a closed-loop flight's exact one).
    """

    step: int
    cell: Cell
    probabilities: NDArray[np.float32]
    belief: NDArray[np.float64]
    regions: NDArray[np.float64]
    centre_px: tuple[float, float]
    step_px: float
    cell_px: tuple[float, float]
    position_px: tuple[float, float] | None = None

    @property
    def camera_px(self) -> tuple[float, float]:
        """The camera's position on the lattice plane, in image pixels."""
        if self.position_px is not None:
            return self.position_px
        return (self.cell[0] * self.cell_px[0], self.cell[1] * self.cell_px[1])


class Controller(Protocol):
    """Observation in, move (or stop) out.

    A controller may also set ``stops_at_threshold = False`` (default True) to be asked
    for its move even when the belief already reaches the threshold; it then decides by
    returning ``None`` (the oracle, which decides at its goal).
    """

    name: str

    def reset(self, rng: np.random.Generator) -> None:
        """Start a new episode."""
        ...

    def act(self, obs: Observation) -> Move | Stop | None:
        """Return the next move, or ``None`` (or a :class:`Stop` reason) to stop and decide."""
        ...


class PassiveController:
    """The paper's passive mode: decide at the start cell without moving."""

    name = "passive"

    def reset(self, rng: np.random.Generator) -> None:
        pass

    def act(self, obs: Observation) -> Move | None:
        return None


def _steps(d_px: float, step_px: float, cap: int) -> int:
    n = math.trunc(d_px / step_px)  # floor of |D| / Δstep, sign kept
    return max(-cap, min(cap, n))


@dataclass(frozen=True, slots=True)
class ActiveConfig:
    """Options of the paper's saliency-driven controller.

    Attributes:
        axes: ``"xy"`` (the paper) or ``"x"`` (lateral only, as the authors' code).
        max_steps_per_move: Cap on ``|nSteps|`` per axis and move (authors' code: 10).
        inhibition_of_return: When the chosen region needs no move (already centred) or
            was visited, take the next strongest region instead of stopping.
        ior_radius_px: Regions within this distance (on the lattice plane, in pixels) of
            a visited target are suppressed.
    """

    axes: Axes = "xy"
    max_steps_per_move: int = 10
    inhibition_of_return: bool = True
    ior_radius_px: float = 40.0

    def __post_init__(self) -> None:
        check_choice(ReplayError, "ActiveConfig.axes", self.axes, ("xy", "x"))
        check_number(
            ReplayError, "ActiveConfig.max_steps_per_move", self.max_steps_per_move, 1, integer=True
        )
        check_choice(
            ReplayError,
            "ActiveConfig.inhibition_of_return",
            self.inhibition_of_return,
            (True, False),
        )
        check_number(ReplayError, "ActiveConfig.ior_radius_px", self.ior_radius_px, 0)


class ActiveController:
    """The paper's law: move the camera centre towards the salient region.

    A view without any salient region stops the episode with :attr:`Stop.NO_REGION`;
    one whose regions are all centred or visited already, with a plain stop (``None``).
    With inhibition of return, targets are remembered as points of the lattice plane
    (the region's image offset plus the camera's position, in pixels), so a region
    already brought to the centre is not chosen again from another cell.
    """

    name = "active"

    def __init__(self, config: ActiveConfig | None = None) -> None:
        self.config = config or ActiveConfig()
        self._targets: list[tuple[float, float]] = []

    def reset(self, rng: np.random.Generator) -> None:
        self._targets = []

    def act(self, obs: Observation) -> Move | Stop | None:
        if len(obs.regions) == 0:
            return Stop.NO_REGION  # nothing to steer to: no target, not even a visited one
        cfg = self.config
        cx, cy = obs.centre_px
        px, py = obs.camera_px
        for x, y, _ in obs.regions:
            tx, ty = px + (x - cx), py + (y - cy)  # target on the lattice plane
            if cfg.inhibition_of_return and any(
                math.hypot(tx - a, ty - b) <= cfg.ior_radius_px for a, b in self._targets
            ):
                continue
            move = Move(
                _steps(x - cx, obs.step_px, cfg.max_steps_per_move),
                _steps(y - cy, obs.step_px, cfg.max_steps_per_move) if cfg.axes == "xy" else 0,
            )
            self._targets.append((tx, ty))
            if move.is_zero and cfg.inhibition_of_return:
                continue  # centred already: explore the next region
            return move
        return None


@dataclass(frozen=True, slots=True)
class ActivePlusConfig:
    """Settings of ``active-plus``, the paper's law with two stopping rules.

    Chosen on validation grids (:func:`avlogs.replay.tune.choose_on_validation`); the
    defaults are a prior, not a measured choice. ``min_relative_strength=0`` with
    ``max_drop=None`` is the paper's law exactly.

    Attributes:
        min_relative_strength: A region is a target only when its strength is at least
            this fraction, in [0, 1], of the strongest region of the same view (visited
            or not, so the centred object counts). When no such region is left
            unvisited the controller stops: no region promises better than the view
            it has. 0: every region (the paper's law); 1: only regions as strong as the
            strongest (centre the strongest region, then stop).
        max_drop: Stop when the belief's top probability fell by more than this, in
            [0, 1], at the last move (the move led away from the evidence); ``None``:
            never.
    """

    min_relative_strength: float = 0.5
    max_drop: float | None = None

    def __post_init__(self) -> None:
        check_number(
            ReplayError,
            "ActivePlusConfig.min_relative_strength",
            self.min_relative_strength,
            0,
            1,
        )
        if self.max_drop is not None:
            check_number(ReplayError, "ActivePlusConfig.max_drop", self.max_drop, 0, 1)


class ActivePlusController:
    """``active-plus``: the paper's law over the regions that promise enough (see
    :class:`ActivePlusConfig`), stopping when none is left or when a move made the view
    less confident. Uses the regions and the belief, never the ground truth.

    The move itself is the paper's (an :class:`ActiveController` with the same
    :class:`ActiveConfig`: axes, step cap, inhibition of return), computed on the view's
    regions whose strength is at least ``min_relative_strength`` times the view's
    strongest; regions are compared within one view because saliency strengths are only
    comparable within one map.
    """

    name = "active-plus"

    def __init__(
        self, config: ActivePlusConfig | None = None, active: ActiveConfig | None = None
    ) -> None:
        self.config = config or ActivePlusConfig()
        self._law = ActiveController(active)
        self._last_top: float | None = None

    def reset(self, rng: np.random.Generator) -> None:
        self._law.reset(rng)
        self._last_top = None

    def act(self, obs: Observation) -> Move | Stop | None:
        cfg = self.config
        top = float(np.max(obs.belief)) if len(obs.belief) else 0.0
        last, self._last_top = self._last_top, top
        if cfg.max_drop is not None and last is not None and last - top > cfg.max_drop:
            return None  # the last move lost confidence: decide before it gets worse
        regions = obs.regions
        if len(regions) and cfg.min_relative_strength > 0:
            floor = cfg.min_relative_strength * float(regions[:, 2].max())
            regions = regions[regions[:, 2] >= floor]  # the strongest always passes
            obs = replace(obs, regions=regions)
        return self._law.act(obs)


class RandomController:
    """Random moves: a random direction and step count up to the cap (the baseline)."""

    name = "random"

    def __init__(self, max_steps_per_move: int = 10, axes: Axes = "xy") -> None:
        if max_steps_per_move < 1:
            raise ReplayError(f"max_steps_per_move must be >= 1, got {max_steps_per_move}.")
        self.max_steps_per_move = max_steps_per_move
        self.axes = axes
        self._rng = np.random.default_rng(0)

    def reset(self, rng: np.random.Generator) -> None:
        self._rng = rng

    def act(self, obs: Observation) -> Move | None:
        cap = self.max_steps_per_move
        while True:
            sx = int(self._rng.integers(-cap, cap + 1))
            sy = int(self._rng.integers(-cap, cap + 1)) if self.axes == "xy" else 0
            if sx or sy:
                return Move(sx, sy)


@dataclass
class OracleController:
    """Goes to the view with the highest true-class probability reachable within the
    budget, and decides there (uses the ground truth: an upper bound, not a method).

    It does not stop at the threshold on its way (``stops_at_threshold = False``): a
    confident wrong view at the start does not end its episode. Reachable: at most
    ``budget`` moves of ``max_steps_per_move`` steps per axis, each turned into cells as
    the engine does; ties go to the nearest cell (then the smallest).

    Attributes:
        true_probability: Cell → probability of the true class at that view.
        budget: Moves allowed; each moves at most ``max_steps_per_move`` steps per axis.
    """

    true_probability: dict[Cell, float]
    budget: int
    max_steps_per_move: int = 10
    name: str = "oracle"
    stops_at_threshold: bool = False
    _goal: Cell | None = field(default=None, init=False)

    def reset(self, rng: np.random.Generator) -> None:
        self._goal = None

    def act(self, obs: Observation) -> Move | None:
        ratio = (obs.cell_px[0] / obs.step_px, obs.cell_px[1] / obs.step_px)  # steps/cell
        cap = self.max_steps_per_move
        if self._goal is None:
            reach = [self.budget * cells_of_move(cap, obs.step_px, c) for c in obs.cell_px]
            cx, cy = obs.cell
            best = max(
                (
                    (p, -abs(c[0] - cx) - abs(c[1] - cy), (-c[0], -c[1]), c)
                    for c, p in self.true_probability.items()
                    if abs(c[0] - cx) <= reach[0] and abs(c[1] - cy) <= reach[1]
                ),
                default=None,
            )
            self._goal = best[3] if best else obs.cell
        dx, dy = self._goal[0] - obs.cell[0], self._goal[1] - obs.cell[1]
        if dx == 0 and dy == 0:
            return None
        sx = max(-cap, min(cap, round(dx * ratio[0])))
        sy = max(-cap, min(cap, round(dy * ratio[1])))
        return Move(sx, sy)
