"""A compiled A* for searches with no budget when nobody watches (headless runs, benchmarks).

It is the same algorithm as :func:`planners.bounded_astar.bounded_astar` without budgets or
events: same neighbour order, first-in first-out ties, no reopening, same fallback when the
target cannot be reached, so it returns the same path (``tests/test_astar_kernel.py`` checks).
It exists because the Python search keeps several dictionaries per node: a full A* on the
5000 x 5000 course map would need over 10 GB that way, and takes about 0.4 GB here.
"""

from __future__ import annotations

import numpy as np

from planners.maps.grid import Cell, Grid


def _search():
    from planners.astar_loops import search

    return search


def compiled_astar(grid: Grid, start: Cell, goal: Cell, weight: float) -> tuple[list[Cell], int]:
    """The A* path from ``start`` to ``goal`` (``weight`` 0 for Dijkstra) and its expansions."""
    steps = grid.step_offsets()
    free = np.frombuffer(grid.padded_free(), dtype=np.uint8)
    path, expansions = _search()(
        free,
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
