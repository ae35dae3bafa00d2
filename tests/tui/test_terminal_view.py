"""What the terminal shows a class: small maps large, the legend in view, the app's own
theme key, a click landing where aimed after zooming, drags that paint without selecting."""

from __future__ import annotations

from textual.command import CommandPalette
from textual.pilot import Pilot
from tui_helpers import frozen_app, grid_position, play, until, widget_text

from planners.maps.builtin import builtin_scenario
from tui.grid_view import GridView
from tui.panels import Legend


def test_a_small_map_opens_large() -> None:
    """The 40 x 24 arena in a 180 x 50 terminal: cells two characters wide, not a corner."""
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView).viewport
        assert view.magnify == 2
        span_x, span_y = view.span
        assert span_x >= 40 and span_y >= 24

    play(app, script, size=(180, 50))


def test_the_legend_is_in_view_with_five_parameter_boxes() -> None:
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        await pilot.pause()
        assert len(app.query("#params Input")) >= 4  # limited-astar's parameter boxes
        await pilot.press("m")  # a search drawn: the paper's sets join the legend
        await until(pilot, lambda: app.episode.moves == 1)
        await pilot.pause()
        legend = app.query_one(Legend)
        lines = widget_text(legend).strip().splitlines()
        assert any("OPEN" in line for line in lines) and any("EXPANDED" in line for line in lines)
        assert legend.region.height >= len(lines) and legend.region.bottom <= app.size.height - 1

    play(app, script, size=(180, 50))


def test_ctrl_t_switches_the_apps_light_and_dark_palette() -> None:
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        dark = app.current_theme.dark
        await pilot.press("ctrl+t")
        await pilot.pause()
        assert app.current_theme.dark != dark
        assert not isinstance(app.screen, CommandPalette)  # not Textual's theme picker
        await pilot.press("ctrl+t")
        assert app.current_theme.dark == dark

    play(app, script)


def test_after_zooming_the_next_refresh_keeps_the_view() -> None:
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        grid = app.query_one(GridView)
        await pilot.press("plus")
        origin = grid.viewport.origin
        await pilot.press("s", "s")  # the picture changes: the view must not jump
        await pilot.pause(0.2)
        assert grid.viewport.origin == origin

    play(app, script)


def test_a_paint_drag_selects_no_panel_text() -> None:
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        free = [(x, 21) for x in range(5, 35)
                if not app.editor.blocked[x, 21] and not app.editor.blocked[x, 20]]
        start, end = free[0], free[-1]
        await pilot.mouse_down(GridView, offset=grid_position(app, start))
        await pilot.hover(GridView, offset=grid_position(app, end))
        await pilot.mouse_up(GridView, offset=grid_position(app, end))
        await pilot.pause()
        hit = app.query_one(GridView).viewport.cell_at(*grid_position(app, end))
        assert app.editor.blocked[hit]  # painted (a character holds two cells: the upper)
        assert not app.screen.selections

    play(app, script)
