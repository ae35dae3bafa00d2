"""The picture of a world as one small integer per cell, shared by every renderer.

Each renderer (pygame surfaces, Textual half blocks, PNG export, the plain-text view used in
tests and docs) maps these codes to its own colours or characters, so all of them agree on what
is drawn on top of what.
"""

from __future__ import annotations

from collections.abc import Iterable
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
