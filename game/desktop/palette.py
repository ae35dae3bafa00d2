"""Colours of the desktop view: one per :class:`Layer`, a heat scale, and the chrome, in the
light or the dark theme of the project's one palette (assets/palette.toml).

The map is drawn by looking codes up in :data:`LOOKUP`, so the legend, the tests and the
renderer read the same table. Everything reads these module attributes when it draws, so
:func:`use_theme` switches the whole window (map, legend, panel) at the next frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from game.engine.layers import Layer
from game.engine.palette import THEMES, Theme, palette
from game.engine.raster import colour_table

Colour = tuple[int, int, int]


@dataclass(frozen=True)
class Chrome:
    """The window's own colours around the map (the map's come from the palette)."""

    panel: Colour
    text: Colour
    dim_text: Colour
    accent: Colour
    warning: Colour
    good: Colour
    grid_line: Colour
    shade: tuple[int, int, int, int]  # over the map behind the help and questions


CHROME = {
    "light": Chrome(panel=(232, 233, 236), text=(30, 32, 38), dim_text=(96, 101, 112),
                    accent=(150, 96, 0), warning=(190, 40, 30), good=(20, 120, 40),
                    grid_line=(222, 222, 214),
                    shade=(246, 246, 242, 238)),
    "dark": Chrome(panel=(38, 41, 49), text=(228, 230, 235), dim_text=(150, 155, 165),
                   accent=(250, 224, 56), warning=(250, 120, 100), good=(140, 220, 140),
                   grid_line=(60, 64, 74),
                   shade=(10, 12, 16, 238)),
}


# Set by use_theme below.
THEME: Theme = palette().themes["light"]
LAYER_COLOURS: dict[Layer, Colour]
LOOKUP: np.ndarray  # code -> RGB for every code a frame can contain
CROSS: Colour  # the x over EXPANDED cells
HIGHLIGHT: Colour  # the frame round the cells a lesson points at
CURSOR: Colour  # the frame round Edit's keyboard cursor
BACKGROUND: Colour  # around the map and under the status bar: the palette's void
GRID_LINE: Colour
RACE_TRAIL: Colour  # the planner's route beside the player's in a race
PANEL: Colour
TEXT: Colour
DIM_TEXT: Colour
ACCENT: Colour
WARNING: Colour
GOOD: Colour
SHADE: tuple[int, int, int, int]


def use_theme(name: str) -> None:
    """Draw from now on in theme ``name`` ("light" or "dark")."""
    if name not in THEMES:
        raise ValueError(f"unknown theme {name!r}; choose {' or '.join(THEMES)}")
    theme, chrome = palette().themes[name], CHROME[name]
    globals().update(
        THEME=theme, LAYER_COLOURS=theme.layers, LOOKUP=colour_table(theme),
        CROSS=theme.marks["cross"], HIGHLIGHT=theme.marks["highlight"],
        CURSOR=theme.marks["cursor"], BACKGROUND=theme.marks["void"],
        RACE_TRAIL=theme.marks["route"], GRID_LINE=chrome.grid_line, PANEL=chrome.panel,
        TEXT=chrome.text, DIM_TEXT=chrome.dim_text, ACCENT=chrome.accent,
        WARNING=chrome.warning, GOOD=chrome.good, SHADE=chrome.shade,
    )


def other_theme() -> str:
    """The theme a toggle switches to."""
    return "light" if THEME.name == "dark" else "dark"


use_theme("light")
