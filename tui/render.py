"""Pure drawing: a scene and a viewport in, rich Strips of half-block characters out.

Each character shows two pixels with ``▀``: foreground = upper pixel, background = lower one.
Pixels carry a *paint* index: 0 for outside the map, ``layer + 1`` for a Layer code, and
``CURSOR`` for the editing cursor. Styles are built once per palette and pair of paints.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from rich.segment import Segment
from rich.style import Style
from textual.strip import Strip

from game.engine.heat import heat_levels, tint_free
from game.engine.layers import Layer, layer_codes_window
from game.engine.palette import Theme
from game.engine.palette import palette as project_palette
from game.engine.scene import Scene
from planners.maps.grid import Cell
from tui.viewport import Viewport

HALF_BLOCK = "▀"
VOID = 0
CURSOR = len(Layer) + 1
HIGHLIGHT = CURSOR + 1  # a cell a lesson points at
HEAT_BASE = HIGHLIGHT + 1  # free cells tinted by learned h, HEAT_LEVELS paints from here
HEAT_LEVELS = 16

def _hex_colours(theme: Theme) -> dict[str, str]:
    colours = {layer.name: theme.hex(rgb) for layer, rgb in theme.layers.items()}
    heat = {f"heat{i}": theme.hex(tuple(int(v) for v in rgb))
            for i, rgb in enumerate(theme.heat(HEAT_LEVELS))}
    return colours | {mark: theme.hex(rgb) for mark, rgb in theme.marks.items()} | heat


#: Colours per Layer name (and mark: "void" is outside the map) for the dark and light themes,
#: from the project's one palette.
PALETTES: dict[str, dict[str, str]] = {
    name: _hex_colours(theme) for name, theme in project_palette().themes.items()
}


def palette_for(dark: bool) -> str:
    """The grid palette that suits a dark or a light Textual theme."""
    return "dark" if dark else "light"


def paint_colour(palette: str, paint: int) -> str:
    colours = PALETTES[palette]
    if paint == VOID:
        return colours["void"]
    if paint == CURSOR:
        return colours["cursor"]
    if paint == HIGHLIGHT:
        return colours["highlight"]
    if paint >= HEAT_BASE:
        return colours[f"heat{paint - HEAT_BASE}"]
    return colours[Layer(paint - 1).name]


@lru_cache(maxsize=4096)
def _segment(palette: str, upper: int, lower: int, length: int) -> Segment:
    style = Style(color=paint_colour(palette, upper), bgcolor=paint_colour(palette, lower))
    return Segment(HALF_BLOCK * length, style)


@dataclass
class TerminalScene(Scene):
    """What to draw, plus the edit cursor and the cells a lesson points at."""

    cursor: Cell | None = None
    highlights: Sequence[Cell] = ()


def view_paints(scene: TerminalScene, view: Viewport) -> np.ndarray:
    """Paint indices of every pixel, indexed [col, pixel row] with pixel row 0 at the bottom."""
    paints = np.zeros((view.cols, view.pixel_rows), dtype=np.uint8)
    z = view.zoom
    ox, oy = view.origin
    span_x, span_y = view.span
    x0, y0 = max(ox, 0), max(oy, 0)
    x1, y1 = min(ox + span_x, scene.grid.width), min(oy + span_y, scene.grid.height)
    if x0 >= x1 or y0 >= y1:
        return paints
    codes = layer_codes_window(
        scene.grid, scene.robot, scene.target, (x0, y0, x1, y1, z), scene.overlay,
        scene.robot_trail, scene.target_trail,
    )
    if scene.overlay is not None and scene.overlay.learned:
        cells, levels = heat_levels(scene.overlay.learned, HEAT_LEVELS)
        tint_free(codes, cells, levels, (x0, y0, x1, y1, z), Layer.FREE, HEAT_BASE - 1)
    px, py = (x0 - ox) // z, (y0 - oy) // z
    paints[px : px + codes.shape[0], py : py + codes.shape[1]] = codes + 1
    marks = [(cell, HIGHLIGHT) for cell in scene.highlights]
    if scene.cursor is not None:
        marks.append((scene.cursor, CURSOR))
    for cell, paint in marks:
        cx, cy = (cell[0] - ox) // z, (cell[1] - oy) // z
        if 0 <= cx < view.cols and 0 <= cy < view.pixel_rows:
            paints[cx, cy] = paint
    return paints


def paints_to_strips(paints: np.ndarray, palette: str) -> list[Strip]:
    """One Strip per character row from the top; runs of equal pairs share one Segment."""
    cols, pixel_rows = paints.shape
    padded = np.zeros((cols, pixel_rows + pixel_rows % 2), dtype=np.int32)
    padded[:, :pixel_rows] = paints
    strips = []
    for top in range(padded.shape[1] - 1, 0, -2):
        upper, lower = padded[:, top], padded[:, top - 1]
        pairs = upper * 256 + lower
        starts = np.flatnonzero(np.diff(pairs, prepend=-1))
        ends = np.append(starts[1:], cols)
        segments = [
            _segment(palette, int(upper[s]), int(lower[s]), int(e - s))
            for s, e in zip(starts, ends, strict=False)
        ]
        strips.append(Strip(segments, cols))
    return strips


def render_scene(scene: TerminalScene, view: Viewport, palette: str = "dark",
                 magnify: int = 1) -> list[Strip]:
    """The scene's strips; ``magnify`` draws every pixel as a magnify x magnify square."""
    paints = view_paints(scene, view)
    if magnify > 1:
        paints = np.repeat(np.repeat(paints, magnify, axis=0), magnify, axis=1)
    return paints_to_strips(paints, palette)

