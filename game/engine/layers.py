"""The picture of a world as one small integer per cell, shared by every renderer.

Each renderer (pygame surfaces, Textual half blocks, PNG and GIF export) maps these codes to its
colours from the one palette (:mod:`game.engine.palette`), so all of them agree on what is drawn
on top of what.
"""

from __future__ import annotations

from collections.abc import Iterable
from enum import IntEnum
from itertools import chain

import numpy as np

from game.engine.overlay import SearchOverlay
from planners.maps.grid import Cell, Grid


class Layer(IntEnum):
    """Cell codes, later ones drawn over earlier ones, but for those added after ROBOT: the
    de-sized map's two tint free cells only (they lie under everything but the map), and the
    interceptor's prediction of the target and its planned interception cell are drawn over
    the search and the trails, under the robot and the target."""

    FREE = 0
    OBSTACLE = 1
    OPEN = 2
    OUTER = 3
    EXPANDED = 4
    TARGET_TRAIL = 5
    ROBOT_TRAIL = 6
    PATH = 7
    FRONTIER = 8
    TARGET = 9
    ROBOT = 10
    COARSE_BLOCKED = 11
    COARSE_PATH = 12
    PREDICTED = 13
    INTERCEPTION = 14


#: A rectangle of cells ``x0 <= x < x1, y0 <= y < y1`` sampled every ``step`` cells.
Window = tuple[int, int, int, int, int]


CellSource = Iterable[Cell] | np.ndarray


def _cell_array(cells: CellSource) -> np.ndarray:
    """Cells as an (N, 2) int array. Arrays, and sets that offer ``__array__``, pass through,
    so a front end can keep a large set as an array instead of converting it every frame."""
    if hasattr(cells, "__array__"):
        return np.asarray(cells, dtype=np.int64).reshape(-1, 2)
    return np.fromiter(chain.from_iterable(cells), dtype=np.int64).reshape(-1, 2)


def _paint(codes: np.ndarray, cells: CellSource, layer: Layer, window: Window) -> None:
    x0, y0, x1, y1, step = window
    array = _cell_array(cells)
    if not len(array):
        return
    xs, ys = array[:, 0], array[:, 1]
    inside = (xs >= x0) & (xs < x1) & (ys >= y0) & (ys < y1)
    codes[(xs[inside] - x0) // step, (ys[inside] - y0) // step] = layer


def _paint_blocks(codes: np.ndarray, overlay: SearchOverlay, window: Window) -> None:
    """Tint the free cells of the de-sized map's blocked blocks and of its path's blocks."""
    assert overlay.coarse_blocked is not None
    x0, y0, x1, y1, step = window
    block = overlay.coarse_block
    xs = np.arange(x0, x1, step) // block  # the block of each code's first cell
    ys = np.arange(y0, y1, step) // block
    free = codes == Layer.FREE
    codes[overlay.coarse_blocked[np.ix_(xs, ys)] & free] = Layer.COARSE_BLOCKED
    if overlay.coarse_path:
        path = np.zeros(overlay.coarse_blocked.shape, dtype=bool)
        path[tuple(np.array(overlay.coarse_path).T)] = True
        codes[path[np.ix_(xs, ys)] & free] = Layer.COARSE_PATH


def pool_window(blocked: np.ndarray, step: int) -> np.ndarray:
    """Any-pool step x step blocks (partial blocks at the far edges included)."""
    if step == 1:
        return blocked
    width, height = -(-blocked.shape[0] // step), -(-blocked.shape[1] // step)
    if blocked.shape != (width * step, height * step):
        padded = np.zeros((width * step, height * step), dtype=bool)
        padded[: blocked.shape[0], : blocked.shape[1]] = blocked
        blocked = padded
    # One axis at a time: about three times faster than reducing both axes at once.
    columns = blocked.reshape(width, step, height * step).any(axis=1)
    return columns.reshape(width, height, step).any(axis=2)


def layer_codes_window(
    grid: Grid,
    robot: Cell,
    target: Cell,
    window: Window,
    overlay: SearchOverlay | None = None,
    robot_trail: CellSource = (),
    target_trail: CellSource = (),
    pooled: np.ndarray | None = None,
) -> np.ndarray:
    """The codes of a window only, indexed [(x - x0) // step, (y - y0) // step].

    Large maps are drawn a screenful at a time, one code per step x step block: a block shows
    the topmost layer of its cells, the one painted last (the order of the calls below, which
    is :class:`Layer`'s for codes up to ROBOT but not for the later ones: the de-sized map
    tints free blocks first and the interceptor's cells go under the robot and the target),
    so thin walls, the robot or an EXPANDED cell never disappear when zoomed out.
    Only the window's slice of the grid and the overlay's cells are touched. ``pooled``, the
    obstacles already any-pooled over step x step blocks (:mod:`game.engine.pyramid`; x0 and
    y0 multiples of step), saves pooling the window again every frame.
    """
    x0, y0, x1, y1, step = window
    x1, y1 = min(x1, grid.width), min(y1, grid.height)
    window = (x0, y0, x1, y1, step)
    if pooled is not None:
        obstacles = pooled[x0 // step:-(-x1 // step), y0 // step:-(-y1 // step)]
    else:
        obstacles = pool_window(grid.blocked[x0:x1, y0:y1], step)
    codes = obstacles.astype(np.uint8)  # FREE = 0, OBSTACLE = 1
    if overlay is not None and overlay.coarse_blocked is not None:
        _paint_blocks(codes, overlay, window)
    if overlay is not None:
        _paint(codes, overlay.open, Layer.OPEN, window)
        _paint(codes, overlay.outer, Layer.OUTER, window)
        _paint(codes, overlay.expanded, Layer.EXPANDED, window)
    _paint(codes, target_trail, Layer.TARGET_TRAIL, window)
    _paint(codes, robot_trail, Layer.ROBOT_TRAIL, window)
    if overlay is not None:
        _paint(codes, overlay.path, Layer.PATH, window)
        if overlay.frontier is not None:
            _paint(codes, [overlay.frontier], Layer.FRONTIER, window)
        _paint(codes, overlay.predicted, Layer.PREDICTED, window)
        if overlay.interception is not None:
            _paint(codes, [overlay.interception], Layer.INTERCEPTION, window)
    _paint(codes, [target], Layer.TARGET, window)
    _paint(codes, [robot], Layer.ROBOT, window)
    return codes


def layer_codes(
    grid: Grid,
    robot: Cell,
    target: Cell,
    overlay: SearchOverlay | None = None,
    robot_trail: Iterable[Cell] = (),
    target_trail: Iterable[Cell] = (),
) -> np.ndarray:
    """A uint8 array indexed [x, y] with the topmost :class:`Layer` of every cell."""
    window = (0, 0, grid.width, grid.height, 1)
    return layer_codes_window(grid, robot, target, window, overlay, robot_trail, target_trail)
