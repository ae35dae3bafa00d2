import math

import numpy as np
import pytest

from planners.maps.grid import Grid, GridError, chebyshev, is_caught, parse_cell, step_cost


def corridor() -> Grid:
    # y=2  . # .
    # y=1  # . #    the centre is free and walled in on its four sides
    # y=0  . # .
    blocked = np.zeros((3, 3), dtype=bool)
    blocked[1, 0] = blocked[0, 1] = blocked[2, 1] = blocked[1, 2] = True
    return Grid(blocked)


def test_costs_are_one_and_sqrt2_and_zero_for_staying():
    assert step_cost(1, 0) == 1.0
    assert step_cost(1, -1) == pytest.approx(math.sqrt(2))
    assert step_cost(0, 0) == 0.0


def test_grid_is_indexed_x_then_y():
    blocked = np.zeros((4, 2), dtype=bool)
    blocked[3, 1] = True
    grid = Grid(blocked)
    assert (grid.width, grid.height) == (4, 2)
    assert not grid.is_free((3, 1))
    assert grid.is_free((0, 1))
    assert not grid.in_bounds((1, 3))


def test_course_allows_diagonals_between_blocked_sides():
    grid = corridor()
    assert grid.is_legal_robot_move((1, 1), (0, 0))
    assert {cell for cell, _ in grid.robot_neighbours((1, 1))} == {(0, 0), (0, 2), (2, 0), (2, 2)}


def test_no_corner_cutting_option_forbids_them():
    grid = Grid(corridor().blocked, corner_cutting=False)
    assert not grid.is_legal_robot_move((1, 1), (0, 0))
    assert list(grid.robot_neighbours((1, 1))) == []


def test_legal_moves_are_at_most_one_cell_and_free():
    grid = Grid.empty(5, 5)
    assert grid.is_legal_robot_move((2, 2), (2, 2))  # staying
    assert not grid.is_legal_robot_move((2, 2), (4, 2))
    assert not grid.is_legal_robot_move((0, 0), (-1, 0))


def test_target_neighbours_follow_the_protocol_order():
    grid = Grid.empty(3, 3)
    assert list(grid.target_neighbours((1, 1))) == [(0, 1), (1, 0), (1, 2), (2, 1)]


def test_capture_is_chebyshev_distance_one():
    assert is_caught((0, 0), (1, 1)) and not is_caught((0, 0), (2, 1))
    assert chebyshev((0, 0), (3, -2)) == 3


def test_flat_index_round_trips():
    grid = Grid.empty(7, 4)
    for cell in [(0, 0), (6, 3), (3, 2)]:
        assert grid.cell(grid.index(cell)) == cell


def test_parse_cell_messages():
    assert parse_cell("3, 4") == (3, 4)
    with pytest.raises(GridError, match="X,Y"):
        parse_cell("3")
    with pytest.raises(GridError, match="whole numbers"):
        parse_cell("a,b")
