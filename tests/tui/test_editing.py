"""Editing in the terminal app: rooms, resize, dragging the starts, gap-free painted lines."""

from __future__ import annotations

import numpy as np
from textual.pilot import Pilot
from tui_helpers import error_messages, grid_position, play, widget_text

from planners.maps.generators import generate
from tui.app import InterceptApp
from tui.grid_view import GridView
from tui.render import CURSOR, outline, view_frame
from tui.screens import PathScreen


def test_rooms_generator(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "o")
        expected = generate("rooms", *app.editor.shape, seed=app.session.scenario.seed + 1)
        expected[app.editor.robot] = expected[app.editor.target] = False
        assert np.array_equal(app.editor.blocked, expected)
        assert app.session.world().grid.blocked.sum() == expected.sum()

    play(app, script)


async def _resize(pilot: Pilot, app: InterceptApp, text: str) -> None:
    await pilot.press("ctrl+r")
    assert isinstance(app.screen, PathScreen)
    app.screen.query_one("Input").value = text
    await pilot.press("enter")
    await pilot.pause()


def test_resize_grows_the_map_and_refuses_a_huge_one(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        await _resize(pilot, app, "60x30")
        assert app.editor.shape == (60, 30) and app.session.world().grid.shape == (60, 30)
        await _resize(pilot, app, "60000x60000")
        assert app.editor.shape == (60, 30)
        assert any("at most 25,000,000" in m for m in error_messages(app))
        await _resize(pilot, app, "sixty")
        assert any("WIDTHxHEIGHT" in m for m in error_messages(app))

    play(app, script)


def test_dragging_the_robot_moves_it(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        robot = app.editor.robot
        view = app.query_one(GridView).viewport  # a character holds two cells: the drop
        goal = view.cell_at(*grid_position(app, (robot[0] + 3, robot[1])))  # takes the upper
        assert not app.editor.blocked[goal]
        await pilot.mouse_down(GridView, offset=grid_position(app, robot))
        await pilot.hover(GridView, offset=grid_position(app, goal))
        assert not app.editor.blocked[goal]  # carrying the robot paints nothing
        await pilot.mouse_up(GridView, offset=grid_position(app, goal))
        assert app.editor.robot == goal and app.session.world().robot == goal
        await pilot.press("u")
        assert app.editor.robot == robot

    play(app, script)


def test_dragging_the_target_onto_a_wall_keeps_it_and_says_why(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        target = app.editor.target
        wall = tuple(int(v) for v in np.argwhere(app.editor.blocked)[0])
        await pilot.mouse_down(GridView, offset=grid_position(app, target))
        await pilot.hover(GridView, offset=grid_position(app, wall))
        await pilot.mouse_up(GridView, offset=grid_position(app, wall))
        assert app.editor.target == target
        assert any(text.startswith("the target cannot stand on an obstacle") for text, _error
                   in app.messages)

    play(app, script)


def test_a_fast_drag_paints_every_cell_between_its_points(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        start, end = (5, 2), (15, 6)
        await pilot.mouse_down(GridView, offset=grid_position(app, start))
        await pilot.hover(GridView, offset=grid_position(app, end))  # one jump, no cells between
        await pilot.mouse_up(GridView, offset=grid_position(app, end))
        view = app.query_one(GridView).viewport
        first = view.cell_at(*grid_position(app, start))
        last = view.cell_at(*grid_position(app, end))
        from game.engine.editor import line_cells

        line = [c for c in line_cells(first, last) if c not in (app.editor.robot, app.editor.target)]
        assert len(line) > 5 and all(app.editor.blocked[c] for c in line)

    play(app, script)


def test_a_drag_that_starts_on_a_wall_erases(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "x")  # a clear map, then a wall line, then erase part of it
        view = app.query_one(GridView).viewport
        cells = [view.cell_at(*grid_position(app, (x, 6))) for x in range(4, 12)]
        await pilot.mouse_down(GridView, offset=grid_position(app, cells[0]))
        await pilot.hover(GridView, offset=grid_position(app, cells[-1]))
        await pilot.mouse_up(GridView, offset=grid_position(app, cells[-1]))
        assert all(app.editor.blocked[c] for c in cells)
        await pilot.mouse_down(GridView, offset=grid_position(app, cells[2]))
        await pilot.hover(GridView, offset=grid_position(app, cells[5]))
        await pilot.mouse_up(GridView, offset=grid_position(app, cells[5]))
        assert [bool(app.editor.blocked[c]) for c in cells] == [True] * 2 + [False] * 4 + [True] * 2

    play(app, script)


def test_zoomed_in_a_click_paints_the_cell_under_it(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "x", "plus", "plus")
        assert app.query_one(GridView).viewport.magnify == 4
        robot = app.editor.robot
        cell = (robot[0] + 2, robot[1] + 1)
        col, row = grid_position(app, cell)
        await pilot.click(GridView, offset=(col + 3, row))  # the cell's last character column
        assert app.editor.blocked.sum() == 1 and app.editor.blocked[cell]

    play(app, script)


def test_a_bigger_brush_paints_squares_and_density_sets_the_random_map(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "x", "right_square_bracket", "right_square_bracket")
        assert app.controllers["edit"].brush_size == 3
        view = app.query_one(GridView).viewport
        cell = view.cell_at(*grid_position(app, (10, 8)))
        await pilot.click(GridView, offset=grid_position(app, cell))
        square = app.editor.brush_cells(cell, 3)
        assert len(square) == 9 and all(app.editor.blocked[c] for c in square)
        assert app.editor.blocked.sum() == 9
        assert "3 x 3" in widget_text(app.query_one("#stats"))
        await pilot.press("full_stop", "full_stop", "g")  # density 0.30
        assert app.controllers["edit"].density == 0.3
        expected = generate("random", *app.editor.shape, seed=app.session.scenario.seed + 1, density=0.3)
        expected[app.editor.robot] = expected[app.editor.target] = False
        assert np.array_equal(app.editor.blocked, expected)

    play(app, script)


def test_the_edit_panel_names_the_file_last_saved(app: InterceptApp, tmp_path) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "right", "space")
        assert "(unsaved)" in widget_text(app.query_one("#stats"))
        await pilot.press("ctrl+s")
        assert isinstance(app.screen, PathScreen)
        app.screen.query_one("Input").value = str(tmp_path / "classroom.txt")
        await pilot.press("enter")
        await pilot.pause()
        shown = widget_text(app.query_one("#stats"))
        assert "Editing classroom.txt" in shown and "(unsaved)" not in shown

    play(app, script)


def test_putting_the_robot_on_the_targets_cell_keeps_it_and_says_why(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        robot, target = app.editor.robot, app.editor.target
        edit = app.control
        while edit.cursor != target:  # the cursor walked there by the arrow keys
            dx = (target[0] > edit.cursor[0]) - (target[0] < edit.cursor[0])
            dy = (target[1] > edit.cursor[1]) - (target[1] < edit.cursor[1])
            await pilot.press({(1, 0): "right", (-1, 0): "left"}[(dx, 0)] if dx else
                              {(0, 1): "up", (0, -1): "down"}[(0, dy)])
        await pilot.press("r")
        assert app.editor.robot == robot
        assert error_messages(app)[-1] == (f"{target} is the target's cell: the robot stays at "
                                           f"{robot}")

    play(app, script)


def test_the_brush_under_the_mouse_is_outlined_in_edit_mode(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "right_square_bracket", "right_square_bracket")  # 3 x 3
        view = app.query_one(GridView).viewport
        centre = view.cell_at(*grid_position(app, (10, 8)))
        await pilot.hover(GridView, offset=grid_position(app, centre))
        low, high = app.scene().brush
        assert (high[0] - low[0], high[1] - low[1]) == (2, 2)
        assert set(outline(low, high)) == set(app.editor.brush_cells(centre, 3)) - {centre}
        paints = view_frame(app.scene(), view).paints
        def paint(cell):
            col = (cell[0] - view.origin[0]) * view.magnify // view.zoom
            return paints[col, (cell[1] - view.origin[1]) * view.magnify // view.zoom]
        assert all(paint(cell) == CURSOR for cell in outline(low, high) if cell != app.editor.robot)
        assert paint(centre) != CURSOR or centre == app.controllers["edit"].cursor
        await pilot.press("e")  # back to watch mode: no brush
        assert app.scene().brush is None

    play(app, script)
