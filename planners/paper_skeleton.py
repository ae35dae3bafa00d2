"""The paper's planner with its three decisions left to a student (lesson 11).

:class:`PaperPlannerSkeleton` is the seed paper's node-limited A* written out as one plain loop
on cells (no padded indices, no compiled kernels), so a student can read all of it. It keeps
the reading of the paper that ``limited-astar`` uses by default (OPEN's length counts heap
entries, ties in f go to the larger g, the search ends within capture distance of the target,
no frontier means stay) and emits the same events, so ``intercept check`` can compare a
student's planner with ``limited-astar`` event by event. What is left out are the three
methods a subclass writes: when *Full* becomes true, where a child goes once it is, and which
node the robot heads for when OPEN is empty.
"""

from __future__ import annotations

import heapq
import math
from collections import deque
from collections.abc import Generator
from itertools import count

from planners.events import (
    Emit,
    FrontierChosen,
    NodeExpanded,
    NodeOpened,
    OpenFull,
    OuterAdded,
    PathPlanned,
    SearchStarted,
)
from planners.maps.grid import Cell, Grid, chebyshev
from planners.protocol import Planner, SearchSteps, immediate

#: An entry of OPEN or OUTER: (f, -g, insertion number, cell). Python's heapq orders entries
#: by f, then by the larger g, then first in first out.
Entry = tuple[float, float, int, Cell]


class PaperPlannerSkeleton(Planner):
    """The paper's planner; a subclass writes :meth:`is_full`, :meth:`goes_to_outer` and
    :meth:`choose_node`. The robot walks the path to the chosen node, then plans again."""

    name = "paper-skeleton"
    summary = "the paper's planner with Full, OUTER and the chosen node left to write"

    def __init__(self, n: int = 300) -> None:
        super().__init__()
        if n <= 0:
            raise ValueError(f"n must be positive, got {n}")
        self.n = int(n)
        self._path: deque[Cell] = deque()

    # -- the three decisions ----------------------------------------------------------------

    def is_full(self, open_length: int) -> bool:
        """Whether the flag Full becomes true, given OPEN's length (its heap entries, stale
        ones included) at the top of the loop. Once true it stays true."""
        raise NotImplementedError("write is_full(open_length): when does Full become true?")

    def goes_to_outer(self, full: bool) -> bool:
        """Whether a child with a better g goes to OUTER (True) instead of OPEN (False)."""
        raise NotImplementedError("write goes_to_outer(full): where does a new child go?")

    def choose_node(self, outer: list[Entry], expanded: set[Cell]) -> Cell | None:
        """The node the robot heads for when OPEN is empty and the target was not reached:
        a cell of an OUTER entry (entries of expanded cells are stale), or None if none."""
        raise NotImplementedError("write choose_node(outer, expanded): which node is chosen?")

    # -- the planner ------------------------------------------------------------------------

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        self._path = deque()

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if self._path and self.grid.is_legal_robot_move(robot, self._path[0]):
            return (yield from immediate(self._path.popleft()))
        path = yield from self._search(self.grid, robot, target, emit)
        self._path = deque(path[1:])
        return self._path.popleft() if self._path else robot

    def _search(self, grid: Grid, start: Cell, goal: Cell,
                emit: Emit) -> Generator[None, None, list[Cell]]:
        """One search: A* from the robot, OPEN capped by the three decisions; yields after
        each expansion and returns the path to the chosen node."""

        def h(cell: Cell) -> float:
            return math.hypot(cell[0] - goal[0], cell[1] - goal[1])

        tie = count()
        g: dict[Cell, float] = {start: 0.0}
        parent: dict[Cell, Cell] = {}
        expanded: set[Cell] = set()
        open_heap: list[Entry] = [(h(start), 0.0, next(tie), start)]
        outer: list[Entry] = []
        full = False
        reached: Cell | None = None
        if emit is not None:
            emit(SearchStarted(start, goal, self.n))
            emit(NodeOpened(start, 0.0, h(start), None))
        while open_heap:
            if not full and self.is_full(len(open_heap)):
                full = True
                if emit is not None:
                    emit(OpenFull(len(open_heap), len(expanded)))
            entry = heapq.heappop(open_heap)
            node = entry[3]
            if node in expanded:
                continue  # stale: expanded already from a better entry
            if chebyshev(node, goal) <= 1:
                reached = node
                break
            expanded.add(node)
            if emit is not None:
                emit(NodeExpanded(node, g[node]))
            for child, cost in grid.robot_neighbours(node):
                if child in expanded:
                    continue
                g_child = g[node] + cost
                if g_child >= g.get(child, math.inf):
                    continue
                g[child], parent[child] = g_child, node
                f_child = g_child + h(child)
                child_entry = (f_child, -g_child, next(tie), child)
                if self.goes_to_outer(full):
                    heapq.heappush(outer, child_entry)
                    if emit is not None:
                        emit(OuterAdded(child, g_child, f_child))
                else:
                    heapq.heappush(open_heap, child_entry)
                    if emit is not None:
                        emit(NodeOpened(child, g_child, h(child), node))
            yield
        chosen = reached if reached is not None else self.choose_node(outer, expanded)
        if chosen is None or chosen not in g:
            chosen = start  # nothing to head for: stay
        path = [chosen]
        while path[-1] != start:
            path.append(parent[path[-1]])
        path.reverse()
        if emit is not None:
            emit(FrontierChosen(chosen, g[chosen] + h(chosen)))
            emit(PathPlanned(tuple(path)))
        return path
