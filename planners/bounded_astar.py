"""One A* search with an optional node budget, shared by every A*-family planner.

Two budgets exist because the literature uses two:

* ``open_limit`` is the paper's (:class:`OpenLimit`): a flag Full is set, once and for good,
  when "the length of OPEN" reaches n at the top of a loop iteration; from then on OPEN is only
  drained (every node in it is still expanded) and every child with a better g goes to OUTER.
  The robot then heads for the OUTER node with the least f. What "the length of OPEN" counts is
  the one detail the paper leaves open that moves its figures (``OpenLimit.counts``).
* ``expansion_limit`` is RTAA*'s and LSS-LRTA*'s: stop after n expansions; the frontier is what
  is left in OPEN.

``ties`` orders nodes of equal f: ``"fifo"`` (first in, first out) or ``"deeper-first"`` (the
larger g first, then first in, first out: the reading that reproduces the paper's figures).
``goal_test`` says when the search has reached the target: ``"target-cell"`` (the node removed
from OPEN is the target's cell), ``"capture-distance"`` (it is within capture distance of it,
max(|dx|, |dy|) <= 1) or ``"target-generated"`` (the paper's pseudocode taken literally: a child
generated on the target's cell goes to OUTER and ends the search). An entry removed from OPEN
whose node is already expanded is skipped; otherwise the node is expanded with its current g.
Closed nodes are never reopened (the Euclidean heuristic is consistent for these costs). The
start is expanded even when it is blocked (the course's map7 starts the robot on a wall).
The search works on the grid's padded flat layout; cells appear only in events and results.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Generator
from dataclasses import dataclass, field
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
from planners.maps.grid import Cell, Grid

Heuristic = Callable[[int], float]


@dataclass
class SearchTree:
    """What one search leaves behind, in flat indices of the grid's padded layout."""

    grid: Grid
    start: int
    g: dict[int, float]
    parent: dict[int, int]
    closed: list[int]
    frontier: list[int]
    chosen: int
    chosen_f: float
    reached_goal: bool
    path: list[Cell] = field(default_factory=list)


def euclidean_to(grid: Grid, goal: Cell) -> Heuristic:
    """The straight-line distance from a flat index to ``goal``."""
    stride = grid.stride
    gx, gy = goal[0] + 1, goal[1] + 1
    hypot = math.hypot

    def h(index: int) -> float:
        x, y = divmod(index, stride)
        return hypot(x - gx, y - gy)

    return h


def zero_heuristic(index: int) -> float:
    return 0.0


def backtrack(tree_parent: dict[int, int], start: int, node: int) -> list[int]:
    """Flat indices from ``start`` to ``node`` through the parent map."""
    path = [node]
    while node != start:
        node = tree_parent[node]
        path.append(node)
    path.reverse()
    return path


TIES = ("fifo", "deeper-first")
GOAL_TESTS = ("target-cell", "capture-distance", "target-generated")
OPEN_COUNTS = ("heap-entries", "distinct-nodes", "insertions")
NO_FRONTIER = ("closest", "stay")


def check_choice(name: str, value: str, choices: tuple[str, ...]) -> None:
    """A one-line error naming the choices, for options given as text."""
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(choices)}; got {value!r}")


@dataclass(frozen=True)
class OpenLimit:
    """The paper's cap: Full becomes true once the length of OPEN reaches ``n``.

    ``counts`` is what that length counts: ``"heap-entries"`` (entries of the priority queue,
    including those made stale by a later, better g: the reading that reproduces the paper),
    ``"distinct-nodes"`` (nodes waiting in OPEN, each once) or ``"insertions"`` (entries ever
    put into OPEN, so a call expands about n nodes at most).
    """

    n: int
    counts: str = "heap-entries"

    def __post_init__(self) -> None:
        if self.n <= 0:
            raise ValueError(f"n must be positive, got {self.n}")
        check_choice("open_limit_counts", self.counts, OPEN_COUNTS)


