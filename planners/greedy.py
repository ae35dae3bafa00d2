"""The course's baseline planner: one greedy step towards the target."""

from __future__ import annotations

from planners.events import Emit, FrontierChosen, NodeExpanded, NodeOpened, SearchStarted
from planners.maps.grid import Cell, euclidean
from planners.protocol import Planner, SearchSteps


class Greedy(Planner):
    """The course starter code's robot: step to the free 8-neighbour closest to the target in
    straight line (first such neighbour on ties), or stay if none is free."""

    name = "greedy"
    summary = "the course baseline: step to the neighbour closest to the target"

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if emit is not None:
            emit(SearchStarted(robot, target, 1))
            emit(NodeExpanded(robot, 0.0))
        best, best_distance = robot, float("inf")
        for cell, cost in self.grid.robot_neighbours(robot):
            distance = euclidean(cell, target)
            if emit is not None:
                emit(NodeOpened(cell, cost, distance, robot))
            if distance < best_distance:
                best, best_distance = cell, distance
        yield
        if emit is not None:
            emit(FrontierChosen(best, best_distance))
        return best
