"""The terminal's legend lists what the grid draws, and the stats say what each count counts."""

from __future__ import annotations

import numpy as np
from textual.pilot import Pilot
from tui_helpers import frozen_app, play, until, widget_text

from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from tui.app import InterceptApp
from tui.grid_view import GridView


def _lines(app: InterceptApp) -> list[str]:
    """The legend's rows, swatches cut off, top first."""
    text = app.query_one("#legend").content
    return [line[3:].split(" (")[0] for line in str(text).splitlines()]


def test_the_legend_lists_what_the_planner_draws_with_the_papers_sets_first() -> None:
    app = frozen_app(builtin_scenario())  # limited-astar

    async def script(pilot: Pilot) -> None:
        assert _lines(app) == ["robot", "target", "robot trail", "target trail", "obstacle",
                               "free"]
        await pilot.press("m")
        await until(pilot, lambda: app.episode.moves == 1)
        await pilot.pause()
        lines = _lines(app)
        assert lines[:5] == ["OPEN", "EXPANDED", "x: expanded, when zoomed in",
                             "chosen frontier node", "planned path"]
        assert not any("interceptor" in line or "de-sized" in line for line in lines)

    play(app, script)


def test_the_stats_say_what_each_count_counts_and_when_nothing_is_reported(tmp_path) -> None:
    code = tmp_path / "course.py"
    code.write_text("def robotplanner(envmap, robotpos, targetpos):\n    return robotpos\n")
    app = frozen_app(builtin_scenario().with_planner(f"{code}:robotplanner"))

    async def script(pilot: Pilot) -> None:
        stats = app.query_one("#stats")
        assert "reports no search" not in widget_text(stats)
        await pilot.press("m")
        await until(pilot, lambda: app.episode.moves == 1, pauses=1000)
        await pilot.pause()
        text = " ".join(widget_text(stats).split())
        assert "0 states searched" in text and "Cells drawn: OPEN 0 EXPANDED 0 OUTER 0" in text
        assert "this planner reports no search" in text

    play(app, script)


def test_zoomed_out_the_legend_explains_the_wall_shades_and_drops_it_zoomed_in() -> None:
    grid = Grid(np.random.default_rng(0).random((600, 400)) < 0.2)
    free = np.argwhere(~grid.blocked)
    app = frozen_app(Scenario(World(grid, tuple(free[0]), tuple(free[-1]))))

    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView)
        while view.viewport.zoom > 1:
            await pilot.press("plus")
        await pilot.pause()
        assert "zoomed out: shade = share of walls" not in _lines(app)
        await pilot.press("minus")
        await pilot.pause()
        assert view.viewport.zoom == 2
        lines = _lines(app)
        assert lines[lines.index("obstacle") + 1] == "zoomed out: shade = share of walls"
        await pilot.press("plus")
        await pilot.pause()
        assert "zoomed out: shade = share of walls" not in _lines(app)

    play(app, script)
