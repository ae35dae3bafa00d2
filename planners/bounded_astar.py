"""One A* search with an optional node budget, shared by every A*-family planner.

Two budgets exist because the literature uses two:

* ``open_limit`` is the paper's: OPEN stops growing once n nodes have entered it; children
  generated after that go to OUTER instead, and the search runs until OPEN is empty (so it
  expands at most n nodes). The robot then heads for the OUTER node with the least f.
  With ``open_cap="size"`` OPEN's *current* size is held at n instead, a looser reading of
  the paper that keeps expanding past n nodes (kept as an option to compare the two).
* ``expansion_limit`` is RTAA*'s and LSS-LRTA*'s: stop after n expansions; the frontier is what
  is left in OPEN.

Ties in f are broken by insertion order (first in, first out), so runs are reproducible.
Closed nodes are never reopened (the Euclidean heuristic is consistent for these costs).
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


def bounded_astar(
    grid: Grid,
    start_cell: Cell,
    goal_cell: Cell,
    heuristic: Heuristic,
    emit: Emit,
    *,
    weight: float = 1.0,
    open_limit: int | None = None,
    open_cap: str = "inserted",
    goal_radius: int = 0,
    expansion_limit: int | None = None,
) -> Generator[None, None, SearchTree]:
    """A* from the robot to the target; yields after each expansion, returns the tree.

    The search ends when it pops the goal, or with ``goal_radius`` = 1 any cell within capture
    distance of it (Chebyshev distance at most 1).
    """
    if open_cap not in ("inserted", "size"):
        raise ValueError(f"open_cap must be 'inserted' or 'size', got {open_cap!r}")
    free = grid.padded_free()
    steps = grid.step_offsets()
    check_corners = not grid.corner_cutting
    start, goal = grid.index(start_cell), grid.index(goal_cell)
    tie = count()
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {}
    h_cache: dict[int, float] = {start: heuristic(start)}
    closed: set[int] = set()
    expanded: list[int] = []
    open_heap: list[tuple[float, int, int]] = [(weight * h_cache[start], next(tie), start)]
    outer_heap: list[tuple[float, int, int]] = []
    in_outer: set[int] = set()
    opened = {start}
    stride = grid.stride
    goal_x, goal_y = divmod(goal, stride)
    reached = False

    if emit is not None:
        emit(SearchStarted(start_cell, goal_cell, open_limit or expansion_limit))
        emit(NodeOpened(start_cell, 0.0, h_cache[start], None))

    while open_heap:
        f, order, node = heapq.heappop(open_heap)
        if node in closed or f > g[node] + weight * h_cache[node]:
            continue  # a stale heap entry
        node_x, node_y = divmod(node, stride)
        if max(abs(node_x - goal_x), abs(node_y - goal_y)) <= goal_radius:
            reached = True
            heapq.heappush(open_heap, (f, order, node))  # back, in its place
            break
        if expansion_limit is not None and len(expanded) >= expansion_limit:
            heapq.heappush(open_heap, (f, order, node))  # back, in its place
            break
        closed.add(node)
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
            if child in in_outer or (
                child not in opened
                and open_limit is not None
                and (len(opened) if open_cap == "inserted" else len(opened) - len(expanded))
                >= open_limit
            ):
                in_outer.add(child)
                heapq.heappush(outer_heap, (f_child, next(tie), child))
                if emit is not None:
                    emit(OuterAdded(grid.cell(child), g_child, f_child))
            else:
                opened.add(child)
                heapq.heappush(open_heap, (f_child, next(tie), child))
                if emit is not None:
                    emit(NodeOpened(grid.cell(child), g_child, h_child, grid.cell(node)))
        yield

    frontier_heap = open_heap if open_limit is None or reached else outer_heap
    chosen, chosen_f = _best_frontier(frontier_heap, g, h_cache, closed, weight)
    if chosen is None:
        # Nothing left to head for (the target cannot be reached): go to the expanded cell
        # closest to the target in straight line.
        straight = euclidean_to(grid, goal_cell)
        chosen = min(expanded or [start], key=lambda n: (straight(n), n))
        chosen_f = g[chosen] + weight * h_cache[chosen]
    frontier = sorted({n for _, _, n in frontier_heap if n not in closed})
    tree = SearchTree(grid, start, g, parent, expanded, frontier, chosen, chosen_f, reached)
    tree.path = [grid.cell(n) for n in backtrack(parent, start, chosen)]
    if emit is not None:
        emit(FrontierChosen(grid.cell(chosen), chosen_f))
        emit(PathPlanned(tuple(tree.path)))
    return tree


def _best_frontier(
    heap: list[tuple[float, int, int]],
    g: dict[int, float],
    h: dict[int, float],
    closed: set[int],
    weight: float,
) -> tuple[int | None, float]:
    """The frontier node with the least current f, skipping stale entries."""
    for f, _, node in sorted(heap):
        if node not in closed and f <= g[node] + weight * h[node]:
            return node, f
    return None, math.inf
