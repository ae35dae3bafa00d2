"""The breadth-first chase: step to the neighbour with the fewest robot moves to the target.

Distances come from a breadth-first search from the target's cell that stops once the robot's
cell and its neighbours are reached. Ties go to the smaller straight-line distance to the target
(which already makes the chase optimal on most course scenes), then to the first in the course
baseline's neighbour order; staying counts as a candidate.
"""

from __future__ import annotations

from collections.abc import Callable

from planners.distances import Reach, around, warm_up
from planners.events import (
    Emit,
    FrontierChosen,
    NodeExpanded,
    NodeOpened,
    PathPlanned,
    SearchStarted,
)
from planners.maps.grid import Cell, Grid, euclidean
from planners.protocol import Planner, SearchSteps


def chase_step(grid: Grid, robot: Cell, target: Cell,
               distance: Callable[[Cell], int | None]) -> Cell:
    """The chase's choice among the robot's legal moves (staying included) given distances to
    the target (None: unreachable)."""
    candidates = [cell for cell, _ in grid.robot_neighbours(robot)]
    if grid.is_free(robot):
        candidates.append(robot)
    best, best_key = robot, (float("inf"), float("inf"))
    for cell in candidates:
        moves = distance(cell)
        key = (float("inf") if moves is None else moves, euclidean(cell, target))
        if key < best_key:
            best, best_key = cell, key
    return best


class Chase(Planner):
    """Breadth-first distances from the target each move, one step down them: the baseline the
    interceptor has to beat, and what it plays while its own search is not done."""

    name = "chase"
    summary = "step to the neighbour with the fewest moves to the target (straight line on ties)"

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        warm_up(grid)
        self._reach = Reach(grid)

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        reach = self._reach
        reach.start(target)
        reach.extend(wanted=around(robot))
        if emit is not None:
            emit(SearchStarted(robot, target, None))
            for cell in reach.cells(0, reach.tail):
                emit(NodeOpened(cell, float(reach.distance(cell) or 0), 0.0, None))
            for cell in reach.cells(0, reach.head):
                emit(NodeExpanded(cell, float(reach.distance(cell) or 0)))
        yield reach.head
        move = chase_step(self.grid, robot, target, reach.distance)
        if emit is not None:
            emit(FrontierChosen(move, float(reach.distance(move) or 0)))
            emit(PathPlanned((robot, move)))
        return move
