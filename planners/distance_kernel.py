"""Compiled breadth-first distances over the robot's moves, for chase and the interceptor.

Cells are flat indices of the grid's padded layout (``Grid.padded_free``: a blocked border, so no
bounds checks). ``dist`` holds one more than the robot moves from the source (0: not reached
yet, so a new array is all zeros: the system maps its pages only as they are touched, which
keeps a search over a small part of a 5000 x 5000 map cheap) and ``queue``
the cells in the order they were reached, so a search can stop early, resume later, and be
undone cheaply by resetting only the cells it reached. The robot's moves are symmetric (only
the destination is checked, the same two orthogonal cells for a diagonal either way), so the
distance from the target's cell to a robot cell is the robot's distance to the target's cell.

Kept apart so that importing the planners does not load numba.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def bfs(free: np.ndarray, offsets: np.ndarray, side_a: np.ndarray, side_b: np.ndarray,
        corner_cutting: bool, dist: np.ndarray, queue: np.ndarray, head: int, tail: int,
        max_pops: int, wanted: np.ndarray, remaining: int) -> tuple[int, int, int]:
    """Continue the search: pop at most ``max_pops`` cells from queue[head:tail].

    ``offsets`` are the robot's 8 moves as flat offsets, ``side_a``/``side_b`` the two
    orthogonal cells a diagonal passes between (checked only without corner cutting).
    ``wanted`` marks cells (nonzero) whose distance the caller needs: with ``remaining`` > 0
    the search stops as soon as that many of them have been reached (remaining < 0: no such
    stop). Returns (head, tail, remaining); the search is complete when head == tail.
    """
    pops = 0
    track = remaining > 0
    while head < tail and pops < max_pops and remaining != 0:
        cell = queue[head]
        head += 1
        pops += 1
        level = dist[cell] + 1
        for k in range(8):
            child = cell + offsets[k]
            if free[child] == 0 or dist[child] != 0:
                continue
            if not corner_cutting and side_a[k] != 0:
                if free[cell + side_a[k]] == 0 or free[cell + side_b[k]] == 0:
                    continue
            dist[child] = level
            queue[tail] = child
            tail += 1
            if track and wanted[child]:
                remaining -= 1
    return head, tail, remaining


@njit(cache=True)
def forget(dist: np.ndarray, queue: np.ndarray, tail: int) -> None:
    """Mark the cells queue[:tail] unreached again."""
    for i in range(tail):
        dist[queue[i]] = 0
