"""The inner loops of the joint-state search (planners.joint_search), behind the oracle and the
interceptor.

Cells are flat indices of the grid's padded layout (``Grid.padded_free``, a blocked border, so
no bounds checks). A joint state is a (robot, target) pair of such indices, stored in two int32
arrays in breadth-first order, so each BFS level is a contiguous slice. The visited set is an
open-addressing hash table of int64 keys ``target * cells + robot`` (-1 = empty slot) with
linear probing, kept at most half full. A search begun with the numpy loops keeps them, and
each state's parent; where it fits, its visited set is a bitset instead (``dense_table``),
which only the numpy loops read.

Large maps run the compiled loops of planners.oracle_loops; small ones (planners.kernel_choice)
the numpy loops of planners.oracle_numpy, which give the same states in the same order. The
table is valid for either (a key sits after an unbroken run of taken slots from its hash slot),
so both can work on it.
"""

from __future__ import annotations

from types import ModuleType

import numpy as np

from planners import oracle_numpy
from planners.kernel_choice import compiled, is_loaded, padded_runs_compiled
from planners.oracle_layout import (
    EMPTY,
    LEVEL_CAUGHT,
    LEVEL_DONE,
    LEVEL_FULL,
    MAX_SUCCESSORS,
    MINIMAX,
    STATIONARY,
    UNBOUNDED,
)

__all__ = ["EMPTY", "LEVEL_CAUGHT", "LEVEL_DONE", "LEVEL_FULL", "MAX_SUCCESSORS", "MINIMAX",
           "STATIONARY", "UNBOUNDED", "dense_table", "expand_level", "find_predecessor", "insert",
           "rehash", "reply_of", "runs_numpy"]


def _loops(free: np.ndarray, stride: int) -> ModuleType:
    """The module whose loops search this map."""
    if padded_runs_compiled("oracle_loops", free.size, stride):
        return compiled("oracle_loops")
    return oracle_numpy


def runs_numpy(free: np.ndarray, stride: int) -> bool:
    """Would a search begun now on this map run the numpy loops?"""
    return _loops(free, stride) is oracle_numpy


def dense_table(cells: int, keys: np.ndarray | None = None) -> np.ndarray | None:
    """A visited bitset for a numpy search on a map of ``cells`` padded cells, holding ``keys``
    (a copy of a search rebuilds it); None where it would be too large (the hash table)."""
    return oracle_numpy.dense_table(cells, keys)


def insert(table: np.ndarray, shift: np.uint64, key: int) -> bool:
    """Add ``key``; True when it was not in the table yet. (One key: Python on any map.)"""
    return oracle_numpy.insert(table, shift, key)


def rehash(old: np.ndarray, table: np.ndarray, shift: np.uint64) -> None:
    """Move every key of ``old`` into the empty ``table`` of twice its size (compiled when a
    large map has loaded the compiled loops, else with numpy)."""
    if is_loaded("oracle_loops"):
        compiled("oracle_loops").rehash(old, table, shift)
    else:
        oracle_numpy.rehash(old, table, shift)


def expand_level(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                 robots: np.ndarray, targets: np.ndarray, start: int, stop: int, count: int,
                 room: int, table: np.ndarray, shift: np.uint64, ordered: bool, reach: int,
                 parents: np.ndarray | None = None) -> tuple[int, int, int, int]:
    """Expand states[start:stop], appending unseen successors whose robot is at most ``reach``
    cells from its target (Chebyshev; UNBOUNDED: any) at states[count:] (and, given
    ``parents``, each one's parent index at ``parents[count:]``: only the numpy loops keep
    them, and a search that does runs them to its end): when
    ``ordered``, each state's children nearest the target's reply first (straight line, then the
    kernel's order), so that the first optimal trajectory found leans towards the target like a
    chase; otherwise in the kernel's order, which keeps neighbouring cells together in memory
    (about twice as fast on large levels).

    Returns (status, next index to expand, new count, catching robot cell):
    LEVEL_CAUGHT when the state at the returned index can catch by moving to that cell,
    LEVEL_FULL when expanding the state at the index could take the count past ``room`` (the
    caller's bound: array capacity, half the table, or its state limit),
    LEVEL_DONE when the slice is expanded.
    """
    if parents is not None:
        return oracle_numpy.expand_level(free, stride, corner_cutting, model, robots, targets,
                                         start, stop, count, room, table, shift, ordered,
                                         reach, parents)
    return _loops(free, stride).expand_level(free, stride, corner_cutting, model, robots,
                                             targets, start, stop, count, room, table, shift,
                                             ordered, reach)


def find_predecessor(free: np.ndarray, stride: int, corner_cutting: bool, model: int,
                     robots: np.ndarray, targets: np.ndarray, start: int, stop: int, robot: int,
                     target: int) -> int:
    """Index in states[start:stop] of a state with (robot, target) as a successor, or -1."""
    return _loops(free, stride).find_predecessor(free, stride, corner_cutting, model, robots,
                                                 targets, start, stop, robot, target)


def reply_of(free: np.ndarray, stride: int, model: int, robot: int, target: int) -> int:
    """The modelled reply for one state, for callers outside the kernels."""
    return _loops(free, stride).reply_of(free, stride, model, robot, target)
