"""A flat-array A* for searches with no budget when nobody watches (headless runs, benchmarks).

It is the same algorithm as :func:`planners.bounded_astar.bounded_astar` without budgets or
events: same neighbour order, first-in first-out ties, no reopening, same fallback when the
target cannot be reached, so it returns the same path (``tests/test_astar_kernel.py`` checks).
It exists because the Python search keeps several dictionaries per node: a full A* on the
5000 x 5000 course map would need over 10 GB that way, and takes about 0.4 GB here. Large maps
run the compiled loops of planners.astar_loops; small ones (planners.kernel_choice) the same
loop in Python below, with heapq ordering (key, tie) pairs as the compiled heap does.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from planners.kernel_choice import WARM_UP_SIDE, compiled, needs_compiled, runs_compiled
from planners.maps.grid import Cell, Grid

_warmed_up = False


def warm_up(grid: Grid | None = None) -> None:
    """Before searching on ``grid`` (None: some large map), load the compiled loops (numba's
    disk cache, or compile them) by one search on a map just large enough for them, so that no
    timed move pays for it. A small map needs none, and numba is not loaded."""
    global _warmed_up
    if not _warmed_up and needs_compiled(grid):
        _warmed_up = True
        side = WARM_UP_SIDE
        compiled_astar(Grid.empty(side, side), (0, 0), (side - 1, side - 1), 1.0)


def compiled_astar(grid: Grid, start: Cell, goal: Cell, weight: float) -> tuple[list[Cell], int]:
    """The A* path from ``start`` to ``goal`` (``weight`` 0 for Dijkstra) and its expansions."""
    steps = grid.step_offsets()
    if not runs_compiled("astar_loops", grid.width, grid.height):
        path, expansions = _python_search(grid.padded_free(), grid.stride, grid.index(start),
                                          grid.index(goal), float(weight), steps,
                                          not grid.corner_cutting)
        return [grid.cell(i) for i in path], expansions
    path, expansions = compiled("astar_loops").search(
        np.frombuffer(grid.padded_free(), dtype=np.uint8),
        grid.stride,
        grid.index(start),
        grid.index(goal),
        float(weight),
        np.array([s[0] for s in steps], dtype=np.int64),
        np.array([s[1] for s in steps], dtype=np.float64),
        np.array([s[2] for s in steps], dtype=np.int64),
        np.array([s[3] for s in steps], dtype=np.int64),
        not grid.corner_cutting,
    )
    return [grid.cell(int(i)) for i in path], int(expansions)


def _python_search(free: bytes, stride: int, start: int, goal: int, weight: float,
                   steps: tuple[tuple[int, float, int, int], ...],
                   corners: bool) -> tuple[list[int], int]:
    """planners.astar_loops.search on a bytes layout, Python lists for its arrays."""
    g = [math.inf] * len(free)
    parent = [-1] * len(free)
    closed = bytearray(len(free))
    goal_x, goal_y = divmod(goal, stride)
    g[start] = 0.0
    h0 = math.hypot(start // stride - goal_x, start % stride - goal_y)
    heap = [(weight * h0, 0, start)]
    tie, expansions = 1, 0
    best, best_h = start, h0
    reached = False
    while heap:
        node = heapq.heappop(heap)[2]
        if closed[node]:
            continue
        if node == goal:
            reached = True
            break
        closed[node] = 1
        expansions += 1
        node_x, node_y = divmod(node, stride)
        h_node = math.hypot(node_x - goal_x, node_y - goal_y)
        if h_node < best_h or (h_node == best_h and node < best):
            best, best_h = node, h_node
        for offset, cost, side_a, side_b in steps:
            child = node + offset
            if not free[child] or closed[child]:
                continue
            if corners and side_a and (not free[node + side_a] or not free[node + side_b]):
                continue
            g_child = g[node] + cost
            if g_child >= g[child]:
                continue
            g[child] = g_child
            parent[child] = node
            child_x, child_y = divmod(child, stride)
            h = math.hypot(child_x - goal_x, child_y - goal_y)
            heapq.heappush(heap, (g_child + weight * h, tie, child))
            tie += 1
    node = goal if reached else best
    path = [node]
    while node != start:
        node = parent[node]
        path.append(node)
    path.reverse()
    return path, expansions
