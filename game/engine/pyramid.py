"""Blocked cells counted per block by powers of two, so a zoomed-out view shows every wall.

Sampling every k-th cell of a big map drops walls thinner than k cells; counting the blocked
cells of each k x k block keeps them (a block with any is a wall) and says how blocked the block
is, so a view can shade it from free to solid. Level k is built from level k / 2 on first use,
so all levels cost about a third of one pass over the map, once per grid.
"""

from __future__ import annotations

import numpy as np


def shade_levels(share: np.ndarray, levels: int, least: int = 1) -> np.ndarray:
    """The shade of blocks with these blocked shares, from 0 (free) to ``levels - 1`` (solid
    wall): ceil(share * (levels - 1)), but at least ``least`` for a block with any wall, so a
    view can keep a wall one cell thin in sight."""
    shade = np.ceil(share * (levels - 1)).astype(np.uint8)
    return np.where(share > 0, np.maximum(shade, least), 0).astype(np.uint8)


class BlockCounts:
    """``level(k)[i, j]`` is how many cells of block [k*i, k*i+k) x [k*j, k*j+k) are blocked,
    so a zoomed-out view can shade a block by how blocked it is instead of calling a block with
    one wall a wall. Built level by level, once per grid."""

    def __init__(self, blocked: np.ndarray) -> None:
        self.shape = blocked.shape
        self.levels: dict[int, np.ndarray] = {1: blocked}  # not copied: map7 is 25 MB as bool

    def level(self, step: int) -> np.ndarray:
        if step < 1 or step & (step - 1):
            raise ValueError(f"block counts are kept for powers of two, got {step}")
        if step not in self.levels:
            finer = self.level(step // 2)
            source = finer.view(np.uint8) if finer.dtype == bool else finer
            if source.shape[0] % 2 or source.shape[1] % 2:  # a free half block at the far edges
                source = np.pad(source, ((0, source.shape[0] % 2), (0, source.shape[1] % 2)))
            # Four strided adds: far quicker than reshaping and summing a map7-sized array.
            self.levels[step] = (source[0::2, 0::2].astype(np.int32) + source[1::2, 0::2]
                                 + source[0::2, 1::2] + source[1::2, 1::2])
        return self.levels[step]

    def fraction(self, x0: int, y0: int, x1: int, y1: int, step: int) -> np.ndarray:
        """The blocked share of each step x step block of the window (x0, y0 multiples of
        step); blocks cut by the map's far edge count only their cells inside it."""
        x1, y1 = min(x1, self.shape[0]), min(y1, self.shape[1])
        counts = self.level(step)[x0 // step:-(-x1 // step), y0 // step:-(-y1 // step)]
        xs = np.minimum(np.arange(x0, x1, step) + step, x1) - np.arange(x0, x1, step)
        ys = np.minimum(np.arange(y0, y1, step) + step, y1) - np.arange(y0, y1, step)
        return counts / np.outer(xs, ys)
