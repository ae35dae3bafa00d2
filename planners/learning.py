"""Real-time search that learns: RTAA* and LSS-LRTA*, each with an expansion budget.

Both run an A* lookahead of at most n expansions, raise the h values of the expanded cells so
that the robot does not walk back into the same dead end (the oscillation the paper's planner
shows), and take one step towards the best frontier node before searching again.

The target moves, so a value learned towards one cell is kept as its excess over the
straight-line distance and added to the straight-line distance to the target's new cell. This
is not admissible in general (moving-target adaptive A* lowers learned values by how far the
target moved instead), but that correction erased what was learned within a few moves of the
minimax target and let RTAA* oscillate for the whole 20000 moves on map5; kept as an excess,
the learned dead ends stay and both planners catch every small course scene.
"""

from __future__ import annotations

import heapq
import math
from abc import abstractmethod

from planners.astar import first_step
from planners.bounded_astar import Heuristic, SearchTree, bounded_astar, euclidean_to
from planners.events import Emit, HeuristicUpdated
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps


class LearnedHeuristic:
    """Learned h values kept as the excess over the Euclidean distance to the goal.

    When the target moves, a learned value keeps its excess over the straight-line distance
    to the target's new cell: "this pocket is a dead end" stays true when the target shifts.
    """

    def __init__(self) -> None:
        self._excess: dict[int, float] = {}
        self._goal: Cell | None = None

    def function(self, grid: Grid, goal: Cell) -> Heuristic:
        base = euclidean_to(grid, goal)
        excess = self._excess

        def h(index: int) -> float:
            return base(index) + excess.get(index, 0.0)

        return h

    def learn(self, grid: Grid, goal: Cell, values: dict[int, float]) -> None:
        """Record new h values found in a search towards ``goal``."""
        base = euclidean_to(grid, goal)
        self._goal = goal
        for index, value in values.items():
            self._excess[index] = max(0.0, value - base(index))

    def as_cells(self, grid: Grid) -> dict[Cell, float]:
        if self._goal is None:
            return {}
        h = self.function(grid, self._goal)
        return {grid.cell(index): h(index) for index in self._excess}


class _LearningPlanner(Planner):
    """Shared loop: lookahead, learn, one step."""

    def __init__(self, n: int = 300) -> None:
        super().__init__()
        if n <= 0:
            raise ValueError(f"n must be positive, got {n}")
        self.n = int(n)
        self._learned = LearnedHeuristic()


    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        self._learned = LearnedHeuristic()

    def learned_heuristic(self) -> dict[Cell, float]:
        return self._learned.as_cells(self.grid) if self.grid is not None else {}

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        h = self._learned.function(self.grid, target)
        tree = yield from bounded_astar(
            self.grid, robot, target, h, emit, expansion_limit=self.n
        )
        updates = self.updated_values(tree, h)
        if emit is not None:
            for index, value in updates.items():
                emit(HeuristicUpdated(self.grid.cell(index), value))
        self._learned.learn(self.grid, target, updates)
        return first_step(tree.path, robot)

    @abstractmethod
    def updated_values(self, tree: SearchTree, h: Heuristic) -> dict[int, float]:
        """The new h values of the expanded cells, by the planner's learning rule."""


class RTAAStar(_LearningPlanner):
    """Real-Time Adaptive A* (Koenig & Likhachev, AAMAS 2006): after the lookahead every
    expanded cell s gets h(s) = f(s*) - g(s), s* the best frontier node."""

    name = "rtaa"
    summary = "RTAA*: lookahead of n expansions, h(s) = f(best) - g(s) for expanded s"

    def updated_values(self, tree: SearchTree, h: Heuristic) -> dict[int, float]:
        f_best = tree.g[tree.chosen] + h(tree.chosen)
        return {s: f_best - tree.g[s] for s in tree.closed}


class LSSLRTAStar(_LearningPlanner):
    """LSS-LRTA* (Koenig & Sun, JAAMAS 2009), LRTA* with an A* lookahead of n expansions:
    a Dijkstra pass from the frontier sets each expanded cell's h to its best route out."""

    name = "lrta"
    summary = "LSS-LRTA*: lookahead of n expansions, Dijkstra update of h inside it"

    def updated_values(self, tree: SearchTree, h: Heuristic) -> dict[int, float]:
        assert self.grid is not None
        grid = self.grid
        free = grid.padded_free()
        check_corners = not grid.corner_cutting
        inside = set(tree.closed)
        value = {s: math.inf for s in inside}
        queue = [(h(s), s) for s in tree.frontier]
        heapq.heapify(queue)
        while queue and inside:
            h_out, node = heapq.heappop(queue)
            if node in value and h_out > value[node]:
                continue
            inside.discard(node)
            for offset, cost, side_a, side_b in grid.step_offsets():
                # Moves are symmetric, so the cells that step into ``node`` are its neighbours.
                source = node - offset
                if source not in value or source not in inside:
                    continue
                if check_corners and side_a and not (
                    free[source + side_a] and free[source + side_b]
                ):
                    continue
                if cost + h_out < value[source]:
                    value[source] = cost + h_out
                    heapq.heappush(queue, (value[source], source))
        return {s: v for s, v in value.items() if v < math.inf}
