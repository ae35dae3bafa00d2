"""Which loops a kernel runs: plain Python and numpy on small maps, numba's compiled ones on
large maps.

Loading numba and its cached kernels costs over a second in a fresh process (1.1 to 1.7 s on
the project's loaded test machine), more than any call on a small map costs in Python; on maps
of under ``SMALL_MAP_CELLS`` cells the kernels therefore never import numba, and a first call
costs what its work costs. Once a process has loaded a compiled module anyway (a large map, or
a benchmark's warm-up: planners.registry.warm_up), small maps use it too: it is 10 to 100 times
faster there. Both versions of a kernel give the same results (the same algorithm and tie
order; tests/test_kernel_paths.py compares them on random maps), so which one ran changes a
move only where a planner's search is cut by the clock.
"""

from __future__ import annotations

import importlib
import sys
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from planners.maps.grid import Grid

#: Maps with fewer cells than this are small: they never load numba.
SMALL_MAP_CELLS = 10_000
#: The side of the smallest square map that runs the compiled loops: warm-ups search one.
WARM_UP_SIDE = 100
#: Bytes of the block freed once so that the C allocator keeps freed blocks up to this size.
_KEPT_BLOCK = 1 << 24

_kept = False


def is_small(width: int, height: int) -> bool:
    """Is a ``width`` x ``height`` map small?"""
    return width * height < SMALL_MAP_CELLS


def needs_compiled(grid: Grid | None) -> bool:
    """Will planning on ``grid`` (None: on some large map) run compiled loops? What a warm-up
    asks before loading them."""
    return grid is None or not is_small(grid.width, grid.height)


def keep_freed_blocks() -> None:
    """Before the numpy loops first run in a process: let the C allocator reuse freed blocks
    of up to 16 MB. glibc's malloc serves a block over 128 KB by a fresh mmap and hands it back
    on free, so in a fresh process each of the loops' temporary arrays (hundreds of kilobytes
    a block of states) faults its pages in anew, a third of a first call's search time; once it
    frees a block it had mapped, it serves blocks up to that size from its heap instead
    (mallopt(3), the dynamic mmap threshold). So one 16 MB block is mapped and freed, untouched
    (microseconds); other allocators are not affected."""
    global _kept
    if not _kept:
        _kept = True
        block = np.empty(_KEPT_BLOCK, np.uint8)
        del block


def runs_compiled(module: str, width: int, height: int) -> bool:
    """Do the loops of ``planners.<module>`` run compiled on a ``width`` x ``height`` map?
    On a large map always; on a small one once this process has loaded them."""
    return not is_small(width, height) or is_loaded(module)


def padded_runs_compiled(module: str, size: int, stride: int) -> bool:
    """The same for a padded flat layout (``Grid.padded_free``) of ``size`` cells, ``stride``
    per column."""
    return runs_compiled(module, size // stride - 2, stride - 2)


def compiled(module: str) -> ModuleType:
    """The module of compiled loops ``planners.<module>``, imported (numba loads) on first use."""
    return importlib.import_module(f"planners.{module}")


def is_loaded(module: str) -> bool:
    """Has this process loaded ``planners.<module>`` (for a large map, or a warm-up)?"""
    return f"planners.{module}" in sys.modules
