"""Pure drawing: a scene and a viewport in, rich Strips of half-block characters out.

Each character shows two pixels with ``▀``: foreground = upper pixel, background = lower one.
Pixels carry a *paint* index: 0 for outside the map, ``layer + 1`` for a Layer code, then the
edit cursor, a lesson's highlight, the planner's route after a race, the heat scale of learned
h and the shades of
partly blocked blocks (zoomed out). Zoomed in, a cell spans several characters and EXPANDED
cells get the paper's x as box-drawing glyphs. Styles are built once per palette and pair.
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
from game.engine.palette import HEAT_LEVELS, SHADE_LEVELS, Theme
from game.engine.palette import palette as project_palette
from game.engine.pyramid import BlockCounts, shade_levels
from game.engine.scene import Scene
from planners.maps.grid import Cell
from tui.viewport import Viewport

HALF_BLOCK = "▀"
VOID = 0
CURSOR = len(Layer) + 1
HIGHLIGHT = CURSOR + 1  # a cell a lesson points at
ROUTE = HIGHLIGHT + 1
#: The paint index of the first heat colour: in this table the layer codes start at 1 (0 is
#: the void) and the cursor, highlight and route come before it, so it is not the raster's
#: HEAT_CODE_BASE.
HEAT_PAINT_BASE = ROUTE + 1
#: Zoomed out, a block a share s of whose cells are blocked gets shade ceil(s * (SHADES - 1))
#: (the engine's shade_levels): 0 is free ground, the last is a solid wall, and one wall in a
#: block still shows faintly.
SHADES = SHADE_LEVELS
SHADE_BASE = HEAT_PAINT_BASE + HEAT_LEVELS

#: Glyphs drawn over EXPANDED cells; index 0 is the plain half block.
GLYPHS = ("", "╳", "╲", "╱", " ")
#: The x of an EXPANDED cell by pixels per cell: one row of glyph indices per character row of
#: the cell (from the top), one index per character column.
CROSSES: dict[int, tuple[tuple[int, ...], ...]] = {
    2: ((1, 1),),
    4: ((4, 2, 3, 4), (4, 3, 2, 4)),
}


def _paint_table(theme: Theme) -> list[str]:
    """The hex colour of every paint index, in the theme's colours."""
    table = [theme.hex(theme.marks["void"])]
    table += [theme.hex(theme.layers[layer]) for layer in Layer]
    table += [theme.hex(theme.marks[mark]) for mark in ("cursor", "highlight", "route")]
    table += [theme.hex(tuple(int(v) for v in rgb)) for rgb in theme.heat(HEAT_LEVELS)]
    table += [theme.hex(tuple(int(v) for v in rgb)) for rgb in theme.shades(SHADES)]
    return table


#: Colours per paint index for the dark and light themes, from the project's one palette.
PAINTS: dict[str, list[str]] = {
    name: _paint_table(theme) for name, theme in project_palette().themes.items()
}
CROSS_COLOURS = {name: theme.hex(theme.marks["cross"])
                 for name, theme in project_palette().themes.items()}


def palette_for(dark: bool) -> str:
    """The grid palette that suits a dark or a light Textual theme."""
    return "dark" if dark else "light"


def paint_colour(palette: str, paint: int) -> str:
    return PAINTS[palette][paint]


@lru_cache(maxsize=4096)
def _segment(palette: str, upper: int, lower: int, glyph: int, length: int) -> Segment:
    if glyph:
        style = Style(color=CROSS_COLOURS[palette], bgcolor=paint_colour(palette, lower))
        return Segment(GLYPHS[glyph] * length, style)
    style = Style(color=paint_colour(palette, upper), bgcolor=paint_colour(palette, lower))
    return Segment(HALF_BLOCK * length, style)


@dataclass
class TerminalScene(Scene):
    """What to draw, plus the edit cursor, the outline of the brush under the mouse (its
    lowest and highest cell), the cells a lesson points at and, after a race, the planner's
    route."""

    cursor: Cell | None = None
    brush: tuple[Cell, Cell] | None = None
    highlights: Sequence[Cell] = ()
    route: Sequence[Cell] = ()


@dataclass
class Frame:
    """Paint indices [col, pixel row from the bottom] and glyph indices [col, row from the
    top] of one view."""

    paints: np.ndarray
    glyphs: np.ndarray


def _cell_paints(scene: TerminalScene, window: tuple[int, int, int, int, int],
                 counts: BlockCounts | None) -> np.ndarray:
    """Paint indices per block of the window: layers, learned h, shades, the route, a
    lesson's highlights and the cursor."""
    x0, y0, x1, y1, step = window
    learned = scene.overlay.learned if scene.overlay is not None else {}
    if step > 1 and counts is None:
        counts = BlockCounts(scene.grid.blocked)
    pooled = counts.level(step) > 0 if counts is not None and step > 1 else None
    codes = layer_codes_window(
        scene.grid, scene.robot, scene.target, window, scene.overlay,
        scene.robot_trail, scene.target_trail, pooled,
    )
    cells, levels = heat_levels(learned, HEAT_LEVELS)
    tint_free(codes, cells, levels, window, Layer.FREE, HEAT_PAINT_BASE - 1)
    if counts is not None and step > 1:
        share = counts.fraction(x0, y0, x1, y1, step)
        walls = (codes <= Layer.OBSTACLE) & (share > 0)
        codes[walls] = SHADE_BASE - 1 + shade_levels(share[walls], SHADES)
    paints = codes + 1
    _mark(paints, window, scene.route, ROUTE, spare=(Layer.ROBOT + 1, Layer.TARGET + 1))
    _mark(paints, window, scene.highlights, HIGHLIGHT)
    if scene.brush is not None:
        _mark(paints, window, outline(*scene.brush), CURSOR)
    if scene.cursor is not None:
        _mark(paints, window, [scene.cursor], CURSOR)
    return paints


