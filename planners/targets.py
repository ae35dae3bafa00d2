"""How the target moves: the course's minimax rule and the other policies of the game.

Every policy sees the grid, the target's cell and the robot's cell *before* the robot's move this
round (the course protocol), plus a seeded random generator; it returns the target's next cell,
one of its free 4-neighbours or its own cell.
"""

from __future__ import annotations

import threading
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from typing import Any, ClassVar

import numpy as np
import numpy.random  # noqa: F401  (numpy loads it on first use: here, not in a first move)

from planners.distances import Reach
from planners.errors import InterceptError, quoted
from planners.maps.grid import ROBOT_STEPS, Cell, Grid


class TargetPolicy(ABC):
    """Decides the target's next cell."""

    name: ClassVar[str]

    def reset(self, grid: Grid, target: Cell, robot: Cell) -> None:
        """Start a new episode (policies with memory forget it here)."""

    @abstractmethod
    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        """The target's cell after one move."""


def _squared(a: Cell, b: Cell) -> int:
    return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2


def minimax_step(grid: Grid, target: Cell, robot: Cell) -> Cell:
    """The course's rule: the free 4-neighbour farthest (Euclidean) from the robot's reach.

    A candidate's score is its distance to the nearest of the robot's cell and the robot's free
    8-neighbours; the largest score wins, the first candidate in the protocol's order on ties.
    Squared integer distances give the same order as the Euclidean ones, without rounding.
    """
    rx, ry = robot
    reach = [robot] + [
        (rx + dx, ry + dy) for dx, dy in ROBOT_STEPS if grid.is_free((rx + dx, ry + dy))
    ]
    best, best_score = target, -1
    for candidate in grid.target_neighbours(target):
        score = min(_squared(candidate, a) for a in reach)
        if score > best_score:
            best, best_score = candidate, score
    return best


class Minimax(TargetPolicy):
    """The course benchmark's target (../shared/benchmark/course-protocol.md)."""

    name = "minimax"

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        return minimax_step(grid, target, robot)


class RandomWalk(TargetPolicy):
    """A uniformly random free 4-neighbour each move (stays only when walled in)."""

    name = "random"

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        options = list(grid.target_neighbours(target))
        return options[int(rng.integers(len(options)))] if options else target


class Stationary(TargetPolicy):
    """Never moves: turns the chase into plain path finding."""

    name = "stationary"

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        return target


class Scripted(TargetPolicy):
    """Walks a given list of cells, one per move, then stays; skips steps that are not legal."""

    name = "scripted"

    def __init__(self, path: Sequence[Cell] = ()) -> None:
        if isinstance(path, str | bytes) or not isinstance(path, Sequence):
            raise ValueError(f"path must be a list of [x, y] cells, got {quoted(repr(path))}")
        self.path = [_path_cell(cell, number) for number, cell in enumerate(path, start=1)]
        self._next = 0

    def reset(self, grid: Grid, target: Cell, robot: Cell) -> None:
        self._next = 0

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        if self._next >= len(self.path):
            return target
        cell = self.path[self._next]
        self._next += 1
        return cell if cell in set(grid.target_neighbours(target)) else target


def _path_cell(value: Any, number: int) -> Cell:
    """A scripted path's cell, checked when the policy is made (not mid-episode)."""
    if isinstance(value, list | tuple) and len(value) == 2 and all(
            isinstance(v, int) and not isinstance(v, bool) for v in value):
        return int(value[0]), int(value[1])
    raise ValueError(f"path cell {number} must be [x, y] with whole numbers, "
                     f"got {quoted(repr(value))}")


class Flee(TargetPolicy):
    """Moves to the neighbour with the greatest true distance (robot moves) from the robot.

    Distances come from a breadth-first search over the robot's moves; it stops as soon as every
    candidate has been reached, so it costs about as much as the chase is long. Ties go to the
    minimax rule.
    """

    name = "flee"

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        candidates = list(grid.target_neighbours(target))
        if not candidates:
            return target
        distance = robot_move_distances(grid, robot, candidates)
        farthest = max(distance[c] for c in candidates)
        tied = [c for c in candidates if distance[c] == farthest]
        if len(tied) == 1:
            return tied[0]
        fallback = minimax_step(grid, target, robot)
        return fallback if fallback in tied else tied[0]


def robot_move_distances(grid: Grid, robot: Cell, wanted: Sequence[Cell]) -> dict[Cell, float]:
    """Fewest robot moves from ``robot`` to each wanted cell (inf when unreachable), by the
    compiled breadth-first search, which stops once every wanted cell is reached."""
    reach = _reach_for(grid)
    reach.start(robot)
    reach.extend(wanted=wanted)
    distances = {c: reach.distance(c) for c in wanted}
    return {c: float("inf") if d is None else float(d) for c, d in distances.items()}


_reaches = threading.local()


def _reach_for(grid: Grid) -> Reach:
    """One search's arrays per grid and thread, kept between moves: allocating them is what
    a move would otherwise cost on a large map. Kept outside the policy, which is copied for
    every rewind snapshot."""
    kept = getattr(_reaches, "kept", None)
    if kept is None or kept[0] is not grid:
        kept = _reaches.kept = (grid, Reach(grid))
    return kept[1]


class Steered(TargetPolicy):
    """The player's target: moves in the direction last pressed, once, else stays.

    A front end calls :meth:`press` with (dx, dy); an illegal direction is ignored.
    """

    name = "keyboard"

    def __init__(self) -> None:
        self.pending: Cell | None = None

    def press(self, direction: Cell) -> None:
        self.pending = direction

    def reset(self, grid: Grid, target: Cell, robot: Cell) -> None:
        self.pending = None

    def next_cell(self, grid: Grid, target: Cell, robot: Cell, rng: np.random.Generator) -> Cell:
        direction, self.pending = self.pending, None
        if direction is None:
            return target
        cell = (target[0] + direction[0], target[1] + direction[1])
        return cell if cell in set(grid.target_neighbours(target)) else target


POLICIES: dict[str, Callable[..., TargetPolicy]] = {
    cls.name: cls for cls in (Minimax, RandomWalk, Stationary, Scripted, Flee, Steered)
}


class PolicyError(InterceptError):
    """A target policy name or setting that cannot be used; the message says why."""


def create_policy(name: str, **params: Any) -> TargetPolicy:
    """A target policy by name; raises PolicyError naming the choices or the bad setting."""
    if name not in POLICIES:
        raise PolicyError(f"unknown target policy {name!r}; choose one of {', '.join(POLICIES)}")
    try:
        return POLICIES[name](**params)
    except (TypeError, ValueError) as error:
        raise PolicyError(f"target policy {name!r}: {error}") from None
