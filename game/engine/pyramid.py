"""Obstacles pooled by powers of two, so a zoomed-out view shows every wall.

Sampling every k-th cell of a big map drops walls thinner than k cells; a pooled cell is an
obstacle when any cell of its k x k block is one. Level k is built from level k / 2 on first use,
so a whole pyramid costs about a third of one pass over the map, once per grid.
"""

from __future__ import annotations

import numpy as np

from game.engine.layers import pool_window


class ObstaclePyramid:
    """``level(k)[i, j]`` says whether any cell of block [k*i, k*i+k) x [k*j, k*j+k) is blocked."""

    def __init__(self, blocked: np.ndarray) -> None:
        self.levels: dict[int, np.ndarray] = {1: blocked}

    def level(self, step: int) -> np.ndarray:
        if step < 1 or step & (step - 1):
            raise ValueError(f"pyramid levels are powers of two, got {step}")
        if step not in self.levels:
            self.levels[step] = pool_window(self.level(step // 2), 2)
        return self.levels[step]
