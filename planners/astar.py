"""A* replanned every move, Dijkstra, and the paper's node-limited A* that follows its path."""

from __future__ import annotations

from collections import deque

from planners.astar_kernel import compiled_astar, warm_up
from planners.bounded_astar import (
    GOAL_TESTS,
    TIES,
    OpenLimit,
    bounded_astar,
    check_choice,
    euclidean_to,
    zero_heuristic,
)
from planners.events import Emit
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps, immediate


def _positive(name: str, value: float) -> None:
    if value <= 0:
        raise ValueError(f"{name} must be positive, got {value}")


def first_step(path: list[Cell], robot: Cell) -> Cell:
    """The next cell along a planned path (stay when the path is just the robot's cell)."""
    return path[1] if len(path) > 1 else robot


def unwatched_astar(grid: Grid, robot: Cell, target: Cell, weight: float) -> SearchSteps:
    """The compiled A* (same result, no events) as one batch of expansions."""
    path, expansions = compiled_astar(grid, robot, target, weight)
    yield expansions
    return first_step(path, robot)


class _Replanning(Planner):
    """A planner whose unwatched calls run the flat-array A* (planners.astar_kernel)."""

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        warm_up(grid)  # a large map's compiled search loads here, not in the first call


class AStar(_Replanning):
    """A* to the target's current cell, replanned from scratch before every move.
    Hart, Nilsson & Raphael (1968); epsilon > 1 gives weighted A* (Pohl 1970)."""

    name = "astar"
    summary = "A* replanned every move (epsilon > 1: weighted A*)"

    def __init__(self, epsilon: float = 1.0) -> None:
        super().__init__()
        _positive("epsilon", epsilon)
        self.epsilon = float(epsilon)


    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if emit is None:
            return (yield from unwatched_astar(self.grid, robot, target, self.epsilon))
        heuristic = euclidean_to(self.grid, target)
        tree = yield from bounded_astar(
            self.grid, robot, target, heuristic, emit, weight=self.epsilon
        )
        return first_step(tree.path, robot)


class Dijkstra(_Replanning):
    """Dijkstra's uniform-cost search (1959) to the target, replanned every move:
    A* with h = 0, the baseline that shows what the heuristic saves."""

    name = "dijkstra"
    summary = "Dijkstra (A* with h = 0) replanned every move"

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if emit is None:
            return (yield from unwatched_astar(self.grid, robot, target, 0.0))
        tree = yield from bounded_astar(self.grid, robot, target, zero_heuristic, emit)
        return first_step(tree.path, robot)


class LimitedAStar(Planner):
    """The seed paper's planner: A* whose OPEN stops growing once its length reaches n (OPEN is
    then drained and later children go to OUTER); the robot walks the path to the node that
    reached the target or to the best OUTER node, then replans. The defaults are the reading of
    ../shared/benchmark/paper-planner.md that reproduces the paper's figures; the other values
    are the other readings, kept so a lesson can compare them."""

    name = "limited-astar"
    summary = "the paper's node-limited A*: OPEN capped at n, head for the best OUTER node"

    def __init__(
        self,
        n: int = 300,
        open_limit_counts: str = "heap-entries",
        goal_test: str = "capture-distance",
        ties: str = "deeper-first",
    ) -> None:
        """``open_limit_counts``: what the length of OPEN that reaches n counts: "heap-entries"
        (priority-queue entries, stale ones included), "distinct-nodes" or "insertions" (every
        entry ever put into OPEN, so about n expansions per call). ``goal_test``: the search
        ends when the node taken from OPEN is within "capture-distance" of the target or is the
        "target-cell", or when a child is generated on the target's cell ("target-generated",
        the pseudocode's literal test). ``ties`` in f: "deeper-first" (larger g, then first in
        first out) or "fifo"."""
        super().__init__()
        _positive("n", n)
        check_choice("goal_test", goal_test, GOAL_TESTS)
        check_choice("ties", ties, TIES)
        self.n = int(n)
        self.open_limit_counts = open_limit_counts
        self.goal_test = goal_test
        self.ties = ties
        self._limit = OpenLimit(self.n, open_limit_counts)
        self._path: deque[Cell] = deque()

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        self._path = deque()

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if self._path and self.grid.is_legal_robot_move(robot, self._path[0]):
            return (yield from immediate(self._path.popleft()))
        heuristic = euclidean_to(self.grid, target)
        tree = yield from bounded_astar(
            self.grid,
            robot,
            target,
            heuristic,
            emit,
            open_limit=self._limit,
            goal_test=self.goal_test,
            ties=self.ties,
            no_frontier="stay",
        )
        self._path = deque(tree.path[1:])
        return self._path.popleft() if self._path else robot
