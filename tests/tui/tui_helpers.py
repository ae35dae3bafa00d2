"""Helpers of the terminal app tests (no async test plugin: each test runs its own loop)."""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable
from typing import Any

from textual.pilot import Pilot
from textual.widget import Widget

from game.engine.episode import PlanningTimer
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario, parse_inline_map
from planners.maps.world import World
from tui.app import InterceptApp
from tui.grid_view import GridView

SIZE = (100, 34)
#: Planning always takes 0 s: the ms figures the app shows are the same on every machine.
FROZEN_TIMER = PlanningTimer(wall=lambda: 0.0, thread=lambda: 0.0)


def frozen_app(scenario: Scenario, **options: Any) -> InterceptApp:
    """The terminal app as the command line builds it, its episodes timed by a frozen clock."""
    return InterceptApp(scenario, timer=FROZEN_TIMER, **options)


def play(app: InterceptApp, script: Callable[[Pilot], Awaitable[None]],
         size: tuple[int, int] = SIZE) -> None:
    """Run the app headless at ``size`` and drive it with ``script``."""

    async def main() -> None:
        async with app.run_test(size=size) as pilot:
            await pilot.pause()
            await script(pilot)

    asyncio.run(main())


def grid_position(app: InterceptApp, cell: tuple[int, int]) -> tuple[int, int]:
    """Where to click (relative to the grid widget) to hit ``cell`` (its upper half when a
    character holds two cells)."""
    view = app.query_one(GridView).viewport
    col = (cell[0] - view.origin[0]) * view.magnify // view.zoom
    pixel = (cell[1] - view.origin[1]) * view.magnify // view.zoom
    return col, view.rows - 1 - pixel // 2


async def until(pilot: Pilot, condition: Callable[[], bool], pauses: int = 200) -> None:
    """Let the app run until ``condition`` holds (a busy machine may need several turns of the
    event loop for a drop-down to open or a choice to arrive); fail if it never does."""
    for _ in range(pauses):
        if condition():
            return
        await pilot.pause(0.01)
    raise AssertionError("the app never got there")


def widget_text(widget: Widget) -> str:
    """What a widget shows on screen, line by line."""
    return "\n".join(widget.render_line(y).text for y in range(widget.size.height))


def messages(app: InterceptApp) -> list[str]:
    return [text for text, _error in app.messages]


def small_scenario(picture: str, robot: tuple[int, int], target: tuple[int, int],
                   **kwargs: object) -> Scenario:
    return Scenario(world=World(Grid(parse_inline_map(picture)), robot, target), **kwargs)


def error_messages(app: InterceptApp) -> list[str]:
    return [text for text, error in app.messages if error]
