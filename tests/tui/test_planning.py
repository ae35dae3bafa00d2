"""A long search in the terminal app: the app keeps answering, shows how far the search has
got, and Esc stops it."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot
from tui_helpers import frozen_app, messages, play, until, widget_text

from tests.conftest import long_search


def test_a_long_search_keeps_the_app_answering_and_escape_stops_it(
        monkeypatch: pytest.MonkeyPatch) -> None:
    app = frozen_app(long_search(monkeypatch))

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
