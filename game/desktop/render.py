"""The map view: layer codes of the visible window, written into an 8-bit surface whose
palette is the colour lookup table (far cheaper than building RGB arrays), scaled onto the
screen. Nothing here is drawn per cell except the crosses when zoomed in, so a
5000 x 5000 map costs the same per frame as a small one. Zoomed out, a block with walls is
shaded by how much of it is blocked (the engine's block counts), a solid one in the wall's colour.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pygame

from game.desktop import palette
from game.desktop.viewport import Rect, Viewport
from game.engine.heat import heat_levels, tint_free
from game.engine.layers import Layer, Window, layer_codes_window
from game.engine.palette import HEAT_LEVELS, SHADE_LEVELS
from game.engine.pyramid import BlockCounts, shade_levels
from game.engine.raster import HEAT_CODE_BASE, SHADE_CODE_BASE
from game.engine.scene import Scene
from planners.maps.grid import Cell, Grid

CROSS_ZOOM = 8.0  # from this many pixels per cell EXPANDED cells get the paper's x
GRID_ZOOM = 14.0  # and from this many, thin grid lines
MARKER_ZOOM = 6.0  # below this the robot and target get a marker bigger than their cell
MARKER_RADIUS = 6  # pixels: a disc a class sees on map7's whole view (a cell is 0.15 px)
#: The lightest shade of a block with any wall (of SHADE_LEVELS, the last the wall's colour):
#: over 40 % of the way from free to wall, so a wall one cell thin stays plain.
LEAST_SHADE = 3
CURSOR_WIDTH = 2  # pixels: Edit's cursor frame, grown outwards round a cell of a few pixels


@dataclass
class WindowScene(Scene):
    """What one frame shows. ``version`` changes whenever the trails change (a mode passes its
    episode and move count), so the renderer converts trails and learned values to arrays once
    per change instead of once per frame."""

    other_trail: Sequence[Cell] = ()  # the planner's route in a race
    version: Hashable = 0
    cursor: Cell | None = None  # Edit's keyboard cursor


@dataclass
class _Arrays:
    key: Hashable = None
    robot_trail: np.ndarray = field(default_factory=lambda: np.empty((0, 2), int))
    target_trail: np.ndarray = field(default_factory=lambda: np.empty((0, 2), int))
    learned_cells: np.ndarray = field(default_factory=lambda: np.empty((0, 2), int))
    learned_levels: np.ndarray = field(default_factory=lambda: np.empty(0, np.uint8))


def _cells(cells: Sequence[Cell] | dict[Cell, float]) -> np.ndarray:
    return np.array(list(cells), dtype=np.int64).reshape(-1, 2)


class MapRenderer:
    def __init__(self) -> None:
        self._arrays = _Arrays()
        self._image: pygame.Surface | None = None
        self._image_lookup: np.ndarray | None = None  # the colour table the image has
        self._counts: tuple[Grid, BlockCounts,
                            dict[int, tuple[np.ndarray, np.ndarray]]] | None = None
        self._last_grid: Grid | None = None

    def _blocks(self, grid: Grid, step: int) -> tuple[np.ndarray, np.ndarray] | None:
        """Whether each step x step block of the whole grid has a wall, and what turns its
        wall code into its shade's, from block counts kept for the current grid (each step's
        computed once).

        A grid seen for the first time is pooled for the window only, unshaded: while a brush
        stroke changes the grid every frame, counting the whole map per frame would make a big
        map crawl.
        """
        seen_before, self._last_grid = self._last_grid is grid, grid
        if step == 1 or not seen_before:
            return None
        if self._counts is None or self._counts[0] is not grid:
            self._counts = (grid, BlockCounts(grid.blocked), {})
        _, counts, levels = self._counts
        if step not in levels:
            width, height = grid.shape
            share = counts.fraction(0, 0, width, height, step)
            shade = shade_levels(share, SHADE_LEVELS, LEAST_SHADE)
            lift = (SHADE_CODE_BASE - Layer.OBSTACLE + shade).astype(np.uint8)
            levels[step] = (counts.level(step) > 0, lift)
        return levels[step]

    def _image_of(self, codes: np.ndarray) -> pygame.Surface:
        """The codes as an 8-bit image, y flipped so the top row is the largest y."""
        if self._image is None or self._image.get_size() != codes.shape:
            self._image = pygame.Surface(codes.shape, depth=8)
            self._image_lookup = None
        if self._image_lookup is not palette.LOOKUP:  # new, or the theme changed
            self._image.set_palette([tuple(int(v) for v in rgb) for rgb in palette.LOOKUP])
            self._image_lookup = palette.LOOKUP
        pygame.surfarray.blit_array(self._image, codes[:, ::-1])
        return self._image

    def _prepared(self, scene: WindowScene) -> _Arrays:
        learned = scene.overlay.learned if scene.overlay is not None else {}
        key = (scene.version, len(learned))
        if self._arrays.key != key:
            cells, levels = heat_levels(learned, HEAT_LEVELS)
            self._arrays = _Arrays(
                key, _cells(scene.robot_trail), _cells(scene.target_trail), cells, levels,
            )
        return self._arrays

    def codes(self, scene: WindowScene, window: Window) -> np.ndarray:
        """Layer codes of the window with learned h tinting the free cells and, zoomed out,
        walls shaded by how much of their block is blocked."""
        arrays = self._prepared(scene)
        x0, y0, x1, y1, step = window
        x1, y1 = min(x1, scene.grid.width), min(y1, scene.grid.height)
        blocks = self._blocks(scene.grid, step)
        codes = layer_codes_window(
            scene.grid, scene.robot, scene.target, window, scene.overlay,
            arrays.robot_trail, arrays.target_trail, blocks[0] if blocks else None,
        )
        tint_free(codes, arrays.learned_cells, arrays.learned_levels, window, Layer.FREE,
                  HEAT_CODE_BASE)
        if blocks is not None:  # a multiply-add: ten times quicker than masked assignment
            lift = blocks[1][x0 // step:-(-x1 // step), y0 // step:-(-y1 // step)]
            codes += lift * (codes == Layer.OBSTACLE)
        return codes

    def draw(self, target: pygame.Surface, view: Viewport, scene: WindowScene) -> None:
        area = pygame.Rect(view.screen.as_tuple())
        target.fill(palette.BACKGROUND, area)
        window = view.window()
        x0, y0, x1, y1, _ = window
        if x1 <= x0 or y1 <= y0:
            return
        codes = self.codes(scene, window)
        image = self._image_of(codes)
        rect = view.window_rect(window)
        previous_clip = target.get_clip()
        target.set_clip(area)
        target.blit(pygame.transform.scale(image, (rect.width, rect.height)),
                    (rect.left, rect.top))
        if view.zoom >= GRID_ZOOM:
            self._grid_lines(target, view, window, rect)
        if scene.overlay is not None and view.zoom >= CROSS_ZOOM:
            self._crosses(target, view, window, codes, scene.overlay.expanded)
        if scene.other_trail:
            points = [view.cell_centre(c) for c in scene.other_trail]
            if len(points) > 1:
                pygame.draw.lines(target, palette.RACE_TRAIL, False, points,
                                  max(1, int(view.zoom / 4)))
        self._map_outline(target, view)
        if scene.cursor is not None:
            self._cursor(target, view, scene.cursor)
        for cell, layer in ((scene.target, Layer.TARGET), (scene.robot, Layer.ROBOT)):
            self._marker(target, view, cell, palette.LAYER_COLOURS[layer])
        target.set_clip(previous_clip)

    @staticmethod
    def _marker(target: pygame.Surface, view: Viewport, cell: Cell,
                colour: palette.Colour) -> None:
        """A disc of at least ``MARKER_RADIUS`` pixels, outlined in the cursor's contrasting
        colour, when cells are too small to see; else a ring that stops short of the
        neighbours' centres."""
        if view.zoom < MARKER_ZOOM:
            centre = view.cell_centre(cell)
            pygame.draw.circle(target, palette.THEME.marks["cursor"], centre, MARKER_RADIUS + 1)
            pygame.draw.circle(target, colour, centre, MARKER_RADIUS)
        else:
            pygame.draw.circle(target, colour, view.cell_centre(cell), round(view.zoom * 0.9), 2)

    @staticmethod
    def _cursor(target: pygame.Surface, view: Viewport, cell: Cell) -> None:
        """A frame on the cursor's cell, outside it when the cell is smaller than the frame
        (so a cell of a pixel still shows where the next Space or R lands)."""
        left, top = view.to_screen(cell[0], cell[1] + 1)
        size = max(1, round(view.zoom))
        grow = CURSOR_WIDTH if size <= 2 * CURSOR_WIDTH else 0
        pygame.draw.rect(target, palette.CURSOR,
                         (round(left) - grow, round(top) - grow, size + 2 * grow,
                          size + 2 * grow), CURSOR_WIDTH)

    @staticmethod
    def _map_outline(target: pygame.Surface, view: Viewport) -> None:
        """Where the map ends: obstacles and the background are both dark."""
        left, top = view.to_screen(0, view.map_size[1])
        right, bottom = view.to_screen(view.map_size[0], 0)
        pygame.draw.rect(target, palette.DIM_TEXT,
                         (round(left) - 1, round(top) - 1, round(right - left) + 2,
                          round(bottom - top) + 2), 1)

    def _grid_lines(self, target: pygame.Surface, view: Viewport, window: Window,
                    rect: Rect) -> None:
        x0, y0, x1, y1, _ = window
        for x in range(x0, x1 + 1):
            px = round(view.to_screen(x, 0)[0])
            pygame.draw.line(target, palette.GRID_LINE, (px, rect.top),
                             (px, rect.top + rect.height))
        for y in range(y0, y1 + 1):
            py = round(view.to_screen(0, y)[1])
            pygame.draw.line(target, palette.GRID_LINE, (rect.left, py),
                             (rect.left + rect.width, py))

    def _crosses(self, target: pygame.Surface, view: Viewport, window: Window,
                 codes: np.ndarray, expanded: set[Cell]) -> None:
        """The paper's x on each EXPANDED cell not covered by a higher layer (the robot, the
        path); zoomed in this far a block is one cell, so codes are per cell."""
        x0, y0, x1, y1, _ = window
        inset = max(2, round(view.zoom * 0.25))
        width = max(1, round(view.zoom / 10))
        for x, y in expanded:
            if x0 <= x < x1 and y0 <= y < y1 and codes[x - x0, y - y0] == Layer.EXPANDED:
                left, top = view.to_screen(x, y + 1)
                x_left, y_top = round(left) + inset, round(top) + inset
                x_right = round(left + view.zoom) - inset
                y_bottom = round(top + view.zoom) - inset
                pygame.draw.line(target, palette.CROSS, (x_left, y_top), (x_right, y_bottom), width)
                pygame.draw.line(target, palette.CROSS, (x_left, y_bottom), (x_right, y_top), width)
