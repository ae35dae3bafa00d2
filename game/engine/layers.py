"""The picture of a world as one small integer per cell, shared by every renderer.

Each renderer (pygame surfaces, Textual half blocks, PNG export, the plain-text view used in
tests and docs) maps these codes to its own colours or characters, so all of them agree on what
is drawn on top of what.
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import chain
from enum import IntEnum

import numpy as np

from game.engine.overlay import SearchOverlay
from planners.grid import Cell, Grid


class Layer(IntEnum):
    """Cell codes, later ones drawn over earlier ones."""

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


#: One character per layer for the plain-text view.
TEXT_SYMBOLS = {
    Layer.FREE: ".",
    Layer.OBSTACLE: "#",
    Layer.OPEN: "o",
    Layer.OUTER: "u",
    Layer.EXPANDED: "x",
    Layer.TARGET_TRAIL: "-",
    Layer.ROBOT_TRAIL: "+",
    Layer.PATH: "*",
    Layer.FRONTIER: "F",
    Layer.TARGET: "T",
    Layer.ROBOT: "R",
}

LEGEND = {
    Layer.FREE: "free",
    Layer.OBSTACLE: "obstacle",
    Layer.OPEN: "OPEN (generated, waiting)",
    Layer.OUTER: "OUTER (beyond the node limit)",
    Layer.EXPANDED: "EXPANDED",
    Layer.TARGET_TRAIL: "target trail",
    Layer.ROBOT_TRAIL: "robot trail",
    Layer.PATH: "planned path",
    Layer.FRONTIER: "chosen frontier node",
    Layer.TARGET: "target",
    Layer.ROBOT: "robot",
}


def _paint(codes: np.ndarray, cells: Iterable[Cell], layer: Layer) -> None:
    cells = list(cells)
    if cells:
        xs, ys = np.array(cells).T
        codes[xs, ys] = layer


def layer_codes(
    grid: Grid,
    robot: Cell,
    target: Cell,
    overlay: SearchOverlay | None = None,
    robot_trail: Iterable[Cell] = (),
    target_trail: Iterable[Cell] = (),
) -> np.ndarray:
    """A uint8 array indexed [x, y] with the topmost :class:`Layer` of every cell."""
    codes = grid.blocked.astype(np.uint8)  # FREE = 0, OBSTACLE = 1
    if overlay is not None:
        _paint(codes, overlay.open, Layer.OPEN)
        _paint(codes, overlay.outer, Layer.OUTER)
        _paint(codes, overlay.expanded, Layer.EXPANDED)
    _paint(codes, target_trail, Layer.TARGET_TRAIL)
    _paint(codes, robot_trail, Layer.ROBOT_TRAIL)
    if overlay is not None:
        _paint(codes, overlay.path, Layer.PATH)
        if overlay.frontier is not None:
            _paint(codes, [overlay.frontier], Layer.FRONTIER)
    _paint(codes, [target], Layer.TARGET)
    _paint(codes, [robot], Layer.ROBOT)
    return codes


def render_text(codes: np.ndarray) -> str:
    """The codes as text, one line per y from the top (largest y) down, x to the right."""
    lookup = np.array([TEXT_SYMBOLS[layer] for layer in Layer])
    return "\n".join("".join(row) for row in lookup[codes.T[::-1]])


def _paint_window(
    codes: np.ndarray, cells: Iterable[Cell], layer: Layer, window: tuple[int, int, int, int],
    block: int,
) -> None:
    """Set the blocks holding ``cells`` to ``layer``; cells outside the window are skipped.

    ``cells`` are (x, y) tuples, or anything with ``__array__`` giving an n x 2 integer array (a
    front end may keep a large set that way). Layers are painted in increasing order over
    obstacle codes, so plain assignment leaves every block at the maximum of its cells' codes.
    """
    if hasattr(cells, "__array__"):
        xy = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
    else:
        xy = np.fromiter(chain.from_iterable(cells), dtype=np.int64).reshape(-1, 2)
    if xy.size == 0:
        return
    x0, y0, x1, y1 = window
    xs, ys = xy[:, 0], xy[:, 1]
    inside = (xs >= x0) & (xs < x1) & (ys >= y0) & (ys < y1)
    codes[(xs[inside] - x0) // block, (ys[inside] - y0) // block] = layer


def layer_codes_window(
    grid: Grid,
    x0: int,
    y0: int,
    x1: int,
    y1: int,
    robot: Cell,
    target: Cell,
    overlay: SearchOverlay | None = None,
    robot_trail: Iterable[Cell] = (),
    target_trail: Iterable[Cell] = (),
    block: int = 1,
) -> np.ndarray:
    """The codes of cells [x0, x1) x [y0, y1) only, optionally pooled into block x block squares.

    A pooled square shows the topmost layer of its cells (codes are ordered by drawing priority,
    so it is their maximum); squares at the far edges may be partly outside the window. Only the
    window's slice of the grid and the overlay's cells are touched, so a view of a huge map costs
    about its own size. With ``block=1`` it equals ``layer_codes(...)[x0:x1, y0:y1]``.
    """
    if not (0 <= x0 < x1 <= grid.width and 0 <= y0 < y1 <= grid.height) or block < 1:
        raise ValueError(f"window [{x0}, {x1}) x [{y0}, {y1}) / {block} is not inside {grid!r}")
    window = (x0, y0, x1, y1)
    blocked = grid.blocked[x0:x1, y0:y1]
    if block == 1:
        codes = blocked.astype(np.uint8)
    else:
        width, height = -(-(x1 - x0) // block), -(-(y1 - y0) // block)
        if blocked.shape != (width * block, height * block):
            padded = np.zeros((width * block, height * block), dtype=bool)
            padded[: x1 - x0, : y1 - y0] = blocked
            blocked = padded
        # One axis at a time: about three times faster than reducing both axes at once.
        columns = blocked.reshape(width, block, height * block).any(axis=1)
        codes = columns.reshape(width, height, block).any(axis=2).astype(np.uint8)
    if overlay is not None:
        _paint_window(codes, overlay.open, Layer.OPEN, window, block)
        _paint_window(codes, overlay.outer, Layer.OUTER, window, block)
        _paint_window(codes, overlay.expanded, Layer.EXPANDED, window, block)
    _paint_window(codes, target_trail, Layer.TARGET_TRAIL, window, block)
    _paint_window(codes, robot_trail, Layer.ROBOT_TRAIL, window, block)
    if overlay is not None:
        _paint_window(codes, overlay.path, Layer.PATH, window, block)
        if overlay.frontier is not None:
            _paint_window(codes, [overlay.frontier], Layer.FRONTIER, window, block)
    _paint_window(codes, [target], Layer.TARGET, window, block)
    _paint_window(codes, [robot], Layer.ROBOT, window, block)
    return codes
