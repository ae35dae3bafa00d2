"""The heat map of learned h (RTAA*, LSS-LRTA*): levels per cell, drawn over free cells, the
same in every renderer."""

from __future__ import annotations

import numpy as np

from game.engine.layers import Window
from planners.maps.grid import Cell


def heat_levels(learned: dict[Cell, float], levels: int) -> tuple[np.ndarray, np.ndarray]:
    """The cells with a learned h as an (N, 2) array, and each one's level from 0 (the lowest
    value learned) to ``levels - 1`` (the highest)."""
    cells = np.array(list(learned), dtype=np.int64).reshape(-1, 2)
    values = np.fromiter(learned.values(), dtype=float, count=len(learned))
    if not len(values):
        return cells, np.empty(0, np.uint8)
    span = max(float(values.max() - values.min()), 1e-9)
    scaled = (values - values.min()) / span * (levels - 1)
    return cells, np.rint(scaled).astype(np.uint8)


def tint_free(codes: np.ndarray, cells: np.ndarray, levels: np.ndarray, window: Window,
              free: int, base: int) -> None:
    """Give the window's ``free`` codes among ``cells`` the code ``base + level``, in place
    (codes indexed [(x - x0) // step, (y - y0) // step]); other layers stay on top."""
    if not len(levels):
        return
    x0, y0, x1, y1, step = window
    xs, ys = cells[:, 0], cells[:, 1]
    inside = (xs >= x0) & (xs < x1) & (ys >= y0) & (ys < y1)
    sx, sy = (xs[inside] - x0) // step, (ys[inside] - y0) // step
    is_free = codes[sx, sy] == free
    codes[sx[is_free], sy[is_free]] = base + levels[inside][is_free]
