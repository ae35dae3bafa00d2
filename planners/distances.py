"""Breadth-first distances in robot moves from one cell, computed only as far as asked.

A :class:`Reach` keeps its arrays between searches and undoes only the cells a search touched,
so many small searches on a large map cost what they explore, not the map's size. The loops are
in planners.distance_kernel (compiled on large maps).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from planners import distance_kernel
from planners.kernel_choice import WARM_UP_SIDE, keep_freed_blocks, needs_compiled
from planners.maps.grid import ROBOT_STEPS, Cell, Grid

UNREACHED = 0  # dist holds moves + 1 (see planners.distance_kernel)
_EVERYTHING = np.iinfo(np.int64).max


_warmed_up = False


def warm_up(grid: Grid | None = None) -> None:
    """Before planning on ``grid`` (None: some large map), load the compiled loops it will use
    (numba's disk cache, or compile them) by one search on a map just large enough for them,
    so that no timed move pays for it. A small map uses none, and numba is not loaded; the
    allocator is readied for the numpy loops there (kernel_choice.keep_freed_blocks)."""
    global _warmed_up
    if not needs_compiled(grid):
        keep_freed_blocks()
    if not _warmed_up and needs_compiled(grid):
        _warmed_up = True
        reach = Reach(Grid.empty(WARM_UP_SIDE, WARM_UP_SIDE))
        reach.start((0, 0))
        reach.extend()
        reach.start((0, 0))


class Reach:
    """Distances from :attr:`source` (after :meth:`start`), extended by :meth:`extend`."""

    def __init__(self, grid: Grid) -> None:
        self.grid = grid
        self.free = np.frombuffer(grid.padded_free(), dtype=np.uint8)
        self.dist = np.zeros(self.free.size, np.int32)
        self.queue = np.empty(self.free.size, np.int32)
        self._wanted = np.zeros(self.free.size, np.uint8)
        steps = grid.step_offsets()
        self._offsets = np.array([step[0] for step in steps], np.int64)
        self._side_a = np.array([step[2] for step in steps], np.int64)
        self._side_b = np.array([step[3] for step in steps], np.int64)
        self.head = self.tail = 0
        self.source: Cell | None = None

    @property
    def complete(self) -> bool:
        """Every cell the source's region holds has its distance."""
        return self.source is not None and self.head == self.tail

    def start(self, source: Cell) -> None:
        """Forget the last search and start one from ``source`` (which may be blocked)."""
        distance_kernel.forget(self.dist, self.queue, self.tail)
        index = self.grid.index(source)
        self.dist[index] = 1
        self.queue[0] = index
        self.head, self.tail = 0, 1
        self.source = source

    def extend(self, max_pops: int | None = None, wanted: Iterable[Cell] = ()) -> bool:
        """Continue for at most ``max_pops`` cells, or until every ``wanted`` cell is reached;
        True when each wanted cell (or, with none, every cell) has its distance."""
        indices = [self.grid.index(c) for c in wanted if self.grid.is_free(c)]
        missing = [i for i in indices if self.dist[i] == UNREACHED]
        if indices and not missing:
            return True
        self._wanted[missing] = 1
        pops = _EVERYTHING if max_pops is None else max_pops
        self.head, self.tail, remaining = distance_kernel.bfs(
            self.free, self._offsets, self._side_a, self._side_b, self.grid.corner_cutting,
            self.dist, self.queue, self.head, self.tail, pops, self._wanted,
            len(missing) if missing else -1,
        )
        self._wanted[missing] = 0
        return remaining == 0 if missing else self.complete

    def cells(self, start: int, stop: int) -> list[Cell]:
        """The cells reached in positions ``start`` to ``stop`` of the search order."""
        return [self.grid.cell(int(i)) for i in self.queue[start:stop]]

    def distance(self, cell: Cell) -> int | None:
        """Robot moves from the source to ``cell``, None if not reached (yet)."""
        if not self.grid.in_bounds(cell):
            return None
        value = int(self.dist[self.grid.index(cell)])
        return None if value == UNREACHED else value - 1


def around(cell: Cell) -> list[Cell]:
    """``cell`` and its eight neighbours: the cells a chase step compares."""
    return [cell] + [(cell[0] + dx, cell[1] + dy) for dx, dy in ROBOT_STEPS]
