"""Pure drawing: a scene and a viewport in, rich Strips of half-block characters out.

Each character shows two pixels with ``▀``: foreground = upper pixel, background = lower one.
Pixels carry a *paint* index: 0 for outside the map, ``layer + 1`` for a Layer code, and
``CURSOR`` for the editing cursor. Styles are built once per palette and pair of paints.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from rich.segment import Segment
from rich.style import Style
from textual.strip import Strip

from game.engine.layers import Layer, layer_codes_window
from game.engine.palette import Theme
from game.engine.palette import palette as project_palette
from game.engine.scene import Scene
from planners.maps.grid import Cell
from tui.viewport import Viewport

HALF_BLOCK = "▀"
VOID = 0
CURSOR = len(Layer) + 1

def _hex_colours(theme: Theme) -> dict[str, str]:
    colours = {layer.name: theme.hex(rgb) for layer, rgb in theme.layers.items()}
    return colours | {mark: theme.hex(rgb) for mark, rgb in theme.marks.items()}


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
    return colours[Layer(paint - 1).name]


@lru_cache(maxsize=4096)
def _segment(palette: str, upper: int, lower: int, length: int) -> Segment:
    style = Style(color=paint_colour(palette, upper), bgcolor=paint_colour(palette, lower))
    return Segment(HALF_BLOCK * length, style)


@dataclass
class TerminalScene(Scene):
    """What to draw, plus the edit cursor."""

    cursor: Cell | None = None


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
    px, py = (x0 - ox) // z, (y0 - oy) // z
    paints[px : px + codes.shape[0], py : py + codes.shape[1]] = codes + 1
    if scene.cursor is not None:
        cx, cy = (scene.cursor[0] - ox) // z, (scene.cursor[1] - oy) // z
        if 0 <= cx < view.cols and 0 <= cy < view.pixel_rows:
            paints[cx, cy] = CURSOR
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


def render_scene(scene: TerminalScene, view: Viewport, palette: str = "dark") -> list[Strip]:
    return paints_to_strips(view_paints(scene, view), palette)

