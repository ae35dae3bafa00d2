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
