"""The interceptor's plan (a predicted joint trajectory) and what it shows of one call.

Kept apart from the planner's strategy (planners.interceptor): a plan is followed move by move,
whatever made it (an exact search, a walk towards a search's frontier, a peer's simulated
episode, the chase), and the events a front end draws are built from the plan and the searches
the call advanced.
"""

from __future__ import annotations

from dataclasses import dataclass

from planners.events import (
    Emit,
    FrontierChosen,
    InterceptionPlanned,
    NodeExpanded,
    NodeOpened,
    PathPlanned,
    TargetPredicted,
)
from planners.joint_search import JointSearch
from planners.maps.grid import Cell, is_caught


class Progress:
    """What one call did to a joint search: the states it reached and expanded."""

    def __init__(self, search: JointSearch) -> None:
        self.search = search
        self.count, self.index = search.count, search.index

    def expanded(self) -> int:
        return self.search.index - self.index

    def reached_cells(self) -> list[Cell]:
        return self.search.robot_cells(self.count, self.search.count)

    def expanded_cells(self) -> list[Cell]:
        return self.search.robot_cells(self.index, self.search.index)


@dataclass
class JointPlan:
    """A predicted joint trajectory from the current state; ``index`` is where we are on it."""

    robots: list[Cell]
    targets: list[Cell]
    index: int = 0

    state = property(lambda self: (self.robots[self.index], self.targets[self.index]))

    @property
    def catches(self) -> bool:
        return is_caught(self.robots[-1], self.targets[-1])

    @property
    def at_end(self) -> bool:
        return self.index == len(self.robots) - 1

    def cut(self, moves: int) -> None:
        """Keep only the first ``moves`` moves."""
        del self.robots[moves + 1:], self.targets[moves + 1:]


def emit_plan(plan: JointPlan, emit: Emit, searched: list[Progress]) -> None:
    """The robot cells of the joint states reached and expanded this call (each once, in
    search order), the predicted target, the path, and the planned catch."""
    assert emit is not None
    for progress in searched:
        depth = float(progress.search.depth)
        for cell in progress.reached_cells():
            emit(NodeOpened(cell, depth, 0.0, None))
        for cell in progress.expanded_cells():
            emit(NodeExpanded(cell, depth))
    emit(TargetPredicted(tuple(plan.targets[plan.index:])))
    emit(PathPlanned(tuple(plan.robots[plan.index:])))
    end = len(plan.robots) - 1 - plan.index
    emit(FrontierChosen(plan.robots[-1], float(end)))
    if plan.catches:
        emit(InterceptionPlanned(plan.robots[-1], end))
