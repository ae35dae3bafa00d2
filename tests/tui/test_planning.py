"""A long search in the terminal app: the app keeps answering, shows how far the search has
got, and Esc stops it."""

from __future__ import annotations

import numpy as np
import pytest
from textual.pilot import Pilot
from tui_helpers import frozen_app, messages, play, until, widget_text

from game.engine import playback
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from tests.conftest import FRONT_END_SETTLE


def test_a_long_search_keeps_the_app_answering_and_escape_stops_it(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(playback, "SETTLE_SECONDS", FRONT_END_SETTLE)
    grid = Grid(np.zeros((1500, 1500), dtype=bool))
    app = frozen_app(Scenario(world=World(grid, (0, 0), (1499, 1499)), planner="dijkstra"))

    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        await until(pilot, lambda: bool(app.playback.overlay.expanded))  # drawn as they come
        assert app.episode.pending is not None and app.episode.moves == 0
        await until(pilot, lambda: "searching: " in widget_text(app.query_one("#stats")))
        await pilot.press("escape")
        assert app.episode.pending is None and not app.playback.busy
        assert "Search stopped: this move will be planned again" in messages(app)
        assert "searching: " not in widget_text(app.query_one("#stats"))

    play(app, script)
