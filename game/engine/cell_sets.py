"""Search sets that keep their cells as a numpy array too, so a frame of a huge search is cheap.

The overlay keeps OPEN, EXPANDED and OUTER in these, so every renderer reads them as arrays.

Converting a set of 100 000 (x, y) tuples to an array takes tens of milliseconds, every frame;
the overlay's EXPANDED and OUTER sets only grow during a search, so an array kept beside them
makes drawing them a slice. OPEN also loses cells; its array is rebuilt when read after a
removal (OPEN stays small next to EXPANDED).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, MutableSet
from itertools import chain
from typing import Any

import numpy as np

from planners.maps.grid import Cell


class CellSet(MutableSet[Cell]):
    """A set of cells readable as an n x 2 integer array with ``np.asarray``.

    Added cells wait in a list and join the array when it is next read, so adding stays about
    as cheap as adding to a set, and each frame converts only the cells added since the last one.
    """

    def __init__(self, cells: Iterable[Cell] = ()) -> None:
        self._cells: set[Cell] = set()
        self._array = np.empty((0, 2), dtype=np.int64)
        self._size = 0
        self._added: list[Cell] = []
        self._stale = False
        for cell in cells:
            self.add(cell)

    def __contains__(self, cell: object) -> bool:
        return cell in self._cells

    def __iter__(self) -> Iterator[Cell]:
        return iter(self._cells)

    def __len__(self) -> int:
        return len(self._cells)

    def __repr__(self) -> str:
        return f"CellSet({self._cells!r})"

    def add(self, cell: Cell) -> None:
        if cell not in self._cells:
            self._cells.add(cell)
            self._added.append(cell)

    def discard(self, cell: Cell) -> None:
        if cell in self._cells:
            self._cells.discard(cell)
            self._stale = True

    def clear(self) -> None:
        self._cells.clear()
        self._added.clear()
        self._size = 0
        self._stale = False

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        if self._stale:  # a cell left: start again from the set
            self._added, self._size, self._stale = list(self._cells), 0, False
        if self._added:
            new = _as_array(self._added)
            end = self._size + len(new)
            if end > len(self._array):
                grown = np.empty((max(end, 2 * len(self._array)), 2), dtype=np.int64)
                grown[: self._size] = self._array[: self._size]
                self._array = grown
            self._array[self._size : end] = new
            self._size = end
            self._added = []
        cells = self._array[: self._size]
        return cells if dtype is None else cells.astype(dtype)


def _as_array(cells: list[Cell]) -> np.ndarray:
    return np.fromiter(chain.from_iterable(cells), dtype=np.int64).reshape(-1, 2)