def bounded_astar(
    grid: Grid,
    start_cell: Cell,
    goal_cell: Cell,
    heuristic: Heuristic,
    emit: Emit,
    *,
    weight: float = 1.0,
    open_limit: OpenLimit | None = None,
    expansion_limit: int | None = None,
    goal_test: str = "target-cell",
    ties: str = "fifo",
    no_frontier: str = "closest",
    goal_box: tuple[Cell, Cell] | None = None,
) -> Generator[None, None, SearchTree]:
    """A* from the robot to the target; yields after each expansion, returns the tree.

    ``no_frontier`` says where to head when there is nothing left to head for (everything
    reachable was expanded and the target was not reached): ``"closest"``, the expanded cell
    closest to the target in straight line, or ``"stay"`` (the paper). ``goal_box`` (lowest
    and highest corner cells) replaces the goal test on removal by "the node is in this box",
    for a search that may end anywhere in a region (the de-sized planner's next block).
    """
    check_choice("goal_test", goal_test, GOAL_TESTS)
    check_choice("ties", ties, TIES)
    check_choice("no_frontier", no_frontier, NO_FRONTIER)
    free = grid.padded_free()
    steps = grid.step_offsets()
    check_corners = not grid.corner_cutting
    start, goal = grid.index(start_cell), grid.index(goal_cell)
    tie = count()
    deeper_first = ties == "deeper-first"
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {}
    h_cache: dict[int, float] = {start: heuristic(start)}
    closed: set[int] = set()
    expanded: list[int] = []
    # Entries (f, -g or 0, insertion number, node): the second field is the tie rule.
    open_heap: list[tuple[float, float, int, int]] = [
        (weight * h_cache[start], 0.0, next(tie), start)
    ]
    outer_heap: list[tuple[float, float, int, int]] = []
    waiting = {start}  # nodes with an entry in OPEN, not yet expanded
    insertions = 1
    full = False
    stride = grid.stride
    radius = 1 if goal_test == "capture-distance" else 0
    if goal_box is None:
        goal_box = ((goal_cell[0] - radius, goal_cell[1] - radius),
                    (goal_cell[0] + radius, goal_cell[1] + radius))
    (low_x, low_y), (high_x, high_y) = ((x + 1, y + 1) for x, y in goal_box)  # padded
    test_removed = goal_test != "target-generated"
    reached: int | None = None

    if emit is not None:
        emit(SearchStarted(start_cell, goal_cell, open_limit.n if open_limit else expansion_limit))
        emit(NodeOpened(start_cell, 0.0, h_cache[start], None))

    while open_heap and reached is None:
        if open_limit is not None and not full:
            length = (
                len(open_heap) if open_limit.counts == "heap-entries"
                else len(waiting) if open_limit.counts == "distinct-nodes"
                else insertions
            )
            if length >= open_limit.n:
                full = True
                if emit is not None:
                    emit(OpenFull(length, len(expanded)))
        entry = heapq.heappop(open_heap)
        node = entry[3]
        if node in closed:
            continue  # a stale entry: the node was expanded from a better one
        node_x, node_y = divmod(node, stride)
        if test_removed and low_x <= node_x <= high_x and low_y <= node_y <= high_y:
            reached = node
            heapq.heappush(open_heap, entry)  # back, in its place: it is on the frontier
            break
        if expansion_limit is not None and len(expanded) >= expansion_limit:
            heapq.heappush(open_heap, entry)  # back, in its place
            break
        closed.add(node)
        waiting.discard(node)
        expanded.append(node)
        g_node = g[node]
        if emit is not None:
            emit(NodeExpanded(grid.cell(node), g_node))
        for offset, cost, side_a, side_b in steps:
            child = node + offset
            if not free[child] or child in closed:
                continue
            if check_corners and side_a and not (free[node + side_a] and free[node + side_b]):
                continue
            g_child = g_node + cost
            if g_child >= g.get(child, math.inf):
                continue
            g[child] = g_child
            parent[child] = node
            h_child = h_cache.get(child)
            if h_child is None:
                h_child = h_cache[child] = heuristic(child)
            f_child = g_child + weight * h_child
            entry = (f_child, -g_child if deeper_first else 0.0, next(tie), child)
            if full or (not test_removed and child == goal):
                heapq.heappush(outer_heap, entry)
                if emit is not None:
                    emit(OuterAdded(grid.cell(child), g_child, f_child))
                if not test_removed and child == goal:
                    reached = child
                    break
            else:
                heapq.heappush(open_heap, entry)
                waiting.add(child)
                insertions += 1
                if emit is not None:
                    emit(NodeOpened(grid.cell(child), g_child, h_child, grid.cell(node)))
        yield

    frontier_heap = open_heap if open_limit is None else outer_heap
    chosen = reached if reached is not None else _best_frontier(frontier_heap, closed)
    if chosen is None:
        straight = euclidean_to(grid, goal_cell)
        chosen = start if no_frontier == "stay" else min(
            expanded or [start], key=lambda n: (straight(n), n)
        )
    chosen_f = g[chosen] + weight * h_cache[chosen]
    frontier = sorted({entry[3] for entry in frontier_heap if entry[3] not in closed})
    tree = SearchTree(grid, start, g, parent, expanded, frontier, chosen, chosen_f,
                      reached is not None)
    tree.path = [grid.cell(n) for n in backtrack(parent, start, chosen)]
    if emit is not None:
        emit(FrontierChosen(grid.cell(chosen), chosen_f))
        emit(PathPlanned(tuple(tree.path)))
    return tree


def _best_frontier(heap: list[tuple[float, float, int, int]], closed: set[int]) -> int | None:
    """The frontier node first in the heap's order, skipping expanded nodes. Its first entry
    carries its current g: a later, better g made an entry that comes earlier."""
    for entry in sorted(heap):
        if entry[3] not in closed:
            return entry[3]
    return None
