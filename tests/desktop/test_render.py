"""Known states drawn off-screen: the colour at each cell's centre is its layer's colour."""

import numpy as np
import pygame

from game.desktop import palette
from game.desktop.render import LEAST_SHADE, MapRenderer, WindowScene
from game.desktop.viewport import Rect, Viewport
from game.engine.layers import Layer
from game.engine.overlay import SearchOverlay
from game.engine.palette import HEAT_LEVELS, SHADE_LEVELS
from planners.maps.grid import Grid

COLOURS = palette.LAYER_COLOURS


def _scene() -> WindowScene:
    blocked = Grid.empty(10, 10).blocked.copy()
    blocked[5, 0:6] = True
    overlay = SearchOverlay()
    overlay.open = {(1, 5)}
    overlay.expanded = {(1, 1), (2, 1)}
    overlay.outer = {(1, 8)}
    overlay.path = ((0, 0), (1, 1), (2, 2), (3, 3))
    overlay.frontier = (3, 3)
    return WindowScene(Grid(blocked), robot=(0, 0), target=(9, 9), overlay=overlay,
                 robot_trail=[(0, 1)], target_trail=[(9, 8)])


def _draw(scene: WindowScene, zoom_rect: Rect) -> tuple[pygame.Surface, Viewport]:
    surface = pygame.Surface((zoom_rect.width, zoom_rect.height))
    view = Viewport(scene.grid.shape, zoom_rect)
    MapRenderer().draw(surface, view, scene)
    return surface, view


def _at(surface: pygame.Surface, view: Viewport, cell) -> tuple[int, int, int]:
    return tuple(surface.get_at(view.cell_centre(cell)))[:3]


def test_every_layer_has_its_colour_at_the_cell_centre():
    surface, view = _draw(_scene(), Rect(0, 0, 80, 80))  # 6 px per cell: no marks, no crosses
    expected = {
        (5, 2): Layer.OBSTACLE, (7, 7): Layer.FREE, (0, 0): Layer.ROBOT, (9, 9): Layer.TARGET,
        (2, 1): Layer.EXPANDED, (1, 5): Layer.OPEN, (1, 8): Layer.OUTER, (3, 3): Layer.FRONTIER,
        (2, 2): Layer.PATH, (0, 1): Layer.ROBOT_TRAIL, (9, 8): Layer.TARGET_TRAIL,
    }
    for cell, layer in expected.items():
        assert _at(surface, view, cell) == COLOURS[layer], (cell, layer)


def test_y_is_drawn_upwards():
    surface, view = _draw(_scene(), Rect(0, 0, 80, 80))
    # The map fills 10..70 inside the fit margin: (0, 0) is bottom left, (9, 9) top right.
    assert tuple(surface.get_at((11, 68)))[:3] == COLOURS[Layer.ROBOT]
    assert tuple(surface.get_at((68, 11)))[:3] == COLOURS[Layer.TARGET]


def test_expanded_cells_get_a_cross_when_zoomed_in():
    surface, view = _draw(_scene(), Rect(0, 0, 300, 300))  # 30 px per cell
    cx, cy = view.cell_centre((2, 1))
    assert tuple(surface.get_at((cx, cy)))[:3] == palette.CROSS
    assert tuple(surface.get_at((cx, cy - 12)))[:3] == COLOURS[Layer.EXPANDED]
    assert _at(surface, view, (1, 1)) == COLOURS[Layer.PATH]  # expanded, but the path is on top


def test_learned_values_tint_free_cells_only():
    scene = _scene()
    assert scene.overlay is not None
    scene.overlay.learned = {(7, 7): 1.0, (8, 7): 9.0, (5, 2): 5.0}
    surface, view = _draw(scene, Rect(0, 0, 80, 80))
    heat = palette.THEME.heat(HEAT_LEVELS)
    assert _at(surface, view, (7, 7)) == tuple(heat[0])
    assert _at(surface, view, (8, 7)) == tuple(heat[-1])
    assert _at(surface, view, (5, 2)) == COLOURS[Layer.OBSTACLE]


def test_a_zoomed_out_big_map_still_shows_robot_and_target():
    grid = Grid.empty(2000, 2000)
    scene = WindowScene(grid, robot=(10, 10), target=(1990, 1990))
    surface, view = _draw(scene, Rect(0, 0, 400, 400))  # 0.2 px per cell
    assert _at(surface, view, (10, 10)) == COLOURS[Layer.ROBOT]
    assert _at(surface, view, (1990, 1990)) == COLOURS[Layer.TARGET]


def _pixels_of(surface: pygame.Surface, colour) -> int:
    rgb = pygame.surfarray.array3d(surface)
    return int((rgb == colour).all(axis=2).sum())


def test_on_a_map7_sized_whole_view_robot_and_target_are_whole_discs():
    """At 0.15 px per cell, starts in the map's corners: each marker is a disc of a radius of
    at least 6 px, none of it clipped by the map's edge."""
    grid = Grid.empty(5000, 5000)
    scene = WindowScene(grid, robot=(0, 0), target=(4999, 4999))
    surface, view = _draw(scene, Rect(0, 0, 770, 770))
    assert view.zoom < 0.16
    for layer in (Layer.ROBOT, Layer.TARGET):
        assert _pixels_of(surface, COLOURS[layer]) >= 100  # pi * 6 ** 2 = 113