def outline(low: Cell, high: Cell) -> list[Cell]:
    """The cells on the border of the box from ``low`` to ``high`` (both included)."""
    (x0, y0), (x1, y1) = low, high
    ring = {(x, y) for x in range(x0, x1 + 1) for y in (y0, y1)}
    ring |= {(x, y) for y in range(y0, y1 + 1) for x in (x0, x1)}
    return sorted(ring)


def _mark(paints: np.ndarray, window: tuple[int, int, int, int, int], cells: Sequence[Cell],
          paint: int, spare: tuple[int, ...] = ()) -> None:
    """Paint the blocks holding ``cells``, except those already showing a paint in ``spare``."""
    x0, y0, x1, y1, step = window
    array = np.array(cells, dtype=np.int64).reshape(-1, 2)
    xs, ys = array[:, 0], array[:, 1]
    inside = (xs >= x0) & (xs < x1) & (ys >= y0) & (ys < y1)
    bx, by = (xs[inside] - x0) // step, (ys[inside] - y0) // step
    keep = ~np.isin(paints[bx, by], spare)
    paints[bx[keep], by[keep]] = paint


def view_frame(scene: TerminalScene, view: Viewport, counts: BlockCounts | None = None) -> Frame:
    """The paints and glyphs of every pixel and character of the view."""
    paints = np.zeros((view.cols, view.pixel_rows), dtype=np.uint8)
    glyphs = np.zeros((view.cols, view.rows), dtype=np.uint8)
    z, m = view.zoom, view.magnify
    ox, oy = view.origin
    span_x, span_y = view.span
    x0, y0 = max(ox, 0), max(oy, 0)
    x1, y1 = min(ox + span_x, scene.grid.width), min(oy + span_y, scene.grid.height)
    if x0 >= x1 or y0 >= y1:
        return Frame(paints, glyphs)
    blocks = _cell_paints(scene, (x0, y0, x1, y1, z), counts)
    px, py = (x0 - ox) * m // z, (y0 - oy) * m // z
    pixels = np.repeat(np.repeat(blocks, m, axis=0), m, axis=1)
    pixels = pixels[: view.cols - px, : view.pixel_rows - py]
    paints[px : px + pixels.shape[0], py : py + pixels.shape[1]] = pixels
    if z > 1:
        _whole_characters(paints, view, (scene.robot, scene.target))
    if m in CROSSES:
        _cross_glyphs(glyphs, paints, view, (px, py))
    return Frame(paints, glyphs)


def _whole_characters(paints: np.ndarray, view: Viewport, cells: Sequence[Cell]) -> None:
    """Zoomed out, the robot's and the target's pixels fill their whole character (hiding the
    block that shares it), so a big map's whole view shows each as a character, not half of
    one. A character's two pixels are rows 2k and 2k + 1 from the bottom."""
    marks = (Layer.ROBOT + 1, Layer.TARGET + 1)
    for x, y in cells:
        col = (x - view.origin[0]) * view.magnify // view.zoom
        row = (y - view.origin[1]) * view.magnify // view.zoom
        if not (0 <= col < paints.shape[0] and 0 <= row < paints.shape[1]):
            continue
        partner = row ^ 1
        if paints[col, row] in marks and partner < paints.shape[1] \
                and paints[col, partner] not in marks:
            paints[col, partner] = paints[col, row]


def _cross_glyphs(glyphs: np.ndarray, paints: np.ndarray, view: Viewport,
                  offset: tuple[int, int]) -> None:
    """The x of every EXPANDED cell: each character takes the glyph of its place in its cell."""
    m, pattern = view.magnify, np.array(CROSSES[view.magnify], dtype=np.uint8)
    upper = paints[:, view.pixel_rows - 1 :: -2]  # the upper pixel of each character row
    cols, rows = np.nonzero(upper == Layer.EXPANDED + 1)
    pixel = view.pixel_rows - 1 - 2 * rows
    local_x = (cols - offset[0]) % m
    local_row = (m - 1 - (pixel - offset[1]) % m) // 2
    glyphs[cols, rows] = pattern[local_row, local_x]


def frame_to_strips(frame: Frame, palette: str) -> list[Strip]:
    """One Strip per character row from the top; runs of equal characters share a Segment."""
    paints, glyphs = frame.paints, frame.glyphs
    cols, pixel_rows = paints.shape
    padded = np.zeros((cols, pixel_rows + pixel_rows % 2), dtype=np.int32)
    padded[:, :pixel_rows] = paints
    strips = []
    for row, top in enumerate(range(padded.shape[1] - 1, 0, -2)):
        upper, lower, glyph = padded[:, top], padded[:, top - 1], glyphs[:, row].astype(np.int32)
        keys = glyph * 65536 + upper * 256 + lower
        starts = np.flatnonzero(np.diff(keys, prepend=-1))
        ends = np.append(starts[1:], cols)
        segments = [
            _segment(palette, int(upper[s]), int(lower[s]), int(glyph[s]), int(e - s))
            for s, e in zip(starts, ends, strict=False)
        ]
        strips.append(Strip(segments, cols))
    return strips


def render_scene(scene: TerminalScene, view: Viewport, palette: str = "dark",
                 counts: BlockCounts | None = None) -> list[Strip]:
    return frame_to_strips(view_frame(scene, view, counts), palette)
