"""Colours of the desktop view: one per :class:`Layer`, a heat scale, and the chrome.

The map is drawn by looking codes up in :data:`LOOKUP`, so the legend, the tests and the
renderer read the same table, made from the project's one palette.
"""

from __future__ import annotations

import numpy as np

from game.engine.layers import Layer
from game.engine.palette import palette

Colour = tuple[int, int, int]

#: The map's colours come from the project's palette (assets/palette.toml); the window's own
#: chrome (panel, text) is set here.
THEME = palette().themes["light"]
LAYER_COLOURS: dict[Layer, Colour] = THEME.layers

HEAT_LEVELS = 32
HEAT_BASE = len(Layer)  # codes from here up are free cells tinted by a learned h value
CROSS = THEME.marks["cross"]  # the x over EXPANDED cells
HIGHLIGHT = THEME.marks["highlight"]  # the frame round cells a lesson points at
GRID_LINE = (222, 222, 214)
RACE_TRAIL = (24, 150, 60)  # the planner's route beside the player's in a race
BACKGROUND = (28, 30, 36)
PANEL = (38, 41, 49)
TEXT = (228, 230, 235)
DIM_TEXT = (150, 155, 165)
ACCENT = (250, 224, 56)
WARNING = (250, 120, 100)
SHADE = (10, 12, 16, 238)


def _lookup() -> np.ndarray:
    table = np.zeros((256, 3), dtype=np.uint8)
    for layer, colour in LAYER_COLOURS.items():
        table[layer] = colour
    table[HEAT_BASE:HEAT_BASE + HEAT_LEVELS] = THEME.heat(HEAT_LEVELS)
    return table


#: Code -> RGB for every code a frame can contain.
LOOKUP = _lookup()
