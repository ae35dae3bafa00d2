"""The compiled loops of planners.distance_kernel, for large maps (see planners.kernel_choice).

Kept apart so that importing the planners, or planning on a small map, does not load numba.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def bfs(free: np.ndarray, offsets: np.ndarray, side_a: np.ndarray, side_b: np.ndarray,
        corner_cutting: bool, dist: np.ndarray, queue: np.ndarray, head: int, tail: int,
        max_pops: int, wanted: np.ndarray, remaining: int) -> tuple[int, int, int]:
    """The compiled ``planners.distance_kernel.bfs`` (its docstring says what it does)."""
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
