"""Colours of the desktop view: one per :class:`Layer`, a heat scale, and the chrome.

The map is drawn by looking codes up in :data:`LOOKUP`, so the legend, the tests and the
renderer read the same table.
"""

from __future__ import annotations

import numpy as np

from game.engine.layers import Layer

Colour = tuple[int, int, int]

LAYER_COLOURS: dict[Layer, Colour] = {
    Layer.FREE: (246, 246, 240),
    Layer.OBSTACLE: (48, 52, 62),
    Layer.OPEN: (132, 214, 132),
    Layer.OUTER: (250, 166, 52),
    Layer.EXPANDED: (160, 196, 242),
    Layer.TARGET_TRAIL: (246, 176, 196),
    Layer.ROBOT_TRAIL: (186, 160, 232),
    Layer.PATH: (250, 224, 56),
    Layer.FRONTIER: (222, 36, 200),
    Layer.TARGET: (214, 30, 40),
    Layer.ROBOT: (24, 88, 222),
    Layer.COARSE_BLOCKED: (222, 216, 204),
    Layer.COARSE_PATH: (252, 240, 186),
}

HEAT_LEVELS = 32
HEAT_BASE = len(Layer)  # codes from here up are free cells tinted by a learned h value
HEAT_LOW: Colour = (220, 244, 242)
HEAT_HIGH: Colour = (0, 118, 128)

CROSS = (34, 70, 150)  # the x over EXPANDED cells
GRID_LINE = (222, 222, 214)
RACE_TRAIL = (24, 150, 60)  # the planner's route beside the player's in a race
BACKGROUND = (28, 30, 36)
PANEL = (38, 41, 49)
TEXT = (228, 230, 235)
DIM_TEXT = (150, 155, 165)
ACCENT = (250, 224, 56)
WARNING = (250, 120, 100)
SHADE = (10, 12, 16, 238)


def heat_colours() -> np.ndarray:
    """HEAT_LEVELS colours from low to high learned h."""
    t = np.linspace(0.0, 1.0, HEAT_LEVELS)[:, None]
    return np.rint(np.array(HEAT_LOW) * (1 - t) + np.array(HEAT_HIGH) * t).astype(np.uint8)


def _lookup() -> np.ndarray:
    table = np.zeros((256, 3), dtype=np.uint8)
    for layer, colour in LAYER_COLOURS.items():
        table[layer] = colour
    table[HEAT_BASE:HEAT_BASE + HEAT_LEVELS] = heat_colours()
    return table


#: Code -> RGB for every code a frame can contain.
LOOKUP = _lookup()
