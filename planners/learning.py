"""Real-time search that learns: RTAA* and LSS-LRTA*, each with an expansion budget.

Both run an A* lookahead of at most n expansions, raise the h values of the expanded cells so
that the robot does not walk back into the same dead end (the oscillation the paper's planner
shows), and take one step towards the best frontier node before searching again.

The target moves, so a learned value can overestimate once the goal has shifted. Following
moving-target adaptive A* (Koenig, Likhachev & Sun 2007), every learned value is lowered by how
far the target has moved since it was learned, and never below the Euclidean distance.
"""

from __future__ import annotations

import heapq
import math
from abc import abstractmethod

from planners.astar import first_step
from planners.bounded_astar import Heuristic, SearchTree, bounded_astar, euclidean_to
from planners.events import Emit, HeuristicUpdated
from planners.grid import Cell, Grid, euclidean
from planners.protocol import Planner, SearchSteps
from planners.registry import register


class LearnedHeuristic:
    """Learned h values on top of the Euclidean distance, corrected for the target's moves."""

    def __init__(self) -> None:
        self._stored: dict[int, float] = {}  # value + drift at the time it was learned
        self._goal: Cell | None = None
        self._drift = 0.0

    def drift_towards(self, goal: Cell) -> float:
        """The total drift once the goal is at ``goal`` (nothing is changed)."""
        moved = 0.0 if self._goal is None else euclidean(self._goal, goal)
        return self._drift + moved

    def function(self, grid: Grid, goal: Cell) -> Heuristic:
        """h for a search towards ``goal``: the larger of Euclidean and the corrected value."""
        base = euclidean_to(grid, goal)
        stored = self._stored
        drift = self.drift_towards(goal)

        def h(index: int) -> float:
            learned = stored.get(index)
            straight = base(index)
            return straight if learned is None else max(straight, learned - drift)

        return h

    def learn(self, goal: Cell, values: dict[int, float]) -> None:
        """Record new h values found in a search towards ``goal``."""
        self._drift = self.drift_towards(goal)
        self._goal = goal
        for index, value in values.items():
            self._stored[index] = value + self._drift

    def as_cells(self, grid: Grid) -> dict[Cell, float]:
        if self._goal is None:
            return {}
        h = self.function(grid, self._goal)
        return {grid.cell(index): h(index) for index in self._stored}


class _LearningPlanner(Planner):
    """Shared loop: lookahead, learn, one step."""

    def __init__(self, n: int = 300) -> None:
        super().__init__()
        if n <= 0:
            raise ValueError(f"n must be positive, got {n}")
        self.n = int(n)
        self._learned = LearnedHeuristic()

    def parameters(self) -> dict[str, int]:
        return {"n": self.n}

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
        self._learned.learn(target, updates)
        return first_step(tree.path, robot)

    @abstractmethod
    def updated_values(self, tree: SearchTree, h: Heuristic) -> dict[int, float]:
        """The new h values of the expanded cells, by the planner's learning rule."""


@register
class RTAAStar(_LearningPlanner):
    """Real-Time Adaptive A* (Koenig & Likhachev, AAMAS 2006): after the lookahead every
    expanded cell s gets h(s) = f(s*) - g(s), s* the best frontier node."""

    name = "rtaa"
    summary = "RTAA*: lookahead of n expansions, h(s) = f(best) - g(s) for expanded s"

    def updated_values(self, tree: SearchTree, h: Heuristic) -> dict[int, float]:
        f_best = tree.g[tree.chosen] + h(tree.chosen)
        return {s: f_best - tree.g[s] for s in tree.closed}


@register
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
