"""Obstacles pooled by powers of two, so a zoomed-out view shows every wall.

Sampling every k-th cell of a big map drops walls thinner than k cells; a pooled cell is an
obstacle when any cell of its k x k block is one. Level k is built from level k / 2 on first use,
so a whole pyramid costs about a third of one pass over the map, once per grid.
"""

from __future__ import annotations

import numpy as np


def pool_twice(blocked: np.ndarray) -> np.ndarray:
    """Any-pool 2 x 2 blocks (an odd edge is padded with free cells)."""
    width, height = blocked.shape
    padded = np.zeros((width + width % 2, height + height % 2), dtype=bool)
    padded[:width, :height] = blocked
    return padded.reshape(padded.shape[0] // 2, 2, padded.shape[1] // 2, 2).any(axis=(1, 3))


class ObstaclePyramid:
    """``level(k)[i, j]`` says whether any cell of block [k*i, k*i+k) x [k*j, k*j+k) is blocked."""

    def __init__(self, blocked: np.ndarray) -> None:
        self.levels: dict[int, np.ndarray] = {1: blocked}

    def level(self, step: int) -> np.ndarray:
        if step < 1 or step & (step - 1):
            raise ValueError(f"pyramid levels are powers of two, got {step}")
        if step not in self.levels:
            self.levels[step] = pool_twice(self.level(step // 2))
        return self.levels[step]