def test_zoomed_out_thin_walls_stay_visible_once_the_grid_settles():
    blocked = Grid.empty(400, 400).blocked.copy()
    blocked[:, 201] = True  # one cell thick: sampling every 4th row would miss it
    scene = WindowScene(Grid(blocked), robot=(10, 10), target=(390, 390))
    surface = pygame.Surface((140, 140))
    view = Viewport(scene.grid.shape, Rect(0, 0, 140, 140))
    renderer = MapRenderer()
    renderer.draw(surface, view, scene)
    renderer.draw(surface, view, scene)
    assert view.window()[4] == 4
    px, py = view.to_screen(100.5, 202.0)  # the middle of the 4 x 4 block holding the wall
    colour = np.array(surface.get_at((int(px), int(py)))[:3])
    # a quarter of the block is wall: the lightest wall shade, still far from free ground
    assert tuple(colour) == tuple(palette.THEME.shades(SHADE_LEVELS)[LEAST_SHADE])
    free, wall = np.array(COLOURS[Layer.FREE]), np.array(COLOURS[Layer.OBSTACLE])
    assert (np.abs(colour - free) >= 0.4 * np.abs(wall - free)).all()


def _shaded_quadrants() -> Grid:
    """400 x 400: one wall cell in every 4 x 4 block (x < 200, y < 200), solid (x >= 200,
    y < 200), three quarters blocked (x < 200, y >= 200), free (x >= 200, y >= 200)."""
    blocked = np.zeros((400, 400), dtype=bool)
    blocked[0:200:4, 0:200:4] = True
    blocked[200:, :200] = True
    blocked[:200, 200:] = True
    blocked[:200, 203::4] = False
    return Grid(blocked)


def test_zoomed_out_blocks_are_shaded_by_how_much_of_them_is_blocked():
    scene = WindowScene(_shaded_quadrants(), robot=(390, 390), target=(380, 390))
    surface = pygame.Surface((140, 140))
    view = Viewport(scene.grid.shape, Rect(0, 0, 140, 140))
    renderer = MapRenderer()
    renderer.draw(surface, view, scene)
    renderer.draw(surface, view, scene)  # the grid has settled: its blocks are counted
    assert view.window()[4] == 4
    shades = palette.THEME.shades(SHADE_LEVELS)
    assert tuple(shades[-1]) == COLOURS[Layer.OBSTACLE]
    expected = {(100, 100): shades[LEAST_SHADE],  # 1/16: at least the lightest wall shade
                (300, 100): shades[-1],  # solid: the wall's colour
                (100, 300): shades[6],  # 3/4: ceil(0.75 * 7)
                (300, 250): COLOURS[Layer.FREE]}
    for (x, y), colour in expected.items():
        px, py = view.to_screen(x + 0.5, y + 0.5)
        assert tuple(surface.get_at((int(px), int(py))))[:3] == tuple(colour), (x, y)


def test_the_whole_view_of_a_big_map_shows_partly_blocked_blocks_lighter():
    rng = np.random.default_rng(3)
    grid = Grid(rng.random((1200, 800)) < 0.1)  # a wall in many blocks, hardly any solid one
    free = np.argwhere(~grid.blocked)
    scene = WindowScene(grid, robot=tuple(free[0]), target=tuple(free[-1]))
    surface = pygame.Surface((640, 400))
    view = Viewport(grid.shape, Rect(0, 0, 640, 400))
    renderer = MapRenderer()
    renderer.draw(surface, view, scene)
    renderer.draw(surface, view, scene)
    assert view.window()[4] > 1
    lightest = tuple(int(v) for v in palette.THEME.shades(SHADE_LEVELS)[LEAST_SHADE])
    assert _pixels_of(surface, lightest) > 100 * max(1, _pixels_of(surface, COLOURS[Layer.OBSTACLE]))


def test_the_interceptors_prediction_and_interception_cell_are_drawn():
    scene = _scene()
    scene.overlay.predicted = ((9, 9), (8, 9), (7, 9))
    scene.overlay.interception = (6, 9)
    surface, view = _draw(scene, Rect(0, 0, 80, 80))
    assert _at(surface, view, (8, 9)) == COLOURS[Layer.PREDICTED]
    assert _at(surface, view, (6, 9)) == COLOURS[Layer.INTERCEPTION]
    assert _at(surface, view, (9, 9)) == COLOURS[Layer.TARGET]  # the target stays on top


def test_the_whole_view_of_a_big_map_drops_no_row_of_thin_walls():
    """Zoomed out, a sample (a block holding a wall if any of its cells does) covers at least a
    pixel: with more samples than pixels, scaling the image down dropped rows of blocks, and
    one-cell walls vanished from map7's whole view."""
    blocked = np.zeros((1000, 1000), dtype=bool)
    rows = range(3, 1000, 16)
    blocked[:, list(rows)] = True  # one cell thick, across the map
    scene = WindowScene(Grid(blocked), robot=(0, 0), target=(999, 0))
    surface = pygame.Surface((170, 170))
    view = Viewport(scene.grid.shape, Rect(0, 0, 170, 170))  # 6.7 cells a pixel
    renderer = MapRenderer()
    renderer.draw(surface, view, scene)
    renderer.draw(surface, view, scene)
    free = tuple(COLOURS[Layer.FREE])
    px = int(view.to_screen(500.5, 0)[0])
    missing = [y for y in rows
               if tuple(surface.get_at((px, int(view.to_screen(0, y + 0.5)[1]))))[:3] == free]
    assert not missing
