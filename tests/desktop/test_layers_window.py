"""The windowed layer codes agree with the full-map codes and keep marks when zoomed out."""

import numpy as np

from game.engine.layers import Layer, layer_codes, layer_codes_window
from game.engine.overlay import SearchOverlay
from planners.maps.generators import random_obstacles
from planners.maps.grid import Grid


def _overlay() -> SearchOverlay:
    overlay = SearchOverlay()
    overlay.open = {(5, 5), (6, 5)}
    overlay.expanded = {(4, 4)}
    overlay.outer = {(7, 7)}
    overlay.path = ((1, 1), (2, 2), (3, 3))
    overlay.frontier = (3, 3)
    return overlay


def test_window_is_a_slice_of_the_full_codes():
    blocked = random_obstacles(20, 15, 0.3, seed=4)
    blocked[1, 1] = blocked[9, 9] = False
    grid = Grid(blocked)
    full = layer_codes(grid, (1, 1), (9, 9), _overlay(), [(1, 1), (1, 2)], [(9, 9)])
    window = layer_codes_window(grid, (1, 1), (9, 9), (2, 3, 12, 10, 1), _overlay(),
                                [(1, 1), (1, 2)], [(9, 9)])
    assert np.array_equal(window, full[2:12, 3:10])


def test_zoomed_out_blocks_keep_marked_cells():
    grid = Grid.empty(100, 100)
    codes = layer_codes_window(grid, (11, 13), (57, 99), (0, 0, 100, 100, 10), _overlay())
    assert codes.shape == (10, 10)
    assert codes[1, 1] == Layer.ROBOT
    assert codes[5, 9] == Layer.TARGET
    assert codes[0, 0] == Layer.FRONTIER  # drawn over the path, OPEN and EXPANDED it shares with


def test_cells_given_as_arrays_are_painted():
    grid = Grid.empty(10, 10)
    trail = np.array([[2, 2], [3, 2]])
    codes = layer_codes_window(grid, (0, 0), (9, 9), (0, 0, 10, 10, 1), robot_trail=trail)
    assert codes[2, 2] == codes[3, 2] == Layer.ROBOT_TRAIL


def test_zoomed_out_blocks_keep_thin_walls_with_or_without_the_block_counts():
    from game.engine.pyramid import BlockCounts

    blocked = np.zeros((16, 16), bool)
    blocked[:, 5] = True  # a wall one cell thick, missed by sampling every 4th row
    grid = Grid(blocked)
    window = (0, 0, 16, 16, 4)
    on_the_fly = layer_codes_window(grid, (0, 0), (15, 15), window)
    pooled = layer_codes_window(grid, (0, 0), (15, 15), window,
                                pooled=BlockCounts(blocked).level(4) > 0)
    assert (pooled[1:3, 1] == Layer.OBSTACLE).all()
    assert (on_the_fly == pooled).all()


def test_block_count_levels_find_a_wall_in_every_block():
    from game.engine.pyramid import BlockCounts

    blocked = random_obstacles(37, 21, 0.05, seed=1)
    level = BlockCounts(blocked).level(8) > 0
    assert level.shape == (5, 3)
    for i in range(5):
        for j in range(3):
            assert level[i, j] == blocked[8 * i:8 * i + 8, 8 * j:8 * j + 8].any()
