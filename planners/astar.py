"""A* replanned every move, Dijkstra, and the paper's node-limited A* that follows its path."""

from __future__ import annotations

from collections import deque

from planners.astar_kernel import compiled_astar
from planners.bounded_astar import bounded_astar, euclidean_to, zero_heuristic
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


class AStar(Planner):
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


class Dijkstra(Planner):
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
    """The seed paper's planner: A* whose OPEN stops growing at n nodes (later children go to
    OUTER); the robot walks the path to the best goal or OUTER node, then replans."""

    name = "limited-astar"
    summary = "the paper's node-limited A*: OPEN capped at n, head for the best OUTER node"

    def __init__(self, n: int = 300, open_cap: str = "inserted", goal_radius: int = 0) -> None:
        """``open_cap``: "inserted" (the paper: at most n nodes ever enter OPEN, so at most n
        expansions) or "size" (OPEN's current size held at n; expands more). ``goal_radius``:
        0 plans to the target's cell, 1 to any cell within capture distance of it."""
        super().__init__()
        _positive("n", n)
        if open_cap not in ("inserted", "size"):
            raise ValueError(f"open_cap must be 'inserted' or 'size', got {open_cap!r}")
        if goal_radius not in (0, 1):
            raise ValueError(f"goal_radius must be 0 or 1, got {goal_radius}")
        self.n = int(n)
        self.open_cap = open_cap
        self.goal_radius = goal_radius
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
            open_limit=self.n,
            open_cap=self.open_cap,
            goal_radius=self.goal_radius,
        )
        self._path = deque(tree.path[1:])
        return self._path.popleft() if self._path else robot
