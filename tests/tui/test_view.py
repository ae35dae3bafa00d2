"""What the grid shows: zooming in with an x on EXPANDED cells, the learned-h heat map, shaded
blocks of a zoomed-out big map, all in the palette's colours."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from textual.pilot import Pilot
from tui_helpers import frozen_app, play

from game.engine.layers import Layer
from game.engine.overlay import SearchOverlay
from game.engine.palette import palette
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from tui.grid_view import GridView
from tui.render import (
    HALF_BLOCK,
    HEAT_PAINT_BASE,
    SHADE_BASE,
    SHADES,
    TerminalScene,
    paint_colour,
    render_scene,
    view_frame,
)
from tui.viewport import Viewport


def _colours(view: GridView) -> set[str]:
    colours = set()
    for y in range(view.size.height):
        for segment in view.render_line(y):
            colours |= {segment.style.color.name, segment.style.bgcolor.name}
    return colours


def test_zooming_in_gives_a_cell_several_characters_and_marks_expanded_cells(app) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        view = app.query_one(GridView)
        await pilot.press("plus")
        assert view.viewport.magnify == 2
        await pilot.press("plus")
        assert view.viewport.magnify == 4
        cross = palette().theme(True).hex(palette().theme(True).marks["cross"])
        expanded = paint_colour("dark", Layer.EXPANDED + 1)
        marked = [segment for y in range(view.size.height) for segment in view.render_line(y)
                  if segment.text.strip(" ") and set(segment.text) <= set("╲╱ ")]
        assert marked and all(s.style.color.name == cross and s.style.bgcolor.name == expanded
                              for s in marked)
        await pilot.press("minus", "minus")
        assert view.viewport.level == (1, 1)

    play(app, script)


def test_a_zoomed_in_cell_covers_magnify_squared_pixels() -> None:
    grid = Grid(np.zeros((4, 4), dtype=bool))
    overlay = SearchOverlay(expanded={(1, 1)})
    view = Viewport(cols=16, rows=8, magnify=4)
    frame = view_frame(TerminalScene(grid, (0, 0), (3, 3), overlay), view)
    assert (frame.paints[4:8, 4:8] == Layer.EXPANDED + 1).all()
    assert (frame.paints[0:4, 0:4] == Layer.ROBOT + 1).all()
    [top, bottom] = [frame.glyphs[4:8, row] for row in (4, 5)]  # the cell's two character rows
    strips = render_scene(TerminalScene(grid, (0, 0), (3, 3), overlay), view)
    assert "".join(s.text for s in strips[4])[4:8] == " ╲╱ "
    assert "".join(s.text for s in strips[5])[4:8] == " ╱╲ "
    assert top.any() and bottom.any()


def test_learned_h_of_rtaa_is_drawn_as_a_heat_map() -> None:
    app = frozen_app(replace(builtin_scenario(), planner="rtaa", planner_params={"n": 5}))

    async def script(pilot: Pilot) -> None:
        for _ in range(6):
            await pilot.press("m")
        assert app.playback.overlay.learned
        heat = {paint_colour("dark", HEAT_PAINT_BASE + level) for level in range(32)}
        assert _colours(app.query_one(GridView)) & heat

    play(app, script)


def test_zoomed_out_blocks_are_shaded_by_how_much_of_them_is_blocked() -> None:
    blocked = np.zeros((8, 8), dtype=bool)
    blocked[0, 0] = True  # a quarter of block (0, 0) at zoom 2
    blocked[2:4, 0:2] = True  # all of block (1, 0)
    grid = Grid(blocked)
    view = Viewport(cols=4, rows=2, zoom=2)
    paints = view_frame(TerminalScene(grid, (7, 7), (6, 7)), view).paints
    assert paints[0, 0] == SHADE_BASE + int(np.ceil(0.25 * (SHADES - 1)))
    assert paints[1, 0] == SHADE_BASE + SHADES - 1
    assert paints[2, 0] == Layer.FREE + 1
    light = palette().theme(False)
    assert paint_colour("light", SHADE_BASE + SHADES - 1) == light.hex(light.layers[Layer.OBSTACLE])
    assert paint_colour("light", SHADE_BASE) == light.hex(light.layers[Layer.FREE])


def test_the_whole_map_view_of_a_big_map_shows_partly_blocked_blocks_lighter() -> None:
    rng = np.random.default_rng(3)
    grid = Grid(rng.random((1200, 800)) < 0.1)  # a wall in nearly every block, few full ones
    app = frozen_app(Scenario(World(grid, *_free_pair(grid))))

    async def script(pilot: Pilot) -> None:
        await pilot.press("0")
        view = app.query_one(GridView)
        assert view.viewport.zoom > 1
        colours = _colours(view)
        assert paint_colour("dark", Layer.OBSTACLE + 1) not in colours
        shades = {paint_colour("dark", SHADE_BASE + level) for level in range(1, SHADES - 1)}
        assert colours & shades

    play(app, script)


def _free_pair(grid: Grid) -> tuple[tuple[int, int], tuple[int, int]]:
    free = np.argwhere(~grid.blocked)
    return tuple(int(v) for v in free[0]), tuple(int(v) for v in free[-1])


def test_half_blocks_are_kept_at_zoom_one(app) -> None:
    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView)
        assert all(set(s.text) <= {HALF_BLOCK} for s in view.render_line(3))

    play(app, script)


def test_on_a_map7_sized_whole_view_robot_and_target_are_whole_characters() -> None:
    """Starts in the map's corners, the whole 5000 x 5000 map shown: each marker fills both
    halves of one character, inside the view."""
    app = frozen_app(Scenario(World(Grid.empty(5000, 5000), (0, 0), (4999, 4999))))

    async def script(pilot: Pilot) -> None:
        await pilot.press("0")
        view = app.query_one(GridView)
        assert view.viewport.zoom > 100
        for layer in (Layer.ROBOT, Layer.TARGET):
            colour = paint_colour("dark", layer + 1)
            whole = [segment for y in range(view.size.height) for segment in view.render_line(y)
                     if segment.style.color.name == colour == segment.style.bgcolor.name]
            assert len(whole) == 1 and len(whole[0].text) == 1, layer

    play(app, script)
